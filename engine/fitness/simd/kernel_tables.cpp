#include "engine/fitness/simd/kernel_tables.hpp"

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace dualeye::simd {
namespace {

// One row's step of the column and 2-D sums. The tables never overlap: restrict lets the compiler vectorise.
void accumulate_row(const std::uint16_t* __restrict row, const std::uint16_t* __restrict column_above,
                    const std::uint16_t* __restrict square_above, std::uint16_t* __restrict column_below,
                    std::uint16_t* __restrict square_below, std::size_t width) {
  for (std::size_t c = 0; c < width; ++c) {
    column_below[c] = static_cast<std::uint16_t>(column_above[c] + (row[c + 1] - row[c]));
  }
  for (std::size_t c = 0; c <= width; ++c) square_below[c] = static_cast<std::uint16_t>(square_above[c] + row[c]);
}

void check_table_width(const SegmentedImage& image) {
  if (image.width() > 65535) {
    throw std::invalid_argument("fitness: simd backend takes frames up to 65535 pixels wide, got " +
                                std::to_string(image.width()));
  }
}

}  // namespace

void attach_row_tables(const SegmentedImage& image, std::vector<std::uint16_t>& tables, KernelCamera& camera) {
  check_table_width(image);
  const std::size_t w = image.width(), h = image.height(), classes = image.num_classes();
  const std::size_t rows_size = classes * h * (w + 1), guard = kTableGuardRows * (w + 1);
  // Room for the parts' tables too, so that attach_parts_tables does not move these. The guards' contents do not
  // matter: a line past the image looks up one entry twice.
  tables.resize(guard + rows_size + classes * ((h + 1) * w + (h + 1) * (w + 1)) + guard);
  std::uint16_t* rows = tables.data() + guard;
  camera.table = rows;
  camera.columns_offset = camera.squares_offset = 0;
  // The classes' rows are one contiguous array; a prefix never exceeds the width, so 16 bits hold it.
  const std::int32_t* in = image.prefix_row(0, 0);
  for (std::size_t i = 0; i < rows_size; ++i) rows[i] = static_cast<std::uint16_t>(in[i]);
}

void attach_parts_tables(const SegmentedImage& image, KernelCamera& camera) {
  const std::size_t w = image.width(), h = image.height(), classes = image.num_classes();
  const std::size_t rows_size = classes * h * (w + 1), columns_size = classes * (h + 1) * w;
  // camera.table is the tables' own (attach_row_tables): writable.
  std::uint16_t* rows = const_cast<std::uint16_t*>(camera.table);
  for (std::size_t k = 0; k < classes; ++k) {
    std::uint16_t* columns = rows + rows_size + k * (h + 1) * w;
    std::uint16_t* squares = rows + rows_size + columns_size + k * (h + 1) * (w + 1);
    std::fill(columns, columns + w, 0);
    std::fill(squares, squares + w + 1, 0);
    for (std::size_t r = 0; r < h; ++r) {
      const std::uint16_t* row = rows + (k * h + r) * (w + 1);
      accumulate_row(row, columns + r * w, squares + r * (w + 1), columns + (r + 1) * w, squares + (r + 1) * (w + 1), w);
    }
  }
  camera.columns_offset = static_cast<std::uint32_t>(rows_size);
  camera.squares_offset = static_cast<std::uint32_t>(rows_size + columns_size);
}

void attach_tables(const SegmentedImage& image, std::vector<std::uint16_t>& tables, KernelCamera& camera) {
  attach_row_tables(image, tables, camera);
  attach_parts_tables(image, camera);
}

}  // namespace dualeye::simd
