// The pixels the adaptation learns from: for one projected sphere, the HSV of its core (the disk shrunk, so a
// pixel of pose error or the dark limb does not mix water in) and of its ring (the water just outside).
#pragma once

#include <vector>

#include "dualeye/image.hpp"
#include "engine/geometry/sphere_projection.hpp"
#include "engine/segmentation/hsv.hpp"

namespace dualeye {

struct SphereSamples {
  std::vector<Hsv> core, ring;
};

// Core: lattice points within core_scale * r of the centre; ring: between r_inner_scale * r and ring_scale * r.
// Points outside the image are skipped.
SphereSamples sample_sphere(const ImageViewBGR& image, const Circle& circle, double core_scale, double r_inner_scale,
                            double ring_scale);

}  // namespace dualeye
