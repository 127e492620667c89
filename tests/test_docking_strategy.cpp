// The docking state machine against hand-worked tick schedules. Frames arrive at 30 Hz: tick k is at t = k / 30.
// Holds ("condition continuously for T") are judged on fresh detected frames in the current state: the hold
// starts at the first satisfying frame after entering the state and completes at the first satisfying frame
// at least T later. The frame that enters a state does not count towards that state's hold.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "dualeye/docking.hpp"

namespace dualeye {
namespace {

constexpr double kHz = 30;

AxisPose at_servo(const DockingParams& p, double dy = 0, double dz = 0, double x = NAN) {
  return AxisPose{std::isnan(x) ? p.servo.x_mm : x, p.servo.y_mm + dy, p.servo.z_mm + dz, p.servo.yaw_deg};
}

// Feeds a scripted stream into a strategy, one tick per call, and keeps every decision.
class Script {
 public:
  explicit Script(const DockingParams& params = {}, double t0 = 0) : strategy(params), params(params), t0_(t0) {}

  double time() const { return t0_ + static_cast<double>(tick_) / kHz; }
  int tick() const { return tick_; }  // the tick the next call makes

  // Each returns a copy of the decision: a reference into `log` would dangle once a later tick reallocates it
  // (a test that keeps the first decision and reads it after many more ticks read freed memory).
  DockDecision seen(const AxisPose& pose) { return step(true, true, pose); }
  DockDecision unseen() { return step(true, false, {}); }    // a frame without detection
  DockDecision no_frame() { return step(false, false, {}); }  // the camera delivered nothing
  // A detected pose that follows the previous decision's setpoint exactly (one tick of lag), y/z/x offsets added.
  DockDecision follow(double dy = 0, double dz = 0) {
    const Setpoint s = log.empty() ? params.servo : log.back().setpoint;
    return seen(AxisPose{s.x_mm, s.y_mm + dy, s.z_mm + dz, s.yaw_deg});
  }
  // Repeats `one` until the state differs from `state` or `limit` ticks passed; returns the tick that left it.
  template <typename F>
  int until_not(DockState state, int limit, F one) {
    for (int i = 0; i < limit; ++i) {
      const int k = tick_;
      if (one().state != state) return k;
    }
    return -1;
  }

  DockingStrategy strategy;
  DockingParams params;
  std::vector<DockDecision> log;

 private:
  DockDecision step(bool fresh, bool detected, const AxisPose& pose) {
    DockObservation o;
    o.time_s = time();
    o.frame_fresh = fresh;
    o.detected = detected;
    o.pose = pose;
    o.fitness = detected ? 0.9 : 0.1;
    log.push_back(strategy.update(o));
    ++tick_;
    return log.back();
  }
  double t0_;
  int tick_ = 0;
};

// servo at tick 0 (the first frame detects), then good frames: the hold runs from tick 1 and completes at
// tick 6 (t6 - t1 = 5/30 = 0.1667 s >= 0.165 s; 4/30 = 0.133 s is not enough).
void into_docking(Script& s) {
  ASSERT_EQ(s.seen(at_servo(s.params)).state, DockState::servo);
  for (int k = 1; k <= 5; ++k) ASSERT_EQ(s.follow().state, DockState::servo) << k;
  ASSERT_EQ(s.follow().state, DockState::docking);
}

TEST(DockingStrategy, StartsInSearchAndSweepsYawReversingEverySweep) {
  Script s;
  const DockDecision& d0 = s.unseen();
  EXPECT_EQ(d0.state, DockState::search);
  EXPECT_TRUE(d0.changed);  // the first decision always says so
  EXPECT_EQ(d0.mode, ControlMode::open_loop);
  EXPECT_FALSE(d0.neutral);
  EXPECT_EQ(d0.feedforward[kAxisYaw], 0.25);
  EXPECT_EQ(d0.feedforward[kAxisX], 0);
  EXPECT_EQ(d0.feedforward[kAxisY], 0);
  EXPECT_EQ(d0.feedforward[kAxisZ], 0);
  while (s.tick() < 600) s.unseen();
  // search_sweep_s = 8: + on [0, 8), - on [8, 16), + again from 16 s.
  EXPECT_FALSE(s.log[1].changed);
  EXPECT_EQ(s.log[1].reason, d0.reason);
  EXPECT_EQ(s.log[239].feedforward[kAxisYaw], 0.25);
  EXPECT_EQ(s.log[240].feedforward[kAxisYaw], -0.25);
  EXPECT_EQ(s.log[479].feedforward[kAxisYaw], -0.25);
  EXPECT_EQ(s.log[480].feedforward[kAxisYaw], 0.25);
  for (const DockDecision& d : s.log) {
    EXPECT_EQ(d.state, DockState::search);
    EXPECT_EQ(d.mode, ControlMode::open_loop);
    EXPECT_FALSE(d.neutral);
  }
  // no frames at all also sweeps until the stale rule: here frames arrive, so only the search timeout ends it.
}

TEST(DockingStrategy, DetectionEntersServo) {
  Script s;
  s.unseen();
  s.unseen();
  const DockDecision& d = s.seen(at_servo(s.params, 50, 50, 900));
  EXPECT_EQ(d.state, DockState::servo);
  EXPECT_TRUE(d.changed);
  EXPECT_EQ(d.reason, "marker detected");
  EXPECT_EQ(d.mode, ControlMode::regulate);
  EXPECT_FALSE(d.neutral);
  EXPECT_EQ(d.setpoint.x_mm, 600);
  EXPECT_EQ(d.setpoint.z_mm, -67);
  EXPECT_EQ(d.feedforward[kAxisYaw], 0);
  EXPECT_FALSE(s.seen(at_servo(s.params, 50, 50, 900)).changed);
  EXPECT_EQ(s.log.back().reason, "marker detected");
}

TEST(DockingStrategy, SmallYZErrorFor165msEntersDockingAtTheSixthFrame) {
  Script s;
  s.seen(at_servo(s.params, 100));  // tick 0: servo
  // Just under 20 mm in y and z, x far off (x does not matter for entering).
  for (int k = 1; k <= 5; ++k) ASSERT_EQ(s.seen(at_servo(s.params, 19.9, -19.9, 700)).state, DockState::servo) << k;
  const DockDecision& d = s.seen(at_servo(s.params, 19.9, -19.9, 700));  // tick 6
  EXPECT_EQ(d.state, DockState::docking);
  EXPECT_TRUE(d.changed);
  EXPECT_EQ(d.reason, "y-z error < 20 mm for 0.165 s");
  EXPECT_EQ(d.mode, ControlMode::regulate);
  EXPECT_EQ(d.setpoint.x_mm, 600);  // the ramp starts at the servo x
}

TEST(DockingStrategy, UndetectedFrameRestartsTheHoldButAMissingFrameDoesNot) {
  {
    Script s;
    s.seen(at_servo(s.params));                                          // 0: servo
    for (int k = 1; k <= 4; ++k) s.seen(at_servo(s.params));             // 1..4 hold
    EXPECT_EQ(s.unseen().state, DockState::servo);                       // 5 breaks it
    const int k = s.until_not(DockState::servo, 50, [&] { return s.seen(at_servo(s.params)); });
    EXPECT_EQ(k, 11);                                                    // hold 6..11
  }
  {
    Script s;
    s.seen(at_servo(s.params));
    for (int k = 1; k <= 4; ++k) s.seen(at_servo(s.params));
    s.seen(at_servo(s.params, 20));  // 5: error of exactly 20 mm is not < 20: breaks it
    const int k = s.until_not(DockState::servo, 50, [&] { return s.seen(at_servo(s.params)); });
    EXPECT_EQ(k, 11);
  }
  {
    Script s;
    s.seen(at_servo(s.params));
    for (int k = 1; k <= 3; ++k) s.seen(at_servo(s.params));
    EXPECT_EQ(s.no_frame().state, DockState::servo);  // 4: no frame, no information: the hold goes on
    EXPECT_EQ(s.seen(at_servo(s.params)).state, DockState::servo);    // 5
    EXPECT_EQ(s.seen(at_servo(s.params)).state, DockState::docking);  // 6 = 1 + 0.1667 s
  }
}

TEST(DockingStrategy, NotBeforeDelaysDocking) {
  DockingParams p;
  p.not_before_s = 2;
  Script s(p);
  s.seen(at_servo(p));
  // The hold is complete at tick 6 but the time rule holds from t = 2 s = tick 60.
  const int k = s.until_not(DockState::servo, 100, [&] { return s.seen(at_servo(p)); });
  EXPECT_EQ(k, 60);
  EXPECT_EQ(s.log.back().state, DockState::docking);
}

TEST(DockingStrategy, RampAt40mmPerSecondReaches350After6p25sThenTimesOut) {
  Script s;
  into_docking(s);  // docking entered at tick 6 (t = 0.2 s)
  // The vehicle stays at x = 600 (never docks): x_d = 600 - 40 (t - 0.2) down to 350.
  const int kEnter = 6;
  for (int n = 1; n <= 200; ++n) {
    const DockDecision& d = s.seen(at_servo(s.params));
    ASSERT_EQ(d.state, DockState::docking) << n;
    EXPECT_NEAR(d.setpoint.x_mm, std::max(350.0, 600 - 40.0 * n / kHz), 1e-9) << n;
    EXPECT_EQ(d.setpoint.y_mm, 0);
    EXPECT_EQ(d.setpoint.z_mm, -67);
  }
  EXPECT_GT(s.log[kEnter + 187].setpoint.x_mm, 350);  // 6.233 s after entering: 350.67
  EXPECT_EQ(s.log[kEnter + 188].setpoint.x_mm, 350);  // 6.267 s >= 6.25 s: there
  // docking_timeout_s = 20: servo at the first tick >= 20 s after entering, tick 6 + 600.
  const int k = s.until_not(DockState::docking, 1000, [&] { return s.seen(at_servo(s.params)); });
  EXPECT_EQ(k, kEnter + 600);
  EXPECT_EQ(s.log.back().state, DockState::servo);
  EXPECT_EQ(s.log.back().reason, "not docked within 20 s");
  EXPECT_EQ(s.log.back().setpoint.x_mm, 600);
  // ... and it tries again: hold from the next frame, docking 5 frames later.
  const int again = s.until_not(DockState::servo, 50, [&] { return s.seen(at_servo(s.params)); });
  EXPECT_EQ(again, kEnter + 600 + 6);
}

TEST(DockingStrategy, ZeroApproachRateStepsAtOnce) {
  DockingParams p;
  p.approach_mm_per_s = 0;
  Script s(p);
  into_docking(s);
  EXPECT_EQ(s.log.back().setpoint.x_mm, 350);
}

TEST(DockingStrategy, MarkerLossWhileDockingGoesToServoThenSearchAfterLostS) {
  Script s;
  into_docking(s);                             // ticks 0..6, last detection at tick 6
  for (int k = 7; k <= 9; ++k) s.follow();     // 7..9 docking, last detection at tick 9
  const DockDecision& d = s.unseen();          // 10
  EXPECT_EQ(d.state, DockState::servo);
  EXPECT_TRUE(d.changed);
  EXPECT_EQ(d.reason, "marker lost while docking");
  EXPECT_EQ(d.setpoint.x_mm, 600);
  // lost_s = 0.5 s = 15 frames after the last detection (tick 9): search at tick 24.
  const int k = s.until_not(DockState::servo, 50, [&] { return s.unseen(); });
  EXPECT_EQ(k, 24);
  EXPECT_EQ(s.log.back().state, DockState::search);
  EXPECT_EQ(s.log.back().reason, "marker not detected for 0.5 s");
  EXPECT_EQ(s.log.back().mode, ControlMode::open_loop);
  EXPECT_EQ(s.log.back().feedforward[kAxisYaw], 0.25);  // a new sweep starts positive
}

TEST(DockingStrategy, MissingFrameWhileDockingIsNotALoss) {
  Script s;
  into_docking(s);
  EXPECT_EQ(s.no_frame().state, DockState::docking);
  EXPECT_EQ(s.follow().state, DockState::docking);
}

TEST(DockingStrategy, ErrorGrowthAbortsDocking) {
  {
    Script s;
    into_docking(s);
    EXPECT_EQ(s.follow(30).state, DockState::docking);  // between enter (20) and abort (35): keeps going
    const DockDecision& d = s.follow(41);
    EXPECT_EQ(d.state, DockState::servo);
    EXPECT_EQ(d.reason, "y error 41 mm > 35 mm");
    EXPECT_EQ(d.setpoint.x_mm, 600);
  }
  {
    Script s;
    into_docking(s);
    const DockDecision& d = s.follow(0, -36.26);
    EXPECT_EQ(d.state, DockState::servo);
    EXPECT_EQ(d.reason, "z error 36.3 mm > 35 mm");
  }
}

// The whole cycle with a vehicle that follows the setpoint with one tick of lag (pose at tick k = setpoint of
// tick k-1). Docking from tick 6; setpoint at tick 6+n = 600 - 4n/3. The pose is within 15 mm of 350 from
// tick 184 (pose = setpoint of n = 177 = 364 mm; n = 176 gives 365.3), so the 0.3 s hold (9 frames) ends at
// tick 193: docked. Stay from tick 194 for 3 s (90 frames): launch at tick 284, x_d from 350 back up at
// 40 mm/s, complete 188 frames later (6.267 s >= 6.25 s) at tick 472, where the pose (599.3) is within 20 mm.
TEST(DockingStrategy, FullCycleDockedStayLaunchDone) {
  Script s;
  into_docking(s);
  int k = s.until_not(DockState::docking, 400, [&] { return s.follow(); });
  ASSERT_EQ(k, 193);
  const DockDecision docked = s.log.back();
  EXPECT_EQ(docked.state, DockState::docked);
  EXPECT_TRUE(docked.changed);
  EXPECT_EQ(docked.reason, "x error < 15 mm, y-z error < 20 mm for 0.3 s");
  EXPECT_EQ(docked.setpoint.x_mm, 350);
  EXPECT_EQ(docked.mode, ControlMode::regulate);

  const DockDecision& stay = s.follow();  // 194
  EXPECT_EQ(stay.state, DockState::stay);
  EXPECT_TRUE(stay.changed);
  EXPECT_EQ(stay.setpoint.x_mm, 350);
  EXPECT_EQ(stay.mode, ControlMode::regulate);
  // The rod is in the hole: a big error and an undetected frame do not pull it out.
  EXPECT_EQ(s.follow(60, 60).state, DockState::stay);
  EXPECT_EQ(s.unseen().state, DockState::stay);
  k = s.until_not(DockState::stay, 200, [&] { return s.follow(); });
  ASSERT_EQ(k, 284);
  EXPECT_EQ(s.log.back().state, DockState::launch);
  EXPECT_EQ(s.log.back().reason, "stayed 3 s");
  EXPECT_EQ(s.log.back().setpoint.x_mm, 350);

  k = s.until_not(DockState::launch, 400, [&] { return s.follow(); });
  ASSERT_EQ(k, 472);
  EXPECT_NEAR(s.log[284 + 100].setpoint.x_mm, 350 + 40.0 * 100 / kHz, 1e-9);
  EXPECT_NEAR(s.log[471].setpoint.x_mm, 350 + 40.0 * 187 / kHz, 1e-9);
  const DockDecision done = s.log.back();
  EXPECT_EQ(done.state, DockState::done);
  EXPECT_TRUE(done.changed);
  EXPECT_EQ(done.setpoint.x_mm, 600);
  EXPECT_EQ(done.mode, ControlMode::regulate);

  // done stays done: lost marker, good poses (no docking again), big errors.
  for (int i = 0; i < 60; ++i) EXPECT_EQ(s.unseen().state, DockState::done);
  for (int i = 0; i < 60; ++i) EXPECT_EQ(s.seen(at_servo(s.params)).state, DockState::done);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(s.seen(at_servo(s.params, 80)).state, DockState::done);
  EXPECT_FALSE(s.log.back().changed);
  EXPECT_EQ(s.log.back().setpoint.x_mm, 600);
  EXPECT_EQ(s.log.back().mode, ControlMode::regulate);

  // A frame outage after done is a failsafe; when the marker comes back it is done again, not servo.
  int f = s.until_not(DockState::done, 20, [&] { return s.no_frame(); });
  EXPECT_GT(f, 0);
  EXPECT_EQ(s.log.back().state, DockState::failsafe);
  EXPECT_EQ(s.seen(at_servo(s.params)).state, DockState::done);
}

TEST(DockingStrategy, LaunchNeedsThePoseBackAtTheServoPose) {
  DockingParams p;
  p.approach_mm_per_s = 0;
  p.stay_s = 0.1;
  Script s(p);
  into_docking(s);
  // setpoint 350 at once; pose 350 from tick 7; hold 7..16 -> docked at 16, stay at 17, launch at 20 (0.1 s).
  EXPECT_EQ(s.until_not(DockState::docking, 50, [&] { return s.follow(); }), 16);
  EXPECT_EQ(s.until_not(DockState::docked, 5, [&] { return s.follow(); }), 17);
  EXPECT_EQ(s.until_not(DockState::stay, 50, [&] { return s.follow(); }), 20);
  EXPECT_EQ(s.log.back().setpoint.x_mm, 600);  // step back at once
  // Pose still at 350 (the vehicle has not backed off): launch continues.
  for (int i = 0; i < 10; ++i) EXPECT_EQ(s.seen(at_servo(p, 0, 0, 350)).state, DockState::launch);
  EXPECT_EQ(s.seen(at_servo(p, 0, 0, 579)).state, DockState::launch);  // x 21 mm off
  EXPECT_EQ(s.seen(at_servo(p, 25, 0, 590)).state, DockState::launch);  // y 25 mm off
  EXPECT_EQ(s.seen(at_servo(p, 0, -20, 590)).state, DockState::launch);  // z exactly 20: not < 20
  EXPECT_EQ(s.unseen().state, DockState::launch);
  EXPECT_EQ(s.seen(at_servo(p, 19, -19, 581)).state, DockState::done);
}

TEST(DockingStrategy, NoFrameForStalePoseSIsNeutralThenFramesAndDetectionServo) {
  Script s;
  s.seen(at_servo(s.params, 100));                        // 0: servo
  for (int k = 1; k <= 9; ++k) s.seen(at_servo(s.params, 100));  // last frame at tick 9 (0.3 s)
  // stale_pose_s = 0.25: failsafe at the first tick more than 0.25 s later: 8 frames = 0.267 s, tick 17.
  const int k = s.until_not(DockState::servo, 30, [&] { return s.no_frame(); });
  EXPECT_EQ(k, 17);
  const DockDecision fs = s.log.back();
  EXPECT_EQ(fs.state, DockState::failsafe);
  EXPECT_TRUE(fs.neutral);
  EXPECT_TRUE(fs.changed);
  EXPECT_EQ(fs.reason, "no frame for 0.267 s");
  EXPECT_EQ(fs.feedforward[kAxisYaw], 0);
  EXPECT_TRUE(s.no_frame().neutral);
  EXPECT_FALSE(s.log.back().changed);
  EXPECT_EQ(s.log.back().reason, fs.reason);
  // Frames without detection: still failsafe. A detection: servo.
  EXPECT_EQ(s.unseen().state, DockState::failsafe);
  EXPECT_EQ(s.unseen().state, DockState::failsafe);
  const DockDecision& back = s.seen(at_servo(s.params));
  EXPECT_EQ(back.state, DockState::servo);
  EXPECT_TRUE(back.changed);
  EXPECT_FALSE(back.neutral);
  EXPECT_EQ(back.mode, ControlMode::regulate);
}

TEST(DockingStrategy, NoFrameEverCountsFromTheFirstUpdate) {
  Script s({}, 5.0);  // the loop starts at t = 5 s and the camera never delivers
  const int k = s.until_not(DockState::search, 30, [&] { return s.no_frame(); });
  EXPECT_EQ(k, 8);  // 8/30 = 0.267 s > 0.25 s after the first update
  EXPECT_TRUE(s.log.back().neutral);
  EXPECT_EQ(s.log.back().feedforward[kAxisYaw], 0);
  EXPECT_TRUE(s.log[0].changed);
  EXPECT_FALSE(s.log[0].neutral);
}

TEST(DockingStrategy, LossOfFramesDuringStayIsStillAFailsafe) {
  DockingParams p;
  p.approach_mm_per_s = 0;
  Script s(p);
  into_docking(s);
  ASSERT_EQ(s.until_not(DockState::docking, 50, [&] { return s.follow(); }), 16);
  s.follow();  // 17: stay, last frame
  const int k = s.until_not(DockState::stay, 30, [&] { return s.no_frame(); });
  EXPECT_EQ(k, 25);
  EXPECT_TRUE(s.log.back().neutral);
}

TEST(DockingStrategy, FailLatchesNeutralForever) {
  Script s;
  into_docking(s);
  EXPECT_EQ(s.strategy.state(), DockState::docking);
  s.strategy.fail(s.time(), "controller: pid threw: bad gain");
  s.strategy.fail(s.time(), "a consequence");  // the first reason stays
  EXPECT_EQ(s.strategy.state(), DockState::failsafe);
  const DockDecision first = s.follow();
  EXPECT_EQ(first.state, DockState::failsafe);
  EXPECT_TRUE(first.neutral);
  EXPECT_TRUE(first.changed);
  EXPECT_EQ(first.reason, "controller: pid threw: bad gain");
  for (int i = 0; i < 100; ++i) {
    const DockDecision& d = (i % 3 == 0) ? s.seen(at_servo(s.params)) : (i % 3 == 1 ? s.unseen() : s.no_frame());
    EXPECT_EQ(d.state, DockState::failsafe);
    EXPECT_TRUE(d.neutral);
    EXPECT_FALSE(d.changed);
    EXPECT_EQ(d.reason, "controller: pid threw: bad gain");
    EXPECT_EQ(d.feedforward[kAxisYaw], 0);
  }
}

TEST(DockingStrategy, SearchTimeoutIsAFailsafeThatADetectionEnds) {
  Script s;
  // search_timeout_s = 30: failsafe at tick 900.
  const int k = s.until_not(DockState::search, 1000, [&] { return s.unseen(); });
  EXPECT_EQ(k, 900);
  EXPECT_EQ(s.log.back().state, DockState::failsafe);
  EXPECT_EQ(s.log.back().reason, "marker not found for 30 s");
  EXPECT_TRUE(s.log.back().neutral);
  EXPECT_EQ(s.log.back().feedforward[kAxisYaw], 0);
  for (int i = 0; i < 30; ++i) EXPECT_EQ(s.unseen().state, DockState::failsafe);
  const DockDecision& d = s.seen(at_servo(s.params));
  EXPECT_EQ(d.state, DockState::servo);
  EXPECT_EQ(d.reason, "marker detected");
}

TEST(DockingStrategy, SearchTimeoutCountsFromEachEntry) {
  Script s;
  s.seen(at_servo(s.params, 100));  // 0: servo
  // lost at tick 15 (0.5 s after tick 0): search from tick 15, timeout 900 ticks later.
  EXPECT_EQ(s.until_not(DockState::servo, 30, [&] { return s.unseen(); }), 15);
  EXPECT_EQ(s.until_not(DockState::search, 1000, [&] { return s.unseen(); }), 915);
  EXPECT_EQ(s.log[15 + 239].feedforward[kAxisYaw], 0.25);
  EXPECT_EQ(s.log[15 + 240].feedforward[kAxisYaw], -0.25);
}

TEST(DockingParams, DefaultsAreValid) { EXPECT_NO_THROW(validate(DockingParams{})); }

TEST(DockingParams, ValidateNamesTheKey) {
  auto fails = [](auto mutate, const std::string& key) {
    DockingParams p;
    mutate(p);
    try {
      validate(p);
      ADD_FAILURE() << key << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(key + ":"), std::string::npos) << e.what();
    }
    EXPECT_THROW(DockingStrategy{p}, std::invalid_argument) << key;
  };
  fails([](DockingParams& p) { p.stay_s = -1; }, "docking.stay_s");
  fails([](DockingParams& p) { p.enter_hold_s = NAN; }, "docking.enter_hold_s");
  fails([](DockingParams& p) { p.lost_s = -0.1; }, "docking.lost_s");
  fails([](DockingParams& p) { p.stale_pose_s = INFINITY; }, "docking.stale_pose_s");
  fails([](DockingParams& p) { p.docking_timeout_s = -5; }, "docking.docking_timeout_s");
  fails([](DockingParams& p) { p.docked_hold_s = -1; }, "docking.docked_hold_s");
  fails([](DockingParams& p) { p.not_before_s = -1; }, "docking.not_before_s");
  fails([](DockingParams& p) { p.search_timeout_s = -1; }, "docking.search_timeout_s");
  fails([](DockingParams& p) { p.search_sweep_s = 0; }, "docking.search_sweep_s");
  fails([](DockingParams& p) { p.servo.x_mm = INFINITY; }, "docking.servo.x_mm");
  fails([](DockingParams& p) { p.servo.yaw_deg = NAN; }, "docking.servo.yaw_deg");
  fails([](DockingParams& p) { p.dock_x_mm = 600; }, "docking.dock_x_mm");
  fails([](DockingParams& p) { p.dock_x_mm = NAN; }, "docking.dock_x_mm");
  fails([](DockingParams& p) { p.abort_error_mm = 15; }, "docking.abort_error_mm");
  fails([](DockingParams& p) { p.enter_error_mm = 0; }, "docking.enter_error_mm");
  fails([](DockingParams& p) { p.approach_mm_per_s = -1; }, "docking.approach_mm_per_s");
  fails([](DockingParams& p) { p.search_yaw_effort = 1.5; }, "docking.search_yaw_effort");
  fails([](DockingParams& p) { p.search_yaw_effort = -0.1; }, "docking.search_yaw_effort");
  fails([](DockingParams& p) { p.launched_error_mm = NAN; }, "docking.launched_error_mm");
  DockingParams equal;
  equal.abort_error_mm = equal.enter_error_mm;
  EXPECT_NO_THROW(validate(equal));
}

TEST(DockingParams, StateNames) {
  EXPECT_STREQ(to_string(DockState::search), "search");
  EXPECT_STREQ(to_string(DockState::servo), "servo");
  EXPECT_STREQ(to_string(DockState::docking), "docking");
  EXPECT_STREQ(to_string(DockState::docked), "docked");
  EXPECT_STREQ(to_string(DockState::stay), "stay");
  EXPECT_STREQ(to_string(DockState::launch), "launch");
  EXPECT_STREQ(to_string(DockState::done), "done");
  EXPECT_STREQ(to_string(DockState::failsafe), "failsafe");
}

}  // namespace
}  // namespace dualeye
