#include "dualeye/config.hpp"

namespace dualeye {

TrackerConfig papers_tracker_config() {
  TrackerConfig config;
  GaParams& ga = config.ga;
  ga.search = "islands";
  ga.islands = 1;
  ga.population = 60;
  ga.generations_per_frame = 9;
  ga.selection_rate = 0.6;
  ga.mutation_rate = 0.01;
  ga.leader_generations = 0;
  ga.polish_rounds = 0;
  ga.pivot_rate = 0;
  // The papers scored the best gene on the pixel fitness with fixed hue classes: neither step issue 5 put
  // after the GA.
  config.refine.enabled = false;
  config.adaptation.enabled = false;
  return config;
}

}  // namespace dualeye
