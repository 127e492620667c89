#include "host/dock/dock_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <optional>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "engine/model/shown.hpp"
#include "host/dock/dock_setup.hpp"
#include "host/dock/dock_world.hpp"
#include "host/io/image_view.hpp"
#include "host/sim/vehicle.hpp"

namespace dualeye::dock {
namespace {

constexpr double kAfterDoneS = 1.0;  // a run ends this long after the launch step is done

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// What a run carries from one frame to the next.
struct Loop {
  Loop(std::size_t thrusters, const Setpoint& servo)
      : acting(thrusters, kNeutralVolts), volts(thrusters, kNeutralVolts), last_setpoint(servo) {}

  // True once the launch step has been done for kAfterDoneS: the run ends with this frame.
  bool over(const DockDecision& decision, double t) {
    if (decision.state != DockState::done)
      done_since_s = -1;
    else if (done_since_s < 0)
      done_since_s = t;
    return done_since_s >= 0 && t - done_since_s >= kAfterDoneS;
  }

  std::vector<double> acting;  // the command the world applies during this frame (the previous frame's)
  std::vector<double> volts;   // the command computed from this frame
  Setpoint last_setpoint;      // what the controller last regulated to
  double done_since_s = -1;
};

}  // namespace

struct DockRun::Impl {
  DockScenario scenario;
  DockSettings settings;
  Eigen::Quaterniond R_facing;
  sim::VehicleProfile profile;
  // The plug-ins load before the tracker starts its fitness backend: a config error stops the run before any
  // device is touched, and its line is the only one on stderr.
  std::unique_ptr<ThrusterController> controller;
  std::unique_ptr<ThrusterDriver> driver;
  Tracker tracker;
  DockingStrategy strategy;
  std::optional<DockWorld> world;
  std::string controller_name;

  Impl(const DockScenario& sc, const DockSettings& se, DockParts parts)
      : scenario(sc),
        settings(se),
        R_facing(default_T_H_cam().rotation),
        profile(dock_vehicle(sc, se)),
        controller(parts.controller ? std::move(parts.controller) : dock_controller(sc, se, profile.thrusters)),
        driver(parts.driver ? std::move(parts.driver) : dock_driver(se, profile.thrusters)),
        tracker(dock_tracker(sc, se)),
        strategy(dock_docking_params(sc, se)),
        controller_name(controller->name()) {
    const StationGeometry station;
    world.emplace(scenario, profile, station, dock_rod_tip_H_mm(station, strategy.params()), settings.seed);
  }

  int max_frames() const {
    const double duration_s = settings.duration_s > 0 ? settings.duration_s : scenario.duration_s;
    return static_cast<int>(std::ceil(duration_s * scenario.fps));
  }

  DockDecision control(const WorldFrame& world, double dt, DockFrame& row, Loop& loop);
  DockDecision fail_safe(const std::string& what, DockFrame& row, Loop& loop);
  void track(const WorldFrame& world, DockFrame& row);
  void command(const DockDecision& decision, const DockFrame& row, double dt, Loop& loop);
  void conclude(DockOutcome& outcome, int frames, double dt, const AxisPose& truth, const Loop& loop) const;
};

// Track, decide the docking step, compute the thruster commands into loop.volts and send them. A throw anywhere
// (a non-finite command counts as one) goes to fail_safe in the same frame; nothing escapes.
DockDecision DockRun::Impl::control(const WorldFrame& world, double dt, DockFrame& row, Loop& loop) {
  const double t = row.time_s;
  try {
    track(world, row);
    const DockDecision decision = strategy.update({t, true, row.detected, row.estimate, row.fitness});
    command(decision, row, dt, loop);
    if (driver) {
      const AxisValues effort = decision.neutral ? AxisValues{} : controller->last_effort();
      driver->send({t, loop.volts, effort, decision.neutral});
    }
    return decision;
  } catch (const std::exception& e) {
    return fail_safe(e.what(), row, loop);
  } catch (...) {
    return fail_safe("unknown exception", row, loop);
  }
}

// This frame's command becomes neutral and goes to the driver now, not a frame later: one try, as the driver may
// be what threw. Then the strategy latches its fail-safe with `what` (plus the driver's refusal, if any) as the
// reason; an already latched one keeps its first reason, and row.fault records this frame's.
DockDecision DockRun::Impl::fail_safe(const std::string& what, DockFrame& row, Loop& loop) {
  const double t = row.time_s;
  std::fill(loop.volts.begin(), loop.volts.end(), kNeutralVolts);  // also when there is no driver
  std::string refused;
  if (driver) {
    try {
      driver->send(neutral_command(t, loop.volts));
    } catch (const std::exception& e) {
      refused = e.what();
    } catch (...) {
      refused = "unknown exception";
    }
  }
  try {
    row.fault = refused.empty() ? what : what + "; neutral not sent: " + refused;
    strategy.fail(t, row.fault);
    return strategy.update({t, true, false, row.estimate, row.fitness});
  } catch (...) {  // only an allocation can fail here; the thrusters are neutral whatever the strategy says
    DockDecision decision;
    decision.state = DockState::failsafe;
    decision.neutral = true;
    return decision;
  }
}

void DockRun::Impl::track(const WorldFrame& world, DockFrame& row) {
  const auto start = std::chrono::steady_clock::now();
  const TrackResult result = tracker.track(view_of(world.images.left), view_of(world.images.right));
  row.track_ms = ms_since(start);
  row.fitness = result.fitness;
  row.detected = result.detected;
  row.estimate = axis_pose(result.T_H_marker, R_facing);
  row.T_cam_marker_estimate = result.T_cam_marker;
}

void DockRun::Impl::command(const DockDecision& decision, const DockFrame& row, double dt, Loop& loop) {
  if (decision.neutral) {
    std::fill(loop.volts.begin(), loop.volts.end(), kNeutralVolts);
    return;
  }
  ControlInput in;
  in.time_s = row.time_s;
  in.dt_s = row.frame == 0 ? 0 : dt;
  in.pose_valid = row.detected;
  in.pose = row.estimate;
  in.fitness = row.fitness;
  in.mode = decision.mode;
  in.setpoint = decision.setpoint;
  in.feedforward = decision.feedforward;
  controller->command(in, loop.volts);
  // A NaN or infinity would reach the driver as a voltage: the controller's arithmetic broke, so it is a fault.
  for (std::size_t i = 0; i < loop.volts.size(); ++i)
    if (!std::isfinite(loop.volts[i]))
      throw std::runtime_error(controller_name + ": non-finite command " + shown(loop.volts[i]) +
                               " V for thruster '" + profile.thrusters[i].name + "'");
  if (decision.mode == ControlMode::regulate) loop.last_setpoint = decision.setpoint;
}

// The ground truth's verdict, after `frames` frames; truth is the marker at the end.
void DockRun::Impl::conclude(DockOutcome& outcome, int frames, double dt, const AxisPose& truth,
                             const Loop& loop) const {
  outcome.frames = frames;
  outcome.sim_time_s = frames * dt;
  const DockedAt& docked = world->docked();
  outcome.docked = docked.docked;
  outcome.time_to_dock_s = docked.time_s;
  outcome.final_error_mm = final_error_mm(docked, truth, loop.last_setpoint);
}

DockRun::DockRun(const DockScenario& scenario, const DockSettings& settings, DockParts parts)
    : impl_(std::make_unique<Impl>(scenario, settings, std::move(parts))) {}
DockRun::~DockRun() = default;

const std::vector<ThrusterSpec>& DockRun::thrusters() const { return impl_->profile.thrusters; }
const std::string& DockRun::controller_name() const { return impl_->controller_name; }

// A two-stage pipeline, one core each: while frame k is tracked and its command computed, the world moves the
// vehicle through [t_k, t_k+1] and renders frame k+1. So a command acts from the next frame on, one frame of
// latency, as on the papers' PC, which computed during the next video frame.
DockOutcome DockRun::run(const FrameSink& sink) {
  Impl& m = *impl_;
  const auto wall_start = std::chrono::steady_clock::now();
  const double dt = 1.0 / m.scenario.fps;
  const int max_frames = m.max_frames();
  DockWorld& sim = *m.world;
  Loop loop(m.profile.thrusters.size(), m.strategy.params().servo);
  DockOutcome outcome;
  outcome.scenario = m.scenario.name;
  outcome.seed = m.settings.seed;

  WorldFrame world = sim.render(0, 0);
  int frame = 0;
  while (frame < max_frames) {
    const auto frame_start = std::chrono::steady_clock::now();
    const double t = frame * dt;
    std::future<WorldFrame> next = std::async(std::launch::async, [&, frame, t] {
      sim.advance(loop.acting, t, dt);
      return sim.render(frame + 1, t + dt);
    });

    DockFrame row;
    row.frame = frame;
    row.time_s = t;
    row.T_W_H = world.T_W_H;
    row.truth = world.truth;
    const DockDecision decision = m.control(world, dt, row, loop);
    row.state = decision.state;
    row.event = decision.changed ? decision.reason : row.fault;
    row.setpoint = loop.last_setpoint;
    row.volts = loop.volts;

    WorldFrame upcoming = next.get();
    row.thrust_n = sim.vehicle().state().thrust_n;
    row.rod = sim.rod(t + dt);
    row.frame_ms = ms_since(frame_start);
    sink(row, world.images, m.tracker);
    loop.acting = loop.volts;
    world = std::move(upcoming);
    ++frame;

    outcome.final_state = decision.state;
    outcome.final_reason = decision.reason;
    if (loop.over(decision, t)) break;
  }
  m.conclude(outcome, frame, dt, world.truth, loop);
  outcome.wall_s = ms_since(wall_start) / 1000.0;
  return outcome;
}

}  // namespace dualeye::dock
