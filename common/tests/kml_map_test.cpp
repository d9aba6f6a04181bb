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

// A no-fly polygon 0.001 deg square at the origin, with its placemark's altitude mode and extended data.
std::string zone_kml(const std::string& mode, const std::string& floor, const std::string& alt) {
  return "<kml>\n<Document>\n<Placemark><name>2 bridge</name>\n" + floor + "<Polygon>" + mode +
         "<outerBoundaryIs><LinearRing>\n<coordinates>10.13,54.17," + alt + " 10.131,54.17," + alt + " 10.131,54.171," +
         alt + " 10.13,54.171," + alt +
         "</coordinates>\n</LinearRing></outerBoundaryIs></Polygon>\n</Placemark></Document></kml>";
}
const std::string kFloor6 = "<ExtendedData><Data name=\"floor\"><value>6</value></Data></ExtendedData>\n";

TEST(KmlMap, AZoneWithAltitudesHasTheirHighestAsCeilingAndItsDataFloorAsFloor) {
  // Arrange: a bridge's deck from 6 to 12 m above the ground; the origin 30 m above the sea
  Diagnostics diags;
  const LocalFrame frame({54.17, 10.13, 30});
  const auto relative =
      parse_kml(zone_kml("<altitudeMode>relativeToGround</altitudeMode>", kFloor6, "12"), "r.kml", "map.kml", diags);
  const auto absolute =
      parse_kml(zone_kml("<altitudeMode>absolute</altitudeMode>", kFloor6, "42"), "a.kml", "map.kml", diags);
  const auto clamped = parse_kml(zone_kml("", "", "12"), "c.kml", "map.kml", diags);
  ASSERT_TRUE(relative && absolute && clamped) << (diags.empty() ? "" : diags[0].str());
  // Act
  MapSpec map;
  add_kml_to_map(*relative, frame, map);
  add_kml_to_map(*absolute, frame, map);
  add_kml_to_map(*clamped, frame, map);
  // Assert: relative heights stand on the origin's ground; absolute ones are above the sea (42 - 30 = 12,
  // the floor 6 above the sea is 24 below the origin); clamped to the ground, ground to sky
  ASSERT_EQ(map.no_fly_zones.size(), 3u);
  EXPECT_DOUBLE_EQ(map.no_fly_zones[0].floor, 6.0);
  EXPECT_NEAR(map.no_fly_zones[0].ceiling, 12.0, 1e-9);
  EXPECT_NEAR(map.no_fly_zones[1].ceiling, 12.0, 1e-9);
  EXPECT_NEAR(map.no_fly_zones[1].floor, -24.0, 1e-9);
  EXPECT_DOUBLE_EQ(map.no_fly_zones[2].floor, 0.0);
  EXPECT_GT(map.no_fly_zones[2].ceiling, 1e8);
}

TEST(KmlMap, AFloorOnAGroundClampedZoneOrAboveItsCeilingIsRefusedAtItsLine) {
  Diagnostics diags;
  EXPECT_FALSE(parse_kml(zone_kml("", kFloor6, "12"), "c.kml", "map.kml", diags));
  EXPECT_FALSE(
      parse_kml(zone_kml("<altitudeMode>relativeToGround</altitudeMode>", kFloor6, "5"), "l.kml", "map.kml", diags));
  EXPECT_FALSE(parse_kml(zone_kml("<altitudeMode>onTheSea</altitudeMode>", "", "5"), "m.kml", "map.kml", diags));
  ASSERT_EQ(diags.size(), 3u);
  EXPECT_EQ(diags[0].str(),
            "c.kml:3: map.kml: Data floor: needs altitudeMode relativeToGround or absolute (the polygon's altitudes "
            "are its ceiling)");
  EXPECT_EQ(diags[1].str(), "l.kml:6: map.kml: Data floor: 6 m is not below the polygon's highest altitude 5 m");
  EXPECT_EQ(diags[2].str(),
            "m.kml:4: map.kml: altitudeMode: 'onTheSea' is not clampToGround, relativeToGround or "
            "absolute");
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
