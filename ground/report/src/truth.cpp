#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cf/report/report.hpp"

namespace cf::report {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
  return out;
}

// strtod, not stod: stod throws on subnormal values (a decayed gimbal rate of 1e-308 is a fine number).
double num(const std::vector<std::string>& c, std::size_t i) {
  const std::string& cell = c.at(i);
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (end == cell.c_str())
    throw std::invalid_argument("column " + std::to_string(i + 1) + " is not a number: '" + cell + "'");
  return v;
}

}  // namespace

MeasuredFrom truth_sources(const std::string& where) {
  return {"the simulator's ground truth (" + where + ")", "the simulator's ground truth of the camera (" + where + ")",
          "the simulator's targets (" + where + ")"};
}

MeasuredFrom telemetry_sources(bool onboard) {
  return {onboard ? "the autopilots' position estimates (onboard/vehicle_state)"
                  : "the autopilots' position estimates at the fleet's rate (cinefleet/fleet_state)",
          "the gimbals' reported attitudes (onboard/gimbal_state)", "the simulator's targets (sim/target_truth)"};
}

std::optional<TargetSample> Truth::target_at(const std::string& id, double t) const {
  const auto it = targets.find(id);
  if (it == targets.end() || it->second.empty()) return std::nullopt;
  const auto& v = it->second;
  const auto up = std::lower_bound(v.begin(), v.end(), t, [](const TargetSample& s, double x) { return s.t < x; });
  if (up == v.begin()) return v.front();
  if (up == v.end()) return v.back();
  const auto& b = *up;
  const auto& a = *(up - 1);
  const double u = b.t > a.t ? (t - a.t) / (b.t - a.t) : 0.0;
  return TargetSample{t, a.p + u * (b.p - a.p), a.v + u * (b.v - a.v)};
}

namespace {

Status read_drones(const std::string& file, Truth& truth) {
  std::ifstream drones(file);
  if (!drones) return make_error(file + " cannot be read");
  std::string line;
  std::getline(drones, line);  // header
  int lineno = 1;
  try {
    while (std::getline(drones, line)) {
      ++lineno;
      const auto c = split(line);
      if (c.size() < 22) continue;  // a row cut short when the simulator stopped
      DroneSample s;
      s.t = num(c, 0);
      s.p = {num(c, 2), num(c, 3), num(c, 4)};
      s.v = {num(c, 5), num(c, 6), num(c, 7)};
      s.a = {num(c, 8), num(c, 9), num(c, 10)};
      s.yaw = num(c, 11);
      s.battery = num(c, 12);
      s.flight_state = c[13];
      s.camera = Quat(num(c, 14), num(c, 15), num(c, 16), num(c, 17)).normalized();
      s.gimbal_rate = {num(c, 18), num(c, 19), num(c, 20)};
      s.recording = c[21] == "1";
      truth.drones[c[1]].push_back(s);
    }
  } catch (const std::exception& e) {
    return make_error(file + ":" + std::to_string(lineno) + ": " + e.what());
  }
  return {};
}

}  // namespace

namespace {

// truth_drones.csv from a whole-fleet simulator, or one truth_drones-ID.csv per drone host.
std::vector<std::string> truth_files(const std::string& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("truth_drones", 0) == 0 && entry.path().extension() == ".csv")
      files.push_back(entry.path().string());
  }
  return files;
}

}  // namespace

bool has_truth(const std::string& dir) {
  return !truth_files(dir).empty();
}

Result<Truth> read_truth(const std::string& dir) {
  Truth truth;
  std::vector<std::string> files = truth_files(dir);
  if (files.empty()) return make_error(dir + "/truth_drones.csv cannot be read");
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    if (auto st = read_drones(f, truth); !st) return st.error();
  }
  std::string line;
  std::ifstream targets(dir + "/truth_targets.csv");
  if (targets) {
    std::getline(targets, line);
    while (std::getline(targets, line)) {
      const auto c = split(line);
      if (c.size() < 8) continue;
      truth.targets[c[1]].push_back({num(c, 0), {num(c, 2), num(c, 3), num(c, 4)}, {num(c, 5), num(c, 6), num(c, 7)}});
    }
  }
  return truth;
}

}  // namespace cf::report
