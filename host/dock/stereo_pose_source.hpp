// The stereo sphere tracker as a docking loop's estimator (`--estimator stereo`, the default): the rig's pair of
// the sphere marker in, the GA tracker's pose out.
#pragma once

#include <string>

#include "dualeye/tracker.hpp"
#include "host/dock/pose_source.hpp"

namespace dualeye::dock {

class StereoPoseSource final : public PoseSource {
 public:
  explicit StereoPoseSource(Tracker tracker);
  const std::string& name() const override { return name_; }
  Sensor sensor() const override { return Sensor::stereo_pair; }
  void estimate(const WorldFrame& world, DockFrame& row) override;
  double detect_threshold() const override;
  cv::Mat overlay(const WorldFrame& world, const DockFrame& row) const override;

 private:
  std::string name_ = kStereoEstimator;
  Tracker tracker_;
};

}  // namespace dualeye::dock
