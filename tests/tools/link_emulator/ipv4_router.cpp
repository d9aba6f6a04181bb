#include "ipv4_router.hpp"

#include <arpa/inet.h>

#include <string>

namespace cf::linkemu {

std::optional<std::uint32_t> ipv4_destination(const std::uint8_t* packet, std::size_t size) {
  constexpr std::size_t kMinHeader = 20;
  if (size < kMinHeader || (packet[0] >> 4) != 4) return std::nullopt;
  const std::size_t header = static_cast<std::size_t>(packet[0] & 0x0f) * 4;
  if (header < kMinHeader || header > size) return std::nullopt;
  return (std::uint32_t{packet[16]} << 24) | (std::uint32_t{packet[17]} << 16) | (std::uint32_t{packet[18]} << 8) |
         std::uint32_t{packet[19]};
}

bool is_multicast_or_broadcast(std::uint32_t address) {
  return (address >> 28) == 0xE || address == 0xFFFFFFFFu || (address & 0xFFu) == 0xFFu;
}

std::vector<std::size_t> Ipv4Router::targets(std::size_t from, const std::uint8_t* packet, std::size_t size) const {
  const auto dst = ipv4_destination(packet, size);
  if (!dst) return {};
  if (is_multicast_or_broadcast(*dst)) {
    if (drop_multicast_) return {};
    std::vector<std::size_t> all;
    for (const auto& [address, host] : by_address_) {
      if (host != from) all.push_back(host);
    }
    return all;
  }
  const auto it = by_address_.find(*dst);
  if (it == by_address_.end() || it->second == from) return {};
  return {it->second};
}

std::optional<std::uint32_t> parse_ipv4(const std::string& text) {
  in_addr a{};
  if (::inet_pton(AF_INET, text.c_str(), &a) != 1) return std::nullopt;
  return ntohl(a.s_addr);
}

RtpsTraffic rtps_traffic(const std::uint8_t* packet, std::size_t size) {
  if (size < 20 || (packet[0] >> 4) != 4 || packet[9] != 17) return RtpsTraffic::Other;  // IPv4 UDP only
  const std::size_t header = static_cast<std::size_t>(packet[0] & 0x0F) * 4;
  if (size < header + 4) return RtpsTraffic::Other;
  const unsigned port = (unsigned{packet[header + 2]} << 8) | packet[header + 3];
  if (port < 7400 || port >= 7400 + 250 * 233) return RtpsTraffic::Other;
  const unsigned offset = (port - 7400) % 250;
  return offset % 2 == 0 ? RtpsTraffic::Discovery : RtpsTraffic::UserData;
}

}  // namespace cf::linkemu
