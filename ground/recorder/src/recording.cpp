#include "cf/recorder/recording.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

namespace cf::recorder {
namespace {

using nlohmann::json;

constexpr std::string_view kVehiclePrefix = "cinefleet.vehicle.";
constexpr std::uint64_t kScenePeriod = 100'000'000;  // ns: the 3-D scene at 10 Hz

// Foxglove's schemas by name (https://docs.foxglove.dev/docs/visualization/message-schemas), with the
// fields cinefleet fills: enough for its panels and for a reader to check the messages against.
const char* const kLocationFixSchema = R"({"title":"foxglove.LocationFix","type":"object","properties":{
"timestamp":{"type":"object","properties":{"sec":{"type":"integer"},"nsec":{"type":"integer"}}},
"frame_id":{"type":"string"},"latitude":{"type":"number"},"longitude":{"type":"number"},
"altitude":{"type":"number"},"position_covariance":{"type":"array","items":{"type":"number"}},
"position_covariance_type":{"type":"integer"}}})";
const char* const kSceneUpdateSchema = R"({"title":"foxglove.SceneUpdate","type":"object","properties":{
"deletions":{"type":"array"},"entities":{"type":"array","items":{"type":"object","properties":{
"timestamp":{"type":"object"},"frame_id":{"type":"string"},"id":{"type":"string"},"lifetime":{"type":"object"},
"frame_locked":{"type":"boolean"},"metadata":{"type":"array"},"arrows":{"type":"array"},"cubes":{"type":"array"},
"spheres":{"type":"array"},"cylinders":{"type":"array"},"lines":{"type":"array"},"triangles":{"type":"array"},
"texts":{"type":"array"},"models":{"type":"array"}}}}}})";

json stamp(std::uint64_t ns) {
  return {{"sec", ns / 1'000'000'000ULL}, {"nsec", ns % 1'000'000'000ULL}};
}

json pose(const Vec3& p, double yaw) {
  return {{"position", {{"x", p.x()}, {"y", p.y()}, {"z", p.z()}}},
          {"orientation", {{"x", 0.0}, {"y", 0.0}, {"z", std::sin(yaw / 2)}, {"w", std::cos(yaw / 2)}}}};
}

json entity(const Position& p) {
  const json colour = p.target ? json{{"r", 1.0}, {"g", 0.45}, {"b", 0.1}, {"a", 1.0}}
                               : json{{"r", 0.2}, {"g", 0.5}, {"b", 1.0}, {"a", 1.0}};
  json e{{"timestamp", stamp(p.time)}, {"frame_id", "enu"},      {"id", p.id},
         {"lifetime", stamp(0)},       {"frame_locked", false},  {"metadata", json::array()},
         {"arrows", json::array()},    {"cubes", json::array()}, {"spheres", json::array()},
         {"cylinders", json::array()}, {"lines", json::array()}, {"triangles", json::array()},
         {"texts", json::array()},     {"models", json::array()}};
  const double size = p.target ? std::max(1.0, 2.0 * p.horizontal_sigma) : 1.0;
  e["spheres"].push_back(
      {{"pose", pose(p.enu, 0.0)}, {"size", {{"x", size}, {"y", size}, {"z", size}}}, {"color", colour}});
  if (!p.target) {
    e["arrows"].push_back({{"pose", pose(p.enu, p.yaw)},
                           {"shaft_length", 1.5},
                           {"shaft_diameter", 0.2},
                           {"head_length", 0.6},
                           {"head_diameter", 0.5},
                           {"color", colour}});
  }
  e["texts"].push_back({{"pose", pose(p.enu + Vec3(0, 0, 1.5), 0.0)},
                        {"billboard", true},
                        {"font_size", 14.0},
                        {"scale_invariant", true},
                        {"color", colour},
                        {"text", p.id}});
  return e;
}

}  // namespace

std::string channel_topic(const std::string& topic, const std::string& partition) {
  if (partition.empty()) return "/" + topic;
  const std::string_view p(partition);
  const std::string owner(p.rfind(kVehiclePrefix, 0) == 0 ? p.substr(kVehiclePrefix.size()) : p);
  return "/" + owner + "/" + topic;
}

Recording::Recording(std::unique_ptr<mcap::Writer> writer, std::string idl_text)
    : writer_(std::move(writer)), idl_text_(std::move(idl_text)) {}

Status Recording::record(const RecordedSample& s) {
  auto by_topic = channels_.find(s.topic);
  if (by_topic == channels_.end())
    by_topic = channels_.emplace(std::string(s.topic), decltype(by_topic->second){}).first;
  auto slot = by_topic->second.find(s.partition);
  if (slot == by_topic->second.end()) {
    const std::string topic(s.topic), partition(s.partition), name = channel_topic(topic, partition);
    const auto schema = writer_->add_schema(std::string(s.type_name), "omgidl", idl_text_);
    std::map<std::string, std::string> metadata{{"dds_topic", topic}, {"dds_type", std::string(s.type_name)}};
    if (!partition.empty()) metadata["dds_partition"] = partition;
    const ChannelSlot made{writer_->add_channel(schema, name, "cdr", metadata), &counts_[name]};
    slot = by_topic->second.emplace(partition, made).first;
  }
  ++*slot->second.count;
  return writer_->write({slot->second.id, s.sequence, s.log_time, s.publish_time, s.cdr});
}

Status Recording::write_json(const std::string& topic, const std::string& schema, const std::string& text,
                             std::uint64_t t) {
  auto it = json_channels_.find(topic);
  if (it == json_channels_.end()) {
    const bool fix = schema == "foxglove.LocationFix";
    const auto id = writer_->add_schema(schema, "jsonschema", fix ? kLocationFixSchema : kSceneUpdateSchema);
    it = json_channels_.emplace(topic, writer_->add_channel(id, topic, "json", {{"derived", "cinefleet recorder"}}))
             .first;
  }
  ++counts_[topic];
  const auto* data = reinterpret_cast<const std::uint8_t*>(text.data());
  return writer_->write({it->second, static_cast<std::uint32_t>(counts_[topic]), t, t, {data, text.size()}});
}

Status Recording::record_position(const Position& p) {
  const double sigma2 = p.horizontal_sigma * p.horizontal_sigma;
  const json fix{{"timestamp", stamp(p.time)},
                 {"frame_id", p.id},
                 {"latitude", p.lat},
                 {"longitude", p.lon},
                 {"altitude", p.alt},
                 {"position_covariance", {sigma2, 0, 0, 0, sigma2, 0, 0, 0, sigma2}},
                 {"position_covariance_type", p.target ? 2 : 0}};  // diagonal known, or unknown
  if (auto st = write_json("/foxglove/" + std::string(p.target ? "targets/" : "drones/") + p.id + "/fix",
                           "foxglove.LocationFix", fix.dump(), p.time);
      !st)
    return st;
  scene_[(p.target ? "target " : "drone ") + p.id] = p;
  if (p.time < last_scene_ + kScenePeriod) return {};
  last_scene_ = p.time;
  json update{{"deletions", json::array()}, {"entities", json::array()}};
  for (const auto& [id, e] : scene_) update["entities"].push_back(entity(e));
  return write_json("/foxglove/scene", "foxglove.SceneUpdate", update.dump(), p.time);
}

}  // namespace cf::recorder
