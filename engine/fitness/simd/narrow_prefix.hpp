// A frame's int32 prefix sums narrowed to 16 bits (a prefix never exceeds the width): half the cache footprint
// for the lookups, which dominate the fitness.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/segmentation/segmented_image.hpp"

namespace dualeye::simd {

// Same layout as SegmentedImage's tables: [class][row][col], width + 1 entries a row.
// Throws std::invalid_argument for a frame wider than 65535 pixels.
void narrow_prefix(const SegmentedImage& image, std::vector<std::uint16_t>& out);

}  // namespace dualeye::simd
