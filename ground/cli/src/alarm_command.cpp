// `cinefleet alarm`: the director's abort (ADR 0009).
#include <iomanip>
#include <iostream>
#include <mutex>
#include <set>
#include <sstream>

#include "alarm_confirmation.hpp"
#include "cf/components/convert.hpp"
#include "cf/components/endpoints.hpp"
#include "cli_participant.hpp"
#include "dds_tools.hpp"

namespace cf::cli {
namespace {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

// What `cinefleet alarm` learns from discovery: the participants (GUID prefixes) that write
// cinefleet/mission_status (the mission controller's, whatever process hosts it), and with --trace a
// line for each participant and alarm reader as it is discovered (why an abort took long).
class AlarmDiscovery final : public dds::DomainParticipantListener {
 public:
  AlarmDiscovery(const Clock& clock, bool trace) : clock_(clock), trace_(trace) {}
  void on_participant_discovery(dds::DomainParticipant*, rtps::ParticipantDiscoveryInfo&& info) override {
    if (trace_ && info.status == rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT)
      say("participant " + info.info.m_participantName.to_string() + " discovered");
  }
  void on_subscriber_discovery(dds::DomainParticipant*, rtps::ReaderDiscoveryInfo&& info) override {
    if (trace_ && info.status == rtps::ReaderDiscoveryInfo::DISCOVERED_READER &&
        info.info.topicName().to_string() == topics::ground_alarm.name)
      say("alarm reader discovered in participant " + prefix_text(info.info.guid().guidPrefix));
  }
  void on_publisher_discovery(dds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    if (info.status != rtps::WriterDiscoveryInfo::DISCOVERED_WRITER ||
        info.info.topicName().to_string() != topics::mission_status.name)
      return;
    std::lock_guard l(m_);
    controllers_.insert(info.info.guid().guidPrefix);
  }
  // One of `readers` is the mission controller's.
  [[nodiscard]] bool controller_among(const std::vector<rtps::GUID_t>& readers) const {
    std::lock_guard l(m_);
    return std::any_of(readers.begin(), readers.end(),
                       [&](const rtps::GUID_t& g) { return controllers_.count(g.guidPrefix) != 0; });
  }
  void say(const std::string& what) const {
    if (!trace_) return;
    std::lock_guard l(m_);
    std::cerr << "cinefleet alarm: t=" << std::fixed << std::setprecision(3) << clock_.now() << " " << what
              << std::endl;
  }
  static std::string prefix_text(const rtps::GuidPrefix_t& p) {
    std::ostringstream s;
    s << p;
    return s.str();
  }

 private:
  const Clock& clock_;
  bool trace_;
  mutable std::mutex m_;
  std::set<rtps::GuidPrefix_t> controllers_;
};

}  // namespace

int alarm_command(const DdsOptions& o, const std::string& drone, const std::string& message, double timeout,
                  bool trace) {
  // From the request, the command's own start included: every latency printed is from here.
  const ScaledClock clock(process_start_wall_ns(), 1.0);
  AlarmDiscovery discovery(clock, trace);
  discovery.say("started");
  auto p = make_participant(o, "cinefleet-alarm", &discovery);
  if (!p) {
    std::cerr << "cinefleet alarm: " << p.error().message << "\n";
    return 1;
  }
  EventLoop loop(clock);
  AlarmConfirmation confirmation(drone, message);
  // The order goes out now, once: its profile keeps it for every reader that matches while this command
  // lives, so each scheduler (and the mission controller, for the log) gets it the moment it can hear it,
  // whatever order discovery takes.
  Writer<msg::Alarm> alarms(**p, topics::ground_alarm);
  if (!alarms.write(convert::to_msg(AlarmReport{kGroundSource, AlarmKind::Operator, drone, message, clock.now()}))) {
    std::cerr << "cinefleet alarm: the alarm could not be written\n";
    return 1;
  }
  discovery.say("participant created, alarm written");
  const auto prompt = prompt_discovery(o, "cinefleet-alarm");
  discovery.say("second participant created (it prompts every participant to announce itself again)");
  // Once the drones confirmed (each printed as it does), the command stays until the mission controller
  // has acknowledged the order too, for the mission's log, but no longer than `linger` seconds: the
  // history goes with this process. The controller's status may come after the drones' (or never: no
  // ground station on this domain), so the linger is waited for it as well.
  bool controller = false;
  double confirmed_at = -1.0;
  constexpr double linger = 2.0;
  bool controller_has_it = false;
  std::size_t printed = 0;
  int matched = 0;
  const auto check = [&] {
    if (alarms.matched() != matched) {
      matched = alarms.matched();
      discovery.say(std::to_string(matched) + " alarm readers matched");
    }
    for (; printed < confirmation.confirmed().size(); ++printed)
      std::cout << AlarmConfirmation::describe(confirmation.confirmed()[printed]) << std::endl;
    if (!confirmation.done(clock.now())) return;
    if (confirmed_at < 0.0) confirmed_at = clock.now();
    controller_has_it = controller && discovery.controller_among(alarms.matched_readers()) && alarms.acknowledged();
    if (controller_has_it || clock.now() - confirmed_at > linger) loop.stop();
  };
  Reader<msg::SchedulerStatus> status_in(
      **p, topics::scheduler_status.on_any_vehicle(), loop, [&](const msg::SchedulerStatus& s) {
        discovery.say("status of " + s.drone_id() +
                      "'s scheduler: " + scheduler_state_name(static_cast<int>(s.state())));
        confirmation.on_scheduler(s.drone_id(), s.state() == msg::SCHEDULER_EMERGENCY, s.reason(), clock.now());
        check();
      });
  Reader<msg::MissionStatus> mission_in(**p, topics::mission_status, loop, [&](const msg::MissionStatus& m) {
    std::vector<std::string> drones;
    for (const auto& d : m.drones()) drones.push_back(d.drone_id());
    confirmation.on_mission_drones(drones);
    if (!controller) discovery.say("mission status heard");
    controller = true;
    check();
  });
  loop.every(0.05, check);  // the fleet known after a settling time without a controller; the linger
  loop.at(timeout, [&] { loop.stop(); });
  loop.run();
  check();  // the confirmations that came with the last status
  const std::string who = drone.empty() ? "every drone" : drone;
  if (!drone.empty() && !confirmation.heard(drone)) {
    std::cerr << "cinefleet alarm: no scheduler of " << drone << " heard on domain " << o.domain << " within "
              << timeout << " s\n";
    return 1;
  }
  if (confirmation.confirmed().empty() && confirmation.waiting().empty()) {
    std::cerr << "cinefleet alarm: no drone heard on domain " << o.domain << " within " << timeout << " s\n";
    return 1;
  }
  if (!confirmation.done(clock.now())) {
    std::string waiting;
    for (const auto& d : confirmation.waiting()) waiting += (waiting.empty() ? "" : ", ") + d;
    std::cerr << "cinefleet alarm: " << (waiting.empty() ? who : waiting) << " did not confirm the emergency within "
              << timeout << " s (" << alarms.matched() << " alarm readers matched)\n";
    return 1;
  }
  if (!controller_has_it) {
    std::cerr << "cinefleet alarm: "
              << (controller ? "the mission controller did not acknowledge"
                             : "no mission controller heard, so none has")
              << " the alarm within " << linger
              << " s of the confirmation (the mission's log may lack the order; the drones' own reports have it)\n";
  }
  std::cout << "alarm sent: " << who << " in emergency, landing\n";
  return 0;
}

}  // namespace cf::cli
