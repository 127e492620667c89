#include "host/mavlink/messages.hpp"

#include "host/mavlink/wire.hpp"

namespace dualeye::mavlink {

std::vector<std::uint8_t> Heartbeat::payload() const {
  PayloadWriter w;
  w.put(custom_mode);
  w.put(type);
  w.put(autopilot);
  w.put(base_mode);
  w.put(system_status);
  w.put(mavlink_version);
  return w.take();
}

Heartbeat Heartbeat::parse(std::span<const std::uint8_t> payload) {
  PayloadReader r(payload);
  Heartbeat m;
  m.custom_mode = r.get<std::uint32_t>();
  m.type = r.get<std::uint8_t>();
  m.autopilot = r.get<std::uint8_t>();
  m.base_mode = r.get<std::uint8_t>();
  m.system_status = r.get<std::uint8_t>();
  m.mavlink_version = r.get<std::uint8_t>();
  return m;
}

std::vector<std::uint8_t> VisionPositionEstimate::payload() const {
  PayloadWriter w;
  w.put(usec);
  for (const float f : {x, y, z, roll, pitch, yaw}) w.put(f);
  w.put_array(covariance);
  w.put(reset_counter);
  return w.take();
}

VisionPositionEstimate VisionPositionEstimate::parse(std::span<const std::uint8_t> payload) {
  PayloadReader r(payload);
  VisionPositionEstimate m;
  m.usec = r.get<std::uint64_t>();
  for (float* f : {&m.x, &m.y, &m.z, &m.roll, &m.pitch, &m.yaw}) *f = r.get<float>();
  r.get_array(m.covariance);
  m.reset_counter = r.get<std::uint8_t>();
  return m;
}

std::vector<std::uint8_t> VisionSpeedEstimate::payload() const {
  PayloadWriter w;
  w.put(usec);
  for (const float f : {x, y, z}) w.put(f);
  w.put_array(covariance);
  w.put(reset_counter);
  return w.take();
}

VisionSpeedEstimate VisionSpeedEstimate::parse(std::span<const std::uint8_t> payload) {
  PayloadReader r(payload);
  VisionSpeedEstimate m;
  m.usec = r.get<std::uint64_t>();
  for (float* f : {&m.x, &m.y, &m.z}) *f = r.get<float>();
  r.get_array(m.covariance);
  m.reset_counter = r.get<std::uint8_t>();
  return m;
}

std::vector<std::uint8_t> ManualControl::payload() const {
  PayloadWriter w;
  for (const std::int16_t axis : {x, y, z, r}) w.put(axis);
  w.put(buttons);
  w.put(target);
  return w.take();
}

ManualControl ManualControl::parse(std::span<const std::uint8_t> payload) {
  PayloadReader rd(payload);
  ManualControl m;
  for (std::int16_t* axis : {&m.x, &m.y, &m.z, &m.r}) *axis = rd.get<std::int16_t>();
  m.buttons = rd.get<std::uint16_t>();
  m.target = rd.get<std::uint8_t>();
  return m;
}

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
