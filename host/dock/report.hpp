// report.png of `dualeye dock`: the run as the papers plot it (fitness, x, y, z and yaw of the marker in the
// vehicle frame, estimated against true and desired, and the thrusts), with the docking steps as bands and
// the disturbances marked. `dualeye servo`'s has no truth: estimate against desired, and the command volts.
#pragma once

#include <string>
#include <vector>

#include "host/dock/dock_run.hpp"
#include "host/io/plot.hpp"

namespace dualeye::dock {

class Report {
 public:
  // scenario: null for a live run (no truth, no scripted disturbances).
  Report(const DockScenario* scenario, const std::vector<ThrusterSpec>& thrusters, double detect_threshold);
  void add(const DockFrame& row);
  TimeFigure figure(const std::string& title) const;

 private:
  const DockScenario* scenario_;
  std::vector<std::string> thruster_names_;
  double detect_threshold_;
  std::vector<DockFrame> rows_;
};

}  // namespace dualeye::dock
