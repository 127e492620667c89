// The pose filter against analytic inputs: a constant-velocity track, white noise of known sigma, a jump.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>
#include <stdexcept>

#include "dualeye/tracker.hpp"
#include "engine/filter/pose_filter.hpp"
#include "engine/stats/quantile.hpp"
#include "host/io/image_view.hpp"
#include "host/sim/renderer.hpp"
#include "host/sim/scenarios.hpp"

namespace dualeye {
namespace {

constexpr double kDt = 1.0 / 30;

Transform at(const Eigen::Vector3d& t_mm, double angle_deg = 0) {
  Transform T;
  T.translation_mm = t_mm;
  T.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(angle_deg * M_PI / 180, Eigen::Vector3d::UnitZ()));
  return T;
}

TEST(PoseFilter, FollowsAConstantVelocityTrackWithZeroSteadyError) {
  PoseFilter filter(FilterParams{});
  const Eigen::Vector3d v_mm_s(30, -15, 60);  // within the gate per frame
  Transform out;
  for (int f = 0; f < 300; ++f) out = filter.update(at(Eigen::Vector3d(0, 0, 650) + v_mm_s * f * kDt), true, kDt);
  EXPECT_LT((out.translation_mm - (Eigen::Vector3d(0, 0, 650) + v_mm_s * 299 * kDt)).norm(), 1e-6);
}

TEST(PoseFilter, ReducesWhiteNoiseByTheAlphaBetaFactor) {
  const FilterParams params;
  PoseFilter filter(params);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 1.0);  // mm, well inside the gate
  double sum_sq = 0;
  const int warm = 200, frames = 40000;
  for (int f = 0; f < warm + frames; ++f) {
    const Transform out = filter.update(at({noise(rng), 0, 650}), true, kDt);
    if (f >= warm) sum_sq += out.translation_mm.x() * out.translation_mm.x();
  }
  const double ratio = std::sqrt(sum_sq / frames);
  std::printf("[ noise ] filtered/raw std %.3f, analytic %.3f\n", ratio, alpha_beta_noise_ratio(params.alpha, params.beta));
  EXPECT_NEAR(ratio, alpha_beta_noise_ratio(params.alpha, params.beta), 0.03);
}

TEST(PoseFilter, AJumpOrALossRestartsItAtTheMeasurement) {
  PoseFilter filter(FilterParams{});
  for (int f = 0; f < 30; ++f) filter.update(at({0, 0, 650}), true, kDt);
  EXPECT_EQ(filter.update(at({100, 0, 650}), true, kDt).translation_mm, Eigen::Vector3d(100, 0, 650));
  EXPECT_EQ(filter.update(at({100, 0, 650}, 40), true, kDt).rotation.coeffs(), at({0, 0, 0}, 40).rotation.coeffs());
  const Transform lost = at({-50, 0, 900});
  EXPECT_EQ(filter.update(lost, false, kDt).translation_mm, lost.translation_mm);
  // After a loss the next detection starts it afresh rather than blending with the lost pose.
  EXPECT_EQ(filter.update(at({0, 0, 650}), true, kDt).translation_mm, Eigen::Vector3d(0, 0, 650));
}

TEST(PoseFilter, SmoothsRotationTowardsTheMeasurementBySlerp) {
  PoseFilter filter(FilterParams{});
  filter.update(at({0, 0, 650}, 0), true, kDt);
  const Transform out = filter.update(at({0, 0, 650}, 10), true, kDt);
  EXPECT_NEAR(rotation_angle_deg(out.rotation, at({0, 0, 0}, 0).rotation), 5.0, 1e-9);  // rotation_alpha 0.5
}

TEST(PoseFilter, OutOfRangeParametersAreErrorsNamingTheKey) {
  auto error_of = [](FilterParams p) {
    try {
      TrackerConfig config;
      config.filter = p;
      validate(config);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  FilterParams p;
  p.alpha = 0;
  EXPECT_NE(error_of(p).find("filter.alpha"), std::string::npos);
  p = {};
  p.beta = 3.5;
  EXPECT_NE(error_of(p).find("filter.beta"), std::string::npos);
  p = {};
  p.rotation_alpha = 1.5;
  EXPECT_NE(error_of(p).find("filter.rotation_alpha"), std::string::npos);
  p = {};
  p.gate_mm = -1;
  EXPECT_NE(error_of(p).find("filter.gate_mm"), std::string::npos);
  p = {};
  p.gate_deg = 0;
  EXPECT_NE(error_of(p).find("filter.gate_deg"), std::string::npos);
}

// The tracker's pose on the rendered pool sequence (moving slowly), raw and filtered: the frame-to-frame jitter
// of the error (std of its consecutive differences) and its median, from frame 10 on. Measured, not tuned:
// docs/tracking.md quotes the printed line.
TEST(PoseFilter, OnTheRenderedPoolSequenceCutsTheJitter) {
  const sim::RenderScenario& scenario = sim::find_render_scenario("pool");
  const sim::StereoRenderer renderer(scenario.scene);
  // The tracker's own filter (filter.enabled), paced by each frame's time as `dualeye track` paces it.
  TrackerConfig config;
  config.filter.enabled = true;
  Tracker tracker(scenario.scene.rig, scenario.scene.marker, config);
  std::vector<Eigen::Vector3d> raw, filtered;
  for (int f = 0; f < scenario.frames; ++f) {
    const Transform truth = scenario.T_cam_marker(f / scenario.fps);
    const sim::StereoFrame frame = renderer.render(truth, 1000 + f);
    const TrackResult r = tracker.track(view_of(frame.left), view_of(frame.right), f / scenario.fps);
    const Transform& smooth = r.T_cam_marker_filtered;
    if (f < 10) continue;
    raw.push_back(r.T_cam_marker.translation_mm - truth.translation_mm);
    filtered.push_back(smooth.translation_mm - truth.translation_mm);
  }
  auto jitter = [](const std::vector<Eigen::Vector3d>& e) {
    Eigen::Vector3d sum_sq = Eigen::Vector3d::Zero();
    for (std::size_t i = 1; i < e.size(); ++i) sum_sq += (e[i] - e[i - 1]).cwiseAbs2();
    return Eigen::Vector3d((sum_sq / static_cast<double>(e.size() - 1)).cwiseSqrt());
  };
  auto median_norm = [](const std::vector<Eigen::Vector3d>& e) {
    std::vector<double> n;
    for (const Eigen::Vector3d& v : e) n.push_back(v.norm());
    return stats::median(std::move(n));
  };
  const Eigen::Vector3d j_raw = jitter(raw), j_filt = jitter(filtered);
  std::printf("[ pool ] jitter raw x %.3f y %.3f z %.3f mm, filtered x %.3f y %.3f z %.3f mm; median |error| raw "
              "%.2f filtered %.2f mm\n",
              j_raw.x(), j_raw.y(), j_raw.z(), j_filt.x(), j_filt.y(), j_filt.z(), median_norm(raw),
              median_norm(filtered));
  EXPECT_LT(j_filt.z(), j_raw.z());
  EXPECT_LT(median_norm(filtered), median_norm(raw) + 0.5);  // smoothing, not lagging off the track
}

}  // namespace
}  // namespace dualeye
