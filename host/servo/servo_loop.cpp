#include "host/servo/servo_loop.hpp"

#include <algorithm>
#include <cmath>
#include <csignal>
#include <optional>
#include <stdexcept>

#include "dualeye/camera.hpp"
#include "engine/model/shown.hpp"
#include "host/dock/control_step.hpp"
#include "host/dock/dock_setup.hpp"
#include "host/files/calibration_file.hpp"
#include "dualeye/errors.hpp"
#include "host/io/image_view.hpp"
#include "host/servo/generation_governor.hpp"

namespace dualeye::servo {
namespace {

using Clock = std::chrono::steady_clock;
using Ms = std::chrono::duration<double, std::milli>;

constexpr const char* kDefaultVehicle = "papers-rov";  // `dualeye dock`'s default scenario's
constexpr std::chrono::milliseconds kPoll{50};          // the longest wait between looks at the stop request

double ms_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

std::string signal_name(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    default: return "signal " + std::to_string(signal);
  }
}

std::string what_of(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "unknown exception";
  }
}

// The controller before the driver, as `dock` makes them; a dry run has none.
dock::DockParts make_parts(const ServoSettings& s, const std::vector<ThrusterSpec>& thrusters, dock::DockParts given) {
  if (!given.controller) given.controller = dock::vehicle_controller(s.dock, thrusters);
  if (s.dry_run)
    given.driver.reset();
  else if (!given.driver)
    given.driver = dock::dock_driver(s.dock, thrusters);
  return given;
}

TrackerConfig checked_tracker_config(const ServoSettings& s) {
  TrackerConfig config = s.dock.tracker;
  config.ga.seed = static_cast<unsigned>(s.dock.seed);
  try {
    validate(config);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  return config;
}

// What one run carries from tick to tick.
struct Run {
  ServoOutcome out;
  Clock::time_point start;   // the run's wall-clock start
  std::optional<double> t0;  // the first pair's capture time: row times count from it
  double last_t = 0;         // the last row's time
  std::string last_state;    // the last row's state
  Clock::time_point last_pair_wall;
  bool stalled = false;      // the watchdog fired and no pair came since
  double fault_t = 0;        // when the last fault was found (recovery counts from it)
  std::size_t plan_row = 0;
  int generations = 0;       // per frame, for the next pair
};

// What every tick of one run uses.
struct Ticking {
  live::LiveStereo& source;
  const ServoSink& sink;
  const std::atomic<int>& stop;
  const std::vector<PlannedRow>* plan;  // a replay's, else null
  GenerationGovernor& governor;
  int most;  // the config's generations per frame (0: auto)
};

}  // namespace

struct ServoLoop::Impl {
  ServoSettings settings;
  StereoRig rig;
  Marker marker;
  Eigen::Quaterniond R_facing = default_T_H_cam().rotation;
  sim::VehicleProfile profile;
  dock::ControlStep control;  // the plug-ins load first: a config error stops before the tracker starts
  TrackerConfig tracker_config;
  std::optional<Tracker> tracker;

  Impl(const StereoRig& r, const Marker& m, const ServoSettings& s, dock::DockParts parts)
      : settings(s),
        rig(r),
        marker(m),
        profile(dock::vehicle_profile(s.dock.vehicle.empty() ? kDefaultVehicle : s.dock.vehicle)),
        control(s.dock.docking, make_parts(s, profile.thrusters, std::move(parts)), profile.thrusters, true),
        tracker_config(checked_tracker_config(s)) {}

  void first_pair(const live::LivePair& pair);
  void pair_tick(Run& run, const live::LivePair& pair, const ServoSink& sink);
  void fault_tick(Run& run, const std::string& what, const ServoSink& sink, std::optional<double> at = {});
  void account(Run& run, const dock::DockFrame& row, const ServoSink& sink, const live::LivePair* pair,
               const TrackResult* result);
  double wall_time(const Run& run) const;
  std::chrono::milliseconds wait_for(const Run& run) const;
  Ms watchdog() const { return Ms(settings.servo.watchdog_ms); }
  std::string watchdog_reason() const {
    return "no fresh stereo pair for " + shown(settings.servo.watchdog_ms) + " ms";
  }
  bool tick(Run& run, const Ticking& t);
  bool on_timeout(Run& run, const Ticking& t);
  bool fail(Run& run, std::exception_ptr error, const std::string& end, const std::string& prefix,
            const ServoSink& sink);
};

// The image size is known now: the calibration's is checked (or set) and the tracker starts.
void ServoLoop::Impl::first_pair(const live::LivePair& pair) {
  check_image_size(rig, settings.calib_file, pair.left.cols, pair.left.rows);
  try {
    tracker.emplace(rig, marker, tracker_config);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

// How long the next wait for a pair may take: kPoll, or less when the watchdog falls due sooner, so that it fires
// on time (within a millisecond of servo.watchdog_ms) rather than at the next poll.
std::chrono::milliseconds ServoLoop::Impl::wait_for(const Run& run) const {
  if (!run.t0 || run.stalled) return kPoll;
  const auto due = run.last_pair_wall + watchdog();
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(due - Clock::now());
  return std::clamp(left + std::chrono::milliseconds(1), std::chrono::milliseconds(1), kPoll);
}

// A row's time when no pair gives one: the last pair's plus the wall time since.
double ServoLoop::Impl::wall_time(const Run& run) const {
  if (!run.t0) return 0;
  return run.last_t + ms_between(run.last_pair_wall, Clock::now()) / 1000;
}

void ServoLoop::Impl::pair_tick(Run& run, const live::LivePair& pair, const ServoSink& sink) {
  const auto start = Clock::now();
  if (!run.t0) run.t0 = pair.time_s;
  dock::DockFrame row;
  row.frame = static_cast<int>(run.out.ticks);
  row.time_s = pair.time_s - *run.t0;
  row.generations = run.generations;
  const double dt = run.out.ticks == 0 ? 0 : row.time_s - run.last_t;
  const double recover_s = settings.servo.recover_after_s;
  const bool recovered = control.latched() && recover_s > 0 && row.time_s - run.fault_t >= recover_s;
  if (recovered) control.restart();
  TrackResult result;
  control.step(row, dt, [&](dock::DockFrame& r) {
    if (run.generations > 0) tracker->set_generations_per_frame(run.generations);
    const auto tracked = Clock::now();
    result = tracker->track(view_of(pair.left), view_of(pair.right), pair.time_s);
    r.track_ms = ms_between(tracked, Clock::now());
    fill_tracking(r, result, R_facing);
  });
  const auto sent = Clock::now();
  row.latency_ms = ms_between(pair.grabbed, sent);
  row.frame_ms = ms_between(start, sent);
  if (recovered) row.event = "fail-safe cleared after " + shown(recover_s) + " s of fresh pairs; " + row.event;
  run.out.latency_ms.push_back(row.latency_ms);
  ++run.out.pairs;
  run.last_pair_wall = sent;
  run.stalled = false;
  account(run, row, sink, &pair, &result);
}

void ServoLoop::Impl::fault_tick(Run& run, const std::string& what, const ServoSink& sink, std::optional<double> at) {
  dock::DockFrame row;
  row.frame = static_cast<int>(run.out.ticks);
  row.time_s = at.value_or(wall_time(run));
  row.fresh = false;  // and no generations: nothing was tracked
  control.fault(row, what);
  account(run, row, sink, nullptr, nullptr);
}

// The row's bookkeeping: time in the previous state, faults, then the sink.
void ServoLoop::Impl::account(Run& run, const dock::DockFrame& row, const ServoSink& sink,
                              const live::LivePair* pair, const TrackResult* result) {
  if (!run.last_state.empty()) run.out.state_s[run.last_state] += std::max(0.0, row.time_s - run.last_t);
  run.out.state_s.try_emplace(to_string(row.state), 0.0);
  run.last_state = to_string(row.state);
  run.last_t = row.time_s;
  if (!row.fault.empty()) {
    run.fault_t = row.time_s;
    run.out.faults.push_back(shown(row.time_s) + " s: " + row.fault);
  }
  ++run.out.ticks;
  sink(row, pair, result);
}

ServoLoop::ServoLoop(const StereoRig& rig, const Marker& marker, const ServoSettings& settings, dock::DockParts parts)
    : impl_(std::make_unique<Impl>(rig, marker, settings, std::move(parts))) {}
ServoLoop::~ServoLoop() = default;

const std::vector<ThrusterSpec>& ServoLoop::thrusters() const { return impl_->profile.thrusters; }
const std::string& ServoLoop::controller_name() const { return impl_->control.controller_name(); }
const std::string& ServoLoop::vehicle_name() const { return impl_->profile.name; }
void ServoLoop::send_neutral() { impl_->control.start(0); }

// Waits for pairs in steps of at most kPoll, so a stop request is seen within that. The watchdog counts from
// the last pair on the wall clock; a replay's watchdog ticks come from its plan instead (lock-step, never late).
ServoOutcome ServoLoop::run(live::LiveStereo& source, const ServoSink& sink, const std::atomic<int>& stop,
                            const std::vector<PlannedRow>* plan) {
  Impl& m = *impl_;
  Run run;
  run.start = Clock::now();
  run.out.frame_period_s = source.frame_period_s() > 0 ? source.frame_period_s() : 1.0 / 30;
  const int most = m.tracker_config.ga.generations_per_frame;  // 0: auto, which fits its own budget
  GenerationGovernor governor(most, m.settings.servo.min_generations, run.out.frame_period_s);
  run.generations = most > 0 ? governor.generations() : 0;
  m.control.start(0);
  const Ticking ticking{source, sink, stop, plan, governor, most};
  while (m.tick(run, ticking)) {
  }
  run.out.overruns = governor.overruns();
  run.out.counters = source.counters();
  run.out.wall_s = ms_between(run.start, Clock::now()) / 1000;
  return run.out;
}

// One pass of the loop: a stop, a planned watchdog tick, or a wait for the source and what it gave. False when
// the run is over.
bool ServoLoop::Impl::tick(Run& run, const Ticking& t) {
  if (const int signal = t.stop.load()) {
    run.out.end = signal_name(signal);
    fault_tick(run, "stopped by " + run.out.end, t.sink);
    return false;
  }
  const bool planned = t.plan && run.plan_row < t.plan->size();
  if (planned && !(*t.plan)[run.plan_row].fresh) {
    fault_tick(run, watchdog_reason(), t.sink, (*t.plan)[run.plan_row++].time_s);
    return true;
  }
  live::LivePair pair;
  live::LiveStatus status;
  try {
    status = t.source.next(pair, wait_for(run));
  } catch (...) {
    return fail(run, std::current_exception(), "source failed", "source failed: ", t.sink);
  }
  if (status == live::LiveStatus::ended) {
    // A file or a recording ends; a camera does not: one that stops is gone, an input error.
    if (t.source.real_time())
      return fail(run, std::make_exception_ptr(InputError(t.source.name() + ": the live stream ended (a camera "
                                                          "that disappeared, or a pipeline that reached its end)")),
                  "source ended", "source ended: ", t.sink);
    run.out.end = "source ended";
    fault_tick(run, run.out.end, t.sink, run.last_t);  // at the last frame's time: a replay ends alike
    return false;
  }
  if (status == live::LiveStatus::timeout) return on_timeout(run, t);
  if (!tracker) {
    try {
      first_pair(pair);
    } catch (...) {
      return fail(run, std::current_exception(), "unusable frames", "", t.sink);
    }
  }
  if (planned) run.generations = (*t.plan)[run.plan_row++].generations;
  const auto tick_start = Clock::now();
  pair_tick(run, pair, t.sink);
  // The budget covers the whole tick, the sink's logging and streaming included.
  const int next = t.governor.after_frame(ms_between(tick_start, Clock::now()) / 1000);
  if (t.most > 0) run.generations = next;
  return true;
}

// No pair in this wait: the first pair overdue (an input error), or the watchdog due (once per stall).
bool ServoLoop::Impl::on_timeout(Run& run, const Ticking& t) {
  const auto now = Clock::now();
  if (!run.t0 && now - run.start > settings.first_pair_timeout) {
    const std::string what = "no stereo pair within " + shown(ms_between(run.start, now) / 1000) + " s of start";
    return fail(run, std::make_exception_ptr(InputError(what)), "no pair", "", t.sink);
  }
  if (run.t0 && !t.plan && !run.stalled && now - run.last_pair_wall >= watchdog()) {
    run.stalled = true;
    fault_tick(run, watchdog_reason(), t.sink);
  }
  return true;
}

// `error` ends the run: kept for the caller to rethrow, its message on a neutral row.
bool ServoLoop::Impl::fail(Run& run, std::exception_ptr error, const std::string& end, const std::string& prefix,
                           const ServoSink& sink) {
  run.out.error = std::move(error);
  run.out.end = end;
  fault_tick(run, prefix + what_of(run.out.error), sink);
  return false;
}

}  // namespace dualeye::servo
