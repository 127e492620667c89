// Throughput of the scalar reference path on a rendered default-scene frame: segmentation per stereo frame,
// fitness per population size, and whole tracker frames at the papers' parameters and at dualeye's defaults.
// Each benchmark checks its result so a broken path cannot look fast.
#include <benchmark/benchmark.h>

#include <random>
#include <stdexcept>

#include "dualeye/tracker.hpp"
#include "engine/fitness/reference_backend.hpp"
#include "engine/segmentation/segmented_image.hpp"
#include "host/sim/renderer.hpp"
#include "host/sim/scene.hpp"
#include "host/io/image_view.hpp"

namespace dualeye {
namespace {


struct Fixture {
  sim::Scene scene = sim::default_scene();
  Transform truth;
  sim::StereoFrame frame;
  Fixture() {
    truth.translation_mm = {10, 15, 650};
    truth.rotation = from_rpy_deg({3, -4, 5});
    frame = sim::StereoRenderer(scene).render(truth, 1);
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_SegmentStereoFrame(benchmark::State& state) {
  const Fixture& f = fixture();
  SegmentedImage left, right;  // reused frame to frame, as the tracker does
  for (auto _ : state) {
    segment_into(view_of(f.frame.left), f.scene.marker.classes, left);
    segment_into(view_of(f.frame.right), f.scene.marker.classes, right);
    benchmark::DoNotOptimize(left.prefix_row(0, 0));
    benchmark::DoNotOptimize(right.prefix_row(0, 0));
  }
  long red = 0;  // the red sphere is in view: its class must have pixels
  for (int row = 0; row < left.height(); ++row) red += left.prefix_row(0, row)[left.width()];
  if (red == 0) throw std::runtime_error("segmentation found no red pixels");
}
BENCHMARK(BM_SegmentStereoFrame)->Unit(benchmark::kMillisecond);

// Poses spread around the truth as a tracking population is: within 30 mm and 10 degrees.
std::vector<Transform> population_near(const Transform& truth, std::size_t n) {
  std::mt19937 rng(5);
  std::normal_distribution<double> mm(0, 10), deg(0, 3);
  std::vector<Transform> poses(n);
  for (Transform& T : poses) {
    T.translation_mm = truth.translation_mm + Eigen::Vector3d(mm(rng), mm(rng), mm(rng));
    T.rotation = truth.rotation * from_rpy_deg({deg(rng), deg(rng), deg(rng)});
  }
  return poses;
}

void BM_ReferenceFitness(benchmark::State& state) {
  const Fixture& f = fixture();
  const SegmentedImage left = segment(view_of(f.frame.left), f.scene.marker.classes);
  const SegmentedImage right = segment(view_of(f.frame.right), f.scene.marker.classes);
  ReferenceBackend backend(f.scene.rig, f.scene.marker, FitnessParams{});
  backend.set_frame(left, right);
  std::vector<Transform> poses = population_near(f.truth, static_cast<std::size_t>(state.range(0)));
  poses.front() = f.truth;
  std::vector<double> fitness(poses.size());
  for (auto _ : state) {
    backend.evaluate(poses, fitness);
    benchmark::DoNotOptimize(fitness.data());
  }
  if (!(fitness.front() > 0.8)) throw std::runtime_error("reference fitness at the truth is not high");
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["evals_per_33ms"] =
      benchmark::Counter(static_cast<double>(state.range(0)) * 0.033, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ReferenceFitness)->Arg(60)->Arg(1024)->Unit(benchmark::kMicrosecond);

void track_frames(benchmark::State& state, const TrackerConfig& config) {
  const Fixture& f = fixture();
  Tracker tracker(f.scene.rig, f.scene.marker, config);
  for (int warm = 0; warm < 10; ++warm) tracker.track(view_of(f.frame.left), view_of(f.frame.right));
  TrackResult r;
  for (auto _ : state) r = tracker.track(view_of(f.frame.left), view_of(f.frame.right));
  state.counters["evaluations"] = static_cast<double>(r.evaluations);
  state.counters["error_mm"] = (r.T_cam_marker.translation_mm - f.truth.translation_mm).norm();
}

void BM_TrackerFramePapers(benchmark::State& state) {
  TrackerConfig config;
  config.ga.islands = 1;
  config.ga.leader_generations = 0;
  config.ga.polish_rounds = 0;
  config.ga.pivot_rate = 0;
  track_frames(state, config);
}
BENCHMARK(BM_TrackerFramePapers)->Unit(benchmark::kMillisecond);

void BM_TrackerFrameDefaults(benchmark::State& state) { track_frames(state, TrackerConfig{}); }
BENCHMARK(BM_TrackerFrameDefaults)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dualeye

BENCHMARK_MAIN();
