// The closed docking loop against the simulator's ground truth: a disturbed run still docks and the pushes are
// the size the papers' experiments used; a hidden sphere does not drag the estimate; the active marker docks in
// dark turbid water; anything in the loop that throws puts every thruster at neutral, and the driver plug-in gets
// that neutral command in the same frame; a driver plug-in receives every command.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "engine/stats/quantile.hpp"
#include "host/dock/dock_run.hpp"
#include "host/sim/renderer.hpp"
#include "support/plugin_probe.hpp"

namespace dualeye::dock {
namespace {

std::vector<DockFrame> run(const DockScenario& scenario, const DockSettings& settings, DockOutcome* outcome) {
  std::vector<DockFrame> rows;
  DockRun dock(scenario, settings);
  const DockOutcome result = dock.run([&](const DockFrame& row, const WorldFrame&, const PoseSource&) {
    rows.push_back(row);
  });
  if (outcome) *outcome = result;
  return rows;
}

// Largest excursion of one true axis from its value when the push began, within 4 s after it.
double excursion(const std::vector<DockFrame>& rows, const Push& push, int axis) {
  double before = 0, largest = 0;
  for (const DockFrame& row : rows) {
    const double value = row.truth.values()[axis];
    if (row.time_s <= push.start_s) before = value;
    else if (row.time_s <= push.start_s + 4) largest = std::max(largest, std::abs(value - before));
  }
  return largest;
}

TEST(DockLoop, DisturbedRunDocksAndThePushesAreThePapersSize) {
  const DockScenario& scenario = find_dock_scenario("disturbance");
  DockSettings settings;
  settings.seed = 2;
  DockOutcome outcome;
  const std::vector<DockFrame> rows = run(scenario, settings, &outcome);
  EXPECT_TRUE(outcome.docked) << to_string(outcome.final_state) << ": " << outcome.final_reason;
  EXPECT_LT(outcome.final_error_mm, 31.0);  // the rod went through the 35 mm hole (4 mm rod radius)
  EXPECT_GE(outcome.time_to_dock_s, scenario.not_before_s);
  // The papers' pushes moved the regulated vehicle 150-200 mm (x, y, z) and turned it at about 15 deg/s.
  ASSERT_EQ(scenario.pushes.size(), 4u);
  for (int axis = 0; axis < 3; ++axis) {
    const double moved = excursion(rows, scenario.pushes[axis], axis);
    EXPECT_GT(moved, 120.0) << scenario.pushes[axis].label;
    EXPECT_LT(moved, 230.0) << scenario.pushes[axis].label;
  }
  double fastest_turn = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double dyaw = to_rpy_deg(rows[i].T_W_H.rotation).yaw_deg - to_rpy_deg(rows[i - 1].T_W_H.rotation).yaw_deg;
    fastest_turn = std::max(fastest_turn, std::abs(dyaw) / (rows[i].time_s - rows[i - 1].time_s));
  }
  EXPECT_GT(fastest_turn, 10.0);
  EXPECT_LT(fastest_turn, 25.0);
}

// Position error of the estimate (marker in H) per frame, from the time window [from_s, to_s).
std::vector<double> estimate_errors_mm(const std::vector<DockFrame>& rows, double from_s, double to_s) {
  std::vector<double> e;
  for (const DockFrame& row : rows)
    if (row.time_s >= from_s && row.time_s < to_s && row.detected)
      e.push_back(std::hypot(row.estimate.x_mm - row.truth.x_mm, row.estimate.y_mm - row.truth.y_mm,
                             row.estimate.z_mm - row.truth.z_mm));
  return e;
}

// The red sphere hidden while regulating: the occlusion hold keeps the estimate (it wandered to a p95 of 52 mm
// before, docs/docking.md), so the hidden windows track as well as the rest and the run docks.
TEST(DockLoop, RedSphereHiddenKeepsTheEstimateAndDocks) {
  DockOutcome outcome;
  const DockScenario& scenario = find_dock_scenario("occlusion");
  const std::vector<DockFrame> rows = run(scenario, DockSettings{}, &outcome);
  EXPECT_TRUE(outcome.docked) << to_string(outcome.final_state) << ": " << outcome.final_reason;
  std::vector<double> hidden;
  for (const Occlusion& o : scenario.occlusions) {
    const std::vector<double> e = estimate_errors_mm(rows, o.from_s + 0.5, o.to_s);
    hidden.insert(hidden.end(), e.begin(), e.end());
  }
  ASSERT_GT(hidden.size(), 400u) << "detection held while hidden";
  std::printf("[ occlusion ] while hidden: median %.2f mm, p95 %.2f mm over %zu frames\n", stats::quantile(hidden, 0.5),
              stats::quantile(hidden, 0.95), hidden.size());
  EXPECT_LT(stats::quantile(hidden, 0.5), 3.0);
  EXPECT_LT(stats::quantile(hidden, 0.95), 10.0);
}

// The thesis' LED-lit marker where the painted one is not found at all: dark turbid water.
TEST(DockLoop, TheActiveMarkerDocksInDarkTurbidWater) {
  DockOutcome outcome;
  const std::vector<DockFrame> rows = run(find_dock_scenario("active-dark"), DockSettings{}, &outcome);
  EXPECT_TRUE(outcome.docked) << to_string(outcome.final_state) << ": " << outcome.final_reason;
  EXPECT_LT(outcome.final_error_mm, 31.0);
  EXPECT_LT(stats::quantile(estimate_errors_mm(rows, 2, 1e9), 0.95), 3.0);
}

TEST(DockLoop, AControllerThatFailsPutsEveryThrusterAtNeutralAndSaysWhy) {
  DockSettings settings;
  settings.control.law = "plugin";
  settings.control.plugin_path = DUALEYE_EXAMPLE_CONTROLLER;
  settings.control.plugin_params = "fail=3";
  settings.duration_s = 1.0;
  const std::vector<DockFrame> rows = run(find_dock_scenario("pool-docking"), settings, nullptr);
  ASSERT_EQ(rows.size(), 30u);
  ASSERT_FALSE(rows.front().event.empty());
  EXPECT_NE(rows.front().event.find("returned 3"), std::string::npos) << rows.front().event;
  for (const DockFrame& row : rows) {
    EXPECT_EQ(row.state, DockState::failsafe);
    for (double v : row.volts) EXPECT_EQ(v, kNeutralVolts);
  }
  // With every thruster at neutral from the start, the vehicle stays where it was.
  const Eigen::Vector3d moved = rows.back().T_W_H.translation_mm - rows.front().T_W_H.translation_mm;
  EXPECT_LT(moved.norm(), 1e-6);
}

TEST(DockLoop, ADriverPlugInReceivesEveryCommand) {
  test::Probe probe(DUALEYE_EXAMPLE_DRIVER);
  ASSERT_TRUE(probe.ok());
  const auto sends = probe.fn<std::uint32_t (*)()>("example_driver_sends");
  ASSERT_NE(sends, nullptr);
  const std::uint32_t before = sends();
  DockSettings settings;
  settings.driver_path = DUALEYE_EXAMPLE_DRIVER;
  settings.duration_s = 0.5;
  const std::vector<DockFrame> rows = run(find_dock_scenario("pool-docking"), settings, nullptr);
  EXPECT_EQ(sends() - before, rows.size());
}

// A plug-in controller that works for 10 frames and then fails: the driver plug-in gets the neutral command at
// that frame (not one frame later) and at every frame after, and before it got the controller's commands.
TEST(DockLoop, AControllerThatFailsMidRunSendsNeutralToTheDriverInThatFrame) {
  test::Probe probe(DUALEYE_EXAMPLE_DRIVER);
  ASSERT_TRUE(probe.ok());
  const auto sends = probe.fn<std::uint32_t (*)()>("example_driver_sends");
  const auto last_time = probe.fn<double (*)()>("example_driver_last_time");
  const auto last_count = probe.fn<std::uint32_t (*)()>("example_driver_last_count");
  const auto last_volt = probe.fn<double (*)(std::uint32_t)>("example_driver_last_volt");
  ASSERT_TRUE(sends && last_time && last_count && last_volt);
  DockSettings settings;
  settings.control.law = "plugin";
  settings.control.plugin_path = DUALEYE_EXAMPLE_CONTROLLER;
  settings.control.plugin_params = "fail_after=10";
  settings.driver_path = DUALEYE_EXAMPLE_DRIVER;
  settings.duration_s = 1.0;
  struct Sent {
    std::uint32_t sends;
    double time_s;
    std::vector<double> volts;
  };
  std::vector<Sent> sent;  // what the driver held when each frame's sink ran (after that frame's send)
  std::vector<DockFrame> rows;
  DockRun dock(find_dock_scenario("pool-docking"), settings);
  dock.run([&](const DockFrame& row, const WorldFrame&, const PoseSource&) {
    rows.push_back(row);
    Sent s{sends(), last_time(), {}};
    for (std::uint32_t i = 0; i < last_count(); ++i) s.volts.push_back(last_volt(i));
    sent.push_back(s);
  });
  ASSERT_EQ(rows.size(), 30u);
  bool commanded = false;  // some frame before the failure sent a non-neutral command
  for (std::size_t k = 0; k < rows.size(); ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    ASSERT_EQ(sent[k].sends, sent[0].sends + k) << "one send per frame";
    EXPECT_EQ(sent[k].time_s, rows[k].time_s) << "this frame's command, not the previous one's";
    ASSERT_EQ(sent[k].volts.size(), rows[k].volts.size());
    EXPECT_EQ(sent[k].volts, rows[k].volts);
    if (k < 10) {
      EXPECT_NE(rows[k].state, DockState::failsafe);
      for (double v : rows[k].volts) commanded = commanded || v != kNeutralVolts;
      EXPECT_TRUE(rows[k].fault.empty());
    } else {
      EXPECT_EQ(rows[k].state, DockState::failsafe);
      for (double v : sent[k].volts) EXPECT_EQ(v, kNeutralVolts);
    }
  }
  EXPECT_TRUE(commanded);
  EXPECT_NE(rows[10].event.find("returned 4"), std::string::npos) << rows[10].event;
  EXPECT_EQ(rows[10].fault, rows[10].event);
  for (std::size_t k = 11; k < rows.size(); ++k) EXPECT_TRUE(rows[k].event.empty()) << k;
}

}  // namespace
}  // namespace dualeye::dock
