#include "host/analysis/led_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>

#include "dualeye/camera.hpp"
#include "host/led/led_pipeline.hpp"
#include "host/led/undistortion.hpp"

namespace dualeye::analysis {
namespace {

bool near_blob(const cv::Point2d& p, const std::vector<led::Blob>& blobs) {
  return std::any_of(blobs.begin(), blobs.end(),
                     [&](const led::Blob& b) { return cv::norm(b.centre_px - p) < kLedMatchPx; });
}

// Any mask pixel within 2 px of p: the core's pixels lie round its centre.
bool in_mask(const cv::Point2d& p, const cv::Mat& mask) {
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      const int x = static_cast<int>(std::lround(p.x)) + dx, y = static_cast<int>(std::lround(p.y)) + dy;
      if (x >= 0 && y >= 0 && x < mask.cols && y < mask.rows && mask.at<uchar>(y, x) != 0) return true;
    }
  return false;
}

// Light i's steps: whether it is found after each, on this frame's pipeline state.
std::array<bool, kLedSteps> light_steps(const led::LedPipeline& pipeline, const led::LedEstimate& estimate,
                                        const led::LedMarker& marker, std::size_t i, const cv::Point2d& p) {
  const led::LedStages& st = pipeline.stages();
  const auto& candidates = pipeline.candidates();
  bool colour = false;
  for (const led::LedCandidate& c : candidates)
    colour = colour || (cv::norm(c.blob.centre_px - p) < kLedMatchPx && c.colour == marker.leds[i].colour);
  const int assigned = estimate.identified ? estimate.assignment[i] : -1;
  const bool disposition = assigned >= 0 && cv::norm(candidates[assigned].blob.centre_px - p) < kLedMatchPx;
  return {in_mask(p, pipeline.white()),
          near_blob(p, st.contours),
          near_blob(p, st.area),
          near_blob(p, st.shape),
          near_blob(p, st.noise),
          colour,
          disposition};
}

}  // namespace

const char* led_step_name(LedStep step) {
  static constexpr const char* kNames[kLedSteps] = {"white mask", "contours", "area",       "shape",
                                                    "noise",      "colour",   "disposition"};
  return kNames[static_cast<int>(step)];
}

std::vector<std::vector<LedFrameScore>> evaluate_led_sequence(const sim::LedSequence& sequence,
                                                              std::span<const led::LedParams> params,
                                                              std::uint64_t seed) {
  const sim::LedScene& scene = sequence.condition().scene;
  const CameraIntrinsics& camera = scene.camera;
  std::vector<led::LedPipeline> pipelines;
  for (const led::LedParams& p : params) pipelines.emplace_back(camera, scene.marker, p);
  const cv::Mat K = led::camera_matrix_of(camera);
  std::vector<std::vector<LedFrameScore>> out(params.size());
  for (int k = 0; k < sequence.frames(); ++k) {
    const sim::LedFrame frame = sequence.frame(k);
    const cv::Mat image = sequence.render(k, seed);
    // The truth's pixels are the distorted image's; the pipeline works in the undistorted one of the same K.
    std::vector<cv::Point2d> distorted, pixels;
    for (const sim::LedLightTruth& l : frame.truth.lights) distorted.emplace_back(l.pixel.x(), l.pixel.y());
    cv::undistortPoints(distorted, pixels, K, camera.distortion, cv::noArray(), K);
    const Transform& T = frame.view.T_cam_marker;
    for (std::size_t m = 0; m < pipelines.size(); ++m) {
      const led::LedEstimate e = pipelines[m].process(image, frame.view.time_s);
      LedFrameScore s;
      s.frame = k;
      s.marker_in_view = frame.truth.marker_in_view;
      s.marker_complete = frame.truth.marker_complete;
      s.range_mm = T.translation_mm.norm();
      s.yaw_deg = marker_attitude_rpy_deg(default_T_H_cam().rotation * T.rotation).yaw_deg;
      s.identified = e.identified;
      if (e.identified) s.error_mm = (e.T_cam_marker.translation_mm - T.translation_mm).norm();
      s.lights_in_view = frame.truth.lights_in_view;
      for (std::size_t i = 0; i < frame.truth.lights.size(); ++i) {
        if (!frame.truth.lights[i].in_view || !frame.truth.lights[i].lit) continue;
        const auto found = light_steps(pipelines[m], e, scene.marker, i, pixels[i]);
        for (int step = 0; step < kLedSteps; ++step) s.surviving[step] += found[step] ? 1 : 0;
      }
      out[m].push_back(s);
    }
  }
  return out;
}

LedSummary summarise(const std::vector<LedFrameScore>& scores, const std::function<bool(const LedFrameScore&)>& in) {
  LedSummary s;
  std::vector<double> errors, relative;
  for (const LedFrameScore& f : scores) {
    if (!in(f)) continue;
    if (!f.marker_in_view) {
      ++s.without;
      s.false_poses += f.identified ? 1 : 0;
    }
    if (!f.marker_complete) continue;
    ++s.complete;
    if (!f.identified) continue;
    ++s.identified;
    errors.push_back(f.error_mm);
    relative.push_back(100 * f.error_mm / f.range_mm);
  }
  const auto median = [](std::vector<double>& v) {
    if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  s.median_error_mm = median(errors);
  s.median_error_pct = median(relative);
  return s;
}

std::function<bool(const LedFrameScore&)> range_band(double lo_mm, double hi_mm) {
  return [=](const LedFrameScore& f) { return f.range_mm >= lo_mm && f.range_mm < hi_mm; };
}

std::function<bool(const LedFrameScore&)> yaw_band(double lo_deg, double hi_deg) {
  return [=](const LedFrameScore& f) { return std::abs(f.yaw_deg) >= lo_deg && std::abs(f.yaw_deg) < hi_deg; };
}

}  // namespace dualeye::analysis
