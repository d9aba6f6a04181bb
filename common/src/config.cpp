#include "cf/common/config.hpp"

#include <sstream>

namespace cf {
namespace {

void flatten(const YAML::Node& node, const std::string& prefix, std::map<std::string, YAML::Node>& out) {
  if (node.IsMap()) {
    for (const auto& kv : node) {
      std::string key = prefix;
      if (!key.empty()) key += '.';
      key += kv.first.as<std::string>();
      flatten(kv.second, key, out);
    }
    return;
  }
  out[prefix] = YAML::Clone(node);
}

}  // namespace

Result<Config> Config::load(const std::vector<std::string_view>& defaults_yaml,
                            const std::vector<std::string>& overlay_files, const std::vector<std::string>& sets) {
  Config cfg;
  try {
    for (const auto& text : defaults_yaml) flatten(YAML::Load(std::string(text)), "", cfg.leaves_);
  } catch (const YAML::Exception& e) {
    return make_error(std::string("built-in default configuration is not valid YAML: ") + e.what());
  }
  for (const auto& file : overlay_files) {
    YAML::Node node;
    try {
      node = YAML::LoadFile(file);
    } catch (const YAML::Exception& e) {
      return make_error(file + ": " + e.what());
    }
    if (node.IsNull()) continue;
    if (auto st = cfg.overlay(node, file); !st) return st.error();
  }
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) return make_error("--set '" + s + "': expected key=value");
    YAML::Node value;
    try {
      value = YAML::Load(s.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      return make_error("--set '" + s + "': " + e.what());
    }
    if (auto st = cfg.set_leaf(s.substr(0, eq), value, "--set"); !st) return st.error();
  }
  return cfg;
}

Status Config::overlay(const YAML::Node& node, const std::string& source) {
  std::map<std::string, YAML::Node> flat;
  flatten(node, "", flat);
  for (const auto& [key, value] : flat) {
    if (auto st = set_leaf(key, value, source); !st) return st;
  }
  return {};
}

Status Config::set_leaf(const std::string& key, const YAML::Node& value, const std::string& source) {
  const auto it = leaves_.find(key);
  if (it == leaves_.end()) return make_error(source + ": unknown configuration key '" + key + "'");
  if (it->second.IsScalar() != value.IsScalar() && !(it->second.IsNull() || value.IsNull())) {
    return make_error(source + ": configuration key '" + key + "' has the wrong shape");
  }
  it->second = YAML::Clone(value);
  return {};
}

std::vector<std::string> Config::keys() const {
  std::vector<std::string> out;
  out.reserve(leaves_.size());
  for (const auto& kv : leaves_) out.push_back(kv.first);
  return out;
}

std::string Config::dump() const {
  std::ostringstream os;
  for (const auto& [key, value] : leaves_) os << key << ": " << YAML::Dump(value) << "\n";
  return os.str();
}

Status ConfigReader::status() const {
  if (errors_.empty()) return {};
  std::string msg;
  for (const auto& e : errors_) msg += (msg.empty() ? "" : "; ") + e;
  return make_error(msg);
}

}  // namespace cf
