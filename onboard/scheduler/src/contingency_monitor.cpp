#include "cf/scheduler/contingency_monitor.hpp"

#include <spdlog/fmt/fmt.h>

namespace cf::scheduler {
namespace {
std::string fixed(double v, int decimals) {
  return fmt::format("{:.{}f}", v, decimals);
}
}  // namespace

bool has_3d_fix(const VehicleState& s) {
  return s.gps_fix == GpsFix::Fix3D || s.gps_fix == GpsFix::Rtk;
}

Result<LinkLossPolicy> parse_link_loss_policy(const std::string& text) {
  if (text == "continue") return LinkLossPolicy::Continue;
  if (text == "hold") return LinkLossPolicy::Hold;
  if (text == "land") return LinkLossPolicy::Land;
  return make_error("link policy '" + text + "' is none of continue, hold, land");
}

const char* to_string(LinkLossPolicy p) {
  switch (p) {
    case LinkLossPolicy::Continue:
      return "continue";
    case LinkLossPolicy::Hold:
      return "hold";
    case LinkLossPolicy::Land:
      return "land";
  }
  return "?";
}

void ContingencyMonitor::on_vehicle_state(const VehicleState& state, double now) {
  if (has_3d_fix(state) || !vehicle_) last_fix_ = now;  // the first state starts the GPS clock
  vehicle_ = state;
}

void ContingencyMonitor::on_ground_contact(double now) {
  last_ground_ = now;
  armed_ = true;
}

std::optional<ContingencyTrigger> ContingencyMonitor::check(double now, bool airborne) const {
  if (!airborne || !vehicle_) return std::nullopt;
  if (!has_3d_fix(*vehicle_) && now - last_fix_ > s_.gps_loss_timeout) {
    return ContingencyTrigger{AlarmKind::GpsLoss, "GPS lost: no 3-D fix for " + fixed(now - last_fix_, 1) + " s (" +
                                                      std::to_string(vehicle_->satellites) + " satellites)"};
  }
  if (vehicle_->battery < s_.low_battery) {
    return ContingencyTrigger{AlarmKind::LowBattery, "low battery: " + fixed(100 * vehicle_->battery, 0) +
                                                         " % left, threshold " + fixed(100 * s_.low_battery, 0) + " %"};
  }
  if (vehicle_->battery_low) {
    return ContingencyTrigger{AlarmKind::LowBattery,
                              "low battery: the autopilot says so with " + fixed(100 * vehicle_->battery, 0) +
                                  " % left (threshold here " + fixed(100 * s_.low_battery, 0) + " %)"};
  }
  if (link_lost_) {
    const double silence = now - last_ground_;
    const bool land_now = s_.link_policy == LinkLossPolicy::Land || silence > s_.link_land_after;
    if (land_now) {
      return ContingencyTrigger{AlarmKind::LinkLoss, "ground link lost: no mission status for " + fixed(silence, 1) +
                                                         " s (policy " + to_string(s_.link_policy) + ")"};
    }
  }
  return std::nullopt;
}

LinkChange ContingencyMonitor::link_change(double now) {
  if (!armed_) return LinkChange::None;
  const bool lost = now - last_ground_ > s_.link_timeout;
  if (lost == link_lost_) return LinkChange::None;
  link_lost_ = lost;
  return lost ? LinkChange::Lost : LinkChange::Back;
}

}  // namespace cf::scheduler
