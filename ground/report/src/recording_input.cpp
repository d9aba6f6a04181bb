#include "recording_input.hpp"

#include <algorithm>
#include <map>

#include "cf/common/mcap/mcap_reader.hpp"
#include "cf/components/convert.hpp"
#include "cf/components/raw_endpoints.hpp"

namespace cf::report {
namespace {

// The latest sample before `t` of a drone's stream kept by time (the gimbal's attitude, the camera's state).
template <typename T>
const T* latest_before(const std::vector<std::pair<double, T>>& v, double t) {
  const auto it = std::upper_bound(v.begin(), v.end(), t, [](double x, const auto& s) { return x < s.first; });
  return it == v.begin() ? nullptr : &(it - 1)->second;
}

struct Streams {
  std::uint32_t log_revision = 0;
  std::string log_document;
  std::map<std::string, std::vector<DroneSample>> truth_drones, onboard_states, fleet_states;
  std::map<std::string, std::vector<TargetSample>> truth_targets;
  std::map<std::string, std::vector<std::pair<double, std::pair<Quat, Vec3>>>> gimbals;
  std::map<std::string, std::vector<std::pair<double, std::pair<bool, std::string>>>> cameras;
  std::map<std::string, std::vector<TargetSample>> target_fixes;
  // (wall ns, mission s) of the first and last mission status: the run's clock rate and durations.
  std::optional<std::pair<std::uint64_t, double>> first_status, last_status;
  std::uint64_t undecodable = 0;
};

DroneSample from_state(const msg::DroneState& m) {
  DroneSample s;
  s.t = m.stamp();
  s.p = convert::from_msg(m.position());
  s.v = convert::from_msg(m.velocity());
  s.yaw = m.yaw();
  s.battery = m.battery();
  s.flight_state = to_string(convert::from_msg(m.flight_state()));
  return s;
}

struct RecordedMessage {
  std::string_view channel_topic;
  std::uint64_t log_time = 0;
  std::span<const std::uint8_t> data;
};

void take(Streams& st, const std::string& type, const RecordedMessage& view) {
  const SerializedBytes bytes(view.data.begin(), view.data.end());
  const auto decode = [&](auto& m) {
    if (decode_raw(bytes, m)) return true;
    ++st.undecodable;
    return false;
  };
  if (type == "cinefleet::msg::MissionLog") {
    msg::MissionLog m;
    if (decode(m) && m.revision() >= st.log_revision) {
      st.log_revision = m.revision();
      st.log_document = m.document();
    }
  } else if (type == "cinefleet::msg::DroneTruth") {
    msg::DroneTruth m;
    if (!decode(m)) return;
    DroneSample s;
    s.t = m.stamp();
    s.p = convert::from_msg(m.position());
    s.v = convert::from_msg(m.velocity());
    s.a = convert::from_msg(m.acceleration());
    s.yaw = m.yaw();
    s.battery = m.battery();
    s.flight_state = to_string(convert::from_msg(m.flight_state()));
    s.camera = convert::from_msg(m.camera()).normalized();
    s.gimbal_rate = convert::from_msg(m.gimbal_rate());
    s.recording = m.recording();
    st.truth_drones[m.drone_id()].push_back(s);
  } else if (type == "cinefleet::msg::TargetTruth") {
    msg::TargetTruth m;
    if (decode(m))
      st.truth_targets[m.target_id()].push_back(
          {m.stamp(), convert::from_msg(m.position()), convert::from_msg(m.velocity())});
  } else if (type == "cinefleet::msg::DroneState") {
    msg::DroneState m;
    if (!decode(m)) return;
    (view.channel_topic.ends_with("/onboard/vehicle_state") ? st.onboard_states : st.fleet_states)[m.drone_id()]
        .push_back(from_state(m));
  } else if (type == "cinefleet::msg::GimbalState") {
    msg::GimbalState m;
    if (decode(m))
      st.gimbals[m.drone_id()].push_back(
          {m.stamp(), {convert::from_msg(m.attitude()).normalized(), convert::from_msg(m.rate())}});
  } else if (type == "cinefleet::msg::CameraState") {
    msg::CameraState m;
    if (decode(m)) st.cameras[m.drone_id()].push_back({m.stamp(), {m.recording(), m.problem()}});
  } else if (type == "cinefleet::msg::TargetMeasurement") {
    msg::TargetMeasurement m;
    if (decode(m))
      st.target_fixes[m.target_id()].push_back(
          {m.stamp(), convert::from_msg(m.position()), m.has_velocity() ? convert::from_msg(m.velocity()) : Vec3()});
  } else if (type == "cinefleet::msg::MissionStatus") {
    msg::MissionStatus m;
    if (!decode(m)) return;
    if (!st.first_status) st.first_status.emplace(view.log_time, m.stamp());
    st.last_status.emplace(view.log_time, m.stamp());
  }
}

template <typename Sample>
void by_time(std::map<std::string, std::vector<Sample>>& streams) {
  for (auto& [id, v] : streams) {
    std::stable_sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.t < b.t; });
    // A sample heard twice (two readers' partitions, a repeated reliable sample) counts once.
    v.erase(std::unique(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.t == b.t; }), v.end());
  }
}

// Paths from the drones' own states: accelerations by differences, the camera and its recording from
// the gimbal's and camera's latest states.
std::map<std::string, std::vector<DroneSample>> estimated_paths(Streams& st) {
  auto& states = st.onboard_states.empty() ? st.fleet_states : st.onboard_states;
  by_time(states);
  for (auto& [id, g] : st.gimbals)
    std::stable_sort(g.begin(), g.end(), [](auto& a, auto& b) { return a.first < b.first; });
  for (auto& [id, c] : st.cameras)
    std::stable_sort(c.begin(), c.end(), [](auto& a, auto& b) { return a.first < b.first; });
  for (auto& [id, v] : states) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i > 0 && v[i].t > v[i - 1].t) v[i].a = (v[i].v - v[i - 1].v) / (v[i].t - v[i - 1].t);
      if (const auto* g = latest_before(st.gimbals[id], v[i].t)) {
        v[i].camera = g->first;
        v[i].gimbal_rate = g->second;
      }
      if (const auto* c = latest_before(st.cameras[id], v[i].t)) {
        v[i].recording = c->first;
        v[i].camera_problem = c->second;
      }
    }
  }
  return states;
}

}  // namespace

Result<RecordedRun> read_recorded_run(const std::string& mcap_file, PathSource source) {
  auto reader = mcap::Reader::open(mcap_file);
  if (!reader) return reader.error();
  Streams st;
  const auto scan = reader->scan([&](const mcap::Schema*, const mcap::Channel& c, const mcap::MessageView& m) {
    const auto type = c.metadata.find("dds_type");
    if (type == c.metadata.end()) return;  // a derived channel
    take(st, type->second, {c.topic, m.log_time, m.data});
  });
  if (!scan.stopped.empty() && scan.messages == 0) return make_error(mcap_file + ": " + scan.stopped);
  if (st.log_document.empty())
    return make_error(mcap_file +
                      ": no mission log in the recording (cinefleet/mission_log: was the ground's "
                      "mission controller on the recorded domain?)");
  RecordedRun run;
  run.log = nlohmann::json::parse(st.log_document, nullptr, false);
  if (run.log.is_discarded())
    return make_error(mcap_file + ": the mission log of revision " + std::to_string(st.log_revision) + " is not JSON");
  if (source == PathSource::Truth && st.truth_drones.empty())
    return make_error(mcap_file + ": no ground truth in the recording (sim/drone_truth)");
  run.ground_truth = source != PathSource::Telemetry && !st.truth_drones.empty();
  if (run.ground_truth) {
    by_time(st.truth_drones);
    run.truth.drones = std::move(st.truth_drones);
    run.truth.measured_from = truth_sources("sim/drone_truth, sim/target_truth");
  } else {
    run.truth.drones = estimated_paths(st);
    run.truth.measured_from = telemetry_sources(!st.onboard_states.empty());
  }
  if (!st.truth_targets.empty()) {
    by_time(st.truth_targets);
    run.truth.targets = std::move(st.truth_targets);
  } else {
    by_time(st.target_fixes);
    run.truth.targets = std::move(st.target_fixes);
    run.truth.measured_from.targets = "their GPS devices' fixes (cinefleet/target_measurement)";
  }
  run.paths_from = run.truth.measured_from.position;
  if (st.first_status && st.last_status && st.last_status->first > st.first_status->first) {
    const double wall = static_cast<double>(st.last_status->first - st.first_status->first) * 1e-9;
    run.info.speed = std::round(100.0 * (st.last_status->second - st.first_status->second) / wall) / 100.0;
    run.info.wall_seconds = wall;
    run.info.mission_seconds = st.last_status->second;
  }
  run.info.final_state = run.log.value("state", "");
  run.info.ground_truth = run.ground_truth;
  run.info.paths_from = run.paths_from;
  run.undecodable = st.undecodable;
  if (!scan.stopped.empty()) run.paths_from += "; the recording stops early: " + scan.stopped;
  return run;
}

}  // namespace cf::report
