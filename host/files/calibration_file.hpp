// Stereo calibration files: the loader include/dualeye/files.hpp makes public (OpenCV FileStorage form: M1 D1 M2
// D2 R T, K1/K2 for M1/M2, optional image_width/image_height; one file or two joined by a comma; or a ROS
// camera_info pair, which host/files/ros_camera_info reads), and the writer.
#pragma once

#include <string>

#include "dualeye/camera.hpp"
#include "dualeye/files.hpp"

namespace dualeye {

// Writes all keys into one file (the layout `render` produces and `track --calib` reads).
void save_calibration(const StereoRig& rig, const std::string& path);

}  // namespace dualeye
