// What every calibration format must meet once read into dualeye's units: a pinhole camera, a proper rotation, a
// baseline in millimetres, an image size a camera can have. Shared by the OpenCV FileStorage and ROS camera_info
// readers, so both refuse the same rigs.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dualeye/camera.hpp"

namespace dualeye {

// Frames larger than this are no camera's; the bound keeps width x height from overflowing downstream.
inline constexpr int kMaxImageSide = 1 << 15;

// Real stereo rigs have baselines of centimetres to a metre or two. A baseline outside these bounds is a
// calibration in another unit (metres read as millimetres: 0.12 mm; millimetres read as metres: 120 m), which
// would otherwise track nothing, silently.
inline constexpr double kMinBaselineMm = 1;
inline constexpr double kMaxBaselineMm = 5000;

// The camera's fx, fy, cx, cy from a 3x3 camera matrix (its 9 values row-major); nullopt, or what is wrong (a
// focal length not > 0).
std::optional<std::string> set_pinhole(const std::vector<double>& K_row_major, CameraIntrinsics& camera);

// nullopt for a rotation matrix (|R^T R - I| <= 1e-3, det > 0); else what is wrong with it, for the message.
std::optional<std::string> rotation_defect(const Eigen::Matrix3d& R);

// nullopt for a baseline within [kMinBaselineMm, kMaxBaselineMm]; else "baseline 0.12 mm is under 1 mm: <if_short>"
// or "baseline 120000 mm is over 5000 mm: <if_long>", the hints saying what the format's unit slip looks like.
std::optional<std::string> baseline_defect(double baseline_mm, const std::string& if_short, const std::string& if_long);

}  // namespace dualeye
