#include "cf/common/mission/mission_xml_import.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cf/common/mission/mission_loader.hpp"

namespace cf {
namespace {

const std::string kDir = CF_FIXTURES_DIR "/multidrone/missions/";

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> all_xml() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(kDir)) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

bool has_note(const XmlImport& r, const std::string& part) {
  return std::any_of(r.notes.begin(), r.notes.end(), [&](const std::string& n) { return n.find(part) != n.npos; });
}

const ShotSpec& shot(const Mission& m, const std::string& id) {
  const ShotSpec* s = m.shot(id);
  EXPECT_NE(s, nullptr) << id;
  static const ShotSpec none;
  return s != nullptr ? *s : none;
}

TEST(MultidroneXml, EveryOriginalMissionImportsAndValidates) {
  const auto files = all_xml();
  ASSERT_EQ(files.size(), 21u);
  for (const auto& f : files) {
    const auto load = load_mission_file(f);
    std::string all;
    for (const auto& d : load.diagnostics) all += d.str() + "\n";
    EXPECT_TRUE(load.mission.has_value()) << f << "\n" << all;
    if (load.mission) {
      EXPECT_FALSE(load.mission->shots.empty()) << f;
    }
  }
}

TEST(MultidroneXml, ASequenceIsChainedOnOneDroneAndRolesOfOneActionRunTogether) {
  // 05: a lateral (GPS target, rt_mode 2), then an action with two roles: lateral (GPS) and chase (VISUAL).
  const auto m = load_mission_file(kDir + "05_kar_lateral_lateralANDchase_main_main.xml").mission;
  ASSERT_TRUE(m.has_value());
  ASSERT_EQ(m->shots.size(), 3u);
  EXPECT_EQ(m->shots[0].id, "s1-1-lateral");
  EXPECT_EQ(m->shots[0].start_event, "START_RACE");
  EXPECT_EQ(shot(*m, "s1-2-lateral-1").after, "s1-1-lateral");  // the same drone goes on
  const ShotSpec& chase = shot(*m, "s1-2-chase-2");
  EXPECT_EQ(chase.start_event, "START_RACE");  // a second drone, at the same time: event + 30 s
  EXPECT_DOUBLE_EQ(chase.start_delay, 30.0);
  EXPECT_EQ(chase.rt_mode, RtMode::ActualTarget);  // one RT per action: the role with rt_mode 2 sets it
  EXPECT_EQ(chase.st_type, StType::Real);
  ASSERT_EQ(m->targets.size(), 1u);
  EXPECT_EQ(m->targets[0].source, TargetSource::GpsVisual);  // seen by GPS and by camera
  EXPECT_EQ(m->drones.size(), 2u);
}

TEST(MultidroneXml, SpeedsAreKilometresPerHourAndTheTruncationIsReported) {
  // 14: formationSpeed 1.44 km/h = 0.4 m/s; the original's integer conversion made it 0.
  const auto r = import_multidrone_xml(read(kDir + "14_kar_flyby__flyby_main_main.xml"), "14.xml", {});
  ASSERT_TRUE(r.yaml.has_value());
  EXPECT_TRUE(has_note(r, "1.44 km/h = 0.4 m/s (the original truncated it to 0 m/s)"));
  const auto m = load_mission_text(*r.yaml, "14.yaml").mission;
  ASSERT_TRUE(m.has_value());
  EXPECT_DOUBLE_EQ(m->targets[0].speed, 0.4);  // the simulated target moves at the formation's speed
}

TEST(MultidroneXml, DecimalCommasAndXyPointsAreReadAndSaidSo) {
  // 04: an RT point written "-18,575621", "-8,386263"; points in x/y only: the map's centre is the origin.
  const auto r = import_multidrone_xml(read(kDir + "04_kar_lateral_main_main.xml"), "04.xml", {});
  ASSERT_TRUE(r.yaml.has_value());
  EXPECT_TRUE(has_note(r, "decimal commas read as decimal points (e.g. '-18,575621'"));
  EXPECT_TRUE(has_note(r, "their origin is taken to be the embedded map's centre (37.558521, -5.931067)"));
  const auto m = load_mission_text(*r.yaml, "04.yaml").mission;
  ASSERT_TRUE(m.has_value());
  ASSERT_EQ(m->targets[0].route.size(), 2u);
  EXPECT_NEAR(m->targets[0].route[1].x(), -18.58, 0.01);
  EXPECT_NEAR(m->targets[0].route[1].y(), -8.39, 0.01);
  EXPECT_NEAR(m->origin.lat, 37.558521, 1e-9);
}

TEST(MultidroneXml, OrbitAnglesInRadiansBecomeDegreesAndTheTeamNamesTheDrones) {
  // 22: the Bothkamp parkour team (drone_id 1..4); an orbit with azimuth_s in radians.
  const auto m = load_mission_file(kDir + "22_Parkour_Production_establish_flyby__static_lateral_orbit_main_main.xml");
  ASSERT_TRUE(m.mission.has_value());
  std::vector<std::string> ids;
  for (const auto& d : m.mission->drones) ids.push_back(d.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"drone1", "drone2", "drone3", "drone4"}));
  const auto orbit = std::find_if(m.mission->shots.begin(), m.mission->shots.end(),
                                  [](const ShotSpec& s) { return s.type == ShotType::Orbit; });
  ASSERT_NE(orbit, m.mission->shots.end());
  const auto r = import_multidrone_xml(
      read(kDir + "22_Parkour_Production_establish_flyby__static_lateral_orbit_main_main.xml"), "22.xml", {});
  EXPECT_TRUE(has_note(r, "orbit azimuths and speeds are radians in the original"));
}

TEST(MultidroneXml, HomesDefaultBesideTheFirstRtPointOrWhereTheUserSays) {
  const std::string xml = read(kDir + "06_kar_chase_flyby_main_main.xml");
  const auto def = load_mission_text(*import_multidrone_xml(xml, "06.xml", {}).yaml, "06.yaml").mission;
  ASSERT_TRUE(def.has_value());
  // The first RT point is (-28.68, 4.34): homes 20 m south of it.
  EXPECT_NEAR(def->drones[0].home.x(), -28.68, 0.01);
  EXPECT_NEAR(def->drones[0].home.y(), 4.34 - 20.0, 0.01);
  XmlImportOptions o;
  o.home = Vec2(10, -50);
  const auto moved = load_mission_text(*import_multidrone_xml(xml, "06.xml", o).yaml, "06.yaml").mission;
  ASSERT_TRUE(moved.has_value());
  EXPECT_NEAR(moved->drones[0].home.x(), 10.0, 1e-9);
  EXPECT_NEAR(moved->drones[0].home.y(), -50.0, 1e-9);
}

TEST(MultidroneXml, ABrokenFileIsRefusedAtItsLineAndElement) {
  const std::string xml =
      "<mission eventRef=\"GO\">\n<uuid>1</uuid>\n<shootingActionSequences>\n<shootingActionSequence>\n"
      "<shootingActions>\n<shootingAction>\n<duration>ten</duration>\n</shootingAction>\n"
      "</shootingActions></shootingActionSequence></shootingActionSequences></mission>\n";
  const auto r = import_multidrone_xml(xml, "bad.xml", {});
  EXPECT_FALSE(r.yaml.has_value());
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(r.diagnostics[0].str(),
            "bad.xml:7: shootingActionSequences[0].shootingActions[0].duration: 'ten' is not a number");
  const auto junk = import_multidrone_xml("<mission><unclosed>", "junk.xml", {});
  ASSERT_FALSE(junk.diagnostics.empty());
  EXPECT_NE(junk.diagnostics[0].message.find("not valid XML"), std::string::npos);
}

}  // namespace
}  // namespace cf
