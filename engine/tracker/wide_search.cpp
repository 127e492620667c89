#include "engine/tracker/wide_search.hpp"

#include "engine/tracker/fallback_backend.hpp"
#include "engine/vulkan/device_evolution.hpp"
#include "engine/vulkan/vulkan_backend.hpp"

namespace dualeye {
namespace {

// The Vulkan backend doing the scoring, bare or behind the fall-back make_backend puts around it; else null.
VulkanBackend* scoring_vulkan(FitnessBackend& backend) {
  if (auto* fallback = dynamic_cast<FallbackBackend*>(&backend)) return dynamic_cast<VulkanBackend*>(&fallback->active());
  return dynamic_cast<VulkanBackend*>(&backend);
}

EvolveStats as_evolve_stats(const WideFrameStats& s) { return {s.generations, s.evaluations, s.reseeded}; }

}  // namespace

struct WideSearch::Device {
  Device(VulkanBackend& vulkan, const GeneCodec& codec, const GaParams& params)
      : backend(vulkan),
        stage(vulkan.context(), vulkan.kernel(), codec, static_cast<std::uint32_t>(params.population)),
        evolution(vulkan.context(), params, stage) {}

  VulkanBackend& backend;
  vk::KernelFitnessStage stage;
  vk::DeviceEvolution evolution;
};

WideSearch::WideSearch(const GeneCodec& codec, const GaParams& params, FitnessBackend& backend)
    : codec_(codec),
      generations_(wide_generations(params.generations_per_frame)),
      cpu_(params) {
  if (VulkanBackend* vulkan = scoring_vulkan(backend)) device_ = std::make_unique<Device>(*vulkan, codec, params);
}

WideSearch::~WideSearch() = default;

EvolveStats WideSearch::evolve_frame(FitnessBackend& backend, double detect_threshold) {
  if (device_) {
    try {
      vk::DeviceFrameResult r;
      device_->backend.run_on_device([&] { r = device_->evolution.evolve_frame(generations_, detect_threshold); });
      best_ = r.best;
      best_fitness_ = r.best_fitness;
      return as_evolve_stats(r.stats);
    } catch (const VulkanDeviceLost&) {
      // The backend now counts as lost, so its next call hands over to the CPU backend and says so (one
      // notice line). The population died with the device: the twin starts cold, before the backend (and so
      // the context these objects use) goes.
      device_.reset();
      cpu_.reset();
    }
  }
  const WideFrameStats stats = cpu_.evolve_frame(backend_fitness(backend, codec_), generations_, detect_threshold);
  best_ = cpu_.best();
  best_fitness_ = cpu_.best_fitness();
  return as_evolve_stats(stats);
}

std::vector<Gene> WideSearch::population() const {
  if (device_) return device_->evolution.population();
  return {cpu_.population().begin(), cpu_.population().end()};
}

void WideSearch::reset() {
  cpu_.reset();
  if (device_) device_->evolution.reset();
}

}  // namespace dualeye
