#include "engine/vulkan/device_evolution.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <stdexcept>
#include <string>

#include "shaders/evolve_argmax.spv.h"
#include "shaders/evolve_breed.spv.h"
#include "shaders/evolve_compact.spv.h"
#include "shaders/evolve_count.spv.h"
#include "shaders/evolve_decode.spv.h"
#include "shaders/evolve_histogram.spv.h"
#include "shaders/evolve_place.spv.h"
#include "shaders/evolve_threshold.spv.h"
#include "shaders/evolve_uniform.spv.h"
#include "shaders/fitness_analytic.spv.h"

namespace dualeye::vk {
namespace {

constexpr std::uint32_t kGroup = 256;        // local_size_x of every evolve kernel
constexpr std::uint32_t kBlock = 1024;       // genes per workgroup of evolve_count / evolve_compact
constexpr std::uint32_t kHistogramSpan = 4096;  // genes per workgroup of evolve_histogram
constexpr std::uint32_t kResultWords = 2 + kGeneWords;

std::uint32_t groups(std::uint32_t items, std::uint32_t per_group) { return (items + per_group - 1) / per_group; }

// shaders/evolve_common.glsl's EvolvePush.
struct EvolvePush {
  std::uint32_t population, elites, bits, mutation_threshold, seed, frame, generation, first;
};

// A pipeline dispatched over a few fixed combinations of buffers (the two population buffers swap each
// generation): one descriptor set per combination, made on first use, so recording never updates a set.
class Kernel {
 public:
  Kernel(const VulkanContext& context, std::span<const std::uint32_t> spirv, std::uint32_t bindings,
         std::uint32_t push_bytes)
      : pipeline_(context, spirv, bindings, push_bytes, kMaxSets) {}

  void dispatch(VkCommandBuffer cmd, std::initializer_list<const DeviceBuffer*> buffers, const void* push,
                std::uint32_t group_count) {
    if (group_count == 0) return;
    std::vector<VkBuffer> key;
    for (const DeviceBuffer* b : buffers) key.push_back(b->handle());
    auto it = std::find_if(sets_.begin(), sets_.end(), [&](const auto& s) { return s.first == key; });
    if (it == sets_.end()) {
      if (sets_.size() == kMaxSets) throw std::logic_error("evolve kernel: more buffer combinations than sets");
      sets_.emplace_back(key, pipeline_.make_set(buffers));
      it = sets_.end() - 1;
    }
    pipeline_.dispatch(cmd, it->second, push, group_count);
  }

 private:
  static constexpr std::uint32_t kMaxSets = 4;
  ComputePipeline pipeline_;
  std::vector<std::pair<std::vector<VkBuffer>, VkDescriptorSet>> sets_;
};

}  // namespace

std::array<std::uint32_t, kGeneWords> pack_gene(const Gene& gene) {
  std::array<std::uint32_t, kGeneWords> words{};
  for (std::size_t w = 0; w < kGeneWords; ++w)
    words[w] = gene.field[2 * w] | static_cast<std::uint32_t>(gene.field[2 * w + 1]) << 16;
  return words;
}

Gene unpack_gene(const std::uint32_t* words) {
  Gene gene;
  for (std::size_t f = 0; f < 6; ++f) gene.field[f] = static_cast<std::uint16_t>(words[f / 2] >> (16 * (f % 2)));
  return gene;
}

// ---- AnalyticFitnessStage

struct AnalyticFitnessStage::Impl {
  struct Push {
    std::uint32_t first, count;
    std::array<std::uint32_t, kGeneWords> target;
  };
  Kernel kernel;
  std::array<std::uint32_t, kGeneWords> target;
};

AnalyticFitnessStage::AnalyticFitnessStage(const VulkanContext& context, const Gene& target)
    : impl_(new Impl{Kernel(context, fitness_analytic_spv, 2, sizeof(Impl::Push)), pack_gene(target)}) {}

AnalyticFitnessStage::~AnalyticFitnessStage() = default;

void AnalyticFitnessStage::record(VkCommandBuffer cmd, const DeviceBuffer& genes, const DeviceBuffer& fitness,
                                  std::uint32_t first, std::uint32_t count) {
  const Impl::Push push{first, count, impl_->target};
  impl_->kernel.dispatch(cmd, {&genes, &fitness}, &push, groups(count, kGroup));
}

// ---- KernelFitnessStage

struct KernelFitnessStage::Impl {
  struct DecodePush {  // shaders/evolve_decode.comp
    std::uint32_t first, count;
    float steps, e_max;
    float lo[3], hi[3];
  };
  struct PlacePush {
    std::uint32_t first, count;
  };
  FitnessKernel& fitness;
  DecodePush decode_push;
  DeviceBuffer poses, scratch;
  Kernel decode, place;
};

KernelFitnessStage::KernelFitnessStage(const VulkanContext& context, FitnessKernel& kernel, const GeneCodec& codec,
                                       std::uint32_t population) {
  const SearchBox& box = codec.box();
  const Impl::DecodePush decode_push{0,
                                     0,
                                     static_cast<float>(codec.max_field()),
                                     static_cast<float>(box.e_max),
                                     {static_cast<float>(box.x_mm[0]), static_cast<float>(box.y_mm[0]),
                                      static_cast<float>(box.z_mm[0])},
                                     {static_cast<float>(box.x_mm[1]), static_cast<float>(box.y_mm[1]),
                                      static_cast<float>(box.z_mm[1])}};
  impl_.reset(new Impl{kernel, decode_push,
                       DeviceBuffer(context, VkDeviceSize{population} * FitnessKernel::kPoseFloats * sizeof(float)),
                       DeviceBuffer(context, VkDeviceSize{population} * sizeof(float)),
                       Kernel(context, evolve_decode_spv, 2, sizeof(Impl::DecodePush)),
                       Kernel(context, evolve_place_spv, 2, sizeof(Impl::PlacePush))});
}

KernelFitnessStage::~KernelFitnessStage() = default;

void KernelFitnessStage::record(VkCommandBuffer cmd, const DeviceBuffer& genes, const DeviceBuffer& fitness,
                                std::uint32_t first, std::uint32_t count) {
  if (VkDeviceSize{count} * sizeof(float) > impl_->scratch.size())
    throw std::invalid_argument("KernelFitnessStage: more genes than the population it was made for");
  Impl::DecodePush decode_push = impl_->decode_push;
  decode_push.first = first;
  decode_push.count = count;
  impl_->decode.dispatch(cmd, {&genes, &impl_->poses}, &decode_push, groups(count, kGroup));
  compute_barrier(cmd);
  impl_->fitness.record(cmd, impl_->poses, impl_->scratch, count);
  compute_barrier(cmd);
  const Impl::PlacePush place_push{first, count};
  impl_->place.dispatch(cmd, {&impl_->scratch, &fitness}, &place_push, groups(count, kGroup));
}

// ---- DeviceEvolution

struct DeviceEvolution::Impl {
  Impl(const VulkanContext& context, const GaParams& params, DeviceFitnessStage& stage)
      : layout(wide::layout(params)),
        fitness_stage(stage),
        stream(context),
        genes{DeviceBuffer(context, VkDeviceSize{layout.population} * kGeneWords * 4),
              DeviceBuffer(context, VkDeviceSize{layout.population} * kGeneWords * 4)},
        fitness{DeviceBuffer(context, VkDeviceSize{layout.population} * 4),
                DeviceBuffer(context, VkDeviceSize{layout.population} * 4)},
        histogram(context, wide::kBins * 4),
        selection(context, 4 * 4),
        block_counts(context, VkDeviceSize{groups(layout.population, kBlock)} * 2 * 4),
        result(context, kResultWords * 4),
        uniform(context, evolve_uniform_spv, 1, sizeof(EvolvePush)),
        histogram_kernel(context, evolve_histogram_spv, 2, sizeof(EvolvePush)),
        threshold(context, evolve_threshold_spv, 2, sizeof(EvolvePush)),
        count(context, evolve_count_spv, 3, sizeof(EvolvePush)),
        compact(context, evolve_compact_spv, 6, sizeof(EvolvePush)),
        breed(context, evolve_breed_spv, 1, sizeof(EvolvePush)),
        argmax(context, evolve_argmax_spv, 3, sizeof(EvolvePush)) {
    // evolve_threshold zeroes the histogram after reading it; this is the zero of the first generation.
    std::memset(histogram.data(), 0, histogram.size());
  }

  EvolvePush push(std::uint32_t generation, std::uint32_t first) const {
    return {layout.population, layout.elites, layout.bits, layout.mutation_threshold, layout.seed,
            frame,             generation,    first};
  }

  void record_generation(VkCommandBuffer cmd, std::uint32_t generation) {
    const std::uint32_t n = layout.population, next = 1 - current;
    const EvolvePush p = push(generation, 0);
    histogram_kernel.dispatch(cmd, {&fitness[current], &histogram}, &p, groups(n, kHistogramSpan));
    compute_barrier(cmd);
    threshold.dispatch(cmd, {&histogram, &selection}, &p, 1);
    compute_barrier(cmd);
    count.dispatch(cmd, {&fitness[current], &selection, &block_counts}, &p, groups(n, kBlock));
    compute_barrier(cmd);
    compact.dispatch(cmd, {&genes[current], &fitness[current], &selection, &block_counts, &genes[next], &fitness[next]},
                     &p, groups(n, kBlock));
    compute_barrier(cmd);
    breed.dispatch(cmd, {&genes[next]}, &p, groups(n - layout.elites, kGroup));
    compute_barrier(cmd);
    fitness_stage.record(cmd, genes[next], fitness[next], layout.elites, n - layout.elites);
    compute_barrier(cmd);
    current = next;
  }

  wide::Layout layout;
  DeviceFitnessStage& fitness_stage;
  CommandStream stream;
  DeviceBuffer genes[2], fitness[2];
  DeviceBuffer histogram, selection, block_counts, result;
  Kernel uniform, histogram_kernel, threshold, count, compact, breed, argmax;
  std::uint32_t current = 0;  // which of genes/fitness holds the population
  std::uint32_t frame = 0;
  bool cold = true;
  float previous_best = 0;
};

DeviceEvolution::DeviceEvolution(const VulkanContext& context, const GaParams& params, DeviceFitnessStage& fitness)
    : impl_(std::make_unique<Impl>(context, params, fitness)) {}

DeviceEvolution::~DeviceEvolution() = default;

const wide::Layout& DeviceEvolution::layout() const { return impl_->layout; }

void DeviceEvolution::reset() { impl_->cold = true; }

DeviceFrameResult DeviceEvolution::evolve_frame(int generations, double detect_threshold,
                                                bool submit_every_generation) {
  Impl& s = *impl_;
  if (generations < 0) throw std::invalid_argument("generations: must be >= 0, got " + std::to_string(generations));
  const std::uint32_t n = s.layout.population;
  DeviceFrameResult out;
  out.stats.generations = generations;
  const std::uint32_t redraw_from =
      s.cold ? 0 : (static_cast<double>(s.previous_best) < detect_threshold ? n - s.layout.reseed : n);
  out.stats.reseeded = redraw_from < n;

  VkCommandBuffer cmd = s.stream.begin();
  const EvolvePush redraw = s.push(0, redraw_from);
  s.uniform.dispatch(cmd, {&s.genes[s.current]}, &redraw, groups(n - redraw_from, kGroup));
  compute_barrier(cmd);
  s.fitness_stage.record(cmd, s.genes[s.current], s.fitness[s.current], 0, n);
  compute_barrier(cmd);
  out.stats.evaluations = n;
  for (int g = 1; g <= generations; ++g) {
    if (submit_every_generation) {
      s.stream.submit_and_wait();
      cmd = s.stream.begin();
    }
    s.record_generation(cmd, static_cast<std::uint32_t>(g));
    out.stats.evaluations += n - s.layout.elites;
  }
  const EvolvePush p = s.push(0, 0);
  s.argmax.dispatch(cmd, {&s.genes[s.current], &s.fitness[s.current], &s.result}, &p, 1);
  compute_barrier(cmd);
  s.stream.submit_and_wait();
  s.cold = false;
  ++s.frame;

  const std::span<const std::uint32_t> result = s.result.as<const std::uint32_t>();
  out.best_index = result[0];
  out.best_fitness = std::bit_cast<float>(result[1]);
  out.best = unpack_gene(&result[2]);
  s.previous_best = out.best_fitness;
  return out;
}

std::vector<Gene> DeviceEvolution::population() const {
  const std::span<const std::uint32_t> words = impl_->genes[impl_->current].as<const std::uint32_t>();
  std::vector<Gene> genes(impl_->layout.population);
  for (std::size_t i = 0; i < genes.size(); ++i) genes[i] = unpack_gene(&words[kGeneWords * i]);
  return genes;
}

std::vector<float> DeviceEvolution::fitness() const {
  const std::span<const float> values = impl_->fitness[impl_->current].as<const float>();
  return {values.begin(), values.begin() + impl_->layout.population};
}

}  // namespace dualeye::vk
