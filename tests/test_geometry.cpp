// The lens model against OpenCV, and sphere silhouettes against brute-force ray casting through OpenCV's
// own undistortion. OpenCV and the ray-sphere test are the truth here; the code under test never checks itself.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "dualeye/camera.hpp"
#include "engine/geometry/camera_model.hpp"
#include "engine/geometry/sphere_projection.hpp"

namespace dualeye {
namespace {

constexpr double kPi = std::numbers::pi;

// The default camera of the project's docs.
CameraIntrinsics default_intrinsics() {
  CameraIntrinsics in;
  in.width_px = 640;
  in.height_px = 480;
  in.fx_px = in.fy_px = 700;
  in.cx_px = 319.5;
  in.cy_px = 239.5;
  in.distortion = {-0.12, 0.05, 0.0005, -0.0003};
  return in;
}

// Realistic coefficient sets for each length OpenCV accepts (rational, thin-prism and tilted-sensor models).
std::vector<double> distortion_of_length(std::size_t n) {
  const std::vector<double> all = {-0.28, 0.09,   0.0007, -0.0004, -0.012, 0.05,  0.01,
                                   0.002, 0.0012, -0.0006, 0.0009, -0.0003, 0.012, -0.008};
  return {all.begin(), all.begin() + static_cast<long>(n)};
}

CameraIntrinsics intrinsics_with(std::vector<double> distortion) {
  CameraIntrinsics in = default_intrinsics();
  in.fx_px = 705.5;  // fx != fy catches swapped focal lengths
  in.fy_px = 698.25;
  in.cx_px = 322.1;
  in.cy_px = 236.8;
  in.distortion = std::move(distortion);
  return in;
}

cv::Matx33d camera_matrix(const CameraIntrinsics& in) {
  return {in.fx_px, 0, in.cx_px, 0, in.fy_px, in.cy_px, 0, 0, 1};
}

std::vector<cv::Point2d> cv_project(const CameraIntrinsics& in, const std::vector<cv::Point3d>& points) {
  std::vector<cv::Point2d> pixels;
  cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), camera_matrix(in), in.distortion, pixels);
  return pixels;
}

// Normalised undistorted coordinates, iterated far past OpenCV's default of 5 steps so it is a converged truth.
std::vector<cv::Point2d> cv_undistort(const CameraIntrinsics& in, const std::vector<cv::Point2d>& pixels) {
  std::vector<cv::Point2d> normalised;
  cv::undistortPoints(pixels, normalised, camera_matrix(in), in.distortion, cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 1000, 1e-13));
  return normalised;
}

std::vector<Eigen::Vector2d> random_normalised_points(int count, double max_radius, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> radius(0, max_radius), angle(0, 2 * kPi);
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < count; ++i) {
    const double r = radius(rng), a = angle(rng);
    points.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return points;
}

TEST(CameraModel, RejectsBadIntrinsicsNamingTheField) {
  const auto message_of = [](const CameraIntrinsics& in) {
    try {
      CameraModel model(in);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  CameraIntrinsics in = default_intrinsics();
  in.distortion = {0.1, 0.2, 0.3};
  EXPECT_NE(message_of(in).find("distortion"), std::string::npos);
  in.distortion.resize(6);
  EXPECT_NE(message_of(in).find("distortion"), std::string::npos);
  in = default_intrinsics();
  in.fx_px = 0;
  EXPECT_NE(message_of(in).find("fx"), std::string::npos);
  in = default_intrinsics();
  in.fy_px = -700;
  EXPECT_NE(message_of(in).find("fy"), std::string::npos);
  in = default_intrinsics();
  in.width_px = 0;
  EXPECT_NE(message_of(in).find("width"), std::string::npos);
  in = default_intrinsics();
  in.height_px = -1;
  EXPECT_NE(message_of(in).find("height"), std::string::npos);
  for (const std::size_t n : {0u, 4u, 5u, 8u, 12u, 14u}) {
    EXPECT_NO_THROW(CameraModel(intrinsics_with(distortion_of_length(n)))) << n;
  }
}

TEST(CameraModel, ProjectMatchesOpenCVForEveryDistortionLength) {
  for (const std::size_t n : {0u, 4u, 5u, 8u, 12u, 14u}) {
    const CameraIntrinsics in = intrinsics_with(distortion_of_length(n));
    const CameraModel model(in);
    std::vector<cv::Point3d> points;
    std::mt19937 rng(static_cast<unsigned>(n) + 1);
    std::uniform_real_distribution<double> depth(150, 3000);
    for (const Eigen::Vector2d& xy : random_normalised_points(500, 0.6, static_cast<unsigned>(n) + 100)) {
      const double z = depth(rng);
      points.emplace_back(xy.x() * z, xy.y() * z, z);
    }
    const std::vector<cv::Point2d> truth = cv_project(in, points);
    double worst_px = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      Eigen::Vector2d pixel;
      ASSERT_TRUE(model.project({points[i].x, points[i].y, points[i].z}, pixel)) << "n=" << n << " i=" << i;
      worst_px = std::max(worst_px, (pixel - Eigen::Vector2d(truth[i].x, truth[i].y)).norm());
    }
    EXPECT_LT(worst_px, 1e-6) << "distortion length " << n;
  }
}

TEST(CameraModel, UndistortInvertsDistortionAndMatchesOpenCV) {
  for (const std::size_t n : {0u, 4u, 5u, 8u, 12u, 14u}) {
    const CameraIntrinsics in = intrinsics_with(distortion_of_length(n));
    const CameraModel model(in);
    const std::vector<Eigen::Vector2d> points = random_normalised_points(500, 0.6, static_cast<unsigned>(n) + 200);
    std::vector<cv::Point2d> pixels;
    double worst_round_trip_px = 0;
    for (const Eigen::Vector2d& xy : points) {
      const Eigen::Vector2d pixel = model.distort_to_pixel(xy);
      pixels.emplace_back(pixel.x(), pixel.y());
      worst_round_trip_px = std::max(worst_round_trip_px, (model.undistort_pixel(pixel) - xy).norm() * in.fx_px);
    }
    EXPECT_LT(worst_round_trip_px, 1e-9) << "distortion length " << n;

    const std::vector<cv::Point2d> truth = cv_undistort(in, pixels);
    double worst_vs_cv_px = 0;
    for (std::size_t i = 0; i < pixels.size(); ++i) {
      const Eigen::Vector2d mine = model.undistort_pixel({pixels[i].x, pixels[i].y});
      worst_vs_cv_px = std::max(worst_vs_cv_px, (mine - Eigen::Vector2d(truth[i].x, truth[i].y)).norm() * in.fx_px);
    }
    EXPECT_LT(worst_vs_cv_px, 1e-8) << "distortion length " << n;
  }
}

TEST(CameraModel, ValidRadiusCoversTheImageCorners) {
  const CameraIntrinsics in = default_intrinsics();
  const CameraModel model(in);
  const std::vector<cv::Point2d> corners = {{0, 0}, {639, 0}, {0, 479}, {639, 479}};
  for (const cv::Point2d& xy : cv_undistort(in, corners)) {
    EXPECT_GT(model.max_valid_radius(), 1.2 * std::hypot(xy.x, xy.y));
    Eigen::Vector2d pixel;
    EXPECT_TRUE(model.project({xy.x * 500, xy.y * 500, 500}, pixel));
  }
  CameraIntrinsics pinhole = default_intrinsics();
  pinhole.distortion.clear();
  EXPECT_GE(CameraModel(pinhole).max_valid_radius(), 5.0);
}

TEST(CameraModel, FoldBackGuardRejectsFarPointsThatOpenCVWouldPutInTheImage) {
  CameraIntrinsics in = default_intrinsics();
  in.distortion = {-0.5, 0, 0, 0};
  const CameraModel model(in);
  // r (1 - 0.5 r^2) peaks at r = sqrt(2/3); the image corners (distorted radius 0.571) lie past its maximum
  // (0.544), so only the fold bounds the model.
  EXPECT_NEAR(model.max_valid_radius(), std::sqrt(2.0 / 3.0), 1e-3);
  EXPECT_LE(model.max_valid_radius(), std::sqrt(2.0 / 3.0));

  // 58 degrees off-axis (r = 1.6): the polynomial folds it back to distorted radius -0.45, inside the image.
  const cv::Point3d far(1.6 * 400, 0.0, 400);
  const cv::Point2d folded = cv_project(in, {far})[0];
  ASSERT_TRUE(folded.x >= 0 && folded.x < in.width_px && folded.y >= 0 && folded.y < in.height_px)
      << "precondition: OpenCV's polynomial puts the far point inside the image";
  Eigen::Vector2d pixel;
  EXPECT_FALSE(model.project({far.x, far.y, far.z}, pixel));
  EXPECT_TRUE(model.project({0.3 * 400, 0.2 * 400, 400}, pixel));
  EXPECT_FALSE(model.project({0, 0, -400}, pixel));
  EXPECT_FALSE(model.project({10, 0, 0}, pixel));
}

// --- spheres ---------------------------------------------------------------------------------------------------

constexpr double kRadiusMm = 20;  // the 40 mm spheres of the default marker
constexpr double kDepthMm = 650;

// The sphere centre at depth kDepthMm on the ray through a pixel, found with OpenCV's undistortion.
Eigen::Vector3d center_behind_pixel(const CameraIntrinsics& in, double u_px, double v_px) {
  const cv::Point2d xy = cv_undistort(in, {{u_px, v_px}})[0];
  return {xy.x * kDepthMm, xy.y * kDepthMm, kDepthMm};
}

TEST(SphereProjection, OnAxisCircleIsCentredOnTheProjectedCentre) {
  // A radially symmetric lens keeps the on-axis silhouette centred exactly.
  CameraIntrinsics radial = intrinsics_with({-0.12, 0.05, 0, 0, -0.01});
  const Eigen::Vector3d on_axis(0, 0, kDepthMm);
  const SphereSilhouette s = project_sphere(CameraModel(radial), on_axis, kRadiusMm);
  ASSERT_TRUE(s.visible);
  const cv::Point2d truth = cv_project(radial, {{0, 0, kDepthMm}})[0];
  EXPECT_NEAR(s.circle.cx_px, truth.x, 1e-9);
  EXPECT_NEAR(s.circle.cy_px, truth.y, 1e-9);
  // The rim's ray makes the cone's half-angle asin(r/|C|) with the axis; OpenCV places it in the image.
  const double tan_half_angle = kRadiusMm / std::sqrt(kDepthMm * kDepthMm - kRadiusMm * kRadiusMm);
  // fx != fy makes the image an ellipse; the circle keeps its area.
  const std::vector<cv::Point2d> rim = cv_project(radial, {{tan_half_angle, 0, 1}, {0, tan_half_angle, 1}});
  EXPECT_NEAR(s.circle.r_px, std::sqrt((rim[0].x - truth.x) * (rim[1].y - truth.y)), 1e-9);

  // Tangential distortion is quadratic, so it shifts even an on-axis rim, but by well under a pixel.
  const CameraIntrinsics in = default_intrinsics();
  const SphereSilhouette t = project_sphere(CameraModel(in), on_axis, kRadiusMm);
  ASSERT_TRUE(t.visible);
  const cv::Point2d centre = cv_project(in, {{0, 0, kDepthMm}})[0];
  EXPECT_NEAR(t.circle.cx_px, centre.x, 1e-2);
  EXPECT_NEAR(t.circle.cy_px, centre.y, 1e-2);
}

TEST(SphereProjection, OffAxisEllipseCentreMovesOutwardToTheConicCentre) {
  const CameraModel camera(default_intrinsics());
  for (const Eigen::Vector3d& C : {Eigen::Vector3d(200, -150, 650), Eigen::Vector3d(-300, 40, 500),
                                   Eigen::Vector3d(0, 250, 700)}) {
    const SphereSilhouette s = project_sphere(camera, C, kRadiusMm);
    ASSERT_TRUE(s.visible);
    const Eigen::Vector2d projected_center = C.head<2>() / C.z();
    const Eigen::Vector2d shift = s.ellipse_norm.center - projected_center;
    EXPECT_GT(shift.dot(projected_center), 0) << "shift must point away from the principal point";

    // Centre of the general conic x^T Q x = 0 written as [A b; b^T c], solved numerically: -A^-1 b.
    const Eigen::Matrix3d Q = C * C.transpose() - (C.squaredNorm() - kRadiusMm * kRadiusMm) * Eigen::Matrix3d::Identity();
    const Eigen::Vector2d conic_center = -Q.topLeftCorner<2, 2>().inverse() * Q.topRightCorner<2, 1>();
    EXPECT_LT((s.ellipse_norm.center - conic_center).norm(), 1e-12);

    // Each vertex ray must graze the sphere: its distance from the centre equals the radius.
    const Ellipse& e = s.ellipse_norm;
    const Eigen::Vector2d minor(-e.major_axis.y(), e.major_axis.x());
    for (const Eigen::Vector2d& v : {Eigen::Vector2d(e.center + e.semi_major * e.major_axis),
                                     Eigen::Vector2d(e.center - e.semi_major * e.major_axis),
                                     Eigen::Vector2d(e.center + e.semi_minor * minor),
                                     Eigen::Vector2d(e.center - e.semi_minor * minor)}) {
      const Eigen::Vector3d d = v.homogeneous().normalized();
      EXPECT_NEAR((C - C.dot(d) * d).norm(), kRadiusMm, 1e-9);
    }
  }
}

struct Comparison {
  double ellipse_mismatch_fraction = 0;  // pixels where ellipse membership and ray casting disagree, / hits
  double circle_iou = 0;
  double max_boundary_px = 0;  // circle vs the exact distorted silhouette outline
  double area_ratio = 0;       // circle area / exact silhouette area
};

// Every pixel of a box around the sphere: is the ray through it (via OpenCV's undistortion) hitting the sphere?
Comparison compare_with_ray_casting(const CameraIntrinsics& in, const Eigen::Vector3d& C) {
  const CameraModel camera(in);
  const SphereSilhouette s = project_sphere(camera, C, kRadiusMm);
  EXPECT_TRUE(s.visible);
  const int half_box = static_cast<int>(std::ceil(1.5 * s.circle.r_px)) + 3;
  const int u0 = std::max(0, static_cast<int>(s.circle.cx_px) - half_box);
  const int u1 = std::min(in.width_px - 1, static_cast<int>(s.circle.cx_px) + half_box);
  const int v0 = std::max(0, static_cast<int>(s.circle.cy_px) - half_box);
  const int v1 = std::min(in.height_px - 1, static_cast<int>(s.circle.cy_px) + half_box);
  std::vector<cv::Point2d> pixels;
  for (int v = v0; v <= v1; ++v) {
    for (int u = u0; u <= u1; ++u) pixels.emplace_back(u, v);
  }
  const std::vector<cv::Point2d> rays = cv_undistort(in, pixels);

  const Ellipse& e = s.ellipse_norm;
  const Eigen::Vector2d minor(-e.major_axis.y(), e.major_axis.x());
  int hits = 0, ellipse_mismatch = 0, both = 0, either = 0;
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    const Eigen::Vector3d d = Eigen::Vector3d(rays[i].x, rays[i].y, 1).normalized();
    const bool hit = C.dot(d) > 0 && (C - C.dot(d) * d).norm() <= kRadiusMm;
    const Eigen::Vector2d p = camera.undistort_pixel({pixels[i].x, pixels[i].y}) - e.center;
    const double a = p.dot(e.major_axis) / e.semi_major, b = p.dot(minor) / e.semi_minor;
    const bool in_ellipse = a * a + b * b <= 1;
    const bool in_circle = std::hypot(pixels[i].x - s.circle.cx_px, pixels[i].y - s.circle.cy_px) <= s.circle.r_px;
    hits += hit;
    ellipse_mismatch += hit != in_ellipse;
    both += hit && in_circle;
    either += hit || in_circle;
  }

  // The exact outline: tangent rays at the cone's half-angle around the centre direction, through OpenCV.
  const Eigen::Vector3d axis = C.normalized();
  const Eigen::Vector3d u1_dir = axis.unitOrthogonal(), u2_dir = axis.cross(u1_dir);
  const double half_angle = std::asin(kRadiusMm / C.norm());
  std::vector<cv::Point3d> outline_rays;
  constexpr int kOutlineSamples = 3600;
  for (int i = 0; i < kOutlineSamples; ++i) {
    const double t = 2 * kPi * i / kOutlineSamples;
    const Eigen::Vector3d d = std::cos(half_angle) * axis +
                              std::sin(half_angle) * (std::cos(t) * u1_dir + std::sin(t) * u2_dir);
    outline_rays.emplace_back(d.x(), d.y(), d.z());
  }
  const std::vector<cv::Point2d> outline = cv_project(in, outline_rays);
  double max_boundary_px = 0, twice_area = 0;
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const cv::Point2d& p = outline[i];
    const cv::Point2d& q = outline[(i + 1) % outline.size()];
    max_boundary_px = std::max(max_boundary_px, std::abs(std::hypot(p.x - s.circle.cx_px, p.y - s.circle.cy_px) -
                                                         s.circle.r_px));
    twice_area += p.x * q.y - q.x * p.y;
  }

  Comparison out;
  out.ellipse_mismatch_fraction = static_cast<double>(ellipse_mismatch) / std::max(hits, 1);
  out.circle_iou = static_cast<double>(both) / std::max(either, 1);
  out.max_boundary_px = max_boundary_px;
  out.area_ratio = kPi * s.circle.r_px * s.circle.r_px / (0.5 * std::abs(twice_area));
  return out;
}

TEST(SphereProjection, SilhouetteMatchesBruteForceRayCasting) {
  const CameraIntrinsics in = default_intrinsics();
  struct Place {
    const char* name;
    double u_px, v_px;
    bool corner;
  };
  const Place places[] = {{"centre", 319.5, 239.5, false},   {"off-centre", 420, 300, false},
                          {"right edge", 610, 239.5, false}, {"bottom edge", 319.5, 455, false},
                          {"top-left corner", 28, 28, true}, {"bottom-right corner", 612, 452, true},
                          {"top-right corner", 612, 28, true}};
  std::printf("[geometry] 40 mm sphere at z = 650 mm, default camera: circle vs exact distorted silhouette\n");
  for (const Place& place : places) {
    const Comparison c = compare_with_ray_casting(in, center_behind_pixel(in, place.u_px, place.v_px));
    std::printf("[geometry] %-20s (%5.1f,%5.1f): ellipse mismatch %.4f  circle IoU %.4f  max boundary %.3f px  "
                "area ratio %.5f\n",
                place.name, place.u_px, place.v_px, c.ellipse_mismatch_fraction, c.circle_iou, c.max_boundary_px,
                c.area_ratio);
    EXPECT_LE(c.ellipse_mismatch_fraction, 0.01) << place.name;
    EXPECT_GE(c.circle_iou, place.corner ? 0.93 : 0.97) << place.name;
    EXPECT_NEAR(c.area_ratio, 1.0, 0.005) << place.name;
  }
}

TEST(SphereProjection, InvisibleCasesAreCleanlyRejected) {
  const CameraModel camera(default_intrinsics());
  const double off = 89 * kPi / 180;
  const Eigen::Vector3d cases[] = {
      {0, 0, -kDepthMm},                                              // behind the camera
      {5, -3, 10},                                                    // camera inside the sphere
      {kDepthMm * std::sin(off), 0, kDepthMm * std::cos(off)},        // cone reaches past 90 degrees
      {0, kDepthMm * std::sin(off), kDepthMm * std::cos(off)},
      {kDepthMm * std::sin(1.2), 0, kDepthMm * std::cos(1.2)},        // bounded, but far outside the lens model
      {0, 0, kRadiusMm},                                              // touching the camera centre
  };
  for (const Eigen::Vector3d& C : cases) {
    const SphereSilhouette s = project_sphere(camera, C, kRadiusMm);
    EXPECT_FALSE(s.visible) << C.transpose();
    EXPECT_TRUE(std::isfinite(s.circle.cx_px) && std::isfinite(s.circle.cy_px) && std::isfinite(s.circle.r_px));
    EXPECT_TRUE(s.ellipse_norm.center.allFinite() && std::isfinite(s.ellipse_norm.semi_major) &&
                std::isfinite(s.ellipse_norm.semi_minor));
  }
}

TEST(SphereProjection, MarkerProjectsIntoBothCamerasOfTheRig) {
  const CameraIntrinsics in = default_intrinsics();
  const StereoModel stereo{CameraModel(in), CameraModel(in),
                           Transform{Eigen::Quaterniond(Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY())),
                                     Eigen::Vector3d(-120, 1, 2)}};
  Marker marker;
  marker.spheres = {{"red", 0, 40, {-60, 0, 0}}, {"green", 1, 30, {0, -60, -20}}, {"blue", 2, 40, {60, 0, 0}}};
  const Transform T_cam_marker{Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 1, 0).normalized())),
                               Eigen::Vector3d(30, -20, 600)};
  const MarkerSilhouettes out = project_marker(stereo, marker, T_cam_marker);
  ASSERT_EQ(out[0].size(), 3u);
  ASSERT_EQ(out[1].size(), 3u);

  // Truth: OpenCV projecting the sphere centres with the pose, and with the pose composed with the rig.
  const auto rvec_of = [](const Eigen::Quaterniond& q) {
    const Eigen::AngleAxisd aa(q);
    return cv::Vec3d(aa.axis().x() * aa.angle(), aa.axis().y() * aa.angle(), aa.axis().z() * aa.angle());
  };
  const Transform T_right_marker = stereo.T_right_left * T_cam_marker;
  const Transform poses[2] = {T_cam_marker, T_right_marker};
  std::vector<cv::Point3d> centers;
  for (const Sphere& s : marker.spheres) centers.emplace_back(s.center_marker_mm.x(), s.center_marker_mm.y(), s.center_marker_mm.z());
  for (int cam = 0; cam < 2; ++cam) {
    std::vector<cv::Point2d> truth;
    const Eigen::Vector3d& t = poses[cam].translation_mm;
    cv::projectPoints(centers, rvec_of(poses[cam].rotation), cv::Vec3d(t.x(), t.y(), t.z()), camera_matrix(in),
                      in.distortion, truth);
    for (std::size_t i = 0; i < 3; ++i) {
      const SphereSilhouette& s = out[cam][i];
      ASSERT_TRUE(s.visible);
      // The silhouette's centre sits a fraction of a pixel outward of the projected centre.
      EXPECT_NEAR(s.circle.cx_px, truth[i].x, 0.5) << "camera " << cam << " sphere " << i;
      EXPECT_NEAR(s.circle.cy_px, truth[i].y, 0.5) << "camera " << cam << " sphere " << i;
      const double depth_mm = poses[cam].apply(marker.spheres[i].center_marker_mm).norm();
      EXPECT_NEAR(s.circle.r_px, in.fx_px * 0.5 * marker.spheres[i].diameter_mm / depth_mm,
                  0.08 * s.circle.r_px);
    }
  }
}

}  // namespace
}  // namespace dualeye
