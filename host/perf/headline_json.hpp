// The JSON of `dualeye bench --json FILE` (docs/performance.md): {"machine": ..., "results": [{"backend",
// "population", "evals_per_s", "agrees_with_reference", ...}]}.
#pragma once

#include <string>

#include "host/perf/headline.hpp"

namespace dualeye::perf {

// Throws InputError naming the file when it cannot be written.
void write_headline_json(const std::string& path, const HeadlineReport& report);

}  // namespace dualeye::perf
