#include "host/mavlink/messages.hpp"

#include "host/mavlink/wire.hpp"

namespace dualeye::mavlink {
namespace {

template <class Message>
std::vector<std::uint8_t> write(const Message& message) {
  PayloadWriter writer;
  Message::fields(message, writer);
  return writer.take();
}

template <class Message>
Message read(std::span<const std::uint8_t> payload) {
  PayloadReader reader(payload);
  Message message;
  Message::fields(message, reader);
  return message;
}

}  // namespace

template <class Self, class Io>
void Heartbeat::fields(Self& m, Io& io) {
  io(m.custom_mode);
  io(m.type);
  io(m.autopilot);
  io(m.base_mode);
  io(m.system_status);
  io(m.mavlink_version);
}

template <class Self, class Io>
void VisionPositionEstimate::fields(Self& m, Io& io) {
  io(m.usec);
  io(m.x), io(m.y), io(m.z);
  io(m.roll), io(m.pitch), io(m.yaw);
  io(m.covariance);  // extensions
  io(m.reset_counter);
}

template <class Self, class Io>
void VisionSpeedEstimate::fields(Self& m, Io& io) {
  io(m.usec);
  io(m.x), io(m.y), io(m.z);
  io(m.covariance);  // extensions
  io(m.reset_counter);
}

template <class Self, class Io>
void ManualControl::fields(Self& m, Io& io) {
  io(m.x), io(m.y), io(m.z), io(m.r);
  io(m.buttons);
  io(m.target);
}

std::vector<std::uint8_t> Heartbeat::payload() const { return write(*this); }
Heartbeat Heartbeat::parse(std::span<const std::uint8_t> payload) { return read<Heartbeat>(payload); }
std::vector<std::uint8_t> VisionPositionEstimate::payload() const { return write(*this); }
VisionPositionEstimate VisionPositionEstimate::parse(std::span<const std::uint8_t> payload) {
  return read<VisionPositionEstimate>(payload);
}
std::vector<std::uint8_t> VisionSpeedEstimate::payload() const { return write(*this); }
VisionSpeedEstimate VisionSpeedEstimate::parse(std::span<const std::uint8_t> payload) {
  return read<VisionSpeedEstimate>(payload);
}
std::vector<std::uint8_t> ManualControl::payload() const { return write(*this); }
ManualControl ManualControl::parse(std::span<const std::uint8_t> payload) { return read<ManualControl>(payload); }

std::optional<std::uint8_t> crc_extra(std::uint32_t message_id) {
  switch (message_id) {
    case Heartbeat::kId: return Heartbeat::kCrcExtra;
    case VisionPositionEstimate::kId: return VisionPositionEstimate::kCrcExtra;
    case VisionSpeedEstimate::kId: return VisionSpeedEstimate::kCrcExtra;
    case ManualControl::kId: return ManualControl::kCrcExtra;
    default: return std::nullopt;
  }
}

}  // namespace dualeye::mavlink
