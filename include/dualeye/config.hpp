// Tracker parameters, the in-memory form of the contract's config file (every key optional).
#pragma once

#include <string>

#include "dualeye/gene.hpp"
#include "dualeye/pose.hpp"

namespace dualeye {

struct GaParams {
  int population = 60;
  int generations_per_frame = 9;  // 0 means `auto`: as many as fit frame_budget_ms
  double selection_rate = 0.6;    // top fraction kept unchanged (elites) and used as parents
  double mutation_rate = 0.01;    // per bit, for the offspring
  int bits = 12;
  unsigned seed = 1;
  double frame_budget_ms = 25.0;  // for `auto`: evolution time per frame (33 ms frame less capture, I/O)
  // When the best fitness is under the detection threshold, this fraction of the non-elite genes is redrawn
  // uniformly over the whole search box each frame, so a lost marker is found again.
  double reseed_fraction = 0.5;
};

struct FitnessParams {
  double detect_threshold = 0.6;
  double ring_scale = 1.5;  // outer radius of the negative ring, as a multiple of the projected radius
};

struct TrackerConfig {
  SearchBox search;
  GaParams ga;
  FitnessParams fitness;
  std::string backend = "auto";  // auto | cpu | reference | simd | vulkan
};

// Throws std::invalid_argument naming the key (e.g. "ga.selection_rate") when a value is out of range.
void validate(const TrackerConfig& config);

}  // namespace dualeye
