// What a replay must repeat besides the frames: the rows of the recorded run.csv, which say where the watchdog
// fired (a row without a fresh pair) and how many generations per frame the deadline left the GA on each pair.
// With those, the same frames, timestamps and seed give the same commands, row for row.
#pragma once

#include <string>
#include <vector>

namespace dualeye::servo {

struct PlannedRow {
  bool fresh = true;
  int generations = 0;
  double time_s = 0;
};

// The rows up to the run's end (a last row without a pair is the stop, which the replay writes itself). Throws
// InputError naming the file and row when run.csv is missing or lacks the columns.
std::vector<PlannedRow> load_replay_plan(const std::string& run_csv);

}  // namespace dualeye::servo
