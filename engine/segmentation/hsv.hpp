// Hue/saturation/value of a BGR pixel, hue in degrees (0..360), as OpenCV's full-range HSV conversion.
#pragma once

#include <algorithm>
#include <cstdint>

#include "dualeye/marker.hpp"

namespace dualeye {

struct Hsv {
  float h_deg = 0;  // [0, 360); 0 for grey pixels
  float s = 0;      // (max - min) / max, 0 for black
  float v = 0;      // max / 255
};

// Inline and branch-free (selects, no jumps): segment() runs this on every pixel of every frame, and on real images the
// maximum channel changes too often for branches to predict.
inline Hsv bgr_to_hsv(std::uint8_t b, std::uint8_t g, std::uint8_t r) {
  const int v = std::max({b, g, r});
  const int diff = v - std::min({b, g, r});
  // OpenCV's tie-break: red wins over green, green over blue, when two channels share the maximum. A grey pixel
  // takes the red branch with numerator 0, hence hue 0 and saturation 0 without a case of its own.
  const bool r_max = v == r, g_max = !r_max && v == g;
  const int numerator = r_max ? g - b : g_max ? b - r : r - g;
  const float offset = r_max ? 0.0f : g_max ? 120.0f : 240.0f;
  // Divisions rather than OpenCV's multiply by a reciprocal: one correctly rounded operation, so a hue or
  // saturation that is exactly a class bound (20 deg, s = 0.35) lands on it and not one ulp off.
  const float h = static_cast<float>(60 * numerator) / static_cast<float>(std::max(diff, 1)) + offset;
  Hsv hsv;
  // The negative hue nearest 0 is -60/255 deg, so this never reaches 360.
  hsv.h_deg = h < 0 ? h + 360.0f : h;
  hsv.s = static_cast<float>(diff) / static_cast<float>(std::max(v, 1));
  hsv.v = static_cast<float>(v) / 255.0f;
  return hsv;
}

// A hue class's bounds in the precision of the pixel's values: s = 7/20 is 0.35f, which is below the double 0.35
// and would fail sat_min 0.35 in double.
struct ClassBounds {
  float hue_lo = 0, hue_hi = 0, sat_min = 0, val_min = 0;
};

inline ClassBounds bounds_of(const HueClass& cls) {
  return {static_cast<float>(cls.hue_lo_deg), static_cast<float>(cls.hue_hi_deg), static_cast<float>(cls.sat_min),
          static_cast<float>(cls.val_min)};
}

inline bool in_class(const Hsv& hsv, const ClassBounds& c) {
  const bool above_lo = hsv.h_deg >= c.hue_lo, below_hi = hsv.h_deg <= c.hue_hi;
  const bool hue_ok = c.hue_lo <= c.hue_hi ? above_lo && below_hi : above_lo || below_hi;
  return hsv.s >= c.sat_min && hsv.v >= c.val_min && hue_ok;
}

inline bool in_class(const Hsv& hsv, const HueClass& cls) { return in_class(hsv, bounds_of(cls)); }

// The hue range wraps when lo > hi.

}  // namespace dualeye
