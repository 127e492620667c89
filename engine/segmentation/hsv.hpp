// Hue/saturation/value of a BGR pixel, hue in degrees (0..360), as OpenCV's full-range HSV conversion.
#pragma once

#include <cstdint>

#include "dualeye/marker.hpp"

namespace dualeye {

struct Hsv {
  float h_deg = 0;  // [0, 360); 0 for grey pixels
  float s = 0;      // (max - min) / max, 0 for black
  float v = 0;      // max / 255
};

Hsv bgr_to_hsv(std::uint8_t b, std::uint8_t g, std::uint8_t r);
bool in_class(const Hsv& hsv, const HueClass& cls);  // hue range wraps when lo > hi

}  // namespace dualeye
