#pragma once
#include <string>
#include <vector>

namespace cf {

// One problem in an input file: printed as `file:line: key.path: message`.
struct Diagnostic {
  std::string file;
  int line = 0;
  std::string path;
  std::string message;
  [[nodiscard]] std::string str() const { return file + ":" + std::to_string(line) + ": " + path + ": " + message; }
};

using Diagnostics = std::vector<Diagnostic>;

}  // namespace cf
