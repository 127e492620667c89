// Several independent RM-GA populations (islands) on the same frames. One population converges on one peak,
// and this marker's fitness has false ones (one sphere matched scores ~1/3; a rotation about the red-blue
// axis that slides green in depth scores ~0.85 against ~0.99 at the truth). The island with the best gene
// leads and gives the pose; the others keep exploring: an island that has climbed the leader's peak, or that
// has trailed it for `island_restart_frames`, starts again from a uniform draw over the search box. The leader
// then runs `leader_generations` more generations on the frame and a pattern search on its best gene. Those
// extra rounds can hold the lead on a false peak that no explorer reaches in its frames: a leader that has never
// been detected since it started, and has stayed under detection for `leader_restart_frames`, starts again as
// well. One that was detected and then fell under (a sphere hidden, the marker out of view) keeps its pose.
#pragma once

#include <vector>

#include "engine/ga/pose_search.hpp"
#include "engine/ga/rmga.hpp"

namespace dualeye {

class IslandSearch final : public PoseSearch {
 public:
  IslandSearch(const GeneCodec& codec, const GaParams& params, const std::vector<Eigen::Vector3d>& pivots_marker_mm);

  EvolveStats evolve_frame(FitnessBackend& backend, double detect_threshold) override;
  void reset() override;
  void set_generations(int per_frame, int leader) override;

  const Gene& best() const override { return islands_[leader_].best(); }
  double best_fitness() const override { return islands_[leader_].best_fitness(); }
  std::vector<Gene> population() const override {
    const std::span<const Gene> genes = islands_[leader_].population();
    return {genes.begin(), genes.end()};
  }
  int leader() const { return leader_; }
  const RmGa& island(int i) const { return islands_[i]; }
  int island_count() const { return static_cast<int>(islands_.size()); }

 private:
  bool on_leaders_peak(int i) const;
  void restart(int i);
  void restart_explorers();

  GeneCodec codec_;
  int restart_frames_;
  int leader_restart_frames_;
  int leader_generations_;
  int polish_rounds_;
  std::vector<RmGa> islands_;
  std::vector<int> age_;     // frames since the island last started from scratch
  std::vector<bool> seen_;  // whether the island has given a detected pose since it started
  int leader_ = 0;
  int frames_under_ = 0;  // frames in a row whose pose was under detection
};

}  // namespace dualeye
