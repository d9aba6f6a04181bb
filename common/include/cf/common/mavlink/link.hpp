#pragma once
// The byte links MAVLink runs over, opened from a connection URL as MAVSDK spells them:
//   udp://[HOST]:PORT       listen on PORT (HOST: the address to bind, default all); replies go to the
//                           last sender, as a ground station answers an autopilot that sends to it
//   udpout://HOST:PORT      send to HOST:PORT from a port of our own, and read what comes back
//   serial://DEVICE:BAUD    a serial port (a flight controller's USB or TELEM port), raw 8N1
// receive() blocks for at most its timeout, so a reader thread can notice it should stop.
#include <chrono>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "cf/common/result.hpp"

namespace cf::mavlink {

class Link {
 public:
  virtual ~Link() = default;
  Link() = default;
  Link(const Link&) = delete;
  Link& operator=(const Link&) = delete;
  // Whole datagrams (UDP) or what the port had (serial). Before a udp:// link has heard anyone it has
  // nobody to send to: the bytes are dropped and counted.
  virtual Status send(std::span<const std::uint8_t> bytes) = 0;
  // The bytes that arrived within `timeout` into `buffer` (0: none).
  virtual Result<std::size_t> receive(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) = 0;
  [[nodiscard]] virtual std::string describe() const = 0;
  [[nodiscard]] std::uint64_t unsent() const { return unsent_; }

 protected:
  std::uint64_t unsent_ = 0;
};

// The link a URL names, opened; an error says which part of the URL is wrong.
Result<std::unique_ptr<Link>> open_link(const std::string& url);

}  // namespace cf::mavlink
