// The rest of a frame's work on the bench frame (host/perf/bench_frame.hpp): segmentation per stereo frame,
// and whole tracker frames at the papers' GA parameters and at dualeye's defaults, each on the reference and on
// `auto` (simd here, vulkan on a discrete GPU), so the ratio is measured in one run. Each benchmark checks its
// result so a broken path cannot look fast.
#include <benchmark/benchmark.h>

#include <stdexcept>
#include <string>

#include "dualeye/tracker.hpp"
#include "host/io/image_view.hpp"
#include "host/perf/bench_frame.hpp"

namespace dualeye {
namespace {

void BM_SegmentStereoFrame(benchmark::State& state) {
  const perf::BenchFrame& f = perf::bench_frame();
  SegmentedImage left, right;  // reused frame to frame, as the tracker does
  for (auto _ : state) {
    segment_into(view_of(f.images.left), f.scene.marker.classes, left);
    segment_into(view_of(f.images.right), f.scene.marker.classes, right);
    benchmark::DoNotOptimize(left.prefix_row(0, 0));
    benchmark::DoNotOptimize(right.prefix_row(0, 0));
  }
  long red = 0;  // the red sphere is in view: its class must have pixels
  for (int row = 0; row < left.height(); ++row) red += left.prefix_row(0, row)[left.width()];
  if (red == 0) throw std::runtime_error("segmentation found no red pixels");
}
BENCHMARK(BM_SegmentStereoFrame)->Unit(benchmark::kMillisecond);

void track_frames(benchmark::State& state, TrackerConfig config, const std::string& backend) {
  const perf::BenchFrame& f = perf::bench_frame();
  config.backend = backend;
  Tracker tracker(f.scene.rig, f.scene.marker, config);
  for (int warm = 0; warm < 10; ++warm) tracker.track(view_of(f.images.left), view_of(f.images.right));
  TrackResult r;
  for (auto _ : state) r = tracker.track(view_of(f.images.left), view_of(f.images.right));
  const double error_mm = (r.T_cam_marker.translation_mm - f.T_cam_marker_truth.translation_mm).norm();
  if (!(error_mm < 10)) state.SkipWithError(("tracker is " + std::to_string(error_mm) + " mm off").c_str());
  state.counters["evaluations"] = static_cast<double>(r.evaluations);
  state.counters["error_mm"] = error_mm;
  state.SetLabel(tracker.backend_name());
}

TrackerConfig papers_config() {
  TrackerConfig config;
  config.ga.islands = 1;
  config.ga.leader_generations = 0;
  config.ga.polish_rounds = 0;
  config.ga.pivot_rate = 0;
  return config;
}

BENCHMARK_CAPTURE(track_frames, papers_reference, papers_config(), std::string("reference"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(track_frames, papers_auto, papers_config(), std::string("auto"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(track_frames, defaults_reference, TrackerConfig{}, std::string("reference"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(track_frames, defaults_auto, TrackerConfig{}, std::string("auto"))->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dualeye

BENCHMARK_MAIN();
