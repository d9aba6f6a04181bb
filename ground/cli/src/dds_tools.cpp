#include "dds_tools.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "cf/common/mcap/mcap_reader.hpp"
#include "cf/components/convert.hpp"
#include "cf/components/endpoints.hpp"
#include "cf/components/raw_endpoints.hpp"
#include "cli_participant.hpp"
#include "dds_json.hpp"
#include "run_settings.hpp"

namespace cf::cli {
namespace {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

class Discovery final : public dds::DomainParticipantListener {
 public:
  struct Topic {
    std::string type;
    std::set<std::string> writers, readers;
    std::set<std::string> writer_hosts, reader_hosts;
  };
  void on_participant_discovery(dds::DomainParticipant*, rtps::ParticipantDiscoveryInfo&& info) override {
    std::lock_guard l(m);
    std::ostringstream prefix;
    prefix << info.info.m_guid.guidPrefix;
    names[prefix.str()] = info.info.m_participantName.to_string();
  }
  void on_publisher_discovery(dds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    if (info.status == rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) record(info.info, true);
  }
  void on_subscriber_discovery(dds::DomainParticipant*, rtps::ReaderDiscoveryInfo&& info) override {
    if (info.status == rtps::ReaderDiscoveryInfo::DISCOVERED_READER) record(info.info, false);
  }
  template <typename ProxyData>
  void record(const ProxyData& data, bool writer) {
    std::lock_guard l(m);
    auto& t = topics[data.topicName().to_string()];
    t.type = data.typeName().to_string();
    std::ostringstream g, prefix;
    g << data.guid();
    prefix << data.guid().guidPrefix;
    (writer ? t.writers : t.readers).insert(g.str());
    (writer ? t.writer_hosts : t.reader_hosts).insert(prefix.str());
  }
  std::mutex m;
  std::map<std::string, Topic> topics;
  std::map<std::string, std::string> names;  // guid prefix -> participant name
};

std::string participants(const std::set<std::string>& prefixes, const std::map<std::string, std::string>& names) {
  std::string out;
  for (const auto& p : prefixes) {
    const auto it = names.find(p);
    out += (out.empty() ? "" : ",") + (it == names.end() ? p.substr(0, 8) : it->second);
  }
  return out;
}

}  // namespace

int topics_command(const DdsOptions& o, double seconds) {
  Discovery discovery;
  {
    auto p = make_participant(o, "cinefleet-topics", &discovery);
    if (!p) {
      std::cerr << "cinefleet topics: " << p.error().message << "\n";
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  }
  std::lock_guard l(discovery.m);
  if (discovery.topics.empty()) {
    std::cout << "no topics on domain " << o.domain << " (is a mission running there?)\n";
    return 1;
  }
  std::cout << std::left << std::setw(32) << "TOPIC" << std::setw(34) << "TYPE" << std::setw(8) << "WRITERS"
            << std::setw(8) << "READERS"
            << "PARTICIPANTS (writers -> readers)\n";
  for (const auto& [name, t] : discovery.topics) {
    std::cout << std::left << std::setw(32) << name << std::setw(34) << t.type << std::setw(8) << t.writers.size()
              << std::setw(8) << t.readers.size() << participants(t.writer_hosts, discovery.names) << " -> "
              << participants(t.reader_hosts, discovery.names) << "\n";
  }
  return 0;
}

int echo_command(const DdsOptions& o, const std::string& topic, const std::string& drone, int count, double seconds) {
  auto p = make_participant(o, "cinefleet-echo");
  if (!p) {
    std::cerr << "cinefleet echo: " << p.error().message << "\n";
    return 1;
  }
  const ScaledClock clock(wall_now_ns(), 1.0);
  EventLoop loop(clock);
  int printed = 0;
  bool known = false;
  std::shared_ptr<void> reader;
  topics::for_each_topic([&](const auto& spec) {
    if (spec.name != topic) return;
    known = true;
    using Msg = typename std::decay_t<decltype(spec)>::MsgType;
    const bool onboard = spec.scope == TopicScope::Vehicle;
    const TopicBinding<Msg> binding = !onboard        ? TopicBinding<Msg>(spec)
                                      : drone.empty() ? spec.on_any_vehicle()
                                                      : spec.on(drone);
    reader = std::make_shared<Reader<Msg>>(**p, binding, loop, [&](const Msg& m) {
      std::cout << to_json(m).dump() << std::endl;
      if (count > 0 && ++printed >= count) loop.stop();
    });
  });
  if (!known) {
    std::cerr << "cinefleet echo: unknown topic '" << topic << "'; known topics:";
    topics::for_each_topic([](const auto& spec) { std::cerr << " " << spec.name; });
    std::cerr << "\n";
    return 2;
  }
  if (seconds > 0) loop.at(seconds, [&] { loop.stop(); });
  loop.run();
  return printed > 0 || count == 0 ? 0 : 1;
}

int echo_recorded(const std::string& file, const std::string& topic, const std::string& drone, int count) {
  auto reader = mcap::Reader::open(file);
  if (!reader) {
    std::cerr << "cinefleet echo: " << reader.error().message << "\n";
    return 1;
  }
  int printed = 0, undecodable = 0;
  bool known = false;
  topics::for_each_topic([&](const auto& spec) {
    if (spec.name != topic) return;
    known = true;
    using Msg = typename std::decay_t<decltype(spec)>::MsgType;
    const std::string partition = drone.empty() ? std::string() : vehicle_partition(drone);
    const auto scan = reader->scan([&](const mcap::Schema*, const mcap::Channel& c, const mcap::MessageView& m) {
      const auto t = c.metadata.find("dds_topic");
      if (t == c.metadata.end() || t->second != topic || (count > 0 && printed >= count)) return;
      const auto p = c.metadata.find("dds_partition");
      if (!partition.empty() && (p == c.metadata.end() || p->second != partition)) return;
      Msg msg;
      if (!decode_raw(SerializedBytes(m.data.begin(), m.data.end()), msg)) {
        ++undecodable;
        return;
      }
      std::cout << to_json(msg).dump() << "\n";
      ++printed;
    });
    if (!scan.stopped.empty()) std::cerr << "cinefleet echo: " << file << " stops early: " << scan.stopped << "\n";
  });
  if (!known) {
    std::cerr << "cinefleet echo: unknown topic '" << topic << "'\n";
    return 2;
  }
  if (undecodable > 0) std::cerr << "cinefleet echo: " << undecodable << " recorded samples did not decode\n";
  return printed > 0 ? 0 : 1;
}

int event_command(const DdsOptions& o, const std::string& event_id, double timeout) {
  auto p = make_participant(o, "cinefleet-event");
  if (!p) {
    std::cerr << "cinefleet event: " << p.error().message << "\n";
    return 1;
  }
  const auto prompt = prompt_discovery(o, "cinefleet-event");
  const ScaledClock clock(wall_now_ns(), 1.0);
  EventLoop loop(clock);
  std::optional<msg::Event> raised;
  Reader<msg::Event> events(**p, topics::event, loop, [&](const msg::Event& e) {
    if (e.event_id() == event_id) {
      raised = e;
      loop.stop();
    }
  });
  Writer<msg::EventRequest> requests(**p, topics::event_request);
  // A request is volatile (the event detector's must not be replayed to a controller that restarts), and
  // a reader that matched this writer only on the writer's side yet loses it: again every half second
  // until the event comes (the controller raises an event once; a copy is only logged).
  double sent_at = -1.0;
  loop.every(0.05, [&] {
    if ((sent_at < 0.0 || clock.now() - sent_at >= 0.5) && requests.matched() > 0) {
      msg::EventRequest r;
      r.event_id(event_id);
      r.requester("cinefleet-cli");
      r.source(msg::EVENT_MANUAL);
      r.time(clock.now());
      r.stamp(clock.now());
      requests.write(r);
      sent_at = clock.now();
    }
  });
  loop.at(timeout, [&] { loop.stop(); });
  loop.run();
  if (!raised) {
    std::cerr << "cinefleet event: no mission controller raised " << event_id << " on domain " << o.domain << " within "
              << timeout << " s (unknown event, or no mission running there)\n";
    return 1;
  }
  std::cout << "event " << event_id << " raised at mission time " << std::fixed << std::setprecision(3)
            << raised->time() << " s\n";
  return 0;
}

int status_command(const DdsOptions& o, double seconds) {
  auto p = make_participant(o, "cinefleet-status");
  if (!p) {
    std::cerr << "cinefleet status: " << p.error().message << "\n";
    return 1;
  }
  const ScaledClock clock(wall_now_ns(), 1.0);
  EventLoop loop(clock);
  std::optional<msg::MissionStatus> mission;
  std::map<std::string, msg::SchedulerStatus> schedulers;
  std::map<std::string, msg::DroneState> states;
  Reader<msg::MissionStatus> m_in(**p, topics::mission_status, loop, [&](const msg::MissionStatus& m) { mission = m; });
  Reader<msg::SchedulerStatus> s_in(**p, topics::scheduler_status.on_any_vehicle(), loop,
                                    [&](const msg::SchedulerStatus& s) { schedulers[s.drone_id()] = s; });
  Reader<msg::DroneState> d_in(**p, topics::fleet_state.on_any_vehicle(), loop,
                               [&](const msg::DroneState& s) { states[s.drone_id()] = s; });
  loop.at(seconds, [&] { loop.stop(); });
  loop.run();
  if (!mission && schedulers.empty()) {
    std::cout << "no mission on domain " << o.domain << "\n";
    return 1;
  }
  if (mission) {
    std::cout << "mission " << mission->mission_id() << ": " << mission_state_name(static_cast<int>(mission->state()))
              << " at t=" << std::fixed << std::setprecision(1) << mission->stamp() << " s — " << mission->message()
              << "\n";
  }
  std::cout << std::left << std::setw(12) << "DRONE" << std::setw(12) << "SCHEDULER" << std::setw(9) << "ACTION"
            << std::setw(17) << "FLIGHT" << std::setw(9) << "BATTERY"
            << "POSITION (ENU m)\n";
  for (const auto& [id, s] : schedulers) {
    std::cout << std::left << std::setw(12) << id << std::setw(12) << scheduler_state_name(static_cast<int>(s.state()))
              << std::setw(9) << s.current_action();
    const auto it = states.find(id);
    if (it != states.end()) {
      const auto& st = it->second;
      std::ostringstream pos;
      pos << std::fixed << std::setprecision(1) << st.position().x() << ", " << st.position().y() << ", "
          << st.position().z();
      std::cout << std::setw(17) << flight_state_name(static_cast<int>(st.flight_state())) << std::setw(9)
                << std::setprecision(0) << st.battery() * 100 << pos.str();
    }
    std::cout << (s.reason().empty() ? "" : "  (" + s.reason() + ")") << "\n";
  }
  return 0;
}

namespace {

class DdsMissionWatch final : public MissionWatch {
 public:
  DdsMissionWatch(std::unique_ptr<Participant> p)
      : participant_(std::move(p)),
        clock_(wall_now_ns(), 1.0),
        loop_(clock_),
        reader_(*participant_, topics::mission_status, loop_,
                [this](const msg::MissionStatus& m) {
                  std::lock_guard l(m_);
                  latest_ = {mission_state_name(static_cast<int>(m.state())), m.message()};
                }),
        thread_([this] { loop_.run(); }) {}
  ~DdsMissionWatch() override {
    loop_.stop();
    thread_.join();
  }
  std::optional<std::pair<std::string, std::string>> latest() override {
    std::lock_guard l(m_);
    return latest_;
  }

 private:
  std::unique_ptr<Participant> participant_;
  ScaledClock clock_;
  EventLoop loop_;
  Reader<msg::MissionStatus> reader_;
  std::mutex m_;
  std::optional<std::pair<std::string, std::string>> latest_;
  std::thread thread_;
};

}  // namespace

std::unique_ptr<MissionWatch> MissionWatch::create(const DdsOptions& o, std::string& error) {
  auto p = make_participant(o, "cinefleet-run");
  if (!p) {
    error = p.error().message;
    return nullptr;
  }
  return std::make_unique<DdsMissionWatch>(std::move(*p));
}

Status apply_host_file(const std::string& file, DdsOptions& o) {
  auto settings = host_file_settings(file);
  if (!settings) return settings.error();
  for (const auto& s : *settings) {
    const auto eq = s.find('=');
    const std::string key = s.substr(0, eq);
    if (key != "dds.profiles_file" && key != "dds.initial_peers" && key != "dds.discovery_servers") continue;
    try {
      const YAML::Node value = YAML::Load(s.substr(eq + 1));
      if (key == "dds.profiles_file") o.profiles_file = value.as<std::string>();
      if (key == "dds.initial_peers") o.initial_peers = value.as<std::vector<std::string>>();
      if (key == "dds.discovery_servers") o.discovery_servers = value.as<std::vector<std::string>>();
    } catch (const YAML::Exception& e) {
      return make_error("host file " + file + ": " + key + ": " + e.what());
    }
  }
  return {};
}

}  // namespace cf::cli
