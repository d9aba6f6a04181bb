#pragma once
// IDL <-> model conversions, in one place for every component. Positions travel as geodetic points in
// plans (Table I: global positions) and as ENU in state messages.
#include "cf/common/geodesy.hpp"
#include "cf/common/mission/plan.hpp"
#include "cf/common/mission/vehicle_timing.hpp"
#include "cf/components/topic_table.hpp"

namespace cf::convert {

msg::Vec3 to_msg(const Vec3& v);
Vec3 from_msg(const msg::Vec3& v);
msg::GeoPoint to_msg(const GeoPoint& g);
GeoPoint from_msg(const msg::GeoPoint& g);
msg::Quaternion to_msg(const Quat& q);
Quat from_msg(const msg::Quaternion& q);

msg::Plan to_msg(const DronePlan& plan);
DronePlan from_msg(const msg::Plan& plan);

msg::DroneState to_msg(const VehicleState& s, const LocalFrame& frame);
VehicleState from_msg(const msg::DroneState& s);

msg::ExecutorCommand to_msg(const ExecutorOrder& order, const std::string& drone_id, const GeoPoint& origin);
ExecutorOrder from_msg(const msg::ExecutorCommand& c);
msg::ExecutorStatus to_msg(const ExecutorReport& r, const std::string& drone_id, double stamp);
ExecutorReport from_msg(const msg::ExecutorStatus& s);

msg::ActionStatus to_msg(const ActionReport& a, std::uint32_t plan_revision, double stamp);
ActionReport from_msg(const msg::ActionStatus& m);

msg::SchedulerStatus to_msg(const SchedulerReport& r, double stamp);
SchedulerReport from_msg(const msg::SchedulerStatus& m);

msg::Alarm to_msg(const AlarmReport& a);
AlarmReport from_msg(const msg::Alarm& m);

msg::ActionKind to_msg(ActionKind k);
ActionKind from_msg(msg::ActionKind k);
msg::ActionState to_msg(ActionState s);
ActionState from_msg(msg::ActionState s);
msg::SchedulerState to_msg(SchedulerState s);
SchedulerState from_msg(msg::SchedulerState s);
msg::FlightState to_msg(FlightState s);
FlightState from_msg(msg::FlightState s);
msg::AvoidanceRole to_msg(AvoidanceRole r);
AvoidanceRole from_msg(msg::AvoidanceRole r);
msg::EventSource to_msg(EventSource s);
EventSource from_msg(msg::EventSource s);
msg::TargetSource to_msg(TargetSource s);
TargetSource from_msg(msg::TargetSource s);
msg::AlarmKind to_msg(AlarmKind k);
AlarmKind from_msg(msg::AlarmKind k);

msg::VehicleProfile to_msg(const VehicleTiming& t, const std::string& drone_id, const std::string& autopilot,
                           double stamp);
VehicleTiming from_msg(const msg::VehicleProfile& p);

// Validators for readers: empty string when the sample is well-formed, else the reason to drop it.
std::string check(const msg::Plan& plan);
std::string check(const msg::DroneState& s);
std::string check(const msg::SchedulerStatus& s);
std::string check(const msg::Event& e);
std::string check(const msg::VelocitySetpoint& s);
std::string check(const msg::VehicleCommand& c);
std::string check(const msg::VehicleRefusal& r);
std::string check(const msg::GimbalCommand& c);
std::string check(const msg::GimbalOverride& o);
std::string check(const msg::GimbalState& s);
std::string check(const msg::ExecutorCommand& c);
std::string check(const msg::Alarm& a);
std::string check(const msg::ConflictWarning& w);
std::string check(const msg::VehicleProfile& p);

}  // namespace cf::convert
