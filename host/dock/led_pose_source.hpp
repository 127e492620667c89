// Paper 004's LED pipeline as a docking loop's estimator (`--estimator led-paper | led-pnp`): the one LED
// camera's frame in (DockScenario::led_scene, mounted at the rig's left camera), host/led's LedPipeline with the
// `paper` or `pnp` method, the marker's position converted to H through T_H_cam as the stereo path does.
// `paper` estimates no attitude: its yaw is the vehicle's IMU's, as in the paper (IV.A: "for controlling the
// yaw orientation of the vehicle, the onboard IMU was used"), simulated as the true relative heading plus a
// seeded white noise of kImuYawSigmaDeg. `pnp` estimates the full pose and its yaw is used.
#pragma once

#include <cstdint>
#include <random>
#include <string>

#include "host/dock/pose_source.hpp"
#include "host/files/led_params.hpp"
#include "host/led/led_pipeline.hpp"

namespace dualeye::dock {

// The simulated IMU's heading noise (1 sigma): the sub-degree jitter of a MEMS compass heading; no drift, as
// the paper's runs are minutes long and the marker's heading is fixed.
inline constexpr double kImuYawSigmaDeg = 0.5;

class LedPoseSource final : public PoseSource {
 public:
  // `method`: led::kPaperMethod or led::kPnpMethod, replacing params.method. std::invalid_argument naming the key
  // for unusable params or a camera without pixels.
  LedPoseSource(const DockScenario& scenario, led::LedParams params, const std::string& method, std::uint64_t seed);
  const std::string& name() const override { return name_; }
  Sensor sensor() const override { return Sensor::led_camera; }
  void estimate(const WorldFrame& world, DockFrame& row) override;
  double detect_threshold() const override;
  cv::Mat overlay(const WorldFrame& world, const DockFrame& row) const override;

 private:
  std::string name_;
  bool pnp_;
  Transform T_H_cam_;
  led::LedMarker marker_;
  led::LedPipeline pipeline_;
  led::LedEstimate last_;  // this frame's, for the overlay
  // The held estimate: while the marker is not identified the row repeats the last one (detected 0).
  Transform T_cam_marker_held_;
  std::mt19937_64 imu_rng_;
  std::normal_distribution<double> imu_noise_deg_{0, kImuYawSigmaDeg};
};

}  // namespace dualeye::dock
