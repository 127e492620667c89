// One image row through HSV and the hue classes, vectorised (Highway, dispatched at run time). The arithmetic is
// bgr_to_hsv's and in_class's (hsv.hpp) operation for operation, in float with correctly rounded divisions, so
// every pixel's classes come out as the scalar functions give them (tests/test_segmentation.cpp checks).
#pragma once

#include <cstdint>
#include <vector>

#include "engine/segmentation/hsv.hpp"

namespace dualeye {

// bgr: width pixels of 3 bytes. hits[k * width + col] = 1 when pixel col is in class k, else 0;
// labels[col] = 1 + the first class it is in, 0 for none.
void classify_row(const std::uint8_t* bgr, int width, const std::vector<ClassBounds>& classes, std::uint8_t* hits,
                  std::uint8_t* labels);

}  // namespace dualeye
