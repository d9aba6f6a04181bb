#pragma once
// Schema-checked reading of YAML maps with file:line diagnostics: every key read is marked, and whatever
// is left when the reader finishes is an unknown key (keys starting with "x-" are extensions and allowed).
#include <yaml-cpp/yaml.h>

#include <functional>
#include <limits>
#include <optional>
#include <set>
#include <string>

#include "cf/common/mission/diagnostics.hpp"

namespace cf {

class YamlContext {
 public:
  YamlContext(std::string file, Diagnostics& diags) : file_(std::move(file)), diags_(diags) {}
  void error(const YAML::Node& at, const std::string& path, const std::string& message);
  void error_line(int line, const std::string& path, const std::string& message);
  [[nodiscard]] const std::string& file() const { return file_; }
  // For errors found in a file the YAML refers to (a track CSV): they name that file.
  [[nodiscard]] Diagnostics& diagnostics() { return diags_; }
  static int line_of(const YAML::Node& n) { return n.Mark().line + 1; }
  // Every key path a reader asked for, given or not, without list indices ("drones.sim.faults.at"):
  // the format's vocabulary as the loader knows it.
  void asked(const std::string& path);
  [[nodiscard]] const std::set<std::string>& keys_asked() const { return asked_; }

 private:
  std::string file_;
  Diagnostics& diags_;
  std::set<std::string> asked_;
};

// The physical range of a numeric field, checked where it is read: a value outside it is an error naming
// the field's line and the range in the field's unit ("must be within [-90, 90] degrees").
struct NumberRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  const char* unit = "";
};

class MapReader {
 public:
  // Reports an error (and reads nothing) when `node` is not a map.
  MapReader(YamlContext& ctx, const YAML::Node& node, std::string path);
  ~MapReader();
  MapReader(const MapReader&) = delete;
  MapReader& operator=(const MapReader&) = delete;

  [[nodiscard]] bool valid() const { return valid_; }
  [[nodiscard]] bool has(const std::string& key) const;
  [[nodiscard]] int line() const { return YamlContext::line_of(node_); }
  [[nodiscard]] int line_of(const std::string& key) const;
  [[nodiscard]] std::string child_path(const std::string& key) const {
    return path_ + (path_.empty() ? "" : ".") + key;
  }

  // The raw child node (marks the key as known); null node when absent.
  YAML::Node node(const std::string& key);
  // Absent -> error "required". Wrong type -> error. Returns nullopt on any error.
  std::optional<double> number(const std::string& key, const NumberRange& range = {});
  std::optional<double> number_or(const std::string& key, double fallback, const NumberRange& range = {});
  std::optional<std::string> string(const std::string& key);
  std::optional<std::string> string_or(const std::string& key, const std::string& fallback);
  std::optional<bool> boolean_or(const std::string& key, bool fallback);
  // Reports an error naming `key` at its value's line.
  void error(const std::string& key, const std::string& message);
  void error_here(const std::string& message);
  // Marks every key as read, for a map whose other keys cannot be checked (without an origin no position
  // resolves): they are not reported as unknown.
  void skip_rest();
  void finish();

 private:
  std::optional<double> to_number(const std::string& key, const YAML::Node& n, const NumberRange& range);
  YamlContext& ctx_;
  YAML::Node node_;
  std::string path_;
  std::set<std::string> seen_;
  bool valid_ = false;
  bool finished_ = false;
};

}  // namespace cf
