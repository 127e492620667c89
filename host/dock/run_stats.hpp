// Statistics of one regulation or tracking run from its rows (run.csv's): how far the estimate was from the truth,
// and how far the vehicle truly was from where it was told to be. Both are distances of the marker's position in
// H (x, y, z, mm): the estimate's from the true one, and the true one's from the setpoint. "After settling" is
// the frames from a given time on; reach_s says whether the run had come within reach_mm of the setpoint by then.
#pragma once

#include <vector>

#include "host/dock/dock_run.hpp"

namespace dualeye::dock {

struct ErrorStats {
  int samples = 0;
  double mean_mm = 0, median_mm = 0, rms_mm = 0, max_mm = 0;  // NaN without samples
};
ErrorStats error_stats(const std::vector<double>& errors_mm);

struct RunStats {
  int frames = 0;
  double detected_share = 0;      // frames with a detection, of all
  double start_regulation_mm = 0;  // the regulation error at the first frame ...
  double end_regulation_mm = 0;    // ... and at the last
  double reach_s = -1;             // the first time the regulation error was within reach_mm; -1: never
  ErrorStats estimate;             // |estimate - truth| over the detected frames after settling
  ErrorStats estimate_yaw_deg;     // |estimate yaw - true yaw| (deg, in the _mm fields) over the same frames
  ErrorStats regulation;           // |truth - setpoint| over every frame after settling
};

// Settling: the frames at settled_from_s and later.
RunStats run_stats(const std::vector<DockFrame>& rows, double settled_from_s, double reach_mm);

// |estimate - truth| and |truth - setpoint| of one row, mm (positions only).
double estimate_error_mm(const DockFrame& row);
double regulation_error_mm(const DockFrame& row);

}  // namespace dualeye::dock
