// What the tracker asks of a search over poses, whichever GA runs it (ga.search), so its per-frame path stays
// one line per stage.
#pragma once

#include <vector>

#include "dualeye/config.hpp"
#include "dualeye/gene.hpp"
#include "engine/fitness/backend.hpp"
#include "engine/ga/rmga.hpp"

namespace dualeye {

class PoseSearch {
 public:
  virtual ~PoseSearch() = default;
  // The frame's tables, given before evolve_frame, for a search that also scores on a level of its own (wide's
  // ga.coarse_level); they outlive the evolve_frame call. The others score through the backend alone.
  virtual void set_frame(const SegmentedImage& /*left*/, const SegmentedImage& /*right*/) {}
  // Evolves the surviving population on the frame the backend holds.
  virtual EvolveStats evolve_frame(FitnessBackend& backend, double detect_threshold) = 0;
  virtual void reset() = 0;  // the next frame starts cold, uniformly over the search box
  // Generations per frame from the next frame on (a live loop trading accuracy for its deadline): `per_frame`
  // for every population, `leader` more for the leading island where there is one. Both >= 0 (0 per_frame:
  // the search's own `auto`).
  virtual void set_generations(int per_frame, int leader) = 0;
  virtual const Gene& best() const = 0;
  virtual double best_fitness() const = 0;
  // The genes of the population best() came from (islands: the leader's), as evolved on the last frame.
  virtual std::vector<Gene> population() const = 0;
};

}  // namespace dualeye
