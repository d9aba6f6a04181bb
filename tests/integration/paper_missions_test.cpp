#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cf/test/support.hpp"

namespace cf::test {
namespace {

// The paper's three missions (section V.B) fly to completion with every shot done.
class PaperMission : public ::testing::TestWithParam<std::string> {};

TEST_P(PaperMission, CompletesWithEveryShotDone) {
  TempDir dir;
  const auto r = run_process({bin("cinefleet"), "run", source("missions/" + GetParam() + ".yaml"), "--speed", "4", "--domain",
                              std::to_string(unique_domain_id()), "--out", dir.path(), "--timeout", "300"},
                             std::chrono::seconds(180));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto report = nlohmann::json::parse(read_file(dir.file("report.json")));
  EXPECT_TRUE(report["completed"].get<bool>());
  for (const auto& s : report["shots"]) {
    EXPECT_EQ(s["status"], "done") << s["id"];
    EXPECT_LT(s["position_error_rms_settled_m"].get<double>(), 2.0) << s["id"];
  }
}

INSTANTIATE_TEST_SUITE_P(Missions, PaperMission, ::testing::Values("parkour", "rowing", "regatta"));

}  // namespace
}  // namespace cf::test
