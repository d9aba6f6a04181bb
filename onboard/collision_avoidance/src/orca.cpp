#include "cf/collision_avoidance/orca.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace cf::avoidance {
namespace {

constexpr double kEps = 1e-9;

struct Line {
  Vec3 point = Vec3::Zero();
  Vec3 direction = Vec3::UnitX();
};

bool violates(const OrcaPlane& plane, const Vec3& v) {
  return plane.normal.dot(plane.point - v) > 0.0;
}

// On a line: the point closest to `preferred` (or furthest along it, when `direction_only`) that keeps
// planes [0, count) and the speed sphere.
bool solve_on_line(const std::vector<OrcaPlane>& planes, std::size_t count, const Line& line, double max_speed,
                   const Vec3& preferred, bool direction_only, Vec3& result) {
  const double along = line.point.dot(line.direction);
  const double discriminant = along * along + max_speed * max_speed - line.point.squaredNorm();
  if (discriminant < 0.0) return false;  // the speed sphere misses the line
  const double root = std::sqrt(discriminant);
  double t_low = -along - root;
  double t_high = -along + root;
  for (std::size_t i = 0; i < count; ++i) {
    const double numerator = (planes[i].point - line.point).dot(planes[i].normal);
    const double denominator = line.direction.dot(planes[i].normal);
    if (denominator * denominator <= kEps) {
      if (numerator > 0.0) return false;  // parallel and on the wrong side
      continue;
    }
    const double t = numerator / denominator;
    if (denominator >= 0.0) {
      t_low = std::max(t_low, t);
    } else {
      t_high = std::min(t_high, t);
    }
    if (t_low > t_high) return false;
  }
  double t = 0.0;
  if (direction_only) {
    t = preferred.dot(line.direction) > 0.0 ? t_high : t_low;
  } else {
    t = std::clamp(line.direction.dot(preferred - line.point), t_low, t_high);
  }
  result = line.point + t * line.direction;
  return true;
}

// On plane `index`: the best point that also keeps planes [0, index).
bool solve_on_plane(const std::vector<OrcaPlane>& planes, std::size_t index, double max_speed, const Vec3& preferred,
                    bool direction_only, Vec3& result) {
  const OrcaPlane& plane = planes[index];
  const double offset = plane.point.dot(plane.normal);
  const double radius_sq = max_speed * max_speed;
  if (offset * offset > radius_sq) return false;  // the speed sphere misses the plane
  const double disc_radius_sq = radius_sq - offset * offset;
  const Vec3 centre = offset * plane.normal;
  if (direction_only) {
    const Vec3 in_plane = preferred - preferred.dot(plane.normal) * plane.normal;
    const double length_sq = in_plane.squaredNorm();
    result = length_sq <= kEps ? centre : Vec3(centre + std::sqrt(disc_radius_sq / length_sq) * in_plane);
  } else {
    result = preferred + (plane.point - preferred).dot(plane.normal) * plane.normal;
    if (result.squaredNorm() > radius_sq) {
      const Vec3 from_centre = result - centre;
      result = centre + std::sqrt(disc_radius_sq / from_centre.squaredNorm()) * from_centre;
    }
  }
  for (std::size_t i = 0; i < index; ++i) {
    if (!violates(planes[i], result)) continue;
    const Vec3 cross = planes[i].normal.cross(plane.normal);
    if (cross.squaredNorm() <= kEps) return false;  // parallel planes that exclude each other
    Line line;
    line.direction = cross.normalized();
    const Vec3 line_normal = line.direction.cross(plane.normal);
    line.point =
        plane.point +
        ((planes[i].point - plane.point).dot(planes[i].normal) / line_normal.dot(planes[i].normal)) * line_normal;
    if (!solve_on_line(planes, i, line, max_speed, preferred, direction_only, result)) return false;
  }
  return true;
}

// Incremental LP over all planes; returns the index of the first plane it could not satisfy (size()
// when all hold).
std::size_t solve_all(const std::vector<OrcaPlane>& planes, double max_speed, const Vec3& preferred,
                      bool direction_only, Vec3& result) {
  if (direction_only) {
    result = preferred * max_speed;
  } else if (preferred.squaredNorm() > max_speed * max_speed) {
    result = preferred.normalized() * max_speed;
  } else {
    result = preferred;
  }
  for (std::size_t i = 0; i < planes.size(); ++i) {
    if (!violates(planes[i], result)) continue;
    const Vec3 before = result;
    if (!solve_on_plane(planes, i, max_speed, preferred, direction_only, result)) {
      result = before;
      return i;
    }
  }
  return planes.size();
}

// No velocity keeps every plane: minimise the largest violation instead (a 4-D problem solved as a
// sequence of 3-D ones on the planes projected onto each violated one).
void least_violation(const std::vector<OrcaPlane>& planes, std::size_t first, double max_speed, Vec3& result) {
  double worst = 0.0;
  for (std::size_t i = first; i < planes.size(); ++i) {
    if (planes[i].normal.dot(planes[i].point - result) <= worst) continue;
    std::vector<OrcaPlane> projected;
    projected.reserve(i);
    for (std::size_t j = 0; j < i; ++j) {
      OrcaPlane p;
      const Vec3 cross = planes[j].normal.cross(planes[i].normal);
      if (cross.squaredNorm() <= kEps) {
        if (planes[i].normal.dot(planes[j].normal) > 0.0) continue;  // same direction: nothing new
        p.point = 0.5 * (planes[i].point + planes[j].point);
      } else {
        const Vec3 line_normal = cross.cross(planes[i].normal);
        p.point = planes[i].point +
                  ((planes[j].point - planes[i].point).dot(planes[j].normal) / line_normal.dot(planes[j].normal)) *
                      line_normal;
      }
      p.normal = (planes[j].normal - planes[i].normal).normalized();
      projected.push_back(p);
    }
    const Vec3 before = result;
    if (solve_all(projected, max_speed, planes[i].normal, true, result) < projected.size()) {
      result = before;  // rounding only: the projected problem always has a solution
    }
    worst = planes[i].normal.dot(planes[i].point - result);
  }
}

}  // namespace

Vec3 right_of(const Vec3& direction) {
  const Vec3 right(direction.y(), -direction.x(), 0.0);
  if (right.norm() > 1e-9) return right.normalized();
  // Straight above or below: east for the lower drone, west for the upper, still a mirror pair.
  return direction.z() >= 0.0 ? Vec3::UnitX() : Vec3(-Vec3::UnitX());
}

OrcaPlane orca_plane(const OrcaNeighbour& n, const Vec3& velocity, const OrcaSettings& s) {
  const Vec3& p = n.relative_position;
  const Vec3 v_rel = velocity - n.neighbour_velocity;
  const double r = n.combined_radius;
  const double dist_sq = p.squaredNorm();
  Vec3 normal = Vec3::UnitX();
  Vec3 boundary = Vec3::Zero();  // a point of the velocity obstacle's boundary on the plane through it
  if (dist_sq > r * r) {
    const double inv_tau = 1.0 / s.time_horizon;
    const Vec3 biased = v_rel + s.tie_break_speed * right_of(p);
    const Vec3 w = biased - inv_tau * p;  // from the centre of the cut-off sphere
    const double w_dot_p = w.dot(p);
    if (w_dot_p < 0.0 && w_dot_p * w_dot_p > r * r * w.squaredNorm()) {
      // Nearest to the cut-off sphere: the conflict is further away than the horizon allows for.
      normal = w.normalized();
      boundary = inv_tau * p + r * inv_tau * normal;
    } else {
      // Nearest to a leg of the cone; the plane tangent to it there passes through the apex (0).
      const double dist = std::sqrt(dist_sq);
      const Vec3 axis = p / dist;
      Vec3 side = biased - biased.dot(axis) * axis;
      if (side.norm() < 1e-9) side = right_of(p);
      const double sin_half = r / dist;
      const double cos_half = std::sqrt(1.0 - sin_half * sin_half);
      normal = -sin_half * axis + cos_half * side.normalized();
    }
  } else {
    // Already closer than the radius: get apart within one time step.
    const double inv_step = 1.0 / s.time_step;
    const Vec3 w = v_rel - inv_step * p;
    normal = w.norm() > 1e-9 ? Vec3(w.normalized()) : (p.norm() > 1e-9 ? Vec3(-p.normalized()) : Vec3::UnitX());
    boundary = inv_step * p + r * inv_step * normal;
  }
  const Vec3 u = (boundary - v_rel).dot(normal) * normal;
  return OrcaPlane{velocity + n.responsibility * u, normal};
}

Vec3 solve_velocity(const std::vector<OrcaPlane>& planes, const Vec3& preferred, double max_speed) {
  Vec3 result = Vec3::Zero();
  const std::size_t failed = solve_all(planes, max_speed, preferred, false, result);
  if (failed < planes.size()) least_violation(planes, failed, max_speed, result);
  return result;
}

}  // namespace cf::avoidance
