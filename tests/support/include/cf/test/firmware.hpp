#pragma once
// The real autopilot firmware for tests: ArduPilot Copter SITL and PX4 SITL with SIH (their builds in
// CF_FIRMWARE_DIR, ../shared beside the source tree by default), one vehicle per drone of a mission, each
// in a folder of its own, homed at its drone's start, its MAVLink link on a port of its own (instances
// are taken with a lock file each, so tests may run side by side), through a relay the test can cut.
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cf/common/geometry.hpp"

namespace cf::test {

enum class FirmwareKind { ArduPilot, Px4 };
const char* to_string(FirmwareKind k);

// Why this firmware cannot run here (its build missing), or empty.
std::string firmware_missing(FirmwareKind k);

struct FirmwareOptions {
  double speedup = 1.0;  // its clock against wall time (ArduPilot's SIM_SPEEDUP, PX4's PX4_SIM_SPEED_FACTOR)
  bool gimbal = true;    // a gimbal on its outputs: ArduPilot's servo mount, PX4's own (MNT_MODE_IN 4)
  // ArduPilot's clock until it is ready (its EKF takes 40 s of its time); 1: switched on with the mission.
  double boot_speedup = 10.0;
  // Parameters for every vehicle before it boots (NAME, value), and for one drone's only.
  std::vector<std::pair<std::string, std::string>> params;
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> drone_params;
};

class UdpRelay;

class FirmwareFleet {
 public:
  // One vehicle of `kind` for each of `drones` of the mission (empty: every drone).
  FirmwareFleet(FirmwareKind kind, const std::string& mission_file, const std::string& dir, FirmwareOptions options,
                const std::vector<std::string>& drones = {});
  ~FirmwareFleet();
  FirmwareFleet(const FirmwareFleet&) = delete;
  FirmwareFleet& operator=(const FirmwareFleet&) = delete;

  [[nodiscard]] FirmwareKind kind() const { return kind_; }
  [[nodiscard]] double speedup() const { return o_.speedup; }
  // Waits until every vehicle is ready to arm as the vehicle layer judges it (GPS, EKF, pre-arm; ArduPilot
  // booted fast and then put to `speedup`), up to `timeout`. Empty, or what it still waits for.
  std::string wait_ready(std::chrono::seconds timeout);
  // `cinefleet run` settings that fly these vehicles (each drone's link; PX4's events metadata).
  [[nodiscard]] std::vector<std::string> run_args() const;
  // Cuts one drone's link to its autopilot both ways (true), or puts it back.
  void cut_link(const std::string& drone, bool cut);
  // A companion gone wrong: every setpoint the drone's vehicle layer sends its autopilot replaced by this
  // velocity (north, east, down; m/s), position and acceleration left out; nullopt: its own again.
  void drive(const std::string& drone, std::optional<Vec3> ned_velocity);
  // Stops every vehicle (its logs closed); each drone's newest log (dataflash .BIN, ulog .ulg), if any.
  std::map<std::string, std::string> stop();

  struct Vehicle {
    std::string drone;
    int instance = 0;
    int autopilot_port = 0;  // where the autopilot sends (the relay listens)
    int layer_port = 0;      // where the vehicle layer listens (udp://:PORT)
    std::string dir;
    int pid = -1;
    double lat = 0.0, lon = 0.0, alt = 0.0;
    std::vector<std::string> params;  // the parameters it was started with, by name
  };
  [[nodiscard]] const std::vector<Vehicle>& vehicles() const { return vehicles_; }

 private:
  void start(Vehicle& v);
  FirmwareKind kind_;
  FirmwareOptions o_;
  std::string dir_;
  std::string mission_file_;
  std::vector<Vehicle> vehicles_;
  std::vector<int> instance_locks_;
  std::map<std::string, std::unique_ptr<UdpRelay>> relays_;
};

// The settings every run on real vehicles has (the MAVLink backend, no simulated vehicles).
std::vector<std::string> firmware_run_args();

}  // namespace cf::test
