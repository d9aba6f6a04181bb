// cinefleet-cyclone-peer: another vendor's DDS on cinefleet's topics. Built with Eclipse
// Cyclone DDS from the same idl/ files (idlc), it knows of cinefleet only the topic names, partitions and
// QoS of components/include/cf/components/topic_table.hpp and deploy/qos/loopback.xml. It reads one
// drone's telemetry (cinefleet/fleet_state in that drone's partition) and, once the drone's clock says
// --send-at, writes the given events on cinefleet/event as the ground would. It prints what it read and
// wrote as one JSON object, for the interop test to check.
#include <dds/dds.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "drone_state.h"
#include "event.h"

namespace {

using nlohmann::json;

struct Options {
  int domain = 0;
  std::string drone = "drone1";
  std::string mission_id;
  double send_at = 0.0;
  std::vector<std::string> events;  // ID=TIME
  int readers = 1;
  double timeout = 120.0;
};

// Cyclone finds nobody without multicast unless it probes its peers: loopback only, unicast to every
// participant index the Fast DDS processes of one run can take (they probe up to 64: loopback.xml).
std::string cyclone_config() {
  return "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface address=\"127.0.0.1\"/>"
         "</Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery>"
         "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>64</MaxAutoParticipantIndex>"
         "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>";
}

const char* flight_state_name(cinefleet_msg_FlightState s) {
  switch (s) {
    case cinefleet_msg_FLIGHT_LANDED_DISARMED:
      return "landed-disarmed";
    case cinefleet_msg_FLIGHT_LANDED_ARMED:
      return "landed-armed";
    case cinefleet_msg_FLIGHT_TAKING_OFF:
      return "taking-off";
    case cinefleet_msg_FLIGHT_FLYING_AUTO:
      return "flying";
    case cinefleet_msg_FLIGHT_LANDING:
      return "landing";
    case cinefleet_msg_FLIGHT_EMERGENCY:
      return "emergency";
  }
  return "unknown";
}

json state_json(const cinefleet_msg_DroneState& s) {
  return {{"drone_id", s.drone_id},
          {"stamp", s.stamp},
          {"position", {s.position.x, s.position.y, s.position.z}},
          {"geo", {s.geo.lat, s.geo.lon, s.geo.alt}},
          {"battery", s.battery},
          {"satellites", s.gps.satellites},
          {"flight_state", flight_state_name(s.flight_state)}};
}

// What it read of the drone: every sample's fields checked on the way (names, monotonic stamps).
struct StateLog {
  int samples = 0;
  int foreign = 0;       // samples naming another drone than the partition's
  int out_of_order = 0;  // stamps not increasing
  json first, last;
  std::vector<std::string> flight_states;  // in the order seen, without repeats
  double max_altitude = 0.0;

  void add(const cinefleet_msg_DroneState& s, const std::string& drone) {
    if (drone != s.drone_id) ++foreign;
    const json j = state_json(s);
    if (samples > 0 && s.stamp <= last["stamp"].get<double>()) ++out_of_order;
    if (samples == 0) first = j;
    last = j;
    ++samples;
    max_altitude = std::max(max_altitude, s.position.z);
    const std::string fs = flight_state_name(s.flight_state);
    if (flight_states.empty() || flight_states.back() != fs) flight_states.push_back(fs);
  }
  [[nodiscard]] bool flew_and_landed() const {
    const bool flew = std::find(flight_states.begin(), flight_states.end(), "flying") != flight_states.end();
    return flew && flight_states.back() == "landed-disarmed";
  }
};

int check(dds_return_t rc, const char* what) {
  if (rc < 0) {
    std::fprintf(stderr, "cinefleet-cyclone-peer: %s: %s\n", what, dds_strretcode(rc));
    std::exit(1);
  }
  return rc;
}

int run(const Options& o) {
  const auto id = static_cast<dds_domainid_t>(o.domain);
  const dds_entity_t domain = dds_create_domain(id, cyclone_config().c_str());
  check(domain, "dds_create_domain");
  const dds_entity_t participant = check(dds_create_participant(id, nullptr, nullptr), "dds_create_participant");

  // Telemetry: best effort (the writers' telemetry profile), in the drone's partition.
  const dds_entity_t state_topic =
      check(dds_create_topic(participant, &cinefleet_msg_DroneState_desc, "cinefleet/fleet_state", nullptr, nullptr),
            "topic cinefleet/fleet_state");
  dds_qos_t* sub_qos = dds_create_qos();
  const std::string partition = "cinefleet.vehicle." + o.drone;
  dds_qset_partition1(sub_qos, partition.c_str());
  const dds_entity_t subscriber = check(dds_create_subscriber(participant, sub_qos, nullptr), "subscriber");
  dds_delete_qos(sub_qos);
  dds_qos_t* reader_qos = dds_create_qos();
  dds_qset_reliability(reader_qos, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_history(reader_qos, DDS_HISTORY_KEEP_LAST, 16);
  const dds_entity_t reader = check(dds_create_reader(subscriber, state_topic, reader_qos, nullptr), "reader");
  dds_delete_qos(reader_qos);

  // Events: the mission_state profile (reliable, transient local, the latest per event).
  const dds_entity_t event_topic =
      check(dds_create_topic(participant, &cinefleet_msg_Event_desc, "cinefleet/event", nullptr, nullptr),
            "topic cinefleet/event");
  dds_qos_t* writer_qos = dds_create_qos();
  dds_qset_reliability(writer_qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(500));
  dds_qset_durability(writer_qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(writer_qos, DDS_HISTORY_KEEP_LAST, 1);
  const dds_entity_t writer = check(dds_create_writer(participant, event_topic, writer_qos, nullptr), "writer");
  dds_delete_qos(writer_qos);

  StateLog log;
  json written = json::array();
  int matched = 0;
  bool sent = o.events.empty();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.timeout);
  while (std::chrono::steady_clock::now() < deadline && !(sent && log.flew_and_landed())) {
    void* samples[16] = {nullptr};
    dds_sample_info_t infos[16];
    const dds_return_t n = check(dds_take(reader, samples, infos, 16, 16), "dds_take");
    for (int i = 0; i < n; ++i) {
      if (infos[i].valid_data) log.add(*static_cast<const cinefleet_msg_DroneState*>(samples[i]), o.drone);
    }
    if (n > 0) dds_return_loan(reader, samples, n);
    dds_publication_matched_status_t pm{};
    check(dds_get_publication_matched_status(writer, &pm), "publication matched status");
    matched = static_cast<int>(pm.current_count);
    if (!sent && log.samples > 0 && log.last["stamp"].get<double>() >= o.send_at && matched >= o.readers) {
      for (const auto& e : o.events) {
        const auto eq = e.find('=');
        std::string event_id = e.substr(0, eq);
        std::string mission_id = o.mission_id;
        cinefleet_msg_Event sample{};
        sample.event_id = event_id.data();
        sample.mission_id = mission_id.data();
        sample.time = std::stod(e.substr(eq + 1));
        sample.source = cinefleet_msg_EVENT_MANUAL;
        check(dds_write(writer, &sample), "dds_write cinefleet/event");
        written.push_back({{"event_id", event_id}, {"time", sample.time}, {"at", log.last["stamp"]}});
      }
      sent = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const json out{{"states", log.samples},
                 {"foreign", log.foreign},
                 {"out_of_order", log.out_of_order},
                 {"first", log.first},
                 {"last", log.last},
                 {"max_altitude", log.max_altitude},
                 {"flight_states", log.flight_states},
                 {"event_readers", matched},
                 {"written", written}};
  std::printf("%s\n", out.dump().c_str());
  // Written events stay in the writer's history for late joiners until the participant goes.
  dds_delete(domain);
  return sent && log.flew_and_landed() ? 0 : 3;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"Cyclone DDS peer on cinefleet's topics: reads a drone's telemetry and raises events (interop test)"};
  app.add_option("--domain", o.domain, "DDS domain id")->required();
  app.add_option("--drone", o.drone, "the drone whose cinefleet/fleet_state it reads");
  app.add_option("--mission-id", o.mission_id, "mission id the events carry")->required();
  app.add_option("--send-at", o.send_at, "mission time (the drone's stamps) at which it writes the events");
  app.add_option("--event", o.events, "ID=TIME: an event and the mission time it takes effect")
      ->check([](const std::string& s) { return s.find('=') == std::string::npos ? "expected ID=TIME" : ""; });
  app.add_option("--readers", o.readers, "event readers to wait for before writing");
  app.add_option("--timeout", o.timeout, "wall s before it gives up");
  CLI11_PARSE(app, argc, argv);
  return run(o);
}
