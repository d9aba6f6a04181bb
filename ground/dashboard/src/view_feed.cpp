#include "view_feed.hpp"

#include <algorithm>
#include <cmath>

#include "cf/components/convert.hpp"

namespace cf::dashboard {

const char* mission_state_name(msg::MissionState s) {
  switch (s) {
    case msg::MISSION_LOADING:
      return "loading";
    case msg::MISSION_PLANNED:
      return "planned";
    case msg::MISSION_RUNNING:
      return "running";
    case msg::MISSION_COMPLETED:
      return "completed";
    case msg::MISSION_FAILED:
      return "failed";
  }
  return "unknown";
}

void feed(FleetView& v, const msg::MissionStatus& m) {
  v.on_mission(mission_state_name(m.state()), m.message(), m.stamp());
}

void feed(FleetView& v, const msg::DroneState& m) {
  v.on_drone_state(convert::from_msg(m));
}

void feed(FleetView& v, const msg::SchedulerStatus& m) {
  v.on_scheduler(convert::from_msg(m));
}

void feed(FleetView& v, const msg::ActionStatus& m) {
  v.on_action(convert::from_msg(m));
}

void feed(FleetView& v, const msg::Plan& m) {
  v.on_plan(convert::from_msg(m));
}

void feed(FleetView& v, const msg::Event& m) {
  v.on_event({m.event_id(), m.time(), convert::from_msg(m.source())});
}

void feed(FleetView& v, const msg::Alarm& m) {
  v.on_alarm(convert::from_msg(m));
}

void feed(FleetView& v, const msg::TargetEstimate& m) {
  TargetEstimateView t;
  t.target = m.target_id();
  t.estimator = m.estimator_drone();
  t.position = convert::from_msg(m.position());
  t.velocity = convert::from_msg(m.velocity());
  t.sigma = std::sqrt(std::max(0.0, 0.5 * (m.covariance()[0][0] + m.covariance()[1][1])));
  t.stale = m.stale();
  t.stamp = m.stamp();
  v.on_target(t);
}

void feed(FleetView& v, const msg::ConflictWarning& m) {
  v.on_conflict({m.drone_id(), m.other_drone(), m.active(), m.enforced(), m.distance(), m.stamp()});
}

void feed(FleetView& v, const msg::MissionLog& m) {
  const auto doc = nlohmann::json::parse(m.document(), nullptr, false);
  if (doc.is_object()) v.on_contingencies(doc.value("contingencies", nlohmann::json::array()));
}

void feed(FleetView& v, const msg::GimbalOverride& m) {
  const HandView* held = v.hand(m.drone_id());
  if (!m.taken()) {
    if (held != nullptr) v.on_hand(m.drone_id(), std::nullopt);
    return;
  }
  if (held == nullptr || held->zoom != m.zoom() || held->autofocus != m.autofocus())
    v.on_hand(m.drone_id(), HandView{m.who(), held ? held->since : m.stamp(), m.zoom(), m.autofocus()});
}

void feed(FleetView& v, const msg::MissionEdit& m) {
  const std::string kind = m.kind() == msg::EDIT_TAKE_OUT_DRONE ? "drone" : "shot";
  if (v.why_not_taken_out(kind, m.id()).find("taken out already") == std::string::npos)
    v.on_taken_out(kind, m.id(), m.requester(), m.stamp());
}

}  // namespace cf::dashboard
