// The docking state machine (include/dualeye/docking.hpp). One transition at most per update; every hold
// ("condition continuously for T") is judged on the fresh, detected frames seen in the current state:
//   - the hold starts at the first such frame that satisfies the condition (condition_since_s_),
//   - a fresh frame that is not detected, or a detected one that fails the condition, breaks it,
//   - a tick without a fresh frame neither breaks nor completes it,
//   - it completes at the first satisfying frame whose time is >= condition_since_s_ + T.
// At 30 Hz and T = 0.165 s that is the 6th consecutive satisfying frame (5 intervals = 0.1667 s).
// The frame that brought the machine into a state does not count towards that state's hold.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>

#include "dualeye/docking.hpp"
#include "engine/model/shown.hpp"

namespace dualeye {
namespace {

// Durations are differences of frame times (k / 30 and the like): allow for their rounding.
constexpr double kEps = 1e-9;

bool at_least(double elapsed_s, double limit_s) { return elapsed_s >= limit_s - kEps; }

// A measured value in a reason: at most `decimals` decimals, trailing zeros dropped ("0.267", "41.3", "41").
std::string brief(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  std::string out = text;
  if (out.find('.') != std::string::npos) {
    while (out.back() == '0') out.pop_back();
    if (out.back() == '.') out.pop_back();
  }
  if (out == "-0") out = "0";
  return out;
}

// x_d moving from `from` toward `to` at `rate` (mm/s) for `elapsed` s; rate 0 steps at once.
double ramp(double from, double to, double rate, double elapsed_s) {
  const double span = std::abs(to - from);
  const double step = rate * std::max(0.0, elapsed_s);
  if (rate <= 0 || step >= span - kEps) return to;
  return to > from ? from + step : from - step;
}

bool regulating(DockState state) { return state != DockState::search && state != DockState::failsafe; }

}  // namespace

DockingStrategy::DockingStrategy(const DockingParams& params) : params_(params) {
  validate(params_);
  last_.state = DockState::search;
  last_.mode = ControlMode::open_loop;
  last_.setpoint = params_.servo;
  last_.reason = "searching for the marker";
  dock_x_now_mm_ = params_.servo.x_mm;
}

DockDecision DockingStrategy::enter(DockState state, double time_s, std::string reason) {
  DockDecision decision;
  decision.state = state;
  decision.neutral = state == DockState::failsafe;
  decision.mode = regulating(state) ? ControlMode::regulate : ControlMode::open_loop;
  decision.setpoint = params_.servo;
  decision.feedforward = {};
  decision.changed = true;
  decision.reason = std::move(reason);
  state_since_s_ = time_s;
  condition_since_s_ = -1;
  const double servo_x = params_.servo.x_mm, dock_x = params_.dock_x_mm, rate = params_.approach_mm_per_s;
  if (state == DockState::docking) dock_x_now_mm_ = ramp(servo_x, dock_x, rate, 0);
  if (state == DockState::docked || state == DockState::stay) dock_x_now_mm_ = dock_x;
  if (state == DockState::launch) dock_x_now_mm_ = ramp(dock_x, servo_x, rate, 0);
  if (state == DockState::done) completed_ = true;
  return decision;
}

void DockingStrategy::fail(double time_s, const std::string& reason) {
  if (latched_) return;  // the first failure is the cause; later ones are its consequences
  latched_ = true;
  last_ = enter(DockState::failsafe, time_s, reason);
}

// What one update sees: the observation, with the bookkeeping of frames and detections applied.
struct DockingStrategy::Tick {
  double t = 0;
  bool fresh = false;
  bool detected = false;
  AxisPose pose;
  double since_s = 0;            // in the current state
  double ex = 0, ey = 0, ez = 0;  // |servo - pose| in x, y, z (mm)
};

DockDecision DockingStrategy::update(const DockObservation& observation) {
  if (latched_) {
    DockDecision decision = last_;  // changed only on the first decision after fail()
    last_.changed = false;
    return decision;
  }
  const bool first = !started_;
  const Tick tick = observe(observation);
  if (std::optional<Transition> next = transition(tick))
    last_ = enter(next->to, tick.t, std::move(next->reason));
  else
    last_.changed = first;
  set_output(tick.t);
  return last_;
}

DockingStrategy::Tick DockingStrategy::observe(const DockObservation& observation) {
  const double t = observation.time_s;
  if (!started_) {
    started_ = true;
    state_since_s_ = t;                      // search is entered at the first update
    if (last_frame_s_ < 0) last_frame_s_ = t;  // before the first frame ever, count from here
  }
  Tick tick;
  tick.t = t;
  tick.fresh = observation.frame_fresh;
  tick.detected = tick.fresh && observation.detected;
  if (tick.fresh) last_frame_s_ = t;
  if (tick.detected) last_detect_s_ = t;
  tick.pose = observation.pose;
  tick.since_s = t - state_since_s_;
  const Setpoint& servo = params_.servo;
  tick.ex = std::abs(servo.x_mm - tick.pose.x_mm);
  tick.ey = std::abs(servo.y_mm - tick.pose.y_mm);
  tick.ez = std::abs(servo.z_mm - tick.pose.z_mm);
  return tick;
}

bool DockingStrategy::hold(const Tick& tick, bool ok, double hold_s) {
  if (!tick.fresh) return false;
  if (!tick.detected || !ok) {
    condition_since_s_ = -1;
    return false;
  }
  if (condition_since_s_ < 0) condition_since_s_ = tick.t;
  return at_least(tick.t - condition_since_s_, hold_s);
}

std::optional<DockingStrategy::Transition> DockingStrategy::transition(const Tick& tick) {
  const DockingParams& p = params_;
  const DockState state = last_.state;
  const double no_frame_s = tick.t - last_frame_s_;
  if (state != DockState::failsafe && no_frame_s > p.stale_pose_s)
    return Transition{DockState::failsafe, "no frame for " + brief(no_frame_s, 3) + " s"};
  switch (state) {
    case DockState::failsafe:
      if (tick.detected) return Transition{completed_ ? DockState::done : DockState::servo, "marker detected"};
      return std::nullopt;
    case DockState::search:
      if (tick.detected) return Transition{DockState::servo, "marker detected"};
      if (at_least(tick.since_s, p.search_timeout_s))
        return Transition{DockState::failsafe, "marker not found for " + shown(p.search_timeout_s) + " s"};
      return std::nullopt;
    case DockState::servo:
      return from_servo(tick);
    case DockState::docking:
      return from_docking(tick);
    case DockState::docked:
      return Transition{DockState::stay, "docked: staying " + shown(p.stay_s) + " s"};
    case DockState::stay:
      if (at_least(tick.since_s, p.stay_s)) return Transition{DockState::launch, "stayed " + shown(p.stay_s) + " s"};
      return std::nullopt;
    case DockState::launch:
      return from_launch(tick);
    case DockState::done:
      return std::nullopt;
  }
  return std::nullopt;
}

std::optional<DockingStrategy::Transition> DockingStrategy::from_servo(const Tick& tick) {
  const DockingParams& p = params_;
  const bool small = tick.ey < p.enter_error_mm && tick.ez < p.enter_error_mm;
  if (hold(tick, small, p.enter_hold_s) && tick.t >= p.not_before_s - kEps)
    return Transition{DockState::docking,
                      "y-z error < " + shown(p.enter_error_mm) + " mm for " + shown(p.enter_hold_s) + " s"};
  if (!tick.detected && at_least(tick.t - last_detect_s_, p.lost_s))
    return Transition{DockState::search, "marker not detected for " + shown(p.lost_s) + " s"};
  return std::nullopt;
}

std::optional<DockingStrategy::Transition> DockingStrategy::from_docking(const Tick& tick) {
  const DockingParams& p = params_;
  dock_x_now_mm_ = ramp(p.servo.x_mm, p.dock_x_mm, p.approach_mm_per_s, tick.since_s);
  const double dx = std::abs(p.dock_x_mm - tick.pose.x_mm), ey = tick.ey, ez = tick.ez;
  if (tick.fresh && !tick.detected) return Transition{DockState::servo, "marker lost while docking"};
  if (tick.detected && ey > p.abort_error_mm)
    return Transition{DockState::servo, "y error " + brief(ey, 1) + " mm > " + shown(p.abort_error_mm) + " mm"};
  if (tick.detected && ez > p.abort_error_mm)
    return Transition{DockState::servo, "z error " + brief(ez, 1) + " mm > " + shown(p.abort_error_mm) + " mm"};
  if (hold(tick, dx < p.docked_x_error_mm && ey < p.docked_yz_error_mm && ez < p.docked_yz_error_mm,
           p.docked_hold_s))
    return Transition{DockState::docked, "x error < " + shown(p.docked_x_error_mm) + " mm, y-z error < " +
                                             shown(p.docked_yz_error_mm) + " mm for " + shown(p.docked_hold_s) +
                                             " s"};
  if (at_least(tick.since_s, p.docking_timeout_s))
    return Transition{DockState::servo, "not docked within " + shown(p.docking_timeout_s) + " s"};
  return std::nullopt;
}

std::optional<DockingStrategy::Transition> DockingStrategy::from_launch(const Tick& tick) {
  const DockingParams& p = params_;
  dock_x_now_mm_ = ramp(p.dock_x_mm, p.servo.x_mm, p.approach_mm_per_s, tick.since_s);
  const bool ramp_done = dock_x_now_mm_ == p.servo.x_mm;
  const double near = p.launched_error_mm;
  if (ramp_done && tick.detected && tick.ex < near && tick.ey < near && tick.ez < near)
    return Transition{DockState::done, "back at the servo pose (x-y-z error < " + shown(near) + " mm)"};
  return std::nullopt;
}

// What the controller gets in the (possibly new) state.
void DockingStrategy::set_output(double t) {
  const DockingParams& p = params_;
  DockDecision& d = last_;
  d.setpoint = p.servo;
  d.feedforward = {};
  switch (d.state) {
    case DockState::search: {
      const long sweep = static_cast<long>(std::floor((t - state_since_s_) / p.search_sweep_s + kEps));
      d.feedforward[kAxisYaw] = (sweep % 2 == 0 ? 1.0 : -1.0) * p.search_yaw_effort;
      break;
    }
    case DockState::docking:
    case DockState::docked:
    case DockState::stay:
    case DockState::launch:
      d.setpoint.x_mm = dock_x_now_mm_;
      break;
    case DockState::servo:
    case DockState::done:
    case DockState::failsafe:
      break;
  }
}

}  // namespace dualeye
