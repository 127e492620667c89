// Tracker parameters, the in-memory form of the contract's config file (every key optional).
#pragma once

#include <string>

#include "dualeye/gene.hpp"
#include "dualeye/pose.hpp"

namespace dualeye {

struct GaParams {
  // islands: the RM-GA islands below, on any backend. wide: one large population of the exact wide RM-GA,
  // kept on the Vulkan device when the backend scores there (docs/tracking.md, "Wide search").
  std::string search = "islands";
  int population = 60;
  // 0 means `auto`: islands run as many as fit frame_budget_ms, wide a fixed 10.
  int generations_per_frame = 9;
  double selection_rate = 0.6;    // top fraction kept unchanged (elites) and used as parents
  double mutation_rate = 0.01;    // per bit, for the offspring
  int bits = 12;
  unsigned seed = 1;
  double frame_budget_ms = 25.0;  // for `auto`: evolution time per frame (33 ms frame less capture, I/O)
  // When the best fitness is under the detection threshold, this fraction of the non-elite genes is redrawn
  // uniformly over the whole search box each frame, so a lost marker is found again.
  double reseed_fraction = 0.5;
  // Independent populations of `population` genes each; the best one gives the pose, the others explore so a
  // false peak of the fitness is left for the true one (docs/tracking.md has the measurements). 1: the papers'.
  int islands = 6;
  // Share of the children made by a pivot move (the marker turned about one or two of its spheres, see
  // engine/ga/rmga.hpp) instead of crossover and mutation; 0: the papers' operators only.
  double pivot_rate = 0.3;
  double pivot_max_deg = 45;
  int island_restart_frames = 8;  // an exploring island that has not taken the lead by then starts again
  int leader_generations = 18;    // extra generations per frame for the island whose best gene is the pose
  int polish_rounds = 8;          // pattern-search rounds on the leader's best gene per frame (0: none)
};

struct FitnessParams {
  double detect_threshold = 0.6;
  double ring_scale = 1.5;  // outer radius of the negative ring, as a multiple of the projected radius
};

struct TrackerConfig {
  SearchBox search;
  GaParams ga;
  FitnessParams fitness;
  std::string backend = "auto";  // auto | cpu | reference | simd | vulkan (docs/performance.md)
  // Vulkan device: an index ("1") or part of its name ("h100"); empty: the first discrete GPU, else the first.
  std::string device;
  int cpu_threads = 0;  // simd worker threads for large populations; 0: one per hardware thread
};

// Throws std::invalid_argument naming the key (e.g. "ga.selection_rate") when a value is out of range.
void validate(const TrackerConfig& config);

}  // namespace dualeye
