#include "cf/test/firmware.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/file.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <span>
#include <thread>

#include "cf/common/geodesy.hpp"
#include "cf/common/mavlink/frame.hpp"
#include "cf/common/mavlink/link.hpp"
#include "cf/common/mavlink/message.hpp"
#include "cf/common/mavlink/payload.hpp"
#include "cf/common/mission/mission_loader.hpp"
#include "cf/test/support.hpp"
#include "cf/ual/mavlink/arming_readiness.hpp"
#include "cf/ual/mavlink_vehicle.hpp"

namespace cf::test {

namespace fs = std::filesystem;

namespace {

std::string firmware_dir() {
  const char* env = std::getenv("CF_FIRMWARE_DIR");
  return env != nullptr ? env : CF_FIRMWARE_DIR;
}

std::string ardupilot_binary() {
  return firmware_dir() + "/ardupilot/arducopter";
}
std::string px4_binary() {
  return firmware_dir() + "/px4/bin/px4";
}

// Instances of a firmware that no other test holds: a lock file each, kept until the process exits.
std::vector<int> take_instances(FirmwareKind kind, std::size_t n, std::vector<int>& locks) {
  const int limit = kind == FirmwareKind::Px4 ? 10 : 30;  // PX4 instances from 10 on share one port
  for (int first = 0; first + static_cast<int>(n) <= limit; ++first) {
    std::vector<int> fds;
    for (int k = first; k < first + static_cast<int>(n); ++k) {
      const std::string lock =
          std::string("/tmp/cinefleet-sitl-") + to_string(kind) + "-" + std::to_string(k) + ".lock";
      const int fd = ::open(lock.c_str(), O_CREAT | O_RDWR, 0666);
      if (fd < 0 || ::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        if (fd >= 0) ::close(fd);
        break;
      }
      fds.push_back(fd);
    }
    if (fds.size() == n) {
      locks.insert(locks.end(), fds.begin(), fds.end());
      std::vector<int> out;
      for (std::size_t k = 0; k < n; ++k) out.push_back(first + static_cast<int>(k));
      return out;
    }
    for (const int fd : fds) ::close(fd);
  }
  return {};
}

std::string newest_file(const std::string& dir, const std::string& extension) {
  std::string best;
  fs::file_time_type when{};
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec)) {
    if (!e.is_regular_file() || e.path().extension() != extension) continue;
    if (best.empty() || e.last_write_time() > when) {
      best = e.path().string();
      when = e.last_write_time();
    }
  }
  return best;
}

}  // namespace

// Forwards UDP both ways between an autopilot (who sends to `listen`) and a vehicle layer listening on
// `forward`, passing nothing while cut.
class UdpRelay {
 public:
  UdpRelay(int listen, int forward) : forward_(forward) {
    a_ = bound_socket(listen);
    b_ = bound_socket(0);
    thread_ = std::thread([this] { run(); });
  }
  ~UdpRelay() {
    stop_ = true;
    thread_.join();
    ::close(a_);
    ::close(b_);
  }
  UdpRelay(const UdpRelay&) = delete;
  UdpRelay& operator=(const UdpRelay&) = delete;
  void cut(bool c) { cut_ = c; }
  void drive(std::optional<Vec3> v) {
    const std::lock_guard lock(mutex_);
    drive_ = v;
  }

 private:
  static int bound_socket(int port) {
    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
    return fd;
  }
  void run() {
    std::array<std::uint8_t, 4096> buf{};
    sockaddr_in layer{};
    layer.sin_family = AF_INET;
    layer.sin_port = htons(static_cast<std::uint16_t>(forward_));
    layer.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    while (!stop_) {
      std::array<pollfd, 2> p{{{a_, POLLIN, 0}, {b_, POLLIN, 0}}};
      if (::poll(p.data(), p.size(), 50) <= 0) continue;
      if ((p[0].revents & POLLIN) != 0) {
        socklen_t len = sizeof autopilot_;
        const auto n = ::recvfrom(a_, buf.data(), buf.size(), 0, reinterpret_cast<sockaddr*>(&autopilot_), &len);
        heard_ = true;
        if (n > 0 && !cut_)
          ::sendto(b_, buf.data(), static_cast<std::size_t>(n), 0, reinterpret_cast<sockaddr*>(&layer), sizeof layer);
      }
      if ((p[1].revents & POLLIN) != 0) {
        const auto n = ::recv(b_, buf.data(), buf.size(), 0);
        if (n <= 0 || cut_ || !heard_) continue;
        const auto out = driven(std::span<const std::uint8_t>(buf.data(), static_cast<std::size_t>(n)));
        ::sendto(a_, out.data(), out.size(), 0, reinterpret_cast<sockaddr*>(&autopilot_), sizeof autopilot_);
      }
    }
  }
  // The layer's bytes, its setpoints replaced while driven (every frame read and written again).
  std::vector<std::uint8_t> driven(std::span<const std::uint8_t> bytes) {
    const auto frames = parser_.push(bytes);
    std::optional<Vec3> v;
    {
      const std::lock_guard lock(mutex_);
      v = drive_;
    }
    if (!v) return {bytes.begin(), bytes.end()};
    std::vector<std::uint8_t> out;
    for (auto f : frames) {
      if (f.message_id == kSetPositionTargetLocalNed) {
        const mavlink::Message m(f);
        const double velocity_only = 0b110111000111;  // position, acceleration, yaw and its rate ignored
        auto replaced =
            mavlink::make_frame("SET_POSITION_TARGET_LOCAL_NED", {{"time_boot_ms", m.get("time_boot_ms")},
                                                                  {"target_system", m.get("target_system")},
                                                                  {"target_component", m.get("target_component")},
                                                                  {"coordinate_frame", m.get("coordinate_frame")},
                                                                  {"type_mask", velocity_only},
                                                                  {"vx", v->x()},
                                                                  {"vy", v->y()},
                                                                  {"vz", v->z()}});
        if (replaced) {
          replaced->sequence = f.sequence;
          replaced->system_id = f.system_id;
          replaced->component_id = f.component_id;
          f = *replaced;
        }
      }
      if (const auto encoded = mavlink::encode(f)) out.insert(out.end(), encoded->begin(), encoded->end());
    }
    return out;
  }
  static constexpr std::uint32_t kSetPositionTargetLocalNed = 84;
  mavlink::FrameParser parser_;  // of the layer's bytes, followed all along (a frame may span two reads)
  std::mutex mutex_;
  std::optional<Vec3> drive_;
  int forward_;
  int a_ = -1, b_ = -1;
  sockaddr_in autopilot_{};
  bool heard_ = false;
  std::atomic<bool> cut_{false};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

const char* to_string(FirmwareKind k) {
  return k == FirmwareKind::Px4 ? "px4" : "ardupilot";
}

std::string firmware_missing(FirmwareKind k) {
  const std::string binary = k == FirmwareKind::Px4 ? px4_binary() : ardupilot_binary();
  if (!fs::exists(binary)) return std::string(to_string(k)) + " SITL not found at " + binary + " (CF_FIRMWARE_DIR)";
  return {};
}

std::vector<std::string> firmware_run_args() {
  return {"--set", "ual.backend=mavlink", "--set", "simulator.vehicles=none"};
}

FirmwareFleet::FirmwareFleet(FirmwareKind kind, const std::string& mission_file, const std::string& dir,
                             FirmwareOptions options, const std::vector<std::string>& drones)
    : kind_(kind), o_(std::move(options)), dir_(dir), mission_file_(mission_file) {
  const auto load = load_mission_file(mission_file);
  if (!load.mission) return;
  const LocalFrame frame(load.mission->origin);
  std::vector<const DroneSpec*> chosen;
  for (const auto& d : load.mission->drones) {
    if (drones.empty() || std::find(drones.begin(), drones.end(), d.id) != drones.end()) chosen.push_back(&d);
  }
  const auto instances = take_instances(kind, chosen.size(), instance_locks_);
  if (instances.size() != chosen.size()) return;
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    Vehicle v;
    v.drone = chosen[i]->id;
    v.instance = instances[i];
    // PX4 instance N sends to 14540 + N; ArduPilot where it is told. The vehicle layer listens beyond.
    v.autopilot_port = kind == FirmwareKind::Px4 ? 14540 + v.instance : 14650 + v.instance;
    v.layer_port = (kind == FirmwareKind::Px4 ? 14700 : 14750) + v.instance;
    v.dir = dir + "/" + v.drone;
    const GeoPoint home = frame.to_geo(chosen[i]->home);
    v.lat = home.lat, v.lon = home.lon, v.alt = home.alt;
    fs::create_directories(v.dir);
    relays_[v.drone] = std::make_unique<UdpRelay>(v.autopilot_port, v.layer_port);
    vehicles_.push_back(v);
  }
  for (auto& v : vehicles_) start(v);
}

void FirmwareFleet::start(Vehicle& v) {
  auto params = o_.params;
  const auto own = o_.drone_params.find(v.drone);
  if (own != o_.drone_params.end()) params.insert(params.end(), own->second.begin(), own->second.end());
  for (const auto& p : params) v.params.push_back(p.first);
  char home[96];
  if (kind_ == FirmwareKind::ArduPilot) {
    if (o_.gimbal) {
      // A three-axis servo mount: roll, tilt and pan on servos 9 to 11, with its axes' ranges.
      params.insert(params.begin(), {{"MNT1_TYPE", "1"},
                                     {"SERVO9_FUNCTION", "8"},
                                     {"SERVO10_FUNCTION", "7"},
                                     {"SERVO11_FUNCTION", "6"},
                                     {"MNT1_ROLL_MIN", "-30"},
                                     {"MNT1_ROLL_MAX", "30"},
                                     {"MNT1_PITCH_MIN", "-90"},
                                     {"MNT1_PITCH_MAX", "20"},
                                     {"MNT1_YAW_MIN", "-180"},
                                     {"MNT1_YAW_MAX", "180"}});
    }
    std::ofstream parm(v.dir + "/test.parm");
    for (const auto& [name, value] : params) parm << name << " " << value << "\n";
    std::snprintf(home, sizeof home, "%.8f,%.8f,%.2f,0", v.lat, v.lon, v.alt);
    v.pid = start_process(
        {"/usr/bin/env", "-C", v.dir, ardupilot_binary(), "--model", "+", "--speedup",
         std::to_string(std::max(o_.boot_speedup, o_.speedup)), "--defaults",
         firmware_dir() + "/ardupilot/copter.parm," + v.dir + "/test.parm", "-I", std::to_string(v.instance), "--wipe",
         "--home", home, "--serial0", "udpclient:127.0.0.1:" + std::to_string(v.autopilot_port)},
        v.dir + "/sitl.log");
    return;
  }
  // PX4 runs its shell commands (px4-param, ...) through links to itself beside it.
  const std::string bin = dir_ + "/px4bin";
  if (!fs::exists(bin + "/px4")) {
    fs::create_directories(bin);
    fs::create_symlink(px4_binary(), bin + "/px4");
    for (const auto& e : fs::directory_iterator(firmware_dir() + "/px4/bin")) {
      const std::string name = e.path().filename().string();
      if (name.rfind("px4-", 0) != 0) continue;
      if (name == "px4-alias.sh") {
        fs::create_symlink(e.path(), bin + "/" + name);
      } else {
        fs::create_symlink("px4", bin + "/" + name);
      }
    }
  }
  if (o_.gimbal) params.insert(params.begin(), {{"MNT_MODE_IN", "4"}, {"MNT_MODE_OUT", "0"}});
  params.insert(params.begin(), {"COM_RCL_EXCEPT", "4"});
  std::vector<std::string> argv{
      "/usr/bin/env", "-C", v.dir, "PX4_SYS_AUTOSTART=10040", "PX4_SIMULATOR=sihsim", "PX4_SIM_MODEL=sihsim_quadx"};
  std::snprintf(home, sizeof home, "%.8f", v.lat);
  argv.push_back(std::string("PX4_HOME_LAT=") + home);
  std::snprintf(home, sizeof home, "%.8f", v.lon);
  argv.push_back(std::string("PX4_HOME_LON=") + home);
  argv.push_back("PX4_HOME_ALT=" + std::to_string(v.alt));
  argv.push_back("PX4_SIM_SPEED_FACTOR=" + std::to_string(o_.speedup));
  for (const auto& [name, value] : params) argv.push_back("PX4_PARAM_" + name + "=" + value);
  argv.insert(argv.end(), {bin + "/px4", "-i", std::to_string(v.instance), "-d", firmware_dir() + "/px4/etc"});
  v.pid = start_process(argv, v.dir + "/sitl.log");
}

namespace {

// The vehicle layer's own judgement of one autopilot, on the relay's far end: its readiness to arm.
struct ReadinessProbe {
  std::unique_ptr<mavlink::Link> link;
  mavlink::FrameParser parser;
  std::unique_ptr<ual::MavlinkVehicle> vehicle;
  std::uint8_t sequence = 0;
  bool ready = false;
  int speedup_sets = 0;  // PARAM_SET SIM_SPEEDUP sent (ArduPilot, once ready)
  double last_set = -1e9;
  // The parameters it was started with that it has not yet answered for: a firmware ignores one it does
  // not know without a word, and a test would go on without what it set up.
  std::set<std::string> unread;
  int read_rounds = 0;
  double last_read = -1e9;
};

constexpr std::uint32_t kParamValue = 22;
// Asked for again every half second, ten times: ArduPilot answers in a few frames, PX4 within a second.
constexpr int kReadRounds = 10;
constexpr double kReadPeriod = 0.5;

void send_frame(ReadinessProbe& p, const mavlink::Frame& f) {
  mavlink::Frame out = f;
  out.sequence = p.sequence++;
  if (auto bytes = mavlink::encode(out)) (void)p.link->send(*bytes);
}

void set_speedup(ReadinessProbe& p, double speedup) {
  const auto* info = mavlink::find_message("PARAM_SET");
  mavlink::PayloadWriter w(*info);
  (void)w.set("param_value", speedup);
  (void)w.set("target_system", *p.vehicle->autopilot_system());
  (void)w.set("target_component", 1);
  (void)w.set_text("param_id", "SIM_SPEEDUP");
  (void)w.set("param_type", 9);  // MAV_PARAM_TYPE_REAL32
  mavlink::Frame f;
  f.message_id = info->id;
  f.system_id = 191, f.component_id = 191;
  f.payload = w.bytes();
  send_frame(p, f);
}

void request_unread(ReadinessProbe& p) {
  const auto* info = mavlink::find_message("PARAM_REQUEST_READ");
  for (const auto& name : p.unread) {
    mavlink::PayloadWriter w(*info);
    (void)w.set("target_system", *p.vehicle->autopilot_system());
    (void)w.set("target_component", 1);
    (void)w.set("param_index", -1);  // by its name
    (void)w.set_text("param_id", name);
    mavlink::Frame f;
    f.message_id = info->id;
    f.system_id = 191, f.component_id = 191;
    f.payload = w.bytes();
    send_frame(p, f);
  }
}

// One step of a probe at `now` (s since the wait began): frames in, the layer's heartbeat and requests out.
void step(ReadinessProbe& p, double now) {
  std::array<std::uint8_t, 4096> buf{};
  const auto n = p.link->receive(buf, std::chrono::milliseconds(2));
  if (n && *n > 0) {
    for (const auto& f : p.parser.push(std::span(buf.data(), *n))) {
      if (f.message_id == kParamValue) p.unread.erase(mavlink::Message(f).text("param_id"));
      (void)p.vehicle->on_frame(f, now);
    }
  }
  if (p.vehicle->autopilot_system() && !p.unread.empty() && p.read_rounds < kReadRounds &&
      now - p.last_read > kReadPeriod) {
    request_unread(p);
    ++p.read_rounds, p.last_read = now;
  }
  p.vehicle->update(now);
  if (!p.ready && p.vehicle->autopilot_system() && !ual::arming_blocker(p.vehicle->telemetry())) p.ready = true;
}

}  // namespace

std::string FirmwareFleet::wait_ready(std::chrono::seconds timeout) {
  if (vehicles_.empty()) return "no vehicle started (mission not loaded, or no free SITL instance)";
  const auto load = load_mission_file(mission_file_);
  // PX4's notices read in words while it gets ready, as the drone's layer reads them.
  std::shared_ptr<const ual::Px4Events> words;
  if (kind_ == FirmwareKind::Px4) {
    if (auto events = ual::Px4Events::load(firmware_dir() + "/px4/etc/extras/all_events.json.xz"))
      words = std::make_shared<const ual::Px4Events>(std::move(*events));
  }
  std::vector<ReadinessProbe> probes(vehicles_.size());
  for (std::size_t i = 0; i < vehicles_.size(); ++i) {
    auto link = mavlink::open_link("udp://127.0.0.1:" + std::to_string(vehicles_[i].layer_port));
    if (!link) return link.error().message;
    probes[i].link = std::move(*link);
    ual::MavlinkSettings s;
    s.require_fence = false;
    probes[i].vehicle = std::make_unique<ual::MavlinkVehicle>(
        ual::VehicleSettings{}, s, [&p = probes[i]](const mavlink::Frame& f) { send_frame(p, f); });
    probes[i].vehicle->set_origin(load.mission->origin);
    probes[i].vehicle->set_event_words(words);
    probes[i].unread = {vehicles_[i].params.begin(), vehicles_[i].params.end()};
  }
  const auto t0 = std::chrono::steady_clock::now();
  const bool ardupilot = kind_ == FirmwareKind::ArduPilot;
  for (;;) {
    const double now = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    bool all = true;
    for (auto& p : probes) {
      step(p, now);
      // ArduPilot got ready on its fast boot clock: now to the test's (the answer is not waited for).
      if (p.ready && ardupilot && p.speedup_sets < 3 && now - p.last_set > 0.2) {
        set_speedup(p, o_.speedup);
        ++p.speedup_sets, p.last_set = now;
      }
      all = all && p.ready && (!ardupilot || p.speedup_sets >= 3) && p.unread.empty();
    }
    if (all) return {};
    for (std::size_t i = 0; i < probes.size(); ++i) {
      const auto& p = probes[i];
      if (p.unread.empty() || p.read_rounds < kReadRounds || now - p.last_read < kReadPeriod) continue;
      std::string names;
      for (const auto& name : p.unread) names += (names.empty() ? "" : ", ") + name;
      return vehicles_[i].drone + "'s " + to_string(kind_) + " does not know " + names +
             " (no PARAM_VALUE to PARAM_REQUEST_READ): a parameter it would ignore";
    }
    if (now > static_cast<double>(timeout.count())) {
      std::string why;
      for (std::size_t i = 0; i < probes.size(); ++i) {
        const auto blocker = ual::arming_blocker(probes[i].vehicle->telemetry());
        if (!probes[i].ready) why += vehicles_[i].drone + ": " + blocker.value_or("?") + "; ";
      }
      return "not ready after " + std::to_string(timeout.count()) + " s: " + why;
    }
  }
}

std::vector<std::string> FirmwareFleet::run_args() const {
  std::vector<std::string> out;
  for (const auto& v : vehicles_) {
    out.push_back("--set");
    out.push_back(v.drone + ":ual.mavlink.url=udp://127.0.0.1:" + std::to_string(v.layer_port));
    // PX4's events in words, from the metadata its build ships (as a crew would set it).
    if (kind_ == FirmwareKind::Px4) {
      out.push_back("--set");
      out.push_back(v.drone + ":ual.mavlink.px4_events=" + firmware_dir() + "/px4/etc/extras/all_events.json.xz");
    }
  }
  return out;
}

void FirmwareFleet::drive(const std::string& drone, std::optional<Vec3> ned_velocity) {
  const auto it = relays_.find(drone);
  if (it != relays_.end()) it->second->drive(ned_velocity);
}

void FirmwareFleet::cut_link(const std::string& drone, bool cut) {
  const auto it = relays_.find(drone);
  if (it != relays_.end()) it->second->cut(cut);
}

std::map<std::string, std::string> FirmwareFleet::stop() {
  std::map<std::string, std::string> logs;
  for (auto& v : vehicles_) {
    if (v.pid > 0) stop_process(v.pid);
    v.pid = -1;
    const std::string log = newest_file(v.dir, kind_ == FirmwareKind::Px4 ? ".ulg" : ".BIN");
    if (!log.empty()) logs[v.drone] = log;
  }
  return logs;
}

FirmwareFleet::~FirmwareFleet() {
  stop();
  relays_.clear();
  for (const int fd : instance_locks_) ::close(fd);
}

}  // namespace cf::test
