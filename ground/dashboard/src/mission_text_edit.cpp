#include "cf/dashboard/mission_text_edit.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

namespace cf::dashboard {
namespace {

struct Splice {
  std::size_t from = 0, to = 0;  // [from, to) of the text replaced
  std::string with;
};

// Where the scalar starting at `pos` ends: a quoted one at its closing quote, a plain one before the
// first of , ] } # or the end of its line (trailing blanks not included).
std::size_t scalar_end(const std::string& text, std::size_t pos) {
  if (pos < text.size() && (text[pos] == '"' || text[pos] == '\'')) {
    const auto close = text.find(text[pos], pos + 1);
    return close == std::string::npos ? text.size() : close + 1;
  }
  std::size_t end = pos;
  while (end < text.size() && text[end] != ',' && text[end] != ']' && text[end] != '}' && text[end] != '\n' &&
         !(text[end] == '#' && end > pos && text[end - 1] == ' '))
    ++end;
  while (end > pos && (text[end - 1] == ' ' || text[end - 1] == '\t' || text[end - 1] == '\r')) --end;
  return end;
}

Result<Splice> replace_scalar(const std::string& text, const YAML::Node& node, const std::string& what, double v) {
  if (!node.IsScalar()) return make_error(what + " is not a number in the file");
  const auto pos = static_cast<std::size_t>(node.Mark().pos);
  if (pos >= text.size()) return make_error(what + ": its place in the file is not known");
  return Splice{pos, scalar_end(text, pos), yaml_number(v)};
}

// A key added to the map `map` (flow: before its closing brace; block: a line after its last entry,
// indented as its first key).
Result<Splice> add_key(const std::string& text, const YAML::Node& map, const std::string& key, double v,
                       const std::string& what) {
  const auto pos = static_cast<std::size_t>(map.Mark().pos);
  if (pos >= text.size()) return make_error(what + ": its place in the file is not known");
  if (text[pos] == '{') {
    int depth = 0;
    for (std::size_t i = pos; i < text.size(); ++i) {
      if (text[i] == '{') ++depth;
      if (text[i] == '}' && --depth == 0) return Splice{i, i, ", " + key + ": " + yaml_number(v)};
    }
    return make_error(what + ": the map has no closing brace");
  }
  std::size_t last = pos;
  int column = -1;
  for (const auto& kv : map) {
    if (column < 0) column = kv.first.Mark().column;
    last = std::max(last, static_cast<std::size_t>(std::max(0, kv.second.Mark().pos)));
  }
  const auto eol = text.find('\n', last);
  const std::size_t at = eol == std::string::npos ? text.size() : eol;
  return Splice{at, at,
                "\n" + std::string(static_cast<std::size_t>(std::max(column, 0)), ' ') + key + ": " + yaml_number(v)};
}

Result<std::vector<Splice>> splices_for(const std::string& text, const YAML::Node& shot, const MissionTextEdit& e) {
  std::vector<Splice> out;
  const std::string name = "shots." + e.shot;
  const auto take = [&](Result<Splice> s) -> Status {
    if (!s) return s.error();
    out.push_back(*s);
    return {};
  };
  if (e.duration) {
    if (!(*e.duration > 0.0)) return make_error(name + ".duration: must be above 0, not " + yaml_number(*e.duration));
    if (!shot["duration"]) return make_error(name + ".duration: the shot has none to change");
    if (auto st = take(replace_scalar(text, shot["duration"], name + ".duration", *e.duration)); !st) return st.error();
  }
  if (e.delay) {
    if (*e.delay < 0.0) return make_error(name + ".start.delay: must be 0 or more, not " + yaml_number(*e.delay));
    const YAML::Node start = shot["start"];
    if (!start || !start.IsMap() || !start["event"])
      return make_error(name + ".start.delay: the shot does not start on an event (its start has no 'event')");
    const auto st = start["delay"] ? take(replace_scalar(text, start["delay"], name + ".start.delay", *e.delay))
                                   : take(add_key(text, start, "delay", *e.delay, name + ".start"));
    if (!st) return st.error();
  }
  if (e.rail_point) {
    const YAML::Node path = shot["rt"] ? shot["rt"]["path"] : YAML::Node();
    if (!path || !path.IsSequence() || *e.rail_point >= path.size())
      return make_error(name + ".rt.path: no point " + std::to_string(*e.rail_point));
    const YAML::Node point = path[*e.rail_point];
    const std::string at = name + ".rt.path[" + std::to_string(*e.rail_point) + "]";
    if (!point.IsMap() || !point["x"] || !point["y"]) return make_error(at + ": not a point with x and y");
    if (auto st = take(replace_scalar(text, point["x"], at + ".x", e.x)); !st) return st.error();
    if (auto st = take(replace_scalar(text, point["y"], at + ".y", e.y)); !st) return st.error();
  }
  return out;
}

}  // namespace

std::string yaml_number(double v) {
  std::string s = fmt::format("{:.3f}", std::round(v * 1000.0) / 1000.0);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

Result<std::string> edit_mission_text(const std::string& text, const std::vector<MissionTextEdit>& edits) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& ex) {
    return make_error(std::string("the file is not YAML: ") + ex.what());
  }
  const YAML::Node shots = root["shots"];
  if (!shots || !shots.IsSequence()) return make_error("shots: the file has no list of shots");
  std::vector<Splice> all;
  for (const auto& e : edits) {
    std::optional<std::size_t> index;
    for (std::size_t i = 0; i < shots.size(); ++i) {
      const YAML::Node s = shots[i];
      if (s["id"] && s["id"].IsScalar() && s["id"].as<std::string>() == e.shot) index = i;
    }
    if (!index) return make_error("shots: no shot '" + e.shot + "'");
    auto splices = splices_for(text, shots[*index], e);
    if (!splices) return splices.error();
    all.insert(all.end(), splices->begin(), splices->end());
  }
  // From the end of the file back, so that each splice's positions still hold.
  std::sort(all.begin(), all.end(), [](const Splice& a, const Splice& b) { return a.from > b.from; });
  std::string out = text;
  for (const auto& s : all) out.replace(s.from, s.to - s.from, s.with);
  return out;
}

}  // namespace cf::dashboard
