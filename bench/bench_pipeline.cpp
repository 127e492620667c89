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

// max_error_mm: what the configuration is known to reach on this still frame; the papers' single population can
// settle on a false peak (docs/tracking.md), so its rows only report their error.
void track_frames(benchmark::State& state, TrackerConfig config, const std::string& backend, double max_error_mm) {
  const perf::BenchFrame& f = perf::bench_frame();
  config.backend = backend;
  Tracker tracker(f.scene.rig, f.scene.marker, config);
  const auto track = [&] { return tracker.track(view_of(f.images.left), view_of(f.images.right)); };
  // Then on until locked on: the papers' single population of 60 can take many frames from a cold start.
  int warm = 0;
  for (; warm < 10; ++warm) track();
  for (; warm < 1000 && !track().detected; ++warm) {
  }
  TrackResult r;
  for (auto _ : state) r = track();
  const double error_mm = (r.T_cam_marker.translation_mm - f.T_cam_marker_truth.translation_mm).norm();
  if (!(error_mm < max_error_mm)) state.SkipWithError(("tracker is " + std::to_string(error_mm) + " mm off").c_str());
  state.counters["evaluations"] = static_cast<double>(r.evaluations);
  state.counters["error_mm"] = error_mm;
  state.SetLabel(tracker.backend_name());
}

// The defaults without issue 5's per-frame additions (lighting adaptation, sub-pixel refinement), so one run
// shows what Steps 3-4 of the tracker cost.
TrackerConfig unrefined_config() {
  TrackerConfig config;
  config.adaptation.enabled = false;
  config.refine.enabled = false;
  return config;
}

constexpr double kAny = 1e9;
BENCHMARK_CAPTURE(track_frames, papers_reference, papers_tracker_config(), std::string("reference"), kAny)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(track_frames, papers_auto, papers_tracker_config(), std::string("auto"), kAny)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(track_frames, defaults_reference, TrackerConfig{}, std::string("reference"), 10.0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(track_frames, defaults_auto, TrackerConfig{}, std::string("auto"), 10.0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(track_frames, unrefined_auto, unrefined_config(), std::string("auto"), 10.0)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dualeye

BENCHMARK_MAIN();
