// ga.search: wide. One population of the exact wide RM-GA (engine/ga/wide_rmga.hpp). While the backend scores
// on a Vulkan device the population lives there (DeviceEvolution: a frame of generations in one submission,
// only the best gene read back); otherwise the CPU twin scores through the backend. A device lost mid-frame
// hands the frame to the CPU twin, cold, on the backend's CPU fallback.
//
// ga.coarse_level > 1 on the CPU twin: the frame's tables are downsampled (engine/fitness/coarse_level.hpp) and
// every generation scores on them through a second backend of the same kind made for the coarse rig; then the
// ga.fine_genes best are scored again on the full tables (WideRmGa::rescore_best), and the best of those is the
// gene the refinement starts from. The device keeps scoring on the full tables (its kernels' time is not the
// bound there).
#pragma once

#include <array>
#include <memory>

#include "engine/ga/pose_search.hpp"
#include "engine/ga/wide_rmga.hpp"
#include "engine/segmentation/segmented_image.hpp"

namespace dualeye {

// generations_per_frame `auto` for the wide search: enough that a population of thousands climbs from a cold
// draw to the peak in a few frames (docs/tracking.md), few enough to stay in a frame on lavapipe.
inline constexpr int kWideAutoGenerations = 10;
inline int wide_generations(int per_frame) { return per_frame == 0 ? kWideAutoGenerations : per_frame; }

// What the coarse level's backend is made from: make_backend's fall-back keeps references to its arguments, so
// the search keeps this copy for as long as that backend lives.
struct CoarseSetup {
  StereoRig rig;
  Marker marker;
  FitnessParams fitness;
  int threads = 0;  // BackendOptions::threads
};

class WideSearch final : public PoseSearch {
 public:
  // Throws std::invalid_argument as wide::layout does, or for a coarse_level over 1 without `coarse` or with an
  // image smaller than one coarse pixel. The backend must outlive the search.
  WideSearch(const GeneCodec& codec, const GaParams& params, FitnessBackend& backend,
             const CoarseSetup* coarse = nullptr);
  ~WideSearch() override;

  void set_frame(const SegmentedImage& left, const SegmentedImage& right) override { frame_ = {&left, &right}; }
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
  struct Coarse;
  // The CPU twin's frame: on the coarse level and then rescored, or on the backend alone.
  WideFrameStats evolve_on_cpu(FitnessBackend& backend, double detect_threshold);

  GeneCodec codec_;
  int generations_;
  WideRmGa cpu_;
  std::unique_ptr<Device> device_;  // null: the CPU twin runs
  std::unique_ptr<Coarse> coarse_;  // null: ga.coarse_level 1
  std::array<const SegmentedImage*, 2> frame_{};
  Gene best_;
  double best_fitness_ = 0;
};

}  // namespace dualeye
