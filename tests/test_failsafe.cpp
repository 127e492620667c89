// The fail-safe, the strategy's and the dock loop's (docs/reliability-failsafe-section.md):
//   - search times out after exactly docking.search_timeout_s without a detection and goes neutral; that
//     fail-safe is not latched (a detection resumes servo), while fail() is latched for good;
//   - in the loop, a controller that throws or gives a non-finite voltage, or a driver that throws, puts the
//     neutral command on the driver in that same frame and in every frame after; a driver that refuses the
//     neutral command too is recorded and the run goes on;
//   - a run whose marker is out of view ends in failsafe with every thruster neutral after search_timeout_s.
// The loop's tests hand DockRun in-process stand-ins (DockParts) that record what they receive.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "dualeye/docking.hpp"
#include "host/dock/dock_run.hpp"
#include "host/dock/dock_scenario.hpp"

namespace dualeye {
namespace {

constexpr double kHz = 30;

// ---- The strategy alone: tick k at t = k / 30.

DockDecision unseen(DockingStrategy& s, int k) { return s.update({k / kHz, true, false, {}, 0.1}); }
DockDecision seen(DockingStrategy& s, int k, const Setpoint& at) {
  return s.update({k / kHz, true, true, AxisPose{at.x_mm, at.y_mm, at.z_mm, at.yaw_deg}, 0.9});
}

// The first tick whose state is not search, feeding undetected frames; -1 if none within `limit`.
int search_ends(DockingStrategy& s, int limit, std::vector<DockDecision>* log = nullptr) {
  for (int k = 0; k < limit; ++k) {
    const DockDecision d = unseen(s, k);
    if (log) log->push_back(d);
    if (d.state != DockState::search) return k;
  }
  return -1;
}

TEST(FailsafeStrategy, SearchTimesOutExactlyAtTheKeysValue) {
  struct Case {
    double timeout_s;
    int tick;  // the first tick with k / 30 >= timeout
    const char* reason;
  };
  for (const Case c : {Case{2.5, 75, "marker not found for 2.5 s"}, Case{1.01, 31, "marker not found for 1.01 s"},
                       Case{30, 900, "marker not found for 30 s"}}) {
    SCOPED_TRACE(c.timeout_s);
    DockingParams p;
    p.search_timeout_s = c.timeout_s;
    DockingStrategy s(p);
    std::vector<DockDecision> log;
    ASSERT_EQ(search_ends(s, 2000, &log), c.tick);
    const DockDecision& before = log[c.tick - 1];  // the last search tick still sweeps
    EXPECT_EQ(before.state, DockState::search);
    EXPECT_FALSE(before.neutral);
    EXPECT_NE(before.feedforward[kAxisYaw], 0);
    const DockDecision& fs = log.back();
    EXPECT_EQ(fs.state, DockState::failsafe);
    EXPECT_TRUE(fs.neutral);
    EXPECT_TRUE(fs.changed);
    EXPECT_EQ(fs.reason, c.reason);
    EXPECT_EQ(fs.mode, ControlMode::open_loop);
    EXPECT_EQ(fs.feedforward[kAxisYaw], 0);
  }
}

// search_timeout_s = 0 gives up at the first frame that does not detect the marker (not "never").
TEST(FailsafeStrategy, ZeroSearchTimeoutIsFailsafeAtTheFirstUndetectedFrame) {
  DockingParams p;
  p.search_timeout_s = 0;
  DockingStrategy s(p);
  const DockDecision d = unseen(s, 0);
  EXPECT_EQ(d.state, DockState::failsafe);
  EXPECT_TRUE(d.neutral);
  EXPECT_EQ(d.reason, "marker not found for 0 s");
  DockingStrategy found(p);
  EXPECT_EQ(seen(found, 0, p.servo).state, DockState::servo);  // a detection at the first frame still serves
}

// The search timeout's fail-safe stays neutral while nothing is seen and is not latched: there is no key for it,
// a detection always resumes servo (the reason "marker detected"), and a later loss searches for the full timeout
// again.
TEST(FailsafeStrategy, SearchTimeoutStaysNeutralUntilADetectionResumesServo) {
  DockingParams p;
  p.search_timeout_s = 1;
  DockingStrategy s(p);
  ASSERT_EQ(search_ends(s, 100), 30);
  for (int k = 31; k < 31 + 300; ++k) {  // 10 s more without the marker
    const DockDecision d = unseen(s, k);
    ASSERT_EQ(d.state, DockState::failsafe) << k;
    EXPECT_TRUE(d.neutral);
    EXPECT_FALSE(d.changed);
    EXPECT_EQ(d.reason, "marker not found for 1 s");
  }
  const DockDecision back = seen(s, 331, p.servo);
  EXPECT_EQ(back.state, DockState::servo);
  EXPECT_TRUE(back.changed);
  EXPECT_FALSE(back.neutral);
  EXPECT_EQ(back.mode, ControlMode::regulate);
  EXPECT_EQ(back.reason, "marker detected");
  // Lost again: search after lost_s (0.5 s = 15 ticks), then failsafe a full timeout (30 ticks) later.
  int k = 332;
  while (unseen(s, k).state == DockState::servo) ++k;
  EXPECT_EQ(k, 331 + 15);
  const int search_from = k++;
  while (unseen(s, k).state == DockState::search) ++k;
  EXPECT_EQ(k, search_from + 30);
}

// fail() (something in the loop threw) is latched even over a search timeout's fail-safe: the marker's return
// no longer resumes servo, and the reason becomes the throw's.
TEST(FailsafeStrategy, FailAfterASearchTimeoutLatchesForGood) {
  DockingParams p;
  p.search_timeout_s = 1;
  DockingStrategy s(p);
  ASSERT_EQ(search_ends(s, 100), 30);
  s.fail(31 / kHz, "driver: send returned 5");
  const DockDecision first = seen(s, 31, p.servo);
  EXPECT_EQ(first.state, DockState::failsafe);
  EXPECT_TRUE(first.changed);
  EXPECT_EQ(first.reason, "driver: send returned 5");
  for (int k = 32; k < 100; ++k) {
    const DockDecision d = seen(s, k, p.servo);
    ASSERT_EQ(d.state, DockState::failsafe) << k;
    EXPECT_TRUE(d.neutral);
    EXPECT_FALSE(d.changed);
  }
}

// ---- The dock loop with in-process stand-ins.

// Gives `volts_v` on every thruster; at call `bad_call` (0-based) and after, does `bad` instead.
class ScriptedController final : public ThrusterController {
 public:
  enum class Bad { none, throw_runtime, throw_other, nan, inf };
  ScriptedController(int bad_call, Bad bad, int* calls) : bad_call_(bad_call), bad_(bad), calls_(calls) {}
  std::string name() const override { return "scripted"; }
  void reset() override {}
  AxisValues last_effort() const override { return {}; }
  void command(const ControlInput&, std::span<double> volts) override {
    const int call = (*calls_)++;
    std::fill(volts.begin(), volts.end(), 2.0);
    if (bad_ == Bad::none || call < bad_call_) return;
    switch (bad_) {
      case Bad::throw_runtime: throw std::runtime_error("scripted: lost its gains");
      case Bad::throw_other: throw 42;
      case Bad::nan: volts[1] = std::numeric_limits<double>::quiet_NaN(); return;
      case Bad::inf: volts[0] = -std::numeric_limits<double>::infinity(); return;
      case Bad::none: return;
    }
  }

 private:
  int bad_call_;
  Bad bad_;
  int* calls_;
};

// Records every send it is given (the attempt, and whether it accepted it). From frame time `fail_from_s` on it
// throws: for every command (refuse_neutral) or only for one that is not all-neutral.
struct Sent {
  double time_s;
  std::vector<double> volts;
  bool accepted;
};
class RecordingDriver final : public ThrusterDriver {
 public:
  RecordingDriver(std::vector<Sent>* log, double fail_from_s = 1e9, bool refuse_neutral = false)
      : log_(log), fail_from_s_(fail_from_s), refuse_neutral_(refuse_neutral) {}
  void send(const DriverCommand& command) override {
    const std::span<const double> volts = command.volts;
    const double time_s = command.time_s;
    const bool neutral = std::all_of(volts.begin(), volts.end(), [](double v) { return v == kNeutralVolts; });
    if (command.neutral) {
      EXPECT_TRUE(neutral) << "a neutral command with other volts at " << time_s << " s";
    }
    const bool refuse = time_s >= fail_from_s_ - 1e-9 && (refuse_neutral_ || !neutral);
    log_->push_back({time_s, {volts.begin(), volts.end()}, !refuse});
    if (refuse) throw std::runtime_error("recording driver: bus down");
  }

 private:
  std::vector<Sent>* log_;
  double fail_from_s_;
  bool refuse_neutral_;
};

using Bad = ScriptedController::Bad;
std::unique_ptr<ThrusterController> scripted(int bad_call, Bad bad, int* calls) {
  return std::make_unique<ScriptedController>(bad_call, bad, calls);
}

bool all_neutral(const std::vector<double>& volts) {
  return !volts.empty() && std::all_of(volts.begin(), volts.end(), [](double v) { return v == kNeutralVolts; });
}

struct LoopRun {
  std::vector<dock::DockFrame> rows;
  dock::DockOutcome outcome;
};

LoopRun run_loop(const dock::DockScenario& scenario, const dock::DockSettings& settings, dock::DockParts parts) {
  LoopRun r;
  dock::DockRun loop(scenario, settings, std::move(parts));
  r.outcome =
      loop.run([&](const dock::DockFrame& row, const dock::WorldFrame&, const dock::PoseSource&) { r.rows.push_back(row); });
  return r;
}

LoopRun run_pool(double duration_s, std::unique_ptr<ThrusterController> controller, std::vector<Sent>* sent,
                 double fail_from_s = 1e9, bool refuse_neutral = false) {
  dock::DockSettings settings;
  settings.duration_s = duration_s;
  dock::DockParts parts;
  parts.controller = std::move(controller);
  parts.driver = std::make_unique<RecordingDriver>(sent, fail_from_s, refuse_neutral);
  return run_loop(dock::find_dock_scenario("pool-docking"), settings, std::move(parts));
}

// The accepted sends, one per frame, at the frame's time.
std::vector<Sent> accepted(const std::vector<Sent>& sent) {
  std::vector<Sent> out;
  for (const Sent& s : sent)
    if (s.accepted) out.push_back(s);
  return out;
}

// What every bad-controller case must show: frames before `bad` get the controller's 2 V on the driver, the
// frame `bad` and every later one get all-neutral in the same frame; the event at `bad` contains `why`.
void expect_neutral_from(const LoopRun& r, const std::vector<Sent>& sent, std::size_t bad, const std::string& why) {
  ASSERT_EQ(r.rows.size(), 9u);
  const std::vector<Sent> ok = accepted(sent);
  ASSERT_EQ(ok.size(), r.rows.size()) << "one accepted send per frame";
  EXPECT_EQ(sent.size(), ok.size()) << "nothing was refused";
  for (std::size_t k = 0; k < r.rows.size(); ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    EXPECT_EQ(ok[k].time_s, r.rows[k].time_s);
    EXPECT_EQ(ok[k].volts, r.rows[k].volts);
    for (double v : ok[k].volts) EXPECT_TRUE(std::isfinite(v));
    if (k < bad) {
      EXPECT_NE(r.rows[k].state, DockState::failsafe);
      EXPECT_EQ(ok[k].volts, std::vector<double>(ok[k].volts.size(), 2.0));
    } else {
      EXPECT_EQ(r.rows[k].state, DockState::failsafe);
      EXPECT_TRUE(all_neutral(ok[k].volts));
    }
  }
  EXPECT_NE(r.rows[bad].event.find(why), std::string::npos) << r.rows[bad].event;
  EXPECT_EQ(r.rows[bad].fault, r.rows[bad].event);
  for (std::size_t k = bad + 1; k < r.rows.size(); ++k) EXPECT_TRUE(r.rows[k].event.empty()) << k;
  EXPECT_EQ(r.outcome.final_state, DockState::failsafe);
  EXPECT_EQ(r.outcome.final_reason, r.rows[bad].event);
}

TEST(FailsafeLoop, AControllerThatThrowsPutsNeutralOnTheDriverInThatFrame) {
  std::vector<Sent> sent;
  int calls = 0;
  const LoopRun r = run_pool(0.3, scripted(4, Bad::throw_runtime, &calls), &sent);
  expect_neutral_from(r, sent, 4, "scripted: lost its gains");
  EXPECT_EQ(calls, 5) << "a latched fail-safe no longer asks the controller";
}

TEST(FailsafeLoop, AnythingThrownCountsNotOnlyStdExceptions) {
  std::vector<Sent> sent;
  int calls = 0;
  const LoopRun r = run_pool(0.3, scripted(2, Bad::throw_other, &calls), &sent);
  expect_neutral_from(r, sent, 2, "unknown exception");
}

TEST(FailsafeLoop, ANonFiniteCommandLatchesTheFailsafeAndNeverReachesTheDriver) {
  for (const Bad bad : {Bad::nan, Bad::inf}) {
    SCOPED_TRACE(bad == Bad::nan ? "nan" : "-inf");
    std::vector<Sent> sent;
    int calls = 0;
    const LoopRun r = run_pool(0.3, scripted(3, bad, &calls), &sent);
    expect_neutral_from(r, sent, 3, "scripted: non-finite command");
    EXPECT_NE(r.rows[3].event.find(bad == Bad::nan ? "nan V for thruster '" : "-inf V"), std::string::npos)
        << r.rows[3].event;
  }
}

// A driver that refuses a command gets one try of the neutral command in the same frame; it takes it here.
TEST(FailsafeLoop, ADriverThatThrowsIsSentNeutralOnceInThatFrame) {
  std::vector<Sent> sent;
  int calls = 0;
  const LoopRun r = run_pool(0.3, scripted(0, Bad::none, &calls), &sent, 5 / kHz);
  ASSERT_EQ(r.rows.size(), 9u);
  ASSERT_EQ(sent.size(), 10u);  // frames 0-4 once, frame 5 twice (refused 2 V, then neutral), 6-8 once
  for (int k = 0; k < 5; ++k) {
    EXPECT_TRUE(sent[k].accepted) << k;
    EXPECT_EQ(sent[k].volts, std::vector<double>(sent[k].volts.size(), 2.0)) << k;
  }
  EXPECT_FALSE(sent[5].accepted);
  EXPECT_EQ(sent[5].time_s, r.rows[5].time_s);
  EXPECT_TRUE(sent[6].accepted);
  EXPECT_EQ(sent[6].time_s, r.rows[5].time_s);
  EXPECT_TRUE(all_neutral(sent[6].volts));
  for (std::size_t i = 7; i < sent.size(); ++i) EXPECT_TRUE(sent[i].accepted && all_neutral(sent[i].volts)) << i;
  EXPECT_EQ(r.rows[5].state, DockState::failsafe);
  EXPECT_EQ(r.rows[5].event, "recording driver: bus down");
  EXPECT_EQ(r.outcome.final_reason, "recording driver: bus down");
}

// A driver that refuses the neutral command too: recorded in the reason and in every frame's fault, and the run
// goes on to its end with the thrusters' command at neutral.
TEST(FailsafeLoop, ADriverThatRefusesNeutralTooIsRecordedAndTheRunGoesOn) {
  std::vector<Sent> sent;
  int calls = 0;
  LoopRun r;
  ASSERT_NO_THROW(r = run_pool(0.3, scripted(0, Bad::none, &calls), &sent, 5 / kHz, true));
  ASSERT_EQ(r.rows.size(), 9u);
  ASSERT_EQ(sent.size(), 5u + 4 * 2);  // from frame 5: the frame's (neutral from 6 on) command, then one neutral retry
  const std::string why = "recording driver: bus down; neutral not sent: recording driver: bus down";
  EXPECT_EQ(r.rows[5].event, why);
  EXPECT_EQ(r.outcome.final_state, DockState::failsafe);
  EXPECT_EQ(r.outcome.final_reason, why);
  for (std::size_t k = 5; k < r.rows.size(); ++k) {
    EXPECT_EQ(r.rows[k].state, DockState::failsafe) << k;
    EXPECT_TRUE(all_neutral(r.rows[k].volts)) << k;
    EXPECT_EQ(r.rows[k].fault, why) << k;
    EXPECT_EQ(r.rows[k].event, why) << k;  // a fault without a state change is still on the row
    const Sent& retry = sent[5 + 2 * (k - 5) + 1];
    EXPECT_EQ(retry.time_s, r.rows[k].time_s);
    EXPECT_TRUE(all_neutral(retry.volts));
  }
}

// The marker far out of view (68 degrees off the cameras' axis; the sweep turns the vehicle a few degrees in the
// second it searches): search sweeps for search_timeout_s, then the run ends in failsafe with every thruster at
// neutral from that frame on, on the driver too.
TEST(FailsafeLoop, AMarkerOutOfViewEndsInFailsafeWithNeutralThrustersAfterTheSearchTimeout) {
  dock::DockScenario scenario = dock::find_dock_scenario("pool-docking");
  scenario.start_nominal = {1000, 2500, -40, 0};
  scenario.start_spread = {0, 0, 0, 0};
  scenario.station_yaw_spread_deg = 0;
  dock::DockSettings settings;
  settings.docking.search_timeout_s = 1.0;
  settings.duration_s = 1.5;
  std::vector<Sent> sent;
  dock::DockParts parts;
  parts.driver = std::make_unique<RecordingDriver>(&sent);
  const LoopRun r = run_loop(scenario, settings, std::move(parts));
  ASSERT_EQ(r.rows.size(), 45u);
  ASSERT_EQ(sent.size(), 45u);
  bool swept = false;
  for (std::size_t k = 0; k < r.rows.size(); ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    const dock::DockFrame& row = r.rows[k];
    EXPECT_FALSE(row.detected);
    EXPECT_TRUE(row.fault.empty());
    EXPECT_EQ(sent[k].time_s, row.time_s);
    EXPECT_EQ(sent[k].volts, row.volts);
    if (k < 30) {
      EXPECT_EQ(row.state, DockState::search);
      swept = swept || !all_neutral(row.volts);
    } else {
      EXPECT_EQ(row.state, DockState::failsafe);
      EXPECT_TRUE(all_neutral(row.volts));
    }
  }
  EXPECT_TRUE(swept) << "search drives the yaw sweep";
  EXPECT_EQ(r.rows[30].event, "marker not found for 1 s");
  EXPECT_EQ(r.outcome.final_state, DockState::failsafe);
  EXPECT_EQ(r.outcome.final_reason, "marker not found for 1 s");
  EXPECT_FALSE(r.outcome.docked);
  // The thrust decays toward zero behind the neutral command (first-order lag): smaller at the end than at 1 s.
  double at_timeout = 0, at_end = 0;
  for (double n : r.rows[30].thrust_n) at_timeout += std::abs(n);
  for (double n : r.rows.back().thrust_n) at_end += std::abs(n);
  EXPECT_LT(at_end, at_timeout + 1e-12);
}

}  // namespace
}  // namespace dualeye
