// The pixel-counted fitness (engine/fitness/disk_counts.hpp) made continuous in the pose, for sub-pixel
// refinement: counted whole, pixels make the fitness flat within a pixel (about 1 mm at 600 mm), so its peak
// cannot say where inside that pixel the marker is. Here a pixel (col, row) stands for the cell
// [col - 0.5, col + 0.5] of its row, and each row's span is the disk's chord at the row centre: the cells at the
// span ends count with the fraction of them the span covers. The chord goes to 0 at the disk's top and bottom, so
// rows enter and leave with zero weight and the sum is continuous (and piecewise smooth) in (cx, cy, r); the ring
// is the same chord of the outer circle less the disk's. Normalised by the disk's area pi r^2, which is what the
// pixel fitness's lattice count is on average.
#pragma once

#include <array>
#include <vector>

#include "dualeye/marker.hpp"
#include "dualeye/pose.hpp"
#include "engine/geometry/sphere_projection.hpp"
#include "engine/refine/edge_coverage.hpp"
#include "engine/segmentation/segmented_image.hpp"

namespace dualeye {

// (class coverage of the disk - class coverage of the ring r..ring_scale*r) / (pi r^2); 0 for r <= 0.
double smooth_sphere_score(const SegmentedImage& image, int class_index, const Circle& circle, double ring_scale);

// The same with the sphere's unmixed coverage (edge_coverage.hpp) for its class's pixels; `image` gives the size.
double smooth_sphere_score(const EdgeCoverage& coverage, const SegmentedImage& image, const Circle& circle,
                           double ring_scale);

// Per camera, per sphere: the unmixed coverage, or an empty one to score that sphere by its class.
using EdgeCoverages = std::array<std::vector<EdgeCoverage>, 2>;

// scores[camera][sphere], camera 0 left, 1 right; an invisible silhouette scores 0.
using SphereScores = std::array<std::vector<double>, 2>;

// Each camera's apparent silhouette size, as a factor on every projected radius (1: the marker's own). Blur,
// JPEG's chroma, dark limbs and highlights grow or shrink what segments as a sphere by a few per cent, alike for
// the spheres of one camera; the refinement estimates the factors per frame as nuisances, so that depth comes from
// where the disks are (disparity and the marker's spread) rather than from how large they look.
using SilhouetteScale = std::array<double, 2>;

// Mean over spheres, then over the two cameras, as the pixel fitness. The images must outlive it.
class SmoothFitness {
 public:
  SmoothFitness(const StereoModel& stereo, const Marker& marker, const SegmentedImage& left,
                const SegmentedImage& right, double ring_scale, const EdgeCoverages* edges = nullptr);

  double operator()(const Transform& T_cam_marker, const SilhouetteScale& scale = {1, 1}) const {
    return evaluate(T_cam_marker, nullptr, scale);
  }
  double evaluate(const Transform& T_cam_marker, SphereScores* scores, const SilhouetteScale& scale = {1, 1}) const;

 private:
  const StereoModel& stereo_;
  const Marker& marker_;
  const SegmentedImage* images_[2];
  double ring_scale_;
  const EdgeCoverages* edges_;
};

}  // namespace dualeye
