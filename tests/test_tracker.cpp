// The tracker on rendered sequences: cold-start acquisition and accuracy against the renderer's truth, on
// scenes whose cameras, markers and water differ from the defaults.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "dualeye/tracker.hpp"
#include "engine/stats/quantile.hpp"
#include "host/sim/renderer.hpp"
#include "host/sim/scenarios.hpp"
#include "host/io/image_view.hpp"
#include "support/test_support.hpp"

namespace dualeye {
namespace {


struct RunAccuracy {
  int acquired_frame = -1;  // first frame within 10 mm of the truth
  double median_mm = 1e9, median_deg = 1e9;
  int undetected_after = 0;
};

RunAccuracy track_rendered(const sim::RenderScenario& scenario, int frames, const TrackerConfig& config) {
  const sim::StereoRenderer renderer(scenario.scene);
  Tracker tracker(scenario.scene.rig, scenario.scene.marker, config);
  RunAccuracy acc;
  std::vector<double> mm, deg;
  for (int f = 0; f < frames; ++f) {
    const Transform truth = scenario.T_cam_marker(f / scenario.fps);
    const sim::StereoFrame frame = renderer.render(truth, 1000 + f);
    const TrackResult r = tracker.track(view_of(frame.left), view_of(frame.right));
    const double e_mm = (r.T_cam_marker.translation_mm - truth.translation_mm).norm();
    if (acc.acquired_frame < 0 && e_mm < 10) acc.acquired_frame = f;
    if (acc.acquired_frame >= 0) {
      mm.push_back(e_mm);
      deg.push_back(rotation_angle_deg(r.T_cam_marker.rotation, truth.rotation));
      acc.undetected_after += r.detected ? 0 : 1;
    }
  }
  if (!mm.empty()) {
    acc.median_mm = stats::median(mm);
    acc.median_deg = stats::median(deg);
  }
  return acc;
}

class TrackRendered : public ::testing::TestWithParam<std::string> {};

TEST_P(TrackRendered, AcquiresWithin15FramesThenHoldsThreeMillimetresAndOneAndAHalfDegrees) {
  const sim::RenderScenario& scenario = sim::find_render_scenario(GetParam());
  const RunAccuracy acc = track_rendered(scenario, scenario.frames, TrackerConfig{});
  std::printf("[ %s ] acquired at frame %d, median %.2f mm, %.2f deg, %d undetected\n", GetParam().c_str(),
              acc.acquired_frame, acc.median_mm, acc.median_deg, acc.undetected_after);
  ASSERT_GE(acc.acquired_frame, 0);
  EXPECT_LE(acc.acquired_frame, 15);
  EXPECT_LE(acc.median_mm, 3.0);
  EXPECT_LE(acc.median_deg, 1.5);
}

INSTANTIATE_TEST_SUITE_P(Scenes, TrackRendered,
                         ::testing::Values("pool", "turbid", "wide-lens", "big-marker", "dim"),
                         [](const auto& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

TEST(Tracker, RejectsFramesOfTheWrongSize) {
  const sim::RenderScenario& scenario = sim::find_render_scenario("pool");
  Tracker tracker(scenario.scene.rig, scenario.scene.marker, TrackerConfig{});
  const cv::Mat small(100, 100, CV_8UC3, cv::Scalar::all(0));
  EXPECT_THROW(tracker.track(view_of(small), view_of(small)), std::invalid_argument);
}

TEST(Tracker, SameSeedGivesTheSameTrack) {
  const sim::RenderScenario& scenario = sim::find_render_scenario("pool");
  const sim::StereoRenderer renderer(scenario.scene);
  const sim::StereoFrame frame = renderer.render(scenario.T_cam_marker(0), 3);
  Tracker a(scenario.scene.rig, scenario.scene.marker, TrackerConfig{});
  Tracker b(scenario.scene.rig, scenario.scene.marker, TrackerConfig{});
  for (int i = 0; i < 5; ++i) {
    const TrackResult ra = a.track(view_of(frame.left), view_of(frame.right));
    const TrackResult rb = b.track(view_of(frame.left), view_of(frame.right));
    EXPECT_EQ(ra.T_cam_marker.translation_mm, rb.T_cam_marker.translation_mm);
    EXPECT_EQ(ra.fitness, rb.fitness);
  }
}

// A live loop's deadline lever: fewer generations per frame take effect on the next frame, the leader's extra
// generations in proportion (18 of 9 per frame: 6 of 3), fewer evaluations are spent; out of range is refused.
TEST(Tracker, GenerationsPerFrameCanBeLoweredAndRaisedBetweenFrames) {
  const sim::RenderScenario& scenario = sim::find_render_scenario("pool");
  const sim::StereoRenderer renderer(scenario.scene);
  const sim::StereoFrame frame = renderer.render(scenario.T_cam_marker(0), 3);
  TrackerConfig config;  // 9 per frame, 18 for the leader
  ASSERT_EQ(config.ga.generations_per_frame, 9);
  ASSERT_EQ(config.ga.leader_generations, 18);
  Tracker tracker(scenario.scene.rig, scenario.scene.marker, config);
  const TrackResult full = tracker.track(view_of(frame.left), view_of(frame.right));
  EXPECT_EQ(full.generations, 9 + 18);
  tracker.set_generations_per_frame(3);
  const TrackResult low = tracker.track(view_of(frame.left), view_of(frame.right));
  EXPECT_EQ(low.generations, 3 + 6);
  EXPECT_LT(low.evaluations, full.evaluations);
  tracker.set_generations_per_frame(9);
  EXPECT_EQ(tracker.track(view_of(frame.left), view_of(frame.right)).generations, 9 + 18);
  EXPECT_THROW(tracker.set_generations_per_frame(0), std::invalid_argument);
  EXPECT_THROW(tracker.set_generations_per_frame(10), std::invalid_argument);
}

}  // namespace
}  // namespace dualeye
