#include "host/dock/summary_json.hpp"

#include <fstream>
#include <sstream>

#include "engine/stats/quantile.hpp"
#include "dualeye/errors.hpp"
#include "host/io/json_text.hpp"
#include "host/io/number_format.hpp"

namespace dualeye::dock {
namespace {

using stats::median;

std::string time_or_null(double time_s) { return time_s < 0 ? "null" : fixed(time_s, 3); }

std::string outcome_fields(const DockOutcome& run, const std::string& indent) {
  std::ostringstream out;
  out << indent << "\"seed\": " << run.seed << ",\n"
      << indent << "\"docked\": " << (run.docked ? "true" : "false") << ",\n"
      << indent << "\"time_to_dock_s\": " << time_or_null(run.docked ? run.time_to_dock_s : -1) << ",\n"
      << indent << "\"final_error_mm\": " << fixed(run.final_error_mm, 2) << ",\n"
      << indent << "\"final_state\": " << json_string(to_string(run.final_state)) << ",\n"
      << indent << "\"final_reason\": " << json_string(run.final_reason) << ",\n"
      << indent << "\"sim_time_s\": " << fixed(run.sim_time_s, 3) << ",\n"
      << indent << "\"wall_s\": " << fixed(run.wall_s, 2);
  return out.str();
}

}  // namespace

SummaryStats summary_stats(const std::vector<DockOutcome>& runs) {
  SummaryStats stats;
  std::vector<double> times, errors;
  for (const DockOutcome& run : runs) {
    if (run.docked) ++stats.docked, times.push_back(run.time_to_dock_s);
    errors.push_back(run.final_error_mm);
  }
  stats.success_rate = runs.empty() ? 0 : static_cast<double>(stats.docked) / runs.size();
  stats.median_time_to_dock_s = times.empty() ? -1 : median(times);
  stats.median_final_error_mm = errors.empty() ? 0 : median(errors);
  return stats;
}

void write_summary_json(const std::string& path, const DockSummary& summary) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot create");
  out << "{\n  \"scenario\": " << json_string(summary.scenario) << ",\n  \"vehicle\": " << json_string(summary.vehicle)
      << ",\n  \"controller\": " << json_string(summary.controller)
      << ",\n  \"estimator\": " << json_string(summary.estimator) << ",\n";
  if (summary.runs.size() == 1) {
    out << outcome_fields(summary.runs.front(), "  ") << "\n}\n";
  } else {
    const SummaryStats stats = summary_stats(summary.runs);
    out << "  \"seed\": " << summary.seed << ",\n"
        << "  \"runs\": " << summary.runs.size() << ",\n"
        << "  \"docked\": " << (stats.docked == static_cast<int>(summary.runs.size()) ? "true" : "false") << ",\n"
        << "  \"success_rate\": " << fixed(stats.success_rate, 4) << ",\n"
        << "  \"time_to_dock_s\": " << time_or_null(stats.median_time_to_dock_s) << ",\n"
        << "  \"median_time_to_dock_s\": " << time_or_null(stats.median_time_to_dock_s) << ",\n"
        << "  \"final_error_mm\": " << fixed(stats.median_final_error_mm, 2) << ",\n"
        << "  \"results\": [\n";
    for (std::size_t i = 0; i < summary.runs.size(); ++i)
      out << "    {\n" << outcome_fields(summary.runs[i], "      ") << "\n    }"
          << (i + 1 < summary.runs.size() ? "," : "") << "\n";
    out << "  ]\n}\n";
  }
  if (!out) throw InputError(path + ": cannot write");
}

}  // namespace dualeye::dock
