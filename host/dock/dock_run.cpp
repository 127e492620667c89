#include "host/dock/dock_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <future>
#include <optional>
#include <string>

#include "host/dock/control_step.hpp"
#include "host/dock/dock_setup.hpp"
#include "host/dock/dock_world.hpp"
#include "host/dock/pose_source.hpp"
#include "host/sim/vehicle.hpp"

namespace dualeye::dock {
namespace {

constexpr double kAfterDoneS = 1.0;  // a run ends this long after the launch step is done

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// What a run carries from one frame to the next.
struct Loop {
  explicit Loop(std::size_t thrusters) : acting(thrusters, kNeutralVolts) {}

  // True once the launch step has been done for kAfterDoneS: the run ends with this frame.
  bool over(const DockDecision& decision, double t) {
    if (decision.state != DockState::done)
      done_since_s = -1;
    else if (done_since_s < 0)
      done_since_s = t;
    return done_since_s >= 0 && t - done_since_s >= kAfterDoneS;
  }

  std::vector<double> acting;  // the command the world applies during this frame (the previous frame's)
  double done_since_s = -1;
};

// What the settings make where `given` has nothing: the controller before the driver, so that a config with
// both plug-ins wrong names the controller's key.
DockParts vehicle_parts(const DockScenario& scenario, const DockSettings& settings,
                        const std::vector<ThrusterSpec>& thrusters, DockParts given) {
  if (!given.controller) given.controller = dock_controller(scenario, settings, thrusters);
  if (!given.driver) given.driver = dock_driver(settings, thrusters);
  return given;
}

}  // namespace

struct DockRun::Impl {
  DockScenario scenario;
  DockSettings settings;
  sim::VehicleProfile profile;
  // The plug-ins load before the tracker starts its fitness backend: a config error stops the run before any
  // device is touched, and its line is the only one on stderr.
  ControlStep control;
  std::unique_ptr<PoseSource> source;
  std::optional<DockWorld> world;

  Impl(const DockScenario& sc, const DockSettings& se, DockParts parts)
      : scenario(sc),
        settings(se),
        profile(dock_vehicle(sc, se)),
        control(dock_docking_params(sc, se), vehicle_parts(sc, se, profile.thrusters, std::move(parts)),
                profile.thrusters, false),
        source(make_pose_source(sc, se)) {
    // The rod is the vehicle's hardware, placed for the config's docking pose whatever the scenario regulates to.
    const StationGeometry station;
    world.emplace(scenario, profile, station, dock_rod_tip_H_mm(station, settings.docking), settings.seed,
                  source->sensor());
  }

  int max_frames() const { return static_cast<int>(std::ceil(dock_duration_s(scenario, settings) * scenario.fps)); }

  void track(const WorldFrame& world, DockFrame& row);
  void conclude(DockOutcome& outcome, int frames, double dt, const AxisPose& truth) const;
};

void DockRun::Impl::track(const WorldFrame& world, DockFrame& row) {
  const auto start = std::chrono::steady_clock::now();
  source->estimate(world, row);
  row.track_ms = ms_since(start);
}

// The ground truth's verdict, after `frames` frames; truth is the marker at the end.
void DockRun::Impl::conclude(DockOutcome& outcome, int frames, double dt, const AxisPose& truth) const {
  outcome.frames = frames;
  outcome.sim_time_s = frames * dt;
  const DockedAt& docked = world->docked();
  outcome.docked = docked.docked;
  outcome.time_to_dock_s = docked.time_s;
  outcome.final_error_mm = final_error_mm(docked, truth, control.last_setpoint());
}

DockRun::DockRun(const DockScenario& scenario, const DockSettings& settings, DockParts parts)
    : impl_(std::make_unique<Impl>(scenario, settings, std::move(parts))) {}
DockRun::~DockRun() = default;

const std::vector<ThrusterSpec>& DockRun::thrusters() const { return impl_->profile.thrusters; }
const std::string& DockRun::controller_name() const { return impl_->control.controller_name(); }
const PoseSource& DockRun::estimator() const { return *impl_->source; }

// A two-stage pipeline, one core each: while frame k is tracked and its command computed, the world moves the
// vehicle through [t_k, t_k+1] and renders frame k+1. So a command acts from the next frame on, one frame of
// latency, as on the papers' PC, which computed during the next video frame.
DockOutcome DockRun::run(const FrameSink& sink) {
  Impl& m = *impl_;
  const auto wall_start = std::chrono::steady_clock::now();
  const double dt = 1.0 / m.scenario.fps;
  const int max_frames = m.max_frames();
  DockWorld& sim = *m.world;
  Loop loop(m.profile.thrusters.size());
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
    const DockDecision decision = m.control.step(row, dt, [&](DockFrame& r) { m.track(world, r); });

    WorldFrame upcoming = next.get();
    row.thrust_n = sim.vehicle().state().thrust_n;
    row.rod = sim.rod(t + dt);
    row.frame_ms = ms_since(frame_start);
    sink(row, world, *m.source);
    loop.acting = m.control.volts();
    world = std::move(upcoming);
    ++frame;

    outcome.final_state = decision.state;
    outcome.final_reason = decision.reason;
    if (loop.over(decision, t)) break;
  }
  m.conclude(outcome, frame, dt, world.truth);
  outcome.wall_s = ms_since(wall_start) / 1000.0;
  return outcome;
}

std::string describe_docked(double time_to_dock_s, double rod_offset_mm) {
  char text[96];
  std::snprintf(text, sizeof text, "docked at %.1f s, rod %.1f mm off the hole's axis", time_to_dock_s,
                rod_offset_mm);
  return text;
}

std::string describe(const DockOutcome& outcome) {
  if (outcome.docked) return describe_docked(outcome.time_to_dock_s, outcome.final_error_mm);
  char text[160];
  std::snprintf(text, sizeof text, "not docked (%s: %s), %.0f mm from the setpoint", to_string(outcome.final_state),
                outcome.final_reason.c_str(), outcome.final_error_mm);
  return text;
}

}  // namespace dualeye::dock
