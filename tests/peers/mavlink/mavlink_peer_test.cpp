// npm's node-mavlink, installed at test time into the build folder
// (never linked), reads every frame cinefleet's codec writes and writes frames cinefleet's codec reads,
// for every message of the table, every field compared. Skipped, saying why, where npm or node cannot
// be had; never passing without the peer.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cf/common/mavlink/frame.hpp"
#include "cf/common/mavlink/link.hpp"
#include "cf/common/mavlink/message.hpp"
#include "cf/common/mavlink/message_table.hpp"
#include "cf/common/mavlink/payload.hpp"
#include "cf/common/mavlink/protocol.hpp"
#include "cf/test/npm_peer.hpp"
#include "cf/test/support.hpp"
#include "cf/ual/mavlink_vehicle.hpp"

namespace cf::mavlink {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// Field i of a message gets i + 1 (floats i + 1.5; text "field<i>"; array element k: i + 1 + k): the
// rule peer.mjs follows too.
json value_of(const Field& f, std::size_t i) {
  const bool real = f.type == FieldType::F32 || f.type == FieldType::F64;
  auto one = [&](std::size_t k) { return real ? static_cast<double>(i + k) + 1.5 : static_cast<double>(i + k + 1); };
  if (f.type == FieldType::Char) return "field" + std::to_string(i);
  if (f.count == 1) return one(0);
  json a = json::array();
  for (std::size_t k = 0; k < f.count; ++k) a.push_back(one(k));
  return a;
}

class MavlinkPeer : public ::testing::Test {
 protected:
  void SetUp() override {
    const fs::path npm_dir = CF_NPM_PEERS_DIR;
    // mavlink-mappings pinned too: node-mavlink takes its message definitions from there.
    const auto why =
        test::install_npm_packages(npm_dir.string(), {"node-mavlink@2.3.0", "mavlink-mappings@1.0.21-20250824-1"});
    if (!why.empty()) GTEST_SKIP() << why;
    // The scripts next to their node_modules, so that node resolves the package from there.
    script_ = (npm_dir / "peer.mjs").string();
    vehicle_script_ = (npm_dir / "peer_vehicle.mjs").string();
    fs::copy_file(test::source("tests/peers/mavlink/peer.mjs"), script_, fs::copy_options::overwrite_existing);
    fs::copy_file(test::source("tests/peers/mavlink/peer_vehicle.mjs"), vehicle_script_,
                  fs::copy_options::overwrite_existing);
  }
  // The table's messages node-mavlink defines too. PX4's event messages (410-412) are not in the
  // mavlink-mappings it is built from; any other message missing there fails the test.
  std::vector<MessageInfo> shared_messages() {
    std::vector<std::string> args{"known"};
    for (const auto& m : messages()) args.push_back(std::to_string(m.id));
    const auto r = node(args);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const auto known = lines_of_arrays(r.output);
    std::vector<MessageInfo> shared;
    std::vector<int> missing;
    for (const auto& m : messages()) {
      const bool there = std::find(known.begin(), known.end(), static_cast<int>(m.id)) != known.end();
      if (there)
        shared.push_back(m);
      else
        missing.push_back(static_cast<int>(m.id));
    }
    EXPECT_EQ(missing, (std::vector<int>{410, 411, 412}));
    return shared;
  }
  static std::vector<int> lines_of_arrays(const std::string& output) {
    std::istringstream in(output);
    for (std::string line; std::getline(in, line);) {
      if (!line.empty() && line[0] == '[') return json::parse(line).get<std::vector<int>>();
    }
    return {};
  }
  test::ProcessResult node(const std::vector<std::string>& args) {
    std::vector<std::string> argv{"/usr/bin/env", "node", script_};
    argv.insert(argv.end(), args.begin(), args.end());
    return test::run_process(argv, std::chrono::seconds(60));
  }
  static std::vector<json> lines(const std::string& output) {
    std::vector<json> out;
    std::istringstream in(output);
    for (std::string line; std::getline(in, line);) {
      if (!line.empty() && line[0] == '{') out.push_back(json::parse(line));
    }
    return out;
  }
  test::TempDir dir_;
  std::string script_;
  std::string vehicle_script_;
};

void expect_field(const std::string& where, const json& want, const json& got) {
  if (want.is_string()) {
    EXPECT_EQ(got, want) << where;
  } else if (want.is_array()) {
    ASSERT_TRUE(got.is_array()) << where << ": " << got;
    ASSERT_EQ(got.size(), want.size()) << where;
    for (std::size_t k = 0; k < want.size(); ++k)
      EXPECT_NEAR(got[k].get<double>(), want[k].get<double>(), 1e-6) << where;
  } else {
    EXPECT_NEAR(got.get<double>(), want.get<double>(), 1e-6) << where;
  }
}

TEST_F(MavlinkPeer, ReadsEveryFrameWeWriteWithEveryField) {
  // Arrange: one frame per message, every field set by the rule, in one file.
  std::vector<std::uint8_t> stream;
  const auto shared = shared_messages();
  std::uint8_t seq = 0;
  for (const auto& m : shared) {
    PayloadWriter w(m);
    for (std::size_t i = 0; i < m.fields.size(); ++i) {
      const Field& f = m.fields[i];
      const json v = value_of(f, i);
      if (v.is_string()) {
        ASSERT_TRUE(w.set_text(f.name, v.get<std::string>()));
      } else if (v.is_array()) {
        for (std::size_t k = 0; k < v.size(); ++k) ASSERT_TRUE(w.set(f.name, v[k].get<double>(), k));
      } else {
        ASSERT_TRUE(w.set(f.name, v.get<double>())) << m.name << "." << f.name;
      }
    }
    Frame frame;
    frame.sequence = seq++, frame.system_id = 1, frame.component_id = 191, frame.message_id = m.id;
    frame.payload = w.bytes();
    const auto bytes = encode(frame);
    ASSERT_TRUE(bytes) << bytes.error().message;
    stream.insert(stream.end(), bytes->begin(), bytes->end());
  }
  std::ofstream(dir_.file("ours.bin"), std::ios::binary)
      .write(reinterpret_cast<const char*>(stream.data()), static_cast<std::streamsize>(stream.size()));
  // Act
  const auto r = node({"decode", dir_.file("ours.bin")});
  // Assert: every frame decoded there, its CRC valid, every field the value we wrote.
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto got = lines(r.output);
  ASSERT_EQ(got.size(), shared.size() + 1) << r.output;
  EXPECT_EQ(got.back()["crc_errors"], 0);
  for (std::size_t n = 0; n < shared.size(); ++n) {
    const MessageInfo& m = shared[n];
    EXPECT_EQ(got[n]["name"], std::string(m.name));
    EXPECT_EQ(got[n]["compid"], 191);
    for (std::size_t i = 0; i < m.fields.size(); ++i) {
      const std::string where = std::string(m.name) + "." + std::string(m.fields[i].name);
      ASSERT_TRUE(got[n]["fields"].contains(std::string(m.fields[i].name))) << where;
      expect_field(where, value_of(m.fields[i], i), got[n]["fields"][std::string(m.fields[i].name)]);
    }
  }
}

TEST_F(MavlinkPeer, FramesItWritesAreReadHereWithEveryField) {
  // Arrange
  std::vector<std::string> args{"encode", dir_.file("theirs.bin")};
  const auto shared = shared_messages();
  for (const auto& m : shared) args.push_back(std::to_string(m.id));
  // Act
  const auto r = node(args);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string bytes = test::read_file(dir_.file("theirs.bin"));
  FrameParser parser;
  const auto frames = parser.push(std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
  // Assert
  const auto set = lines(r.output);
  ASSERT_EQ(frames.size(), shared.size());
  ASSERT_EQ(set.size(), shared.size());
  EXPECT_EQ(parser.counters().bad_crc, 0u);
  EXPECT_EQ(parser.counters().dropped_bytes, 0u);
  for (std::size_t n = 0; n < frames.size(); ++n) {
    const MessageInfo& m = *find_message(frames[n].message_id);
    EXPECT_EQ(set[n]["msgid"], m.id);
    const PayloadReader reader(m, frames[n].payload);
    for (const auto& [name, want] : set[n]["fields"].items()) {
      const std::string where = std::string(m.name) + "." + name;
      const auto slot = find_field(m, name);
      ASSERT_TRUE(slot) << where << ": a field the peer has and the table has not";
      if (want.is_string()) {
        EXPECT_EQ(*reader.text(name), want.get<std::string>()) << where;
      } else if (want.is_array()) {
        for (std::size_t k = 0; k < want.size(); ++k)
          EXPECT_NEAR(*reader.get(name, k), want[k].get<double>(), 1e-6) << where;
      } else {
        EXPECT_NEAR(*reader.get(name), want.get<double>(), 1e-6) << where;
      }
    }
  }
}

// cinefleet's vehicle layer, with its MAVLink backend on a real UDP link, flies node-mavlink's scripted
// PX4-like vehicle (peer_vehicle.mjs) on the wall clock: what a drone's companion computer does.
class FlightAgainstThePeer {
 public:
  FlightAgainstThePeer(const std::string& url, const GeoPoint& mission_origin)
      : link_(open_link(url).value()),
        vehicle_(ual::VehicleSettings{}, ual::MavlinkSettings{}, [this](const Frame& f) { send(f); }) {
    vehicle_.set_origin(mission_origin);
  }
  void send(const Frame& f) {
    Frame out = f;
    out.sequence = sequence_++;
    if (auto b = encode(out)) (void)link_->send(*b);
  }
  // Runs the layer for `seconds` (or until `done`), `each` before every update (the executor's part).
  bool run(double seconds, const std::function<bool()>& done = {}, const std::function<void()>& each = {}) {
    const double until = now() + seconds;
    std::array<std::uint8_t, 2048> buffer{};
    while (now() < until) {
      const auto n = link_->receive(buffer, std::chrono::milliseconds(5));
      if (n && *n > 0) {
        for (const auto& f : parser_.push(std::span<const std::uint8_t>(buffer.data(), *n))) {
          if (f.message_id == 77) acks_.push_back(f);
          if (const auto st = vehicle_.on_frame(f, now())) last_ = *st;
        }
      }
      if (now() - last_update_ >= 1.0 / 30.0) {
        last_update_ = now();
        if (each) each();
        vehicle_.update(now());
        vehicle_.tick(now());
      }
      if (done && done()) return true;
    }
    return false;
  }
  [[nodiscard]] double now() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  ual::MavlinkVehicle& vehicle() { return vehicle_; }
  [[nodiscard]] const VehicleState& state() const { return last_; }
  [[nodiscard]] const std::vector<Frame>& acks() const { return acks_; }
  [[nodiscard]] const FrameParser& parser() const { return parser_; }

 private:
  std::unique_ptr<Link> link_;
  FrameParser parser_;
  ual::MavlinkVehicle vehicle_;
  std::uint8_t sequence_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double last_update_ = -1.0;
  VehicleState last_;
  std::vector<Frame> acks_;
};

TEST_F(MavlinkPeer, FliesTakeOffOffboardAndLandingAgainstItsScriptedVehicleWhichRefusesOffboardUnstreamed) {
  // Arrange: the peer vehicle starts 30 m north-east of the mission origin, on a port of this test's own.
  const GeoPoint origin{37.4100, -5.9900, 20.0};
  const GeoPoint start{37.41027, -5.98966, 20.0};
  const int port = 21000 + test::unique_domain_id();
  const std::string log = dir_.file("vehicle.log");
  const int pid = test::start_process({"/usr/bin/env", "node", vehicle_script_, std::to_string(port),
                                       std::to_string(start.lat), std::to_string(start.lon), std::to_string(start.alt)},
                                      log);
  ASSERT_TRUE(test::wait_until([&] { return test::read_file(log).find("listening") != std::string::npos; },
                               std::chrono::seconds(20)))
      << test::read_file(log);
  FlightAgainstThePeer flight("udpout://127.0.0.1:" + std::to_string(port), origin);
  auto& v = flight.vehicle();
  const bool connected = flight.run(5.0, [&] { return v.has_state(); });
  const Vec3 on_ground = flight.state().position;
  // Act 1: a companion that asks for OFFBOARD without streaming first.
  auto ask = make_frame(
      "COMMAND_LONG",
      {{"target_system", 1}, {"target_component", 1}, {"command", kCmdDoSetMode}, {"param1", 1}, {"param2", 6}});
  ask->system_id = 191, ask->component_id = 191;
  flight.send(*ask);
  flight.run(0.5);
  // Act 2: take off 4 m, 3 s east at 1 m/s, land.
  ASSERT_TRUE(v.take_off(4.0, flight.now()));
  const bool flying = flight.run(10.0, [&] { return v.flight_state() == FlightState::FlyingAuto; });
  const Vec3 climbed = flight.state().position;
  flight.run(3.0, {}, [&] { (void)v.set_velocity(Vec3(1.0, 0.0, 0.0), 0.0, flight.now(), AvoidanceRole::Shooting); });
  const Vec3 moved = flight.state().position;
  const auto mode_while_streaming = v.telemetry().status().custom_mode;
  ASSERT_TRUE(v.land(flight.now()));
  const bool landed = flight.run(10.0, [&] { return v.flight_state() == FlightState::LandedDisarmed; });
  test::stop_process(pid);
  const std::string peer_log = test::read_file(log);
  // Assert: the unstreamed request refused by the peer; the layer's own switch accepted after its stream.
  ASSERT_TRUE(connected) << peer_log;
  const auto& acks = flight.acks();
  const auto first_mode_answer = std::find_if(acks.begin(), acks.end(), [](const Frame& f) {
    return Message(f).get("command") == static_cast<double>(kCmdDoSetMode);
  });
  ASSERT_NE(first_mode_answer, acks.end());
  EXPECT_EQ(Message(*first_mode_answer).get("result"), static_cast<double>(CommandResult::TemporarilyRejected));
  EXPECT_NE(peer_log.find("offboard_refused"), std::string::npos);
  EXPECT_TRUE(flying) << to_string(v.flight_state()) << " " << v.last_refusal();
  EXPECT_TRUE(landed) << to_string(v.flight_state());
  EXPECT_EQ(mode_while_streaming, 6u << 16U) << "PX4 OFFBOARD";
  EXPECT_EQ(v.counters().refusals, 0u) << v.last_refusal();
  // The positions are the peer's, in the mission frame: 30 m north-east of its origin, 4 m up, 3 m east.
  EXPECT_NEAR(on_ground.x(), 30.2, 0.5);
  EXPECT_NEAR(on_ground.y(), 30.0, 0.5);
  EXPECT_NEAR(climbed.z() - on_ground.z(), 4.0, 0.35);
  EXPECT_NEAR(moved.x() - climbed.x(), 3.0, 0.6);
  EXPECT_NEAR(moved.y() - climbed.y(), 0.0, 0.2);
  EXPECT_EQ(flight.parser().counters().bad_crc, 0u);
  EXPECT_NE(peer_log.find("\"crc_errors\":0"), std::string::npos) << peer_log;
}

}  // namespace
}  // namespace cf::mavlink
