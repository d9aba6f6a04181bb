#pragma once
#include <string>

#include "cf/common/mission/mission_xml_import.hpp"

namespace cf::cli {

// `cinefleet import FILE.xml [-o OUT] [--home X,Y]`: the native YAML to stdout or OUT, the notes on
// stderr; checked by loading it as any mission. Exit 0, or 1 with file:line: element: message lines.
int import_command(const std::string& file, const std::string& out, const std::string& home, XmlImportOptions options);

}  // namespace cf::cli
