#include "host/files/rig_checks.hpp"

#include <sstream>

#include <Eigen/LU>

namespace dualeye {
namespace {

// Enough digits to tell 0.12 from 0.00012, few enough to read.
std::string short_number(double x) {
  std::ostringstream text;
  text.precision(6);
  text << x;
  return text.str();
}

}  // namespace

std::optional<std::string> set_pinhole(const std::vector<double>& K_row_major, CameraIntrinsics& camera) {
  camera.fx_px = K_row_major.at(0);
  camera.fy_px = K_row_major.at(4);
  camera.cx_px = K_row_major.at(2);
  camera.cy_px = K_row_major.at(5);
  if (camera.fx_px > 0 && camera.fy_px > 0) return std::nullopt;
  return "focal lengths must be > 0, got fx " + std::to_string(camera.fx_px) + ", fy " + std::to_string(camera.fy_px);
}

std::optional<std::string> rotation_defect(const Eigen::Matrix3d& R) {
  const double error = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (error <= 1e-3 && R.determinant() > 0) return std::nullopt;
  const std::string det = std::to_string(R.determinant());
  return "not a rotation matrix (|R^T R - I| = " + std::to_string(error) + ", det = " + det + ")";
}

std::optional<std::string> baseline_defect(double baseline_mm, const std::string& if_short,
                                           const std::string& if_long) {
  const std::string baseline = "baseline " + short_number(baseline_mm) + " mm is ";
  if (baseline_mm < kMinBaselineMm) return baseline + "under " + short_number(kMinBaselineMm) + " mm: " + if_short;
  if (baseline_mm > kMaxBaselineMm) return baseline + "over " + short_number(kMaxBaselineMm) + " mm: " + if_long;
  return std::nullopt;
}

}  // namespace dualeye
