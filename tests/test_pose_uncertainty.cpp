// The per-frame uncertainty from the elites' spread: exact on a known set of poses, and on a rendered sequence
// larger while the GA acquires than once it has locked, and of the size of the real error when locked.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "dualeye/tracker.hpp"
#include "engine/tracker/pose_uncertainty.hpp"
#include "engine/stats/quantile.hpp"
#include "host/io/image_view.hpp"
#include "host/sim/renderer.hpp"
#include "host/sim/scenarios.hpp"
#include "support/test_support.hpp"

namespace dualeye {
namespace {

Transform pose_at(const Eigen::Vector3d& t_mm, double angle_deg) {
  Transform T;
  T.translation_mm = t_mm;
  T.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(angle_deg * M_PI / 180, Eigen::Vector3d::UnitY()));
  return T;
}

TEST(EliteSpread, IsTheSampleStdOfPositionAndTheRmsAngleFromTheBest) {
  const Transform best = pose_at({0, 0, 500}, 0);
  // x: -1, +1 (std sqrt(2)); y: 0, 0; z: 500, 504 (std 2 sqrt(2)). Angles 3 and 4 deg: RMS sqrt(12.5).
  const std::vector<Transform> elites = {pose_at({-1, 0, 500}, 3), pose_at({1, 0, 504}, -4)};
  const PoseUncertainty u = elite_spread(elites, best);
  EXPECT_NEAR(u.sigma_mm.x(), std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(u.sigma_mm.y(), 0, 1e-9);
  EXPECT_NEAR(u.sigma_mm.z(), 2 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(u.sigma_deg, std::sqrt(12.5), 1e-6);
}

TEST(EliteSpread, OneEliteOrNoneHasNoSpread) {
  const Transform best = pose_at({0, 0, 500}, 0);
  const std::vector<Transform> one = {pose_at({3, 0, 500}, 5)};
  EXPECT_EQ(elite_spread(one, best).sigma_mm, Eigen::Vector3d::Zero());
  EXPECT_EQ(elite_spread({}, best).sigma_deg, 0);
}

double rms(const Eigen::Vector3d& sigma_mm) { return sigma_mm.norm(); }

TEST(TrackerUncertainty, IsLargerWhileAcquiringThanLockedAndBoundsTheLockedError) {
  const sim::RenderScenario& scenario = sim::find_render_scenario("pool");
  const sim::StereoRenderer renderer(scenario.scene);
  Tracker tracker(scenario.scene.rig, scenario.scene.marker, TrackerConfig{});
  const int frames = 60, locked_from = 20;
  double acquiring_sigma = 0;
  std::vector<double> locked_sigma, locked_error;
  int locked = 0, within = 0;
  for (int f = 0; f < frames; ++f) {
    const Transform truth = scenario.T_cam_marker(f / scenario.fps);
    const sim::StereoFrame frame = renderer.render(truth, 1000 + f);
    const TrackResult r = tracker.track(view_of(frame.left), view_of(frame.right));
    const double sigma = rms(r.uncertainty.sigma_mm);
    if (f == 0) acquiring_sigma = sigma;
    if (f < locked_from || !r.detected) continue;
    ++locked;
    locked_sigma.push_back(sigma);
    const double error_mm = (r.T_cam_marker.translation_mm - truth.translation_mm).norm();
    // 3 sigma of the 3-D radius plus 0.5 mm: the fitness peak's own bias, which no spread shows (still test below).
    locked_error.push_back(error_mm);
    within += error_mm <= 3 * sigma + 0.5 ? 1 : 0;
  }
  const double locked_median = stats::median(locked_sigma);
  std::printf("[ pool ] sigma %.2f mm on frame 0, median %.2f mm locked (error median %.2f mm); %d of %d locked "
              "frames within 3 sigma + 0.5 mm\n",
              acquiring_sigma, locked_median, stats::median(locked_error), within, locked);
  ASSERT_GE(locked, (frames - locked_from) * 9 / 10);
  EXPECT_GT(acquiring_sigma, 3 * locked_median);
  // The elites sit on one peak and underestimate the error (docs/tracking.md measures by how much): "most".
  EXPECT_GE(within, locked * 7 / 10);
}

// A static marker: the GA holds (nearly) one gene from frame to frame, so the pose barely jitters and the elites
// have collapsed onto it; what error remains is a bias of the fitness's peak, which no spread can show. The
// depth comes from disparity with each camera's silhouette scale free (docs/tracking.md), which follows each
// frame's noise a little more than the radius did: 0.10 mm where it was 0.08, for a bias of 0.09 where it was 0.6.
TEST(TrackerUncertainty, OnAStillMarkerTheJitterIsUnderAnEighthAndTheSpreadUnderATenthOfAMillimetre) {
  const sim::RenderScenario& scenario = sim::find_render_scenario("pool");
  const sim::StereoRenderer renderer(scenario.scene);
  Tracker tracker(scenario.scene.rig, scenario.scene.marker, TrackerConfig{});
  const Transform truth = scenario.T_cam_marker(0);
  const int frames = 60, locked_from = 20;
  std::vector<Eigen::Vector3d> error_mm;
  Eigen::Vector3d sigma_sum = Eigen::Vector3d::Zero();
  for (int f = 0; f < frames; ++f) {
    const sim::StereoFrame frame = renderer.render(truth, 2000 + f);  // new sensor noise every frame
    const TrackResult r = tracker.track(view_of(frame.left), view_of(frame.right));
    if (f < locked_from) continue;
    error_mm.push_back(r.T_cam_marker.translation_mm - truth.translation_mm);
    sigma_sum += r.uncertainty.sigma_mm;
  }
  const double n = static_cast<double>(error_mm.size());
  Eigen::Vector3d mean = Eigen::Vector3d::Zero(), var = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& e : error_mm) mean += e / n;
  for (const Eigen::Vector3d& e : error_mm) var += (e - mean).cwiseAbs2() / (n - 1);
  const Eigen::Vector3d jitter = var.cwiseSqrt(), sigma = sigma_sum / n;
  std::printf("[ still ] jitter (std about the mean) x %.4f y %.4f z %.4f mm, bias %.2f %.2f %.2f mm; "
              "mean sigma x %.4f y %.4f z %.4f mm\n",
              jitter.x(), jitter.y(), jitter.z(), mean.x(), mean.y(), mean.z(), sigma.x(), sigma.y(), sigma.z());
  EXPECT_LT(jitter.maxCoeff(), 0.125);
  EXPECT_LT(sigma.maxCoeff(), 0.1);
}

}  // namespace
}  // namespace dualeye
