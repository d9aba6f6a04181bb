#pragma once
// The fleet's samples into the page's view: one function per topic, used by the live readers and by a
// recording played back (replay_loader), so a replay shows what the live page showed.
#include "cf/components/topic_table.hpp"
#include "cf/dashboard/fleet_view.hpp"

namespace cf::dashboard {

const char* mission_state_name(msg::MissionState s);

void feed(FleetView& v, const msg::MissionStatus& m);
void feed(FleetView& v, const msg::DroneState& m);
void feed(FleetView& v, const msg::SchedulerStatus& m);
void feed(FleetView& v, const msg::ActionStatus& m);
void feed(FleetView& v, const msg::Plan& m);
void feed(FleetView& v, const msg::Event& m);
void feed(FleetView& v, const msg::Alarm& m);
void feed(FleetView& v, const msg::TargetEstimate& m);
void feed(FleetView& v, const msg::ConflictWarning& m);
// The mission controller's log: its contingencies (a document that is not JSON is ignored).
void feed(FleetView& v, const msg::MissionLog& m);
// A recorded hold of a gimbal (the live view keeps the dashboard's own holds instead).
void feed(FleetView& v, const msg::GimbalOverride& m);
// A recorded take-out (the live view keeps the dashboard's own).
void feed(FleetView& v, const msg::MissionEdit& m);

}  // namespace cf::dashboard
