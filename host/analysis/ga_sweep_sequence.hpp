// The sweep's default input: a built-in scenario rendered in memory with its truth, so `dualeye gasweep` runs
// without any files.
#pragma once

#include "host/analysis/ga_sweep.hpp"
#include "host/sim/scenarios.hpp"

namespace dualeye::analysis {

// Frames 0..frames-1 of the scenario at its frame rate. Progress on stderr.
SweepSequence render_sweep_sequence(const sim::RenderScenario& scenario, int frames);

}  // namespace dualeye::analysis
