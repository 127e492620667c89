// A non-owning view of an 8-bit BGR image (OpenCV's channel order), rows `stride_bytes` apart.
#pragma once

#include <cstddef>
#include <cstdint>

namespace dualeye {

struct ImageViewBGR {
  const std::uint8_t* data = nullptr;  // not owned; must outlive the call it is passed to
  int width_px = 0, height_px = 0;
  std::ptrdiff_t stride_bytes = 0;

  const std::uint8_t* pixel(int col, int row) const { return data + row * stride_bytes + 3 * col; }
};

}  // namespace dualeye
