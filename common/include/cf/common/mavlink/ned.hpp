#pragma once
// cinefleet works in ENU (x east, y north, z up; yaw from east, anticlockwise; bodies forward-left-up),
// MAVLink autopilots in NED (x north, y east, z down; yaw from north, clockwise; bodies
// forward-right-down). Every conversion between the two is here, and nowhere else.
#include "cf/common/geometry.hpp"

namespace cf::mavlink {

// Positions, velocities and accelerations (the same swap both ways).
Vec3 enu_to_ned(const Vec3& v);
Vec3 ned_to_enu(const Vec3& v);
// Headings, radians, wrapped to (-pi, pi].
double yaw_enu_to_ned(double yaw);
double yaw_ned_to_enu(double yaw);
// Attitudes: body FRD to NED (ATTITUDE_QUATERNION, GIMBAL_DEVICE_ATTITUDE_STATUS) <-> body FLU to ENU.
Quat attitude_ned_to_enu(const Quat& frd_to_ned);
Quat attitude_enu_to_ned(const Quat& flu_to_enu);
// A camera's attitude relative to its body's (both FLU to ENU) as MAVLink gives a gimbal's joints
// (camera FRD to body FRD), and back.
Mat3 relative_to_body(const Quat& body, const Mat3& camera);
Mat3 camera_of(const Quat& body, const Mat3& relative_frd);
// Aeronautical Euler angles (roll, pitch, yaw: Z-Y-X) of a rotation, and the rotation of such angles:
// how autopilots state attitudes and gimbal angles.
Vec3 euler_zyx(const Mat3& r);
Mat3 from_euler_zyx(const Vec3& roll_pitch_yaw);

}  // namespace cf::mavlink
