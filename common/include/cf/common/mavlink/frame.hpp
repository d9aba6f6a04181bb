#pragma once
// MAVLink frames (protocol v2, and v1 read): encoding with v2's payload truncation, and a stream parser
// that never throws. Bytes that do not start a frame, a payload longer than its message allows and
// frames whose CRC fails are dropped and counted; the parser then looks for the next magic byte one byte
// on, so a frame that follows garbage is still found. A frame of a message not in the table is skipped
// by its length (and counted) when another frame starts right after it. Each sender's sequence numbers,
// skipped frames' included, are followed and the frames missed between two received ones counted.
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <vector>

#include "cf/common/mavlink/signing.hpp"
#include "cf/common/result.hpp"

namespace cf::mavlink {

inline constexpr std::uint8_t kMagicV1 = 0xFE;
inline constexpr std::uint8_t kMagicV2 = 0xFD;
inline constexpr std::uint8_t kIncompatSigned = 0x01;  // the only incompatibility flag v2 defines
inline constexpr std::size_t kSignatureLength = 13;    // link id, 48-bit timestamp, 48-bit signature

struct Signature {
  std::uint8_t link_id = 0;
  std::uint64_t timestamp = 0;  // 10 us units since 2015-01-01, 48 bits
  std::array<std::uint8_t, 6> value{};
};

struct Frame {
  int version = 2;
  std::uint8_t incompat_flags = 0;
  std::uint8_t compat_flags = 0;
  std::uint8_t sequence = 0;
  std::uint8_t system_id = 0;
  std::uint8_t component_id = 0;
  std::uint32_t message_id = 0;
  // Encoding: the message's fields in wire order (its length up to the message's max). Decoded: as sent,
  // zero-padded to the message's max length (what a truncating sender left out is zero).
  std::vector<std::uint8_t> payload;
  std::optional<Signature> signature;  // decoded: present when the frame was signed
};

// Where a MAVLink end's frames go: the link (encoded, sequenced, signed), or a test's list.
using FrameSink = std::function<void(const Frame&)>;

// The bytes of a v2 frame: header, payload with trailing zero bytes cut (one byte always kept), CRC.
// Unsigned (signing.hpp signs). Refused: a message not in the table, a payload longer than its max.
Result<std::vector<std::uint8_t>> encode(const Frame& frame);

struct ParserCounters {
  std::uint64_t frames = 0;            // good frames returned
  std::uint64_t v1_frames = 0;         // of which MAVLink 1
  std::uint64_t dropped_bytes = 0;     // bytes that started no good frame
  std::uint64_t bad_crc = 0;           // a known message whose CRC failed (corruption or another layout)
  std::uint64_t unknown_message = 0;   // a frame of a message not in the table, skipped whole
  std::uint64_t bad_length = 0;        // a payload longer than its message's max, or unknown v2 flags
  std::uint64_t lost = 0;              // frames missed, from the gaps in each sender's sequence
  std::uint64_t unsigned_refused = 0;  // with a signing key: a frame without a signature
  std::uint64_t bad_signature = 0;     // with a signing key: signed with another key, or altered
  std::uint64_t replayed = 0;          // with a signing key: a timestamp not after the sender's last
};

class FrameParser {
 public:
  // With a key, only frames signed with it are returned (unsigned ones, other keys' and replays are
  // counted and dropped); without one, a signed frame is read like any other.
  explicit FrameParser(std::optional<SigningKey> key = std::nullopt) : key_(key) {}
  // The good frames completed by these bytes, in order; an incomplete one waits for more bytes.
  std::vector<Frame> push(std::span<const std::uint8_t> bytes);
  [[nodiscard]] const ParserCounters& counters() const { return counters_; }

 private:
  // One attempt at the front of `b`: a frame (of `consumed` bytes), nothing yet (wait), or a byte to drop.
  // Refuse: a whole frame (`consumed`) not accepted; Skip: a whole frame of a message not in the table,
  // only its header read into `out`.
  enum class Step { Frame, NeedMore, Drop, Refuse, Skip };
  Step try_frame(std::span<const std::uint8_t> b, Frame& out, std::size_t& consumed);
  Step skip_unknown(std::span<const std::uint8_t> b, bool v2, Frame& out, std::size_t& consumed);
  // With a key: whether the frame `b` (of `total` bytes, its signature block at `at`) is signed with it.
  bool authentic(std::span<const std::uint8_t> b, const Frame& f, std::size_t at);
  void count_sequence(const Frame& f);

  std::optional<SigningKey> key_;
  std::vector<std::uint8_t> buffer_;
  ParserCounters counters_;
  std::map<std::pair<std::uint8_t, std::uint8_t>, std::uint8_t> last_sequence_;  // per (system, component)
  std::map<std::array<std::uint8_t, 3>, std::uint64_t> last_timestamp_;          // per (system, component, link)
};

}  // namespace cf::mavlink
