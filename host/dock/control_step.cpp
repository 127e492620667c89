#include "host/dock/control_step.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/model/shown.hpp"

namespace dualeye::dock {

ControlStep::ControlStep(const DockingParams& docking, DockParts parts, const std::vector<ThrusterSpec>& thrusters,
                         bool neutral_until_pose)
    : docking_(docking),
      controller_(std::move(parts.controller)),
      driver_(std::move(parts.driver)),
      thrusters_(thrusters),
      neutral_until_pose_(neutral_until_pose),
      controller_name_(controller_->name()),
      strategy_(docking),
      volts_(thrusters.size(), kNeutralVolts),
      last_setpoint_(docking.servo) {}

DockDecision ControlStep::step(DockFrame& row, double dt, const std::function<void(DockFrame&)>& track) {
  try {
    track(row);
    const DockDecision decision = decide(row, dt);
    if (driver_) driver_->send({row.time_s, volts_, effort_, decision.neutral});
    finish(decision, row);
    return decision;
  } catch (const std::exception& e) {
    return fail_safe(e.what(), row);
  } catch (...) {
    return fail_safe("unknown exception", row);
  }
}

void fill_tracking(DockFrame& row, const TrackResult& result, const Eigen::Quaterniond& R_H_marker_facing) {
  row.fitness = result.fitness;
  row.detected = result.detected;
  row.estimate = axis_pose(result.T_H_marker, R_H_marker_facing);
  row.T_cam_marker_estimate = result.T_cam_marker;
}

void ControlStep::start(double time_s) {
  if (!driver_) return;
  try {
    driver_->send(neutral_command(time_s, volts_));
  } catch (const std::exception& e) {
    strategy_.fail(time_s, std::string("neutral not sent at start: ") + e.what());
    latched_ = true;
  } catch (...) {
    strategy_.fail(time_s, "neutral not sent at start: unknown exception");
    latched_ = true;
  }
}

DockDecision ControlStep::fault(DockFrame& row, const std::string& what) { return fail_safe(what, row); }

void ControlStep::restart() {
  strategy_ = DockingStrategy(docking_);
  controller_->reset();
  seen_pose_ = false;
  latched_ = false;
  first_ = true;
}

DockDecision ControlStep::decide(DockFrame& row, double dt) {
  seen_pose_ = seen_pose_ || row.detected;
  DockDecision decision = strategy_.update({row.time_s, true, row.detected, row.estimate, row.fitness});
  if (neutral_until_pose_ && !seen_pose_ && !decision.neutral) {
    decision.neutral = true;
    decision.reason += "; neutral until the first valid pose";
  }
  command(decision, row, dt);
  return decision;
}

void ControlStep::command(const DockDecision& decision, const DockFrame& row, double dt) {
  effort_ = {};
  if (decision.neutral) {
    std::fill(volts_.begin(), volts_.end(), kNeutralVolts);
    return;
  }
  ControlInput in;
  in.time_s = row.time_s;
  in.dt_s = first_ ? 0 : dt;
  in.pose_valid = row.detected;
  in.pose = row.estimate;
  in.fitness = row.fitness;
  in.mode = decision.mode;
  in.setpoint = decision.setpoint;
  in.feedforward = decision.feedforward;
  first_ = false;
  controller_->command(in, volts_);
  // A NaN or infinity would reach the driver as a voltage: the controller's arithmetic broke, so it is a fault.
  for (std::size_t i = 0; i < volts_.size(); ++i)
    if (!std::isfinite(volts_[i]))
      throw std::runtime_error(controller_name_ + ": non-finite command " + shown(volts_[i]) + " V for thruster '" +
                               thrusters_[i].name + "'");
  effort_ = controller_->last_effort();
  if (decision.mode == ControlMode::regulate) last_setpoint_ = decision.setpoint;
}

// This frame's command becomes neutral and goes to the driver now, not a frame later: one try, as the driver may
// be what threw. Then the strategy latches its fail-safe with `what` (plus the driver's refusal, if any) as the
// reason; an already latched one keeps its first reason, and row.fault records this frame's.
DockDecision ControlStep::fail_safe(const std::string& what, DockFrame& row) {
  const double t = row.time_s;
  effort_ = {};
  std::fill(volts_.begin(), volts_.end(), kNeutralVolts);  // also when there is no driver
  std::string refused;
  if (driver_) {
    try {
      driver_->send(neutral_command(t, volts_));
    } catch (const std::exception& e) {
      refused = e.what();
    } catch (...) {
      refused = "unknown exception";
    }
  }
  DockDecision decision;
  decision.state = DockState::failsafe;
  decision.neutral = true;
  try {
    row.fault = refused.empty() ? what : what + "; neutral not sent: " + refused;
    strategy_.fail(t, row.fault);
    latched_ = true;
    decision = strategy_.update({t, true, false, row.estimate, row.fitness});
  } catch (...) {  // only an allocation can fail here; the thrusters are neutral whatever the strategy says
  }
  finish(decision, row);
  return decision;
}

void ControlStep::finish(const DockDecision& decision, DockFrame& row) const {
  row.state = decision.state;
  row.event = decision.changed ? decision.reason : row.fault;
  row.setpoint = last_setpoint_;
  row.volts = volts_;
  row.effort = effort_;
}

}  // namespace dualeye::dock
