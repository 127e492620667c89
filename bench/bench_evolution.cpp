// The wide RM-GA at 65,536 genes, one frame of G generations per iteration on a rendered default-scene frame:
// on the device with one submission per frame against one submission (a host round trip) per generation,
// with the image fitness kernel and with the analytic test fitness (which leaves the evolution kernels'
// own cost), and the CPU twin with the SIMD backend. The population survives from iteration to iteration, as
// from frame to frame. Each benchmark checks its best fitness, so a broken path cannot look fast.
#include <benchmark/benchmark.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "engine/fitness/simd/simd_backend.hpp"
#include "engine/ga/wide_rmga.hpp"
#include "engine/vulkan/device_evolution.hpp"
#include "host/perf/bench_frame.hpp"

namespace dualeye {
namespace {

constexpr int kPopulation = 65536;
constexpr int kGenerations = 10;
const Gene kAnalyticTarget{{1234, 3001, 77, 2048, 4000, 513}};

// The bench frame (host/perf/bench_frame.hpp) and the default gene codec.
struct Fixture {
  const sim::Scene& scene = perf::bench_frame().scene;
  const SegmentedImage& left = perf::bench_frame().left;
  const SegmentedImage& right = perf::bench_frame().right;
  GeneCodec codec{SearchBox{}, 12};
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

GaParams wide_params() {
  GaParams p;
  p.population = kPopulation;
  return p;
}

void set_counters(benchmark::State& state, long evaluations_per_frame) {
  state.counters["generations_per_s"] =
      benchmark::Counter(kGenerations, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["evals_per_33ms"] = benchmark::Counter(static_cast<double>(evaluations_per_frame) * 0.033,
                                                        benchmark::Counter::kIsIterationInvariantRate);
}

void check_best(float best, float at_least, const char* what) {
  if (!(best >= at_least)) throw std::runtime_error(std::string(what) + ": best fitness " + std::to_string(best));
}

// range(0): 0 one submission per frame, 1 one per generation. range(1): 0 image fitness, 1 analytic.
void BM_DeviceFrame(benchmark::State& state) {
  const Fixture& f = fixture();
  const bool per_generation = state.range(0) == 1, analytic = state.range(1) == 1;
  vk::VulkanContext context("");
  vk::FitnessKernel kernel(context, f.scene.rig, f.scene.marker, FitnessParams{});
  kernel.set_frame(f.left, f.right);
  std::unique_ptr<vk::DeviceFitnessStage> stage;
  if (analytic) stage = std::make_unique<vk::AnalyticFitnessStage>(context, kAnalyticTarget);
  else stage = std::make_unique<vk::KernelFitnessStage>(context, kernel, f.codec, kPopulation);
  vk::DeviceEvolution evolution(context, wide_params(), *stage);
  vk::DeviceFrameResult r = evolution.evolve_frame(kGenerations, 0.6);  // cold start outside the timing
  for (auto _ : state) r = evolution.evolve_frame(kGenerations, 0.6, per_generation);
  check_best(r.best_fitness, analytic ? 0.99f : 0.8f, "device evolution");
  set_counters(state, r.stats.evaluations);
  state.SetLabel(context.info().name + (per_generation ? ", submit per generation" : ", one submission"));
}
BENCHMARK(BM_DeviceFrame)
    ->ArgsProduct({{0, 1}, {0}})
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_DeviceFrame)->ArgsProduct({{0, 1}, {1}})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CpuTwinSimdFrame(benchmark::State& state) {
  const Fixture& f = fixture();
  SimdBackend backend(f.scene.rig, f.scene.marker, FitnessParams{});
  backend.set_frame(f.left, f.right);
  WideRmGa ga(wide_params());
  const GeneFitness fitness = backend_fitness(backend, f.codec);
  WideFrameStats stats = ga.evolve_frame(fitness, kGenerations, 0.6);
  for (auto _ : state) stats = ga.evolve_frame(fitness, kGenerations, 0.6);
  check_best(ga.best_fitness(), 0.8f, "cpu twin");
  set_counters(state, stats.evaluations);
  state.SetLabel(backend.target());
}
BENCHMARK(BM_CpuTwinSimdFrame)->Iterations(3)->Unit(benchmark::kMillisecond)->UseRealTime();

// The CPU twin's own cost (selection, breeding) with a fitness that costs almost nothing.
void BM_CpuTwinAnalyticFrame(benchmark::State& state) {
  WideRmGa ga(wide_params());
  const GeneFitness fitness = analytic_fitness(kAnalyticTarget);
  WideFrameStats stats = ga.evolve_frame(fitness, kGenerations, 0.6);
  for (auto _ : state) stats = ga.evolve_frame(fitness, kGenerations, 0.6);
  check_best(ga.best_fitness(), 0.99f, "cpu twin, analytic");
  set_counters(state, stats.evaluations);
}
BENCHMARK(BM_CpuTwinAnalyticFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace dualeye

BENCHMARK_MAIN();
