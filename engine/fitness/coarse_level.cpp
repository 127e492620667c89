#include "engine/fitness/coarse_level.hpp"

#include <stdexcept>
#include <string>

namespace dualeye {

CameraIntrinsics coarse_intrinsics(const CameraIntrinsics& fine, int factor) {
  if (factor < 1) throw std::invalid_argument("coarse level: factor must be >= 1, got " + std::to_string(factor));
  if (fine.width_px < factor || fine.height_px < factor)
    throw std::invalid_argument("coarse level: a " + std::to_string(fine.width_px) + "x" +
                                std::to_string(fine.height_px) + " image has no whole pixel at factor " +
                                std::to_string(factor));
  const double s = factor, half = (s - 1) / 2;
  CameraIntrinsics c = fine;
  c.width_px = fine.width_px / factor;
  c.height_px = fine.height_px / factor;
  c.fx_px = fine.fx_px / s;
  c.fy_px = fine.fy_px / s;
  c.cx_px = (fine.cx_px - half) / s;
  c.cy_px = (fine.cy_px - half) / s;
  return c;
}

StereoRig coarse_rig(const StereoRig& fine, int factor) {
  StereoRig c = fine;
  c.left = coarse_intrinsics(fine.left, factor);
  c.right = coarse_intrinsics(fine.right, factor);
  return c;
}

void downsample_into(const SegmentedImage& fine, int factor, SegmentedImage& coarse) {
  if (factor < 1) throw std::invalid_argument("coarse level: factor must be >= 1, got " + std::to_string(factor));
  const int width = fine.width() / factor, height = fine.height() / factor, classes = fine.num_classes();
  coarse.reshape(width, height, classes);
  const int half = (factor * factor + 1) / 2;  // at least half of the fine pixels, rounded up
  for (int row = 0; row < height; ++row) {
    std::uint8_t* labels = coarse.labels().data() + static_cast<std::size_t>(row) * width;
    for (int k = 0; k < classes; ++k) {
      std::int32_t* prefix = coarse.prefix_row(k, row);
      for (int col = 0; col < width; ++col) {
        int count = 0;
        for (int r = row * factor; r < (row + 1) * factor; ++r) {
          const std::int32_t* p = fine.prefix_row(k, r);
          count += p[(col + 1) * factor] - p[col * factor];
        }
        const bool in = count >= half;
        prefix[col + 1] = prefix[col] + in;
        if (in && labels[col] == 0) labels[col] = static_cast<std::uint8_t>(k + 1);
      }
    }
  }
}

}  // namespace dualeye
