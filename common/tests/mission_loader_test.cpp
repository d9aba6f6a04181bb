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

TEST(MissionLoader, ABoxAndACylinderAreZonesWithTheirOutlines) {
  // Arrange: a crane's jib 30 x 4 m at 60 degrees from east, 20 to 26 m up; a tree 3 m round, 15 m high
  const std::string text = R"(cinefleet: 1
mission: {id: shapes}
origin: {lat: 54.0, lon: 10.0, alt: 0}
map:
  no_fly_zones:
    - {id: jib, box: {center: {x: 10, y: 20}, length: 30, width: 4, heading: 60}, floor: 20, ceiling: 26}
    - {id: tree, cylinder: {center: {x: -5, y: 0}, radius: 3}, ceiling: 15}
drones:
  - {id: d1, home: {x: 0, y: -40}}
)";
  // Act
  const auto load = load_mission_text(text, "shapes.yaml");
  // Assert
  ASSERT_TRUE(load.mission) << (load.diagnostics.empty() ? "" : load.diagnostics.front().str());
  const auto& jib = load.mission->map.no_fly_zones[0];
  ASSERT_EQ(jib.polygon.size(), 4u);
  // The first corner: centre + 15 m along (cos 60, sin 60) + 2 m across (-sin 60, cos 60).
  EXPECT_NEAR(jib.polygon[0].x(), 10 + 15 * 0.5 - 2 * 0.866025, 1e-4);
  EXPECT_NEAR(jib.polygon[0].y(), 20 + 15 * 0.866025 + 2 * 0.5, 1e-4);
  EXPECT_NEAR((jib.polygon[0] - jib.polygon[1]).norm(), 30.0, 1e-9);
  EXPECT_NEAR((jib.polygon[1] - jib.polygon[2]).norm(), 4.0, 1e-9);
  EXPECT_DOUBLE_EQ(jib.floor, 20.0);
  EXPECT_DOUBLE_EQ(jib.ceiling, 26.0);
  const auto& tree = load.mission->map.no_fly_zones[1];
  ASSERT_EQ(tree.polygon.size(), 16u);
  for (std::size_t k = 0; k < tree.polygon.size(); ++k) {
    // Each side's middle touches the circle: the corners stand at r / cos(pi / 16) = 3.0588 m.
    const Vec3 middle = 0.5 * (tree.polygon[k] + tree.polygon[(k + 1) % 16]);
    EXPECT_NEAR((middle - Vec3(-5, 0, 0)).norm(), 3.0, 1e-9);
    EXPECT_NEAR((tree.polygon[k] - Vec3(-5, 0, 0)).norm(), 3.0588, 1e-4);
  }
  EXPECT_DOUBLE_EQ(tree.floor, 0.0);
}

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
