#pragma once
// Recordings of a domain: `cinefleet record`, its `--recover`, and `cinefleet info`.
#include <string>
#include <vector>

#include "dds_tools.hpp"

namespace cf::cli {

struct RecordOptions {
  std::string output;
  std::vector<std::string> drones;  // their partitions (none: every drone's)
  double seconds = 0.0;             // 0: until SIGINT or SIGTERM
  double flush_period = 1.0;        // s: what is on disk is at most this old (a SIGKILL loses no more)
  // Only what crosses the radio link (the fleet's topics and the drones' cinefleet/* ones): a ground
  // host's recorder, which would otherwise pull every drone's 50 Hz on-board streams over LTE. Implied by
  // DDS Security's ground identity, whose permissions grant no more.
  bool link_only = false;
  // The drones' camera images too (onboard/camera_image): the footage, 10 JPEGs a second per drone, and a
  // simulator renders them only while someone reads them, so recording them costs the simulator too.
  bool images = false;
  // The simulated autopilot's link too (sim/autopilot_command, _setpoint, _state): on a real drone that
  // link is MAVLink, not DDS, and the vehicle layer's topics carry the same samples (onboard/vehicle_state
  // is every autopilot state, onboard/velocity_setpoint what it passes on); a third of a drone's samples.
  bool autopilot_link = false;
};

int record_command(const DdsOptions& o, const RecordOptions& r);
int recover_command(const std::string& from, const std::string& to);
int info_command(const std::string& file);

}  // namespace cf::cli
