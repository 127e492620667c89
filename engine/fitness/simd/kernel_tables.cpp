#include "engine/fitness/simd/kernel_tables.hpp"

#include <cstddef>
#include <stdexcept>
#include <string>

namespace dualeye::simd {

void check_table_width(const SegmentedImage& image) {
  if (image.width() > 65535) {
    throw std::invalid_argument("fitness: simd backend takes frames up to 65535 pixels wide, got " +
                                std::to_string(image.width()));
  }
}

void attach_tables(const SegmentedImage& image, std::vector<std::uint16_t>& tables, KernelCamera& camera) {
  check_table_width(image);
  const ClassTablesLayout layout = class_tables_layout(image.width(), image.height(), image.num_classes());
  const std::size_t guard = kTableGuardRows * (image.width() + 1);
  tables.assign(guard + layout.size + guard, 0);
  camera.table = tables.data() + guard;
  camera.columns_offset = static_cast<std::uint32_t>(layout.columns_offset);
  camera.squares_offset = static_cast<std::uint32_t>(layout.squares_offset);
  write_class_tables(image, image.num_classes(), tables.data() + guard);
}

}  // namespace dualeye::simd
