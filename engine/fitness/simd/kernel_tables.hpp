// The frame's class tables (engine/fitness/class_tables.hpp) as the simd kernels read them: a guard of
// kTableGuardRows rows before and after the tables keeps the lookups of the disk kernel's lines past the image
// (which cancel, disk_parts-inl.h) inside the allocation.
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

// The row sums into `tables` (sized for all three), the camera's table fields pointing into it (tables must outlive
// that use) and columns_offset 0: no parts' tables, so every circle takes the row walk. Throws
// std::invalid_argument for a frame wider than 65535 pixels, whose row sums 16 bits cannot hold.
void attach_row_tables(const SegmentedImage& image, std::vector<std::uint16_t>& tables, KernelCamera& camera);
// The column and 2-D sums of the same image into the same tables after attach_row_tables, and their offsets in the
// camera.
void attach_parts_tables(const SegmentedImage& image, std::vector<std::uint16_t>& tables, KernelCamera& camera);
// Both.
void attach_tables(const SegmentedImage& image, std::vector<std::uint16_t>& tables, KernelCamera& camera);

}  // namespace dualeye::simd
