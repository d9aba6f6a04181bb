// 10^6 random byte strings through the MAVLink parser, built with AddressSanitizer and
// UndefinedBehaviorSanitizer (common/CMakeLists.txt): no read out of bounds, no overflow, no crash;
// half of them start with a magic byte and a plausible header, so the parser gets past its first checks.
#include <gtest/gtest.h>

#include <random>

#include "cf/common/mavlink/frame.hpp"
#include "cf/common/mavlink/message_table.hpp"

namespace cf::mavlink {
namespace {

void feed_random(FrameParser& parser, unsigned seed, int strings) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> byte(0, 255), length(0, 64), known(0, static_cast<int>(messages().size()) - 1);
  std::vector<std::uint8_t> s;
  for (int i = 0; i < strings; ++i) {
    s.resize(static_cast<std::size_t>(length(rng)));
    for (auto& b : s) b = static_cast<std::uint8_t>(byte(rng));
    if (s.size() >= 10 && i % 2 == 0) {  // a v2 header of a known message, any length and flags
      const auto id = messages()[static_cast<std::size_t>(known(rng))].id;
      s[0] = kMagicV2, s[7] = id & 0xFF, s[8] = (id >> 8) & 0xFF, s[9] = (id >> 16) & 0xFF;
    }
    for (const auto& f : parser.push(s)) ASSERT_EQ(f.payload.size(), find_message(f.message_id)->max_length);
  }
}

TEST(MavlinkFuzz, AMillionRandomStringsUnderSanitizers) {
  FrameParser plain, keyed(SigningKey{});
  feed_random(plain, 1, 500000);
  feed_random(keyed, 2, 500000);
  EXPECT_GT(plain.counters().dropped_bytes, 1000000u);
  EXPECT_GT(plain.counters().bad_crc + plain.counters().bad_length, 1000u);
  EXPECT_GT(keyed.counters().dropped_bytes, 1000000u);
}

}  // namespace
}  // namespace cf::mavlink
