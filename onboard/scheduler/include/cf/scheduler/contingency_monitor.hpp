#pragma once
// What makes a flying drone give up its plan (paper section IV.A, contingencies): a battery below the
// threshold or one its autopilot calls low (its failsafe levels know the pack), no 3-D GPS fix for a
// while, no word from the ground for a while. The monitor only watches
// and says what happened; the scheduler decides what to do (land at a site, land in place, hold).
#include <optional>
#include <string>

#include "cf/common/mission/plan.hpp"
#include "cf/common/result.hpp"

namespace cf::scheduler {

// A position to navigate by.
bool has_3d_fix(const VehicleState& s);

// On link loss: go on with the plan (events cannot arrive, but shots already started or chained still
// fly), hover where it is, or land at once. Continue and hold land too once the link stays lost.
enum class LinkLossPolicy { Continue, Hold, Land };
Result<LinkLossPolicy> parse_link_loss_policy(const std::string& text);
const char* to_string(LinkLossPolicy p);

struct ContingencySettings {
  double low_battery = 0.15;      // charge below which the drone lands at the closest reachable site
  double gps_loss_timeout = 1.0;  // s without a 3-D fix before it lands where it is
  double link_timeout = 3.0;      // s without the ground's mission status: the link is lost
  LinkLossPolicy link_policy = LinkLossPolicy::Continue;
  double link_land_after = 60.0;  // s of lost link after which continue and hold land too
};

struct ContingencyTrigger {
  AlarmKind kind = AlarmKind::Other;
  std::string message;
};

// The link's state as the monitor sees it, for the scheduler to act on once per change.
enum class LinkChange { None, Lost, Back };

class ContingencyMonitor {
 public:
  explicit ContingencyMonitor(const ContingencySettings& settings) : s_(settings) {}

  void on_vehicle_state(const VehicleState& state, double now);
  // Anything the ground sent: mission status, a plan, an event.
  void on_ground_contact(double now);

  // A reason to abandon the plan now (battery, GPS, a link lost longer than the policy allows), checked
  // only while airborne.
  [[nodiscard]] std::optional<ContingencyTrigger> check(double now, bool airborne) const;
  // Lost or back since the last call (the first contact arms it: before a plan there is no link to lose).
  LinkChange link_change(double now);
  [[nodiscard]] bool link_lost() const { return link_lost_; }
  [[nodiscard]] double link_silence(double now) const { return now - last_ground_; }
  [[nodiscard]] const ContingencySettings& settings() const { return s_; }

 private:
  ContingencySettings s_;
  std::optional<VehicleState> vehicle_;
  double last_fix_ = -1.0;  // mission time of the last state with a 3-D fix
  double last_ground_ = -1.0;
  bool armed_ = false;
  bool link_lost_ = false;
};

}  // namespace cf::scheduler
