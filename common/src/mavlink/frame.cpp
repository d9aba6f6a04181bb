#include "cf/common/mavlink/frame.hpp"

#include <algorithm>
#include <string>

#include "cf/common/mavlink/crc.hpp"
#include "cf/common/mavlink/message_table.hpp"

namespace cf::mavlink {
namespace {

constexpr std::size_t kHeaderV2 = 10;  // magic, len, incompat, compat, seq, sysid, compid, msgid x3
constexpr std::size_t kHeaderV1 = 6;   // magic, len, seq, sysid, compid, msgid
constexpr std::size_t kCrcLength = 2;

std::uint16_t frame_crc(std::span<const std::uint8_t> after_magic, std::uint8_t crc_extra) {
  return crc_accumulate(crc_extra, crc16(after_magic));
}

}  // namespace

Result<std::vector<std::uint8_t>> encode(const Frame& frame) {
  const MessageInfo* info = find_message(frame.message_id);
  if (info == nullptr)
    return make_error("MAVLink message " + std::to_string(frame.message_id) + " is not in the table");
  if (frame.payload.size() > info->max_length) {
    return make_error(std::string(info->name) + ": payload of " + std::to_string(frame.payload.size()) +
                      " bytes, at most " + std::to_string(info->max_length));
  }
  std::size_t length = frame.payload.size();
  while (length > 1 && frame.payload[length - 1] == 0) --length;  // v2 truncation; one byte always stays
  std::vector<std::uint8_t> out;
  out.reserve(kHeaderV2 + std::max<std::size_t>(length, 1) + kCrcLength);
  out.push_back(kMagicV2);
  out.push_back(static_cast<std::uint8_t>(std::max<std::size_t>(length, 1)));
  out.push_back(0);  // incompat flags: unsigned
  out.push_back(frame.compat_flags);
  out.push_back(frame.sequence);
  out.push_back(frame.system_id);
  out.push_back(frame.component_id);
  out.push_back(static_cast<std::uint8_t>(frame.message_id & 0xFF));
  out.push_back(static_cast<std::uint8_t>((frame.message_id >> 8) & 0xFF));
  out.push_back(static_cast<std::uint8_t>((frame.message_id >> 16) & 0xFF));
  if (frame.payload.empty()) {
    out.push_back(0);
  } else {
    out.insert(out.end(), frame.payload.begin(), frame.payload.begin() + static_cast<std::ptrdiff_t>(length));
  }
  const std::uint16_t crc = frame_crc(std::span(out).subspan(1), info->crc_extra);
  out.push_back(static_cast<std::uint8_t>(crc & 0xFF));
  out.push_back(static_cast<std::uint8_t>(crc >> 8));
  return out;
}

FrameParser::Step FrameParser::try_frame(std::span<const std::uint8_t> b, Frame& out, std::size_t& consumed) {
  const bool v2 = b[0] == kMagicV2;
  if (!v2 && b[0] != kMagicV1) return Step::Drop;
  const std::size_t header = v2 ? kHeaderV2 : kHeaderV1;
  if (b.size() < header) return Step::NeedMore;
  const std::size_t length = b[1];
  const std::uint8_t incompat = v2 ? b[2] : 0;
  if ((incompat & ~kIncompatSigned) != 0) {  // a flag this version does not know: not a frame we can read
    ++counters_.bad_length;
    return Step::Drop;
  }
  const std::uint32_t id = v2 ? static_cast<std::uint32_t>(b[7] | (b[8] << 8) | (b[9] << 16)) : b[5];
  const MessageInfo* info = find_message(id);
  if (info == nullptr) return skip_unknown(b, v2, out, consumed);
  if (length > info->max_length || (!v2 && length < info->min_length)) {
    ++counters_.bad_length;
    return Step::Drop;
  }
  const std::size_t signature = (incompat & kIncompatSigned) != 0 ? kSignatureLength : 0;
  const std::size_t total = header + length + kCrcLength + signature;
  if (b.size() < total) return Step::NeedMore;
  const std::uint16_t crc = frame_crc(b.subspan(1, header - 1 + length), info->crc_extra);
  const auto sent = static_cast<std::uint16_t>(b[header + length] | (b[header + length + 1] << 8));
  if (crc != sent) {
    ++counters_.bad_crc;
    return Step::Drop;
  }
  out = Frame{};
  out.version = v2 ? 2 : 1;
  out.incompat_flags = incompat;
  out.compat_flags = v2 ? b[3] : 0;
  out.sequence = v2 ? b[4] : b[2];
  out.system_id = v2 ? b[5] : b[3];
  out.component_id = v2 ? b[6] : b[4];
  out.message_id = id;
  out.payload.assign(b.begin() + static_cast<std::ptrdiff_t>(header),
                     b.begin() + static_cast<std::ptrdiff_t>(header + length));
  out.payload.resize(info->max_length, 0);
  if (signature > 0) {
    const std::size_t at = header + length + kCrcLength;
    Signature s;
    s.link_id = b[at];
    for (std::size_t i = 0; i < 6; ++i) s.timestamp |= static_cast<std::uint64_t>(b[at + 1 + i]) << (8 * i);
    std::copy_n(b.begin() + static_cast<std::ptrdiff_t>(at + 7), 6, s.value.begin());
    out.signature = s;
  }
  consumed = total;
  if (key_ && !authentic(b, out, header + length + kCrcLength)) return Step::Refuse;
  return Step::Frame;
}

FrameParser::Step FrameParser::skip_unknown(std::span<const std::uint8_t> b, bool v2, Frame& out,
                                            std::size_t& consumed) {
  // Its CRC cannot be checked without the message's CRC_EXTRA: it is taken for a frame when the next one
  // starts right after it (its sender's sequence then stays counted), for garbage otherwise.
  const std::size_t header = v2 ? kHeaderV2 : kHeaderV1;
  const std::uint8_t incompat = v2 ? b[2] : 0;
  const std::size_t signature = (incompat & kIncompatSigned) != 0 ? kSignatureLength : 0;
  const std::size_t total = header + b[1] + kCrcLength + signature;
  if (b.size() <= total) return Step::NeedMore;
  if (b[total] != kMagicV2 && b[total] != kMagicV1) return Step::Drop;
  ++counters_.unknown_message;
  out = Frame{};
  out.version = v2 ? 2 : 1;
  out.sequence = v2 ? b[4] : b[2];
  out.system_id = v2 ? b[5] : b[3];
  out.component_id = v2 ? b[6] : b[4];
  out.message_id = v2 ? static_cast<std::uint32_t>(b[7] | (b[8] << 8) | (b[9] << 16)) : b[5];
  consumed = total;
  return Step::Skip;
}

bool FrameParser::authentic(std::span<const std::uint8_t> b, const Frame& f, std::size_t at) {
  if (!f.signature) {
    ++counters_.unsigned_refused;
    return false;
  }
  if (signature_of(b.subspan(0, at + 7), *key_) != f.signature->value) {
    ++counters_.bad_signature;
    return false;
  }
  const std::array<std::uint8_t, 3> sender{f.system_id, f.component_id, f.signature->link_id};
  const auto [it, first] = last_timestamp_.try_emplace(sender, f.signature->timestamp);
  if (!first) {
    if (f.signature->timestamp <= it->second) {
      ++counters_.replayed;
      return false;
    }
    it->second = f.signature->timestamp;
  }
  return true;
}

void FrameParser::count_sequence(const Frame& f) {
  const auto key = std::make_pair(f.system_id, f.component_id);
  const auto it = last_sequence_.find(key);
  if (it != last_sequence_.end()) {
    counters_.lost += static_cast<std::uint8_t>(f.sequence - it->second - 1);  // mod 256
    it->second = f.sequence;
  } else {
    last_sequence_.emplace(key, f.sequence);
  }
}

std::vector<Frame> FrameParser::push(std::span<const std::uint8_t> bytes) {
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
  std::vector<Frame> out;
  std::size_t start = 0;  // bytes of buffer_ used up: erased once, at the end
  while (start < buffer_.size()) {
    Frame f;
    std::size_t consumed = 0;
    const Step step = try_frame(std::span(buffer_).subspan(start), f, consumed);
    if (step == Step::NeedMore) break;
    if (step == Step::Drop) {
      ++counters_.dropped_bytes;
      ++start;
      continue;
    }
    if (step == Step::Refuse) {
      start += consumed;
      continue;
    }
    if (step == Step::Skip) {
      count_sequence(f);
      start += consumed;
      continue;
    }
    ++counters_.frames;
    if (f.version == 1) ++counters_.v1_frames;
    count_sequence(f);
    out.push_back(std::move(f));
    start += consumed;
  }
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start));
  return out;
}

}  // namespace cf::mavlink
