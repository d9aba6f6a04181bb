#pragma once
// A MAVLink link as a component uses it: frames from the link arrive as tasks on the component's event
// loop (a reader thread waits on the link and posts what it parsed), frames to it are given their
// sequence number (one sequence per sending component, as MAVLink counts them), encoded and, with a signing key,
// signed. What the parser dropped is counted.
#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <thread>

#include "cf/common/mavlink/frame.hpp"
#include "cf/common/mavlink/link.hpp"
#include "cf/common/mavlink/signing.hpp"
#include "cf/components/event_loop.hpp"

namespace cf {

// "" (no signing) or 64 hexadecimal digits: the key; an error says which.
Result<std::optional<mavlink::SigningKey>> parse_signing_key(const std::string& hex, const std::string& key_name);

class MavlinkPort {
 public:
  using OnFrame = std::function<void(const mavlink::Frame&)>;
  MavlinkPort(EventLoop& loop, std::unique_ptr<mavlink::Link> link, std::optional<mavlink::SigningKey> key,
              OnFrame on_frame);
  ~MavlinkPort();
  MavlinkPort(const MavlinkPort&) = delete;
  MavlinkPort& operator=(const MavlinkPort&) = delete;

  // On the loop's thread.
  void send(const mavlink::Frame& frame);
  [[nodiscard]] mavlink::ParserCounters counters() const;  // thread-safe
  [[nodiscard]] std::uint64_t sent() const { return sent_; }
  [[nodiscard]] std::string describe() const { return link_->describe(); }

 private:
  void read();
  EventLoop& loop_;
  std::unique_ptr<mavlink::Link> link_;
  std::optional<mavlink::SigningKey> key_;
  OnFrame on_frame_;
  mavlink::FrameParser parser_;  // the reader thread's
  mutable std::mutex counters_mutex_;
  mavlink::ParserCounters counters_;
  std::map<std::pair<std::uint8_t, std::uint8_t>, std::uint8_t> sequence_;  // next, by system and component
  std::uint64_t sent_ = 0;
  std::uint64_t last_timestamp_ = 0;
  std::atomic<bool> stop_{false};
  std::thread reader_;
};

}  // namespace cf
