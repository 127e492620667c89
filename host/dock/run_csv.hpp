// run.csv of `dualeye dock`: one row per frame (time, state, fitness, estimated and true pose, errors,
// commands, thrusts), and of `dualeye servo`, which has no truth: the same columns without the true pose, the
// errors, thrusts, rod and vehicle, and with its own (axis efforts, generations, latency, fresh). Every row is
// flushed, so a run cut short leaves a valid file.
#pragma once

#include <fstream>
#include <string>
#include <vector>

#include "dualeye/control.hpp"
#include "host/dock/dock_run.hpp"

namespace dualeye::dock {

enum class RunKind { simulated, live };

class RunCsv {
 public:
  // Throws InputError naming the path when the file cannot be created.
  RunCsv(const std::string& path, const std::vector<ThrusterSpec>& thrusters, RunKind kind = RunKind::simulated);
  void write(const DockFrame& row);

 private:
  void write_simulated(const DockFrame& row);
  void write_live(const DockFrame& row);

  std::ofstream out_;
  std::size_t thrusters_;
  RunKind kind_;
};

}  // namespace dualeye::dock
