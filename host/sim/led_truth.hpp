// The truth of one LED frame: where each marker light projects in the image (through the distorted lens, as in the
// image) and whether it can be seen there, which the rendered frame is checked against.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "host/sim/led_scene.hpp"

namespace dualeye::sim {

struct LedLightTruth {
  std::string name;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // the light's centre, distorted pixel (OpenCV's projectPoints)
  // In front of the camera, inside the lens' field and inside the image (pixel centres at integers, so the image
  // spans -0.5 .. width - 0.5).
  bool in_view = false;
  bool lit = false;  // switched on and facing the camera (its emission toward the camera above 0)
};

struct LedTruth {
  std::vector<LedLightTruth> lights;  // in the marker's order
  int lights_in_view = 0;             // lights both in view and lit
  bool marker_in_view = false;        // at least one light in view and lit: the marker is in the frame at all
  bool marker_complete = false;       // every light in view and lit
};

LedTruth led_truth(const LedScene& scene, const LedView& view);

}  // namespace dualeye::sim
