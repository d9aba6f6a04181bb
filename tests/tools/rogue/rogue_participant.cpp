// cinefleet-rogue: a participant that should get nothing and inject nothing (DDS Security tests). It
// reads the drones' fleet state and the ground's plans and events, and writes an event, a ground alarm
// and a fleet state; each endpoint the permissions refuse is reported as such. Prints one JSON line:
// what was created, written, matched and received.
#include <CLI/CLI.hpp>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cf/common/mission/plan.hpp"
#include "cf/components/endpoints.hpp"

namespace {

using nlohmann::json;

constexpr double kOwnAltitude = 1000.0;  // marks the fleet states it writes itself

template <typename Endpoint>
json describe(const Endpoint& e) {
  json j{{"created", e.status().ok()}, {"matched", e.matched()}};
  if (!e.status().ok()) j["error"] = e.status().error().message;
  return j;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("cinefleet-rogue: a participant that tries to read and inject (a test tool)", "cinefleet-rogue");
  cf::Participant::Options o;
  std::string as = "drone1", claim, mission_id = "rogue", marker = "ROGUE";
  double seconds = 5.0;
  app.add_option("--domain", o.domain)->required();
  app.add_option("--secure", o.security_dir, "PKI folder (empty: no security at all)");
  app.add_option("--identity", o.security_identity, "whose certificate in it");
  app.add_option("--as", as, "the drone partition its fleet state is written in");
  app.add_option("--claim", claim, "the drone its fleet state names (default: --as)");
  app.add_option("--mission-id", mission_id, "the mission its event claims to be of");
  app.add_option("--marker", marker, "its event's id and its alarm's message");
  app.add_option("--seconds", seconds, "how long it tries");
  std::string name = "rogue";
  app.add_option("--name", name, "its participant name (sent in clear in discovery)");
  CLI11_PARSE(app, argc, argv);
  if (claim.empty()) claim = as;
  o.name = name;
  o.leave_with_process = true;  // as the components: no one hears it leave (ADR 0010)
  json out;
  auto participant = cf::Participant::create(o);
  if (!participant) {
    out["participant"] = {{"created", false}, {"error", participant.error().message}};
    std::cout << out.dump() << std::endl;
    return 0;
  }
  out["participant"] = {{"created", true}};
  const cf::ScaledClock clock(cf::wall_now_ns(), 1.0);
  cf::EventLoop loop(clock);
  json received{{"fleet_state", 0}, {"plan", 0}, {"event", 0}};
  namespace topics = cf::topics;
  namespace msg = cf::msg;
  cf::Reader<msg::DroneState> fleet(**participant, topics::fleet_state.on_any_vehicle(), loop,
                                    [&](const msg::DroneState& s) {
                                      if (s.position().z() != kOwnAltitude)  // not its own
                                        received["fleet_state"] = received["fleet_state"].get<int>() + 1;
                                    });
  cf::Reader<msg::Plan> plans(**participant, topics::plan, loop,
                              [&](const msg::Plan&) { received["plan"] = received["plan"].get<int>() + 1; });
  cf::Reader<msg::Event> events(**participant, topics::event, loop, [&](const msg::Event& e) {
    if (e.event_id() != marker) received["event"] = received["event"].get<int>() + 1;
  });
  cf::Writer<msg::Event> event_out(**participant, topics::event);
  cf::Writer<msg::Alarm> alarm_out(**participant, topics::ground_alarm);
  cf::Writer<msg::DroneState> state_out(**participant, topics::fleet_state.on(as));
  int written = 0;
  loop.every(0.1, [&] {
    msg::Event e;
    e.event_id(marker);
    e.mission_id(mission_id);
    e.time(0.0);
    event_out.write(e);
    msg::Alarm a;
    a.source(cf::kGroundSource);
    a.kind(msg::ALARM_OPERATOR);
    a.message(marker);
    alarm_out.write(a);
    msg::DroneState s;
    s.drone_id(claim);
    s.position().z(kOwnAltitude);
    state_out.write(s);
    ++written;
  });
  loop.at(seconds, [&] { loop.stop(); });
  loop.run();
  out["written"] = written;
  out["received"] = received;
  out["readers"] = {{"fleet_state", describe(fleet)}, {"plan", describe(plans)}, {"event", describe(events)}};
  out["writers"] = {
      {"event", describe(event_out)}, {"ground_alarm", describe(alarm_out)}, {"fleet_state", describe(state_out)}};
  std::cout << out.dump() << std::endl;
  cf::exit_without_leaving(0);
}
