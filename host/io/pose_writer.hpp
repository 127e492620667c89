// Per-frame pose output: CSV (header row, the contract's columns first) or JSONL (the same names as keys),
// chosen by the file's ending. Every row is flushed, so a run cut short leaves a valid file.
#pragma once

#include <fstream>
#include <string>

#include "dualeye/tracker.hpp"

namespace dualeye {

struct PoseRow {
  long frame = 0;
  double time_s = 0;
  TrackResult result;
};

class PoseWriter {
 public:
  // Throws UsageError for an ending other than .csv / .jsonl, InputError when the file cannot be created.
  explicit PoseWriter(const std::string& path);
  void write(const PoseRow& row);

 private:
  std::ofstream out_;
  bool jsonl_ = false;
  std::string path_;
};

}  // namespace dualeye
