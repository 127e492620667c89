// Lighting adaptation against rendered truth: a dimming and a silt plume that defeat the marker's fixed ranges,
// the share of the true disks the adapted classes take in, and the way back to the marker's classes when the
// marker is gone.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#include "dualeye/tracker.hpp"
#include "engine/segmentation/hsv.hpp"
#include "engine/stats/quantile.hpp"
#include "host/io/image_view.hpp"
#include "host/sim/condition_sweeps.hpp"
#include "host/sim/renderer.hpp"
#include "host/sim/scenarios.hpp"
#include "support/test_support.hpp"

namespace dualeye {
namespace {

constexpr int kFrames = 105;
constexpr double kDarkFrom_s = 2.5;  // past the end of the sweeps (2.2 s), once the GA has settled there

struct Rendered {
  std::vector<sim::StereoFrame> frames;
  std::vector<Transform> truth;
};

struct SweepRun {
  int dark_frames = 0, dark_detected = 0;
  std::vector<double> dark_errors_mm;
  std::vector<TrackResult> results;
};

SweepRun track(const sim::RenderScenario& s, const Rendered& seq, bool adapt) {
  TrackerConfig config;
  config.adaptation.enabled = adapt;
  Tracker tracker(s.scene.rig, s.scene.marker, config);
  SweepRun run;
  for (std::size_t i = 0; i < seq.frames.size(); ++i) {
    run.results.push_back(tracker.track(view_of(seq.frames[i].left), view_of(seq.frames[i].right)));
    const TrackResult& r = run.results.back();
    if (i / s.fps < kDarkFrom_s) continue;
    ++run.dark_frames;
    if (!r.detected) continue;
    ++run.dark_detected;
    run.dark_errors_mm.push_back((r.T_cam_marker.translation_mm - seq.truth[i].translation_mm).norm());
  }
  return run;
}

Rendered render(const std::function<void(double t_s, sim::StereoRenderer&)>& conditions) {
  const sim::RenderScenario& pool = sim::find_render_scenario("pool");
  sim::StereoRenderer renderer(pool.scene);
  Rendered seq;
  for (int i = 0; i < kFrames; ++i) {
    const double t = i / pool.fps;
    conditions(t, renderer);
    seq.truth.push_back(pool.T_cam_marker(t));
    seq.frames.push_back(renderer.render(seq.truth.back(), 1000 + i));
  }
  return seq;
}

// The pool sequence rendered once per suite under each sweep: the lamp dimmed to 8 %, and a silt plume.
class ConditionSweeps : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const sim::RenderScenario& pool = sim::find_render_scenario("pool");
    dimming_ = new Rendered(render([&](double t, sim::StereoRenderer& r) {
      r.set_lighting(sim::dimming_sweep(t, pool.scene.lighting));
    }));
    plume_ = new Rendered(
        render([&](double t, sim::StereoRenderer& r) { r.set_water(sim::silt_plume(t, pool.scene.water)); }));
  }
  static void TearDownTestSuite() {
    delete dimming_;
    delete plume_;
  }
  static Rendered *dimming_, *plume_;
};
Rendered* ConditionSweeps::dimming_ = nullptr;
Rendered* ConditionSweeps::plume_ = nullptr;

// The sweep defeats the fixed ranges (under half the late frames detected) and the adapted ones hold the marker
// (>= 90 %) within max_median_mm. Returns the adapted run.
SweepRun expect_lost_fixed_held_adapted(const Rendered& seq, const char* label, double max_median_mm) {
  const sim::RenderScenario& pool = sim::find_render_scenario("pool");
  const SweepRun fixed = track(pool, seq, false), adapted = track(pool, seq, true);
  const double adapted_median = stats::median(adapted.dark_errors_mm);
  std::printf("[ %s ] fixed: %d/%d detected; adapted: %d/%d detected, median %.2f mm\n", label,
              fixed.dark_detected, fixed.dark_frames, adapted.dark_detected, adapted.dark_frames, adapted_median);
  EXPECT_GT(fixed.dark_frames, 20);
  EXPECT_LT(fixed.dark_detected, 0.5 * fixed.dark_frames);
  EXPECT_GE(adapted.dark_detected, 0.9 * adapted.dark_frames);
  EXPECT_LE(adapted_median, max_median_mm);
  return adapted;
}

TEST_F(ConditionSweeps, FixedRangesLoseTheMarkerAdaptedOnesKeepIt) {
  const SweepRun adapted = expect_lost_fixed_held_adapted(*dimming_, "dark", 8.0);
  // In the dark every class's value floor went down, and stayed within the configured bounds.
  const AdaptationParams bounds;
  const Marker& marker = sim::find_render_scenario("pool").scene.marker;
  for (int cam = 0; cam < 2; ++cam)
    for (std::size_t k = 0; k < marker.classes.size(); ++k) {
      const HueClass& c = adapted.results.back().hue_classes[cam][k];
      EXPECT_LT(c.val_min, marker.classes[k].val_min) << c.name;
      EXPECT_GE(c.val_min, bounds.val_floor) << c.name;
      EXPECT_GE(c.sat_min, bounds.sat_floor) << c.name;
    }
}

// Turbidity: the veil washes the spheres' saturation and hue out of the fixed classes; the adapted ones follow.
TEST_F(ConditionSweeps, FixedRangesLoseTheMarkerInASiltPlumeAdaptedOnesKeepIt) {
  expect_lost_fixed_held_adapted(*plume_, "plume", 5.0);
}

// The ranges the adaptation reaches let in the pixels of the dark spheres that the marker's ranges turn away:
// counted on the last frame's true disks, independent of the tracker's pose.
TEST_F(ConditionSweeps, TheAdaptedClassesCoverMoreOfTheTrueDisks) {
  const sim::RenderScenario& pool = sim::find_render_scenario("pool");
  const SweepRun adapted = track(pool, *dimming_, true);
  Tracker projector(pool.scene.rig, pool.scene.marker, TrackerConfig{});
  const cv::Mat& left = dimming_->frames.back().left;
  long fixed_in = 0, adapted_in = 0, area = 0;
  for (const ProjectedSphere& p : projector.project(dimming_->truth.back())) {
    if (p.camera != 0 || !p.visible) continue;
    const int k = pool.scene.marker.spheres[p.sphere].class_index;
    for (int row = 0; row < left.rows; ++row)
      for (int col = 0; col < left.cols; ++col) {
        if (std::hypot(col - p.cx_px, row - p.cy_px) > 0.9 * p.r_px) continue;
        const cv::Vec3b& px = left.at<cv::Vec3b>(row, col);
        const Hsv hsv = bgr_to_hsv(px[0], px[1], px[2]);
        ++area;
        fixed_in += in_class(hsv, pool.scene.marker.classes[k]);
        adapted_in += in_class(hsv, adapted.results.back().hue_classes[0][k]);
      }
  }
  std::printf("[ cover ] of %ld true disk pixels: fixed %ld, adapted %ld\n", area, fixed_in, adapted_in);
  ASSERT_GT(area, 1000);
  EXPECT_GT(adapted_in, 0.7 * area);
  EXPECT_LT(fixed_in, 0.5 * area);
}

TEST(Adaptation, GoesBackToTheMarkersClassesWhenTheMarkerIsLost) {
  const sim::RenderScenario& pool = sim::find_render_scenario("pool");
  sim::StereoRenderer renderer(pool.scene);
  Tracker tracker(pool.scene.rig, pool.scene.marker, TrackerConfig{});
  const AdaptationParams params;
  bool moved = false, reset = false;
  int frame = 0;
  // Dim enough that the ranges move, then hide every sphere until the tracker gives up on them.
  for (; frame < 75 && !reset; ++frame) {
    const double t = 1.6 + frame / pool.fps;
    renderer.set_lighting(sim::dimming_sweep(t, pool.scene.lighting));
    const std::vector<int> hidden = frame < 45 ? std::vector<int>{} : std::vector<int>{0, 1, 2};
    const sim::StereoFrame f = renderer.render(pool.T_cam_marker(t), 500 + frame, hidden);
    const TrackResult r = tracker.track(view_of(f.left), view_of(f.right));
    if (frame == 44)
      for (std::size_t k = 0; k < pool.scene.marker.classes.size(); ++k)
        moved |= r.hue_classes[0][k].val_min != pool.scene.marker.classes[k].val_min;
    reset = r.adaptation_reset;
  }
  EXPECT_TRUE(moved);
  ASSERT_TRUE(reset);
  EXPECT_LE(frame - 45, params.reset_frames + 2);  // the hidden marker is lost within a frame or two
  const sim::StereoFrame f = renderer.render(pool.T_cam_marker(0), 9, {0, 1, 2});
  const TrackResult r = tracker.track(view_of(f.left), view_of(f.right));
  for (std::size_t k = 0; k < pool.scene.marker.classes.size(); ++k) {
    EXPECT_EQ(r.hue_classes[0][k].val_min, pool.scene.marker.classes[k].val_min);
    EXPECT_EQ(r.hue_classes[1][k].hue_lo_deg, pool.scene.marker.classes[k].hue_lo_deg);
  }
}

TEST(Adaptation, OutOfRangeParametersAreErrorsNamingTheKey) {
  TrackerConfig config;
  config.adaptation.smoothing = 0;
  EXPECT_THROW(
      {
        try {
          validate(config);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("adaptation.smoothing"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
}

}  // namespace
}  // namespace dualeye
