// A sphere's silhouette as the fraction of each pixel it covers, unmixed from the pixel's colour: near the
// silhouette a pixel is a blend of the sphere's colour there, at whatever shading, and the water's; written as
// x sphere + y water, the water's share y is what the sphere leaves uncovered, so a limb darkened towards black
// counts as covered: it is the sphere. The hue classes cannot say that: whether an edge
// pixel passes a class's thresholds depends on how bright the sphere is at that edge (a lit edge passes at a
// quarter covered, a dark one needs more than half) and on blur and compression, which spread the blend over
// more pixels; the class silhouette then shifts towards the lamp, a different way in each camera, and the
// disparity with it. Unmixed, the edge sits where the sphere covers about half a pixel whatever the brightness,
// and a symmetric blur leaves it there.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "dualeye/image.hpp"
#include "engine/geometry/sphere_projection.hpp"
#include "engine/segmentation/segmented_image.hpp"

namespace dualeye {

// What the unmixing of one sphere needs from round it, sampled in the patch of pixels within reach * r of `circle`
// (the sphere as the start pose places it). The sphere's colour is taken per direction round the centre from the
// class pixels of `class_index` between 0.55 r and 0.85 r (inside the limb's darkening, clear of a pose error of a
// pixel or two), the water's (a median) per finer direction from the pixels beyond 1.6 r that are of no class.
// Not usable() when either is missing or they are too alike to unmix. srgb: the image's values are sRGB-encoded,
// and are unmixed after decoding them to linear light, where a pixel's colour is the blend of what it covers
// (encoded, a half-covered dark edge reads as less than half).
class EdgeColours {
 public:
  EdgeColours() = default;
  EdgeColours(const ImageViewBGR& image, const SegmentedImage& segmented, int class_index, const Circle& circle,
              double reach, bool srgb = false);
  bool usable() const { return !water_.empty(); }
  // The colour the sphere would show with the lamp's light gone, as a share of the water's (edge_coverage.cpp):
  // this sphere's own estimate, unchecked; shared_veil_share pools a frame's.
  double veil_estimate() const { return veil_estimate_; }

 private:
  friend class EdgeCoverage;
  Circle circle_{};
  double reach_ = 0;
  bool srgb_ = false;
  int x0_ = 0, y0_ = 0, x1_ = -1, y1_ = -1;  // the patch, inclusive
  std::vector<Eigen::Vector3d> sphere_, water_;  // decoded, per sector and per water bin
  Eigen::Vector3d water_mean_ = Eigen::Vector3d::Zero();
  double veil_estimate_ = 0;
};

// The median of the estimates (0 for none). The veil is the water's, on about the same path to every sphere of
// the marker, while one sphere's estimate can miss it (compression, or a pose error that puts its band over the
// edge); the median of a frame's spheres in both cameras does not.
double shared_veil_share(std::vector<double> estimates);

class EdgeCoverage {
 public:
  EdgeCoverage() = default;
  // The sphere's coverage in the patch of `colours`, which must be usable(); empty() otherwise. veil_share: the
  // unlit sphere's colour as a share of the water's (shared_veil_share); taken as 0, an unlit sphere black, unless
  // it is in (0, 1) and leaves the unlit colour as far from the water's as two colours to unmix must be.
  EdgeCoverage(const ImageViewBGR& image, const SegmentedImage& segmented, int class_index,
               const EdgeColours& colours, double veil_share);
  // One sphere on its own: its colours sampled, its own veil estimate used.
  EdgeCoverage(const ImageViewBGR& image, const SegmentedImage& segmented, int class_index, const Circle& circle,
               double reach, bool srgb = false);
  bool empty() const { return prefix_.empty(); }
  // Coverage of row `row` left of x, with pixel c standing for the cell [c - 0.5, c + 0.5): 0 outside the patch.
  double left_of(int row, double x) const;

 private:
  int x0_ = 0, y0_ = 0, width_ = 0, height_ = 0;
  std::vector<double> prefix_;  // per patch row, width_ + 1 running sums of the coverage
};

}  // namespace dualeye
