// A camera's pixels as rays through OpenCV's lens model: what the simulator's renderers share so that each draws
// the distorted image a calibrated camera sees.
#pragma once

#include <opencv2/core.hpp>

#include "dualeye/camera.hpp"

namespace dualeye::sim {

// The 3x3 OpenCV camera matrix.
cv::Mat camera_matrix(const CameraIntrinsics& cam);

// CV_64FC3 (H*S) x (W*S) unit ray directions in the camera frame, one per sub-sample: sub-sample (row, col) sits
// at pixel ((col + 0.5) / S - 0.5, (row + 0.5) / S - 0.5), S x S spread evenly over each pixel, pixel centres at
// integers as in OpenCV. Undistorted by OpenCV's undistortPoints (iterated to 1e-5), independent of projectPoints.
cv::Mat sub_sample_rays(const CameraIntrinsics& cam, int S);

// The largest normalised image radius (x/z, y/z) of the image's corners, undistorted: the lens' field. A point
// farther off the axis is outside the image whatever projectPoints says, whose polynomial may fold back there.
double field_radius(const CameraIntrinsics& cam);

}  // namespace dualeye::sim
