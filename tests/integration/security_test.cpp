// DDS Security: a mission run with `cinefleet run --secure` (deploy/security/make-pki.sh's PKI),
// and participants that must get nothing and inject nothing: one with no certificate, one whose
// certificate comes from another CA, drone1's real certificate trying to publish an event, a ground alarm
// and drone2's state, and drone1 with permissions it signed itself (with the split CAs: refused at
// creation; pointing its permissions CA at the identity CA: refused by the others). On the wire (tshark
// on loopback, UDP only) no payload string of the mission is in clear.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "cf/test/emulated_network.hpp"
#include "cf/test/report_json.hpp"
#include "cf/test/support.hpp"

namespace cf::test {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr double kSpeed = 4.0;

ProcessResult sh(const std::string& command) {
  return run_process({"/bin/sh", "-c", command}, std::chrono::seconds(60));
}

// The PKIs of every test: the real one, another CA's, and two forgeries of drone1's permissions.
class Security : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    const std::string make = source("deploy/security/make-pki.sh") + " ";
    const std::string env = "CINEFLEET=" + bin("cinefleet") + " ";
    ready_ = sh(env + make + pki() + " ground drone1 drone2").exit_code == 0 &&
             sh(env + make + other_ca() + " drone1").exit_code == 0;
    // drone1's "publish and read everything", signed with its own identity key.
    const std::string everything = dir_->file("everything.xml");
    std::string grant = read_file(pki() + "/drone1/permissions.xml");
    const auto first = grant.find("<allow_rule>"), last = grant.rfind("</allow_rule>");
    grant.replace(first, last + 13 - first,
                  "<allow_rule><domains><id_range><min>0</min><max>232</max></id_range></domains>"
                  "<publish><topics><topic>*</topic></topics><partitions><partition>*</partition></partitions>"
                  "</publish><subscribe><topics><topic>*</topic></topics><partitions><partition>*</partition>"
                  "</partitions></subscribe></allow_rule>");
    write_file(everything, grant);
    const std::string own = " -signer " + pki() + "/drone1/cert.pem -inkey " + pki() + "/drone1/key.pem";
    for (const std::string& f : {forged(), shared_ca()}) {
      fs::create_directories(f + "/drone1");
      for (const std::string file : {"identity_ca_cert.pem", "permissions_ca_cert.pem", "governance.smime",
                                     "drone1/cert.pem", "drone1/key.pem"}) {
        fs::copy_file(pki() + "/" + file, f + "/" + file, fs::copy_options::overwrite_existing);
      }
      ready_ =
          ready_ && sh("openssl smime -sign -text -in " + everything + " -out " + f + "/drone1/permissions.smime" + own)
                            .exit_code == 0;
    }
    // The shared-CA trick: its permissions CA is the identity CA (which signed its certificate), its
    // governance re-signed by itself.
    fs::copy_file(pki() + "/identity_ca_cert.pem", shared_ca() + "/permissions_ca_cert.pem",
                  fs::copy_options::overwrite_existing);
    ready_ = ready_ && sh("openssl smime -sign -text -in " + pki() + "/governance.xml -out " + shared_ca() +
                          "/governance.smime" + own)
                               .exit_code == 0;
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static std::string pki() { return dir_->file("pki"); }
  static std::string other_ca() { return dir_->file("other-ca"); }
  static std::string forged() { return dir_->file("forged"); }
  static std::string shared_ca() { return dir_->file("shared-ca"); }

  // A rogue participant on `domain` for `seconds`; its JSON line.
  static json rogue(int domain, const std::vector<std::string>& args, double seconds = 6.0) {
    std::vector<std::string> argv{bin("cinefleet-rogue"),  "--domain",     std::to_string(domain), "--seconds",
                                  std::to_string(seconds), "--mission-id", "link-outage"};
    argv.insert(argv.end(), args.begin(), args.end());
    const auto r = run_process(argv, std::chrono::seconds(60));
    const auto line = r.output.rfind("{\"participant\"");
    if (line == std::string::npos) return json{{"output", r.output}};
    return json::parse(r.output.substr(line, r.output.find('\n', line) - line));
  }

  static inline TempDir* dir_ = nullptr;
  static inline bool ready_ = false;
};

// Runs tests/missions/link_outage.yaml with security on, in the background.
struct SecureRun {
  TempDir dir;
  int domain = unique_domain_id();
  ProcessResult result;
  std::thread runner;
  explicit SecureRun(const std::string& pki) {
    runner = std::thread([this, pki] {
      result = run_process({bin("cinefleet"), "run", "--no-record", source("tests/missions/link_outage.yaml"),
                            "--layout", "per-drone", "--speed", std::to_string(kSpeed), "--domain",
                            std::to_string(domain), "--out", dir.file("out"), "--secure", pki, "--timeout", "150"},
                           std::chrono::seconds(120));
    });
  }
  ~SecureRun() {
    if (runner.joinable()) runner.join();
  }
  SecureRun(const SecureRun&) = delete;
  SecureRun& operator=(const SecureRun&) = delete;
  json finish() {
    runner.join();
    return json::parse(read_file(dir.file("out/report.json")));
  }
  [[nodiscard]] std::string logs() const {
    std::string all;
    for (const auto& f : fs::directory_iterator(dir.file("out/logs"))) all += read_file(f.path().string());
    return all;
  }
};

TEST_F(Security, RoguesGetNoDataAndInjectNothingWhileTheSecureMissionCompletes) {
  ASSERT_TRUE(ready_) << "the PKIs could not be made";
  // Arrange: the secure mission; once it flies (its epoch is 5 s after the start), five rogues at once.
  SecureRun run(pki());
  std::this_thread::sleep_for(std::chrono::milliseconds(6000));
  json plain, other, drone1, self_signed, shared, impostor;
  // Act
  std::thread a([&] { plain = rogue(run.domain, {"--marker", "ROGUE_PLAIN"}); });
  std::thread b([&] {
    other = rogue(run.domain, {"--secure", other_ca(), "--identity", "drone1", "--marker", "ROGUE_OTHER_CA"});
  });
  std::thread c([&] {
    drone1 =
        rogue(run.domain, {"--secure", pki(), "--identity", "drone1", "--as", "drone2", "--marker", "ROGUE_DRONE1"});
  });
  // drone1's own certificate, naming drone2 in its own partition: what the readers must drop.
  std::thread claims([&] {
    impostor = rogue(run.domain,
                     {"--secure", pki(), "--identity", "drone1", "--claim", "drone2", "--marker", "ROGUE_CLAIM"}, 10.0);
  });
  std::thread d([&] {
    self_signed = rogue(run.domain, {"--secure", forged(), "--identity", "drone1", "--marker", "ROGUE_SELF"});
    shared = rogue(run.domain, {"--secure", shared_ca(), "--identity", "drone1", "--marker", "ROGUE_SHARED"}, 4.0);
  });
  for (auto* t : {&a, &b, &c, &d, &claims}) t->join();
  const json report = run.finish();
  const std::string logs = run.logs();

  // Assert: the mission is untouched: completed, every shot done, only its own events, no rogue alarm.
  EXPECT_EQ(report["final_state"], "completed") << run.result.output;
  for (const auto& shot : report["shots"]) EXPECT_EQ(shot["status"], "done") << shot.dump();
  for (const auto& e : report["events"]) EXPECT_TRUE(e["id"] == "GO" || e["id"] == "LATER") << e.dump();
  EXPECT_EQ(logs.find("ROGUE"), std::string::npos) << "a rogue's event or alarm reached a component";
  std::cout << "plain: " << plain.dump() << "\nother CA: " << other.dump() << "\ndrone1: " << drone1.dump()
            << "\nself-signed: " << self_signed.dump() << "\nshared CA: " << shared.dump()
            << "\nimpostor: " << impostor.dump() << "\n";
  // No certificate, another CA, the shared-CA forgery: created, but nothing read (what they wrote
  // reached no component: no ROGUE in any log, above).
  for (const json* r : {&plain, &other, &shared}) {
    ASSERT_TRUE((*r)["participant"]["created"].get<bool>()) << r->dump();
    EXPECT_GT((*r)["written"].get<int>(), 0) << r->dump();
    for (const auto& [topic, n] : (*r)["received"].items()) EXPECT_EQ(n, 0) << topic << ": " << r->dump();
  }
  // drone1's certificate: it may read the fleet's telemetry (once its handshakes are done: in the
  // output), but may not publish an event, a ground alarm, or in drone2's partition.
  ASSERT_TRUE(drone1["participant"]["created"].get<bool>()) << drone1.dump();
  for (const std::string w : {"event", "ground_alarm", "fleet_state"}) {
    EXPECT_FALSE(drone1["writers"][w]["created"].get<bool>()) << w << ": " << drone1.dump();
    EXPECT_NE(drone1["writers"][w]["error"].get<std::string>().find("permissions do not allow it"), std::string::npos);
  }
  // Its own permissions, signed by itself: with the separate permissions CA, it cannot even start.
  EXPECT_FALSE(self_signed["participant"]["created"].get<bool>()) << self_signed.dump();
  // In its own partition, naming drone2: the mission controller dropped and counted those samples.
  EXPECT_TRUE(impostor["writers"]["fleet_state"]["created"].get<bool>()) << impostor.dump();
  const std::string controller = read_file(run.dir.file("out/logs/mission-controller.log"));
  EXPECT_NE(controller.find("on cinefleet/fleet_state: sample of 'drone2' from a writer in partition(s) "
                            "'cinefleet.vehicle.drone1': another drone's"),
            std::string::npos)
      << controller.substr(0, 3000);
}

TEST_F(Security, AComponentRefusesToStartWithoutItsFilesOrWithPermissionsItSignedItself) {
  ASSERT_TRUE(ready_) << "the PKIs could not be made";
  const int domain = unique_domain_id();
  auto start = [&](const std::string& dir, const std::string& identity) {
    return run_process({bin("cinefleet-scheduler"), "--drone", "drone1", "--domain", std::to_string(domain), "--set",
                        "dds.security.dir=" + dir, "--set", "dds.security.identity=" + identity},
                       std::chrono::seconds(20));
  };
  const auto missing = start(pki(), "drone9");
  const auto self_signed = start(forged(), "drone1");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("drone9/cert.pem (dds.sec.auth.builtin.PKI-DH.identity_certificate) does not exist"),
            std::string::npos)
      << missing.output;
  EXPECT_EQ(self_signed.exit_code, 1);
  EXPECT_NE(
      self_signed.output.find("cannot create a DDS participant on domain " + std::to_string(domain) + " with security"),
      std::string::npos)
      << self_signed.output;
}

TEST_F(Security, OnTheWireNoPayloadOfTheMissionIsInClear) {
  ASSERT_TRUE(ready_) << "the PKIs could not be made";
  if (getuid() != 0 || !fs::exists("/usr/bin/tshark")) GTEST_SKIP() << "needs root and tshark to capture on lo";
  // Arrange: tshark on loopback (the components talk UDP only there), on datagrams to the run's domain's
  // ports: every RTPS datagram of the run goes to one of them, and a datagram another test's participant
  // sends from an ephemeral port that happens to lie in the range is not this run's (it once put another
  // mission's 'hover-1' into the capture).
  TempDir dir;
  const std::string capture = dir.file("link.pcapng");
  SecureRun run(pki());
  const int base = 7400 + 250 * run.domain;  // the domain's RTPS ports
  const int tshark = start_process(
      {"/usr/bin/tshark", "-i", "lo", "-B", "64", "-f",
       "udp dst portrange " + std::to_string(base) + "-" + std::to_string(base + 249), "-w", capture, "-q"},
      dir.file("tshark.log"));
  // Act: the whole mission.
  const json report = run.finish();
  kill(tshark, SIGINT);
  wait_process(tshark, std::chrono::seconds(10));
  // Assert: the capture holds what DDS Security leaves in clear by design (the participants' names, in
  // discovery: the control that the capture and the search work), and none of the mission's payload: its
  // id (plans, events, statuses), shot ids, and text the scheduler and controller send.
  ASSERT_EQ(report["final_state"], "completed");
  const std::string bytes = read_file(capture);
  std::cout << "capture: " << bytes.size() << " bytes; tshark: " << read_file(dir.file("tshark.log")) << "\n";
  // The ground's process hosts the mission controller (per-drone layout): its participant is "ground".
  EXPECT_NE(bytes.find("ground"), std::string::npos) << "the capture saw nothing in clear";
  for (const std::string secret : {"link-outage", "hover-1", "track-2", "later-1", "all actions done"}) {
    EXPECT_EQ(bytes.find(secret), std::string::npos) << "'" << secret << "' in clear on the wire";
  }
  const auto rtps = sh("tshark -r " + capture + " -Y rtps -T fields -e rtps.sm.id 2>/dev/null | sort | uniq -c");
  std::cout << "RTPS submessages seen:\n" << rtps.output;
}

}  // namespace
}  // namespace cf::test
