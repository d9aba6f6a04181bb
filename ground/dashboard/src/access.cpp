#include "cf/dashboard/access.hpp"

#include <fstream>
#include <sstream>

namespace cf::dashboard {
namespace {

// Compares without stopping at the first difference: the time taken does not tell how much matched.
bool same_secret(const std::string& a, const std::string& b) {
  if (a.size() != b.size() || a.empty()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

std::string cookie_value(const std::string& cookies, const std::string& name) {
  std::istringstream in(cookies);
  for (std::string item; std::getline(in, item, ';');) {
    const auto start = item.find_first_not_of(' ');
    if (start == std::string::npos) continue;
    const auto eq = item.find('=', start);
    if (eq != std::string::npos && item.compare(start, eq - start, name) == 0) return item.substr(eq + 1);
  }
  return {};
}

}  // namespace

bool is_loopback(const std::string& address) {
  return address.rfind("127.", 0) == 0 || address == "::1" || address.rfind("::ffff:127.", 0) == 0;
}

AccessDecision decide_access(const AccessPolicy& policy, const HttpRequestView& r) {
  AccessDecision d;
  if (!is_loopback(r.remote_address)) {
    const std::string bearer = r.authorization.rfind("Bearer ", 0) == 0 ? r.authorization.substr(7) : "";
    const bool by_header = same_secret(bearer, policy.token);
    const bool by_cookie = same_secret(cookie_value(r.cookie, kTokenCookie), policy.token);
    const bool by_parameter = same_secret(r.token_parameter, policy.token);
    if (!by_header && !by_cookie && !by_parameter) {
      d.status = 401;
      d.reason = policy.token.empty() ? "this dashboard serves this machine only (started without a token)"
                                      : "a token is needed from " + r.remote_address + " (the one printed at start-up)";
      return d;
    }
    d.set_cookie = by_parameter && !by_cookie;
  }
  if (r.method != "GET" && r.method != "HEAD" && !r.origin.empty() && r.origin != "http://" + r.host &&
      r.origin != "https://" + r.host) {
    d.status = 403;
    d.reason = "a command from the page of another origin (" + r.origin + ") is refused";
  }
  return d;
}

std::string make_token(std::size_t bytes) {
  std::ifstream random("/dev/urandom", std::ios::binary);
  std::string out;
  static const char* const kHex = "0123456789abcdef";
  for (std::size_t i = 0; i < bytes && random; ++i) {
    const auto c = static_cast<unsigned char>(random.get());
    out += kHex[c >> 4];
    out += kHex[c & 15];
  }
  return out;
}

}  // namespace cf::dashboard
