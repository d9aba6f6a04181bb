// The dashboard alone on a domain (no mission flying), bound beyond loopback with the
// token it prints once: a request from another address without the token is refused (401), with it served;
// a command from a page of another origin is refused (403); a malformed command is refused (400) and
// nothing changes. Requests from "another address" go to this machine's first non-loopback IPv4 address
// (skipped where it has none).
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <httplib.h>
#include <ifaddrs.h>
#include <netinet/in.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "cf/test/support.hpp"

namespace cf::test {
namespace {

using nlohmann::json;

std::string non_loopback_address() {
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return {};
  std::string found;
  for (ifaddrs* a = list; a != nullptr && found.empty(); a = a->ifa_next) {
    if (a->ifa_addr == nullptr || a->ifa_addr->sa_family != AF_INET) continue;
    char text[INET_ADDRSTRLEN] = {};
    inet_ntop(AF_INET, &reinterpret_cast<sockaddr_in*>(a->ifa_addr)->sin_addr, text, sizeof text);
    if (std::string(text).rfind("127.", 0) != 0) found = text;
  }
  freeifaddrs(list);
  return found;
}

class DashboardHttp : public ::testing::Test {
 protected:
  void SetUp() override {
    address_ = non_loopback_address();
    if (address_.empty()) GTEST_SKIP() << "this machine has no non-loopback IPv4 address to come from";
    port_ = 18000 + unique_domain_id();
    pid_ = start_process({bin("cinefleet-dashboard"), "--mission", source("missions/demo.yaml"), "--domain",
                          std::to_string(unique_domain_id()), "--set", "dashboard.bind=0.0.0.0", "--set",
                          "dashboard.port=" + std::to_string(port_)},
                         dir_.file("dashboard.log"));
    const std::regex printed(R"(dashboard: http://0\.0\.0\.0:\d+/\?token=([0-9a-f]{32}))");
    ASSERT_TRUE(wait_until(
        [&] {
          std::smatch m;
          const std::string log = read_file(dir_.file("dashboard.log"));
          if (!std::regex_search(log, m, printed)) return false;
          token_ = m[1];
          return true;
        },
        std::chrono::seconds(20)))
        << read_file(dir_.file("dashboard.log"));
  }
  void TearDown() override {
    if (pid_ > 0) stop_process(pid_);
  }
  [[nodiscard]] httplib::Client client(const std::string& host) const {
    httplib::Client c(host, port_);
    c.set_connection_timeout(5);
    c.set_read_timeout(5);
    return c;
  }
  TempDir dir_;
  std::string address_, token_;
  int port_ = 0;
  int pid_ = -1;
};

TEST_F(DashboardHttp, FromAnotherAddressOnlyWithTheTokenItPrinted) {
  auto remote = client(address_);

  const auto without = remote.Get("/api/state");
  const auto wrong = remote.Get("/api/state", {{"Authorization", "Bearer " + std::string(32, '0')}});
  const auto bearer = remote.Get("/api/state", {{"Authorization", "Bearer " + token_}});
  const auto parameter = remote.Get("/?token=" + token_);
  const auto page = client("127.0.0.1").Get("/");

  ASSERT_TRUE(without && wrong && bearer && parameter && page);
  EXPECT_EQ(without->status, 401);
  EXPECT_NE(without->body.find("a token is needed from " + address_), std::string::npos) << without->body;
  EXPECT_EQ(wrong->status, 401);
  EXPECT_EQ(bearer->status, 200);
  EXPECT_EQ(json::parse(bearer->body)["sections"]["map"]["id"], "demo");
  EXPECT_EQ(parameter->status, 200);
  EXPECT_NE(parameter->get_header_value("Set-Cookie").find("cinefleet_token=" + token_), std::string::npos);
  EXPECT_NE(parameter->body.find("<title>cinefleet"), std::string::npos);
  EXPECT_EQ(page->status, 200);  // loopback: no token
}

TEST_F(DashboardHttp, ACommandFromAnotherOriginIsForbiddenAndAMalformedOneChangesNothing) {
  auto local = client("127.0.0.1");
  const std::string self = "http://127.0.0.1:" + std::to_string(port_);
  const auto before = json::parse(local.Get("/api/state")->body)["revision"];

  const auto foreign =
      local.Post("/api/alarm", {{"Origin", "http://evil.example"}}, R"({"drone": "drone1"})", "application/json");
  const auto malformed = local.Post("/api/alarm", {{"Origin", self}}, R"({"drone": )", "application/json");
  const auto mistyped = local.Post("/api/event", {{"Origin", self}}, R"({"event": 7})", "application/json");
  const auto not_now = local.Post("/api/event", {{"Origin", self}}, R"({"event": "START_RACE"})", "application/json");
  const auto after = json::parse(local.Get("/api/state")->body)["revision"];

  ASSERT_TRUE(foreign && malformed && mistyped && not_now);
  EXPECT_EQ(foreign->status, 403);
  EXPECT_EQ(malformed->status, 400);
  EXPECT_EQ(json::parse(malformed->body)["error"], "the body is not JSON");
  EXPECT_EQ(mistyped->status, 400);
  EXPECT_EQ(not_now->status, 409);  // no mission runs on this domain
  EXPECT_EQ(json::parse(not_now->body)["error"], "the mission is loading, not running");
  EXPECT_EQ(after, before);
  const std::string log = read_file(dir_.file("dashboard.log"));
  EXPECT_EQ(log.find("[info] command from"), std::string::npos) << "a refused command went out:\n" << log;
  EXPECT_NE(log.find("refused (400): the body is not JSON"), std::string::npos) << log;
}

}  // namespace
}  // namespace cf::test
