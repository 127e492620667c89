// The second estimator, the future work paper 004 names: the marker's full pose T_cam_marker from the identified
// lights by cv::solvePnP. The pair assignment is not taken from the paper's check: every assignment of
// candidates to lights of their colour that keeps the disposition relations (host/led/disposition.hpp, the
// cheap pruning) and has at least 4 lights is solved, and the geometry decides. A planar marker (all lights in
// one plane, the default's) is solved by IPPE, whose two solutions (the plane's two-fold ambiguity) are both
// refined and scored; any other by SQPnP. Each solution is refined by Levenberg-Marquardt
// (cv::solvePnPRefineLM). Among the solutions within pnp_max_reprojection_px RMS and in front of the camera,
// the one with the most lights wins, then the least RMS: with noise a subset of the true lights always fits a
// little better than all of them, and the full set is the better estimate.
// Three lights with the previous pose as the initial guess is not attempted: three points fix a pose only up to
// P3P's up to four solutions, and the guess would choose among them unseen.
#pragma once

#include <limits>
#include <optional>
#include <vector>

#include "dualeye/camera.hpp"
#include "dualeye/pose.hpp"
#include "engine/model/led_marker.hpp"
#include "host/files/led_params.hpp"
#include "host/led/disposition.hpp"

namespace dualeye::led {

inline constexpr int kMinPnpLights = 4;

struct PnpSolution {
  Transform T_cam_marker;  // marker frame into the camera frame, mm
  double rms_px = std::numeric_limits<double>::infinity();  // reprojection RMS over the assigned lights, px
};

// One assignment solved: the best of its solutions in front of the camera (every light at z > 0); nullopt when
// none is. `camera` is the undistorted image's (the calibration's K, no distortion).
std::optional<PnpSolution> solve_assignment(const LedMarker& marker, const CameraIntrinsics& camera,
                                            const std::vector<LedCandidate>& candidates, const Assignment& assignment);

struct PnpEstimate {
  bool found = false;
  PnpSolution solution;
  Assignment assignment;  // the lights solved with
};

PnpEstimate estimate_pnp(const LedMarker& marker, const Relations& relations, const CameraIntrinsics& camera,
                         const std::vector<LedCandidate>& candidates, const LedParams& params);

}  // namespace dualeye::led
