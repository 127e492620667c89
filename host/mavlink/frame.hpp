// MAVLink 2 frames (unsigned): 0xFD, len, incompat 0, compat 0, seq, sysid, compid, msgid (3 bytes LE), the
// payload with its trailing zero bytes dropped (at least one byte kept), CRC-16/MCRF4XX (LE) over everything
// after the magic followed by the message's CRC_EXTRA.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace dualeye::mavlink {

inline constexpr std::uint8_t kMagicV2 = 0xFD;

class Encoder {
 public:
  Encoder(std::uint8_t system_id, std::uint8_t component_id) : system_id_(system_id), component_id_(component_id) {}
  template <class Message>
  std::vector<std::uint8_t> encode(const Message& message) {
    return encode_payload(Message::kId, Message::kCrcExtra, message.payload());
  }
  // The sequence number the next frame carries: 0 first, one more per frame, 255 wraps to 0.
  std::uint8_t next_sequence() const { return sequence_; }

 private:
  std::vector<std::uint8_t> encode_payload(std::uint32_t message_id, std::uint8_t crc_extra,
                                           std::vector<std::uint8_t> payload);
  std::uint8_t system_id_, component_id_;
  std::uint8_t sequence_ = 0;
};

struct Frame {
  std::uint32_t msgid = 0;
  std::uint8_t sequence = 0, system_id = 0, component_id = 0;
  std::vector<std::uint8_t> payload;  // as on the wire (possibly truncated): the messages' parse() zero-extends
};

// One whole MAVLink 2 frame. Nothing, with the reason in *why, for a bad magic, incompatibility flags (signed
// frames are not read), a length that does not match the bytes, a message id other than the four in
// messages.hpp, or a bad CRC.
std::optional<Frame> decode(std::span<const std::uint8_t> bytes, std::string* why = nullptr);

}  // namespace dualeye::mavlink
