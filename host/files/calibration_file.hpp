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

// One camera (`ledtrack --calib`): an OpenCV FileStorage file (YAML, XML or JSON) with the names OpenCV's
// calibration sample writes, camera_matrix (3x3), distortion_coefficients (4, 5, 8, 12 or 14) and the optional
// image_width/image_height (both or neither), or a ROS camera_info YAML (told apart by its distortion_model),
// read by the same readers as the stereo files with the same checks. UsageError naming the file and key. Image
// sizes are 0 when the file has none: check_image_size fills them.
CameraIntrinsics load_mono_calibration(const std::string& path);
void save_mono_calibration(const CameraIntrinsics& camera, const std::string& path);

// check_image_size for one camera: fills an absent size from the frames; UsageError naming `calib_path` and both
// sizes when they differ.
void check_image_size(CameraIntrinsics& camera, const std::string& calib_path, int width_px, int height_px);

}  // namespace dualeye
