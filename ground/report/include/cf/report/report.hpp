#pragma once
// The run report: report.json and report.png from the mission, the mission controller's log and the
// flown paths: the simulator's ground truth, or without it (real vehicles) the drones' own telemetry
// (the autopilot's position estimate, the gimbal's reported attitude). Shot fidelity is measured against
// the ideal reference computed here with the shared shot geometry, independently of the shot
// executor's code; the report says which source each figure came from.
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cf/common/mission/mission.hpp"
#include "cf/common/result.hpp"

namespace cf::report {

struct RunInfo {
  double speed = 0.0;
  double wall_seconds = 0.0;
  double mission_seconds = 0.0;
  std::string final_state;
  int domain = -1;
  // The drones' paths are the simulator's ground truth (the errors against the ideal reference are
  // measured); false for a recording of a real flight, whose paths are the drones' own estimates.
  bool ground_truth = true;
  std::string paths_from;  // where the paths came from, when not the run's truth files
};

struct DroneSample {
  double t = 0;
  Vec3 p = Vec3::Zero(), v = Vec3::Zero(), a = Vec3::Zero();
  double yaw = 0, battery = 0;
  std::string flight_state;
  Quat camera = Quat::Identity();
  Vec3 gimbal_rate = Vec3::Zero();
  bool recording = false;
  std::string camera_problem;  // what the camera said it could not do (a refused start: "not recorded: ...")
};

struct TargetSample {
  double t = 0;
  Vec3 p = Vec3::Zero(), v = Vec3::Zero();
};

// Where the figures come from, in the report's words.
struct MeasuredFrom {
  std::string position;  // the drones' paths
  std::string pointing;  // the cameras' attitudes
  std::string targets;
};
MeasuredFrom truth_sources(const std::string& where);
MeasuredFrom telemetry_sources(bool onboard);

struct Truth {
  std::map<std::string, std::vector<DroneSample>> drones;
  std::map<std::string, std::vector<TargetSample>> targets;
  MeasuredFrom measured_from = truth_sources("truth_drones.csv, truth_targets.csv");
  [[nodiscard]] std::optional<TargetSample> target_at(const std::string& id, double t) const;
};

Result<Truth> read_truth(const std::string& dir);

struct ShotMetrics {
  std::size_t samples = 0;
  double position_error_rms = 0, position_error_max = 0, position_error_rms_settled = 0;
  double pointing_error_rms_deg = 0, pointing_error_max_deg = 0, pointing_error_rms_settled_deg = 0;
  double jerk_rms = 0, gimbal_rate_rms_deg = 0;
  // Share of the samples (after settling) in which the ST, from ground truth, projects into the middle
  // cell of a 3 x 3 grid of the frame (pinhole at the framing's zoom); -1 for ST none.
  double st_in_central_third = -1.0;
  // RMS pointing error of each second of the shot (entry k: [k, k+1) s after its start): when it was good.
  std::vector<double> pointing_error_by_second_deg;
  std::vector<double> position_error_by_second_m;  // the same for the position error
  double max_speed = 0.0;                          // m/s, the drone's, horizontal
  // The largest angle between the drone's direction of travel and its ideal reference's, while both move
  // (> 1 m/s): a loop the reference does not make, or a drone going back, shows as 90 degrees or more.
  double travel_direction_error_max_deg = 0.0;
  std::vector<Vec3> ideal_path;     // for the picture
  std::size_t by_hand_samples = 0;  // samples whose pointing was the director's (not in the pointing figures)
};

// A span of mission time, [start, end].
struct Span {
  double start = 0.0;
  double end = 0.0;
};

// Fidelity of one shot flown by `drone` over [start, end]; errors after `settle` seconds count as settled.
// The camera's pointing is the director's inside `by_hand` (the gimbal held by hand) and for `settle`
// seconds after each: those samples are left out of the pointing figures (counted in by_hand_samples).
ShotMetrics shot_metrics(const ShotSpec& shot, const std::vector<DroneSample>& drone, const Truth& truth, double start,
                         double end, double settle, const std::vector<Span>& by_hand = {});

struct Closest {
  double distance = std::numeric_limits<double>::infinity();
  double time = -1.0;
};
// Smallest distance between two drones at the same instant within [from, to], both airborne: b's
// position at each of a's instants (interpolated between its rows when they are not at a's instants).
Closest closest_pair(const std::vector<DroneSample>& a, double ground_a, const std::vector<DroneSample>& b,
                     double ground_b, double from, double to);
// Smallest distance between two airborne drones at the same instant, and when.
std::pair<double, double> min_separation(const Truth& truth, const Mission& mission);

// The log's conflicts with what ground truth adds: the pair's real closest distance over the conflict
// (and `after` seconds beyond its last warning), per drone the seconds of its shots flown under
// avoidance (the shot time lost), and whether the plan had foreseen it (`predicted`, `planned_at`).
nlohmann::json conflict_report(const Mission& mission, const nlohmann::json& log, const Truth& truth, double after);

Result<nlohmann::json> build_report(const Mission& mission, const nlohmann::json& log, const Truth& truth,
                                    const RunInfo& info);
Status draw_report(const Mission& mission, const nlohmann::json& log, const nlohmann::json& report, const Truth& truth,
                   const std::string& png_file);
Result<nlohmann::json> read_log(const std::string& dir);  // DIR/mission_log.json
// Whether DIR holds the simulator's truth of the drones (truth_drones*.csv).
bool has_truth(const std::string& dir);
// Reads DIR/mission_log.json and the truth CSVs (or takes `paths`, read elsewhere: a recording's
// telemetry), writes DIR/report.json and DIR/report.png.
Result<nlohmann::json> write_report(const Mission& mission, const std::string& dir, const RunInfo& info,
                                    const Truth* paths = nullptr);
// The same from a log and paths read elsewhere (a recording), into DIR.
Result<nlohmann::json> write_report(const Mission& mission, const nlohmann::json& log, const Truth& truth,
                                    const RunInfo& info, const std::string& dir);

}  // namespace cf::report
