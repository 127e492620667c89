// CRC-16/MCRF4XX (poly 0x1021 reflected, init 0xFFFF, no final xor): the checksum MAVLink calls X.25.
#pragma once

#include <cstdint>
#include <span>

namespace dualeye::mavlink {

std::uint16_t crc_accumulate(std::uint8_t byte, std::uint16_t crc);
std::uint16_t crc_mcrf4xx(std::span<const std::uint8_t> bytes, std::uint16_t crc = 0xFFFF);

}  // namespace dualeye::mavlink
