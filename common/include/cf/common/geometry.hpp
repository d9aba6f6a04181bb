#pragma once
// Small geometry helpers on Eigen types. Angles in radians unless a name says _deg.
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <vector>

namespace cf {

using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

constexpr double kPi = std::numbers::pi;
constexpr double deg2rad(double deg) {
  return deg * kPi / 180.0;
}
constexpr double rad2deg(double rad) {
  return rad * 180.0 / kPi;
}

// Wraps an angle to (-pi, pi].
double wrap_angle(double a);

bool all_finite(const Vec3& v);

// Rotation about z by yaw (CCW from east).
Mat3 yaw_rotation(double yaw);

// Camera/body orientation whose x axis is `direction` and whose y axis is horizontal (level horizon).
// Within kNadirCone of the vertical the azimuth of the line of sight is noise (a target right below):
// there the y axis turns continuously towards that of `fallback_yaw`, which it equals on the vertical.
constexpr double kNadirCone = deg2rad(10.0);
Mat3 level_look_rotation(const Vec3& direction, double fallback_yaw);

// Pan (heading of the optical axis, CCW from east) and tilt (below the horizon, beyond 90 deg when the
// camera looks down and back over the top) of a camera rotation (x optical axis, y left, z up). The
// heading comes from the horizontal parts of both x and z, so it stays defined at the nadir
// (for tilts in (-45, 135) deg, which covers every gimbal here).
struct PanTilt {
  double pan = 0.0;
  double tilt = 0.0;
};
PanTilt pan_tilt_of(const Mat3& camera);
// The level camera rotation Rz(pan) Ry(tilt).
Mat3 pan_tilt_rotation(const PanTilt& pt);

// Unit direction from a heading (CCW from east) and a tilt below the horizon.
Vec3 direction_from_pan_tilt(double heading, double tilt);

// vee of the skew-symmetric part of R: sin(angle) * axis of the rotation R.
Vec3 skew_vee(const Mat3& r);

double angle_between(const Vec3& a, const Vec3& b);

// Point in polygon on the horizontal plane (x, y of the vertices).
bool inside_polygon(const std::vector<Vec3>& polygon, const Vec2& p);

struct ClosestApproach {
  double time = 0.0;      // s from now, within [0, horizon]
  double distance = 0.0;  // m
};
// Where two points moving at constant velocity come closest, within [0, horizon].
ClosestApproach closest_approach(const Vec3& relative_position, const Vec3& relative_velocity, double horizon);

}  // namespace cf
