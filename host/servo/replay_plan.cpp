#include "host/servo/replay_plan.hpp"

#include <cmath>

#include "host/io/csv_table.hpp"
#include "dualeye/errors.hpp"

namespace dualeye::servo {

std::vector<PlannedRow> load_replay_plan(const std::string& run_csv) {
  const CsvTable table(run_csv, {"fresh", "generations", "time_s"});
  const std::size_t fresh = table.column("fresh"), generations = table.column("generations"),
                    time = table.column("time_s");
  std::vector<PlannedRow> plan;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    const double g = table.at(r, generations);
    if (!(g >= 0 && g <= 1e6) || g != std::floor(g))
      throw InputError(run_csv + ": row " + std::to_string(r + 1) + ": generations is not a count");
    plan.push_back({table.at(r, fresh) != 0, static_cast<int>(g), table.at(r, time)});
  }
  // A run ends with a row without a pair when it stops (the source's end or failure, a signal): that one is the
  // replay's own to write, not a watchdog tick to repeat. Every other such row is the watchdog's.
  if (!plan.empty() && !plan.back().fresh) plan.pop_back();
  return plan;
}

}  // namespace dualeye::servo
