// The overlay picture `track --overlay` and `dock --video` both write: left and right side by side, in each view
// the marker's axes at the pose (cv::drawFrameAxes: x red, y green, z blue), the model's sphere outlines dashed
// in the complementary hue of each sphere's class, "L" / "R", and the frame's numbers: frame, time, fitness,
// detected, the position in H (mm) and yaw/pitch/roll (deg, marker_attitude_rpy_deg: 0,0,0 facing squarely).
#pragma once

#include <opencv2/core.hpp>

#include "dualeye/marker.hpp"
#include "dualeye/pose.hpp"
#include "dualeye/tracker.hpp"

namespace dualeye {

struct OverlayFrame {
  long frame = 0;
  double time_s = 0;
  Transform T_cam_marker;  // the pose drawn, left camera frame (mm)
  double fitness = 0;
  bool detected = false;
};

// The picture, 2 x the views' width; `tracker` gives the rig, the marker and the model's projection.
cv::Mat draw_overlay(const cv::Mat& left, const cv::Mat& right, const Tracker& tracker, const OverlayFrame& frame);

// The outline colour of a sphere of class `hue` (BGR): the hue opposite the class's centre, at full saturation and
// value. Opposite, so no outline pixel reads as the sphere's own colour however it lies over it (a red outline
// vanished on the red sphere it matched), and a hue of its own per class, so each outline still says which sphere
// it models, as white or black would not.
cv::Scalar outline_colour(const HueClass& hue);

}  // namespace dualeye
