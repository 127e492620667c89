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
//
// Pivots (CPU twin, ga.pivot_rate > 0): one population's bit operators cannot leave a false peak where some
// spheres match and the rest do not (engine/ga/rmga.hpp), so after each frame lround(pivot_rate * (N - E))
// genes of the tail are replaced by pivot moves of the best gene (engine/ga/pivot_move.hpp), scored with the
// rest on the next frame; a turn that matches every sphere then outscores the false peak and breeds.
#pragma once

#include <array>
#include <memory>
#include <random>
#include <vector>

#include "engine/ga/pose_search.hpp"
#include "engine/ga/wide_rmga.hpp"
#include "engine/segmentation/segmented_image.hpp"

namespace dualeye {

// generations_per_frame `auto` for the wide search. On the device: enough that a population of thousands climbs
// from a cold draw to the peak in a few frames (docs/tracking.md), few enough to stay in a frame on lavapipe. On
// the CPU twin while tracking: what keeps 16384 genes in a 33 ms frame on two cores at the default coarse level
// (each frame scores all of them once, then each generation its children; the population carries the climb
// across frames). On the CPU twin while lost (WideRmGa::lost): the device's number. With 2 there the pool scene's
// population took 10-14 frames to climb over the detection threshold, the islands 0-1; with 10 it takes 1, at
// 50-80 ms for each lost frame.
inline constexpr int kWideAutoGenerations = 10;
inline constexpr int kWideCpuAutoGenerations = 2;
inline int wide_generations(int per_frame, bool on_device, bool lost) {
  if (per_frame != 0) return per_frame;
  return on_device || lost ? kWideAutoGenerations : kWideCpuAutoGenerations;
}

// What the CPU twin's additions are made from: the coarse level's backend (make_backend's fall-back keeps
// references to its arguments, so the search keeps this copy for as long as that backend lives) and the
// pivots of the best gene.
struct WideCpuSetup {
  StereoRig rig;
  Marker marker;
  FitnessParams fitness;
  int threads = 0;  // BackendOptions::threads
  // The twin's breeding, its genes' decoding and the coarse level's downsampling split over it (the same
  // population either way); null: on the calling thread. It must outlive the search.
  WorkerPool* pool = nullptr;
};

class FallbackBackend;

class WideSearch final : public PoseSearch {
 public:
  // Throws std::invalid_argument as wide::layout does, or for a coarse_level over 1 without `cpu` or with an
  // image smaller than one coarse pixel. The backend must outlive the search. No `cpu`: no pivots either. On a
  // Vulkan backend behind make_backend's fall-back, a device lost in any of the backend's calls drops the
  // population there before the device goes, and the next frame starts cold on the CPU twin.
  WideSearch(const GeneCodec& codec, const GaParams& params, FitnessBackend& backend,
             const WideCpuSetup* cpu = nullptr);
  ~WideSearch() override;

  void set_frame(const SegmentedImage& left, const SegmentedImage& right) override { frame_ = {&left, &right}; }
  EvolveStats evolve_frame(FitnessBackend& backend, double detect_threshold) override;
  void reset() override;
  void set_generations(int per_frame, int /*leader: one population*/) override {
    per_frame_ = per_frame;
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
  void pivot_the_best();
  void drop_device();

  GeneCodec codec_;
  int per_frame_;  // generations_per_frame, 0: auto
  WideRmGa cpu_;
  std::unique_ptr<Device> device_;  // null: the CPU twin runs
  FallbackBackend* handover_ = nullptr;  // the fall-back whose hand-over drops device_, while it is on the device
  std::unique_ptr<Coarse> coarse_;  // null: ga.coarse_level 1
  WorkerPool* pool_ = nullptr;       // WideCpuSetup::pool
  std::array<const SegmentedImage*, 2> frame_{};
  std::vector<Eigen::Vector3d> pivots_marker_mm_;  // empty: no pivots
  std::size_t pivot_genes_ = 0;
  double pivot_max_deg_ = 0;
  std::mt19937_64 pivot_rng_;
  Gene best_;
  double best_fitness_ = 0;
};

}  // namespace dualeye
