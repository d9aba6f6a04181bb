#pragma once
// Maps in the original MultiDrone KML convention: each placemark is named by a numeric code (1 take-off
// and landing site, 2 no-fly zone, 3 private area, 4 emergency landing site, 5 point of interest, 9 RT
// start, 10 RT trajectory, 11 geofence) and holds a Point, LineString or Polygon in lon,lat[,alt].
#include <optional>
#include <string>
#include <vector>

#include "cf/common/geodesy.hpp"
#include "cf/common/mission/diagnostics.hpp"
#include "cf/common/mission/mission.hpp"

namespace cf {

enum class KmlCode {
  None = 0,  // a placemark without a numeric name
  TakeOffLanding = 1,
  NoFlyZone = 2,
  PrivateArea = 3,
  EmergencyLanding = 4,
  PointOfInterest = 5,
  RtStart = 9,
  RtTrajectory = 10,
  Geofence = 11,
};

enum class KmlGeometry { Point, LineString, Polygon };

// KML's <altitudeMode>: clampToGround (the default) ignores the coordinates' altitudes;
// relativeToGround reads them above the ground (here the origin's height, the map being flat);
// absolute above mean sea level.
enum class KmlAltitudeMode { ClampToGround, RelativeToGround, Absolute };

struct KmlPlacemark {
  KmlCode code = KmlCode::None;
  std::string name;  // as written
  KmlGeometry geometry = KmlGeometry::Point;
  std::vector<GeoPoint> points;  // a polygon's outer ring, without the closing repeat
  KmlAltitudeMode altitude_mode = KmlAltitudeMode::ClampToGround;
  // <ExtendedData><Data name="floor"><value>: where a zone with a ceiling starts (a bridge's deck, a
  // crane's jib), in the placemark's altitude mode; absent: from the ground.
  std::optional<double> floor;
  int line = 0;  // in the KML text
};

struct KmlMap {
  std::vector<KmlPlacemark> placemarks;
};

// Parses KML text; a problem is added to `diags` with `source` (the KML's file), its line and
// `key_path` (where the mission refers to it), and nothing comes back. Unknown codes are kept (code None
// or the number's enum value); a placemark without geometry is skipped, a geometry without coordinates
// is an error.
std::optional<KmlMap> parse_kml(const std::string& text, const std::string& source, const std::string& key_path,
                                Diagnostics& diags);

// The placemarks that belong in a mission's map, in its local frame: take-off/landing and emergency
// landing sites become landing sites, no-fly zones and private areas no-fly zones, the geofence the
// geofence. A zone whose polygon is clamped to the ground stands from the ground to the sky; one with
// altitudes has its highest point as ceiling and its floor (or the ground) as floor. Returns how many placemarks were
// taken.
int add_kml_to_map(const KmlMap& kml, const LocalFrame& frame, MapSpec& map);

}  // namespace cf
