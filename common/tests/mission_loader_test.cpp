#include "cf/common/mission/mission_loader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cf/test/support.hpp"

namespace cf {
namespace {

TEST(MissionLoader, DemoMissionLoadsWithResolvedPositions) {
  const auto load = load_mission_file(test::source("missions/demo.yaml"));
  ASSERT_TRUE(load.mission) << (load.diagnostics.empty() ? "" : load.diagnostics.front().str());
  const Mission& m = *load.mission;
  EXPECT_EQ(m.drones.size(), 2u);
  EXPECT_GE(m.shots.size(), 2u);
  EXPECT_NE(m.event("START_RACE"), nullptr);
}

TEST(MissionLoader, GeodeticAndLocalPositionsMix) {
  const std::string text = R"(cinefleet: 1
mission: {id: mix}
origin: {lat: 54.0, lon: 10.0, alt: 0}
drones:
  - {id: d1, home: {lat: 54.001, lon: 10.0}}
  - {id: d2, home: {x: 5, y: 6, z: 0}}
)";
  const auto load = load_mission_text(text, "mix.yaml");
  ASSERT_TRUE(load.mission);
  EXPECT_NEAR(load.mission->drones[0].home.y(), 111.305, 0.005);
  EXPECT_TRUE(load.mission->drones[1].home.isApprox(Vec3(5, 6, 0)));
}

// Every file in tests/fixtures/invalid/ must be rejected with the diagnostic written in its first line:
// "# expect: LINE: PATH: MESSAGE-SUBSTRING".
class InvalidMission : public ::testing::TestWithParam<std::string> {};

TEST_P(InvalidMission, IsRejectedAtTheRightLineAndKey) {
  const std::string path = GetParam();
  std::ifstream in(path);
  std::string first;
  std::getline(in, first);
  ASSERT_EQ(first.rfind("# expect: ", 0), 0u) << path << " lacks an expectation line";
  const std::string expect = first.substr(10);
  const auto c1 = expect.find(": ");
  const auto c2 = expect.find(": ", c1 + 2);
  const int line = std::stoi(expect.substr(0, c1));
  const std::string key = expect.substr(c1 + 2, c2 - c1 - 2);
  const std::string message = expect.substr(c2 + 2);

  const auto load = load_mission_file(path);

  EXPECT_FALSE(load.mission.has_value());
  bool found = false;
  for (const auto& d : load.diagnostics) {
    found =
        found || (d.line == line && d.path == key && d.message.find(message) != std::string::npos && d.file == path);
  }
  std::string all;
  for (const auto& d : load.diagnostics) all += d.str() + "\n";
  EXPECT_TRUE(found) << "expected " << line << ": " << key << ": " << message << "\ngot:\n" << all;
}

std::vector<std::string> invalid_fixtures() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(CF_FIXTURES_DIR "/invalid"))
    out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

INSTANTIATE_TEST_SUITE_P(Fixtures, InvalidMission, ::testing::ValuesIn(invalid_fixtures()),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           std::string n = std::filesystem::path(param_info.param).stem().string();
                           for (auto& ch : n) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
                           return n;
                         });

}  // namespace
}  // namespace cf
