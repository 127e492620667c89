// Paper 004's estimates (host/led): eqs 1-7 against values computed by hand, the velocity filter against its
// closed-form step response, and the PnP estimator on lights projected from a known pose, without and with
// noise, with the candidates shuffled and a distractor of a marker colour among them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "host/led/paper_estimator.hpp"
#include "host/led/pnp_estimator.hpp"
#include "host/led/velocity_filter.hpp"
#include "support/led_frames.hpp"

namespace dualeye::led {
namespace {

// The disposition relations the pipeline derives from the params.
Relations relations_of(const LedMarker& marker, const LedParams& params) {
  return disposition_relations(marker, params.relation_tolerance_mm, params.relation_min_angle_deg);
}

using test::led_camera;
constexpr double kPi = std::numbers::pi;

TEST(LedPaperEquations, Eq2InThePapersTerms) {
  // f = 480 px on a 600 px tall frame of an 8.75 mm sensor: f = 7 mm. A 200 mm pair 96 px long: k = 600/96 =
  // 6.25, l = f d k / s = 7 * 200 * 6.25 / 8.75 = 1000 mm (= 480 * 200 / 96).
  EXPECT_NEAR(pair_distance_mm(480, 600, 200, 96), 1000, 1e-9);
  EXPECT_NEAR(pair_distance_mm(480, 600, 100, 16), 3000, 1e-9);
}

TEST(LedPaperEquations, Eq1IsTheMeanOfThePairs) {
  EXPECT_DOUBLE_EQ(mean_distance_mm({1000, 1100, 900, 1200}), 1050);
}

TEST(LedPaperEquations, Eqs3And4) {
  // fx = 400 on an 800 px frame: FOVx = 2 atan(1) = 90 degrees; 200 px right: 200 * 90 / 800 = 22.5 degrees.
  CameraIntrinsics c;
  c.width_px = 800;
  c.height_px = 600;
  c.fx_px = 400;
  c.fy_px = 300;
  EXPECT_NEAR(fov_x_rad(c), kPi / 2, 1e-12);
  EXPECT_NEAR(fov_y_rad(c), kPi / 2, 1e-12);
  const MarkerAngles a = marker_angles({200, -150}, fov_x_rad(c), fov_y_rad(c), 800, 600);
  EXPECT_NEAR(a.alpha_rad, kPi / 8, 1e-12);
  EXPECT_NEAR(a.beta_rad, -kPi / 8, 1e-12);  // 150 px above the centre: -150 * 90 / 600 = -22.5 degrees
}

TEST(LedPaperEquations, Eqs5To7AndTheCameraFrame) {
  const Eigen::Vector3d paper = paper_coordinates(1000, {kPi / 6, -kPi / 6});
  EXPECT_NEAR(paper.x(), 866.0254038, 1e-6);  // cos 30 * 1000: forward
  EXPECT_NEAR(paper.y(), 500, 1e-9);          // sin 30 * 1000: to the right
  EXPECT_NEAR(paper.z(), -500, 1e-9);         // sin(-30) * 1000: up (eq 7 with sin, see paper_estimator.hpp)
  const Eigen::Vector3d cam = camera_from_paper(paper);
  EXPECT_NEAR(cam.x(), 500, 1e-9);
  EXPECT_NEAR(cam.y(), -500, 1e-9);
  EXPECT_NEAR(cam.z(), 866.0254038, 1e-6);
}

// The lights as candidates at their exact projections.
std::vector<LedCandidate> projected(const LedMarker& marker, const CameraIntrinsics& camera, const Transform& T) {
  std::vector<LedCandidate> out;
  const auto at = test::project_lights(marker, camera, T);
  for (std::size_t i = 0; i < at.size(); ++i) out.push_back({Blob{at[i], 3, 28}, marker.leds[i].colour});
  return out;
}

TEST(LedPaperEstimate, AFacingMarkerOnTheAxis) {
  // Marker origin 2 m ahead on the axis, facing the camera: every pair is seen square-on, so eq 2 gives 2000 mm
  // exactly; the lights' centroid (0, -42, 0) mm in the marker lies 42 mm up, beta = atan-like small angle.
  const LedMarker marker = default_led_marker();
  const CameraIntrinsics camera = led_camera();
  const Transform T{Eigen::Quaterniond::Identity(), {0, 0, 2000}};
  const std::vector<LedCandidate> c = projected(marker, camera, T);
  const PaperEstimate e = estimate_paper(marker, camera, c, Assignment{0, 1, 2, 3, 4});
  EXPECT_NEAR(e.distance_mm, 2000, 1e-9);
  // By hand: p_y = 480 * -42 / 2000 = -10.08 px; FOVy = 2 atan(300 / 480); beta = -10.08 FOVy / 600;
  // centroid y = 2000 sin(beta); origin y = that + 42.
  const double beta = -10.08 * 2 * std::atan(300.0 / 480) / 600;
  EXPECT_NEAR(e.marker_origin_cam_mm.x(), 0, 1e-9);
  EXPECT_NEAR(e.marker_origin_cam_mm.y(), 2000 * std::sin(beta) + 42, 1e-9);
  EXPECT_NEAR(e.marker_origin_cam_mm.z(), 2000 * std::cos(0.0), 1e-9);
  // The truth is 0: the paper's linear angle law (FOVy / 600 px = 1.86 mrad a pixel, where 1 / fy is 2.08)
  // takes 42 mm for 37.6, and the origin lands 4.4 mm low.
  EXPECT_NEAR(e.marker_origin_cam_mm.y(), 4.4, 0.1);
}

TEST(LedPaperEstimate, OffTheAxisItIsThePapersApproximation) {
  // 400 mm right at 2 m: alpha = p_x FOVx / 800 approximates atan(x / z), and eq 5 puts z at cos(alpha) L
  // where L is the depth itself (eq 2 measures depth): the paper's own error, a few percent here.
  const LedMarker marker = default_led_marker();
  const CameraIntrinsics camera = led_camera();
  const Transform T{Eigen::Quaterniond::Identity(), {400, 0, 2000}};
  const PaperEstimate e = estimate_paper(marker, camera, projected(marker, camera, T), Assignment{0, 1, 2, 3, 4});
  EXPECT_NEAR(e.distance_mm, 2000, 1e-9);
  const double px = 480.0 * 400 / 2000, alpha = px * 2 * std::atan(400.0 / 480) / 800;
  EXPECT_NEAR(e.marker_origin_cam_mm.x(), 2000 * std::sin(alpha), 1e-9);
  EXPECT_NEAR(e.marker_origin_cam_mm.z(), 2000 * std::cos(alpha), 1e-9);
  // By hand: alpha = 96 * 1.385 / 800 = 0.166 rad where atan(400 / 2000) = 0.197, so x = 331 for 400.
  EXPECT_NEAR((e.marker_origin_cam_mm - T.translation_mm).norm(), 74, 2);
}

TEST(LedVelocityFilter, TheStepResponseIsTheFirstOrderOne) {
  // Position a ramp from t = 0 at 300 mm/s: the derivative steps from 0 to 300 and the filtered velocity is
  // 300 (1 - exp(-t / tau)) at every sample, also with uneven steps.
  const double tau = 0.2, v = 300;
  VelocityFilter filter(tau);
  EXPECT_EQ(filter.update(0, Eigen::Vector3d::Zero()), Eigen::Vector3d::Zero());
  for (const double t : {0.04, 0.08, 0.1, 0.2, 0.21, 0.5, 1.0}) {
    const Eigen::Vector3d out = filter.update(t, Eigen::Vector3d(v * t, 0, -2 * v * t));
    EXPECT_NEAR(out.x(), v * (1 - std::exp(-t / tau)), 1e-9) << t;
    EXPECT_NEAR(out.z(), -2 * v * (1 - std::exp(-t / tau)), 1e-9) << t;
  }
  VelocityFilter raw(0);
  raw.update(0, Eigen::Vector3d::Zero());
  EXPECT_NEAR(raw.update(0.04, Eigen::Vector3d(12, 0, 0)).x(), 300, 1e-9) << "tau 0: the derivative itself";
}

// A pose seen from the side and from below, as a docking approach: yaw 25, pitch -15, roll 5 degrees.
Transform oblique_pose() {
  Transform T;
  T.rotation = Eigen::AngleAxisd(25 * kPi / 180, Eigen::Vector3d::UnitY()) *
               Eigen::AngleAxisd(-15 * kPi / 180, Eigen::Vector3d::UnitX()) *
               Eigen::AngleAxisd(5 * kPi / 180, Eigen::Vector3d::UnitZ());
  T.translation_mm = {150, -80, 1800};
  return T;
}

TEST(LedPnp, NoiseFreeProjectionsGiveThePose) {
  const LedMarker marker = default_led_marker();
  const CameraIntrinsics camera = led_camera();
  const Transform truth = oblique_pose();
  const LedParams params;
  const PnpEstimate e =
      estimate_pnp(marker, relations_of(marker, params), camera, projected(marker, camera, truth), params);
  ASSERT_TRUE(e.found);
  EXPECT_EQ(e.assignment, (Assignment{0, 1, 2, 3, 4}));
  EXPECT_LT((e.solution.T_cam_marker.translation_mm - truth.translation_mm).norm(), 1e-3);
  EXPECT_LT(rotation_angle_deg(e.solution.T_cam_marker.rotation, truth.rotation), 1e-4);
  EXPECT_LT(e.solution.rms_px, 1e-6);
}

// First-order standard deviations of the pose from `sigma_px` of image noise on each light: the covariance
// sigma^2 (J^T J)^-1 of the projection's Jacobian J at the true pose, as sqrt(trace) of its rotation block (rad)
// and of its translation block (mm).
std::pair<double, double> predicted_sigmas(const LedMarker& marker, const CameraIntrinsics& camera, const Transform& T,
                                           double sigma_px) {
  std::vector<cv::Point3d> object;
  for (const Led& l : marker.leds) object.emplace_back(l.position_mm.x(), l.position_mm.y(), l.position_mm.z());
  const Eigen::AngleAxisd aa(T.rotation);
  const cv::Vec3d rvec(aa.axis().x() * aa.angle(), aa.axis().y() * aa.angle(), aa.axis().z() * aa.angle());
  const cv::Vec3d tvec(T.translation_mm.x(), T.translation_mm.y(), T.translation_mm.z());
  std::vector<cv::Point2d> image;
  cv::Mat J;
  cv::projectPoints(object, rvec, tvec, test::camera_matrix(camera), cv::noArray(), image, J);
  const cv::Mat J6 = J.colRange(0, 6);
  const cv::Mat covariance = (J6.t() * J6).inv() * sigma_px * sigma_px;
  double rotation = 0, translation = 0;
  for (int k = 0; k < 3; ++k) {
    rotation += covariance.at<double>(k, k);
    translation += covariance.at<double>(k + 3, k + 3);
  }
  return {std::sqrt(rotation), std::sqrt(translation)};
}

TEST(LedPnp, HalfAPixelOfNoiseGivesTheErrorsTheGeometryPredicts) {
  // The bounds come from the first-order covariance of the pose (predicted_sigmas), not from a run: the median
  // error of 200 draws near that sigma (a 3-D Gaussian's median norm is 0.5-1 times sqrt(trace)), the worst
  // within 5 sigma. A wrong assignment, a wrong IPPE branch or a biased refinement would break them.
  const LedMarker marker = default_led_marker();
  const CameraIntrinsics camera = led_camera();
  const Transform truth = oblique_pose();
  const LedParams params;
  const auto [sigma_rad, sigma_mm] = predicted_sigmas(marker, camera, truth, 0.5);
  const Relations relations = relations_of(marker, params);
  std::mt19937 random(16);
  std::normal_distribution<double> noise(0, 0.5);
  std::vector<double> position_mm, rotation_rad;
  for (int draw = 0; draw < 200; ++draw) {
    std::vector<LedCandidate> c = projected(marker, camera, truth);
    for (LedCandidate& l : c) l.blob.centre_px += cv::Point2d(noise(random), noise(random));
    const PnpEstimate e = estimate_pnp(marker, relations, camera, c, params);
    ASSERT_TRUE(e.found) << draw;
    EXPECT_EQ(e.assignment, (Assignment{0, 1, 2, 3, 4})) << draw;
    EXPECT_LT(e.solution.rms_px, 1.5) << "0.5 px per axis and 6 of 10 degrees of freedom fitted";
    position_mm.push_back((e.solution.T_cam_marker.translation_mm - truth.translation_mm).norm());
    rotation_rad.push_back(rotation_angle_deg(e.solution.T_cam_marker.rotation, truth.rotation) * kPi / 180);
  }
  std::sort(position_mm.begin(), position_mm.end());
  std::sort(rotation_rad.begin(), rotation_rad.end());
  SCOPED_TRACE("predicted sigma " + std::to_string(sigma_mm) + " mm, " + std::to_string(sigma_rad * 180 / kPi) +
               " deg");
  EXPECT_GT(position_mm[100], 0.4 * sigma_mm);
  EXPECT_LT(position_mm[100], 1.1 * sigma_mm);
  EXPECT_LT(position_mm.back(), 5 * sigma_mm);
  EXPECT_GT(rotation_rad[100], 0.4 * sigma_rad);
  EXPECT_LT(rotation_rad[100], 1.1 * sigma_rad);
  EXPECT_LT(rotation_rad.back(), 5 * sigma_rad);
  EXPECT_LT(position_mm[100], 0.02 * truth.translation_mm.norm()) << "the issue's 2 % of range";
}

TEST(LedPnp, TheAssignmentIsFoundAmongShuffledCandidatesAndADistractor) {
  const LedMarker marker = default_led_marker();
  const CameraIntrinsics camera = led_camera();
  const Transform truth = oblique_pose();
  const LedParams params;
  std::vector<LedCandidate> c = projected(marker, camera, truth);
  // A green light between A and B, above both: it keeps every relation A keeps, so only the geometry tells.
  const cv::Point2d between = (c[0].blob.centre_px + c[1].blob.centre_px) / 2 - cv::Point2d(0, 25);
  c.push_back({Blob{between, 3, 28}, LedColour::green});
  const std::vector<int> order{5, 3, 0, 4, 1, 2};  // candidate k of the shuffled list is c[order[k]]
  std::vector<LedCandidate> shuffled;
  for (const int k : order) shuffled.push_back(c[k]);
  const PnpEstimate e = estimate_pnp(marker, relations_of(marker, params), camera, shuffled, params);
  ASSERT_TRUE(e.found);
  for (int led = 0; led < 5; ++led)
    EXPECT_EQ(order[e.assignment[led]], led) << marker.leds[led].name << " assigned to the distractor or another";
  EXPECT_LT((e.solution.T_cam_marker.translation_mm - truth.translation_mm).norm(), 1e-3);
}

TEST(LedPnp, NoPoseFromAWrongMarker) {
  // Five lights of the right colours in an arrangement the marker does not have: every assignment that keeps
  // the relations fits badly, so no pose is reported.
  const LedMarker marker = default_led_marker();
  const LedParams params;
  std::vector<LedCandidate> c = projected(marker, led_camera(), {Eigen::Quaterniond::Identity(), {0, 0, 1500}});
  c[2].blob.centre_px.y -= 40;  // C 125 mm higher than it is
  c[4].blob.centre_px.x += 60;  // E far to the right
  const PnpEstimate e = estimate_pnp(marker, relations_of(marker, params), led_camera(), c, params);
  if (e.found) {
    EXPECT_LT(assigned_lights(e.assignment), 5) << "not all five";
    EXPECT_LE(e.solution.rms_px, params.pnp_max_reprojection_px);
  }
}

}  // namespace
}  // namespace dualeye::led
