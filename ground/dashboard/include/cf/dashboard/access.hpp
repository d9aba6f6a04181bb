#pragma once
// Who may use the dashboard: on loopback anyone on this machine; beyond it only with the
// run's token (generated per run, printed once), as `Authorization: Bearer TOKEN`, a `token` query
// parameter (the page's first load, EventSource, which cannot set headers) or the cookie the page gets
// then; and a command (POST) from a page of another origin is refused, so another site open in the
// director's browser cannot send the drones commands.
#include <string>

namespace cf::dashboard {

struct AccessPolicy {
  std::string token;  // empty: no token accepted (loopback only)
};

struct HttpRequestView {
  std::string method;           // "GET", "POST"
  std::string remote_address;   // the peer's IP
  std::string host;             // the Host header
  std::string origin;           // the Origin header ("" when absent)
  std::string authorization;    // the Authorization header
  std::string cookie;           // the Cookie header
  std::string token_parameter;  // ?token=
};

struct AccessDecision {
  int status = 200;         // 200, 401 or 403
  std::string reason;       // why not
  bool set_cookie = false;  // the token came as a parameter: keep it in a cookie for the page's requests
  [[nodiscard]] bool allowed() const { return status == 200; }
};

inline constexpr const char* kTokenCookie = "cinefleet_token";

bool is_loopback(const std::string& address);
AccessDecision decide_access(const AccessPolicy& policy, const HttpRequestView& request);
// A random token of `bytes` bytes from the system's random source, as hex.
std::string make_token(std::size_t bytes = 16);

}  // namespace cf::dashboard
