// The docking strategy of the papers as an explicit state machine: search, visual servo, docking, docked, stay,
// launch, and a fail-safe that puts every thruster at neutral and says why. It decides what the controller
// regulates to; it never touches thrusters itself.
#pragma once

#include <optional>
#include <string>

#include "dualeye/control.hpp"

namespace dualeye {

enum class DockState {
  search,    // marker not detected: a slow open-loop yaw sweep
  servo,     // regulate to the servo pose (x_d = 600 mm)
  docking,   // y-z error stayed small: x_d goes down to the docking pose (350 mm)
  docked,    // the rod is in the hole (estimate says so for docked_hold_s); one frame, then stay
  stay,      // hold the docking pose for stay_s
  launch,    // back off to the servo pose
  done,      // back at the servo pose after launch; keeps regulating there
  failsafe,  // thrusters at neutral; DockDecision::reason says why
};
const char* to_string(DockState state);  // "search", "servo", ... as written in run.csv

struct DockingParams {
  Setpoint servo{600, 0, -67, 0};   // papers' desired pose, marker in H
  double dock_x_mm = 350;           // x_d while docking (the rod reaches into the hole)
  double approach_mm_per_s = 40;    // x_d moves toward dock_x at this rate; 0 steps at once
  double enter_error_mm = 20;       // servo -> docking when the y and z errors stay under this ...
  double enter_hold_s = 0.165;      // ... for this long (papers: 20 mm for 165 ms)
  double not_before_s = 0;          // no docking before this time (a scenario that regulates first)
  double abort_error_mm = 35;       // docking -> servo when the y or z error exceeds this
  double docked_x_error_mm = 15;    // docking -> docked when |x - dock_x| and the y, z errors ...
  double docked_yz_error_mm = 20;   // ... stay under these ...
  double docked_hold_s = 0.3;       // ... for this long
  double docking_timeout_s = 20;    // docking -> servo (try again) when not docked by then
  double stay_s = 3;                // stay step
  double launched_error_mm = 20;    // launch -> done when within this of the servo pose (x, y, z)
  double lost_s = 0.5;              // servo -> search after this long without a detection
  double search_yaw_effort = 0.25;  // search: yaw effort (-1..1 of capacity) ...
  double search_sweep_s = 8;        // ... reversed every this many seconds (a sweep to and fro)
  double search_timeout_s = 30;     // search -> failsafe when nothing is found for this long
  double stale_pose_s = 0.25;       // failsafe when no frame arrived for this long
};

// Throws std::invalid_argument naming the key ("docking.stay_s") when a value is unusable.
void validate(const DockingParams& params);

// What the loop saw this control tick.
struct DockObservation {
  double time_s = 0;
  bool frame_fresh = false;  // a new frame was tracked at this tick (false: the camera delivered nothing)
  bool detected = false;     // fitness >= detection threshold
  AxisPose pose;             // estimate, marker in H (mm, deg); meaningful when detected
  double fitness = 0;
};

struct DockDecision {
  DockState state = DockState::search;
  bool neutral = false;  // true: every thruster at 2.5 V (failsafe)
  ControlMode mode = ControlMode::open_loop;
  Setpoint setpoint;     // for mode regulate
  AxisValues feedforward{};
  bool changed = false;  // the state changed at this tick
  std::string reason;    // why the state is what it is, e.g. "y-z error < 20 mm for 0.165 s", "no frame for 0.3 s"
};

class DockingStrategy {
 public:
  explicit DockingStrategy(const DockingParams& params);  // std::invalid_argument for bad params
  DockDecision update(const DockObservation& observation);
  // A latched fail-safe (anything in the loop threw): every later decision is neutral with this reason.
  void fail(double time_s, const std::string& reason);
  DockState state() const { return last_.state; }
  const DockingParams& params() const { return params_; }

 private:
  struct Tick;
  struct Transition {
    DockState to;
    std::string reason;
  };
  Tick observe(const DockObservation& observation);
  // The state to go to at this tick, if any; one function per state with more than one way out.
  std::optional<Transition> transition(const Tick& tick);
  std::optional<Transition> from_servo(const Tick& tick);
  std::optional<Transition> from_docking(const Tick& tick);
  std::optional<Transition> from_launch(const Tick& tick);
  // Hold bookkeeping (docking_strategy.cpp's file comment): true once `ok` has held on fresh frames for hold_s.
  bool hold(const Tick& tick, bool ok, double hold_s);
  void set_output(double time_s);
  DockDecision enter(DockState state, double time_s, std::string reason);
  DockingParams params_;
  DockDecision last_;
  bool latched_ = false;
  double state_since_s_ = 0;      // when the current state was entered
  double last_frame_s_ = -1;      // time of the last fresh frame
  double last_detect_s_ = -1;     // time of the last detection
  double condition_since_s_ = -1; // when the current state's exit condition started to hold (-1: it does not)
  double dock_x_now_mm_ = 0;      // the ramped x_d during docking and launch
  bool started_ = false;
  bool completed_ = false;        // done was reached: a recovery from failsafe returns to done, never docks again
};

}  // namespace dualeye
