#pragma once
// What `cinefleet alarm` waits for after it has sent the order: the drones it names in emergency, each
// with the time from the request to the first status that says so. No DDS: the command feeds it the
// schedulers' and the mission controller's statuses as they come.
#include <optional>
#include <string>
#include <vector>

namespace cf::cli {

class AlarmConfirmation {
 public:
  struct Confirmed {
    std::string drone;
    double after = 0.0;         // seconds from the request to the status that said emergency
    bool by_this_alarm = true;  // false: it was in emergency for another reason (its status says which)
    std::string reason;
  };

  // `drone` empty: every drone (the mission controller's list, and every scheduler heard). `message` is
  // the alarm's: a scheduler in emergency for this alarm says "alarm from the ground: <message>".
  // Without a mission controller, the fleet is taken to be the schedulers heard within `settle` seconds.
  AlarmConfirmation(std::string drone, std::string message, double settle = 2.0);

  void on_scheduler(const std::string& drone, bool emergency, const std::string& reason, double now);
  void on_mission_drones(const std::vector<std::string>& drones);

  // Every drone the alarm is for has confirmed (and, for every drone, the fleet is known).
  [[nodiscard]] bool done(double now) const;
  [[nodiscard]] bool heard(const std::string& drone) const;
  [[nodiscard]] const std::vector<Confirmed>& confirmed() const { return confirmed_; }
  // The drones the alarm is for that have not confirmed, in the order they became known.
  [[nodiscard]] std::vector<std::string> waiting() const;
  // "drone1 in emergency 0.21 s after the request" (or "... already in emergency: <reason>").
  [[nodiscard]] static std::string describe(const Confirmed& c);

 private:
  [[nodiscard]] bool concerns(const std::string& drone) const { return drone_.empty() || drone == drone_; }
  [[nodiscard]] const Confirmed* find(const std::string& drone) const;
  void know(const std::string& drone);

  std::string drone_;
  std::string alarm_reason_;
  double settle_;
  bool fleet_listed_ = false;       // the mission controller's list came
  std::vector<std::string> known_;  // drones the alarm is for: listed or heard
  std::vector<std::string> heard_;  // schedulers heard
  std::vector<Confirmed> confirmed_;
};

}  // namespace cf::cli
