// `ledtrack --out`: one row per frame (docs/interface.md, "LED pose output"), CSV or JSONL as track's pose output
// (host/io/row_writer.hpp). Fields that the frame has no value for (no marker; the attitude under `paper`) are
// nan in CSV and null in JSON.
#pragma once

#include <string>

#include "host/io/row_writer.hpp"
#include "host/led/led_pipeline.hpp"

namespace dualeye::led {

struct LedPoseRow {
  long frame = 0;
  double time_s = 0;
  std::string method;
  LedEstimate estimate;
};

class LedPoseWriter {
 public:
  explicit LedPoseWriter(const std::string& path);
  void write(const LedPoseRow& row);

 private:
  RowWriter rows_;
};

}  // namespace dualeye::led
