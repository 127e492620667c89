// What a loop does with a frame once it has one, shared by the simulated loop (`dualeye dock`) and the live one
// (`dualeye servo`): track it, let the docking strategy decide, compute the command, send it to the driver. Any
// fault in that chain (a throw anywhere, a non-finite command) puts every thruster at neutral in the same frame,
// sends that to the driver at once and latches the strategy's fail-safe with the reason.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dualeye/control.hpp"
#include "dualeye/docking.hpp"
#include "dualeye/tracker.hpp"
#include "host/dock/dock_run.hpp"

namespace dualeye::dock {

// row's tracking fields from a tracker result: fitness, detected, the estimate in H, T_cam_marker.
void fill_tracking(DockFrame& row, const TrackResult& result, const Eigen::Quaterniond& R_H_marker_facing);

class ControlStep {
 public:
  // parts.controller must be set; parts.driver may be null (no hardware: the commands are only logged).
  // neutral_until_pose: every thruster stays at neutral until the tracker has detected the marker once (a live
  // vehicle must not sweep before it has seen anything); the simulated loop searches from the first frame, as
  // the papers' vehicle did.
  ControlStep(const DockingParams& docking, DockParts parts, const std::vector<ThrusterSpec>& thrusters,
              bool neutral_until_pose);

  // One frame at row.time_s, dt after the previous one: `track` fills row's tracking fields (fitness, detected,
  // estimate, ...) and may throw. Fills row.volts, effort, setpoint, state, event and fault; never throws.
  DockDecision step(DockFrame& row, double dt, const std::function<void(DockFrame&)>& track);
  // Neutral to the driver before anything else happens (a live loop's start); a driver that refuses it latches
  // the fail-safe. Never throws.
  void start(double time_s);
  // A fault found outside the chain (no fresh frame in time, the source failed, the run ends): neutral now,
  // the strategy latched with `what`. Fills row as step() does; never throws.
  DockDecision fault(DockFrame& row, const std::string& what);
  // The operator's restart without restarting the program: a fresh strategy and controller state, neutral again
  // until the next detection (neutral_until_pose) or searching.
  void restart();

  bool latched() const { return latched_; }  // a fault latched the fail-safe (a search timeout does not)
  const DockingParams& docking() const { return docking_; }
  const std::string& controller_name() const { return controller_name_; }
  const std::vector<double>& volts() const { return volts_; }  // the last command sent (or meant to be)
  const Setpoint& last_setpoint() const { return last_setpoint_; }

 private:
  DockDecision decide(DockFrame& row, double dt);
  void command(const DockDecision& decision, const DockFrame& row, double dt);
  DockDecision fail_safe(const std::string& what, DockFrame& row);
  void finish(const DockDecision& decision, DockFrame& row) const;

  DockingParams docking_;
  std::unique_ptr<ThrusterController> controller_;
  std::unique_ptr<ThrusterDriver> driver_;
  std::vector<ThrusterSpec> thrusters_;
  bool neutral_until_pose_;
  std::string controller_name_;
  DockingStrategy strategy_;
  std::vector<double> volts_;
  AxisValues effort_{};
  Setpoint last_setpoint_;  // what the controller last regulated to
  bool seen_pose_ = false;
  bool latched_ = false;
  bool first_ = true;
};

}  // namespace dualeye::dock
