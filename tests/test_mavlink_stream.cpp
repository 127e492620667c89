// MAVLink over real UDP on 127.0.0.1: the pose stream a vehicle's autopilot receives, decoded packet by packet
// (CRC, sequence, heartbeat rate, pose and speed against a motion written by hand), and the MANUAL_CONTROL driver
// plug-in loaded from its shared library as dualeye loads it.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dualeye/control.hpp"
#include "dualeye/controller_plugin.h"
#include "host/mavlink/frame.hpp"
#include "host/mavlink/messages.hpp"
#include "host/mavlink/pose_stream.hpp"
#include "host/net/udp_socket.hpp"
#include "support/dock_frames.hpp"
#include "support/plugin_probe.hpp"
#include "support/thruster_layouts.hpp"

namespace dualeye::mavlink {
namespace {

using namespace std::chrono_literals;

// Every datagram waiting at `receiver`, decoded; a datagram that does not decode fails the test with the reason.
std::vector<Frame> drain(net::UdpReceiver& receiver) {
  std::vector<Frame> frames;
  while (const auto datagram = receiver.receive(frames.empty() ? 2000ms : 200ms)) {
    std::string why;
    const auto frame = decode(*datagram, &why);
    EXPECT_TRUE(frame) << why;
    if (frame) frames.push_back(*frame);
  }
  return frames;
}

net::UdpEndpoint loopback(const net::UdpReceiver& receiver) {
  return net::parse_udp_endpoint("127.0.0.1:" + std::to_string(receiver.port()));
}

using test::R_H_cam_matrix;

// The vehicle at p (m, in D) turned by `yaw`.
Transform marker_seen_from(double yaw, const Eigen::Vector3d& p) { return test::marker_seen_from(test::Rz(yaw), p); }

TEST(MavlinkPoseStream, FortyFramesAt30HzDecodeToTheMotion) {
  net::UdpReceiver receiver;
  const Eigen::Quaterniond R(R_H_cam_matrix());
  MavlinkPoseStream stream(loopback(receiver), MavlinkIds{}, R, R);

  // A straight run toward the dock at constant velocity, turned 10 degrees.
  const Eigen::Vector3d start{-1.0, 0.2, 0.1}, velocity{0.15, -0.05, 0.02};
  const double yaw = 10 * std::numbers::pi / 180;
  PoseUncertainty u;
  u.sigma_mm = {2, 3, 8};
  u.sigma_deg = 0.5;
  constexpr int kFrames = 40;
  for (int i = 0; i < kFrames; ++i) {
    const double t = 100.0 + i / 30.0;
    stream.send(t, true, marker_seen_from(yaw, start + velocity * (i / 30.0)), u);
  }
  const std::vector<Frame> frames = drain(receiver);
  // Heartbeats at t = 100 and at the first frame >= 101 (i = 30), then a position and a speed per frame.
  ASSERT_EQ(frames.size(), 2u + 2u * kFrames);
  EXPECT_EQ(stream.packets_sent(), frames.size());

  int frame_index = -1;
  std::vector<int> heartbeat_before;  // the frame index each heartbeat preceded
  std::optional<VisionSpeedEstimate> last_speed;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const Frame& f = frames[k];
    EXPECT_EQ(f.sequence, k % 256) << k;
    EXPECT_EQ(f.system_id, 1);
    EXPECT_EQ(f.component_id, 197);
    if (f.msgid == Heartbeat::kId) {
      const Heartbeat h = Heartbeat::parse(f.payload);
      EXPECT_EQ(h.type, 18);      // MAV_TYPE_ONBOARD_CONTROLLER
      EXPECT_EQ(h.autopilot, 8);  // MAV_AUTOPILOT_INVALID
      EXPECT_EQ(h.system_status, 4);
      EXPECT_EQ(h.mavlink_version, 3);
      heartbeat_before.push_back(frame_index + 1);
    } else if (f.msgid == VisionPositionEstimate::kId) {
      ++frame_index;
      const double dt = frame_index / 30.0;
      const auto v = VisionPositionEstimate::parse(f.payload);
      EXPECT_EQ(v.usec, static_cast<std::uint64_t>(std::llround((100.0 + dt) * 1e6)));
      const Eigen::Vector3d truth = start + velocity * dt;
      EXPECT_NEAR(v.x, truth.x(), 1e-6);
      EXPECT_NEAR(v.y, truth.y(), 1e-6);
      EXPECT_NEAR(v.z, truth.z(), 1e-6);
      EXPECT_NEAR(v.roll, 0, 1e-6);
      EXPECT_NEAR(v.pitch, 0, 1e-6);
      EXPECT_NEAR(v.yaw, yaw, 1e-6);
      // Camera z (8 mm) is H x, turned 10 degrees in D; camera y (3 mm) is H z = D z.
      EXPECT_NEAR(v.covariance[0], std::pow(0.008 * std::cos(yaw), 2) + std::pow(0.002 * std::sin(yaw), 2), 1e-9);
      EXPECT_NEAR(v.covariance[11], 9e-6, 1e-10);
      EXPECT_NEAR(v.covariance[20], std::pow(0.5 * std::numbers::pi / 180, 2), 1e-10);
    } else {
      ASSERT_EQ(f.msgid, VisionSpeedEstimate::kId);
      const auto s = VisionSpeedEstimate::parse(f.payload);
      EXPECT_EQ(s.usec, static_cast<std::uint64_t>(std::llround((100.0 + frame_index / 30.0) * 1e6)));
      if (frame_index == 0) {
        // The first detection: no difference yet, so 0 and a large variance.
        EXPECT_EQ(s.x, 0.0f);
        EXPECT_EQ(s.y, 0.0f);
        EXPECT_EQ(s.z, 0.0f);
        EXPECT_EQ(s.covariance[0], 1.0f);
        EXPECT_EQ(s.covariance[4], 1.0f);
        EXPECT_EQ(s.covariance[8], 1.0f);
      } else if (last_speed) {
        // The low-pass closes on the true velocity frame after frame.
        const Eigen::Vector3d now{s.x, s.y, s.z}, before{last_speed->x, last_speed->y, last_speed->z};
        EXPECT_LT((now - velocity).norm(), (before - velocity).norm() + 1e-6) << frame_index;
        EXPECT_LT(s.covariance[0], 1.0f);
      }
      last_speed = s;
    }
  }
  EXPECT_EQ(heartbeat_before, (std::vector<int>{0, 30}));
  ASSERT_TRUE(last_speed);
  // 39 updates with a 0.1 s time constant at 30 Hz leave (0.75)^38 of the first step: well under 1 mm/s.
  EXPECT_NEAR(last_speed->x, velocity.x(), 1e-3);
  EXPECT_NEAR(last_speed->y, velocity.y(), 1e-3);
  EXPECT_NEAR(last_speed->z, velocity.z(), 1e-3);
}

TEST(MavlinkPoseStream, NoDetectionSendsOnlyHeartbeatsAndTheNextDetectionRestartsTheSpeed) {
  net::UdpReceiver receiver;
  const Eigen::Quaterniond R(R_H_cam_matrix());
  MavlinkPoseStream stream(loopback(receiver), MavlinkIds{.system_id = 2, .component_id = 198}, R, R);
  const PoseUncertainty u;
  const Transform nothing;  // not read when not detected
  stream.send(0.0, true, marker_seen_from(0, {-1, 0, 0}), u);
  stream.send(0.1, true, marker_seen_from(0, {-0.9, 0, 0}), u);                // moving at 1 m/s
  for (int i = 0; i < 30; ++i) stream.send(0.2 + i * 0.1, false, nothing, u);  // 3 s without the marker
  stream.send(3.3, true, marker_seen_from(0, {-0.5, 0, 0}), u);
  const std::vector<Frame> frames = drain(receiver);

  std::vector<std::uint32_t> ids;
  for (const Frame& f : frames) {
    ids.push_back(f.msgid);
    EXPECT_EQ(f.system_id, 2);
    EXPECT_EQ(f.component_id, 198);
  }
  // Heartbeats at 0 s and then about every second (the first frame a second or more after the last one, here
  // near 1, 2 and 3 s); a position and a speed only when detected.
  const std::vector<std::uint32_t> expected{0, 102, 103, 102, 103, 0, 0, 0, 102, 103};
  EXPECT_EQ(ids, expected);
  const auto after_gap = VisionSpeedEstimate::parse(frames.back().payload);
  EXPECT_EQ(after_gap.x, 0.0f);  // not (−0.5 − −0.9) / 3.2 s: the gap restarts the difference
  EXPECT_EQ(after_gap.covariance[0], 1.0f);
}

// ---- The MANUAL_CONTROL driver plug-in ------------------------------------------------------------------------

std::string params_for(const net::UdpReceiver& receiver, const std::string& more = "") {
  return "endpoint=127.0.0.1:" + std::to_string(receiver.port()) + (more.empty() ? "" : " " + more);
}

DriverCommand command(double time_s, std::vector<double>& volts, AxisValues effort) {
  DriverCommand c;
  c.time_s = time_s;
  c.volts = volts;
  c.effort = effort;
  return c;
}

TEST(MavlinkDriverPlugin, AxesAreTheEffortsSentAndNeutralCentresTheThrottle) {
  net::UdpReceiver receiver;
  const auto driver =
      load_driver(DUALEYE_MAVLINK_DRIVER, params_for(receiver, "target=7"), test::papers_rov_thrusters());
  std::vector<double> volts(4, 2.5);
  // effort x forward, y starboard, z down, yaw clockwise from above.
  driver->send(command(10.0, volts, {0.5, -0.25, 0.4, -0.1}));
  driver->send(command(10.5, volts, {1.7, -3.0, -2.0, 1.0}));  // beyond the range: clamped
  driver->send(neutral_command(10.9, volts));
  driver->send(command(11.0, volts, {0.0004, 0.0006, -0.0006, 0}));  // a second on: a heartbeat again
  const std::vector<Frame> frames = drain(receiver);

  std::vector<std::uint32_t> ids;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    ids.push_back(frames[k].msgid);
    EXPECT_EQ(frames[k].sequence, k);
    EXPECT_EQ(frames[k].system_id, 255);  // a GCS, as QGroundControl's joystick
    EXPECT_EQ(frames[k].component_id, 190);
  }
  ASSERT_EQ(ids, (std::vector<std::uint32_t>{0, 69, 69, 69, 0, 69}));
  const Heartbeat h = Heartbeat::parse(frames[0].payload);
  EXPECT_EQ(h.type, 6);  // MAV_TYPE_GCS
  EXPECT_EQ(h.autopilot, 8);

  const auto expect_axes = [&](std::size_t k, int x, int y, int z, int r) {
    const ManualControl m = ManualControl::parse(frames[k].payload);
    EXPECT_EQ(m.target, 7) << k;
    EXPECT_EQ(m.x, x) << k;
    EXPECT_EQ(m.y, y) << k;
    EXPECT_EQ(m.z, z) << k;
    EXPECT_EQ(m.r, r) << k;
    EXPECT_EQ(m.buttons, 0) << k;
  };
  expect_axes(1, 500, -250, 300, -100);  // z: 500 - 500 * 0.4, down effort lowers the throttle
  expect_axes(2, 1000, -1000, 1000, 1000);
  expect_axes(3, 0, 0, 500, 0);  // neutral
  expect_axes(5, 0, 1, 500, 0);  // rounded: 0.4 -> 0, 0.6 -> 1, z 500.3 -> 500
}

TEST(MavlinkDriverPlugin, BadParamsMakeCreateFail) {
  net::UdpReceiver receiver;
  const auto thrusters = test::papers_rov_thrusters();
  for (const std::string& params :
       {std::string(""), std::string("target=1"), std::string("endpoint=127.0.0.1:99999"),
        std::string("endpoint=no-such-host.invalid:14550"), params_for(receiver, "system_id=0"),
        params_for(receiver, "target=256"), params_for(receiver, "component_id=x"), params_for(receiver, "colour=red"),
        params_for(receiver, "target"), params_for(receiver, "target=1 target=2")})
    EXPECT_THROW(load_driver(DUALEYE_MAVLINK_DRIVER, params, thrusters), std::runtime_error) << params;
  EXPECT_NO_THROW(
      load_driver(DUALEYE_MAVLINK_DRIVER, params_for(receiver, "system_id=1 component_id=1 target=255"), thrusters));
}

TEST(MavlinkDriverPlugin, NoListenerIsNoFailureButABadCommandIs) {
  std::uint16_t port = 0;
  {
    net::UdpReceiver gone;
    port = gone.port();
  }
  const auto driver =
      load_driver(DUALEYE_MAVLINK_DRIVER, "endpoint=127.0.0.1:" + std::to_string(port), test::papers_rov_thrusters());
  std::vector<double> volts(4, 2.5);
  for (int i = 0; i < 10; ++i) EXPECT_NO_THROW(driver->send(command(i * 0.04, volts, {0.1, 0, 0, 0})));
  EXPECT_THROW(driver->send(command(1, volts, {std::nan(""), 0, 0, 0})), std::runtime_error);
  EXPECT_THROW(driver->send(command(1, volts, {0, 0, INFINITY, 0})), std::runtime_error);

  // thruster_count 0 cannot come through load_driver (it wants a thruster): call the ABI directly.
  test::Probe probe(DUALEYE_MAVLINK_DRIVER);
  ASSERT_TRUE(probe.ok());
  EXPECT_EQ(probe.fn<std::uint32_t (*)()>("dualeye_plugin_abi_version")(), 2u);
  const auto create = probe.fn<void* (*)(const dualeye_thruster*, std::uint32_t, const char*)>("dualeye_driver_create");
  const auto send = probe.fn<int (*)(void*, const dualeye_driver_command*)>("dualeye_driver_send_v2");
  const auto destroy = probe.fn<void (*)(void*)>("dualeye_driver_destroy");
  ASSERT_TRUE(create && send && destroy);
  EXPECT_EQ(probe.fn<void*>("dualeye_driver_send"), nullptr);  // a version 2 driver only
  const std::string params = "endpoint=127.0.0.1:" + std::to_string(port);
  void* self = create(nullptr, 0, params.c_str());
  ASSERT_NE(self, nullptr);
  dualeye_driver_command c{};
  c.abi_version = 2;
  c.thruster_count = 0;
  EXPECT_NE(send(self, &c), 0);
  c.thruster_count = 4;
  c.volts = volts.data();
  EXPECT_EQ(send(self, &c), 0);
  EXPECT_NE(send(self, nullptr), 0);
  destroy(self);
}

}  // namespace
}  // namespace dualeye::mavlink
