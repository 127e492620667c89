// A frame's class tables as the simd kernels read them, all 16-bit (half the cache footprint of the int32
// prefix sums; the lookups dominate the fitness), in one array per camera:
//   rows:    the SegmentedImage's row prefix sums narrowed, [class][row][col], width + 1 entries a row;
//   columns: column prefix sums, [class][row][col] with height + 1 rows of width entries: entry (r, c) is the
//            class pixels of column c in rows [0, r);
//   squares: 2-D prefix sums modulo 2^16, [class][row][col], height + 1 rows of width + 1 entries: entry (r, c)
//            is the class pixels of rows [0, r) and columns [0, c). A rectangle's count is exact from four of
//            them while its area is under 2^16.
// The disk kernel counts caps of rows on the first, lenses of columns on the second and a core rectangle on the
// third (disk_parts-inl.h). A guard of kTableGuardRows rows of zeros before and after the tables keeps the lookups
// of its lines past the image (which cancel) inside the allocation.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/fitness/simd/simd_kernels.hpp"
#include "engine/segmentation/segmented_image.hpp"

namespace dualeye::simd {

// At least the lines a part of a disk can take (disk_parts-inl.h: kMaxPartSteps) and one more.
inline constexpr std::size_t kTableGuardRows = 64;

// The row sums into `tables` (sized for all three), the camera's table fields pointing into it (tables must outlive
// that use) and columns_offset 0: no parts' tables, so every circle takes the row walk. Throws
// std::invalid_argument for a frame wider than 65535 pixels, whose row sums 16 bits cannot hold.
void attach_row_tables(const SegmentedImage& image, std::vector<std::uint16_t>& tables, KernelCamera& camera);
// The column and 2-D sums of the same image after attach_row_tables, and their offsets in the camera.
void attach_parts_tables(const SegmentedImage& image, KernelCamera& camera);
// Both.
void attach_tables(const SegmentedImage& image, std::vector<std::uint16_t>& tables, KernelCamera& camera);

}  // namespace dualeye::simd
