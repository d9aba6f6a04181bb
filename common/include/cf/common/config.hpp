#pragma once
// Component configuration: defaults (the component's config/default.yaml, embedded in the binary),
// overlaid by host files and `--set key=value`. A key that the defaults do not define is an error, and so
// is reading a key that does not exist: start-up stops with the key's name.
#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "cf/common/result.hpp"

namespace cf {

class Config {
 public:
  static Result<Config> load(const std::vector<std::string_view>& defaults_yaml,
                             const std::vector<std::string>& overlay_files, const std::vector<std::string>& sets);

  [[nodiscard]] bool has(const std::string& key) const { return leaves_.count(key) != 0; }
  [[nodiscard]] std::vector<std::string> keys() const;
  // The effective configuration as YAML text (printed with --print-config).
  [[nodiscard]] std::string dump() const;

  template <typename T>
  Result<T> get(const std::string& key) const {
    const auto it = leaves_.find(key);
    if (it == leaves_.end()) return make_error("missing configuration key '" + key + "'");
    try {
      return it->second.as<T>();
    } catch (const YAML::Exception&) {
      return make_error("configuration key '" + key + "': wrong type for value '" + YAML::Dump(it->second) + "'");
    }
  }

 private:
  Status overlay(const YAML::Node& node, const std::string& source);
  Status set_leaf(const std::string& key, const YAML::Node& value, const std::string& source);
  std::map<std::string, YAML::Node> leaves_;
};

// Reads many keys, collecting every error so start-up reports them all at once.
class ConfigReader {
 public:
  explicit ConfigReader(const Config& config) : config_(config) {}
  template <typename T>
  T get(const std::string& key) {
    auto r = config_.get<T>(key);
    if (r.ok()) return r.value();
    errors_.push_back(r.error().message);
    return T{};
  }
  [[nodiscard]] Status status() const;

 private:
  const Config& config_;
  std::vector<std::string> errors_;
};

}  // namespace cf
