#include "alarm_confirmation.hpp"

#include <algorithm>
#include <cstdio>

namespace cf::cli {

AlarmConfirmation::AlarmConfirmation(std::string drone, std::string message, double settle)
    : drone_(std::move(drone)), alarm_reason_("alarm from the ground: " + message), settle_(settle) {}

void AlarmConfirmation::know(const std::string& drone) {
  if (concerns(drone) && std::find(known_.begin(), known_.end(), drone) == known_.end()) known_.push_back(drone);
}

void AlarmConfirmation::on_scheduler(const std::string& drone, bool emergency, const std::string& reason, double now) {
  if (std::find(heard_.begin(), heard_.end(), drone) == heard_.end()) heard_.push_back(drone);
  know(drone);
  if (!emergency || !concerns(drone) || find(drone) != nullptr) return;
  confirmed_.push_back({drone, now, reason.rfind(alarm_reason_, 0) == 0, reason});
}

void AlarmConfirmation::on_mission_drones(const std::vector<std::string>& drones) {
  fleet_listed_ = true;
  for (const auto& d : drones) know(d);
}

bool AlarmConfirmation::done(double now) const {
  if (!drone_.empty()) return find(drone_) != nullptr;
  if (!fleet_listed_ && now < settle_) return false;
  return !known_.empty() && waiting().empty();
}

bool AlarmConfirmation::heard(const std::string& drone) const {
  return std::find(heard_.begin(), heard_.end(), drone) != heard_.end();
}

std::vector<std::string> AlarmConfirmation::waiting() const {
  std::vector<std::string> out;
  for (const auto& d : known_) {
    if (find(d) == nullptr) out.push_back(d);
  }
  if (!drone_.empty() && out.empty() && find(drone_) == nullptr) out.push_back(drone_);
  return out;
}

const AlarmConfirmation::Confirmed* AlarmConfirmation::find(const std::string& drone) const {
  const auto it =
      std::find_if(confirmed_.begin(), confirmed_.end(), [&](const Confirmed& c) { return c.drone == drone; });
  return it == confirmed_.end() ? nullptr : &*it;
}

std::string AlarmConfirmation::describe(const Confirmed& c) {
  char after[32];
  std::snprintf(after, sizeof after, "%.2f", c.after);
  if (!c.by_this_alarm) return c.drone + " already in emergency (" + after + " s after the request): " + c.reason;
  return c.drone + " in emergency " + after + " s after the request";
}

}  // namespace cf::cli
