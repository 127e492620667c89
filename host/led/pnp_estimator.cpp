#include "host/led/pnp_estimator.hpp"

#include <cmath>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <opencv2/calib3d.hpp>

#include "host/led/undistortion.hpp"

namespace dualeye::led {
namespace {

// All lights within this of one plane, relative to the marker's extent: the marker is planar for IPPE.
constexpr double kPlanarRatio = 1e-6;

bool planar(const std::vector<cv::Point3d>& points) {
  Eigen::MatrixXd centred(points.size(), 3);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const cv::Point3d& p : points) mean += Eigen::Vector3d(p.x, p.y, p.z);
  mean /= static_cast<double>(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    centred.row(static_cast<Eigen::Index>(i)) = Eigen::Vector3d(points[i].x, points[i].y, points[i].z) - mean;
  const Eigen::Vector3d s = Eigen::JacobiSVD<Eigen::MatrixXd>(centred).singularValues();
  return s(2) <= kPlanarRatio * s(0);
}

Transform transform_of(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Mat R_cv;
  cv::Rodrigues(rvec, R_cv);
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = R_cv.at<double>(r, c);
  Transform T;
  T.rotation = canonical(Eigen::Quaterniond(R));
  T.translation_mm = {tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2)};
  return T;
}

double rms_of(const std::vector<cv::Point3d>& object, const std::vector<cv::Point2d>& image, const cv::Mat& rvec,
              const cv::Mat& tvec, const cv::Mat& K) {
  std::vector<cv::Point2d> projected;
  cv::projectPoints(object, rvec, tvec, K, cv::noArray(), projected);
  double sum = 0;
  for (std::size_t i = 0; i < image.size(); ++i) {
    const cv::Point2d d = projected[i] - image[i];
    sum += d.dot(d);
  }
  return std::sqrt(sum / static_cast<double>(image.size()));
}

bool in_front(const Transform& T, const std::vector<cv::Point3d>& object) {
  for (const cv::Point3d& p : object)
    if (!(T.apply({p.x, p.y, p.z}).z() > 0)) return false;
  return true;
}

}  // namespace

std::optional<PnpSolution> solve_assignment(const LedMarker& marker, const CameraIntrinsics& camera,
                                            const std::vector<LedCandidate>& candidates, const Assignment& assignment) {
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (std::size_t i = 0; i < assignment.size(); ++i)
    if (assignment[i] >= 0) {
      const Eigen::Vector3d& p = marker.leds[i].position_mm;
      object.emplace_back(p.x(), p.y(), p.z());
      image.push_back(candidates[assignment[i]].blob.centre_px);
    }
  if (object.size() < static_cast<std::size_t>(kMinPnpLights)) return std::nullopt;
  const cv::Mat K = camera_matrix_of(camera);
  std::vector<cv::Mat> rvecs, tvecs;
  try {
    cv::solvePnPGeneric(object, image, K, cv::noArray(), rvecs, tvecs, false,
                        planar(object) ? cv::SOLVEPNP_IPPE : cv::SOLVEPNP_SQPNP);
  } catch (const cv::Exception&) {
    return std::nullopt;  // a degenerate configuration (lights in a line): no pose from these lights
  }
  std::optional<PnpSolution> best;
  for (std::size_t s = 0; s < rvecs.size(); ++s) {
    cv::Mat rvec = rvecs[s], tvec = tvecs[s];
    cv::solvePnPRefineLM(object, image, K, cv::noArray(), rvec, tvec);
    const Transform T = transform_of(rvec, tvec);
    if (!in_front(T, object)) continue;
    const double rms = rms_of(object, image, rvec, tvec, K);
    if (!best || rms < best->rms_px) best = PnpSolution{T, rms};
  }
  return best;
}

PnpEstimate estimate_pnp(const LedMarker& marker, const Relations& relations, const CameraIntrinsics& camera,
                         const std::vector<LedCandidate>& candidates, const LedParams& params) {
  PnpEstimate best;
  int best_lights = 0;
  for_each_assignment(marker, relations, candidates, kMinPnpLights, params.max_assignments,
                      [&](const Assignment& a) {
                        const int lights = assigned_lights(a);
                        if (lights < best_lights) return;
                        const auto solution = solve_assignment(marker, camera, candidates, a);
                        if (!solution || solution->rms_px > params.pnp_max_reprojection_px) return;
                        if (lights > best_lights || solution->rms_px < best.solution.rms_px) {
                          best = {true, *solution, a};
                          best_lights = lights;
                        }
                      });
  return best;
}

}  // namespace dualeye::led
