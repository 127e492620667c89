#include "host/mavlink/crc.hpp"

namespace dualeye::mavlink {

// The byte-wise form of the reflected CCITT polynomial, as the MAVLink specification gives it.
std::uint16_t crc_accumulate(std::uint8_t byte, std::uint16_t crc) {
  std::uint8_t t = byte ^ static_cast<std::uint8_t>(crc & 0xFF);
  t ^= static_cast<std::uint8_t>(t << 4);
  return static_cast<std::uint16_t>((crc >> 8) ^ (t << 8) ^ (t << 3) ^ (t >> 4));
}

std::uint16_t crc_mcrf4xx(std::span<const std::uint8_t> bytes, std::uint16_t crc) {
  for (const std::uint8_t byte : bytes) crc = crc_accumulate(byte, crc);
  return crc;
}

}  // namespace dualeye::mavlink
