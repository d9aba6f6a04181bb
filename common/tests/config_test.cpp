#include "cf/common/config.hpp"

#include <gtest/gtest.h>

#include "cf/test/support.hpp"

namespace cf {
namespace {

constexpr const char* kDefaults = "control:\n  kp: 1.5\n  rate: 50\nname: alpha\n";

TEST(Config, DefaultsAreReadTyped) {
  auto cfg = Config::load({kDefaults}, {}, {});
  ASSERT_TRUE(cfg.ok()) << cfg.error().message;
  EXPECT_DOUBLE_EQ(cfg->get<double>("control.kp").value(), 1.5);
  EXPECT_EQ(cfg->get<int>("control.rate").value(), 50);
}

TEST(Config, HostFileThenSetOverlayInOrder) {
  test::TempDir dir;
  test::write_file(dir.file("host.yaml"), "control:\n  kp: 2.0\nname: beta\n");
  auto cfg = Config::load({kDefaults}, {dir.file("host.yaml")}, {"control.kp=3.25"});
  ASSERT_TRUE(cfg.ok()) << cfg.error().message;
  EXPECT_DOUBLE_EQ(cfg->get<double>("control.kp").value(), 3.25);
  EXPECT_EQ(cfg->get<std::string>("name").value(), "beta");
}

TEST(Config, UnknownKeyInHostFileStopsWithItsName) {
  test::TempDir dir;
  test::write_file(dir.file("host.yaml"), "control:\n  kpp: 2.0\n");
  auto cfg = Config::load({kDefaults}, {dir.file("host.yaml")}, {});
  ASSERT_FALSE(cfg.ok());
  EXPECT_NE(cfg.error().message.find("unknown configuration key 'control.kpp'"), std::string::npos);
}

TEST(Config, UnknownSetKeyIsRejected) {
  auto cfg = Config::load({kDefaults}, {}, {"control.ki=1"});
  ASSERT_FALSE(cfg.ok());
  EXPECT_NE(cfg.error().message.find("control.ki"), std::string::npos);
}

TEST(Config, MissingKeyAndWrongTypeAreReportedTogether) {
  auto cfg = Config::load({kDefaults}, {}, {"control.rate=fast"});
  ASSERT_TRUE(cfg.ok());
  ConfigReader r(*cfg);
  r.get<int>("control.rate");
  r.get<double>("control.kd");
  const auto st = r.status();
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("'control.rate': wrong type"), std::string::npos);
  EXPECT_NE(st.error().message.find("missing configuration key 'control.kd'"), std::string::npos);
}

}  // namespace
}  // namespace cf
