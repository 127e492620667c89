// What the LED pipeline's steps hand each other: a contour measured (Blob) and, once its colour is known, a
// candidate light (paper 004, section II.H: "the coordinates in the frame and the detected color").
#pragma once

#include <opencv2/core.hpp>

#include "engine/model/led_marker.hpp"

namespace dualeye::led {

// One white contour, in the undistorted image (px; x right, y down).
struct Blob {
  cv::Point2d centre_px;  // the contour's centroid (its moments), where the light is
  double radius_px = 0;   // its pixels' minimum enclosing circle's (their centres' circle, grown by half a pixel)
  double area_px = 0;     // its pixels, holes included (the region the outer contour bounds)
};

struct LedCandidate {
  Blob blob;
  LedColour colour = LedColour::red;
};

}  // namespace dualeye::led
