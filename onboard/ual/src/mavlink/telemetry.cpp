#include "cf/ual/mavlink/telemetry.hpp"

#include "cf/common/log.hpp"
#include "cf/common/mavlink/ned.hpp"

namespace cf::ual {

namespace mav = cf::mavlink;

namespace {

GpsFix fix_of(int fix_type) {
  if (fix_type >= 5) return GpsFix::Rtk;  // RTK float (5) and fixed (6)
  if (fix_type >= 3) return GpsFix::Fix3D;
  if (fix_type == 2) return GpsFix::Fix2D;
  return GpsFix::NoFix;
}

// How far the local origin estimate follows each new pair of positions: both come from the same
// estimator, so the offset only drifts (an EKF reset moves it at once, which the 0.2 catches in a second).
constexpr double kOriginFollow = 0.2;
// The boot clock's offset to the mission clock may grow by this share of the time between samples: an
// autopilot's crystal is within 1e-4 of the companion's, but a simulated one's clock is its simulation's
// (PX4's SIH runs in lockstep, 2 to 3 % slower than wall time on a loaded machine); a gap this much
// larger (s) is an autopilot that restarted.
constexpr double kDrift = 0.05;
constexpr double kRestartGap = 1.0;
// A local position older than this (s, on the autopilot's clock) is not used.
constexpr double kLocalFresh = 0.5;
// MAV_SYS_STATUS_PREARM_CHECK: in SYS_STATUS's health, the pre-arm checks pass.
constexpr std::uint32_t kSensorPrearmCheck = 0x10000000;
// Words kept for a failsafe's notice.
constexpr std::size_t kWordsKept = 6;

}  // namespace

bool Telemetry::on_message(const mav::Message& m, double now) {
  switch (m.id()) {
    case 0: {  // HEARTBEAT
      status_.heard = true;
      status_.autopilot = mav::autopilot_of(static_cast<std::uint8_t>(m.get("autopilot")));
      status_.custom_mode = static_cast<std::uint32_t>(m.get("custom_mode"));
      status_.armed = (static_cast<int>(m.get("base_mode")) & mav::kModeFlagSafetyArmed) != 0;
      status_.system_status = static_cast<std::uint8_t>(m.get("system_status"));
      status_.last_heartbeat = now;
      return false;
    }
    case 1: {  // SYS_STATUS: the battery when no BATTERY_STATUS says it, and the pre-arm checks
      const double remaining = m.get("battery_remaining");
      if (remaining >= 0) state_.battery = remaining / 100.0;
      const auto present = static_cast<std::uint32_t>(m.get("onboard_control_sensors_present"));
      const auto health = static_cast<std::uint32_t>(m.get("onboard_control_sensors_health"));
      if ((present & kSensorPrearmCheck) != 0) status_.prearm_ok = (health & kSensorPrearmCheck) != 0;
      return false;
    }
    case 193:  // EKF_STATUS_REPORT
      status_.ekf_flags = static_cast<std::uint16_t>(m.get("flags"));
      return false;
    case 436:  // CURRENT_MODE: a mode change before the next heartbeat
      status_.custom_mode = static_cast<std::uint32_t>(m.get("custom_mode"));
      return false;
    case 147: {  // BATTERY_STATUS
      const double remaining = m.get("battery_remaining");
      if (remaining >= 0) state_.battery = remaining / 100.0;
      const int charge = static_cast<int>(m.get("charge_state"));
      state_.battery_low = charge >= mav::kChargeLow && charge <= mav::kChargeEmergency;
      status_.battery_charge_state = charge;
      return false;
    }
    case 24: {  // GPS_RAW_INT
      state_.gps_fix = fix_of(static_cast<int>(m.get("fix_type")));
      state_.satellites = static_cast<int>(m.get("satellites_visible"));
      const double eph = m.get("eph");
      state_.hdop = eph >= 65535 ? 99.0 : eph / 100.0;
      return false;
    }
    case 245:  // EXTENDED_SYS_STATE
      status_.landed = static_cast<mav::LandedState>(static_cast<int>(m.get("landed_state")));
      return false;
    case 31: {  // ATTITUDE_QUATERNION
      const Quat q_ned(m.get("q1"), m.get("q2"), m.get("q3"), m.get("q4"));
      if (q_ned.norm() < 0.5) return false;
      state_.attitude = mav::attitude_ned_to_enu(q_ned.normalized());
      const Vec3 forward = state_.attitude * Vec3::UnitX();
      state_.yaw = std::atan2(forward.y(), forward.x());
      return false;
    }
    case 32:
      on_local_position(m);
      return false;
    case 242: {  // HOME_POSITION
      if (!frame_) return false;
      home_ = frame_->to_enu({m.get("latitude") * 1e-7, m.get("longitude") * 1e-7, m.get("altitude") * 1e-3});
      return false;
    }
    case 253:  // STATUSTEXT
      set_text(m.text("text"), static_cast<int>(m.get("severity")), now);
      return false;
    case 33: {  // GLOBAL_POSITION_INT
      if (!frame_) return false;
      const Vec3 global = frame_->to_enu({m.get("lat") * 1e-7, m.get("lon") * 1e-7, m.get("alt") * 1e-3});
      state_.position = global;
      state_.velocity = mav::ned_to_enu(Vec3(m.get("vx"), m.get("vy"), m.get("vz")) * 0.01);
      state_.stamp = sample_time(m.get("time_boot_ms") * 1e-3, now);
      has_position_ = true;
      if (local_ned_) {
        // The local sample moved on to this one's moment (both stamp the autopilot's boot clock).
        const double dt = (m.get("time_boot_ms") - local_time_ms_) * 1e-3;
        if (std::abs(dt) > kLocalFresh) return true;  // no local position of late: the global alone
        const Vec3 local_now = *local_ned_ + local_velocity_ned_ * dt;
        const Vec3 measured = global - mav::ned_to_enu(local_now);
        local_origin_ = local_origin_ ? Vec3(*local_origin_ + kOriginFollow * (measured - *local_origin_)) : measured;
        // The position from the local one, through the origin: GLOBAL_POSITION_INT's 1e-7 degree steps are
        // a centimetre, its velocity's a centimetre a second; LOCAL_POSITION_NED is in floats.
        state_.position = *local_origin_ + mav::ned_to_enu(local_now);
        state_.velocity = mav::ned_to_enu(local_velocity_ned_);
      }
      return true;
    }
    default:
      return false;
  }
}

void Telemetry::set_text(const std::string& text, int severity, double now) {
  note(text, severity, true, now);
  // ArduPilot's "PreArm: ..." and "Arm: ..." (its checks when asked to arm), PX4's "Preflight Fail: ..."
  // and "Arming denied: ...".
  for (const char* prefix : {"PreArm", "Arm: ", "Preflight", "Arming denied"}) {
    if (text.rfind(prefix, 0) == 0) last_prearm_text_ = text;
  }
}

void Telemetry::set_event_text(const std::string& text, int severity, bool arming_check, bool said_now, double now) {
  note(text, severity, said_now, now);
  if (arming_check) last_prearm_text_ = text;
}

void Telemetry::note(const std::string& text, int severity, bool said_now, double now) {
  last_text_ = text;
  ++texts_;
  if (said_now && severity <= mav::kSeverityInfo) {
    last_words_.push_back({text, now});
    if (last_words_.size() > kWordsKept) last_words_.pop_front();
  }
  if (severity <= mav::kSeverityError) {
    spdlog::error("autopilot: {}", text);
  } else if (severity == mav::kSeverityWarning) {
    spdlog::warn("autopilot: {}", text);
  } else {
    spdlog::info("autopilot: {}", text);
  }
}

void Telemetry::on_local_position(const mav::Message& m) {
  local_ned_ = Vec3(m.get("x"), m.get("y"), m.get("z"));
  local_velocity_ned_ = Vec3(m.get("vx"), m.get("vy"), m.get("vz"));
  local_time_ms_ = m.get("time_boot_ms");
}

double Telemetry::sample_time(double boot, double now) {
  // The autopilot's boot clock against the mission clock: the smallest gap seen is the one with the
  // least link latency in it. It may only creep up (the clocks' drift: a slower autopilot clock's gap
  // grows) or jump when the autopilot restarted (its boot clock began again).
  const double gap = now - boot;
  if (!boot_offset_ || gap < *boot_offset_ || gap - *boot_offset_ > kRestartGap) {
    boot_offset_ = gap;
  } else {
    boot_offset_ = *boot_offset_ + std::min(gap - *boot_offset_, kDrift * (now - last_sample_));
  }
  last_sample_ = now;
  return std::min(now, boot + *boot_offset_);
}

std::optional<Vec3> Telemetry::to_local_ned(const Vec3& enu) const {
  if (!local_origin_) return std::nullopt;
  return mav::enu_to_ned(enu - *local_origin_);
}

std::optional<GeoPoint> Telemetry::to_geo(const Vec3& enu) const {
  if (!frame_) return std::nullopt;
  return frame_->to_geo(enu);
}

}  // namespace cf::ual
