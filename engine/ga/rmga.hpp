// Real-time multi-step GA (RM-GA): a population of pose genes that survives from frame to frame, so a few
// generations per video frame follow a moving marker. Per frame: re-score the survivors on the new images,
// then per generation keep the top `selection_rate` unchanged (elites) and replace the rest by two-point
// crossover of rank-selected elites with bit mutation, or (a `pivot_rate` share of the children) by a pivot
// move: the parent's marker turned about one sphere centre, or about the axis through two. Bit operators
// cannot make the coupled change of rotation and translation that takes a pose with one or two spheres
// matched (fitness ~1/3, ~2/3: the false peaks of this fitness) to one with all matched; a pivot move keeps
// the matched spheres where they are and turns the rest.
#pragma once

#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "dualeye/config.hpp"
#include "dualeye/gene.hpp"
#include "engine/fitness/backend.hpp"

namespace dualeye {

struct EvolveStats {
  int generations = 0;
  long evaluations = 0;
  bool reseeded = false;  // part of the population was redrawn over the whole box (marker lost)
};

class RmGa {
 public:
  // Throws std::invalid_argument for an unusable population or rate. `pivots_marker_mm`: the sphere centres
  // (marker frame) that pivot moves turn the marker about; empty disables them.
  RmGa(const GeneCodec& codec, const GaParams& params, std::vector<Eigen::Vector3d> pivots_marker_mm = {});

  // One frame on the backend's current images. `detect_threshold`: under it after the previous frame, part of
  // the population is redrawn so a lost marker is found again.
  EvolveStats evolve_frame(FitnessBackend& backend, double detect_threshold);
  void reset();  // cold start: the next frame draws the whole population uniformly
  void set_generations_per_frame(int generations) { params_.generations_per_frame = generations; }
  // More generations on the same frame, after evolve_frame; returns the evaluations spent.
  long refine(FitnessBackend& backend, int generations);
  // Pattern search on the best gene: each field moved by +-1, 2, 4, ... 32 steps, one batch per round, the
  // best move taken while it improves (at most `rounds`). The GA's random operators rarely make the small
  // single-field moves (a millimetre of depth) that the last step up a narrow peak needs. Returns evaluations.
  long polish(FitnessBackend& backend, int rounds);

  // Sorted best first after evolve_frame.
  std::span<const Gene> population() const { return genes_; }
  std::span<const double> fitness() const { return fitness_; }
  const Gene& best() const { return genes_.front(); }
  double best_fitness() const { return fitness_.empty() ? 0.0 : fitness_.front(); }
  int elite_count() const { return elites_; }

 private:
  Gene random_gene();
  Gene offspring();
  Gene pivot_move(const Gene& parent);
  int pick_parent();
  void score(FitnessBackend& backend, std::size_t first);
  void rank();
  void one_generation(FitnessBackend& backend);

  GeneCodec codec_;
  GaParams params_;
  int elites_;
  std::mt19937_64 rng_;
  std::vector<Gene> genes_;
  std::vector<double> fitness_;
  std::vector<Eigen::Vector3d> pivots_marker_mm_;
  std::vector<Transform> poses_;  // scratch: decoded genes handed to the backend
};

}  // namespace dualeye
