#include "cf/common/mavlink/signing.hpp"

#include <openssl/evp.h>

#include <algorithm>
#include <memory>
#include <string>

#include "cf/common/mavlink/crc.hpp"
#include "cf/common/mavlink/frame.hpp"
#include "cf/common/mavlink/message_table.hpp"

namespace cf::mavlink {

std::array<std::uint8_t, 6> signature_of(std::span<const std::uint8_t> unsigned_part, const SigningKey& key) {
  const std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(), &EVP_MD_CTX_free);
  std::array<std::uint8_t, EVP_MAX_MD_SIZE> digest{};
  unsigned int length = 0;
  EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr);
  EVP_DigestUpdate(ctx.get(), key.data(), key.size());
  EVP_DigestUpdate(ctx.get(), unsigned_part.data(), unsigned_part.size());
  EVP_DigestFinal_ex(ctx.get(), digest.data(), &length);
  std::array<std::uint8_t, 6> out{};
  std::copy_n(digest.begin(), out.size(), out.begin());
  return out;
}

Status sign(std::vector<std::uint8_t>& frame, const SigningKey& key, std::uint8_t link_id, std::uint64_t timestamp) {
  constexpr std::size_t kHeader = 10;
  if (frame.size() < kHeader + 2 || frame[0] != kMagicV2 || frame.size() != kHeader + frame[1] + 2u) {
    return make_error("not an unsigned MAVLink 2 frame");
  }
  const std::uint32_t id = static_cast<std::uint32_t>(frame[7] | (frame[8] << 8) | (frame[9] << 16));
  const MessageInfo* info = find_message(id);
  if (info == nullptr) return make_error("MAVLink message " + std::to_string(id) + " is not in the table");
  frame[2] |= kIncompatSigned;
  const std::size_t crc_at = kHeader + frame[1];
  const std::uint16_t crc = crc_accumulate(info->crc_extra, crc16(std::span(frame).subspan(1, crc_at - 1)));
  frame[crc_at] = static_cast<std::uint8_t>(crc & 0xFF);
  frame[crc_at + 1] = static_cast<std::uint8_t>(crc >> 8);
  frame.push_back(link_id);
  for (int i = 0; i < 6; ++i) frame.push_back(static_cast<std::uint8_t>((timestamp >> (8 * i)) & 0xFF));
  const auto value = signature_of(std::span(frame), key);
  frame.insert(frame.end(), value.begin(), value.end());
  return {};
}

}  // namespace cf::mavlink
