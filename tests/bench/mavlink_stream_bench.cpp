// The vehicle layer's MAVLink backend streaming to an
// autopilot over UDP loopback, as on a drone's companion computer, for 20 s of wall time:
//  - the executor's setpoints at 50 Hz (each forwarded as it comes), and the stream with the executor
//    silent (the 30 Hz stream alone, a hold);
//  - at the autopilot's end: the setpoints' rate and gaps, and each one's latency from the layer's
//    call to its frame parsed there (the send, the kernel's loopback, the parse; not the autopilot);
//  - the whole way on a drone: setpoints written on the DDS topic onboard/velocity_setpoint (as the
//    shot executor does) to a cinefleet-ual process with the MAVLink backend, each one's latency from
//    the write to its SET_POSITION_TARGET_LOCAL_NED parsed at the autopilot's end.
// Prints medians and 99th percentiles (docs/benchmarks.md).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "cf/common/mavlink/frame.hpp"
#include "cf/common/mavlink/link.hpp"
#include "cf/common/mavlink/message.hpp"
#include "cf/components/endpoints.hpp"
#include "cf/test/support.hpp"
#include "cf/ual/mavlink_vehicle.hpp"

namespace {

using Clock = std::chrono::steady_clock;
namespace mav = cf::mavlink;

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}

// The autopilot's end: answers commands (accepted), sends HEARTBEAT and positions at 50 Hz, and notes
// when each setpoint arrived (by its vx, which the layer's end makes unique).
class AutopilotEnd {
 public:
  explicit AutopilotEnd(int port) : link_(mav::open_link("udp://127.0.0.1:" + std::to_string(port)).value()) {}
  void run(const std::atomic<bool>& stop, Clock::time_point start) {
    std::array<std::uint8_t, 2048> buffer{};
    auto next_telemetry = Clock::now();
    std::uint8_t seq = 0;
    auto send = [&](cf::Result<mav::Frame> f) {
      if (!f) return;
      f->system_id = 1, f->component_id = 1, f->sequence = seq++;
      if (auto b = mav::encode(*f)) (void)link_->send(*b);
    };
    while (!stop) {
      const auto n = link_->receive(buffer, std::chrono::milliseconds(1));
      const double t = std::chrono::duration<double>(Clock::now() - start).count();
      if (n && *n > 0) {
        for (const auto& f : parser_.push(std::span<const std::uint8_t>(buffer.data(), *n))) {
          const mav::Message m(f);
          if (f.message_id == 84) {
            const std::lock_guard lock(mutex_);
            arrivals_.push_back(t);
            arrived_[static_cast<long>(std::lround(m.get("vx") * 1e4))] = t;
          } else if (f.message_id == 76) {
            send(
                mav::make_frame("COMMAND_ACK", {{"command", m.get("command")}, {"result", 0}, {"target_system", 191}}));
          }
        }
      }
      if (Clock::now() >= next_telemetry) {
        next_telemetry += std::chrono::milliseconds(20);
        const double boot = std::floor(t * 1000.0);
        send(mav::make_frame("HEARTBEAT", {{"autopilot", 12}, {"base_mode", 129}, {"custom_mode", 6 << 16}}));
        send(mav::make_frame("EXTENDED_SYS_STATE", {{"landed_state", 2}}));
        send(mav::make_frame("LOCAL_POSITION_NED", {{"time_boot_ms", boot}, {"z", -10.0}}));
        send(mav::make_frame("GLOBAL_POSITION_INT",
                             {{"time_boot_ms", boot}, {"lat", 374000000}, {"lon", -60000000}, {"alt", 30000}}));
      }
    }
  }
  std::vector<double> arrivals() {
    const std::lock_guard lock(mutex_);
    return arrivals_;
  }
  std::map<long, double> arrived() {
    const std::lock_guard lock(mutex_);
    return arrived_;
  }
  void clear() {
    const std::lock_guard lock(mutex_);
    arrivals_.clear();
    arrived_.clear();
  }

 private:
  std::unique_ptr<mav::Link> link_;
  mav::FrameParser parser_;
  std::mutex mutex_;
  std::vector<double> arrivals_;
  std::map<long, double> arrived_;
};

struct Phase {
  double rate_hz, gap_p50_ms, gap_p99_ms, latency_p50_us, latency_p99_us;
  std::size_t lost;
};

Phase phase_of(const std::vector<double>& arrivals, const std::map<long, double>& arrived,
               const std::map<long, double>& sent, double seconds) {
  std::vector<double> gaps, latency;
  for (std::size_t i = 1; i < arrivals.size(); ++i) gaps.push_back((arrivals[i] - arrivals[i - 1]) * 1e3);
  std::size_t lost = 0;
  for (const auto& [id, t] : sent) {
    const auto it = arrived.find(id);
    if (it == arrived.end()) {
      ++lost;
    } else {
      latency.push_back((it->second - t) * 1e6);
    }
  }
  return Phase{static_cast<double>(arrivals.size()) / seconds,
               percentile(gaps, 0.5),
               percentile(gaps, 0.99),
               percentile(latency, 0.5),
               percentile(latency, 0.99),
               lost};
}

// The whole way: a cinefleet-ual process (MAVLink backend, its url pointed at the autopilot's end) takes
// the setpoints this process writes on DDS at 50 Hz, after 3 s to connect and take the stream.
Phase through_dds(AutopilotEnd& autopilot, int port, Clock::time_point start, double seconds) {
  const int domain = cf::test::unique_domain_id();
  const int ual = cf::test::start_process(
      {cf::test::bin("cinefleet-ual"), "--drone", "drone1", "--domain", std::to_string(domain), "--set",
       "ual.backend=mavlink", "--set", "ual.mavlink.url=udpout://127.0.0.1:" + std::to_string(port), "--set",
       "ual.mavlink.require_fence=false"},
      "/tmp/cinefleet-mavlink-stream-bench-ual.log");
  cf::Participant::Options o;
  o.domain = domain;
  o.name = "mavlink-stream-bench";
  auto participant = cf::Participant::create(o);
  if (!participant || ual < 0) {
    std::fprintf(stderr, "no participant or no cinefleet-ual\n");
    std::exit(1);
  }
  cf::Writer<cf::msg::Plan> plan(**participant, cf::topics::plan);
  cf::Writer<cf::msg::VelocitySetpoint> setpoints(**participant, cf::topics::velocity_setpoint.on("drone1"));
  cf::msg::Plan p;  // only what the MAVLink backend takes from it: the mission origin
  p.drone_id("drone1");
  p.revision(1);
  p.origin().lat(37.4);
  p.origin().lon(-6.0);
  p.origin().alt(20.0);
  plan.write(p);
  const auto now = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  std::map<long, double> sent;
  long id = 1;
  auto publish = [&](double until, bool count) {
    auto next = Clock::now();
    while (now() < until) {
      std::this_thread::sleep_until(next);
      next += std::chrono::milliseconds(20);
      const double vx = static_cast<double>(id) * 1e-4;
      cf::msg::VelocitySetpoint sp;
      sp.drone_id("drone1");
      sp.seq(static_cast<std::uint64_t>(id));
      sp.velocity().y(vx);
      sp.role(cf::msg::ROLE_SHOOTING);
      if (count) sent[id] = now();
      setpoints.write(sp);
      ++id;
    }
  };
  publish(now() + 3.0, false);
  autopilot.clear();
  const double from = now();
  publish(from + seconds, true);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  cf::test::stop_process(ual);
  const auto arrivals = autopilot.arrivals();
  std::vector<double> during;
  for (const double t : arrivals) {
    if (t <= from + seconds) during.push_back(t);
  }
  return phase_of(during, autopilot.arrived(), sent, seconds);
}

}  // namespace

int main() {
  const int port = 24950;
  AutopilotEnd autopilot(port);
  std::atomic<bool> stop{false};
  const auto start = Clock::now();
  std::thread autopilot_thread([&] { autopilot.run(stop, start); });
  auto link = mav::open_link("udpout://127.0.0.1:" + std::to_string(port)).value();
  std::uint8_t seq = 0;
  cf::ual::MavlinkVehicle vehicle(cf::ual::VehicleSettings{}, cf::ual::MavlinkSettings{}, [&](const mav::Frame& f) {
    mav::Frame out = f;
    out.sequence = seq++;
    if (auto b = mav::encode(out)) (void)link->send(*b);
  });
  vehicle.set_origin({37.4, -6.0, 20.0});
  mav::FrameParser parser;
  const auto now = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  std::array<std::uint8_t, 2048> buffer{};
  // The layer's loop: its link read, its 30 Hz update, and (in the first phase) the executor at 50 Hz.
  auto run = [&](double seconds, bool executor, std::map<long, double>& sent) {
    const double until = now() + seconds;
    double next_update = now(), next_setpoint = now();
    long id = 1;
    while (now() < until) {
      const auto n = link->receive(buffer, std::chrono::milliseconds(1));
      if (n && *n > 0) {
        for (const auto& f : parser.push(std::span<const std::uint8_t>(buffer.data(), *n)))
          (void)vehicle.on_frame(f, now());
      }
      if (now() >= next_update) {
        next_update += 1.0 / 30.0;
        vehicle.update(now());
        vehicle.tick(now());
      }
      if (executor && now() >= next_setpoint && vehicle.flight_state() == cf::FlightState::FlyingAuto) {
        next_setpoint += 0.02;
        const double vx = static_cast<double>(id) * 1e-4;  // east: NED vy; unique per setpoint
        sent[std::lround(vx * 1e4)] = now();
        (void)vehicle.set_velocity(cf::Vec3(0.0, vx, 0.0), 0.0, now(), cf::AvoidanceRole::Shooting);
        ++id;
      }
    }
  };
  std::map<long, double> sent;
  run(2.0, false, sent);  // connect
  auto measure = [&](double seconds, bool executor) {
    autopilot.clear();
    sent.clear();
    run(seconds, executor, sent);
    std::map<long, double> none;
    run(0.1, false, none);  // the last ones on their way
    return phase_of(autopilot.arrivals(), autopilot.arrived(), sent, seconds);
  };
  const Phase shooting = measure(10.0, true);
  const Phase silent = measure(10.0, false);
  stop = true;
  autopilot_thread.join();
  AutopilotEnd companion_autopilot(port + 1);
  stop = false;
  std::thread companion_thread([&] { companion_autopilot.run(stop, start); });
  const Phase dds = through_dds(companion_autopilot, port + 1, start, 10.0);
  stop = true;
  companion_thread.join();
  std::printf(
      "| stream | setpoints/s at the autopilot | gap p50 ms | gap p99 ms | latency p50 us | latency p99 us | lost |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  std::printf("| executor at 50 Hz, each forwarded | %.1f | %.1f | %.1f | %.0f | %.0f | %zu |\n", shooting.rate_hz,
              shooting.gap_p50_ms, shooting.gap_p99_ms, shooting.latency_p50_us, shooting.latency_p99_us,
              shooting.lost);
  std::printf("| executor silent (the 30 Hz stream) | %.1f | %.1f | %.1f | | | |\n", silent.rate_hz, silent.gap_p50_ms,
              silent.gap_p99_ms);
  std::printf("| from the DDS topic, through a cinefleet-ual process | %.1f | %.1f | %.1f | %.0f | %.0f | %zu |\n",
              dds.rate_hz, dds.gap_p50_ms, dds.gap_p99_ms, dds.latency_p50_us, dds.latency_p99_us, dds.lost);
  return 0;
}
