// Fitness throughput per backend and population on the bench frame (host/perf/bench_frame.hpp). Every row
// checks its result against the scalar reference on the same poses, so a broken backend cannot look fast; a
// backend that is unavailable here (vulkan without a device) fails its rows with the reason.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "engine/fitness/agreement.hpp"
#include "engine/tracker/fallback_backend.hpp"
#include "engine/tracker/make_backend.hpp"
#include "host/perf/bench_frame.hpp"

namespace dualeye {
namespace {

void BM_Fitness(benchmark::State& state, const std::string& name) {
  const perf::BenchFrame& f = perf::bench_frame();
  std::string notices;
  BackendOptions options;
  options.notice = [&](const std::string& line) { notices += line + "; "; };
  const auto backend = make_backend(name, f.scene.rig, f.scene.marker, {}, options);
  const auto* fallback = dynamic_cast<const FallbackBackend*>(backend.get());
  const std::string active = fallback ? fallback->active().name() : backend->name();
  if (active != name) {
    state.SkipWithError((name + " unavailable: " + notices).c_str());
    return;
  }
  backend->set_frame(f.left, f.right);
  const auto poses = perf::population_near(f.T_cam_marker_truth, static_cast<std::size_t>(state.range(0)));
  std::vector<double> fitness(poses.size()), truth(poses.size());
  for (auto _ : state) {
    backend->evaluate(poses, fitness);
    benchmark::DoNotOptimize(fitness.data());
  }
  const auto reference = make_backend("reference", f.scene.rig, f.scene.marker, {});
  reference->set_frame(f.left, f.right);
  reference->evaluate(poses, truth);
  double max_diff = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) max_diff = std::max(max_diff, std::abs(fitness[i] - truth[i]));
  if (!(max_diff <= agreement_tolerance(name)) || !(truth.front() > 0.8)) {
    state.SkipWithError(("disagrees with the reference by " + std::to_string(max_diff)).c_str());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["evals_per_33ms"] =
      benchmark::Counter(static_cast<double>(state.range(0)) * 0.033, benchmark::Counter::kIsIterationInvariantRate);
}

void populations(benchmark::internal::Benchmark* b) {
  for (int n : {60, 1024, 16384, 65536}) b->Arg(n);
  b->Unit(benchmark::kMicrosecond)->UseRealTime();
}

BENCHMARK_CAPTURE(BM_Fitness, reference, std::string("reference"))->Apply(populations);
BENCHMARK_CAPTURE(BM_Fitness, simd, std::string("simd"))->Apply(populations);
BENCHMARK_CAPTURE(BM_Fitness, vulkan, std::string("vulkan"))->Apply(populations);

}  // namespace
}  // namespace dualeye

BENCHMARK_MAIN();
