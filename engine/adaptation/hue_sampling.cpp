#include "engine/adaptation/hue_sampling.hpp"

#include <algorithm>
#include <cmath>

namespace dualeye {

SphereSamples sample_sphere(const ImageViewBGR& image, const Circle& circle, double core_scale, double r_inner_scale,
                            double ring_scale) {
  SphereSamples out;
  const double r_core2 = std::pow(core_scale * circle.r_px, 2), r_in2 = std::pow(r_inner_scale * circle.r_px, 2);
  const double r_out = ring_scale * circle.r_px, r_out2 = r_out * r_out;
  const int row0 = std::max(0, static_cast<int>(std::ceil(circle.cy_px - r_out)));
  const int row1 = std::min(image.height_px - 1, static_cast<int>(std::floor(circle.cy_px + r_out)));
  const int col0 = std::max(0, static_cast<int>(std::ceil(circle.cx_px - r_out)));
  const int col1 = std::min(image.width_px - 1, static_cast<int>(std::floor(circle.cx_px + r_out)));
  for (int row = row0; row <= row1; ++row)
    for (int col = col0; col <= col1; ++col) {
      const double d2 = std::pow(col - circle.cx_px, 2) + std::pow(row - circle.cy_px, 2);
      if (d2 > r_out2 || (d2 > r_core2 && d2 <= r_in2)) continue;
      const std::uint8_t* p = image.pixel(col, row);
      (d2 <= r_core2 ? out.core : out.ring).push_back(bgr_to_hsv(p[0], p[1], p[2]));
    }
  return out;
}

}  // namespace dualeye
