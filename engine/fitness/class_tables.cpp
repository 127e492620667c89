#include "engine/fitness/class_tables.hpp"

namespace dualeye {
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

}  // namespace

ClassTablesLayout class_tables_layout(int width, int height, int classes) {
  const std::size_t w = width, h = height, k = classes;
  const std::size_t rows_size = k * h * (w + 1), columns_size = k * (h + 1) * w;
  return {rows_size, rows_size + columns_size, rows_size + columns_size + k * (h + 1) * (w + 1)};
}

void write_row_tables(const SegmentedImage& image, int classes, std::uint16_t* out) {
  const ClassTablesLayout layout = class_tables_layout(image.width(), image.height(), classes);
  // The classes' rows are one contiguous array; a prefix never exceeds the width, so 16 bits hold it.
  const std::int32_t* in = image.prefix_row(0, 0);
  for (std::size_t i = 0; i < layout.columns_offset; ++i) out[i] = static_cast<std::uint16_t>(in[i]);
}

void write_parts_tables(int width, int height, int classes, std::uint16_t* out) {
  const std::size_t w = width, h = height;
  const ClassTablesLayout layout = class_tables_layout(width, height, classes);
  for (std::size_t k = 0; k < static_cast<std::size_t>(classes); ++k) {
    std::uint16_t* columns = out + layout.columns_offset + k * (h + 1) * w;
    std::uint16_t* squares = out + layout.squares_offset + k * (h + 1) * (w + 1);
    for (std::size_t c = 0; c < w; ++c) columns[c] = 0;
    for (std::size_t c = 0; c <= w; ++c) squares[c] = 0;
    for (std::size_t r = 0; r < h; ++r) {
      const std::uint16_t* row = out + (k * h + r) * (w + 1);
      accumulate_row(row, columns + r * w, squares + r * (w + 1), columns + (r + 1) * w,
                     squares + (r + 1) * (w + 1), w);
    }
  }
}

void write_class_tables(const SegmentedImage& image, int classes, std::uint16_t* out) {
  write_row_tables(image, classes, out);
  write_parts_tables(image.width(), image.height(), classes, out);
}

}  // namespace dualeye
