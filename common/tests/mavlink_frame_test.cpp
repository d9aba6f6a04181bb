// The MAVLink 2 codec against bytes worked out from the specification (mavlink.io, "Packet
// Serialization"): frames computed independently of this code, from common.xml's field order and the
// CRC-16/MCRF4XX definition, and written here as hex.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "cf/common/mavlink/crc.hpp"
#include "cf/common/mavlink/frame.hpp"
#include "cf/common/mavlink/message_table.hpp"
#include "cf/common/mavlink/signing.hpp"

namespace cf::mavlink {
namespace {

std::vector<std::uint8_t> bytes(std::initializer_list<int> v) {
  std::vector<std::uint8_t> out;
  for (const int b : v) out.push_back(static_cast<std::uint8_t>(b));
  return out;
}

// HEARTBEAT from a PX4 quadrotor: custom_mode 0 (uint32, first: the largest type), type 2 (quadrotor),
// autopilot 12 (PX4), base_mode 0x81 (armed, custom mode), system_status 4 (active), mavlink_version 3;
// sequence 0, system 1, component 1. CRC over bytes 1..18 and CRC_EXTRA 50: 0x8C63, little-endian.
const auto kHeartbeat = bytes({0xfd, 0x09, 0x00, 0x00, 0x00, 0x01, 0x01, 0x00, 0x00, 0x00, 0x00,
                               0x00, 0x00, 0x00, 0x02, 0x0c, 0x81, 0x04, 0x03, 0x63, 0x8c});

std::vector<std::uint8_t> heartbeat_payload() {
  return bytes({0, 0, 0, 0, 2, 12, 0x81, 4, 3});
}

TEST(MavlinkCrc, IsCrc16Mcrf4xx) {
  // The catalogue's check value for CRC-16/MCRF4XX: "123456789" gives 0x6F91.
  const char* check = "123456789";
  EXPECT_EQ(crc16(std::span(reinterpret_cast<const std::uint8_t*>(check), std::strlen(check))), 0x6F91);
}

TEST(MavlinkTable, HasEachMessageOnceWithItsCrcExtra) {
  EXPECT_EQ(find_message(0)->crc_extra, 50);    // HEARTBEAT
  EXPECT_EQ(find_message(84)->crc_extra, 143);  // SET_POSITION_TARGET_LOCAL_NED
  EXPECT_EQ(find_message(287)->crc_extra, 1);   // GIMBAL_MANAGER_SET_PITCHYAW
  EXPECT_EQ(find_message(77)->min_length, 3);   // COMMAND_ACK: command, result ...
  EXPECT_EQ(find_message(77)->max_length, 10);  // ... and its extensions
  EXPECT_EQ(find_message(9999), nullptr);
  for (const auto& a : messages()) {
    EXPECT_LE(a.min_length, a.max_length) << a.name;
    for (const auto& b : messages()) EXPECT_TRUE(&a == &b || a.id != b.id) << a.name;
  }
}

TEST(MavlinkFrame, EncodesAHeartbeatToTheBytesOfTheSpec) {
  Frame f;
  f.system_id = 1, f.component_id = 1, f.message_id = 0, f.payload = heartbeat_payload();
  const auto out = encode(f);
  ASSERT_TRUE(out) << out.error().message;
  EXPECT_EQ(*out, kHeartbeat);
}

TEST(MavlinkFrame, TruncatesTrailingZerosAndTheParserPadsThemBack) {
  // COMMAND_ACK for MAV_CMD_COMPONENT_ARM_DISARM (400 = 0x0190) accepted (result 0), nothing else: the
  // payload's 10 bytes shrink to the command's two, under the message's 3-byte minimum (v2 allows it).
  Frame f;
  f.sequence = 5, f.system_id = 1, f.component_id = 1, f.message_id = 77;
  f.payload = bytes({0x90, 0x01, 0, 0, 0, 0, 0, 0, 0, 0});
  const auto out = encode(f);
  ASSERT_TRUE(out);
  EXPECT_EQ(*out, bytes({0xfd, 0x02, 0x00, 0x00, 0x05, 0x01, 0x01, 0x4d, 0x00, 0x00, 0x90, 0x01, 0xb8, 0x2a}));
  FrameParser parser;
  const auto frames = parser.push(*out);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].payload, f.payload);  // zero-padded to the 10 bytes of the message with extensions
  EXPECT_EQ(frames[0].sequence, 5);
}

TEST(MavlinkFrame, AThreeByteMessageIdIsEncodedLittleEndian) {
  // GIMBAL_MANAGER_SET_PITCHYAW (287 = 0x00011F): flags 0, pitch -0.5 rad, yaw 0.25 rad, no rates, to
  // system 1, component 154 (a gimbal), device 0 (truncated); from 1/191, sequence 9.
  Frame f;
  f.sequence = 9, f.system_id = 1, f.component_id = 191, f.message_id = 287;
  f.payload = bytes({0, 0, 0, 0, 0x00, 0x00, 0x00, 0xbf, 0x00, 0x00, 0x80, 0x3e, 0, 0, 0, 0, 0, 0, 0, 0, 1, 154, 0});
  const auto out = encode(f);
  ASSERT_TRUE(out);
  EXPECT_EQ(*out, bytes({0xfd, 0x16, 0x00, 0x00, 0x09, 0x01, 0xbf, 0x1f, 0x01, 0x00, 0x00, 0x00,
                         0x00, 0x00, 0x00, 0x00, 0x00, 0xbf, 0x00, 0x00, 0x80, 0x3e, 0x00, 0x00,
                         0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x01, 0x9a, 0x42, 0x28}));
}

TEST(MavlinkFrame, RefusesAMessageNotInTheTableAndAPayloadTooLong) {
  Frame unknown;
  unknown.message_id = 9999, unknown.payload = {1};
  EXPECT_FALSE(encode(unknown));
  Frame long_heartbeat;
  long_heartbeat.payload = std::vector<std::uint8_t>(10, 1);
  const auto out = encode(long_heartbeat);
  ASSERT_FALSE(out);
  EXPECT_EQ(out.error().message, "HEARTBEAT: payload of 10 bytes, at most 9");
}

TEST(MavlinkParser, ReadsAMavlink1Heartbeat) {
  // The same heartbeat as v1: magic 0xFE, len, seq 7, system 1, component 1, id 0; CRC 0x3F7E.
  FrameParser parser;
  const auto frames = parser.push(
      bytes({0xfe, 0x09, 0x07, 0x01, 0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x02, 0x0c, 0x81, 0x04, 0x03, 0x7e, 0x3f}));
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].version, 1);
  EXPECT_EQ(frames[0].sequence, 7);
  EXPECT_EQ(frames[0].payload, heartbeat_payload());
  EXPECT_EQ(parser.counters().v1_frames, 1u);
}

TEST(MavlinkParser, DropsACorruptedByteAndAWrongCrcExtraAndCountsThem) {
  FrameParser parser;
  // A payload byte flipped: the CRC no longer matches.
  auto corrupted = kHeartbeat;
  corrupted[15] ^= 0x01;
  EXPECT_TRUE(parser.push(corrupted).empty());
  EXPECT_EQ(parser.counters().bad_crc, 1u);
  // A sender whose HEARTBEAT has another layout (CRC_EXTRA 51 instead of 50): its CRC fails here too.
  auto other_layout = kHeartbeat;
  const std::uint16_t crc = crc_accumulate(51, crc16(std::span(other_layout).subspan(1, 18)));
  other_layout[19] = static_cast<std::uint8_t>(crc & 0xFF);
  other_layout[20] = static_cast<std::uint8_t>(crc >> 8);
  EXPECT_TRUE(parser.push(other_layout).empty());
  EXPECT_EQ(parser.counters().bad_crc, 2u);
  EXPECT_EQ(parser.counters().frames, 0u);
}

std::vector<std::uint8_t> heartbeat_with_sequence(std::uint8_t sequence) {
  auto frame = kHeartbeat;
  frame[4] = sequence;
  const std::uint16_t crc = crc_accumulate(50, crc16(std::span(frame).subspan(1, 18)));
  frame[19] = static_cast<std::uint8_t>(crc & 0xFF), frame[20] = static_cast<std::uint8_t>(crc >> 8);
  return frame;
}

TEST(MavlinkParser, FindsFramesAmongGarbageSplitAnywhereAndCountsWhatWasDropped) {
  // Arrange: garbage, a heartbeat (sequence 0), a frame of an unknown message (9999, sequence 1, a byte of
  // payload), garbage with a false magic, a heartbeat (sequence 2).
  std::vector<std::uint8_t> stream = bytes({0x00, 0x55, 0xfd});
  stream.insert(stream.end(), kHeartbeat.begin(), kHeartbeat.end());
  const auto unknown = bytes({0xfd, 0x01, 0x00, 0x00, 0x01, 0x01, 0x01, 0x0f, 0x27, 0x00, 0x00, 0x12, 0x34});
  stream.insert(stream.end(), unknown.begin(), unknown.end());
  stream.insert(stream.end(), {0xfd, 0x07});
  const auto second = heartbeat_with_sequence(2);
  stream.insert(stream.end(), second.begin(), second.end());
  // Act: the stream fed one byte at a time.
  FrameParser parser;
  std::vector<Frame> frames;
  for (const std::uint8_t b : stream) {
    for (auto& f : parser.push(std::span(&b, 1))) frames.push_back(std::move(f));
  }
  // Assert: the unknown frame skipped whole, its sequence number counted (none lost).
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].sequence, 0);
  EXPECT_EQ(frames[1].sequence, 2);
  EXPECT_EQ(parser.counters().unknown_message, 1u);
  EXPECT_EQ(parser.counters().lost, 0u);
  EXPECT_EQ(parser.counters().dropped_bytes, stream.size() - 2 * kHeartbeat.size() - unknown.size());
}

TEST(MavlinkParser, AFalseMagicNamingAnUnknownMessageDoesNotSwallowTheNextFrame) {
  // Arrange: a false magic whose "header" names message 9999 with 5 bytes of payload: its claimed 17 bytes
  // run into the heartbeat that follows at once.
  std::vector<std::uint8_t> stream = bytes({0xfd, 0x05, 0x00, 0x00, 0x00, 0x01, 0x01, 0x0f, 0x27, 0x00});
  stream.insert(stream.end(), kHeartbeat.begin(), kHeartbeat.end());
  // Act
  FrameParser parser;
  const auto frames = parser.push(stream);
  // Assert: no byte of the heartbeat is taken for the false frame's.
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].message_id, 0u);
  EXPECT_EQ(parser.counters().unknown_message, 0u);
  EXPECT_EQ(parser.counters().dropped_bytes, 10u);
}

TEST(MavlinkParser, CountsTheFramesMissedInEachSendersSequence) {
  FrameParser parser;
  for (const int seq : {250, 251, 255, 2}) {  // 3 missed before 255, 2 across the wrap (0, 1)
    Frame f;
    f.sequence = static_cast<std::uint8_t>(seq), f.system_id = 1, f.component_id = 1, f.payload = heartbeat_payload();
    parser.push(*encode(f));
  }
  EXPECT_EQ(parser.counters().frames, 4u);
  EXPECT_EQ(parser.counters().lost, 5u);
}

TEST(MavlinkParser, SurvivesRandomBytes) {
  // Random strings, some starting with a magic byte: nothing returned is malformed, nothing crashes.
  std::mt19937 rng(18);
  std::uniform_int_distribution<int> byte(0, 255), length(0, 300);
  FrameParser parser;
  for (int i = 0; i < 20000; ++i) {
    std::vector<std::uint8_t> s(static_cast<std::size_t>(length(rng)));
    for (auto& b : s) b = static_cast<std::uint8_t>(byte(rng));
    if (!s.empty() && i % 2 == 0) s[0] = kMagicV2;
    for (const auto& f : parser.push(s)) {
      const MessageInfo* info = find_message(f.message_id);
      ASSERT_NE(info, nullptr);
      EXPECT_EQ(f.payload.size(), info->max_length);
    }
  }
  EXPECT_GT(parser.counters().dropped_bytes, 0u);
}

SigningKey test_key() {
  SigningKey key{};
  for (std::size_t i = 0; i < key.size(); ++i) key[i] = static_cast<std::uint8_t>(i);
  return key;
}

Frame heartbeat(std::uint8_t sequence) {
  Frame f;
  f.sequence = sequence, f.system_id = 1, f.component_id = 1, f.payload = heartbeat_payload();
  return f;
}

TEST(MavlinkSigning, SignsAHeartbeatAsTheSpecSays) {
  // The heartbeat with the signed flag (so a new CRC, 0x7484), link 1, timestamp 0x0102030405, key
  // 00 01 .. 1f: SHA-256(key + the 28 bytes before the signature), first 6 bytes, by Python's hashlib.
  auto frame = *encode(heartbeat(0));
  ASSERT_TRUE(sign(frame, test_key(), 1, 0x0102030405));
  EXPECT_EQ(frame, bytes({0xfd, 0x09, 0x01, 0x00, 0x00, 0x01, 0x01, 0x00, 0x00, 0x00, 0x00, 0x00,
                          0x00, 0x00, 0x02, 0x0c, 0x81, 0x04, 0x03, 0x84, 0x74, 0x01, 0x05, 0x04,
                          0x03, 0x02, 0x01, 0x00, 0xf4, 0xb6, 0x09, 0xc5, 0xe4, 0x89}));
}

TEST(MavlinkSigning, AcceptedWithTheKeyRefusedWithoutItWithAnotherOrReplayed) {
  // Arrange
  auto signed_frame = *encode(heartbeat(0));
  ASSERT_TRUE(sign(signed_frame, test_key(), 1, 1000));
  SigningKey other = test_key();
  other[0] ^= 0xFF;
  auto other_key = *encode(heartbeat(1));
  ASSERT_TRUE(sign(other_key, other, 1, 2000));
  const auto unsigned_frame = *encode(heartbeat(2));
  // Act
  FrameParser with_key(test_key());
  const auto accepted = with_key.push(signed_frame);
  with_key.push(other_key);
  with_key.push(unsigned_frame);
  with_key.push(signed_frame);  // the same timestamp again: a replay
  FrameParser without_key;
  const auto read_anyway = without_key.push(signed_frame);
  // Assert
  ASSERT_EQ(accepted.size(), 1u);
  ASSERT_TRUE(accepted[0].signature);
  EXPECT_EQ(accepted[0].signature->timestamp, 1000u);
  EXPECT_EQ(with_key.counters().frames, 1u);
  EXPECT_EQ(with_key.counters().bad_signature, 1u);
  EXPECT_EQ(with_key.counters().unsigned_refused, 1u);
  EXPECT_EQ(with_key.counters().replayed, 1u);
  EXPECT_EQ(with_key.counters().dropped_bytes, 0u);  // refused frames are skipped whole, not rescanned
  EXPECT_EQ(read_anyway.size(), 1u);
}

}  // namespace
}  // namespace cf::mavlink
