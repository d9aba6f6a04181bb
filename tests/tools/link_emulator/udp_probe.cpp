// cinefleet-udp-probe: measures a link from one namespace to another (the link emulator's own test;
// these machines have no ping). `echo PORT SECONDS` sends every datagram back; `ping ADDRESS PORT
// COUNT INTERVAL` sends COUNT numbered datagrams and prints how many came back and the round-trip
// median and maximum.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

double seconds_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int echo(int port, double seconds) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in me{};
  me.sin_family = AF_INET;
  me.sin_port = htons(static_cast<std::uint16_t>(port));
  if (::bind(fd, reinterpret_cast<sockaddr*>(&me), sizeof me) != 0) {
    std::perror("bind");
    return 1;
  }
  const double end = seconds_now() + seconds;
  char buf[2048];
  while (seconds_now() < end) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) continue;
    sockaddr_in from{};
    socklen_t len = sizeof from;
    const ssize_t n = ::recvfrom(fd, buf, sizeof buf, 0, reinterpret_cast<sockaddr*>(&from), &len);
    if (n > 0) ::sendto(fd, buf, static_cast<std::size_t>(n), 0, reinterpret_cast<sockaddr*>(&from), len);
  }
  return 0;
}

int ping(const std::string& address, int port, int count, double interval) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<std::uint16_t>(port));
  ::inet_pton(AF_INET, address.c_str(), &to.sin_addr);
  std::vector<double> sent(static_cast<std::size_t>(count), -1.0), rtt;
  // Reads replies until `deadline` (seconds_now() time).
  auto receive_until = [&](double deadline) {
    for (double left = deadline - seconds_now(); left > 0; left = deadline - seconds_now()) {
      pollfd p{fd, POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(left * 1000) + 1) <= 0) continue;
      int seq = -1;
      if (::recv(fd, &seq, sizeof seq, 0) == sizeof seq && seq >= 0 && seq < count &&
          sent[static_cast<std::size_t>(seq)] >= 0) {
        rtt.push_back(seconds_now() - sent[static_cast<std::size_t>(seq)]);
        sent[static_cast<std::size_t>(seq)] = -2.0;  // counted once
      }
    }
  };
  for (int i = 0; i < count; ++i) {
    sent[static_cast<std::size_t>(i)] = seconds_now();
    ::sendto(fd, &i, sizeof i, 0, reinterpret_cast<sockaddr*>(&to), sizeof to);
    receive_until(sent[static_cast<std::size_t>(i)] + interval);
  }
  receive_until(seconds_now() + 1.0);
  std::sort(rtt.begin(), rtt.end());
  const double median = rtt.empty() ? -1 : rtt[rtt.size() / 2] * 1000;
  const double max = rtt.empty() ? -1 : rtt.back() * 1000;
  std::printf("sent %d received %zu rtt_median_ms %.1f rtt_max_ms %.1f\n", count, rtt.size(), median, max);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> a(argv + 1, argv + argc);
  if (a.size() == 3 && a[0] == "echo") return echo(std::stoi(a[1]), std::stod(a[2]));
  if (a.size() == 5 && a[0] == "ping") return ping(a[1], std::stoi(a[2]), std::stoi(a[3]), std::stod(a[4]));
  std::fprintf(stderr,
               "usage: cinefleet-udp-probe echo PORT SECONDS | ping ADDRESS PORT COUNT INTERVAL\n"
               "Measures the round trip of a link (the link emulator's test).\n");
  return a.size() == 1 && a[0] == "--help" ? 0 : 2;
}
