#include "cf/common/shots/target_motion.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace cf {

namespace {

double turn_radius(const TargetSpec& spec) {
  constexpr double kLateralAcceleration = 2.0;  // m/s^2: a rider leaning into a bend
  constexpr double kTightest = 2.0;
  return spec.turn_radius.value_or(std::max(kTightest, spec.speed * spec.speed / kLateralAcceleration));
}

}  // namespace

TargetMotion::TargetMotion(const TargetSpec& spec)
    : track_(spec.track),
      route_(Rail::rounded(spec.route, turn_radius(spec))),
      speed_(spec.speed),
      acceleration_(spec.acceleration) {}

double TargetMotion::travelled(double since) const {
  if (since <= 0.0) return 0.0;
  if (acceleration_ <= 0.0) return speed_ * since;
  const double ramp = speed_ / acceleration_;  // s to reach its speed
  if (since < ramp) return 0.5 * acceleration_ * since * since;
  return 0.5 * speed_ * ramp + speed_ * (since - ramp);
}

double TargetMotion::speed_at(double since) const {
  if (since <= 0.0) return 0.0;
  return acceleration_ > 0.0 ? std::min(speed_, acceleration_ * since) : speed_;
}

Vec3 TargetMotion::position(double since) const {
  if (track_.empty()) return route_.point_at(travelled(since));
  if (since <= track_.front().t) return track_.front().position;
  if (since >= track_.back().t) return track_.back().position;
  const auto next =
      std::upper_bound(track_.begin(), track_.end(), since, [](double t, const TrackPoint& p) { return t < p.t; });
  const auto prev = next - 1;
  const double u = (since - prev->t) / (next->t - prev->t);
  return prev->position + u * (next->position - prev->position);
}

Vec3 TargetMotion::velocity(double since) const {
  if (track_.empty()) {
    const double s = travelled(since);
    if (since <= 0.0 || route_.points().size() < 2 || s >= route_.length()) return Vec3::Zero();
    return speed_at(since) * route_.tangent_at(s);
  }
  if (since <= track_.front().t || since >= track_.back().t) return Vec3::Zero();
  const auto next =
      std::upper_bound(track_.begin(), track_.end(), since, [](double t, const TrackPoint& p) { return t < p.t; });
  const auto prev = next - 1;
  return (next->position - prev->position) / (next->t - prev->t);
}

std::vector<Vec3> TargetMotion::path_from(double since) const {
  if (track_.empty()) return route_.from(travelled(since));
  std::vector<Vec3> out{position(since)};
  for (const auto& p : track_) {
    if (p.t > since) out.push_back(p.position);
  }
  return out;
}

double TargetMotion::mean_speed() const {
  if (track_.size() < 2) return speed_;
  double length = 0.0;
  for (std::size_t i = 1; i < track_.size(); ++i) length += (track_[i].position - track_[i - 1].position).norm();
  return length / (track_.back().t - track_.front().t);
}

std::vector<TrackPoint> read_track_csv(const std::string& path, const LocalFrame& frame, const std::string& key_path,
                                       Diagnostics& diags) {
  std::vector<TrackPoint> out;
  std::ifstream in(path);
  if (!in) {
    diags.push_back({path, 0, key_path, "cannot read the track file"});
    return out;
  }
  auto fail = [&](int line, const std::string& message) { diags.push_back({path, line, key_path, message}); };
  std::string text;
  int line = 0;
  double t0 = 0.0;
  bool header_allowed = true;
  while (std::getline(in, text)) {
    ++line;
    if (const auto hash = text.find('#'); hash != std::string::npos) text.erase(hash);
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream row(text);
    std::string cell;
    std::vector<double> v;
    bool numbers = true;
    while (std::getline(row, cell, ',')) {
      try {
        std::size_t used = 0;
        v.push_back(std::stod(cell, &used));
        if (cell.find_first_not_of(" \t\r", used) != std::string::npos) numbers = false;
      } catch (const std::exception&) {
        numbers = false;
      }
    }
    if (!numbers && header_allowed) {
      header_allowed = false;
      continue;
    }
    header_allowed = false;
    if (!numbers || v.size() != 4) {
      fail(line, "expected four numbers: time,lat,lon,alt");
      return {};
    }
    if (!std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); }) || std::abs(v[1]) > 90 ||
        std::abs(v[2]) > 180) {
      fail(line, "time, lat (-90..90), lon (-180..180) and alt must be finite");
      return {};
    }
    if (out.empty()) t0 = v[0];
    if (!out.empty() && v[0] - t0 <= out.back().t) {
      fail(line, "times must increase (" + std::to_string(v[0]) + " after " + std::to_string(out.back().t + t0) + ")");
      return {};
    }
    out.push_back({v[0] - t0, frame.to_enu({v[1], v[2], v[3]})});
  }
  if (out.size() < 2) fail(line, "a track needs at least two rows");
  return out;
}

}  // namespace cf
