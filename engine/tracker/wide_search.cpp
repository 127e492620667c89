#include "engine/tracker/wide_search.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/fitness/coarse_level.hpp"
#include "engine/ga/pivot_move.hpp"
#include "engine/tracker/fallback_backend.hpp"
#include "engine/tracker/make_backend.hpp"
#include "engine/vulkan/device_evolution.hpp"
#include "engine/vulkan/vulkan_backend.hpp"

namespace dualeye {
namespace {

// The Vulkan backend doing the scoring, bare or behind the fall-back make_backend puts around it; else null.
VulkanBackend* scoring_vulkan(FitnessBackend& backend) {
  if (auto* fallback = dynamic_cast<FallbackBackend*>(&backend))
    return dynamic_cast<VulkanBackend*>(&fallback->active());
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
  WideCpuSetup setup;
  SegmentedImage images[2];
  std::unique_ptr<FitnessBackend> backend;
};

WideSearch::WideSearch(const GeneCodec& codec, const GaParams& params, FitnessBackend& backend,
                       const WideCpuSetup* cpu)
    : codec_(codec),
      per_frame_(params.generations_per_frame),
      cpu_(params) {
  if (cpu != nullptr) {
    pool_ = cpu->pool;
    cpu_.set_pool(pool_);
  }
  if (params.coarse_level > 1) {
    if (cpu == nullptr) throw std::invalid_argument("ga.coarse_level: the wide search was given no CPU setup");
    WideCpuSetup setup = *cpu;
    setup.rig = coarse_rig(cpu->rig, params.coarse_level);
    coarse_ = std::make_unique<Coarse>(Coarse{params.coarse_level, static_cast<std::uint32_t>(params.fine_genes),
                                              std::move(setup), {}, nullptr});
  }
  if (cpu != nullptr && params.pivot_rate > 0) {
    for (const Sphere& sphere : cpu->marker.spheres) pivots_marker_mm_.push_back(sphere.center_marker_mm);
    const std::uint32_t children = cpu_.layout().population - cpu_.layout().elites;
    // One slot short of the children: replace_tail keeps the best's slot.
    pivot_genes_ = std::min<std::size_t>(std::lround(params.pivot_rate * children), children - 1);
    pivot_max_deg_ = params.pivot_max_deg;
    pivot_rng_.seed(params.seed);
  }
  if (VulkanBackend* vulkan = scoring_vulkan(backend)) {
    device_ = std::make_unique<Device>(*vulkan, codec, params);
    handover_ = dynamic_cast<FallbackBackend*>(&backend);
    if (handover_) handover_->set_before_handover([this] { drop_device(); });
  }
}

WideSearch::~WideSearch() {
  if (handover_) handover_->set_before_handover({});
}

// The population died with the device: the twin starts cold, before the backend (and so the context these
// objects use) goes.
void WideSearch::drop_device() {
  device_.reset();
  cpu_.reset();
  if (handover_) handover_->set_before_handover({});
  handover_ = nullptr;
}

EvolveStats WideSearch::evolve_frame(FitnessBackend& backend, double detect_threshold) {
  if (device_) {
    try {
      vk::DeviceFrameResult r;
      const int generations = wide_generations(per_frame_, true, false);
      device_->backend.run_on_device([&] { r = device_->evolution.evolve_frame(generations, detect_threshold); });
      best_ = r.best;
      best_fitness_ = r.best_fitness;
      return as_evolve_stats(r.stats);
    } catch (const VulkanDeviceLost&) {
      // The backend now counts as lost, so its next call hands over to the CPU backend and says so (one
      // notice line).
      drop_device();
    }
  }
  const WideFrameStats stats = evolve_on_cpu(backend, detect_threshold);
  pivot_the_best();
  best_ = cpu_.best();
  best_fitness_ = cpu_.best_fitness();
  return as_evolve_stats(stats);
}

WideFrameStats WideSearch::evolve_on_cpu(FitnessBackend& backend, double detect_threshold) {
  const int generations = wide_generations(per_frame_, false, cpu_.lost(detect_threshold));
  if (!coarse_) return cpu_.evolve_frame(backend_fitness(backend, codec_, pool_), generations, detect_threshold);
  if (frame_[0] == nullptr) throw std::logic_error("WideSearch: ga.coarse_level needs set_frame before evolve_frame");
  Coarse& c = *coarse_;
  if (!c.backend) c.backend = make_backend(backend.name(), c.setup.rig, c.setup.marker, c.setup.fitness,
                                           BackendOptions{{}, c.setup.threads, {}});
  run_parts(pool_, 2, [&](std::size_t cam) { downsample_into(*frame_[cam], c.factor, c.images[cam]); });
  c.backend->set_frame(c.images[0], c.images[1]);
  WideFrameStats stats =
      cpu_.evolve_frame(backend_fitness(*c.backend, codec_, pool_), generations, detect_threshold);
  stats.evaluations += cpu_.rescore_best(backend_fitness(backend, codec_, pool_), c.fine_genes);
  return stats;
}

void WideSearch::pivot_the_best() {
  if (pivot_genes_ == 0) return;
  std::vector<Gene> moves(pivot_genes_);
  for (Gene& g : moves) g = pivot_move(codec_, cpu_.best(), pivots_marker_mm_, pivot_max_deg_, pivot_rng_);
  cpu_.replace_tail(moves);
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
