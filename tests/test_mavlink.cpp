// MAVLink 2 for ArduSub without a socket: the CRC against its published check value, each message's CRC_EXTRA
// and wire layout recomputed from MAVLink's own XML field lists, a frame published by another implementation
// matched byte for byte, round trips, truncation, sequence numbers, refused frames, and the vehicle's pose in
// the dock frame against poses built by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "host/mavlink/crc.hpp"
#include "host/mavlink/dock_pose.hpp"
#include "host/mavlink/frame.hpp"
#include "host/mavlink/heartbeat.hpp"
#include "host/mavlink/messages.hpp"
#include "support/dock_frames.hpp"

namespace dualeye::mavlink {
namespace {

using Bytes = std::vector<std::uint8_t>;

// CRC-16/MCRF4XX bit by bit (reflected polynomial 0x8408), written apart from the byte-wise form under test.
std::uint16_t bitwise_crc(const Bytes& bytes, std::uint16_t crc = 0xFFFF) {
  for (const std::uint8_t byte : bytes) {
    crc ^= byte;
    for (int bit = 0; bit < 8; ++bit) crc = (crc & 1) ? static_cast<std::uint16_t>((crc >> 1) ^ 0x8408) : crc >> 1;
  }
  return crc;
}

Bytes text_bytes(const std::string& text) { return Bytes(text.begin(), text.end()); }

TEST(MavlinkCrc, CheckValueOf123456789) {
  // The catalogue check value of CRC-16/MCRF4XX.
  EXPECT_EQ(crc_mcrf4xx(text_bytes("123456789")), 0x6F91);
  EXPECT_EQ(bitwise_crc(text_bytes("123456789")), 0x6F91);
  const Bytes noise{0x00, 0xFF, 0x5A, 0xA5, 0x13, 0x37, 0xFD};
  EXPECT_EQ(crc_mcrf4xx(noise), bitwise_crc(noise));
  EXPECT_EQ(crc_accumulate(0x31, 0xFFFF), bitwise_crc({0x31}));
}

// ---- The message definitions, as MAVLink's XML gives them ------------------------------------------------------
// Field lists copied from github.com/mavlink/mavlink, message_definitions/v1.0/common.xml (MANUAL_CONTROL,
// VISION_POSITION_ESTIMATE, VISION_SPEED_ESTIMATE) and minimal.xml (HEARTBEAT, included by common.xml), commit
// de1e078a3a7c53c9262a95b7417959a0f8bf4150, in XML order; `extension` marks the fields after <extensions/>.
struct XmlField {
  std::string type;  // as in the XML, arrays as "float[21]"
  std::string name;
  bool extension = false;
};
struct XmlMessage {
  std::string name;
  std::vector<XmlField> fields;
};

const XmlMessage kHeartbeatXml{"HEARTBEAT",
                               {{"uint8_t", "type"},
                                {"uint8_t", "autopilot"},
                                {"uint8_t", "base_mode"},
                                {"uint32_t", "custom_mode"},
                                {"uint8_t", "system_status"},
                                {"uint8_t_mavlink_version", "mavlink_version"}}};
const XmlMessage kManualControlXml{"MANUAL_CONTROL",
                                   {{"uint8_t", "target"},
                                    {"int16_t", "x"},
                                    {"int16_t", "y"},
                                    {"int16_t", "z"},
                                    {"int16_t", "r"},
                                    {"uint16_t", "buttons"},
                                    {"uint16_t", "buttons2", true},
                                    {"uint8_t", "enabled_extensions", true},
                                    {"int16_t", "s", true},
                                    {"int16_t", "t", true},
                                    {"int16_t", "aux1", true},
                                    {"int16_t", "aux2", true},
                                    {"int16_t", "aux3", true},
                                    {"int16_t", "aux4", true},
                                    {"int16_t", "aux5", true},
                                    {"int16_t", "aux6", true}}};
const XmlMessage kVisionPositionXml{"VISION_POSITION_ESTIMATE",
                                    {{"uint64_t", "usec"},
                                     {"float", "x"},
                                     {"float", "y"},
                                     {"float", "z"},
                                     {"float", "roll"},
                                     {"float", "pitch"},
                                     {"float", "yaw"},
                                     {"float[21]", "covariance", true},
                                     {"uint8_t", "reset_counter", true}}};
const XmlMessage kVisionSpeedXml{"VISION_SPEED_ESTIMATE",
                                 {{"uint64_t", "usec"},
                                  {"float", "x"},
                                  {"float", "y"},
                                  {"float", "z"},
                                  {"float[9]", "covariance", true},
                                  {"uint8_t", "reset_counter", true}}};

struct WireField {
  std::string type;  // element type; the magic uint8_t_mavlink_version is a uint8_t on the wire and in the CRC
  std::string name;
  int array_length = 0;  // 0: not an array
  std::size_t element_size = 0;
};

WireField wire_field(const XmlField& f) {
  static const std::map<std::string, std::size_t> kSizes{{"uint8_t", 1}, {"int8_t", 1},   {"char", 1},
                                                         {"uint16_t", 2}, {"int16_t", 2}, {"uint32_t", 4},
                                                         {"int32_t", 4}, {"float", 4},    {"uint64_t", 8},
                                                         {"int64_t", 8}, {"double", 8}};
  WireField w{f.type, f.name};
  if (w.type == "uint8_t_mavlink_version") w.type = "uint8_t";
  if (const std::size_t bracket = w.type.find('['); bracket != std::string::npos) {
    w.array_length = std::stoi(w.type.substr(bracket + 1));
    w.type.resize(bracket);
  }
  w.element_size = kSizes.at(w.type);
  return w;
}

// The spec's wire order: base fields stably sorted by element size, largest first; extensions after, in XML order.
std::vector<WireField> wire_order(const XmlMessage& m, bool with_extensions) {
  std::vector<WireField> base, extensions;
  for (const XmlField& f : m.fields) (f.extension ? extensions : base).push_back(wire_field(f));
  std::stable_sort(base.begin(), base.end(),
                   [](const WireField& a, const WireField& b) { return a.element_size > b.element_size; });
  if (with_extensions) base.insert(base.end(), extensions.begin(), extensions.end());
  return base;
}

// The spec's CRC_EXTRA: the CRC of "NAME " and, per base field in wire order, "type name " (and the array length
// as one byte), folded to 8 bits.
std::uint8_t xml_crc_extra(const XmlMessage& m) {
  Bytes text = text_bytes(m.name + " ");
  for (const WireField& f : wire_order(m, false)) {
    const Bytes field = text_bytes(f.type + " " + f.name + " ");
    text.insert(text.end(), field.begin(), field.end());
    if (f.array_length) text.push_back(static_cast<std::uint8_t>(f.array_length));
  }
  const std::uint16_t crc = bitwise_crc(text);
  return static_cast<std::uint8_t>((crc & 0xFF) ^ (crc >> 8));
}

// Byte offset and size of each field in the untruncated payload.
std::map<std::string, std::pair<std::size_t, std::size_t>> layout(const XmlMessage& m, bool with_extensions) {
  std::map<std::string, std::pair<std::size_t, std::size_t>> out;
  std::size_t offset = 0;
  for (const WireField& f : wire_order(m, with_extensions)) {
    const std::size_t size = f.element_size * std::max(1, f.array_length);
    out[f.name] = {offset, size};
    offset += size;
  }
  out["<total>"] = {offset, 0};
  return out;
}

template <class T>
Bytes little_endian(T value) {
  Bytes out(sizeof(T));
  std::memcpy(out.data(), &value, sizeof(T));  // the test machine is little-endian (x86-64, aarch64)
  return out;
}

Bytes field_bytes(const Bytes& payload, const std::pair<std::size_t, std::size_t>& at) {
  return Bytes(payload.begin() + static_cast<std::ptrdiff_t>(at.first),
               payload.begin() + static_cast<std::ptrdiff_t>(at.first + at.second));
}

TEST(MavlinkMessages, CrcExtraEqualsTheOneComputedFromTheXml) {
  EXPECT_EQ(Heartbeat::kCrcExtra, xml_crc_extra(kHeartbeatXml));
  EXPECT_EQ(ManualControl::kCrcExtra, xml_crc_extra(kManualControlXml));
  EXPECT_EQ(VisionPositionEstimate::kCrcExtra, xml_crc_extra(kVisionPositionXml));
  EXPECT_EQ(VisionSpeedEstimate::kCrcExtra, xml_crc_extra(kVisionSpeedXml));
  // The values the generated C library publishes (mavlink/c_library_v2, MAVLINK_MSG_ID_*_CRC), as a second source.
  EXPECT_EQ(xml_crc_extra(kHeartbeatXml), 50);
  EXPECT_EQ(xml_crc_extra(kManualControlXml), 243);
  EXPECT_EQ(xml_crc_extra(kVisionPositionXml), 158);
  EXPECT_EQ(xml_crc_extra(kVisionSpeedXml), 208);
  EXPECT_EQ(crc_extra(Heartbeat::kId), Heartbeat::kCrcExtra);
  EXPECT_EQ(crc_extra(ManualControl::kId), ManualControl::kCrcExtra);
  EXPECT_EQ(crc_extra(VisionPositionEstimate::kId), VisionPositionEstimate::kCrcExtra);
  EXPECT_EQ(crc_extra(VisionSpeedEstimate::kId), VisionSpeedEstimate::kCrcExtra);
  EXPECT_FALSE(crc_extra(1).has_value());
}

TEST(MavlinkMessages, HeartbeatFieldsSitWhereTheXmlPutsThem) {
  Heartbeat m{.type = 18, .autopilot = 8, .base_mode = 0x81, .custom_mode = 0x04030201, .system_status = 4};
  const Bytes p = m.payload();
  const auto at = layout(kHeartbeatXml, true);
  ASSERT_EQ(p.size(), at.at("<total>").first);
  EXPECT_EQ(field_bytes(p, at.at("custom_mode")), little_endian<std::uint32_t>(0x04030201));
  EXPECT_EQ(field_bytes(p, at.at("type")), Bytes{18});
  EXPECT_EQ(field_bytes(p, at.at("autopilot")), Bytes{8});
  EXPECT_EQ(field_bytes(p, at.at("base_mode")), Bytes{0x81});
  EXPECT_EQ(field_bytes(p, at.at("system_status")), Bytes{4});
  EXPECT_EQ(field_bytes(p, at.at("mavlink_version")), Bytes{3});
}

TEST(MavlinkMessages, ManualControlFieldsSitWhereTheXmlPutsThem) {
  ManualControl m{.target = 7, .x = -1000, .y = 250, .z = 500, .r = -3, .buttons = 0x8001};
  const Bytes p = m.payload();
  const auto at = layout(kManualControlXml, false);  // base fields only: the struct has no extensions
  ASSERT_EQ(p.size(), at.at("<total>").first);
  EXPECT_EQ(field_bytes(p, at.at("x")), little_endian<std::int16_t>(-1000));
  EXPECT_EQ(field_bytes(p, at.at("y")), little_endian<std::int16_t>(250));
  EXPECT_EQ(field_bytes(p, at.at("z")), little_endian<std::int16_t>(500));
  EXPECT_EQ(field_bytes(p, at.at("r")), little_endian<std::int16_t>(-3));
  EXPECT_EQ(field_bytes(p, at.at("buttons")), little_endian<std::uint16_t>(0x8001));
  EXPECT_EQ(field_bytes(p, at.at("target")), Bytes{7});
}

TEST(MavlinkMessages, VisionFieldsSitWhereTheXmlPutsThem) {
  VisionPositionEstimate v{.usec = 0x0102030405060708ull, .x = 1.5f, .y = -2.25f, .z = 0.125f,
                           .roll = 0.1f, .pitch = -0.2f, .yaw = 3.0f};
  for (std::size_t i = 0; i < v.covariance.size(); ++i) v.covariance[i] = 0.5f + static_cast<float>(i);
  v.reset_counter = 9;
  Bytes p = v.payload();
  auto at = layout(kVisionPositionXml, true);
  ASSERT_EQ(p.size(), at.at("<total>").first);
  EXPECT_EQ(field_bytes(p, at.at("usec")), little_endian<std::uint64_t>(0x0102030405060708ull));
  EXPECT_EQ(field_bytes(p, at.at("y")), little_endian(-2.25f));
  EXPECT_EQ(field_bytes(p, at.at("yaw")), little_endian(3.0f));
  const auto cov = at.at("covariance");
  EXPECT_EQ(field_bytes(p, {cov.first + 4 * 20, 4}), little_endian(20.5f));
  EXPECT_EQ(field_bytes(p, at.at("reset_counter")), Bytes{9});

  VisionSpeedEstimate s{.usec = 42, .x = 0.5f, .y = -0.5f, .z = 0.25f};
  s.covariance[8] = 7.0f;
  s.reset_counter = 2;
  p = s.payload();
  at = layout(kVisionSpeedXml, true);
  ASSERT_EQ(p.size(), at.at("<total>").first);
  EXPECT_EQ(field_bytes(p, at.at("z")), little_endian(0.25f));
  EXPECT_EQ(field_bytes(p, {at.at("covariance").first + 4 * 8, 4}), little_endian(7.0f));
  EXPECT_EQ(field_bytes(p, at.at("reset_counter")), Bytes{2});
}

// ---- Frames ------------------------------------------------------------------------------------------------------

// Encodes `count` throw-away frames so that the next one carries sequence number `count`.
void advance(Encoder& encoder, int count) {
  for (int i = 0; i < count; ++i) encoder.encode(Heartbeat{});
}

TEST(MavlinkFrame, HeartbeatMatchesAFramePublishedByRustMavlink) {
  // HEARTBEAT_V2 of github.com/mavlink/rust-mavlink, tests/v2_encode_decode_tests.rs (seq 239, system 1,
  // component 1, custom_mode 5, type 2, autopilot 3, base_mode 0x59, system_status 3, version 3).
  const Bytes published{0xFD, 0x09, 0x00, 0x00, 0xEF, 0x01, 0x01, 0x00, 0x00, 0x00, 0x05,
                        0x00, 0x00, 0x00, 0x02, 0x03, 0x59, 0x03, 0x03, 16,   240};
  Encoder encoder(1, 1);
  advance(encoder, 239);
  const Bytes ours = encoder.encode(Heartbeat{.type = 2, .autopilot = 3, .base_mode = 0x59, .custom_mode = 5,
                                              .system_status = 3, .mavlink_version = 3});
  EXPECT_EQ(ours, published);
  std::string why;
  const auto frame = decode(published, &why);
  ASSERT_TRUE(frame) << why;
  EXPECT_EQ(frame->sequence, 239);
  const Heartbeat h = Heartbeat::parse(frame->payload);
  EXPECT_EQ(h.custom_mode, 5u);
  EXPECT_EQ(h.base_mode, 0x59);
}

TEST(MavlinkFrame, ManualControlMatchesAFrameBuiltByHandFromTheSpec) {
  // Header, then the wire-order payload x, y, z, r, buttons, target; buttons and target are 0 so the payload is
  // cut after r (trailing zeros go); CRC over bytes 1.. and CRC_EXTRA 243, little-endian.
  Bytes expected{0xFD, 8, 0, 0, 0, 255, 190, 69, 0, 0,
                 0xF4, 0x01,   // x = 500
                 0x06, 0xFF,   // y = -250
                 0x2C, 0x01,   // z = 300
                 0x9C, 0xFF};  // r = -100
  Bytes covered(expected.begin() + 1, expected.end());
  covered.push_back(243);
  const std::uint16_t crc = bitwise_crc(covered);
  expected.push_back(static_cast<std::uint8_t>(crc & 0xFF));
  expected.push_back(static_cast<std::uint8_t>(crc >> 8));
  Encoder encoder(255, 190);
  EXPECT_EQ(encoder.encode(ManualControl{.target = 0, .x = 500, .y = -250, .z = 300, .r = -100}), expected);
}

TEST(MavlinkFrame, EveryMessageRoundTrips) {
  Encoder encoder(3, 197);
  std::string why;

  const Heartbeat h{.type = 6, .autopilot = 8, .base_mode = 0xC0, .custom_mode = 0xDEADBEEF, .system_status = 4};
  auto frame = decode(encoder.encode(h), &why);
  ASSERT_TRUE(frame) << why;
  EXPECT_EQ(frame->msgid, Heartbeat::kId);
  EXPECT_EQ(frame->system_id, 3);
  EXPECT_EQ(frame->component_id, 197);
  const Heartbeat h2 = Heartbeat::parse(frame->payload);
  EXPECT_EQ(h2.type, h.type);
  EXPECT_EQ(h2.autopilot, h.autopilot);
  EXPECT_EQ(h2.base_mode, h.base_mode);
  EXPECT_EQ(h2.custom_mode, h.custom_mode);
  EXPECT_EQ(h2.system_status, h.system_status);
  EXPECT_EQ(h2.mavlink_version, 3);

  VisionPositionEstimate v{.usec = 1234567890123ull, .x = -0.6f, .y = 0.01f, .z = 0.067f,
                           .roll = 0.001f, .pitch = -0.002f, .yaw = 0.5f};
  for (std::size_t i = 0; i < v.covariance.size(); ++i) v.covariance[i] = 1e-4f * static_cast<float>(i + 1);
  v.reset_counter = 1;
  frame = decode(encoder.encode(v), &why);
  ASSERT_TRUE(frame) << why;
  EXPECT_EQ(frame->msgid, VisionPositionEstimate::kId);
  const auto v2 = VisionPositionEstimate::parse(frame->payload);
  EXPECT_EQ(v2.usec, v.usec);
  EXPECT_EQ(v2.x, v.x);
  EXPECT_EQ(v2.y, v.y);
  EXPECT_EQ(v2.z, v.z);
  EXPECT_EQ(v2.roll, v.roll);
  EXPECT_EQ(v2.pitch, v.pitch);
  EXPECT_EQ(v2.yaw, v.yaw);
  EXPECT_EQ(v2.covariance, v.covariance);
  EXPECT_EQ(v2.reset_counter, 1);

  VisionSpeedEstimate s{.usec = 99, .x = 0.1f, .y = -0.2f, .z = 0.3f};
  s.covariance = {1, 0, 0, 0, 2, 0, 0, 0, 3};
  frame = decode(encoder.encode(s), &why);
  ASSERT_TRUE(frame) << why;
  const auto s2 = VisionSpeedEstimate::parse(frame->payload);
  EXPECT_EQ(s2.usec, 99u);
  EXPECT_EQ(s2.x, s.x);
  EXPECT_EQ(s2.y, s.y);
  EXPECT_EQ(s2.z, s.z);
  EXPECT_EQ(s2.covariance, s.covariance);
  EXPECT_EQ(s2.reset_counter, 0);

  const ManualControl m{.target = 1, .x = -1000, .y = 1000, .z = 0, .r = 17, .buttons = 5};
  frame = decode(encoder.encode(m), &why);
  ASSERT_TRUE(frame) << why;
  const auto m2 = ManualControl::parse(frame->payload);
  EXPECT_EQ(m2.target, 1);
  EXPECT_EQ(m2.x, -1000);
  EXPECT_EQ(m2.y, 1000);
  EXPECT_EQ(m2.z, 0);
  EXPECT_EQ(m2.r, 17);
  EXPECT_EQ(m2.buttons, 5);
}

TEST(MavlinkFrame, TrailingZerosAreCutButOneByteStays) {
  Encoder encoder(1, 1);
  // The C library's _mav_trim_payload: while (length > 1 && payload[length-1] == 0) length--.
  Heartbeat zeros;
  zeros.mavlink_version = 0;
  Bytes frame = encoder.encode(zeros);
  EXPECT_EQ(frame[1], 1);
  EXPECT_EQ(frame.size(), 10u + 1u + 2u);
  auto decoded = decode(frame);
  ASSERT_TRUE(decoded);
  EXPECT_EQ(decoded->payload, Bytes{0});
  EXPECT_EQ(Heartbeat::parse(decoded->payload).custom_mode, 0u);

  // mavlink_version (3) is the last byte: nothing to cut.
  EXPECT_EQ(encoder.encode(Heartbeat{})[1], 9);

  // Without covariance or reset counter, VISION_POSITION_ESTIMATE ends at yaw (8 + 6 * 4 bytes), and the
  // missing extensions read back as zeros.
  frame = encoder.encode(VisionPositionEstimate{.usec = 1, .x = 1, .y = 2, .z = 3, .roll = 4, .pitch = 5, .yaw = 6});
  EXPECT_EQ(frame[1], 32);
  decoded = decode(frame);
  ASSERT_TRUE(decoded);
  const auto v = VisionPositionEstimate::parse(decoded->payload);
  EXPECT_EQ(v.yaw, 6.0f);
  EXPECT_EQ(v.covariance, (std::array<float, 21>{}));
}

TEST(MavlinkFrame, SequenceCountsUpAndWrapsAt255) {
  Encoder encoder(1, 197);
  for (int i = 0; i < 600; ++i) {
    ASSERT_EQ(encoder.next_sequence(), i % 256);
    const Bytes frame = encoder.encode(Heartbeat{});
    ASSERT_EQ(frame[4], i % 256);
    ASSERT_EQ(decode(frame)->sequence, i % 256);
  }
}

TEST(MavlinkFrame, AFlippedByteIsRefusedWithTheReason) {
  Encoder encoder(1, 197);
  const Bytes good = encoder.encode(VisionPositionEstimate{.usec = 5, .x = 1, .yaw = 2});
  ASSERT_TRUE(decode(good));
  for (std::size_t i = 0; i < good.size(); ++i) {
    Bytes bad = good;
    bad[i] ^= 0x40;
    std::string why;
    EXPECT_FALSE(decode(bad, &why)) << "byte " << i;
    const std::string expected = i == 0 ? "bad magic" : i == 1 ? "length" : i == 2 ? "incompatibility flags"
                                 : (i >= 7 && i <= 9)  ? "unknown message id" : "bad CRC";
    EXPECT_NE(why.find(expected), std::string::npos) << "byte " << i << ": " << why;
  }
  std::string why;
  EXPECT_FALSE(decode(Bytes(good.begin(), good.end() - 1), &why));
  EXPECT_NE(why.find("length"), std::string::npos) << why;
  EXPECT_FALSE(decode(Bytes{}, &why));
  EXPECT_FALSE(decode(Bytes{0xFE, 9, 0, 1, 1, 0}, &why));  // MAVLink 1 is not read
  EXPECT_NE(why.find("bad magic"), std::string::npos) << why;
}

TEST(MavlinkHeartbeat, OncePerSecondOfTheCallersClockAndAgainWhenItGoesBack) {
  HeartbeatSchedule schedule;
  EXPECT_TRUE(schedule.due(5.0));
  EXPECT_FALSE(schedule.due(5.0));
  EXPECT_FALSE(schedule.due(5.99));
  EXPECT_TRUE(schedule.due(6.0));
  EXPECT_FALSE(schedule.due(6.5));
  EXPECT_TRUE(schedule.due(2.0));  // a replay restarted
  EXPECT_FALSE(schedule.due(2.9));
  const Heartbeat h = component_heartbeat(kMavTypeGcs);
  EXPECT_EQ(h.type, 6);
  EXPECT_EQ(h.autopilot, 8);
  EXPECT_EQ(h.system_status, 4);
  EXPECT_EQ(h.mavlink_version, 3);
}

// ---- The vehicle in the dock frame -----------------------------------------------------------------------------

constexpr double kPi = std::numbers::pi;

using test::marker_seen_from;
using test::R_H_cam_matrix;
using test::Rx;
using test::Ry;
using test::Rz;

const Eigen::Quaterniond kFacing{R_H_cam_matrix()};
const Eigen::Quaterniond kRHCam{R_H_cam_matrix()};

TEST(DockPose, FacingTheMarkerSquarely) {
  const Transform T_H_marker{kFacing, {600, 0, -67}};
  const VehicleInDock d = vehicle_in_dock(T_H_marker, kFacing, {}, kRHCam);
  EXPECT_NEAR(d.position_m.x(), -0.6, 1e-12);
  EXPECT_NEAR(d.position_m.y(), 0.0, 1e-12);
  EXPECT_NEAR(d.position_m.z(), 0.067, 1e-12);
  EXPECT_NEAR(d.roll_rad, 0, 1e-12);
  EXPECT_NEAR(d.pitch_rad, 0, 1e-12);
  EXPECT_NEAR(d.yaw_rad, 0, 1e-12);
}

TEST(DockPose, AYawedVehicle) {
  // Turned 30 degrees to starboard (clockwise from above: +yaw in NED), 0.5 m short of the dock, 0.1 m to
  // starboard, 0.05 m below it.
  const double yaw = 30 * kPi / 180;
  const Eigen::Vector3d p{-0.5, 0.1, 0.05};
  const VehicleInDock d = vehicle_in_dock(marker_seen_from(Rz(yaw), p), kFacing, {}, kRHCam);
  EXPECT_NEAR((d.position_m - p).norm(), 0, 1e-12);
  EXPECT_NEAR(d.yaw_rad, yaw, 1e-12);
  EXPECT_NEAR(d.roll_rad, 0, 1e-12);
  EXPECT_NEAR(d.pitch_rad, 0, 1e-12);
  // The marker then sits to the vehicle's port side of straight ahead: its y in H is negative.
  EXPECT_LT(marker_seen_from(Rz(yaw), p).translation_mm.y(), 0);
}

TEST(DockPose, RollPitchAndYawAreZyxEulerAnglesOfTheVehicleInD) {
  const double roll = 0.1, pitch = -0.2, yaw = -1.0;
  const Eigen::Vector3d p{-1.2, -0.3, 0.4};
  const VehicleInDock d = vehicle_in_dock(marker_seen_from(Rz(yaw) * Ry(pitch) * Rx(roll), p), kFacing, {}, kRHCam);
  EXPECT_NEAR((d.position_m - p).norm(), 0, 1e-12);
  EXPECT_NEAR(d.roll_rad, roll, 1e-12);
  EXPECT_NEAR(d.pitch_rad, pitch, 1e-12);
  EXPECT_NEAR(d.yaw_rad, yaw, 1e-12);
}

TEST(DockPose, ASigmaAlongTheCameraAxisLandsOnTheRightDockAxis) {
  // Upper-triangle indices of the 6x6 diagonal: (0,0) 0, (1,1) 6, (2,2) 11, (3,3) 15, (4,4) 18, (5,5) 20.
  PoseUncertainty u;
  u.sigma_mm = {0, 0, 20};  // along the camera's optical axis, which is H x
  u.sigma_deg = 2;
  const double angle_var = std::pow(2 * kPi / 180, 2);

  // Facing squarely: H x is D x.
  VehicleInDock d = vehicle_in_dock(Transform{kFacing, {600, 0, -67}}, kFacing, u, kRHCam);
  std::array<float, 21> expected{};
  expected[0] = 0.0004f;
  expected[15] = expected[18] = expected[20] = static_cast<float>(angle_var);
  for (std::size_t i = 0; i < 21; ++i) EXPECT_NEAR(d.covariance[i], expected[i], 1e-9) << i;

  // Turned 90 degrees to starboard: H x points along D y.
  d = vehicle_in_dock(marker_seen_from(Rz(kPi / 2), {-0.6, 0, 0}), kFacing, u, kRHCam);
  expected[0] = 0;
  expected[6] = 0.0004f;
  for (std::size_t i = 0; i < 21; ++i) EXPECT_NEAR(d.covariance[i], expected[i], 1e-9) << i;

  // A sigma along the camera's y (H z, down) stays on D z whatever the yaw; x (H y) goes to -D x at 90 degrees.
  u.sigma_mm = {10, 30, 0};
  d = vehicle_in_dock(marker_seen_from(Rz(kPi / 2), {-0.6, 0, 0}), kFacing, u, kRHCam);
  EXPECT_NEAR(d.covariance[0], 0.0001, 1e-9);  // D x x
  EXPECT_NEAR(d.covariance[6], 0.0, 1e-9);     // D y y
  EXPECT_NEAR(d.covariance[11], 0.0009, 1e-9); // D z z
  EXPECT_NEAR(d.covariance[1], 0.0, 1e-9);     // D x y
}

}  // namespace
}  // namespace dualeye::mavlink
