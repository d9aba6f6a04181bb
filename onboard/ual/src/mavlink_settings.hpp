#pragma once
// ual.mavlink.* read and checked: what the MAVLink backend's vehicle, payload and link are made with.
// An out-of-range value stops start-up with its key.
#include <optional>
#include <string>

#include "cf/common/config.hpp"
#include "cf/common/mavlink/signing.hpp"
#include "cf/ual/mavlink_payload.hpp"
#include "cf/ual/mavlink_vehicle.hpp"

namespace cf::ual {

struct MavlinkBackendSettings {
  std::string url;
  MavlinkSettings vehicle;
  PayloadSettings payload;
  double fence_full_height = 120.0;
  std::string px4_events;  // PX4's events metadata file ("": none)
  std::optional<mavlink::SigningKey> signing_key;
};

Result<MavlinkBackendSettings> read_mavlink_settings(const Config& config);

}  // namespace cf::ual
