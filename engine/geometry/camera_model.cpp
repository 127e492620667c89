#include "engine/geometry/camera_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace dualeye {
namespace {

// Index names into the zero-padded OpenCV vector, so the formulas read like OpenCV's documentation.
enum : int { K1, K2, P1, P2, K3, K4, K5, K6, S1, S2, S3, S4, TAU_X, TAU_Y };

// Beyond this normalised radius (about 84 degrees off-axis) nothing is trusted even for a pinhole lens.
constexpr double kPinholeMaxRadius = 10.0;
// Headroom past the image corners, so a sphere partly outside the frame still projects.
constexpr double kCornerMargin = 1.25;
constexpr int kUndistortMaxIterations = 200;
constexpr double kUndistortTolerancePx = 1e-11;

void require_positive(double value, const char* field) {
  if (!(value > 0)) throw std::invalid_argument(std::string("camera intrinsics: ") + field + " must be positive");
}

void validate(const CameraIntrinsics& in) {
  const std::size_t n = in.distortion.size();
  if (n != 0 && n != 4 && n != 5 && n != 8 && n != 12 && n != 14) {
    throw std::invalid_argument("camera intrinsics: distortion must have 0, 4, 5, 8, 12 or 14 coefficients, got " +
                                std::to_string(n));
  }
  require_positive(in.fx_px, "fx_px");
  require_positive(in.fy_px, "fy_px");
  require_positive(in.width_px, "width_px");
  require_positive(in.height_px, "height_px");
}

// As OpenCV's computeTiltProjectionMatrix: the sensor is rotated by tau_x about x, then tau_y about y, and the
// image is re-projected onto it along the optical axis.
Eigen::Matrix3d tilt_projection(double tau_x, double tau_y) {
  const double cx = std::cos(tau_x), sx = std::sin(tau_x);
  const double cy = std::cos(tau_y), sy = std::sin(tau_y);
  Eigen::Matrix3d rot_x, rot_y, proj_z;
  rot_x << 1, 0, 0, 0, cx, sx, 0, -sx, cx;
  rot_y << cy, 0, -sy, 0, 1, 0, sy, 0, cy;
  const Eigen::Matrix3d rot_xy = rot_y * rot_x;
  proj_z << rot_xy(2, 2), 0, -rot_xy(0, 2), 0, rot_xy(2, 2), -rot_xy(1, 2), 0, 0, 1;
  return proj_z * rot_xy;
}

// Radial part of the model as a function of r: r * (1 + k1 r^2 + k2 r^4 + k3 r^6) / (1 + k4 r^2 + k5 r^4 + k6 r^6).
// Returns its derivative, or a non-positive value where the rational factor's denominator has vanished.
double radial_map_slope(const double* k, double r) {
  const double r2 = r * r;
  const double num = 1 + r2 * (k[K1] + r2 * (k[K2] + r2 * k[K3]));
  const double den = 1 + r2 * (k[K4] + r2 * (k[K5] + r2 * k[K6]));
  if (den <= 0) return -1;
  const double dnum_dr = r * (2 * k[K1] + r2 * (4 * k[K2] + r2 * 6 * k[K3]));
  const double dden_dr = r * (2 * k[K4] + r2 * (4 * k[K5] + r2 * 6 * k[K6]));
  return (num + r * dnum_dr) / den - r * num * dden_dr / (den * den);
}

// The first radius where the radial map stops increasing (the fold), or kPinholeMaxRadius if it never does.
double monotonic_radius(const double* k) {
  constexpr double step = 1e-3;
  double lo = 0;
  while (lo + step <= kPinholeMaxRadius && radial_map_slope(k, lo + step) > 0) lo += step;
  if (lo + step > kPinholeMaxRadius) return kPinholeMaxRadius;
  double hi = lo + step;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (radial_map_slope(k, mid) > 0 ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

CameraModel::CameraModel(const CameraIntrinsics& intrinsics) : intrinsics_(intrinsics) {
  validate(intrinsics_);
  std::copy(intrinsics_.distortion.begin(), intrinsics_.distortion.end(), k_);
  tilt_ = tilt_projection(k_[TAU_X], k_[TAU_Y]);

  if (std::all_of(std::begin(k_), std::end(k_), [](double c) { return c == 0; })) {
    max_valid_radius_ = kPinholeMaxRadius;
    return;
  }
  // The fold must be known before undistorting the corners: beyond it the inverse has no meaning.
  const double fold_radius = monotonic_radius(k_);
  max_valid_radius_ = fold_radius;
  const double w = intrinsics_.width_px - 1.0, h = intrinsics_.height_px - 1.0;
  const std::array<Eigen::Vector2d, 4> corners = {Eigen::Vector2d(0, 0), Eigen::Vector2d(w, 0),
                                                  Eigen::Vector2d(0, h), Eigen::Vector2d(w, h)};
  double corner_radius = 0;
  for (const Eigen::Vector2d& corner : corners) {
    const Eigen::Vector2d xy = undistort_pixel(corner);
    const bool converged = (distort_to_pixel(xy) - corner).norm() < 1e-6;
    // A corner the lens cannot reach lies past the fold; only the fold then bounds the model.
    if (!converged || !xy.allFinite()) return;
    corner_radius = std::max(corner_radius, xy.norm());
  }
  max_valid_radius_ = std::min(kCornerMargin * corner_radius, fold_radius);
}

Eigen::Vector2d CameraModel::distort_to_pixel(const Eigen::Vector2d& xy_norm) const {
  const double x = xy_norm.x(), y = xy_norm.y();
  const double r2 = x * x + y * y, r4 = r2 * r2, r6 = r4 * r2;
  const double a1 = 2 * x * y, a2 = r2 + 2 * x * x, a3 = r2 + 2 * y * y;
  const double cdist = 1 + k_[K1] * r2 + k_[K2] * r4 + k_[K3] * r6;
  const double icdist2 = 1. / (1 + k_[K4] * r2 + k_[K5] * r4 + k_[K6] * r6);
  const double xd0 = x * cdist * icdist2 + k_[P1] * a1 + k_[P2] * a2 + k_[S1] * r2 + k_[S2] * r4;
  const double yd0 = y * cdist * icdist2 + k_[P1] * a3 + k_[P2] * a1 + k_[S3] * r2 + k_[S4] * r4;
  const Eigen::Vector3d tilted = tilt_ * Eigen::Vector3d(xd0, yd0, 1);
  const double inv_proj = tilted.z() != 0 ? 1. / tilted.z() : 1;
  return {intrinsics_.fx_px * inv_proj * tilted.x() + intrinsics_.cx_px,
          intrinsics_.fy_px * inv_proj * tilted.y() + intrinsics_.cy_px};
}

Eigen::Vector2d CameraModel::undistort_pixel(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d xy_tilted((pixel.x() - intrinsics_.cx_px) / intrinsics_.fx_px,
                                  (pixel.y() - intrinsics_.cy_px) / intrinsics_.fy_px);
  // Tilt acts after the polynomial, so it is undone exactly first; only the polynomial needs iterating.
  const Eigen::Vector3d untilted = tilt_.inverse() * Eigen::Vector3d(xy_tilted.x(), xy_tilted.y(), 1);
  const double inv_proj = untilted.z() != 0 ? 1. / untilted.z() : 1;
  const double x0 = inv_proj * untilted.x(), y0 = inv_proj * untilted.y();

  double x = x0, y = y0;
  for (int i = 0; i < kUndistortMaxIterations; ++i) {
    if ((distort_to_pixel({x, y}) - pixel).norm() < kUndistortTolerancePx) break;
    const double r2 = x * x + y * y;
    const double icdist = (1 + ((k_[K6] * r2 + k_[K5]) * r2 + k_[K4]) * r2) /
                          (1 + ((k_[K3] * r2 + k_[K2]) * r2 + k_[K1]) * r2);
    // As OpenCV: a negative radial factor means the iterate crossed the fold; fall back to the pinhole guess.
    if (icdist < 0) return xy_tilted;
    const double dx = 2 * k_[P1] * x * y + k_[P2] * (r2 + 2 * x * x) + k_[S1] * r2 + k_[S2] * r2 * r2;
    const double dy = k_[P1] * (r2 + 2 * y * y) + 2 * k_[P2] * x * y + k_[S3] * r2 + k_[S4] * r2 * r2;
    x = (x0 - dx) * icdist;
    y = (y0 - dy) * icdist;
  }
  return {x, y};
}

bool CameraModel::project(const Eigen::Vector3d& X_cam_mm, Eigen::Vector2d& pixel) const {
  if (!(X_cam_mm.z() > 0)) return false;
  const Eigen::Vector2d xy = X_cam_mm.head<2>() / X_cam_mm.z();
  if (!(xy.norm() <= max_valid_radius_)) return false;
  pixel = distort_to_pixel(xy);
  return true;
}

}  // namespace dualeye
