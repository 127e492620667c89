#include "host/baseline/versus_baseline.hpp"

namespace dualeye::baseline {

void MethodErrors::add(const Transform* estimate, const Transform& truth) {
  ++frames;
  if (!estimate) return;
  bias_mm.push_back(estimate->translation_mm.z() - truth.translation_mm.z());
  error_mm.push_back((estimate->translation_mm - truth.translation_mm).norm());
}

double MethodErrors::detected() const { return frames ? static_cast<double>(error_mm.size()) / frames : 0; }

VersusBaseline::VersusBaseline(const StereoRig& rig, const Marker& marker, int score_from, const TrackerConfig& config)
    : tracker_(rig, marker, config), blobs_(rig, marker), score_from_(score_from) {}

void VersusBaseline::frame(int index, const Transform& truth, const ImageViewBGR& left, const ImageViewBGR& right) {
  const TrackResult r = tracker_.track(left, right);
  if (index < score_from_) return;
  ours_.add(r.detected ? &r.T_cam_marker : nullptr, truth);
  const BlobPose b = blobs_.estimate(left, right);
  theirs_.add(b.T_cam_marker ? &*b.T_cam_marker : nullptr, truth);
}

}  // namespace dualeye::baseline
