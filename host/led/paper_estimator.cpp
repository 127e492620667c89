#include "host/led/paper_estimator.hpp"

#include <cmath>
#include <numeric>

namespace dualeye::led {

double pair_distance_mm(double f_px, double frame_height_px, double pair_length_mm, double pair_length_px) {
  const double s = kPaperSensorHeightMm;
  const double f_mm = f_px * s / frame_height_px;  // the focal length in the sensor's unit
  const double k = frame_height_px / pair_length_px;
  // f_mm d k / s = (f_px s / H) d (H / p) / s = f_px d / p: the pinhole depth of a pair seen square-on.
  return f_mm * pair_length_mm * k / s;
}

double mean_distance_mm(const std::vector<double>& distances_mm) {
  return std::accumulate(distances_mm.begin(), distances_mm.end(), 0.0) / static_cast<double>(distances_mm.size());
}

MarkerAngles marker_angles(const cv::Point2d& offset_px, double fov_x_rad, double fov_y_rad, double width_px,
                           double height_px) {
  const double cx = width_px / 2, cy = height_px / 2;  // the paper's c_x, c_y: the frame's centre
  return {offset_px.x * fov_x_rad / (2 * cx), offset_px.y * fov_y_rad / (2 * cy)};
}

double fov_x_rad(const CameraIntrinsics& camera) { return 2 * std::atan(camera.width_px / (2 * camera.fx_px)); }
double fov_y_rad(const CameraIntrinsics& camera) { return 2 * std::atan(camera.height_px / (2 * camera.fy_px)); }

Eigen::Vector3d paper_coordinates(double distance_mm, const MarkerAngles& angles) {
  return {std::cos(angles.alpha_rad) * distance_mm, std::sin(angles.alpha_rad) * distance_mm,
          std::sin(angles.beta_rad) * distance_mm};
}

Eigen::Vector3d camera_from_paper(const Eigen::Vector3d& paper) { return {paper.y(), paper.z(), paper.x()}; }

PaperEstimate estimate_paper(const LedMarker& marker, const CameraIntrinsics& camera,
                             const std::vector<LedCandidate>& candidates, const Assignment& assignment) {
  std::vector<double> distances;
  for (const int p : identified_pairs(marker, assignment)) {
    const auto [i, j] = marker.pairs[p];
    const double pixels = cv::norm(candidates[assignment[i]].blob.centre_px - candidates[assignment[j]].blob.centre_px);
    distances.push_back(pair_distance_mm(camera.fy_px, camera.height_px, marker.pair_length_mm(p), pixels));
  }
  PaperEstimate estimate;
  estimate.distance_mm = mean_distance_mm(distances);
  const cv::Point2d offset = image_centroid(candidates, assignment) - cv::Point2d(camera.cx_px, camera.cy_px);
  const MarkerAngles angles =
      marker_angles(offset, fov_x_rad(camera), fov_y_rad(camera), camera.width_px, camera.height_px);
  Eigen::Vector3d centroid_marker = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < assignment.size(); ++i)
    if (assignment[i] >= 0) centroid_marker += marker.leds[i].position_mm;
  centroid_marker /= assigned_lights(assignment);
  // Frames parallel (the paper's assumption): the centroid's offset in the marker frame is its offset in the
  // camera frame, so the origin is the centroid's position less that offset.
  estimate.marker_origin_cam_mm = camera_from_paper(paper_coordinates(estimate.distance_mm, angles)) - centroid_marker;
  return estimate;
}

}  // namespace dualeye::led
