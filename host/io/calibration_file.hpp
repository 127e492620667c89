// Stereo calibration in OpenCV FileStorage form (YAML, XML or JSON): M1 D1 M2 D2 R T, K1/K2 for M1/M2,
// optional image_width/image_height; one file or two joined by a comma (intrinsics.yml,extrinsics.yml).
#pragma once

#include <string>

#include "dualeye/camera.hpp"

namespace dualeye {

// Throws UsageError naming the file and key: missing key, wrong shape, non-finite value, bad distortion length.
// Image sizes are 0 when the file has none; check_image_size fills or checks them against the frames.
// T_H_cam is left at default_T_H_cam().
StereoRig load_calibration(const std::string& paths);
// Writes all keys into one file (the layout `render` produces and `track --calib` reads).
void save_calibration(const StereoRig& rig, const std::string& path);

// Sets the rig's image size from the frames when the file gave none; UsageError (exit 2) naming the
// calibration when the file's size differs from the frames'.
void check_image_size(StereoRig& rig, const std::string& calib_paths, int width_px, int height_px);

}  // namespace dualeye
