#include "cf/ual/mavlink/fence_upload.hpp"

#include <cmath>

#include "cf/common/log.hpp"
#include "cf/common/mavlink/message.hpp"
#include "cf/common/mavlink/protocol.hpp"

namespace cf::ual {

namespace mav = cf::mavlink;

namespace {
constexpr std::uint32_t kMissionRequest = 40;
constexpr std::uint32_t kMissionRequestInt = 51;
constexpr std::uint32_t kMissionAck = 47;
}  // namespace

std::vector<FencePolygon> autopilot_fence(const std::vector<GeoPoint>& geofence, const std::vector<ZoneOutline>& zones,
                                          double ground, double full_height, std::vector<std::string>& skipped) {
  std::vector<FencePolygon> out;
  if (geofence.size() >= 3) out.push_back({true, geofence});
  for (std::size_t i = 0; i < zones.size(); ++i) {
    const auto& z = zones[i];
    if (z.polygon.size() < 3) continue;
    if (z.floor > ground + 0.5 || z.ceiling < full_height) {
      skipped.push_back(
          fmt::format("no-fly zone {} ({:.0f} to {:.0f} m above the origin: a fence polygon has no "
                      "altitudes, and the planner may fly over or under it)",
                      i + 1, z.floor, z.ceiling));
      continue;
    }
    out.push_back({false, z.polygon});
  }
  return out;
}

void FenceUpload::start(const std::vector<FencePolygon>& polygons, double now, Done done) {
  items_.clear();
  for (const auto& p : polygons) {
    for (const auto& v : p.vertices) {
      items_.push_back({p.inclusion ? mav::kCmdNavFencePolygonVertexInclusion : mav::kCmdNavFencePolygonVertexExclusion,
                        static_cast<int>(p.vertices.size()), v});
    }
  }
  done_ = std::move(done);
  tries_ = 0;
  send_count(now);
}

void FenceUpload::send_count(double now) {
  ++tries_;
  last_heard_ = now;
  auto f = mav::make_frame("MISSION_COUNT", {{"target_system", static_cast<double>(s_.target_system)},
                                             {"target_component", static_cast<double>(s_.target_component)},
                                             {"count", static_cast<double>(items_.size())},
                                             {"mission_type", mav::kMissionTypeFence}});
  if (f) sink_(*f);
}

void FenceUpload::send_item(std::size_t seq, double now) {
  last_heard_ = now;
  const Item& it = items_[seq];
  auto f = mav::make_frame("MISSION_ITEM_INT", {{"target_system", static_cast<double>(s_.target_system)},
                                                {"target_component", static_cast<double>(s_.target_component)},
                                                {"seq", static_cast<double>(seq)},
                                                {"frame", mav::kFrameGlobal},
                                                {"command", static_cast<double>(it.command)},
                                                {"param1", static_cast<double>(it.vertex_count)},
                                                {"x", std::round(it.vertex.lat * 1e7)},
                                                {"y", std::round(it.vertex.lon * 1e7)},
                                                {"autocontinue", 1},
                                                {"mission_type", mav::kMissionTypeFence}});
  if (f) sink_(*f);
}

void FenceUpload::on_message(const mav::Message& m, double now) {
  if (!busy() || static_cast<int>(m.get("mission_type")) != mav::kMissionTypeFence) return;
  // Either request is answered with the INT item: ArduPilot asks with MISSION_REQUEST and takes either
  // item; PX4 asks with it until it has had an INT item, then with MISSION_REQUEST_INT.
  if (m.id() == kMissionRequestInt || m.id() == kMissionRequest) {
    const auto seq = static_cast<std::size_t>(m.get("seq"));
    if (seq >= items_.size()) {
      finish(false, "the autopilot asked for item " + std::to_string(seq) + " of " + std::to_string(items_.size()));
      return;
    }
    send_item(seq, now);
  } else if (m.id() == kMissionAck) {
    const auto result = static_cast<std::uint8_t>(m.get("type"));
    finish(result == mav::kMissionAccepted, mav::mission_result_name(result));
  }
}

void FenceUpload::tick(double now) {
  if (!busy() || now - last_heard_ < s_.timeout) return;
  // Silent: start again (the protocol restarts from the count), or give up.
  if (tries_ > s_.retries) {
    finish(false, "no answer after " + std::to_string(tries_) + " tries");
    return;
  }
  send_count(now);
}

void FenceUpload::finish(bool accepted, const std::string& why) {
  Done done = std::move(done_);
  done_ = nullptr;
  if (done) done(accepted, why);
}

}  // namespace cf::ual
