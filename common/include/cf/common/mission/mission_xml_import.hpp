#pragma once
// Imports a mission of the original MultiDrone dashboard (XML, ROS 1 system) into cinefleet's native
// YAML. Each shooting role becomes a shot; the roles of a shooting-action sequence follow each other
// (`after`), all on the mission's event; formation speeds are km/h; the embedded KML maps give the
// take-off sites, no-fly zones and geofence. What the original silently mis-read, the import does right
// and says so in `notes` (and in comments at the top of the YAML).
#include <optional>
#include <string>
#include <vector>

#include "cf/common/geometry.hpp"
#include "cf/common/mission/diagnostics.hpp"

namespace cf {

struct XmlImportOptions {
  double expected_at = 60.0;  // s: the event's planning estimate at least (the XML has none; later if
                              // the drones need longer to reach their first shots)
  // Where the first drone's home is, in the mission's local frame; unset: 20 m south of the first RT
  // point (or the KML's take-off sites when there are). Further drones stand 8 m apart to the east.
  std::optional<Vec2> home;
  double target_speed = -1.0;  // m/s of the simulated GPS targets; < 0: the formation speed
  double endurance = -1.0;     // s of flight per drone (the XML has none); < 0: the format's default
};

struct XmlImport {
  std::optional<std::string> yaml;  // set when the XML could be converted
  std::vector<std::string> notes;   // what was fixed or assumed
  Diagnostics diagnostics;          // file:line: element: message
};

XmlImport import_multidrone_xml(const std::string& xml, const std::string& file, const XmlImportOptions& options);

// True when the file looks like a MultiDrone mission XML (by its extension).
bool is_mission_xml(const std::string& path);

}  // namespace cf
