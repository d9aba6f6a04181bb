#include "cf/common/mission/yaml_reader.hpp"

#include <cmath>
#include <sstream>

namespace cf {

void YamlContext::error(const YAML::Node& at, const std::string& path, const std::string& message) {
  error_line(line_of(at), path, message);
}

void YamlContext::error_line(int line, const std::string& path, const std::string& message) {
  diags_.push_back({file_, line, path, message});
}

MapReader::MapReader(YamlContext& ctx, const YAML::Node& node, std::string path)
    : ctx_(ctx), node_(node), path_(std::move(path)) {
  valid_ = node.IsMap();
  if (!valid_) ctx_.error(node, path_.empty() ? "(top level)" : path_, "expected a mapping of keys");
}

MapReader::~MapReader() {
  finish();
}

bool MapReader::has(const std::string& key) const {
  return valid_ && node_[key].IsDefined() && !node_[key].IsNull();
}

int MapReader::line_of(const std::string& key) const {
  if (!valid_) return line();
  const YAML::Node n = node_[key];
  return n.IsDefined() ? YamlContext::line_of(n) : line();
}

void YamlContext::asked(const std::string& path) {
  std::string key;
  key.reserve(path.size());
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i] == '[') {
      while (i < path.size() && path[i] != ']') ++i;
      continue;
    }
    key += path[i];
  }
  asked_.insert(key);
}

YAML::Node MapReader::node(const std::string& key) {
  seen_.insert(key);
  ctx_.asked(child_path(key));
  if (!valid_) return YAML::Node();
  return node_[key];
}

void MapReader::error(const std::string& key, const std::string& message) {
  ctx_.error_line(line_of(key), child_path(key), message);
}

void MapReader::error_here(const std::string& message) {
  ctx_.error_line(line(), path_.empty() ? "(top level)" : path_, message);
}

namespace {

std::string bound(double v) {
  if (std::isinf(v)) return v < 0 ? "-inf" : "inf";
  std::ostringstream os;
  os << v;
  return os.str();
}

}  // namespace

std::optional<double> MapReader::to_number(const std::string& key, const YAML::Node& n, const NumberRange& range) {
  if (!n.IsScalar()) {
    error(key, "expected a number");
    return std::nullopt;
  }
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    error(key, "expected a number, got '" + n.Scalar() + "'");
    return std::nullopt;
  }
  if (!std::isfinite(v)) {
    error(key, "must be a finite number, got '" + n.Scalar() + "'");
    return std::nullopt;
  }
  if (v < range.min || v > range.max) {
    const std::string unit = *range.unit != '\0' ? std::string(" ") + range.unit : "";
    error(key, "must be within [" + bound(range.min) + ", " + bound(range.max) + "]" + unit + ", got " + n.Scalar());
    return std::nullopt;
  }
  return v;
}

std::optional<double> MapReader::number(const std::string& key, const NumberRange& range) {
  const YAML::Node n = node(key);
  if (!valid_) return std::nullopt;
  if (!n.IsDefined() || n.IsNull()) {
    error_here("'" + key + "' is required");
    return std::nullopt;
  }
  return to_number(key, n, range);
}

std::optional<double> MapReader::number_or(const std::string& key, double fallback, const NumberRange& range) {
  const YAML::Node n = node(key);
  if (!valid_ || !n.IsDefined() || n.IsNull()) return fallback;
  return to_number(key, n, range);
}

std::optional<std::string> MapReader::string(const std::string& key) {
  const YAML::Node n = node(key);
  if (!valid_) return std::nullopt;
  if (!n.IsDefined() || n.IsNull()) {
    error_here("'" + key + "' is required");
    return std::nullopt;
  }
  if (!n.IsScalar()) {
    error(key, "expected a string");
    return std::nullopt;
  }
  return n.Scalar();
}

std::optional<std::string> MapReader::string_or(const std::string& key, const std::string& fallback) {
  const YAML::Node n = node(key);
  if (!valid_ || !n.IsDefined() || n.IsNull()) return fallback;
  if (!n.IsScalar()) {
    error(key, "expected a string");
    return std::nullopt;
  }
  return n.Scalar();
}

std::optional<bool> MapReader::boolean_or(const std::string& key, bool fallback) {
  const YAML::Node n = node(key);
  if (!valid_ || !n.IsDefined() || n.IsNull()) return fallback;
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    error(key, "expected true or false");
    return std::nullopt;
  }
}

void MapReader::skip_rest() {
  if (!valid_) return;
  for (const auto& kv : node_) seen_.insert(kv.first.Scalar());
}

void MapReader::finish() {
  if (finished_ || !valid_) return;
  finished_ = true;
  for (const auto& kv : node_) {
    const auto key = kv.first.Scalar();
    if (seen_.count(key) != 0 || key.rfind("x-", 0) == 0) continue;
    ctx_.error(kv.first, child_path(key), "unknown key");
  }
}

}  // namespace cf
