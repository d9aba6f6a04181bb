// A fleet's telemetry without a fleet, for the dashboard's load bench (tests/bench/dashboard_load.py): N
// drones' fleet state at R Hz, each in its drone's partition as its vehicle layer writes it, stamped with
// the mission clock of --epoch-ns (the dashboard's), flying circles; the mission status "running" at 1 Hz.
// Prints how many samples it wrote.
//   cinefleet-fleet-load --domain D --epoch-ns E --mission-id ID [--drones 20] [--rate 10] [--seconds 60]
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <iostream>
#include <thread>

#include "cf/common/clock.hpp"
#include "cf/components/convert.hpp"
#include "cf/components/endpoints.hpp"

int main(int argc, char** argv) {
  CLI::App app("cinefleet-fleet-load: N drones' fleet state at R Hz on a domain (the dashboard's load bench)");
  int domain = 0, drones = 20;
  double rate = 10.0, seconds = 60.0;
  std::int64_t epoch = 0;
  std::string mission_id;
  app.add_option("--domain", domain)->required();
  app.add_option("--epoch-ns", epoch, "mission time 0 (wall ns), the dashboard's")->required();
  app.add_option("--mission-id", mission_id, "the mission the dashboard shows")->required();
  app.add_option("--drones", drones, "drone ids d1..dN (tests/missions/scale/scale_20.yaml's)")->default_val(20);
  app.add_option("--rate", rate)->default_val(10.0);
  app.add_option("--seconds", seconds)->default_val(60.0);
  CLI11_PARSE(app, argc, argv);
  cf::Participant::Options o;
  o.domain = domain;
  o.name = "cinefleet-fleet-load";
  auto p = cf::Participant::create(o);
  if (!p) {
    std::cerr << p.error().message << "\n";
    return 1;
  }
  std::vector<std::unique_ptr<cf::Writer<cf::msg::DroneState>>> writers;
  for (int i = 1; i <= drones; ++i)
    writers.push_back(
        std::make_unique<cf::Writer<cf::msg::DroneState>>(**p, cf::topics::fleet_state.on("d" + std::to_string(i))));
  cf::Writer<cf::msg::MissionStatus> status(**p, cf::topics::mission_status);
  const cf::ScaledClock clock(epoch, 1.0);
  std::this_thread::sleep_for(std::chrono::seconds(2));  // the dashboard matches every writer
  const auto start = std::chrono::steady_clock::now();
  const auto period = std::chrono::duration<double>(1.0 / rate);
  std::uint64_t written = 0;
  for (long k = 0; std::chrono::steady_clock::now() - start < std::chrono::duration<double>(seconds); ++k) {
    std::this_thread::sleep_until(start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(period * k));
    const double t = clock.now();
    for (int i = 0; i < drones; ++i) {
      cf::msg::DroneState s;
      s.drone_id("d" + std::to_string(i + 1));
      s.stamp(t);
      const double a = 0.2 * t + i;
      s.position(cf::convert::to_msg(cf::Vec3(30.0 * std::cos(a) + 10.0 * i, 30.0 * std::sin(a), 10.0)));
      s.velocity(cf::convert::to_msg(cf::Vec3(-6.0 * std::sin(a), 6.0 * std::cos(a), 0.0)));
      s.attitude(cf::convert::to_msg(cf::Quat::Identity()));
      s.yaw(a + M_PI / 2);
      s.battery(0.9);
      s.flight_state(cf::msg::FLIGHT_FLYING_AUTO);
      s.gps().fix(cf::msg::GPS_RTK);
      if (writers[static_cast<std::size_t>(i)]->write(s)) ++written;
    }
    if (k % static_cast<long>(std::max(1.0, rate)) == 0) {
      cf::msg::MissionStatus m;
      m.mission_id(mission_id);
      m.state(cf::msg::MISSION_RUNNING);
      m.stamp(t);
      m.message("load bench");
      status.write(m);
    }
  }
  std::cout << "{\"written\": " << written << "}" << std::endl;
  cf::exit_without_leaving(0);
}
