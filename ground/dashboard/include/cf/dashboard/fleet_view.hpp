#pragma once
// What the director's page shows, kept from the fleet's topics (the adapter converts their samples to
// these types): each drone's latest state and what its scheduler runs, the targets' estimates, the plans
// and the actions' progress, the events raised, alarms and conflicts as they came. As JSON for the page:
// sections, each with the revision it last changed at, so a client gets everything once and then only
// the sections that changed since the revision it has.
#include <cstdint>
#include <deque>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cf/common/mission/mission.hpp"
#include "cf/common/mission/plan.hpp"

namespace cf::dashboard {

struct TargetEstimateView {
  std::string target;
  std::string estimator;  // the drone whose tracker made it
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  double sigma = 0.0;  // m, horizontal 1-sigma
  bool stale = false;
  double stamp = 0.0;
};

struct ConflictView {
  std::string drone, other;
  bool active = false;
  bool enforced = false;
  double distance = 0.0;
  double stamp = 0.0;
};

// A drone's gimbal and lens held by a director (the dashboard's own holds: one hand at a time).
struct HandView {
  std::string who;
  double since = 0.0;  // mission time it was taken
  double zoom = 1.0;
  bool autofocus = true;
};

class FleetView {
 public:
  // The page's sections: "mission", "drones", "targets", "plans", "actions", "events", "alarms",
  // "conflicts", "contingencies", "hands", "taken_out", "trails"; "map" (the mission's geometry) never changes.
  explicit FleetView(const Mission& mission);

  void on_drone_state(const VehicleState& s);
  void on_scheduler(const SchedulerReport& r);
  void on_action(const ActionReport& a);
  void on_plan(const DronePlan& p);
  void on_event(const MissionEvent& e);
  void on_mission(const std::string& state, const std::string& message, double stamp);
  void on_alarm(const AlarmReport& a);
  // The mission controller's records (its log's "contingencies": a drone lost or back, a re-plan, a
  // take-out), the whole list as the log has it: the latest kept.
  void on_contingencies(const nlohmann::json& records);
  void on_target(const TargetEstimateView& t);
  void on_conflict(const ConflictView& c);
  // The director's hold of a drone's gimbal: taken (or changed), or handed back (nullopt).
  void on_hand(const std::string& drone, const std::optional<HandView>& hand);
  [[nodiscard]] const HandView* hand(const std::string& drone) const;
  // The director's re-planning asked from here: kind "drone" or "shot". Why it cannot be now, or empty:
  // the mission has it, it was not taken out yet, the mission runs, and a shot is not done, running or
  // failed (a running shot is flown to its end).
  [[nodiscard]] std::string why_not_taken_out(const std::string& kind, const std::string& id) const;
  void on_taken_out(const std::string& kind, const std::string& id, const std::string& who, double stamp);

  // The revision of the latest change (0: nothing yet).
  [[nodiscard]] std::uint64_t revision() const { return revision_; }
  // {"revision": R, "sections": {NAME: {...}}}: every section changed after `since` (0: all of them, with
  // "map" and "trails", the flown paths, which a client then extends from the drones' positions).
  [[nodiscard]] nlohmann::json changes_since(std::uint64_t since) const;

  [[nodiscard]] bool has_drone(const std::string& id) const;
  // Whether the director may raise this event now, and why not: the mission declares it, it is not
  // automatic, not raised yet, and the mission runs.
  [[nodiscard]] std::string why_not_raisable(const std::string& event) const;
  [[nodiscard]] std::vector<std::string> raisable_events() const;

 private:
  void touch(const char* section);
  [[nodiscard]] nlohmann::json section(const std::string& name) const;

  const Mission& mission_;
  std::uint64_t revision_ = 0;
  std::map<std::string, std::uint64_t> changed_at_;  // section -> revision
  std::string mission_state_ = "loading";
  std::string mission_message_;
  double mission_stamp_ = 0.0;
  std::map<std::string, VehicleState> drones_;
  std::map<std::string, SchedulerReport> schedulers_;
  std::map<std::string, std::map<std::uint32_t, ActionReport>> actions_;
  std::map<std::string, DronePlan> plans_;
  std::map<std::string, TargetEstimateView> targets_;  // by "TARGET@ESTIMATOR"
  std::vector<MissionEvent> events_;
  std::deque<AlarmReport> alarms_;                          // the latest kAlarmsKept
  nlohmann::json contingencies_ = nlohmann::json::array();  // the latest kAlarmsKept
  std::map<std::pair<std::string, std::string>, ConflictView> conflicts_;
  std::map<std::string, HandView> hands_;
  std::vector<nlohmann::json> taken_out_;            // {"kind", "id", "who", "stamp"}
  std::map<std::string, std::vector<Vec3>> trails_;  // each drone's flown path, a point a metre
};

// The mission's geometry for the map: geofence, no-fly zones with their heights, landing sites, homes,
// the targets' routes, and the shots and events (who, when) for the timeline.
nlohmann::json mission_map(const Mission& mission);

}  // namespace cf::dashboard
