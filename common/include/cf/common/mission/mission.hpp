#pragma once
// The mission model: what a mission file (../docs/mission-format.md) says, with every position resolved
// to local ENU at the mission origin. Angles in shot parameters stay in degrees as in the file.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cf/common/geodesy.hpp"
#include "cf/common/geometry.hpp"

namespace cf {

enum class ShotType { Static, FlyThrough, Elevator, Chase, Lead, Flyby, Lateral, Establish, Orbit };
enum class Framing { ExtremeLong, VeryLong, Long, Medium, MediumCloseUp, CloseUp, OverTheShoulder };
enum class RtMode { VirtualTraj, VirtualPath, ActualTarget };
enum class StType { None, Virtual, Real };
enum class TargetSource { Gps, Visual, GpsVisual };

// Table II of the paper; degrees and deg/s; unused fields are 0.
struct ShotParams {
  double pan_s = 0, tilt_s = 0, pan_e = 0, tilt_e = 0;
  double z_0 = 0, z_s = 0, z_e = 0;
  double x_s = 0, x_e = 0, y_0 = 0;
  double r_0 = 0, azimuth_s = 0, angular_speed = 0;
};

struct ShotSpec {
  std::string id;
  ShotType type = ShotType::Static;
  Framing framing = Framing::Medium;
  std::string start_event;  // exactly one of start_event / after is set
  double start_delay = 0.0;
  std::string after;
  double duration = 0.0;
  RtMode rt_mode = RtMode::VirtualTraj;
  std::vector<Vec3> rt_path;
  double rt_speed = 0.0;
  bool rt_path_given = false;
  bool rt_speed_given = false;
  std::string rt_target;
  double rt_heading_deg = 0.0;
  // rt.heading given: an actual-target RT without one starts along the way its target moves at the
  // shot's start (expected by the planner, from ground truth in the report), or east if it stands still.
  bool rt_heading_given = false;
  StType st_type = StType::None;
  std::string st_target;
  TargetSource st_source = TargetSource::Gps;  // the ST's sensing (from its target; set by the planner)
  ShotParams params;
  std::string drone;  // pin, empty when free
  int line = 0;
  std::map<std::string, int> lines;  // line of each key that later rules refer to
};

// A failure the simulator injects into a drone (drones[].sim.faults), to rehearse the contingencies.
struct SimFault {
  // ArmingRefused: its autopilot's pre-arm checks fail (it will not arm); AutopilotLinkLoss: the link
  // between the companion computer and the autopilot is cut (a loose cable, a crashed serial driver).
  enum class Kind { BatteryDrop, GpsLoss, ArmingRefused, AutopilotLinkLoss };
  Kind kind = Kind::BatteryDrop;
  double at = 0.0;        // mission time, s
  double battery = 0.0;   // BatteryDrop: the charge it drops to (a failing cell)
  double duration = 0.0;  // the others: seconds it lasts
  [[nodiscard]] bool active(Kind k, double now) const { return kind == k && now >= at && now < at + duration; }
};

struct DroneSpec {
  std::string id;
  Vec3 home = Vec3::Zero();
  double endurance = 1200.0;
  double battery = 1.0;
  double max_speed = 5.0;
  double gps_noise = 0.02;
  std::vector<SimFault> faults;
  int line = 0;
  std::map<std::string, int> lines;  // line of each key that later rules refer to
};

// A row of a recorded target track, in the mission's local frame.
struct TrackPoint {
  double t = 0.0;  // seconds from the track's first row
  Vec3 position = Vec3::Zero();
};

// A while the simulated target cannot be seen by any camera (under a bridge, behind trees).
struct HiddenInterval {
  double after = 0.0;     // seconds since the target started moving
  double duration = 0.0;  // seconds
};

struct TargetSpec {
  std::string id;
  TargetSource source = TargetSource::Gps;
  bool has_sim = false;
  std::vector<Vec3> route;
  double speed = 0.0;
  // sim.turn_radius: how tight the target turns at the route's corners (m; 0: on the point). Unset, a
  // rider's: speed^2 / 2 m/s^2, at least 2 m.
  std::optional<double> turn_radius;
  // sim.acceleration: m/s^2 it sets off with from standstill up to its speed (0: at its speed at once).
  double acceleration = 0.0;
  std::string track_file;  // sim.track: a recorded track instead of route + speed
  std::vector<TrackPoint> track;
  std::string start_event;  // empty: moves from mission start
  double gps_noise = 1.0;
  double gps_velocity_noise = 0.1;     // m/s, 1-sigma: the receiver's Doppler velocity
  std::vector<HiddenInterval> hidden;  // sim.hidden: the cameras do not see it then (GPS goes on)
  int line = 0;
  std::map<std::string, int> lines;  // line of each key that later rules refer to
};

struct EventSpec {
  std::string id;
  double expected_at = 0.0;
  bool automatic = false;
  std::string when_target;
  Vec3 when_point = Vec3::Zero();
  double when_radius = 5.0;
  int line = 0;
  std::map<std::string, int> lines;  // line of each key that later rules refer to
};

struct NoFlyZone {
  std::string id;
  std::vector<Vec3> polygon;
  double floor = 0.0;
  double ceiling = 1e9;
};

struct LandingSite {
  std::string id;
  Vec3 position = Vec3::Zero();
};

struct MapSpec {
  std::string kml;  // path as written, resolved against the mission file's folder
  std::vector<Vec3> geofence;
  std::vector<NoFlyZone> no_fly_zones;
  std::vector<LandingSite> landing_sites;
};

struct Mission {
  std::string file;
  std::string id;
  std::string description;
  GeoPoint origin;
  MapSpec map;
  std::vector<DroneSpec> drones;
  std::vector<TargetSpec> targets;
  std::vector<EventSpec> events;
  std::vector<ShotSpec> shots;

  [[nodiscard]] const ShotSpec* shot(const std::string& key) const;
  [[nodiscard]] const EventSpec* event(const std::string& key) const;
  [[nodiscard]] const TargetSpec* target(const std::string& key) const;
  [[nodiscard]] const DroneSpec* drone(const std::string& key) const;
};

const char* to_string(ShotType t);
const char* to_string(RtMode m);
const char* to_string(StType t);
const char* to_string(Framing f);
std::optional<ShotType> shot_type_from_string(const std::string& s);
std::optional<RtMode> rt_mode_from_string(const std::string& s);
std::optional<StType> st_type_from_string(const std::string& s);
std::optional<Framing> framing_from_string(const std::string& s);

}  // namespace cf
