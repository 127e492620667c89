// Paper 004's position estimate (sections II.J-K, eqs 1-7) from the identified lights, as printed but for two
// points said where they are (docs/led-monocular.md, "Deviations"):
// - eq 7 prints z = cos(beta) L, which would put z near L whatever the marker's height; z = sin(beta) L is the
//   vertical offset, as eq 6 gives the lateral one with sin(alpha);
// - "the center of the detected marker" is taken as the mean image position of the identified lights, and the
//   estimate is moved from that centroid to the marker origin by the centroid's marker-frame offset, which is a
//   camera-frame offset too under the paper's own assumption that the two frames are parallel.
// The paper's frame has x forward, y lateral (right) and z vertical (down); the camera frame (x right, y down, z
// forward) holds the same point as (y, z, x).
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "dualeye/camera.hpp"
#include "engine/model/led_marker.hpp"
#include "host/led/disposition.hpp"

namespace dualeye::led {

// The BlueROV2 camera's Sony IMX322 sensor height, the paper's s (section IV.A). It cancels out of eq 2 (see
// pair_distance_mm) and is kept to write the equation in the paper's terms.
inline constexpr double kPaperSensorHeightMm = 8.75;

// Eq 2 for one pair: l_i = f d_i k_i / s, with f = f_px s / H the focal length in mm, k_i = H / p_i the frame
// height over the pair's pixel length, s the sensor height; that is f_px d_i / p_i. mm.
double pair_distance_mm(double f_px, double frame_height_px, double pair_length_mm, double pair_length_px);

// Eq 1: the mean of the pairs' distances.
double mean_distance_mm(const std::vector<double>& distances_mm);

// Eqs 3-4: alpha = p_x FOV_x / (2 c_x), beta = p_y FOV_y / (2 c_y), radians, with p the marker centre's offset
// from the image centre (px), FOV the full field of view and c the half-size of the frame (px): 2 c_x = width.
struct MarkerAngles {
  double alpha_rad = 0, beta_rad = 0;
};
MarkerAngles marker_angles(const cv::Point2d& offset_px, double fov_x_rad, double fov_y_rad, double width_px,
                           double height_px);

// The calibration's field of view, radians: 2 atan(width / (2 fx)) across, 2 atan(height / (2 fy)) down.
double fov_x_rad(const CameraIntrinsics& camera);
double fov_y_rad(const CameraIntrinsics& camera);

// Eqs 5-7 in the paper's frame: x = cos(alpha) L, y = sin(alpha) L, z = sin(beta) L (eq 7 corrected, above).
Eigen::Vector3d paper_coordinates(double distance_mm, const MarkerAngles& angles);
// The paper's (x forward, y right, z down) as the camera frame's (x right, y down, z forward).
Eigen::Vector3d camera_from_paper(const Eigen::Vector3d& paper);

struct PaperEstimate {
  Eigen::Vector3d marker_origin_cam_mm = Eigen::Vector3d::Zero();  // the marker origin in the camera frame, mm
  double distance_mm = 0;                                          // L of eq 1
};

// The whole estimate from an assignment with at least one identified pair. `camera` is the undistorted image's
// (the calibration's K): the image centre is its principal point (c_x, c_y), so a marker on the optical axis
// has alpha = beta = 0 also when the principal point is off the frame's centre; f_px is fy, the focal length
// along the frame height that k_i is measured against.
PaperEstimate estimate_paper(const LedMarker& marker, const CameraIntrinsics& camera,
                             const std::vector<LedCandidate>& candidates, const Assignment& assignment);

}  // namespace dualeye::led
