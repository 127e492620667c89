// The elites of an RM-GA population, shared by the host GA (rmga) and the wide GA's twins (wide_rmga), so both
// read ga.population, ga.selection_rate and ga.mutation_rate the same way.
#pragma once

#include "dualeye/config.hpp"

namespace dualeye {

// round(selection_rate * population), clamped to [2, population - 1]: at least two parents and one child.
// Throws std::invalid_argument naming the key for a population under 4 or a rate out of range.
int elite_count(const GaParams& params);

}  // namespace dualeye
