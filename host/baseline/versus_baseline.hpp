// The tracker and the blob-triangulation baseline side by side on one sequence, frame by frame, against the
// rendered truth: per method the frames scored, and for those with a pose its depth bias (z in the left camera
// frame, estimate - truth) and position error. bench_robustness's realism matrix and test_realism_accuracy.
#pragma once

#include <vector>

#include "dualeye/camera.hpp"
#include "dualeye/image.hpp"
#include "dualeye/marker.hpp"
#include "dualeye/pose.hpp"
#include "dualeye/tracker.hpp"
#include "host/baseline/blob_triangulation.hpp"

namespace dualeye::baseline {

struct MethodErrors {
  int frames = 0;
  std::vector<double> bias_mm, error_mm;  // over the frames with a pose
  void add(const Transform* estimate, const Transform& truth);
  double detected() const;  // share of the frames with a pose
};

class VersusBaseline {
 public:
  // Frames before score_from are the GA's acquisition: tracked, not scored. The tracker with `config`.
  VersusBaseline(const StereoRig& rig, const Marker& marker, int score_from, const TrackerConfig& config = {});
  void frame(int index, const Transform& truth, const ImageViewBGR& left, const ImageViewBGR& right);
  const MethodErrors& tracker() const { return ours_; }
  const MethodErrors& baseline() const { return theirs_; }

 private:
  Tracker tracker_;
  BlobTriangulation blobs_;
  int score_from_;
  MethodErrors ours_, theirs_;
};

}  // namespace dualeye::baseline
