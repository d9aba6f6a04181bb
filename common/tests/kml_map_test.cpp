#include "cf/common/mission/kml_map.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "cf/common/mission/mission_loader.hpp"

namespace cf {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kMap = CF_FIXTURES_DIR "/maps/bothkamp.kml";

TEST(KmlMap, ReadsEveryPlacemarkWithItsCodeAndGeometry) {
  Diagnostics diags;
  const auto map = parse_kml(read(kMap), kMap, "map.kml", diags);
  ASSERT_TRUE(map.has_value()) << (diags.empty() ? "" : diags[0].str());
  ASSERT_EQ(map->placemarks.size(), 7u);
  EXPECT_EQ(map->placemarks[0].code, KmlCode::TakeOffLanding);
  EXPECT_EQ(map->placemarks[0].geometry, KmlGeometry::Point);
  EXPECT_DOUBLE_EQ(map->placemarks[0].points[0].lat, 54.17);
  EXPECT_DOUBLE_EQ(map->placemarks[0].points[0].lon, 10.13);
  EXPECT_EQ(map->placemarks[2].code, KmlCode::NoFlyZone);
  EXPECT_EQ(map->placemarks[2].points.size(), 4u);  // the ring's closing repeat dropped
  EXPECT_EQ(map->placemarks[3].code, KmlCode::PrivateArea);
  EXPECT_EQ(map->placemarks[3].points.size(), 3u);  // an open ring is fine
  EXPECT_EQ(map->placemarks[5].code, KmlCode::RtTrajectory);
  EXPECT_EQ(map->placemarks[5].geometry, KmlGeometry::LineString);
  EXPECT_EQ(map->placemarks[6].code, KmlCode::None);
  EXPECT_EQ(map->placemarks[2].line, 8);
}

TEST(KmlMap, GoesIntoTheMissionMapInTheLocalFrame) {
  Diagnostics diags;
  const auto kml = parse_kml(read(kMap), kMap, "map.kml", diags);
  ASSERT_TRUE(kml.has_value());
  const LocalFrame frame({54.17, 10.13, 0});
  MapSpec map;
  EXPECT_EQ(add_kml_to_map(*kml, frame, map), 5);  // 1, 4, 2, 3, 11; not the RT or the unnamed point
  ASSERT_EQ(map.landing_sites.size(), 2u);
  EXPECT_NEAR(map.landing_sites[0].position.norm(), 0.0, 1e-6);  // at the origin
  // 0.001 deg of longitude at 54.17 deg north: 111.32 km * cos(54.17 deg) / 1000 = 65.2 m east.
  EXPECT_NEAR(map.landing_sites[1].position.x(), 65.2, 0.3);
  EXPECT_NEAR(map.landing_sites[1].position.y(), 0.0, 0.01);
  ASSERT_EQ(map.no_fly_zones.size(), 2u);
  EXPECT_EQ(map.no_fly_zones[0].polygon.size(), 4u);
  EXPECT_NEAR(map.no_fly_zones[0].polygon[0].y(), 111.4, 0.5);  // 0.001 deg of latitude: 111.4 m north
  EXPECT_EQ(map.no_fly_zones[1].id, "kml-private-line14");
  EXPECT_EQ(map.geofence.size(), 4u);
}

TEST(KmlMap, ABadCoordinateIsReportedAtItsLine) {
  Diagnostics diags;
  const std::string text =
      "<kml>\n<Document>\n<Placemark><name>2</name>\n<Polygon><outerBoundaryIs><LinearRing>\n"
      "<coordinates>10.1,54.1 10.2;54.1 10.2,54.2</coordinates>\n</LinearRing></outerBoundaryIs></Polygon>\n"
      "</Placemark></Document></kml>";
  EXPECT_FALSE(parse_kml(text, "m.kml", "map.kml", diags).has_value());
  ASSERT_EQ(diags.size(), 1u);
  EXPECT_EQ(diags[0].str(), "m.kml:5: map.kml: coordinates: '10.2;54.1' is not lon,lat[,alt]");
}

TEST(KmlMap, NotKmlOrNotXmlIsRefused) {
  Diagnostics diags;
  EXPECT_FALSE(parse_kml("<gpx></gpx>", "a.kml", "map.kml", diags).has_value());
  EXPECT_FALSE(parse_kml("<kml><Placemark>", "b.kml", "map.kml", diags).has_value());
  ASSERT_EQ(diags.size(), 2u);
  EXPECT_EQ(diags[0].message, "the root element is not <kml>");
  EXPECT_NE(diags[1].message.find("not valid XML"), std::string::npos);
}

TEST(KmlMap, AMissionsKmlAddsToItsOwnMap) {
  const std::string yaml =
      "cinefleet: 1\nmission: {id: m}\norigin: {lat: 54.17, lon: 10.13, alt: 0}\n"
      "map:\n  kml: " +
      kMap +
      "\n"
      "  no_fly_zones: [{id: own, polygon: [{x: 0, y: 0}, {x: 5, y: 0}, {x: 5, y: 5}]}]\n"
      "drones: [{id: d1, home: {x: 0, y: 0}}]\n";
  const auto load = load_mission_text(yaml, "m.yaml");
  ASSERT_TRUE(load.mission.has_value()) << (load.diagnostics.empty() ? "" : load.diagnostics[0].str());
  EXPECT_EQ(load.mission->map.no_fly_zones.size(), 3u);
  EXPECT_EQ(load.mission->map.no_fly_zones.back().id, "own");
  EXPECT_EQ(load.mission->map.landing_sites.size(), 2u);
  EXPECT_EQ(load.mission->map.geofence.size(), 4u);
}

}  // namespace
}  // namespace cf
