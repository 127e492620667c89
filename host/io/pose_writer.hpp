// Per-frame pose output: CSV (header row, the contract's columns first) or JSONL (the same names as keys),
// chosen by the file's ending; "-" is JSONL on stdout, for a pipe into a script or PlotJuggler. Every row is
// flushed, so a run cut short leaves a valid file.
#pragma once

#include <string>

#include "dualeye/tracker.hpp"
#include "host/io/row_writer.hpp"

namespace dualeye {

struct PoseRow {
  long frame = 0;
  double time_s = 0;
  TrackResult result;
};

// One JSONL object, without the closing brace, so a caller can append its own keys: `{"frame":0,...`.
std::string pose_json_open(const PoseRow& row);

class PoseWriter {
 public:
  // Throws UsageError for an ending other than .csv / .jsonl (or "-"), InputError when the file cannot be
  // created.
  explicit PoseWriter(const std::string& path);
  void write(const PoseRow& row);

 private:
  RowWriter rows_;
};

}  // namespace dualeye
