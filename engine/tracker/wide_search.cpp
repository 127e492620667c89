#include "engine/tracker/wide_search.hpp"

#include <stdexcept>

#include "engine/fitness/coarse_level.hpp"
#include "engine/tracker/fallback_backend.hpp"
#include "engine/tracker/make_backend.hpp"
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

// The coarse level: its setup (the rig already scaled), its tables, and its backend, made on the first frame the
// CPU twin scores (of the kind scoring then: simd after a lost device).
struct WideSearch::Coarse {
  int factor;
  std::uint32_t fine_genes;
  CoarseSetup setup;
  SegmentedImage images[2];
  std::unique_ptr<FitnessBackend> backend;
};

WideSearch::WideSearch(const GeneCodec& codec, const GaParams& params, FitnessBackend& backend,
                       const CoarseSetup* coarse)
    : codec_(codec),
      generations_(wide_generations(params.generations_per_frame)),
      cpu_(params) {
  if (params.coarse_level > 1) {
    if (coarse == nullptr) throw std::invalid_argument("ga.coarse_level: the wide search was given no coarse setup");
    CoarseSetup setup = *coarse;
    setup.rig = coarse_rig(coarse->rig, params.coarse_level);
    coarse_ = std::make_unique<Coarse>(Coarse{params.coarse_level, static_cast<std::uint32_t>(params.fine_genes),
                                              std::move(setup), {}, nullptr});
  }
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
  const WideFrameStats stats = evolve_on_cpu(backend, detect_threshold);
  best_ = cpu_.best();
  best_fitness_ = cpu_.best_fitness();
  return as_evolve_stats(stats);
}

WideFrameStats WideSearch::evolve_on_cpu(FitnessBackend& backend, double detect_threshold) {
  if (!coarse_) return cpu_.evolve_frame(backend_fitness(backend, codec_), generations_, detect_threshold);
  if (frame_[0] == nullptr) throw std::logic_error("WideSearch: ga.coarse_level needs set_frame before evolve_frame");
  Coarse& c = *coarse_;
  if (!c.backend) c.backend = make_backend(backend.name(), c.setup.rig, c.setup.marker, c.setup.fitness,
                                           BackendOptions{{}, c.setup.threads, {}});
  downsample_into(*frame_[0], c.factor, c.images[0]);
  downsample_into(*frame_[1], c.factor, c.images[1]);
  c.backend->set_frame(c.images[0], c.images[1]);
  WideFrameStats stats = cpu_.evolve_frame(backend_fitness(*c.backend, codec_), generations_, detect_threshold);
  stats.evaluations += cpu_.rescore_best(backend_fitness(backend, codec_), c.fine_genes);
  return stats;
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
