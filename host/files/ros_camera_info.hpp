// A stereo rig from a pair of ROS camera_calibration files (sensor_msgs/CameraInfo as YAML: image_width,
// image_height, camera_name, camera_matrix, distortion_model, distortion_coefficients, rectification_matrix,
// projection_matrix), the left camera's then the right's. ROS calibrations are in metres (REP 103); the rig
// returned is in dualeye's millimetres.
#pragma once

#include <yaml-cpp/yaml.h>

#include "dualeye/camera.hpp"
#include "host/files/yaml_field.hpp"

namespace dualeye {

// A file is a camera_info when it has the keys only that format has; the name says nothing.
bool is_ros_camera_info(const YAML::Node& document);

// One camera's intrinsics and image size from its camera_matrix, distortion_model, distortion_coefficients and
// image_width/height; UsageError naming the file and key. The pair reader below reads each camera with it.
CameraIntrinsics read_ros_camera(const YamlField& file);

// The rig the pair describes: each camera's intrinsics and image size from its own camera_matrix,
// distortion_coefficients and image_width/height (the raw camera, which the tracker projects into), the
// extrinsics from the rectification matrices and the right camera's projection matrix. UsageError naming the file
// and key for anything missing, malformed, of an unknown distortion model, a pair that looks swapped, or a
// baseline outside rig_checks' bounds (a P in millimetres). T_H_cam is left at its default.
StereoRig read_ros_stereo_pair(const YamlField& left, const YamlField& right);

}  // namespace dualeye
