// cinefleet-link-emulator: a userspace router between network namespaces, for multi-host tests on one
// machine (these kernels have no netem). It owns a TUN device `cf0` in each host's namespace, gives it
// the host's address, and forwards the IPv4 packets between them through one impaired link per
// direction: delay, jitter, loss, rate, outages. Multicast and broadcast go to every other host (or,
// with --no-multicast, nowhere: counted as unroutable).
//
//   cinefleet-link-emulator --host ground=cfns-ground=192.0.2.1 --host drone1=cfns-d1=192.0.2.11
//       --delay 0.05 --jitter 0.02 --loss 0.03 --rate 5e6 --control /tmp/link.ctl --stats /tmp/link.json
//
// Control (one line per command written to the FIFO): "down [HOST]" / "up [HOST]" take a host's link
// (or every link) out and back. Needs root (setns, TUN).
#include <arpa/inet.h>
#include <fcntl.h>
#include <linux/if.h>
#include <linux/if_tun.h>
#include <net/route.h>
#include <netinet/in.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cstring>
#include <fstream>
#include <iostream>
#include <queue>
#include <sstream>
#include <string>
#include <vector>

#include "ipv4_router.hpp"
#include "link_model.hpp"

namespace {

using cf::linkemu::Link;
using cf::linkemu::LinkSettings;

std::atomic<bool> g_stop{false};
void on_signal(int) {
  g_stop = true;
}

struct Host {
  std::string name, netns, address;
  int tun = -1;
  bool out = false;  // taken down by the control FIFO
  std::vector<cf::linkemu::Outage> outages;
};

// Sets an interface's flags from inside the current namespace (no `ip`: it remounts /sys, which a
// chroot may not allow).
bool set_up(int sock, const char* name, short extra, std::string& error) {
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, name, IFNAMSIZ - 1);
  bool ok = ::ioctl(sock, SIOCGIFFLAGS, &ifr) == 0;
  ifr.ifr_flags = static_cast<short>(ifr.ifr_flags | IFF_UP | extra);
  ok = ok && ::ioctl(sock, SIOCSIFFLAGS, &ifr) == 0;
  if (!ok) error = std::string("cannot bring ") + name + " up: " + std::strerror(errno);
  return ok;
}

bool configure(const std::string& address, std::string& error) {
  const int sock = ::socket(AF_INET, SOCK_DGRAM, 0);
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, "cf0", IFNAMSIZ - 1);
  auto* in = reinterpret_cast<sockaddr_in*>(&ifr.ifr_addr);
  in->sin_family = AF_INET;
  ::inet_pton(AF_INET, address.c_str(), &in->sin_addr);
  bool ok = ::ioctl(sock, SIOCSIFADDR, &ifr) == 0;
  ::inet_pton(AF_INET, "255.255.255.0", &in->sin_addr);
  ok = ok && ::ioctl(sock, SIOCSIFNETMASK, &ifr) == 0;
  if (!ok) error = "cannot give cf0 the address " + address + ": " + std::strerror(errno);
  ok = ok && set_up(sock, "cf0", IFF_MULTICAST, error) && set_up(sock, "lo", 0, error);
  if (ok) {
    // Multicast (DDS discovery) out through cf0.
    rtentry route{};
    auto* dst = reinterpret_cast<sockaddr_in*>(&route.rt_dst);
    auto* mask = reinterpret_cast<sockaddr_in*>(&route.rt_genmask);
    dst->sin_family = mask->sin_family = AF_INET;
    ::inet_pton(AF_INET, "224.0.0.0", &dst->sin_addr);
    ::inet_pton(AF_INET, "240.0.0.0", &mask->sin_addr);
    route.rt_flags = RTF_UP;
    char dev[] = "cf0";
    route.rt_dev = dev;
    if (::ioctl(sock, SIOCADDRT, &route) != 0 && errno != EEXIST) {
      error = std::string("cannot route multicast through cf0: ") + std::strerror(errno);
      ok = false;
    }
  }
  ::close(sock);
  return ok;
}

// Opens a TUN device in `netns` (the descriptor stays bound to that namespace) and configures it.
int open_tun_in(const std::string& netns, const std::string& address, std::string& error) {
  const int self = ::open("/proc/self/ns/net", O_RDONLY);
  // A name made by `ip netns add`, or a path such as /proc/PID/ns/net (no mount needed).
  const std::string path = netns.rfind('/', 0) == 0 ? netns : "/var/run/netns/" + netns;
  const int target = ::open(path.c_str(), O_RDONLY);
  if (self < 0 || target < 0 || ::setns(target, CLONE_NEWNET) != 0) {
    error = "cannot enter network namespace " + netns + ": " + std::strerror(errno);
    return -1;
  }
  int fd = ::open("/dev/net/tun", O_RDWR | O_NONBLOCK);
  ifreq ifr{};
  ifr.ifr_flags = IFF_TUN | IFF_NO_PI;
  std::strncpy(ifr.ifr_name, "cf0", IFNAMSIZ - 1);
  if (fd < 0 || ::ioctl(fd, TUNSETIFF, &ifr) != 0) {
    error = std::string("cannot create cf0 (/dev/net/tun): ") + std::strerror(errno);
  } else if (!configure(address, error)) {
    ::close(fd);
    fd = -1;
  }
  ::setns(self, CLONE_NEWNET);
  ::close(self);
  ::close(target);
  return error.empty() ? fd : -1;
}

struct Delivery {
  double time;
  std::uint64_t seq;
  std::size_t to;
  std::vector<std::uint8_t> packet;
  bool operator>(const Delivery& o) const { return time != o.time ? time > o.time : seq > o.seq; }
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Emulates a lossy, late radio link between network namespaces (TUN, userspace)",
               "cinefleet-link-emulator");
  std::vector<std::string> host_args, outage_args;
  LinkSettings link;
  std::string control, stats_file;
  std::uint64_t seed = 1;
  app.add_option("--host", host_args,
                 "NAME=NETNS=ADDRESS (repeat; 2 or more); NETNS: an `ip netns` name or a path like /proc/PID/ns/net")
      ->required();
  app.add_option("--delay", link.delay, "one-way delay, s")->default_val(0.0);
  app.add_option("--jitter", link.jitter, "uniform +- jitter, s")->default_val(0.0);
  app.add_option("--loss", link.loss, "share of packets lost, per direction")
      ->default_val(0.0)
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--rate", link.rate_bps, "bit/s per direction, 0 unlimited")->default_val(0.0);
  app.add_option("--outage", outage_args, "[HOST@]START+DURATION: a link out, s after start (repeat)");
  app.add_option("--control", control, "FIFO to create and read \"down [HOST]\" / \"up [HOST]\" from");
  app.add_option("--stats", stats_file, "write per-host counters (JSON) here on exit");
  app.add_option("--seed", seed, "random seed")->default_val(1);
  bool no_multicast = false;
  app.add_flag("--no-multicast", no_multicast, "drop multicast and broadcast, as an LTE network does");
  CLI11_PARSE(app, argc, argv);

  std::vector<Host> hosts;
  cf::linkemu::Ipv4Router router;
  router.drop_multicast(no_multicast);
  for (const auto& a : host_args) {
    const auto p1 = a.find('='), p2 = a.find('=', p1 + 1);
    const auto address = p2 == std::string::npos ? std::nullopt : cf::linkemu::parse_ipv4(a.substr(p2 + 1));
    if (!address) {
      std::cerr << "--host " << a << ": expected NAME=NETNS=ADDRESS\n";
      return 2;
    }
    router.add_host(hosts.size(), *address);
    Host h;
    h.name = a.substr(0, p1);
    h.netns = a.substr(p1 + 1, p2 - p1 - 1);
    h.address = a.substr(p2 + 1);
    hosts.push_back(h);
  }
  for (const auto& o : outage_args) {
    const auto at = o.find('@'), plus = o.find('+');
    if (plus == std::string::npos) {
      std::cerr << "--outage " << o << ": expected [HOST@]START+DURATION\n";
      return 2;
    }
    const std::string who = at == std::string::npos ? "" : o.substr(0, at);
    const double start = std::stod(o.substr(at == std::string::npos ? 0 : at + 1));
    const cf::linkemu::Outage out{start, start + std::stod(o.substr(plus + 1))};
    for (auto& h : hosts) {
      if (who.empty() || h.name == who) h.outages.push_back(out);
    }
  }
  for (auto& h : hosts) {
    std::string error;
    h.tun = open_tun_in(h.netns, h.address, error);
    if (h.tun < 0) {
      std::cerr << "cinefleet-link-emulator: " << h.name << ": " << error << "\n";
      return 1;
    }
  }
  // One link per direction, each with its own random stream.
  std::vector<std::vector<Link>> links(hosts.size());
  for (std::size_t i = 0; i < hosts.size(); ++i) {
    for (std::size_t j = 0; j < hosts.size(); ++j) links[i].emplace_back(link, seed * 1000 + i * 31 + j);
  }
  int control_fd = -1;
  if (!control.empty()) {
    ::unlink(control.c_str());
    ::mkfifo(control.c_str(), 0600);
    control_fd = ::open(control.c_str(), O_RDWR | O_NONBLOCK);  // RDWR: no EOF when a writer closes
  }
  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);
  std::cout << "link emulator up: " << hosts.size() << " hosts" << std::endl;

  const auto t0 = std::chrono::steady_clock::now();
  auto now = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  std::priority_queue<Delivery, std::vector<Delivery>, std::greater<>> pending;
  std::uint64_t seq = 0, unroutable = 0;
  std::vector<std::uint64_t> sent_bytes(hosts.size(), 0);  // read from each host's TUN, once per packet
  std::vector<std::uint64_t> discovery_bytes(hosts.size(), 0), user_bytes(hosts.size(), 0);
  std::vector<pollfd> fds;
  for (const auto& h : hosts) fds.push_back({h.tun, POLLIN, 0});
  if (control_fd >= 0) fds.push_back({control_fd, POLLIN, 0});
  std::vector<std::uint8_t> buf(65536);
  std::string control_line;
  while (!g_stop) {
    const double wait = pending.empty() ? 0.1 : std::max(0.0, pending.top().time - now());
    const timespec ts{static_cast<time_t>(wait),
                      static_cast<long>((wait - static_cast<double>(static_cast<time_t>(wait))) * 1e9)};
    ::ppoll(fds.data(), fds.size(), &ts, nullptr);
    for (std::size_t i = 0; i < hosts.size(); ++i) {
      if ((fds[i].revents & POLLIN) == 0) continue;
      for (;;) {
        const ssize_t n = ::read(hosts[i].tun, buf.data(), buf.size());
        if (n <= 0) break;
        const double t = now();
        const auto size = static_cast<std::size_t>(n);
        sent_bytes[i] += size;
        const auto kind = cf::linkemu::rtps_traffic(buf.data(), size);
        if (kind == cf::linkemu::RtpsTraffic::Discovery) discovery_bytes[i] += size;
        if (kind == cf::linkemu::RtpsTraffic::UserData) user_bytes[i] += size;
        const auto to = router.targets(i, buf.data(), size);
        if (to.empty()) ++unroutable;
        for (const std::size_t j : to) {
          const bool out = hosts[i].out || hosts[j].out || cf::linkemu::in_outage(hosts[i].outages, t) ||
                           cf::linkemu::in_outage(hosts[j].outages, t);
          if (const auto at = links[i][j].offer(t, size, out)) {
            pending.push({*at, seq++, j, std::vector<std::uint8_t>(buf.begin(), buf.begin() + n)});
          }
        }
      }
    }
    if (control_fd >= 0 && (fds.back().revents & POLLIN) != 0) {
      char c[256];
      for (ssize_t n; (n = ::read(control_fd, c, sizeof c)) > 0;) control_line.append(c, static_cast<std::size_t>(n));
      for (auto nl = control_line.find('\n'); nl != std::string::npos; nl = control_line.find('\n')) {
        std::istringstream cmd(control_line.substr(0, nl));
        control_line.erase(0, nl + 1);
        std::string verb, who;
        cmd >> verb >> who;
        for (auto& h : hosts) {
          if (who.empty() || h.name == who) h.out = verb == "down";
        }
        std::cout << "t=" << now() << " s: " << verb << " " << (who.empty() ? "every link" : who) << std::endl;
      }
    }
    const double t = now();
    while (!pending.empty() && pending.top().time <= t) {
      const Delivery& d = pending.top();
      (void)!::write(hosts[d.to].tun, d.packet.data(), d.packet.size());
      pending.pop();
    }
  }
  if (!stats_file.empty()) {
    std::ofstream out(stats_file);
    const double elapsed = now();
    out << "{\"seconds\": " << elapsed << ", \"unroutable\": " << unroutable << ", \"hosts\": {";
    for (std::size_t i = 0; i < hosts.size(); ++i) {
      std::uint64_t received = 0, lost = 0, lost_outage = 0, lost_queue = 0;
      const std::uint64_t sent = sent_bytes[i];
      for (std::size_t j = 0; j < hosts.size(); ++j) {
        received += links[j][i].stats().delivered_bytes;
        lost += links[i][j].stats().lost;
        lost_outage += links[i][j].stats().lost_outage;
        lost_queue += links[i][j].stats().lost_queue;
      }
      out << (i ? ", " : "") << "\"" << hosts[i].name << "\": {\"sent_bytes\": " << sent
          << ", \"sent_discovery_bytes\": " << discovery_bytes[i] << ", \"sent_user_data_bytes\": " << user_bytes[i]
          << ", \"received_bytes\": " << received << ", \"lost\": " << lost << ", \"lost_outage\": " << lost_outage
          << ", \"lost_queue\": " << lost_queue << "}";
    }
    out << "}}\n";
  }
  if (!control.empty()) ::unlink(control.c_str());
  return 0;
}
