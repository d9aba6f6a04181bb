#pragma once
// Where an IPv4 packet read from one host's TUN device goes: to the host that owns its destination
// address, or, multicast and broadcast, to every other host (DDS discovery is multicast).
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace cf::linkemu {

// The destination address of an IPv4 packet (host byte order), or nothing for anything else.
std::optional<std::uint32_t> ipv4_destination(const std::uint8_t* packet, std::size_t size);
bool is_multicast_or_broadcast(std::uint32_t address);

class Ipv4Router {
 public:
  void add_host(std::size_t host, std::uint32_t address) { by_address_[address] = host; }
  // A network without multicast (LTE): multicast and broadcast go nowhere.
  void drop_multicast(bool drop) { drop_multicast_ = drop; }
  // The hosts a packet from `from` is delivered to (empty: unroutable, dropped).
  [[nodiscard]] std::vector<std::size_t> targets(std::size_t from, const std::uint8_t* packet, std::size_t size) const;
  [[nodiscard]] std::size_t hosts() const { return by_address_.size(); }

 private:
  std::map<std::uint32_t, std::size_t> by_address_;
  bool drop_multicast_ = false;
};

std::optional<std::uint32_t> parse_ipv4(const std::string& text);

// What an RTPS datagram carries, from its UDP destination port (the well-known ports 7400 + 250 x domain
// + offset: even offsets are discovery, "metatraffic"; odd ones user data): to say what a link's bytes
// are spent on.
enum class RtpsTraffic { Discovery, UserData, Other };
RtpsTraffic rtps_traffic(const std::uint8_t* packet, std::size_t size);

}  // namespace cf::linkemu
