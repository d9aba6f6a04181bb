#include "cf/common/mission/plan.hpp"

namespace cf {

const char* to_string(ActionKind k) {
  switch (k) {
    case ActionKind::TakeOff:
      return "take-off";
    case ActionKind::Land:
      return "land";
    case ActionKind::GoTo:
      return "go-to";
    case ActionKind::Shoot:
      return "shoot";
  }
  return "?";
}

const char* to_string(ActionState s) {
  switch (s) {
    case ActionState::Pending:
      return "pending";
    case ActionState::Running:
      return "running";
    case ActionState::WaitingEvent:
      return "waiting-event";
    case ActionState::Done:
      return "done";
    case ActionState::Failed:
      return "failed";
    case ActionState::Cancelled:
      return "cancelled";
  }
  return "?";
}

const char* to_string(AlarmKind k) {
  switch (k) {
    case AlarmKind::LowBattery:
      return "low-battery";
    case AlarmKind::GpsLoss:
      return "gps-loss";
    case AlarmKind::LinkLoss:
      return "link-loss";
    case AlarmKind::NonFinite:
      return "non-finite";
    case AlarmKind::Operator:
      return "operator";
    case AlarmKind::Other:
      return "other";
    case AlarmKind::Autopilot:
      return "autopilot";
  }
  return "?";
}

const char* to_string(SchedulerState s) {
  switch (s) {
    case SchedulerState::Idle:
      return "idle";
    case SchedulerState::Running:
      return "running";
    case SchedulerState::Completed:
      return "completed";
    case SchedulerState::Rejected:
      return "rejected";
    case SchedulerState::Emergency:
      return "emergency";
  }
  return "?";
}

const char* to_string(FlightState s) {
  switch (s) {
    case FlightState::LandedDisarmed:
      return "landed-disarmed";
    case FlightState::LandedArmed:
      return "landed-armed";
    case FlightState::TakingOff:
      return "taking-off";
    case FlightState::FlyingAuto:
      return "flying-auto";
    case FlightState::Landing:
      return "landing";
    case FlightState::Emergency:
      return "emergency";
  }
  return "?";
}

const char* to_string(AvoidanceRole r) {
  switch (r) {
    case AvoidanceRole::Idle:
      return "idle";
    case AvoidanceRole::Transit:
      return "transit";
    case AvoidanceRole::Waiting:
      return "waiting";
    case AvoidanceRole::Shooting:
      return "shooting";
  }
  return "?";
}

}  // namespace cf
