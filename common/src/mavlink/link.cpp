#include "cf/common/mavlink/link.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <map>
#include <mutex>
#include <optional>

namespace cf::mavlink {
namespace {

std::string os_error(const std::string& what) {
  return what + ": " + std::strerror(errno);
}

// Waits until `fd` has bytes to read or `timeout` passes: whether it has.
Result<bool> readable(int fd, std::chrono::milliseconds timeout) {
  pollfd p{fd, POLLIN, 0};
  const int r = ::poll(&p, 1, static_cast<int>(timeout.count()));
  if (r < 0 && errno != EINTR) return make_error(os_error("poll"));
  return r > 0;
}

class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  [[nodiscard]] int get() const { return fd_; }

 private:
  int fd_;
};

Result<sockaddr_in> resolve(const std::string& host, int port, const std::string& url) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  if (host.empty() || host == "0.0.0.0") {
    a.sin_addr.s_addr = htonl(INADDR_ANY);
    return a;
  }
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  if (::getaddrinfo(host.c_str(), nullptr, &hints, &found) != 0 || found == nullptr)
    return make_error(url + ": cannot resolve host '" + host + "'");
  a.sin_addr = reinterpret_cast<sockaddr_in*>(found->ai_addr)->sin_addr;
  ::freeaddrinfo(found);
  return a;
}

class UdpLink final : public Link {
 public:
  UdpLink(int fd, std::string url, std::optional<sockaddr_in> peer, bool follows_sender)
      : fd_(fd), url_(std::move(url)), peer_(peer), follows_sender_(follows_sender) {}
  Status send(std::span<const std::uint8_t> bytes) override {
    std::optional<sockaddr_in> to;
    {
      const std::lock_guard lock(peer_mutex_);
      to = peer_;
    }
    if (!to) {
      ++unsent_;
      return {};
    }
    if (::sendto(fd_.get(), bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&*to), sizeof(*to)) < 0) {
      ++unsent_;
      // A peer not listening yet (ICMP port unreachable) is normal while the other side starts.
      if (errno == ECONNREFUSED) return {};
      return make_error(os_error(url_ + ": send"));
    }
    return {};
  }
  Result<std::size_t> receive(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) override {
    const auto ready = readable(fd_.get(), timeout);
    if (!ready) return ready.error();
    if (!*ready) return std::size_t{0};
    sockaddr_in from{};
    socklen_t len = sizeof(from);
    const auto n = ::recvfrom(fd_.get(), buffer.data(), buffer.size(), 0, reinterpret_cast<sockaddr*>(&from), &len);
    if (n < 0) {
      if (errno == ECONNREFUSED || errno == EAGAIN || errno == EINTR) return std::size_t{0};
      return make_error(os_error(url_ + ": receive"));
    }
    if (follows_sender_) {
      const std::lock_guard lock(peer_mutex_);
      peer_ = from;
    }
    return static_cast<std::size_t>(n);
  }
  [[nodiscard]] std::string describe() const override { return url_; }

 private:
  Descriptor fd_;
  std::string url_;
  std::mutex peer_mutex_;  // send() runs on the component's loop, receive() on the reader thread
  std::optional<sockaddr_in> peer_;
  bool follows_sender_;
};

class SerialLink final : public Link {
 public:
  SerialLink(int fd, std::string url) : fd_(fd), url_(std::move(url)) {}
  Status send(std::span<const std::uint8_t> bytes) override {
    std::size_t done = 0;
    while (done < bytes.size()) {
      const auto n = ::write(fd_.get(), bytes.data() + done, bytes.size() - done);
      if (n < 0) {
        if (errno == EINTR || errno == EAGAIN) continue;
        ++unsent_;
        return make_error(os_error(url_ + ": write"));
      }
      done += static_cast<std::size_t>(n);
    }
    return {};
  }
  Result<std::size_t> receive(std::span<std::uint8_t> buffer, std::chrono::milliseconds timeout) override {
    const auto ready = readable(fd_.get(), timeout);
    if (!ready) return ready.error();
    if (!*ready) return std::size_t{0};
    const auto n = ::read(fd_.get(), buffer.data(), buffer.size());
    if (n < 0)
      return errno == EAGAIN || errno == EINTR ? Result<std::size_t>(std::size_t{0})
                                               : Result<std::size_t>(make_error(os_error(url_ + ": read")));
    return static_cast<std::size_t>(n);
  }
  [[nodiscard]] std::string describe() const override { return url_; }

 private:
  Descriptor fd_;
  std::string url_;
};

Result<int> parse_port(const std::string& text, const std::string& url) {
  char* end = nullptr;
  const long port = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || port < 1 || port > 65535)
    return make_error(url + ": port '" + text + "' is not a number from 1 to 65535");
  return static_cast<int>(port);
}

Result<std::unique_ptr<Link>> open_udp(const std::string& rest, const std::string& url, bool listen) {
  const auto colon = rest.rfind(':');
  if (colon == std::string::npos) return make_error(url + ": expected HOST:PORT after the scheme");
  const auto port = parse_port(rest.substr(colon + 1), url);
  if (!port) return port.error();
  const std::string host = rest.substr(0, colon);
  if (!listen && host.empty()) return make_error(url + ": udpout needs the host to send to");
  const auto address = resolve(host, *port, url);
  if (!address) return address.error();
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return make_error(os_error(url + ": socket"));
  if (listen) {
    const int one = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
    if (::bind(fd, reinterpret_cast<const sockaddr*>(&*address), sizeof(*address)) < 0) {
      const auto e = os_error(url + ": bind");
      ::close(fd);
      return make_error(e);
    }
    return std::unique_ptr<Link>(std::make_unique<UdpLink>(fd, url, std::nullopt, true));
  }
  return std::unique_ptr<Link>(std::make_unique<UdpLink>(fd, url, *address, false));
}

Result<speed_t> baud_constant(const std::string& text, const std::string& url) {
  static const std::map<std::string, speed_t> kBauds{
      {"9600", B9600},     {"19200", B19200},   {"38400", B38400},   {"57600", B57600},   {"115200", B115200},
      {"230400", B230400}, {"460800", B460800}, {"500000", B500000}, {"921600", B921600}, {"1500000", B1500000}};
  const auto it = kBauds.find(text);
  if (it == kBauds.end()) return make_error(url + ": baud rate '" + text + "' is not one a serial port takes");
  return it->second;
}

Result<std::unique_ptr<Link>> open_serial(const std::string& rest, const std::string& url) {
  const auto colon = rest.rfind(':');
  if (colon == std::string::npos) return make_error(url + ": expected DEVICE:BAUD after serial://");
  const auto baud = baud_constant(rest.substr(colon + 1), url);
  if (!baud) return baud.error();
  const std::string device = rest.substr(0, colon);
  const int fd = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) return make_error(os_error(url + ": open " + device));
  termios t{};
  if (::tcgetattr(fd, &t) == 0) {
    ::cfmakeraw(&t);
    ::cfsetispeed(&t, *baud);
    ::cfsetospeed(&t, *baud);
    t.c_cflag |= CLOCAL | CREAD;
    t.c_cflag &= ~static_cast<tcflag_t>(CRTSCTS);
    ::tcsetattr(fd, TCSANOW, &t);
  }
  return std::unique_ptr<Link>(std::make_unique<SerialLink>(fd, url));
}

}  // namespace

Result<std::unique_ptr<Link>> open_link(const std::string& url) {
  const auto scheme_end = url.find("://");
  if (scheme_end == std::string::npos)
    return make_error("connection '" + url + "': expected udp://[HOST]:PORT, udpout://HOST:PORT or serial://DEV:BAUD");
  const std::string scheme = url.substr(0, scheme_end);
  const std::string rest = url.substr(scheme_end + 3);
  if (scheme == "udp") return open_udp(rest, url, true);
  if (scheme == "udpout") return open_udp(rest, url, false);
  if (scheme == "serial") return open_serial(rest, url);
  return make_error("connection '" + url + "': unknown scheme '" + scheme + "' (udp, udpout or serial)");
}

}  // namespace cf::mavlink
