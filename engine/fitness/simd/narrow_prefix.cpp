#include "engine/fitness/simd/narrow_prefix.hpp"

#include <stdexcept>
#include <string>

namespace dualeye::simd {

void narrow_prefix(const SegmentedImage& image, std::vector<std::uint16_t>& out) {
  if (image.width() > 65535) {
    throw std::invalid_argument("fitness: simd backend takes frames up to 65535 pixels wide, got " +
                                std::to_string(image.width()));
  }
  const std::size_t size = static_cast<std::size_t>(image.num_classes()) * image.height() * (image.width() + 1);
  out.resize(size);
  if (size == 0) return;
  // The classes' rows are one contiguous array.
  const std::int32_t* in = image.prefix_row(0, 0);
  for (std::size_t i = 0; i < size; ++i) out[i] = static_cast<std::uint16_t>(in[i]);
}

}  // namespace dualeye::simd
