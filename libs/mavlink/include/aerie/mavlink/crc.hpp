#pragma once
/// MAVLink's checksum: CRC-16/MCRF4XX (the X.25 CRC, polynomial 0x1021
/// reflected, initial value 0xFFFF, no final XOR), as the MAVLink
/// serialization specification defines it (mavlink.io/en/guide/serialization.html,
/// "Checksum"). Every frame's checksum covers the bytes after the start
/// marker and ends with the message's CRC_EXTRA.

#include <cstdint>
#include <span>
#include <string_view>

namespace aerie::mavlink {

inline constexpr uint16_t kCrcInit = 0xFFFF;

/// One byte into the running checksum.
constexpr uint16_t crc_accumulate(uint8_t byte, uint16_t crc) {
  uint8_t t = static_cast<uint8_t>(byte ^ static_cast<uint8_t>(crc & 0xFF));
  t = static_cast<uint8_t>(t ^ static_cast<uint8_t>(t << 4));
  return static_cast<uint16_t>((crc >> 8) ^ (static_cast<uint16_t>(t) << 8) ^
                               (static_cast<uint16_t>(t) << 3) ^ (t >> 4));
}

constexpr uint16_t crc_accumulate(std::span<const uint8_t> bytes, uint16_t crc) {
  for (uint8_t b : bytes) crc = crc_accumulate(b, crc);
  return crc;
}

constexpr uint16_t crc_accumulate(std::string_view text, uint16_t crc) {
  for (char c : text) crc = crc_accumulate(static_cast<uint8_t>(c), crc);
  return crc;
}

}  // namespace aerie::mavlink
