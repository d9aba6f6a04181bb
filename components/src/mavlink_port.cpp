#include "cf/components/mavlink_port.hpp"

#include <array>
#include <chrono>

#include "cf/common/log.hpp"

namespace cf {

namespace {

// Signing timestamps: 10 us units since 2015-01-01 00:00 UTC.
constexpr std::int64_t kSigningEpochUnixSeconds = 1420070400;

std::uint64_t signing_timestamp_now() {
  const auto us =
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
          .count();
  return static_cast<std::uint64_t>((us - kSigningEpochUnixSeconds * 1'000'000) / 10);
}

}  // namespace

Result<std::optional<mavlink::SigningKey>> parse_signing_key(const std::string& hex, const std::string& key_name) {
  if (hex.empty()) return std::optional<mavlink::SigningKey>{};
  if (hex.size() != 64)
    return make_error(key_name + ": expected 64 hexadecimal digits (32 bytes), got " + std::to_string(hex.size()) +
                      " characters");
  mavlink::SigningKey key{};
  for (std::size_t i = 0; i < key.size(); ++i) {
    unsigned value = 0;
    for (std::size_t k = 0; k < 2; ++k) {
      const char c = hex[2 * i + k];
      unsigned digit = 0;
      if (c >= '0' && c <= '9') {
        digit = static_cast<unsigned>(c - '0');
      } else if (c >= 'a' && c <= 'f') {
        digit = static_cast<unsigned>(c - 'a' + 10);
      } else if (c >= 'A' && c <= 'F') {
        digit = static_cast<unsigned>(c - 'A' + 10);
      } else {
        return make_error(key_name + ": '" + std::string(1, c) + "' at " + std::to_string(2 * i + k + 1) +
                          " is not a hexadecimal digit");
      }
      value = value * 16 + digit;
    }
    key[i] = static_cast<std::uint8_t>(value);
  }
  return std::optional<mavlink::SigningKey>{key};
}

MavlinkPort::MavlinkPort(EventLoop& loop, std::unique_ptr<mavlink::Link> link, std::optional<mavlink::SigningKey> key,
                         OnFrame on_frame)
    : loop_(loop), link_(std::move(link)), key_(key), on_frame_(std::move(on_frame)), parser_(key) {
  reader_ = std::thread([this] { read(); });
}

MavlinkPort::~MavlinkPort() {
  stop_ = true;
  if (reader_.joinable()) reader_.join();
}

void MavlinkPort::read() {
  std::array<std::uint8_t, 2048> buffer{};
  bool reported = false;
  while (!stop_) {
    const auto n = link_->receive(buffer, std::chrono::milliseconds(100));
    if (!n) {
      if (!reported) spdlog::error("MAVLink {}: {}", link_->describe(), n.error().message);
      reported = true;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      continue;
    }
    if (*n == 0) continue;
    auto frames = parser_.push(std::span<const std::uint8_t>(buffer.data(), *n));
    {
      const std::lock_guard lock(counters_mutex_);
      counters_ = parser_.counters();
    }
    if (frames.empty()) continue;
    loop_.post([this, frames = std::move(frames)] {
      for (const auto& f : frames) on_frame_(f);
    });
  }
}

void MavlinkPort::send(const mavlink::Frame& frame) {
  mavlink::Frame f = frame;
  f.sequence = sequence_[{f.system_id, f.component_id}]++;
  auto bytes = mavlink::encode(f);
  if (!bytes) {
    spdlog::error("MAVLink {}: {}", link_->describe(), bytes.error().message);
    return;
  }
  if (key_) {
    // Strictly increasing, even for frames sent within one 10 us tick.
    last_timestamp_ = std::max(last_timestamp_ + 1, signing_timestamp_now());
    if (auto st = mavlink::sign(*bytes, *key_, 0, last_timestamp_); !st) return;
  }
  if (auto st = link_->send(*bytes); !st) {
    spdlog::warn("MAVLink {}: {}", link_->describe(), st.error().message);
    return;
  }
  ++sent_;
}

mavlink::ParserCounters MavlinkPort::counters() const {
  const std::lock_guard lock(counters_mutex_);
  return counters_;
}

}  // namespace cf
