// The tracker's pose streamed to ArduSub over UDP: HEARTBEAT at 1 Hz, and on each frame with a detection
// VISION_POSITION_ESTIMATE (the vehicle in the dock frame D, dock_pose.hpp) and VISION_SPEED_ESTIMATE (its
// velocity in D). A frame without a detection sends nothing but the heartbeat, so ArduSub's EKF times the
// source out rather than holding a stale pose.
#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "dualeye/pose.hpp"
#include "dualeye/tracker.hpp"
#include "host/mavlink/frame.hpp"
#include "host/mavlink/heartbeat.hpp"
#include "host/net/udp_endpoint.hpp"
#include "host/net/udp_socket.hpp"

namespace dualeye::mavlink {

struct MavlinkIds {
  // 197: MAV_COMP_ID_VISUAL_INERTIAL_ODOMETRY, the component id of a vision position source.
  std::uint8_t system_id = 1, component_id = 197;
};

// Velocity by the difference of consecutive detected positions, through a first-order low-pass.
inline constexpr double kSpeedTimeConstantS = 0.1;
// The variance (m^2/s^2, each axis) sent with the speed of the first detection after a gap: 0, and unknown.
inline constexpr float kUnknownSpeedVariance = 1.0f;

class MavlinkPoseStream {
 public:
  // Throws std::runtime_error when no socket can be made for `endpoint`; nothing after construction throws.
  MavlinkPoseStream(const net::UdpEndpoint& endpoint, MavlinkIds ids, const Eigen::Quaterniond& R_H_marker_facing,
                    const Eigen::Quaterniond& R_H_cam);
  // One frame at time_s (s, the frame's time: usec = time_s * 1e6). T_H_marker and uncertainty are read only
  // when detected. Datagrams the OS refuses are counted by the sender, not reported.
  void send(double time_s, bool detected, const Transform& T_H_marker, const PoseUncertainty& uncertainty);
  std::uint64_t packets_sent() const { return sender_.sent(); }

 private:
  net::UdpSender sender_;
  Encoder encoder_;
  Eigen::Quaterniond R_H_marker_facing_, R_H_cam_;
  HeartbeatSchedule heartbeats_;
  // The previous frame's detection (time, position in D), absent after a frame without one.
  std::optional<std::pair<double, Eigen::Vector3d>> last_detection_;
  Eigen::Vector3d velocity_mps_ = Eigen::Vector3d::Zero();
};

}  // namespace dualeye::mavlink
