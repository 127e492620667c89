// Paper 004's Algorithm 1 on one camera's frames, every step in its order (docs/led-monocular.md): distortion
// correction, HSV, the white mask, contours, the area, shape and noise filters, colour detection, candidate
// storage, the geometric disposition check, then the estimate by the chosen method, `paper` (distance eqs 1-2,
// coordinates eqs 3-7) or `pnp` (solvePnP on the lights), and the velocities (II.L). One object per stream: it
// keeps the undistortion maps, the noise filter's history, the velocity filter and every per-frame buffer, so
// a frame allocates nearly nothing once the first has sized them.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "dualeye/camera.hpp"
#include "dualeye/pose.hpp"
#include "engine/model/led_marker.hpp"
#include "host/files/led_params.hpp"
#include "host/led/disposition.hpp"
#include "host/led/light_segmentation.hpp"
#include "host/led/noise_filter.hpp"
#include "host/led/undistortion.hpp"
#include "host/led/velocity_filter.hpp"

namespace dualeye::led {

struct LedEstimate {
  bool identified = false;  // the marker was found and a position estimated
  int lights = 0;           // the lights it was estimated from
  // The marker in the camera frame (x right, y down, z forward), mm. `paper`: the translation only (its
  // frames are parallel by assumption: the rotation is the identity and not an estimate); `pnp`: the full pose.
  Transform T_cam_marker;
  bool has_attitude = false;  // pnp
  double range_mm = std::numeric_limits<double>::quiet_NaN();  // paper: L of eq 1; pnp: |t|
  Eigen::Vector3d velocity_mm_s = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());  // filtered
  double reprojection_px = std::numeric_limits<double>::quiet_NaN();  // pnp: RMS over its lights
  Assignment assignment;  // candidate of each light, -1 where none
};

// One frame's blobs through the filters (II.F), in the undistorted image: those measured and those that passed
// each filter in turn.
struct LedStages {
  std::vector<Blob> contours, area, shape, noise;
};

class LedPipeline {
 public:
  // `camera`: the calibration with the frames' size set (check_image_size). std::invalid_argument naming the
  // key when the params are out of range.
  LedPipeline(const CameraIntrinsics& camera, LedMarker marker, const LedParams& params);

  // One frame, 8-bit BGR of the calibration's size; `time_s` from the source's clock, for the velocities.
  LedEstimate process(const cv::Mat& bgr, double time_s);

  // This frame's candidates (after every filter, in the undistorted image), for inspection and tests.
  const std::vector<LedCandidate>& candidates() const { return candidates_; }
  const cv::Mat& undistorted() const { return undistorted_; }
  // This frame's white mask and its blobs step by step, for the diagnostics (where a light is lost).
  const cv::Mat& white() const { return mask_; }
  const LedStages& stages() const { return stages_; }

 private:
  void detect(const cv::Mat& bgr);
  LedEstimate estimate();

  CameraIntrinsics camera_;
  LedMarker marker_;
  LedParams params_;
  Relations relations_;
  Undistortion undistortion_;
  NoiseFilter noise_;
  VelocityFilter velocity_;
  // Per-frame buffers, kept across frames.
  cv::Mat undistorted_, hsv_, mask_;
  std::vector<Contour> contours_;
  LedStages stages_;
  std::vector<LedCandidate> candidates_;
};

}  // namespace dualeye::led
