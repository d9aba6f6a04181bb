#include "cf/common/mavlink/ned.hpp"

#include <algorithm>
#include <cmath>

namespace cf::mavlink {
namespace {

// The same matrix takes ENU to NED and NED to ENU (x and y swapped, z negated), and FLU to FRD.
const Mat3& swap_enu_ned() {
  static const Mat3 m = (Mat3() << 0, 1, 0, 1, 0, 0, 0, 0, -1).finished();
  return m;
}
const Mat3& flip_flu_frd() {
  static const Mat3 m = Eigen::Vector3d(1, -1, -1).asDiagonal();
  return m;
}

}  // namespace

Vec3 enu_to_ned(const Vec3& v) {
  return {v.y(), v.x(), -v.z()};
}
Vec3 ned_to_enu(const Vec3& v) {
  return {v.y(), v.x(), -v.z()};
}

double yaw_enu_to_ned(double yaw) {
  return wrap_angle(kPi / 2 - yaw);
}
double yaw_ned_to_enu(double yaw) {
  return wrap_angle(kPi / 2 - yaw);
}

Quat attitude_ned_to_enu(const Quat& frd_to_ned) {
  // flu -> frd -> ned -> enu
  return Quat(swap_enu_ned() * frd_to_ned.toRotationMatrix() * flip_flu_frd()).normalized();
}

Quat attitude_enu_to_ned(const Quat& flu_to_enu) {
  // frd -> flu -> enu -> ned
  return Quat(swap_enu_ned() * flu_to_enu.toRotationMatrix() * flip_flu_frd()).normalized();
}

Mat3 relative_to_body(const Quat& body, const Mat3& camera) {
  return flip_flu_frd() * body.toRotationMatrix().transpose() * camera * flip_flu_frd();
}

Mat3 camera_of(const Quat& body, const Mat3& relative_frd) {
  return body.toRotationMatrix() * flip_flu_frd() * relative_frd * flip_flu_frd();
}

Vec3 euler_zyx(const Mat3& r) {
  return {std::atan2(r(2, 1), r(2, 2)), std::asin(std::clamp(-r(2, 0), -1.0, 1.0)), std::atan2(r(1, 0), r(0, 0))};
}

Mat3 from_euler_zyx(const Vec3& e) {
  return (Eigen::AngleAxisd(e.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(e.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(e.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

}  // namespace cf::mavlink
