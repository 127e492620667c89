// What `dualeye servo` says at the end: one summary line on stdout and summary.json in the output folder
// (frames, pairs dropped, capture-to-command latency median/p95/max, over-runs, time in each docking state,
// the faults and why the run ended).
#pragma once

#include <string>

#include "host/servo/servo_loop.hpp"

namespace dualeye::servo {

struct LatencyStats {
  double median_ms = 0, p95_ms = 0, max_ms = 0;  // 0 when no pair was tracked
};
LatencyStats latency_stats(const ServoOutcome& outcome);

// "servo: 1500 frames, 12 pairs dropped (2 unpaired, 10 overwritten), latency median 21.3 / p95 27.0 / max 40.1
// ms, 3 over-runs; search 1.2 s, servo 40.1 s, ...; ended: source ended"
std::string summary_line(const ServoOutcome& outcome);

struct ServoRunInfo {
  std::string vehicle, controller, driver;  // driver: the plug-in's path, "" for none (a dry run)
  std::string left, right;                  // the sources as given (left only for side-by-side)
};
// Throws InputError naming the path when it cannot be written.
void write_servo_summary_json(const std::string& path, const ServoOutcome& outcome, const ServoRunInfo& info);

}  // namespace dualeye::servo
