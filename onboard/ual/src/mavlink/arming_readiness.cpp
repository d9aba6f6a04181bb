#include "cf/ual/mavlink/arming_readiness.hpp"

#include <spdlog/fmt/fmt.h>

namespace cf::ual {

namespace {

// EKF_STATUS_FLAGS: a horizontal position from an absolute source (the GPS), and "not yet initialised".
constexpr std::uint16_t kEkfPosHorizAbs = 16;
constexpr std::uint16_t kEkfUninitialized = 1024;

}  // namespace

std::optional<std::string> arming_blocker(const Telemetry& t) {
  const auto& st = t.status();
  if (!st.heard) return "no heartbeat yet";
  const VehicleState& v = t.state();
  if (v.gps_fix == GpsFix::NoFix || v.gps_fix == GpsFix::Fix2D) {
    return fmt::format("no 3-D GPS fix ({} satellites)", v.satellites);
  }
  if (!t.has_position() || !t.local_origin()) return "no position estimate yet";
  if (st.ekf_flags && ((*st.ekf_flags & kEkfPosHorizAbs) == 0 || (*st.ekf_flags & kEkfUninitialized) != 0)) {
    return fmt::format("its EKF has no horizontal position from the GPS yet (EKF_STATUS_REPORT flags {:#06x})",
                       *st.ekf_flags);
  }
  if (st.prearm_ok && !*st.prearm_ok) return "its pre-arm checks do not pass";
  return std::nullopt;
}

}  // namespace cf::ual
