// ga.search: wide through the Tracker on rendered sequences: cold-start acquisition and accuracy against the
// renderer's truth on the CPU twin (simd) and on the Vulkan device (lavapipe in CI; no device is a failure),
// re-acquisition after a jump, repeatability, the device-loss hand-over and the config key.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "dualeye/tracker.hpp"
#include "engine/segmentation/segmented_image.hpp"
#include "engine/stats/quantile.hpp"
#include "engine/tracker/fallback_backend.hpp"
#include "engine/tracker/make_backend.hpp"
#include "engine/tracker/wide_search.hpp"
#include "engine/vulkan/vulkan_backend.hpp"
#include "host/files/config_file.hpp"
#include "dualeye/errors.hpp"
#include "host/io/image_view.hpp"
#include "host/sim/renderer.hpp"
#include "host/sim/scenarios.hpp"
#include "support/test_support.hpp"

namespace dualeye {
namespace {

using Truth = std::function<Transform(int frame)>;

struct TrackRun {
  std::vector<double> mm, deg;  // per frame, against the renderer's truth
  std::vector<int> generations;
  std::vector<bool> detected;
  double ms_per_frame = 0;  // Tracker::track, mean
};

TrackRun track_rendered(const sim::Scene& scene, const Truth& truth, int frames, const TrackerConfig& config) {
  const sim::StereoRenderer renderer(scene);
  Tracker tracker(scene.rig, scene.marker, config);
  TrackRun run;
  for (int f = 0; f < frames; ++f) {
    const Transform t = truth(f);
    const sim::StereoFrame frame = renderer.render(t, 1000 + f);
    const TrackResult r = tracker.track(view_of(frame.left), view_of(frame.right));
    run.ms_per_frame += r.times.frame_ms / frames;
    run.mm.push_back((r.T_cam_marker.translation_mm - t.translation_mm).norm());
    run.deg.push_back(rotation_angle_deg(r.T_cam_marker.rotation, t.rotation));
    run.generations.push_back(r.generations);
    run.detected.push_back(r.detected);
  }
  return run;
}

// The first frame at or after `from` within 10 mm of the truth; -1 if none.
int acquired_at(const TrackRun& run, int from = 0) {
  for (int f = from; f < static_cast<int>(run.mm.size()); ++f)
    if (run.mm[f] < 10) return f;
  return -1;
}

double median_from(const std::vector<double>& v, int from) {
  return stats::median(std::vector<double>(v.begin() + from, v.end()));
}

TrackerConfig wide_config(const std::string& backend, int population, int generations) {
  TrackerConfig config;
  config.backend = backend;
  config.ga.search = "wide";
  config.ga.population = population;
  config.ga.generations_per_frame = generations;
  return config;
}

Truth scenario_truth(const std::string& name) {
  const sim::RenderScenario& scenario = sim::find_render_scenario(name);
  return [&scenario](int f) { return scenario.T_cam_marker(f / scenario.fps); };
}
Truth pool_truth() { return scenario_truth("pool"); }

struct Bounds {
  int acquire_within;
  double median_mm, median_deg;
};

TrackRun expect_acquires_and_holds(const TrackerConfig& config, int frames, const Bounds& bounds,
                                   const std::string& scene = "pool") {
  const sim::RenderScenario& scenario = sim::find_render_scenario(scene);
  const TrackRun run = track_rendered(scenario.scene, scenario_truth(scene), frames, config);
  const int acquired = acquired_at(run);
  EXPECT_GE(acquired, 0) << "never within 10 mm";
  if (acquired < 0) return run;
  const double median_mm = median_from(run.mm, acquired), median_deg = median_from(run.deg, acquired);
  const double worst_mm = *std::max_element(run.mm.begin() + acquired, run.mm.end());
  std::printf("[ %s: wide %s %d x %s, coarse_level %d ] acquired at frame %d, then median %.2f mm (worst %.2f), %.2f deg, "
              "%.1f ms/frame\n",
              scene.c_str(), config.backend.c_str(), config.ga.population,
              config.ga.generations_per_frame == 0 ? "auto" : std::to_string(config.ga.generations_per_frame).c_str(),
              config.ga.coarse_level, acquired, median_mm,
              worst_mm, median_deg, run.ms_per_frame);
  EXPECT_LE(acquired, bounds.acquire_within);
  EXPECT_LE(median_mm, bounds.median_mm);
  EXPECT_LE(median_deg, bounds.median_deg);
  return run;
}

// `auto` on the CPU twin: the device's 10 generations on a frame that starts lost (the first, or after a best
// under detect_threshold), 2 on one that starts from a detected marker.
void expect_lost_frames_climb_longer(const TrackRun& run) {
  for (std::size_t f = 0; f < run.generations.size(); ++f) {
    const bool lost = f == 0 || !run.detected[f - 1];
    EXPECT_EQ(run.generations[f], lost ? kWideAutoGenerations : kWideCpuAutoGenerations) << "frame " << f;
  }
}

// The first frame detected (fitness over detect_threshold); the run's length if none.
int detected_at(const TrackRun& run) {
  const auto it = std::find(run.detected.begin(), run.detected.end(), true);
  return static_cast<int>(it - run.detected.begin());
}

// 16384 genes x `auto` (on the CPU twin 2 generations, 10 while lost) on the coarse level (4) with the pivots of
// the best, the default rates: over 150 frames, seeds 1-3 acquired at frame 0 and were detected from frame 1
// (docs/tracking.md, "Wide search"; scripts/results.sh wide). With 2 generations on lost frames too they were
// detected from frames 10-14.
TEST(TrackerWide, OnSimdAcquiresFromColdThenHoldsThreeMillimetres) {
  const TrackRun run = expect_acquires_and_holds(wide_config("simd", 16384, 0), 20, {2, 3.0, 2.0});
  expect_lost_frames_climb_longer(run);
  EXPECT_LE(detected_at(run), 2);
}

// The wide-angle rig, marker sweeping towards the image edges: without the pivots one population settled on a
// false rotation peak (47 deg median over 150 frames at 10 exact generations a frame). Seed 1 here: frame 1,
// 0.12 mm, 0.22 deg (frame 2 with 2 generations on the lost frames too).
TEST(TrackerWide, OnSimdTracksTheWideLensScene) {
  const TrackRun run = expect_acquires_and_holds(wide_config("simd", 16384, 0), 20, {4, 3.0, 2.0}, "wide-lens");
  expect_lost_frames_climb_longer(run);
}

// Half the genes: lavapipe shares this machine's two cores (about 570 ms a frame at 16384).
TEST(TrackerWide, OnVulkanAcquiresFromColdThenHoldsThreeMillimetres) {
  expect_acquires_and_holds(wide_config("vulkan", 8192, 0), 15, {5, 3.0, 2.0});
}

// The marker holds still, then jumps 150 mm sideways between two frames.
Truth jumping_truth(int jump_frame) {
  return [jump_frame](int f) {
    Transform t;
    t.translation_mm = {f < jump_frame ? -60.0 : 90.0, 10, 650};
    t.rotation = from_rpy_deg({4, -6, 10});
    return t;
  };
}

int frames_to_reacquire(const TrackerConfig& config) {
  constexpr int kJump = 5, kFrames = 8;
  const TrackRun run = track_rendered(sim::default_scene(), jumping_truth(kJump), kFrames, config);
  EXPECT_GE(acquired_at(run), 0);
  EXPECT_LT(acquired_at(run), kJump) << "not acquired before the jump";
  const int back = acquired_at(run, kJump);
  std::printf("[ %s %d ] 150 mm jump: back within 10 mm %d frame(s) after it, %.1f ms/frame\n",
              config.ga.search.c_str(), config.ga.population, back < 0 ? -1 : back - kJump, run.ms_per_frame);
  return back < 0 ? kFrames : back - kJump;
}

// The frame of the jump evolves the population converged before it; its best is then under detect_threshold, so
// the next frame redraws part of it over the box and finds the marker. The default islands were back on the
// jump frame itself (their explorers restart over the whole box anyway): printed, not asserted against.
TEST(TrackerWide, ALargePopulationReacquiresA150MillimetreJumpWithinTwoFrames) {
  EXPECT_LE(frames_to_reacquire(wide_config("simd", 16384, 0)), 1);
  frames_to_reacquire(TrackerConfig{});
}

TEST(TrackerWide, SameSeedGivesTheSameTrackOnTheCpuTwin) {
  const sim::RenderScenario& pool = sim::find_render_scenario("pool");
  const TrackerConfig config = wide_config("simd", 1024, 4);
  const TrackRun a = track_rendered(pool.scene, pool_truth(), 3, config);
  const TrackRun b = track_rendered(pool.scene, pool_truth(), 3, config);
  EXPECT_EQ(a.mm, b.mm);
  EXPECT_EQ(a.deg, b.deg);
}

// A wide search on the Vulkan device behind make_backend's fall-back, fed rendered frames of the default scene.
struct OnDevice {
  const sim::Scene scene = sim::default_scene();
  // make_backend's fall-back factory keeps references to its arguments: they must outlive the backend.
  const FitnessParams fitness;
  std::vector<std::string> notices;
  std::unique_ptr<FitnessBackend> backend;
  FallbackBackend* fallback = nullptr;  // null: no Vulkan device
  const GeneCodec codec{SearchBox{}, 12};
  const WideCpuSetup cpu{scene.rig, scene.marker, fitness, 0};
  const sim::StereoRenderer renderer{scene};
  SegmentedImage images[2];

  OnDevice() {
    BackendOptions options;
    options.notice = [this](const std::string& line) { notices.push_back(line); };
    backend = make_backend("vulkan", scene.rig, scene.marker, fitness, options);
    fallback = dynamic_cast<FallbackBackend*>(backend.get());
  }
  std::string why_not() const {
    return "no Vulkan device (CI installs lavapipe): " + (notices.empty() ? "" : notices.back());
  }
  void lose_the_device() { dynamic_cast<VulkanBackend&>(fallback->active()).simulate_device_loss(); }
  // One frame as the tracker runs it: both images to the backend and to the search (the CPU twin's coarse level
  // after a loss), then the search's frame.
  EvolveStats frame(WideSearch& search, const Transform& truth, std::uint64_t noise_seed) {
    const sim::StereoFrame rendered = renderer.render(truth, noise_seed);
    segment_into(view_of(rendered.left), scene.marker.classes, images[0]);
    segment_into(view_of(rendered.right), scene.marker.classes, images[1]);
    backend->set_frame(images[0], images[1]);
    search.set_frame(images[0], images[1]);
    return search.evolve_frame(*backend, fitness.detect_threshold);
  }
};

TEST(TrackerWide, DeviceLossHandsTheFrameToTheCpuTwinWithOneNotice) {
  OnDevice d;
  ASSERT_NE(d.fallback, nullptr) << d.why_not();
  const Truth truth = pool_truth();
  // 10 generations on both sides of the loss (auto is 10 on the device, 2 on the CPU twin): the hand-over is what
  // is tested here, and the raw gene, unrefined, needs the climb of 10 to be within 10 mm in 7 frames.
  WideSearch search(d.codec, wide_config("vulkan", 16384, 10).ga, *d.backend, &d.cpu);
  ASSERT_TRUE(search.on_device());
  const auto error_mm_of_frame = [&](int f) {
    d.frame(search, truth(f), 2000 + f);
    return (d.codec.decode(search.best()).translation_mm - truth(f).translation_mm).norm();
  };
  for (int f = 0; f < 3; ++f) error_mm_of_frame(f);
  d.lose_the_device();
  std::vector<double> after;
  for (int f = 3; f < 10; ++f) after.push_back(error_mm_of_frame(f));
  EXPECT_FALSE(search.on_device());
  EXPECT_STREQ(d.backend->name(), "simd");
  const long losses = std::count_if(d.notices.begin(), d.notices.end(),
                                    [](const std::string& n) { return n.find("lost") != std::string::npos; });
  EXPECT_EQ(losses, 1);
  // Cold on the CPU twin, it acquires again as from a cold start.
  std::printf("after the loss, on simd from cold: %.1f mm on the first frame, %.1f mm on the last\n", after.front(),
              after.back());
  EXPECT_LT(after.back(), 10.0);
}

// A loss in a call the search does not make (Tracker::evaluate scores through the same backend): the fall-back
// hands over at once and destroys the Vulkan backend, so the search's device-resident population must go first,
// and the next frame runs cold on the CPU twin (before, the search kept objects of the destroyed device).
TEST(TrackerWide, DeviceLostInTheBackendsOwnCallDropsTheDevicePopulationFirst) {
  OnDevice d;
  ASSERT_NE(d.fallback, nullptr) << d.why_not();
  const GaParams ga = wide_config("vulkan", 1024, 2).ga;
  WideSearch search(d.codec, ga, *d.backend, &d.cpu);
  ASSERT_TRUE(search.on_device());
  d.frame(search, pool_truth()(0), 3000);
  d.lose_the_device();
  const std::vector<Transform> poses(4, pool_truth()(1));
  std::vector<double> values(poses.size());
  d.backend->evaluate(poses, values);  // lost on the device, scored on simd
  EXPECT_TRUE(d.fallback->fell_back());
  EXPECT_FALSE(search.on_device()) << "the search still holds the destroyed device's population";
  EXPECT_GT(values[0], d.fitness.detect_threshold);
  // Cold on the CPU twin: lost, so `auto` would run 10; this config's 2 run, over every gene of a fresh draw.
  const EvolveStats after = d.frame(search, pool_truth()(1), 3001);
  EXPECT_TRUE(after.reseeded);
  EXPECT_EQ(after.evaluations, 1024 + 2 * (1024 - wide::layout(ga).elites) + ga.fine_genes);
}

TEST(TrackerWide, ValidationNamesTheKey) {
  const sim::Scene scene = sim::default_scene();
  const auto message = [&](const TrackerConfig& config) {
    try {
      Tracker(scene.rig, scene.marker, config);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  TrackerConfig unknown;
  unknown.ga.search = "wider";
  EXPECT_EQ(message(unknown), "ga.search: must be islands or wide, got 'wider'");
  EXPECT_EQ(message(wide_config("simd", 3, 10)), "ga.population: must be in 4..1048576, got 3");
}

TEST(TrackerWide, ConfigFileReadsTheSearchKey) {
  const test::ScratchDir dir("tracker-wide");
  test::write_text(dir / "wide.yml", "ga: {search: wide, population: 8192, generations_per_frame: auto}\n");
  const ConfigFile config = load_config(dir / "wide.yml");
  EXPECT_EQ(config.tracker.ga.search, "wide");
  EXPECT_EQ(config.tracker.ga.population, 8192);
  EXPECT_EQ(config.tracker.ga.generations_per_frame, 0);
  EXPECT_EQ(load_config((test::write_text(dir / "none.yml", "backend: simd\n"), dir / "none.yml")).tracker.ga.search,
            "islands");
  test::write_text(dir / "bad.yml", "ga: {search: sideways}\n");
  try {
    load_config(dir / "bad.yml");
    ADD_FAILURE() << "expected a UsageError";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), dir / "bad.yml" + ": ga.search: must be islands or wide, got 'sideways'");
  }
}

}  // namespace
}  // namespace dualeye
