#include "host/led/led_pipeline.hpp"

#include <utility>

#include "host/led/paper_estimator.hpp"
#include "host/led/pnp_estimator.hpp"

namespace dualeye::led {
namespace {

const LedParams& validated(const LedParams& params) {
  validate(params);
  return params;
}

}  // namespace

LedPipeline::LedPipeline(const CameraIntrinsics& camera, LedMarker marker, const LedParams& params)
    : camera_(camera), marker_(std::move(marker)), params_(validated(params)),
      relations_(disposition_relations(marker_, params.relation_tolerance_mm, params.relation_min_angle_deg)),
      undistortion_(camera),
      noise_(params), velocity_(params.velocity_time_constant_s) {}

void LedPipeline::detect(const cv::Mat& bgr) {
  undistortion_.apply(bgr, undistorted_);
  to_hsv(undistorted_, hsv_);
  white_mask(hsv_, params_, mask_);
  find_contours(mask_, contours_);
  stages_.contours.clear();
  stages_.area.clear();
  stages_.shape.clear();
  for (const Contour& contour : contours_) {
    const Blob blob = measure(contour);
    stages_.contours.push_back(blob);
    if (!passes_area(blob, params_)) continue;
    stages_.area.push_back(blob);
    if (passes_shape(blob, params_)) stages_.shape.push_back(blob);
  }
  stages_.noise = stages_.shape;
  noise_.apply(stages_.noise);
  candidates_.clear();
  for (const Blob& blob : stages_.noise)
    if (const auto colour = predominant_colour(colour_counts(hsv_, blob, params_), params_))
      candidates_.push_back({blob, *colour});
}

LedEstimate LedPipeline::estimate() {
  LedEstimate out;
  if (params_.method == kPnpMethod) {
    const PnpEstimate pnp = estimate_pnp(marker_, relations_, camera_, candidates_, params_);
    if (!pnp.found) return out;
    out.T_cam_marker = pnp.solution.T_cam_marker;
    out.has_attitude = true;
    out.reprojection_px = pnp.solution.rms_px;
    out.range_mm = out.T_cam_marker.translation_mm.norm();
    out.assignment = pnp.assignment;
  } else {
    out.assignment = identify(marker_, relations_, candidates_, params_.max_assignments);
    if (assigned_lights(out.assignment) == 0) return out;
    const PaperEstimate paper = estimate_paper(marker_, camera_, candidates_, out.assignment);
    out.T_cam_marker.translation_mm = paper.marker_origin_cam_mm;
    out.range_mm = paper.distance_mm;
  }
  out.identified = true;
  out.lights = assigned_lights(out.assignment);
  return out;
}

LedEstimate LedPipeline::process(const cv::Mat& bgr, double time_s) {
  detect(bgr);
  LedEstimate out = estimate();
  if (out.identified) out.velocity_mm_s = velocity_.update(time_s, out.T_cam_marker.translation_mm);
  return out;
}

}  // namespace dualeye::led
