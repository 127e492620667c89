// The MAVLink messages dualeye sends, as in MAVLink's message_definitions/v1.0/common.xml (HEARTBEAT from
// minimal.xml, which common.xml includes). payload() writes the fields in wire order (sorted by type size,
// largest first, stably; extension fields after, in XML order), little-endian, untruncated; parse() reads a
// payload that MAVLink 2 may have truncated of trailing zeros, zero-extending it. kCrcExtra is each message's
// CRC_EXTRA, which tests/test_mavlink.cpp recomputes from the XML field lists.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace dualeye::mavlink {

// Enum values from common.xml / minimal.xml.
inline constexpr std::uint8_t kMavTypeGcs = 6;                   // MAV_TYPE_GCS
inline constexpr std::uint8_t kMavTypeOnboardController = 18;    // MAV_TYPE_ONBOARD_CONTROLLER
inline constexpr std::uint8_t kMavAutopilotInvalid = 8;          // MAV_AUTOPILOT_INVALID: not a flight controller
inline constexpr std::uint8_t kMavStateActive = 4;               // MAV_STATE_ACTIVE

struct Heartbeat {  // HEARTBEAT (0)
  static constexpr std::uint32_t kId = 0;
  static constexpr std::uint8_t kCrcExtra = 50;
  std::uint8_t type = 0, autopilot = 0, base_mode = 0;
  std::uint32_t custom_mode = 0;
  std::uint8_t system_status = 0;
  std::uint8_t mavlink_version = 3;
  std::vector<std::uint8_t> payload() const;
  static Heartbeat parse(std::span<const std::uint8_t> payload);
  // The fields in wire order, handed to `io` one by one: a writer with a const message, a reader with another.
  template <class Self, class Io>
  static void fields(Self& message, Io& io);
};

struct VisionPositionEstimate {  // VISION_POSITION_ESTIMATE (102)
  static constexpr std::uint32_t kId = 102;
  static constexpr std::uint8_t kCrcExtra = 158;
  std::uint64_t usec = 0;                   // us
  float x = 0, y = 0, z = 0;                // m, local frame
  float roll = 0, pitch = 0, yaw = 0;       // rad
  std::array<float, 21> covariance{};       // extension: upper-right triangle of the 6x6 (x y z roll pitch yaw)
  std::uint8_t reset_counter = 0;           // extension
  std::vector<std::uint8_t> payload() const;
  static VisionPositionEstimate parse(std::span<const std::uint8_t> payload);
  // The fields in wire order, handed to `io` one by one: a writer with a const message, a reader with another.
  template <class Self, class Io>
  static void fields(Self& message, Io& io);
};

struct VisionSpeedEstimate {  // VISION_SPEED_ESTIMATE (103)
  static constexpr std::uint32_t kId = 103;
  static constexpr std::uint8_t kCrcExtra = 208;
  std::uint64_t usec = 0;              // us
  float x = 0, y = 0, z = 0;           // m/s
  std::array<float, 9> covariance{};   // extension: the 3x3, row-major
  std::uint8_t reset_counter = 0;      // extension
  std::vector<std::uint8_t> payload() const;
  static VisionSpeedEstimate parse(std::span<const std::uint8_t> payload);
  // The fields in wire order, handed to `io` one by one: a writer with a const message, a reader with another.
  template <class Self, class Io>
  static void fields(Self& message, Io& io);
};

struct ManualControl {  // MANUAL_CONTROL (69), base fields only
  static constexpr std::uint32_t kId = 69;
  static constexpr std::uint8_t kCrcExtra = 243;
  std::uint8_t target = 0;             // the system to be controlled
  std::int16_t x = 0, y = 0, z = 0, r = 0;
  std::uint16_t buttons = 0;
  std::vector<std::uint8_t> payload() const;
  static ManualControl parse(std::span<const std::uint8_t> payload);
  // The fields in wire order, handed to `io` one by one: a writer with a const message, a reader with another.
  template <class Self, class Io>
  static void fields(Self& message, Io& io);
};

// CRC_EXTRA of the messages above by id; nothing for any other id.
std::optional<std::uint8_t> crc_extra(std::uint32_t message_id);

}  // namespace dualeye::mavlink
