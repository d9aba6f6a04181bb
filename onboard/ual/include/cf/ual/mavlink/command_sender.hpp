#pragma once
// MAVLink commands (COMMAND_LONG) with their COMMAND_ACK: each try waits `timeout`, is sent again up to
// `retries` times with the confirmation field counted up (as the command protocol asks), and ends with
// the autopilot's result, or with none when it never answered. IN_PROGRESS keeps waiting. An answer
// names only the command, so two of the same command are never in flight together: the second waits
// for the first's end (SET_MESSAGE_INTERVAL for several messages goes one after the other).
#include <array>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <string>

#include "cf/common/mavlink/frame.hpp"
#include "cf/common/mavlink/message.hpp"
#include "cf/common/mavlink/protocol.hpp"

namespace cf::ual {

struct CommandSettings {
  double timeout = 0.5;  // s per try
  int retries = 3;       // tries after the first
  std::uint8_t target_system = 1;
  std::uint8_t target_component = 1;
};

// `c` with its commands addressed to that system and component.
inline CommandSettings aimed_at(CommandSettings c, std::uint8_t system, std::uint8_t component) {
  c.target_system = system;
  c.target_component = component;
  return c;
}

// What came of a command: the result, or nothing when no answer came.
using CommandDone = std::function<void(std::optional<mavlink::CommandResult>)>;
using mavlink::FrameSink;

class CommandSender {
 public:
  CommandSender(const CommandSettings& settings, FrameSink sink) : s_(settings), sink_(std::move(sink)) {}
  void send(std::uint16_t command, const std::array<float, 7>& params, double now, CommandDone done = {});
  // To another component of the vehicle (its camera), not the autopilot.
  void send_to(std::uint8_t component, std::uint16_t command, const std::array<float, 7>& params, double now,
               CommandDone done = {});
  // A COMMAND_ACK from the autopilot (the caller has checked who sent it).
  void on_ack(const mavlink::Message& ack, double now);
  void tick(double now);
  // The autopilot's system, once it is known (found from its heartbeat).
  void set_target_system(std::uint8_t system) { s_.target_system = system; }
  [[nodiscard]] std::size_t waiting() const;
  [[nodiscard]] int timeouts() const { return timeouts_; }

 private:
  struct Pending {
    std::uint8_t component = 0;
    std::array<float, 7> params{};
    int tries = 0;
    double sent_at = 0.0;
    CommandDone done;
  };
  void transmit(std::uint16_t command, Pending& p, double now);
  void finish(std::uint16_t command, std::optional<mavlink::CommandResult> result, double now);
  CommandSettings s_;
  FrameSink sink_;
  std::map<std::uint16_t, std::deque<Pending>> pending_;  // by command, the front in flight
  int timeouts_ = 0;
};

}  // namespace cf::ual
