// DeviceEvolution against its CPU twin WideRmGa, bit for bit on the exact analytic fitness, and against the
// renderer's pose on the image fitness. Runs on whatever Vulkan device there is (lavapipe in CI); no device is
// a failure, not a skip.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdio>
#include <memory>

#include "engine/ga/wide_rmga.hpp"
#include "engine/segmentation/segmented_image.hpp"
#include "engine/vulkan/device_evolution.hpp"
#include "host/io/image_view.hpp"
#include "host/perf/bench_frame.hpp"
#include "host/sim/renderer.hpp"
#include "host/sim/scene.hpp"

namespace dualeye {
namespace {

class DeviceEvolutionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    try {
      context_ = std::make_unique<vk::VulkanContext>("");
    } catch (const std::exception& e) {
      FAIL() << "no usable Vulkan device (CI installs lavapipe: mesa-vulkan-drivers): " << e.what();
    }
  }
  std::unique_ptr<vk::VulkanContext> context_;
};

GaParams params_for(int population, unsigned seed) {
  GaParams p;
  p.population = population;
  p.seed = seed;
  return p;
}

// Frames of G generations on both twins, compared after every frame. detect_threshold is chosen so that the
// first frames redraw their tail (the best is still under it) and the later ones do not.
void expect_twins_identical(const vk::VulkanContext& context, int population, const std::vector<int>& generations,
                            double detect_threshold, bool submit_every_generation = false) {
  const Gene target{{1234, 3001, 77, 2048, 4000, 513}};
  const GaParams params = params_for(population, 21);
  WideRmGa cpu(params);
  const GeneFitness cpu_fitness = analytic_fitness(target);
  vk::AnalyticFitnessStage stage(context, target);
  vk::DeviceEvolution device(context, params, stage);
  bool some_reseeded = false, some_not = false;
  for (std::size_t frame = 0; frame < generations.size(); ++frame) {
    const WideFrameStats expected = cpu.evolve_frame(cpu_fitness, generations[frame], detect_threshold);
    const vk::DeviceFrameResult got = device.evolve_frame(generations[frame], detect_threshold, submit_every_generation);
    SCOPED_TRACE("population " + std::to_string(population) + ", frame " + std::to_string(frame));
    EXPECT_EQ(got.stats.reseeded, expected.reseeded);
    EXPECT_EQ(got.stats.evaluations, expected.evaluations);
    if (frame > 0) (expected.reseeded ? some_reseeded : some_not) = true;
    const std::vector<Gene> genes = device.population();
    const std::vector<float> fitness = device.fitness();
    ASSERT_EQ(genes.size(), cpu.population().size());
    std::size_t gene_mismatches = 0, fitness_mismatches = 0, first_mismatch = genes.size();
    for (std::size_t i = 0; i < genes.size(); ++i) {
      const bool gene_differs = genes[i] != cpu.population()[i];
      // Bit patterns, not values: identical means identical.
      const bool fitness_differs = std::bit_cast<std::uint32_t>(fitness[i]) != std::bit_cast<std::uint32_t>(cpu.fitness()[i]);
      gene_mismatches += gene_differs;
      fitness_mismatches += fitness_differs;
      if ((gene_differs || fitness_differs) && first_mismatch == genes.size()) first_mismatch = i;
    }
    ASSERT_EQ(gene_mismatches, 0u) << "first at " << first_mismatch;
    ASSERT_EQ(fitness_mismatches, 0u) << "first at " << first_mismatch;
    EXPECT_EQ(got.best_index, cpu.best_index());
    EXPECT_EQ(got.best, cpu.best());
    EXPECT_EQ(std::bit_cast<std::uint32_t>(got.best_fitness), std::bit_cast<std::uint32_t>(cpu.best_fitness()));
  }
  EXPECT_TRUE(some_reseeded) << "no frame after the first redrew its tail: the test misses that path";
  EXPECT_TRUE(some_not);
}

TEST_F(DeviceEvolutionTest, BitIdenticalToTheCpuTwinAt4096Genes) {
  expect_twins_identical(*context_, 4096, {6, 6, 0, 6, 6, 6, 6, 6}, 0.995);
}

TEST_F(DeviceEvolutionTest, BitIdenticalToTheCpuTwinAt65536Genes) {
  expect_twins_identical(*context_, 65536, {5, 5, 5, 5, 5, 5}, 0.98);
}

TEST_F(DeviceEvolutionTest, BitIdenticalWhenEachGenerationIsItsOwnSubmission) {
  expect_twins_identical(*context_, 1000, {4, 4, 4, 4, 4, 4, 4, 4}, 0.97, true);
}

TEST_F(DeviceEvolutionTest, FindsTheRenderedMarkerWithTheImageFitnessKernel) {
  const perf::BenchFrame& f = perf::bench_frame();
  const sim::Scene& scene = f.scene;
  const Transform& truth = f.T_cam_marker_truth;
  vk::FitnessKernel kernel(*context_, scene.rig, scene.marker, FitnessParams{});
  kernel.set_frame(f.left, f.right);
  const GeneCodec codec(SearchBox{}, 12);
  // 16384 genes, 10 frames of 10 generations: every seed of 1..4 ended within 0.7 mm and 0.35 degrees
  // (4096 genes left one of four on a false peak, 15 mm and 39 degrees off).
  const std::uint32_t population = 16384;
  vk::KernelFitnessStage stage(*context_, kernel, codec, population);
  vk::DeviceEvolution device(*context_, params_for(population, 1), stage);
  vk::DeviceFrameResult r;
  for (int f = 0; f < 10; ++f) r = device.evolve_frame(10, FitnessParams{}.detect_threshold);
  const Transform best = codec.decode(r.best);
  const double error_mm = (best.translation_mm - truth.translation_mm).norm();
  std::printf("device: best fitness %.4f, error %.2f mm, %.2f deg\n", r.best_fitness, error_mm,
              best.rotation.angularDistance(truth.rotation) * 180 / M_PI);
  EXPECT_LT(error_mm, 3.0);
  EXPECT_LT(best.rotation.angularDistance(truth.rotation) * 180 / M_PI, 2.0);
  // Only the best came back: it must be the population's best as read back whole.
  const std::vector<float> fitness = device.fitness();
  EXPECT_EQ(r.best_fitness, *std::max_element(fitness.begin(), fitness.end()));
  EXPECT_EQ(device.population()[r.best_index], r.best);
}

// The kernel stage scores the same buffers every generation, so its descriptor set is reused and a frame far
// longer than FitnessKernel's ring of sets (kRecordsPerSubmission) is still one submission.
TEST_F(DeviceEvolutionTest, FortyGenerationsOfTheImageFitnessInOneSubmission) {
  const sim::Scene scene = sim::default_scene();
  Transform truth;
  truth.translation_mm = {-20, 10, 700};
  truth.rotation = from_rpy_deg({-5, 3, 8});
  const sim::StereoFrame frame = sim::StereoRenderer(scene).render(truth, 2);
  vk::FitnessKernel kernel(*context_, scene.rig, scene.marker, FitnessParams{});
  kernel.set_frame(segment(view_of(frame.left), scene.marker.classes),
                   segment(view_of(frame.right), scene.marker.classes));
  const GeneCodec codec(SearchBox{}, 12);
  const std::uint32_t population = 16384;
  vk::KernelFitnessStage stage(*context_, kernel, codec, population);
  vk::DeviceEvolution device(*context_, params_for(population, 3), stage);
  static_assert(40 + 1 > vk::FitnessKernel::kRecordsPerSubmission);
  const vk::DeviceFrameResult r = device.evolve_frame(40, FitnessParams{}.detect_threshold);
  EXPECT_EQ(r.stats.generations, 40);
  const Transform best = codec.decode(r.best);
  const double error_mm = (best.translation_mm - truth.translation_mm).norm();
  const double error_deg = best.rotation.angularDistance(truth.rotation) * 180 / M_PI;
  std::printf("40 generations, one submission: best fitness %.4f, error %.2f mm, %.2f deg\n", r.best_fitness,
              error_mm, error_deg);
  // One cold frame, not the ten of the test above: acquired (as the tracker counts it), not yet polished.
  EXPECT_LT(error_mm, 10.0);
  EXPECT_LT(error_deg, 5.0);
}

}  // namespace
}  // namespace dualeye
