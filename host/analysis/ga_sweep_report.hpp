// What `dualeye gasweep` writes: the sweep's table as CSV and Markdown, and its convergence curves as a PNG.
#pragma once

#include <string>
#include <vector>

#include "host/analysis/ga_sweep.hpp"

namespace dualeye::analysis {

// population,selection_rate,mutation_rate,seeds,seeds_converged,convergence_s,steady_error_mm,
// evaluations_per_frame; one row per combination, "nan" where no seed converged.
void write_sweep_csv(const std::vector<SweepRow>& rows, const std::string& path);
// The same columns as a Markdown table ("-" where no seed converged); also what stdout shows.
std::string sweep_markdown(const std::vector<SweepRow>& rows);
void write_sweep_markdown(const std::vector<SweepRow>& rows, const std::string& path);
// Per population, two panels against the sequence's time: the best fitness (with the 0.6 threshold) and the
// position error, one line per selection x mutation, each the median over the seeds at that frame.
void write_sweep_plot(const std::vector<SweepRow>& rows, const SweepSequence& sequence, const std::string& path);

}  // namespace dualeye::analysis
