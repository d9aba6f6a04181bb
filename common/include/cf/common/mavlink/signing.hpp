#pragma once
// MAVLink 2 message signing (mavlink.io, "Message Signing"): a 13-byte block after the CRC (link id,
// 48-bit timestamp in 10 us since 2015-01-01, and the first 6 bytes of SHA-256 over the secret key, the
// frame's header, payload and CRC, the link id and the timestamp). Signing sets the header's signed flag,
// which the CRC covers, so the CRC is computed again.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "cf/common/result.hpp"

namespace cf::mavlink {

using SigningKey = std::array<std::uint8_t, 32>;

// The signature of a signed frame's bytes (everything up to its signature block) for a link and time.
std::array<std::uint8_t, 6> signature_of(std::span<const std::uint8_t> unsigned_part, const SigningKey& key);

// An encoded, unsigned v2 frame (encode()) signed in place.
Status sign(std::vector<std::uint8_t>& frame, const SigningKey& key, std::uint8_t link_id, std::uint64_t timestamp);

}  // namespace cf::mavlink
