// The wide RM-GA (engine/ga/wide_rmga.hpp) resident on the device: the population never leaves it, and a
// frame of G generations (redraw, score, then G x select, breed, score children, then argmax) is recorded into
// one command buffer and submitted once, so its cost is the kernels', not G host round trips. Only the best
// gene and its fitness are read back. Given the same fitness values it is bit-identical to the CPU twin
// WideRmGa (tests/test_device_evolution.cpp).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "dualeye/config.hpp"
#include "dualeye/gene.hpp"
#include "engine/ga/wide_rmga.hpp"
#include "engine/vulkan/context.hpp"
#include "engine/vulkan/fitness_kernel.hpp"

namespace dualeye::vk {

// Population layout on the device: three words per gene, word w = field 2w | field 2w+1 << 16.
inline constexpr std::size_t kGeneWords = 3;
std::array<std::uint32_t, kGeneWords> pack_gene(const Gene& gene);
Gene unpack_gene(const std::uint32_t* words);

// How DeviceEvolution scores genes: record() appends dispatches writing the fitness (float) of
// genes[first, first + count) to fitness[first, first + count). The caller puts a barrier after it.
class DeviceFitnessStage {
 public:
  virtual ~DeviceFitnessStage() = default;
  virtual void record(VkCommandBuffer cmd, const DeviceBuffer& genes, const DeviceBuffer& fitness,
                      std::uint32_t first, std::uint32_t count) = 0;
};

// shaders/fitness_analytic.comp: dualeye::analytic_fitness(target) on the device, exact.
class AnalyticFitnessStage final : public DeviceFitnessStage {
 public:
  AnalyticFitnessStage(const VulkanContext& context, const Gene& target);
  ~AnalyticFitnessStage() override;
  void record(VkCommandBuffer cmd, const DeviceBuffer& genes, const DeviceBuffer& fitness, std::uint32_t first,
              std::uint32_t count) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The image fitness: genes decoded to float poses (shaders/evolve_decode.comp), scored by the FitnessKernel
// into a scratch buffer, placed into the population's fitness. The kernel's frame is set by its owner. Every
// record() scores the same two buffers, so the kernel reuses one descriptor set and a submission holds any
// number of generations.
class KernelFitnessStage final : public DeviceFitnessStage {
 public:
  KernelFitnessStage(const VulkanContext& context, FitnessKernel& kernel, const GeneCodec& codec,
                     std::uint32_t population);
  ~KernelFitnessStage() override;
  void record(VkCommandBuffer cmd, const DeviceBuffer& genes, const DeviceBuffer& fitness, std::uint32_t first,
              std::uint32_t count) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct DeviceFrameResult {
  WideFrameStats stats;
  Gene best;
  float best_fitness = 0;
  std::uint32_t best_index = 0;
};

class DeviceEvolution {
 public:
  // Throws std::invalid_argument as wide::layout does; the context and stage must outlive it.
  DeviceEvolution(const VulkanContext& context, const GaParams& params, DeviceFitnessStage& fitness);
  ~DeviceEvolution();
  DeviceEvolution(const DeviceEvolution&) = delete;
  DeviceEvolution& operator=(const DeviceEvolution&) = delete;

  // One frame, one submission. `submit_every_generation`: the same work, submitted and waited for after each
  // generation (to measure what the single submission saves). Throws std::invalid_argument for generations < 0.
  DeviceFrameResult evolve_frame(int generations, double detect_threshold, bool submit_every_generation = false);
  void reset();  // the next frame is a cold start

  const wide::Layout& layout() const;
  // Whole population and fitness, read back (tests).
  std::vector<Gene> population() const;
  std::vector<float> fitness() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dualeye::vk
