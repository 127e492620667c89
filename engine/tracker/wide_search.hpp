// ga.search: wide. One population of the exact wide RM-GA (engine/ga/wide_rmga.hpp). While the backend scores
// on a Vulkan device the population lives there (DeviceEvolution: a frame of generations in one submission,
// only the best gene read back); otherwise the CPU twin scores through the backend. A device lost mid-frame
// hands the frame to the CPU twin, cold, on the backend's CPU fallback.
#pragma once

#include <memory>

#include "engine/ga/pose_search.hpp"
#include "engine/ga/wide_rmga.hpp"

namespace dualeye {

// generations_per_frame `auto` for the wide search: enough that a population of thousands climbs from a cold
// draw to the peak in a few frames (docs/tracking.md), few enough to stay in a frame on lavapipe.
inline constexpr int kWideAutoGenerations = 10;
inline int wide_generations(int per_frame) { return per_frame == 0 ? kWideAutoGenerations : per_frame; }

class WideSearch final : public PoseSearch {
 public:
  // Throws std::invalid_argument as wide::layout does. The backend must outlive the search.
  WideSearch(const GeneCodec& codec, const GaParams& params, FitnessBackend& backend);
  ~WideSearch() override;

  EvolveStats evolve_frame(FitnessBackend& backend, double detect_threshold) override;
  void reset() override;
  void set_generations(int per_frame, int /*leader: one population*/) override {
    generations_ = wide_generations(per_frame);
  }
  const Gene& best() const override { return best_; }
  double best_fitness() const override { return best_fitness_; }
  std::vector<Gene> population() const override;  // read back from the device when it runs there
  bool on_device() const { return device_ != nullptr; }

 private:
  struct Device;

  GeneCodec codec_;
  int generations_;
  WideRmGa cpu_;
  std::unique_ptr<Device> device_;  // null: the CPU twin runs
  Gene best_;
  double best_fitness_ = 0;
};

}  // namespace dualeye
