#pragma once
// Optimal reciprocal collision avoidance in 3-D (van den Berg et al., "Reciprocal n-body collision
// avoidance", 2011): each neighbour turns into a half-space of allowed velocities, and the new velocity
// is the one closest to the preferred velocity inside all of them and the speed sphere.
#include <optional>
#include <vector>

#include "cf/common/geometry.hpp"

namespace cf::avoidance {

// The velocities v with (v - point) . normal >= 0 are allowed.
struct OrcaPlane {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitX();
};

struct OrcaNeighbour {
  Vec3 relative_position = Vec3::Zero();  // neighbour minus own, at the same instant
  Vec3 neighbour_velocity = Vec3::Zero();
  double combined_radius = 0.0;  // the distance the two must keep
  double responsibility = 0.5;   // share of the avoidance this drone takes (1: the other does not avoid)
};

struct OrcaSettings {
  double time_horizon = 6.0;  // s: conflicts further ahead than this do not constrain the velocity
  double time_step = 0.1;     // s: how fast an overlap (already too close) is to be resolved
  // Ties: when the relative velocity points (nearly) at the neighbour, every side is as good as the other
  // and two drones seeing slightly different states could pick mirrored sides forever. The side is
  // chosen as if the relative velocity also had this much speed to the right of the line between them;
  // both drones of a pair then pass each other on their right, like ships.
  double tie_break_speed = 0.5;  // m/s
};

// The half-space for one neighbour, given this drone's velocity.
OrcaPlane orca_plane(const OrcaNeighbour& n, const Vec3& velocity, const OrcaSettings& s);

// The velocity closest to `preferred` that satisfies every plane and |v| <= max_speed. When the planes
// leave no room, the velocity that violates the worst of them least (the safest there is).
Vec3 solve_velocity(const std::vector<OrcaPlane>& planes, const Vec3& preferred, double max_speed);

// The unit vector to the right of `direction` in the horizontal plane (a vertical direction: east).
Vec3 right_of(const Vec3& direction);

}  // namespace cf::avoidance
