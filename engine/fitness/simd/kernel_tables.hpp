// The frame's class tables (engine/fitness/class_tables.hpp) as the simd kernels read them: a guard of
// kTableGuardRows rows of zeros before and after the tables keeps the lookups of the disk kernel's lines past the
// image (which cancel, disk_parts-inl.h) inside the allocation.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/fitness/class_tables.hpp"
#include "engine/fitness/simd/simd_kernels.hpp"
#include "engine/segmentation/segmented_image.hpp"

namespace dualeye::simd {

// At least the lines a part of a disk can take (disk_parts-inl.h: kMaxPartSteps) and one more.
inline constexpr std::size_t kTableGuardRows = 64;

// Throws std::invalid_argument for a frame wider than 65535 pixels, whose row sums 16 bits cannot hold.
void check_table_width(const SegmentedImage& image);
// Fills `tables` from the image and points the camera's table fields into it (tables must outlive that use).
// Throws as check_table_width.
void attach_tables(const SegmentedImage& image, std::vector<std::uint16_t>& tables, KernelCamera& camera);

}  // namespace dualeye::simd
