#include "engine/fitness/simd/kernel_tables.hpp"

#include <cstddef>
#include <stdexcept>
#include <string>

namespace dualeye::simd {
namespace {

void check_table_width(const SegmentedImage& image) {
  if (image.width() > 65535) {
    throw std::invalid_argument("fitness: simd backend takes frames up to 65535 pixels wide, got " +
                                std::to_string(image.width()));
  }
}

// The entries of the guard before the tables.
std::size_t guard_entries(const SegmentedImage& image) { return kTableGuardRows * (image.width() + 1); }

}  // namespace

void attach_row_tables(const SegmentedImage& image, std::vector<std::uint16_t>& tables, KernelCamera& camera) {
  check_table_width(image);
  const ClassTablesLayout layout = class_tables_layout(image.width(), image.height(), image.num_classes());
  const std::size_t guard = guard_entries(image);
  // Room for the parts' tables too, so that attach_parts_tables does not move these. The guards' contents do not
  // matter: a line past the image looks up one entry twice.
  tables.resize(guard + layout.size + guard);
  camera.table = tables.data() + guard;
  camera.columns_offset = camera.squares_offset = 0;
  write_row_tables(image, image.num_classes(), tables.data() + guard);
}

void attach_parts_tables(const SegmentedImage& image, std::vector<std::uint16_t>& tables, KernelCamera& camera) {
  const ClassTablesLayout layout = class_tables_layout(image.width(), image.height(), image.num_classes());
  write_parts_tables(image.width(), image.height(), image.num_classes(),
                     tables.data() + guard_entries(image));
  camera.columns_offset = static_cast<std::uint32_t>(layout.columns_offset);
  camera.squares_offset = static_cast<std::uint32_t>(layout.squares_offset);
}

void attach_tables(const SegmentedImage& image, std::vector<std::uint16_t>& tables, KernelCamera& camera) {
  attach_row_tables(image, tables, camera);
  attach_parts_tables(image, tables, camera);
}

}  // namespace dualeye::simd
