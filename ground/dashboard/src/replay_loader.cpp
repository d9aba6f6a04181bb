#include "replay_loader.hpp"

#include <algorithm>
#include <string_view>
#include <vector>

#include "cf/common/mcap/mcap_reader.hpp"
#include "cf/components/convert.hpp"
#include "cf/components/raw_endpoints.hpp"
#include "cf/dashboard/replay_timeline.hpp"
#include "view_feed.hpp"

namespace cf::dashboard {
namespace {

struct Logged {
  std::uint64_t log_time = 0;
  std::string type;
  std::string topic;
  SerializedBytes bytes;
};

// The live page's fleet topics, by the DDS topic a channel ends with (channels are /TOPIC or
// /DRONE/TOPIC); flown plans and on-board states are of the same types but not what the page shows.
bool shown(std::string_view topic) {
  for (const std::string_view t :
       {"cinefleet/mission_status", "cinefleet/fleet_state", "cinefleet/scheduler_status", "cinefleet/action_status",
        "cinefleet/plan", "cinefleet/event", "cinefleet/alarm", "cinefleet/ground_alarm", "cinefleet/target_estimate",
        "cinefleet/conflict_warning", "cinefleet/gimbal_override", "cinefleet/mission_edit", "cinefleet/mission_log"}) {
    if (topic.size() > t.size() && topic.ends_with(t) && topic[topic.size() - t.size() - 1] == '/') return true;
  }
  return false;
}

class Player {
 public:
  Player(ReplayTimeline& timeline, std::string mission_id) : timeline_(timeline), mission_id_(std::move(mission_id)) {}

  // False when the sample could not be decoded.
  bool play(const Logged& s) {
    if (s.type == "cinefleet::msg::MissionStatus") {
      return take<msg::MissionStatus>(s, [&](const auto& m) {
        other_mission_ = m.mission_id() != mission_id_ ? m.mission_id() : other_mission_;
        return m.mission_id() == mission_id_;
      });
    }
    if (s.type == "cinefleet::msg::DroneState") return take<msg::DroneState>(s);
    if (s.type == "cinefleet::msg::SchedulerStatus") return take<msg::SchedulerStatus>(s);
    if (s.type == "cinefleet::msg::ActionStatus") return take<msg::ActionStatus>(s);
    if (s.type == "cinefleet::msg::Plan")
      return take<msg::Plan>(s, [&](const auto& m) { return m.mission_id() == mission_id_; });
    if (s.type == "cinefleet::msg::Event")
      return take<msg::Event>(s, [&](const auto& m) { return m.mission_id() == mission_id_; });
    if (s.type == "cinefleet::msg::Alarm") return take<msg::Alarm>(s);
    if (s.type == "cinefleet::msg::TargetEstimate") return take<msg::TargetEstimate>(s);
    if (s.type == "cinefleet::msg::ConflictWarning") return take<msg::ConflictWarning>(s);
    if (s.type == "cinefleet::msg::GimbalOverride") return take<msg::GimbalOverride>(s);
    if (s.type == "cinefleet::msg::MissionLog")
      return take<msg::MissionLog>(s, [&](const auto& m) { return m.mission_id() == mission_id_; });
    if (s.type == "cinefleet::msg::MissionEdit")
      return take<msg::MissionEdit>(s, [&](const auto& m) { return m.mission_id() == mission_id_; });
    return true;
  }
  [[nodiscard]] const std::string& other_mission() const { return other_mission_; }

 private:
  template <typename Msg>
  static double stamp_of(const Msg& m) {
    if constexpr (std::is_same_v<Msg, msg::Event>) {
      return m.time();
    } else {
      return m.stamp();
    }
  }
  template <typename Msg, typename Wanted = bool (*)(const Msg&)>
  bool take(
      const Logged& s, Wanted wanted = [](const Msg&) { return true; }) {
    Msg m;
    if (!decode_raw(s.bytes, m)) return false;
    if constexpr (requires { convert::check(m); }) {
      if (!convert::check(m).empty()) return false;
    }
    if (!wanted(m)) return true;
    timeline_.at(stamp_of(m));
    feed(timeline_.view(), m);
    return true;
  }

  ReplayTimeline& timeline_;
  std::string mission_id_;
  std::string other_mission_;
};

}  // namespace

Result<nlohmann::json> replay_document(const std::string& mcap_file, const Mission& mission) {
  auto reader = mcap::Reader::open(mcap_file);
  if (!reader) return reader.error();
  std::vector<Logged> logged;
  const auto scan = reader->scan([&](const mcap::Schema*, const mcap::Channel& c, const mcap::MessageView& m) {
    const auto type = c.metadata.find("dds_type");
    if (type == c.metadata.end() || !shown(c.topic)) return;
    logged.push_back({m.log_time, type->second, c.topic, SerializedBytes(m.data.begin(), m.data.end())});
  });
  if (!scan.stopped.empty() && scan.messages == 0) return make_error(mcap_file + ": " + scan.stopped);
  std::stable_sort(logged.begin(), logged.end(),
                   [](const Logged& a, const Logged& b) { return a.log_time < b.log_time; });
  ReplayTimeline timeline(mission);
  Player player(timeline, mission.id);
  std::uint64_t undecodable = 0;
  for (const auto& s : logged) undecodable += player.play(s) ? 0 : 1;
  auto doc = timeline.document();
  if (doc["keyframes"].empty()) {
    if (!player.other_mission().empty())
      return make_error(mcap_file + " is a recording of mission '" + player.other_mission() + "', not of '" +
                        mission.id + "'");
    return make_error(mcap_file + ": no sample of mission '" + mission.id + "' in it");
  }
  doc["file"] = mcap_file;
  doc["samples"] = logged.size();
  doc["undecodable"] = undecodable;
  if (!scan.stopped.empty()) doc["stopped"] = scan.stopped;
  return doc;
}

}  // namespace cf::dashboard
