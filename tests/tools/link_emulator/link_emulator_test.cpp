#include <gtest/gtest.h>

#include <array>

#include "ipv4_router.hpp"
#include "link_model.hpp"

namespace cf::linkemu {
namespace {

std::array<std::uint8_t, 28> packet_to(std::uint32_t dst) {
  std::array<std::uint8_t, 28> p{};
  p[0] = 0x45;  // IPv4, 20-byte header
  p[16] = static_cast<std::uint8_t>(dst >> 24);
  p[17] = static_cast<std::uint8_t>(dst >> 16);
  p[18] = static_cast<std::uint8_t>(dst >> 8);
  p[19] = static_cast<std::uint8_t>(dst);
  return p;
}

TEST(Ipv4Router, UnicastGoesToItsHostMulticastToEveryOtherHost) {
  Ipv4Router r;
  r.add_host(0, *parse_ipv4("192.0.2.1"));
  r.add_host(1, *parse_ipv4("192.0.2.11"));
  r.add_host(2, *parse_ipv4("192.0.2.12"));
  const auto unicast = packet_to(*parse_ipv4("192.0.2.12"));
  EXPECT_EQ(r.targets(0, unicast.data(), unicast.size()), std::vector<std::size_t>{2});
  const auto multicast = packet_to(*parse_ipv4("239.255.0.1"));
  EXPECT_EQ(r.targets(1, multicast.data(), multicast.size()), (std::vector<std::size_t>{0, 2}));
  const auto unknown = packet_to(*parse_ipv4("198.51.100.7"));
  EXPECT_TRUE(r.targets(0, unknown.data(), unknown.size()).empty());
  auto ipv6 = unicast;
  ipv6[0] = 0x60;
  EXPECT_TRUE(r.targets(0, ipv6.data(), ipv6.size()).empty());
  EXPECT_FALSE(ipv4_destination(unicast.data(), 10));  // truncated
}

TEST(Ipv4Router, WithoutMulticastOnlyUnicastIsRouted) {
  // Arrange
  Ipv4Router r;
  r.add_host(0, *parse_ipv4("192.0.2.1"));
  r.add_host(1, *parse_ipv4("192.0.2.11"));
  r.drop_multicast(true);
  // Act
  const auto multicast = packet_to(*parse_ipv4("239.255.0.1"));
  const auto broadcast = packet_to(*parse_ipv4("192.0.2.255"));
  const auto unicast = packet_to(*parse_ipv4("192.0.2.11"));
  // Assert
  EXPECT_TRUE(r.targets(0, multicast.data(), multicast.size()).empty());
  EXPECT_TRUE(r.targets(0, broadcast.data(), broadcast.size()).empty());
  EXPECT_EQ(r.targets(0, unicast.data(), unicast.size()), std::vector<std::size_t>{1});
}

TEST(RtpsTraffic, TheUdpPortSaysDiscoveryOrUserData) {
  // Arrange: UDP datagrams to domain 5's ports: 8650 (multicast discovery), 8660 / 8661 (participant
  // 0's discovery / user data), 8663 (participant 1's user data); and a TCP segment.
  auto to_port = [](unsigned port, std::uint8_t protocol) {
    auto p = packet_to(*parse_ipv4("192.0.2.11"));
    p[9] = protocol;
    p[22] = static_cast<std::uint8_t>(port >> 8);
    p[23] = static_cast<std::uint8_t>(port);
    return p;
  };
  // Act / Assert
  const auto a = to_port(8650, 17), b = to_port(8660, 17), c = to_port(8661, 17), d = to_port(8663, 17),
             e = to_port(8661, 6), f = to_port(53, 17);
  EXPECT_EQ(rtps_traffic(a.data(), a.size()), RtpsTraffic::Discovery);
  EXPECT_EQ(rtps_traffic(b.data(), b.size()), RtpsTraffic::Discovery);
  EXPECT_EQ(rtps_traffic(c.data(), c.size()), RtpsTraffic::UserData);
  EXPECT_EQ(rtps_traffic(d.data(), d.size()), RtpsTraffic::UserData);
  EXPECT_EQ(rtps_traffic(e.data(), e.size()), RtpsTraffic::Other);
  EXPECT_EQ(rtps_traffic(f.data(), f.size()), RtpsTraffic::Other);
}

TEST(Link, DelaysByTheDelayWithinTheJitter) {
  Link l({0.05, 0.02, 0.0, 0.0}, 3);
  double lo = 1, hi = 0;
  for (int i = 0; i < 1000; ++i) {
    const double at = *l.offer(10.0, 100, false) - 10.0;
    lo = std::min(lo, at);
    hi = std::max(hi, at);
  }
  EXPECT_GE(lo, 0.03 - 1e-12);
  EXPECT_LE(hi, 0.07 + 1e-12);
  EXPECT_LT(lo, 0.032);
  EXPECT_GT(hi, 0.068);
}

TEST(Link, LosesItsShareAndEverythingDuringAnOutage) {
  Link l({0.0, 0.0, 0.03, 0.0}, 5);
  int lost = 0;
  for (int i = 0; i < 20000; ++i) lost += !l.offer(0.0, 100, false);
  EXPECT_NEAR(lost / 20000.0, 0.03, 0.005);
  EXPECT_FALSE(l.offer(0.0, 100, true));
  EXPECT_EQ(l.stats().lost_outage, 1u);
  const std::vector<Outage> outages{{10.0, 20.0}};
  EXPECT_FALSE(in_outage(outages, 9.99));
  EXPECT_TRUE(in_outage(outages, 10.0));
  EXPECT_FALSE(in_outage(outages, 20.0));
}

TEST(Link, SerialisesAtItsRateAndDropsBeyondItsQueue) {
  // 1 Mbit/s: a 1250-byte packet takes 10 ms; the queue holds 5000 bytes (four packets waiting).
  LinkSettings s;
  s.rate_bps = 1e6;
  s.queue_bytes = 5000;
  Link l(s, 1);
  EXPECT_NEAR(*l.offer(0.0, 1250, false), 0.010, 1e-12);
  EXPECT_NEAR(*l.offer(0.0, 1250, false), 0.020, 1e-12);
  EXPECT_NEAR(*l.offer(0.0, 1250, false), 0.030, 1e-12);
  EXPECT_NEAR(*l.offer(0.0, 1250, false), 0.040, 1e-12);
  EXPECT_FALSE(l.offer(0.0, 1250, false));                // 5000 bytes already waiting
  EXPECT_NEAR(*l.offer(0.1, 1250, false), 0.110, 1e-12);  // idle again
  EXPECT_EQ(l.stats().lost_queue, 1u);
}

}  // namespace
}  // namespace cf::linkemu
