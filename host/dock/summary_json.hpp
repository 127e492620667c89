// summary.json of `dualeye dock`: the outcome of one run, or of N seeded runs with the success rate.
#pragma once

#include <string>
#include <vector>

#include "host/dock/dock_run.hpp"

namespace dualeye::dock {

struct DockSummary {
  std::string scenario, vehicle, controller;
  std::uint64_t seed = 1;            // the first run's seed; run i uses seed + i
  std::vector<DockOutcome> runs;     // one or more
  std::string estimator;             // the pose estimator: stereo, led-paper or led-pnp
};

struct SummaryStats {
  int docked = 0;
  double success_rate = 0;
  double median_time_to_dock_s = -1;  // over the docked runs; -1 when none docked
  double median_final_error_mm = 0;   // over all runs
};
SummaryStats summary_stats(const std::vector<DockOutcome>& runs);

// Both: "scenario", "vehicle", "controller", "estimator". One run: {..., "seed", "docked", "time_to_dock_s" (null when not docked), "final_error_mm", ...}.
// Several: the same keys for the set (docked: every run docked; time_to_dock_s and final_error_mm: medians),
// plus "runs", "success_rate", "median_time_to_dock_s" and "results" (one object per run).
// Throws InputError naming the path when it cannot be written.
void write_summary_json(const std::string& path, const DockSummary& summary);

}  // namespace dualeye::dock
