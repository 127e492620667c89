#include "engine/segmentation/hsv.hpp"

#include <algorithm>

namespace dualeye {

Hsv bgr_to_hsv(std::uint8_t b, std::uint8_t g, std::uint8_t r) {
  const int v = std::max({b, g, r});
  const int diff = v - std::min({b, g, r});
  Hsv hsv;
  hsv.v = static_cast<float>(v) * (1.0f / 255.0f);
  if (diff == 0) return hsv;  // grey (or black): no hue, no saturation
  hsv.s = static_cast<float>(diff) / static_cast<float>(v);
  // OpenCV's tie-break: red wins over green, green over blue, when two channels share the maximum.
  const float scale = 60.0f / static_cast<float>(diff);
  float h;
  if (v == r) {
    h = static_cast<float>(g - b) * scale;
  } else if (v == g) {
    h = static_cast<float>(b - r) * scale + 120.0f;
  } else {
    h = static_cast<float>(r - g) * scale + 240.0f;
  }
  if (h < 0) h += 360.0f;
  // A tiny negative hue plus 360 can round up to exactly 360 in float; the range is [0, 360).
  hsv.h_deg = h >= 360.0f ? 0.0f : h;
  return hsv;
}

bool in_class(const Hsv& hsv, const HueClass& cls) {
  if (hsv.s < cls.sat_min || hsv.v < cls.val_min) return false;
  const double h = hsv.h_deg;
  if (cls.hue_lo_deg <= cls.hue_hi_deg) return h >= cls.hue_lo_deg && h <= cls.hue_hi_deg;
  return h >= cls.hue_lo_deg || h <= cls.hue_hi_deg;
}

}  // namespace dualeye
