#include "host/mavlink/frame.hpp"

#include <algorithm>
#include <cstdio>

#include "host/mavlink/crc.hpp"
#include "host/mavlink/messages.hpp"

namespace dualeye::mavlink {
namespace {

constexpr std::size_t kHeaderBytes = 10;  // magic to msgid
constexpr std::size_t kCrcBytes = 2;

std::uint16_t frame_crc(std::span<const std::uint8_t> header_and_payload, std::uint8_t crc_extra) {
  return crc_accumulate(crc_extra, crc_mcrf4xx(header_and_payload.subspan(1)));
}

std::optional<Frame> refuse(std::string* why, std::string reason) {
  if (why) *why = std::move(reason);
  return std::nullopt;
}

std::string hex(unsigned value) {
  char text[8];
  std::snprintf(text, sizeof text, "0x%02X", value);
  return text;
}

}  // namespace

std::vector<std::uint8_t> Encoder::encode_payload(std::uint32_t message_id, std::uint8_t crc_extra,
                                                  std::vector<std::uint8_t> payload) {
  // MAVLink 2 payload truncation: trailing zeros go, the first byte stays even when zero.
  while (payload.size() > 1 && payload.back() == 0) payload.pop_back();
  const std::size_t length = payload.size();
  std::vector<std::uint8_t> frame(kHeaderBytes + length + kCrcBytes);
  frame[0] = kMagicV2;
  frame[1] = static_cast<std::uint8_t>(length);
  // frame[2], frame[3]: incompatibility and compatibility flags, none
  frame[4] = sequence_++;
  frame[5] = system_id_;
  frame[6] = component_id_;
  for (int i = 0; i < 3; ++i) frame[7 + i] = static_cast<std::uint8_t>(message_id >> (8 * i));
  std::copy(payload.begin(), payload.end(), frame.begin() + kHeaderBytes);
  const std::uint16_t crc = frame_crc(std::span(frame).first(kHeaderBytes + length), crc_extra);
  frame[kHeaderBytes + length] = static_cast<std::uint8_t>(crc);
  frame[kHeaderBytes + length + 1] = static_cast<std::uint8_t>(crc >> 8);
  return frame;
}

std::optional<Frame> decode(std::span<const std::uint8_t> bytes, std::string* why) {
  if (bytes.empty() || bytes[0] != kMagicV2)
    return refuse(why, bytes.empty() ? "empty frame" : "bad magic " + hex(bytes[0]) + " (MAVLink 2 is 0xFD)");
  if (bytes.size() < kHeaderBytes + kCrcBytes)
    return refuse(why, std::to_string(bytes.size()) + " bytes, shorter than a header and CRC");
  const std::size_t length = bytes[1];
  if (bytes.size() != kHeaderBytes + length + kCrcBytes)
    return refuse(why, "length byte says " + std::to_string(length) + " payload bytes, the frame has " +
                           std::to_string(bytes.size() - kHeaderBytes - kCrcBytes));
  if (bytes[2] != 0) return refuse(why, "incompatibility flags " + hex(bytes[2]) + " (signed frames are not read)");
  Frame frame;
  frame.sequence = bytes[4];
  frame.system_id = bytes[5];
  frame.component_id = bytes[6];
  frame.msgid = bytes[7] | (bytes[8] << 8) | (static_cast<std::uint32_t>(bytes[9]) << 16);
  const std::optional<std::uint8_t> extra = crc_extra(frame.msgid);
  if (!extra) return refuse(why, "unknown message id " + std::to_string(frame.msgid));
  const std::uint16_t expected = frame_crc(bytes.first(kHeaderBytes + length), *extra);
  const std::uint16_t received = bytes[kHeaderBytes + length] | (bytes[kHeaderBytes + length + 1] << 8);
  if (expected != received) return refuse(why, "bad CRC " + hex(received) + ", expected " + hex(expected));
  frame.payload.assign(bytes.begin() + kHeaderBytes,
                       bytes.begin() + static_cast<std::ptrdiff_t>(kHeaderBytes + length));
  return frame;
}

}  // namespace dualeye::mavlink
