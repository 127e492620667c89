// A frame's class tables in 16 bits, as the simd kernels and the fitness shader read them (half the cache footprint
// of the int32 prefix sums; the lookups dominate the fitness), for the first `classes` classes, one after another:
//   rows:    the SegmentedImage's row prefix sums narrowed, [class][row][col], width + 1 entries a row;
//   columns: column prefix sums, [class][row][col] with height + 1 rows of width entries: entry (r, c) is the
//            class pixels of column c in rows [0, r);
//   squares: 2-D prefix sums modulo 2^16, [class][row][col], height + 1 rows of width + 1 entries: entry (r, c)
//            is the class pixels of rows [0, r) and columns [0, c). A rectangle's count is exact from four of
//            them while its area is under 2^16.
// A disk is counted as a core rectangle (squares), caps of rows (rows) and lenses of columns (columns):
// engine/fitness/simd/disk_parts-inl.h and shaders/fitness_common.glsl.
#pragma once

#include <cstddef>
#include <cstdint>

#include "engine/segmentation/segmented_image.hpp"

namespace dualeye {

struct ClassTablesLayout {
  std::size_t columns_offset, squares_offset, size;  // entries from the first row table's first entry
};

ClassTablesLayout class_tables_layout(int width, int height, int classes);

// Writes the tables of the image's first `classes` classes to out[0 .. layout.size). The caller keeps the width
// at most 65535, so that 16 bits hold a row's sums.
void write_class_tables(const SegmentedImage& image, int classes, std::uint16_t* out);
// Its two halves: the row tables alone, and then the column and 2-D tables from the row tables already in `out`
// (the simd backend writes these only for frames that score many poses).
void write_row_tables(const SegmentedImage& image, int classes, std::uint16_t* out);
void write_parts_tables(int width, int height, int classes, std::uint16_t* out);

}  // namespace dualeye
