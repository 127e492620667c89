#include "engine/ga/elite_count.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/model/shown.hpp"

namespace dualeye {

int elite_count(const GaParams& params) {
  if (params.population < 4)
    throw std::invalid_argument("ga.population: must be >= 4, got " + std::to_string(params.population));
  if (!(params.selection_rate > 0 && params.selection_rate < 1))
    throw std::invalid_argument("ga.selection_rate: must be in (0, 1), got " + shown(params.selection_rate));
  if (!(params.mutation_rate >= 0 && params.mutation_rate <= 1))
    throw std::invalid_argument("ga.mutation_rate: must be in [0, 1], got " + shown(params.mutation_rate));
  const int elites = static_cast<int>(std::lround(params.selection_rate * params.population));
  return std::clamp(elites, 2, params.population - 1);
}

}  // namespace dualeye
