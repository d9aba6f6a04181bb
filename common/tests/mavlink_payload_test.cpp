#include <gtest/gtest.h>

#include <cmath>

#include "cf/common/mavlink/crc.hpp"
#include "cf/common/mavlink/frame.hpp"
#include "cf/common/mavlink/message_table.hpp"
#include "cf/common/mavlink/payload.hpp"

namespace cf::mavlink {
namespace {

// The table checks itself: each message's CRC_EXTRA, recomputed from its fields as the spec defines it
// (the name, then each base field's C type and name in wire order, an array's length as a byte), and its
// lengths, summed from the fields, are the values written in the table (the published ones).
TEST(MavlinkTable, EachMessagesFieldsGiveItsCrcExtraAndLengths) {
  for (const auto& m : messages()) {
    std::uint16_t crc = 0xFFFF;
    auto add = [&](std::string_view s) {
      for (const char c : s) crc = crc_accumulate(static_cast<std::uint8_t>(c), crc);
      crc = crc_accumulate(' ', crc);
    };
    add(m.name);
    std::size_t base = 0, all = 0;
    std::size_t last_size = 8;
    for (const auto& f : m.fields) {
      const std::size_t bytes = size_of(f.type) * f.count;
      all += bytes;
      if (f.extension) continue;
      EXPECT_LE(size_of(f.type), last_size) << m.name << "." << f.name << ": base fields go largest type first";
      last_size = size_of(f.type);
      base += bytes;
      add(c_name(f.type));
      add(f.name);
      if (f.count > 1) crc = crc_accumulate(f.count, crc);
    }
    EXPECT_EQ(static_cast<std::uint8_t>((crc & 0xFF) ^ (crc >> 8)), m.crc_extra) << m.name;
    EXPECT_EQ(base, m.min_length) << m.name;
    EXPECT_EQ(all, m.max_length) << m.name;
  }
}

TEST(MavlinkPayload, ACommandLongToArmEncodesToTheBytesOfTheSpec) {
  // COMMAND_LONG, MAV_CMD_COMPONENT_ARM_DISARM (400) with param1 1 (arm), to system 1, component 1, from
  // system 255, component 191, sequence 3: 7 floats, command, targets; confirmation 0 is truncated away
  // (32 bytes sent). Bytes from the spec, computed apart from this code.
  const MessageInfo& m = *find_message("COMMAND_LONG");
  PayloadWriter w(m);
  ASSERT_TRUE(w.set("param1", 1.0));
  ASSERT_TRUE(w.set("command", 400));
  ASSERT_TRUE(w.set("target_system", 1));
  ASSERT_TRUE(w.set("target_component", 1));
  Frame f;
  f.sequence = 3, f.system_id = 255, f.component_id = 191, f.message_id = m.id, f.payload = w.bytes();
  const auto out = encode(f);
  ASSERT_TRUE(out);
  std::vector<std::uint8_t> want = {0xfd, 0x20, 0x00, 0x00, 0x03, 0xff, 0xbf, 0x4c, 0x00, 0x00, 0x00, 0x00, 0x80, 0x3f};
  want.resize(want.size() + 24, 0);  // params 2..7
  for (const int b : {0x90, 0x01, 0x01, 0x01, 0xf3, 0x2b}) want.push_back(static_cast<std::uint8_t>(b));
  EXPECT_EQ(*out, want);
}

TEST(MavlinkPayload, ReadsBackWhatWasWrittenIncludingArraysTextAndExtensions) {
  const MessageInfo& m = *find_message("STATUSTEXT");
  PayloadWriter w(m);
  ASSERT_TRUE(w.set("severity", 4));
  ASSERT_TRUE(w.set_text("text", "Preflight Fail: GPS not ready"));
  ASSERT_TRUE(w.set("id", 513));  // an extension
  FrameParser parser;
  const auto frames = parser.push(*encode(Frame{2, 0, 0, 0, 1, 1, m.id, w.bytes(), std::nullopt}));
  ASSERT_EQ(frames.size(), 1u);
  const PayloadReader r(m, frames[0].payload);
  EXPECT_EQ(*r.get("severity"), 4.0);
  EXPECT_EQ(*r.text("text"), "Preflight Fail: GPS not ready");
  EXPECT_EQ(*r.get("id"), 513.0);
  EXPECT_EQ(*r.get("chunk_seq"), 0.0);
  const MessageInfo& q = *find_message("ATTITUDE_QUATERNION");
  PayloadWriter a(q);
  ASSERT_TRUE(a.set("q1", 0.5));
  ASSERT_TRUE(a.set("repr_offset_q", -0.25, 3));  // the last element of an extension array
  const PayloadReader ra(q, a.bytes());
  EXPECT_EQ(*ra.get("q1"), 0.5);
  EXPECT_EQ(*ra.get("repr_offset_q", 3), -0.25);
  // A NaN float (MAVLink's "not set") passes through.
  PayloadWriter s(*find_message("SET_POSITION_TARGET_LOCAL_NED"));
  ASSERT_TRUE(s.set("yaw", std::nan("")));
  EXPECT_TRUE(std::isnan(*PayloadReader(*find_message("SET_POSITION_TARGET_LOCAL_NED"), s.bytes()).get("yaw")));
}

TEST(MavlinkPayload, RefusesANameItDoesNotHaveAnIndexBeyondAndAValueThatDoesNotFit) {
  const MessageInfo& m = *find_message("HEARTBEAT");
  PayloadWriter w(m);
  EXPECT_EQ(w.set("mode", 1).error().message, "HEARTBEAT has no field 'mode'");
  EXPECT_EQ(w.set("type", 1, 1).error().message, "HEARTBEAT.type: index 1 beyond its 1");
  EXPECT_FALSE(w.set("type", 256));
  EXPECT_FALSE(w.set("custom_mode", -1));
  EXPECT_FALSE(w.set("type", std::nan("")));
  EXPECT_FALSE(PayloadWriter(*find_message("STATUSTEXT")).set_text("text", std::string(51, 'x')));
  EXPECT_EQ(w.bytes(), std::vector<std::uint8_t>(9, 0));  // nothing was written
}

}  // namespace
}  // namespace cf::mavlink
