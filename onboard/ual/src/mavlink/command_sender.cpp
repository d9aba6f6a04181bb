#include "cf/ual/mavlink/command_sender.hpp"

#include <algorithm>
#include <vector>

namespace cf::ual {

using mavlink::CommandResult;

void CommandSender::send(std::uint16_t command, const std::array<float, 7>& params, double now, CommandDone done) {
  send_to(s_.target_component, command, params, now, std::move(done));
}

void CommandSender::send_to(std::uint8_t component, std::uint16_t command, const std::array<float, 7>& params,
                            double now, CommandDone done) {
  Pending p;
  p.component = component;
  p.params = params;
  p.done = std::move(done);
  auto& queue = pending_[command];
  queue.push_back(std::move(p));
  if (queue.size() == 1) transmit(command, queue.front(), now);
}

std::size_t CommandSender::waiting() const {
  std::size_t n = 0;
  for (const auto& [command, queue] : pending_) n += queue.size();
  return n;
}

void CommandSender::transmit(std::uint16_t command, Pending& p, double now) {
  auto frame = mavlink::make_frame("COMMAND_LONG", {{"target_system", static_cast<double>(s_.target_system)},
                                                    {"target_component", static_cast<double>(p.component)},
                                                    {"command", static_cast<double>(command)},
                                                    {"confirmation", static_cast<double>(std::min(p.tries, 255))},
                                                    {"param1", p.params[0]},
                                                    {"param2", p.params[1]},
                                                    {"param3", p.params[2]},
                                                    {"param4", p.params[3]},
                                                    {"param5", p.params[4]},
                                                    {"param6", p.params[5]},
                                                    {"param7", p.params[6]}});
  ++p.tries;
  p.sent_at = now;
  if (frame) sink_(*frame);
}

void CommandSender::on_ack(const mavlink::Message& ack, double now) {
  const auto command = static_cast<std::uint16_t>(ack.get("command"));
  const auto it = pending_.find(command);
  if (it == pending_.end() || it->second.empty()) return;  // a late answer to a try already answered
  const auto result = static_cast<CommandResult>(static_cast<int>(ack.get("result")));
  if (result == CommandResult::InProgress) {
    it->second.front().sent_at = now;  // it is working on it: wait a full timeout more
    return;
  }
  finish(command, result, now);
}

void CommandSender::finish(std::uint16_t command, std::optional<CommandResult> result, double now) {
  auto& queue = pending_[command];
  CommandDone done = std::move(queue.front().done);
  queue.pop_front();
  if (!queue.empty()) transmit(command, queue.front(), now);
  if (queue.empty()) pending_.erase(command);
  if (!result) ++timeouts_;
  if (done) done(result);  // last: it may send another command
}

void CommandSender::tick(double now) {
  std::vector<std::uint16_t> expired;
  for (auto& [command, queue] : pending_) {
    Pending& p = queue.front();
    if (now - p.sent_at < s_.timeout) continue;
    if (p.tries <= s_.retries) {
      transmit(command, p, now);
    } else {
      expired.push_back(command);
    }
  }
  for (const auto command : expired) finish(command, std::nullopt, now);
}

}  // namespace cf::ual
