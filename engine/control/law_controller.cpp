#include "engine/control/law_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dualeye {

LawController::LawController(std::unique_ptr<AxisLaw> law, const std::vector<ThrusterSpec>& thrusters,
                             const std::vector<ThrustCurve>& curves)
    : law_(std::move(law)), thrusters_(thrusters), allocation_(thrusters), thrusts_(thrusters.size()) {
  if (!law_) throw std::invalid_argument("LawController: no law");
  if (!curves.empty() && curves.size() != thrusters.size())
    throw std::invalid_argument("thrust curves: " + std::to_string(curves.size()) + " given for " +
                                std::to_string(thrusters.size()) + " thrusters");
  for (std::size_t i = 0; i < curves.size(); ++i) curves_.emplace_back(curves[i], thrusters[i].name);
}

namespace {

// Checked before the law sees anything, so a NaN never gets into an integrator.
void require_finite(const AxisValues& values, const char* what) {
  for (int axis = 0; axis < kAxes; ++axis)
    if (!std::isfinite(values[axis]))
      throw std::runtime_error(std::string("controller: ") + what + "[" + std::to_string(axis) + "] is not finite");
}

}  // namespace

AxisValues LawController::effort(const ControlInput& in) {
  require_finite(in.feedforward, "feedforward");
  AxisValues out = in.feedforward;
  if (in.mode == ControlMode::regulate && in.pose_valid) {
    LawInput law_in;
    law_in.pose = in.pose.values();
    law_in.dt_s = std::isfinite(in.dt_s) ? in.dt_s : 0.0;
    const AxisValues set = in.setpoint.values();
    require_finite(law_in.pose, "pose");
    require_finite(set, "setpoint");
    for (int axis = 0; axis < kAxes; ++axis) law_in.error[axis] = set[axis] - law_in.pose[axis];
    law_in.error[kAxisYaw] = wrap_deg(law_in.error[kAxisYaw]);
    const AxisValues law_effort = law_->effort(law_in);
    for (int axis = 0; axis < kAxes; ++axis) out[axis] += law_effort[axis];
  } else {
    law_->hold();
  }
  for (double& e : out) e = std::clamp(e, -1.0, 1.0);
  return out;
}

void LawController::command(const ControlInput& in, std::span<double> volts) {
  if (volts.size() != thrusters_.size())
    throw std::invalid_argument("LawController::command: " + std::to_string(volts.size()) + " volts for " +
                                std::to_string(thrusters_.size()) + " thrusters");
  last_effort_ = effort(in);
  allocation_.thrusts(allocation_.wrench(last_effort_), thrusts_);
  for (std::size_t i = 0; i < volts.size(); ++i)
    volts[i] = curves_.empty() ? linear_volts(thrusts_[i], thrusters_[i]) : curves_[i].volts(thrusts_[i]);
}

}  // namespace dualeye
