#pragma once
// Loads and validates a mission file (YAML, format version 1). Either a mission comes back, or the
// diagnostics say every problem with file, line, key path and what was expected.
#include <optional>
#include <set>
#include <string>

#include "cf/common/mission/diagnostics.hpp"
#include "cf/common/mission/mission.hpp"
#include "cf/common/mission/mission_xml_import.hpp"
#include "cf/common/result.hpp"

namespace cf {

struct MissionLoad {
  std::optional<Mission> mission;  // set only when diagnostics is empty
  Diagnostics diagnostics;
  std::set<std::string> keys_asked;  // every key path the loader looked for (YamlContext::keys_asked)
};

// A `.xml` file is a MultiDrone dashboard mission: imported (default options) and loaded.
MissionLoad load_mission_file(const std::string& path);
MissionLoad load_mission_xml_text(const std::string& xml, const std::string& path, const XmlImportOptions& options);
MissionLoad load_mission_text(const std::string& text, const std::string& file_name);

// The mission, or an error listing every diagnostic (for start-up of the components that need one).
Result<Mission> load_valid_mission(const std::string& path);

// The semantic rules of the format (references, combinations, ranges, geofence); appends to `out`.
void check_mission_rules(const Mission& mission, Diagnostics& out);

}  // namespace cf
