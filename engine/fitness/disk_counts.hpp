// Pixel counts of one projected sphere: class pixels inside the disk (+), class pixels in the ring around it
// (-). A pixel (col, row) belongs to the disk when (col - cx)^2 + (row - cy)^2 <= r^2 and to the ring when
// r^2 < d^2 <= (ring_scale * r)^2; each row is one span, so a disk costs two lookups per row.
#pragma once

#include <cstdint>

#include "engine/geometry/sphere_projection.hpp"
#include "engine/segmentation/segmented_image.hpp"

namespace dualeye {

struct DiskCounts {
  std::int64_t inside_class = 0;  // class pixels in the disk, inside the image
  std::int64_t inside_area = 0;   // lattice points of the whole disk, clipped or not (the perfect score)
  std::int64_t ring_class = 0;    // class pixels in the ring, inside the image
};

DiskCounts count_disk(const SegmentedImage& image, int class_index, const Circle& circle, double ring_scale);

// The bounds a circle's counts are taken over, folded into one number: FNV-1a over (row, disk lo, disk hi,
// outer lo, outer hi) of every image row whose outer span meets the image, spans clipped to the image (an empty
// disk span as 0, -1). Two backends whose signatures agree counted the same pixels, so their counts must be
// identical; GPU shaders compute the same hash (shaders/fitness_common.glsl).
std::uint32_t bounds_signature(const Circle& circle, double ring_scale, int width, int height);
inline constexpr std::uint32_t kFnvOffset = 2166136261u, kFnvPrime = 16777619u;
inline std::uint32_t fnv1a(std::uint32_t hash, std::int32_t value) {
  auto v = static_cast<std::uint32_t>(value);
  for (int byte = 0; byte < 4; ++byte, v >>= 8) hash = (hash ^ (v & 0xffu)) * kFnvPrime;
  return hash;
}

// (inside_class - ring_class) / inside_area: 1.0 a perfect match, 0 nothing there; 0 when the area is 0.
double sphere_score(const DiskCounts& counts);

}  // namespace dualeye
