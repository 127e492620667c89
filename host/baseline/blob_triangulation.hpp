// The feature-based pipeline a user would pick instead of model-based matching, as the baseline the tracker is
// measured against (issue 5): per camera, the centroid of each sphere's largest blob of its hue class; the
// centroids undistorted and triangulated (linear, two views); the marker model fitted to the three points
// (Kabsch). On clean images it is accurate to a millimetre or two; it breaks where a blob breaks (a hidden sphere,
// bubbles crossing it, a hue shifted out of its class).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dualeye/camera.hpp"
#include "dualeye/image.hpp"
#include "dualeye/marker.hpp"
#include "dualeye/pose.hpp"

namespace dualeye::baseline {

struct BlobPose {
  std::optional<Transform> T_cam_marker;  // left camera frame, mm; empty when a sphere was not found in both images
  std::string failure;                    // why not, naming the sphere and the camera
  std::vector<Eigen::Vector3d> centres_cam_mm;  // triangulated sphere centres, in Marker::spheres order
};

class BlobTriangulation {
 public:
  // min_blob_px: smaller blobs are noise and do not count as the sphere.
  BlobTriangulation(const StereoRig& rig, const Marker& marker, int min_blob_px = 12);
  ~BlobTriangulation();
  BlobTriangulation(BlobTriangulation&&) noexcept;
  BlobPose estimate(const ImageViewBGR& left, const ImageViewBGR& right) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dualeye::baseline
