// A built-in law driving the thrusters: axis effort -> wrench -> thrusts -> volts.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "engine/control/allocation.hpp"
#include "engine/control/laws.hpp"
#include "engine/control/thrust_linearisation.hpp"

namespace dualeye {

class LawController final : public ThrusterController {
 public:
  // `curves` empty: thrust maps linearly to volts; otherwise one curve per thruster (std::invalid_argument if
  // the count differs or a curve is unusable).
  LawController(std::unique_ptr<AxisLaw> law, const std::vector<ThrusterSpec>& thrusters,
                const std::vector<ThrustCurve>& curves);

  std::string name() const override { return law_->name(); }
  void reset() override { law_->reset(); }
  void command(const ControlInput& in, std::span<double> volts) override;
  AxisValues last_effort() const override { return last_effort_; }

  // The axis effort command() allocates: regulate = law + feedforward, open loop = feedforward; clamped to
  // -1..1. Without a usable pose a regulating law gives 0 (the feedforward still applies). A non-finite
  // feedforward, or pose/setpoint when they are used, throws std::runtime_error (the loop goes fail-safe).
  AxisValues effort(const ControlInput& in);
  const Allocation& allocation() const { return allocation_; }

 private:
  std::unique_ptr<AxisLaw> law_;
  std::vector<ThrusterSpec> thrusters_;
  Allocation allocation_;
  std::vector<ThrustLinearisation> curves_;
  std::vector<double> thrusts_;
  AxisValues last_effort_{};
};

}  // namespace dualeye
