#include "import_command.hpp"

#include <fstream>
#include <iostream>
#include <sstream>

#include "cf/common/mission/mission_loader.hpp"

namespace cf::cli {

int import_command(const std::string& file, const std::string& out, const std::string& home, XmlImportOptions options) {
  if (!home.empty()) {
    std::istringstream in(home);
    double x = 0, y = 0;
    char comma = 0;
    if (!(in >> x >> comma >> y) || comma != ',' || !in.eof()) {
      std::cerr << "cinefleet import: --home " << home << ": expected X,Y in metres\n";
      return 1;
    }
    options.home = Vec2(x, y);
  }
  std::ifstream in(file);
  std::stringstream xml;
  xml << in.rdbuf();
  const XmlImport imported = import_multidrone_xml(xml.str(), file, options);
  for (const auto& d : imported.diagnostics) std::cerr << d.str() << "\n";
  if (!imported.yaml) return 1;
  // The conversion must give a valid mission: check it as `validate` would.
  const MissionLoad load = load_mission_text(*imported.yaml, file + " (as imported)");
  for (const auto& d : load.diagnostics) std::cerr << d.str() << "\n";
  for (const auto& n : imported.notes) std::cerr << "note: " << n << "\n";
  if (!load.mission) return 1;
  if (out.empty()) {
    std::cout << *imported.yaml;
    return 0;
  }
  std::ofstream o(out);
  o << *imported.yaml;
  if (!o) {
    std::cerr << "cinefleet import: cannot write " << out << "\n";
    return 1;
  }
  std::cerr << "cinefleet import: " << load.mission->shots.size() << " shots, " << load.mission->drones.size()
            << " drones -> " << out << "\n";
  return 0;
}

}  // namespace cf::cli
