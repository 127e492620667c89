#include "host/mavlink/pose_stream.hpp"

#include <cmath>

#include "host/mavlink/dock_pose.hpp"
#include "host/mavlink/heartbeat.hpp"
#include "host/mavlink/messages.hpp"

namespace dualeye::mavlink {
namespace {

// The position block of a pose covariance's upper triangle (dock_pose.hpp's layout), as the 3x3.
Eigen::Matrix3d position_block(const std::array<float, 21>& triangle) {
  Eigen::Matrix3d c;
  c << triangle[0], triangle[1], triangle[2],  //
      triangle[1], triangle[6], triangle[7],   //
      triangle[2], triangle[7], triangle[11];
  return c;
}

std::uint64_t microseconds(double time_s) {
  return time_s > 0 && std::isfinite(time_s) ? static_cast<std::uint64_t>(std::llround(time_s * 1e6)) : 0;
}

}  // namespace

MavlinkPoseStream::MavlinkPoseStream(const net::UdpEndpoint& endpoint, MavlinkIds ids,
                                     const Eigen::Quaterniond& R_H_marker_facing, const Eigen::Quaterniond& R_H_cam)
    : sender_(endpoint),
      encoder_(ids.system_id, ids.component_id),
      R_H_marker_facing_(R_H_marker_facing.normalized()),
      R_H_cam_(R_H_cam.normalized()) {}

void MavlinkPoseStream::send(double time_s, bool detected, const Transform& T_H_marker,
                             const PoseUncertainty& uncertainty) {
  if (heartbeats_.due(time_s)) sender_.send(encoder_.encode(component_heartbeat(kMavTypeOnboardController)));
  const VehicleInDock pose =
      detected ? vehicle_in_dock(T_H_marker, R_H_marker_facing_, uncertainty, R_H_cam_) : VehicleInDock{};
  // A non-finite pose is no detection: ArduSub is better served by the timeout than by NaN.
  if (!detected || !pose.position_m.allFinite() || !std::isfinite(pose.yaw_rad)) {
    last_detection_.reset();
    return;
  }

  VisionPositionEstimate position;
  position.usec = microseconds(time_s);
  position.x = static_cast<float>(pose.position_m.x());
  position.y = static_cast<float>(pose.position_m.y());
  position.z = static_cast<float>(pose.position_m.z());
  position.roll = static_cast<float>(pose.roll_rad);
  position.pitch = static_cast<float>(pose.pitch_rad);
  position.yaw = static_cast<float>(pose.yaw_rad);
  position.covariance = pose.covariance;
  sender_.send(encoder_.encode(position));

  VisionSpeedEstimate speed;
  speed.usec = position.usec;
  Eigen::Matrix3d speed_covariance = Eigen::Matrix3d::Identity() * kUnknownSpeedVariance;
  const double dt = last_detection_ ? time_s - last_detection_->first : 0;
  if (last_detection_ && dt > 0) {
    const Eigen::Vector3d raw = (pose.position_m - last_detection_->second) / dt;
    const double alpha = dt / (kSpeedTimeConstantS + dt);
    velocity_mps_ += alpha * (raw - velocity_mps_);
    // Independent position errors make each difference's variance 2 C / dt^2; the low-pass keeps
    // alpha / (2 - alpha) of a white input's variance.
    speed_covariance = position_block(pose.covariance) * (2.0 / (dt * dt)) * (alpha / (2.0 - alpha));
  } else if (!last_detection_) {
    velocity_mps_.setZero();
  }  // else a repeated timestamp: the last velocity stands, its variance unknown
  speed.x = static_cast<float>(velocity_mps_.x());
  speed.y = static_cast<float>(velocity_mps_.y());
  speed.z = static_cast<float>(velocity_mps_.z());
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) speed.covariance[3 * row + col] = static_cast<float>(speed_covariance(row, col));
  sender_.send(encoder_.encode(speed));
  last_detection_.emplace(time_s, pose.position_m);
}

}  // namespace dualeye::mavlink
