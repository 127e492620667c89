// The pose estimator in a docking loop: what the world renders for it, and the marker's pose in H it makes of
// each frame. Two kinds: the stereo sphere tracker (host/dock/stereo_pose_source.hpp) and paper 004's LED
// pipeline on one camera (host/dock/led_pose_source.hpp), with either of its methods.
#pragma once

#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "host/dock/dock_run.hpp"
#include "host/dock/dock_world.hpp"

namespace dualeye::dock {

// The estimator names `dock --estimator` and DockScenario::estimator take.
inline constexpr const char* kStereoEstimator = "stereo";
inline constexpr const char* kLedPaperEstimator = "led-paper";
inline constexpr const char* kLedPnpEstimator = "led-pnp";

class PoseSource {
 public:
  virtual ~PoseSource() = default;
  virtual const std::string& name() const = 0;  // one of the names above
  virtual Sensor sensor() const = 0;            // what DockWorld must render for it
  // row's tracking fields from the frame: fitness (the estimator's own 0..1 quality, detect_threshold's scale),
  // detected, estimate (the marker in H, mm, deg) and T_cam_marker_estimate (left camera frame, mm). May throw:
  // the loop's fail-safe catches it.
  virtual void estimate(const WorldFrame& world, DockFrame& row) = 0;
  // The least fitness a detection has, for report.png's threshold line.
  virtual double detect_threshold() const = 0;
  // `dock --video`'s picture of this frame: the images with what the estimator found drawn on them.
  virtual cv::Mat overlay(const WorldFrame& world, const DockFrame& row) const = 0;
};

// The estimator the settings name, else the scenario's; UsageError for an unknown name (listing the known ones)
// or unusable tracker or `led` settings, naming the key.
std::unique_ptr<PoseSource> make_pose_source(const DockScenario& scenario, const DockSettings& settings);

}  // namespace dualeye::dock
