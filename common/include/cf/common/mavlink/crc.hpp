#pragma once
// MAVLink's checksum: CRC-16/MCRF4XX (the X.25 polynomial 0x1021, reflected, initial 0xFFFF, no final
// XOR). A frame's CRC covers everything after the magic byte, then the message's CRC_EXTRA byte, which
// makes two ends that disagree on a message's layout reject each other's frames.
#include <cstdint>
#include <span>

namespace cf::mavlink {

std::uint16_t crc_accumulate(std::uint8_t byte, std::uint16_t crc);
std::uint16_t crc16(std::span<const std::uint8_t> bytes, std::uint16_t crc = 0xFFFF);

}  // namespace cf::mavlink
