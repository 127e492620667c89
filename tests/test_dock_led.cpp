// Paper 004's LED estimator in the closed loop (host/dock/led_pose_source.hpp): the BlueROV2 under `sta` regulates
// toward the paper's reference point from the LED marker alone, its estimate is checked against the simulator's
// truth, and a marker gone for good ends with every thruster at neutral, as the loop's other faults do.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "dualeye/errors.hpp"
#include "host/dock/dock_run.hpp"
#include "host/dock/dock_scenario.hpp"
#include "host/dock/led_pose_source.hpp"
#include "host/dock/pose_source.hpp"
#include "host/dock/run_stats.hpp"

namespace dualeye::dock {
namespace {

DockSettings led_settings(const std::string& estimator, std::uint64_t seed, double duration_s) {
  DockSettings settings;
  settings.estimator = estimator;
  settings.seed = seed;
  settings.duration_s = duration_s;
  return settings;
}

std::vector<DockFrame> run(const DockScenario& scenario, const DockSettings& settings, std::string* estimator) {
  std::vector<DockFrame> rows;
  DockRun loop(scenario, settings);
  if (estimator) *estimator = loop.estimator().name();
  loop.run([&](const DockFrame& row, const WorldFrame&, const PoseSource&) { rows.push_back(row); });
  return rows;
}

double mean_regulation_mm(const std::vector<DockFrame>& rows, double from_s) {
  double sum = 0;
  int n = 0;
  for (const DockFrame& row : rows)
    if (row.time_s >= from_s) sum += regulation_error_mm(row), ++n;
  return n ? sum / n : -1;
}

// Seed 3 starts 660 mm from the reference (-2.5, 0.5) m. 8 s of the 30 s scenario: in bench_led_dock's runs
// (docs/led-monocular.md) the approach is over within 6 s. The loop drives the estimate to the reference, so the
// vehicle truly sits off it by the estimate's bias (paper's grows with the marker's bearing: about 100 mm here),
// plus the sway the estimate's noise and sta leave: the mean over the last 2 s is held under the median estimate
// error + 100 mm, and under a quarter of the start's.
TEST(DockLed, BothLedMethodsRegulateTheBlueRov2ToThePapersReference) {
  const DockScenario& scenario = find_dock_scenario("led-regulate-0.5");
  ASSERT_EQ(scenario.vehicle, "bluerov2");
  ASSERT_EQ(scenario.law, "sta");
  for (const char* estimator : {kLedPaperEstimator, kLedPnpEstimator}) {
    SCOPED_TRACE(estimator);
    std::string name;
    const std::vector<DockFrame> rows = run(scenario, led_settings(estimator, 3, 8), &name);
    EXPECT_EQ(name, estimator);
    ASSERT_EQ(rows.size(), 200u);  // 8 s at the paper's 25 fps
    // The setpoint is the paper's reference point as the marker in H, never the docking pose.
    for (const DockFrame& row : rows) {
      ASSERT_NE(row.state, DockState::docking) << row.time_s;
      ASSERT_EQ(row.setpoint.x_mm, 2500);
      ASSERT_EQ(row.setpoint.y_mm, -500);
    }
    const double start_mm = regulation_error_mm(rows.front());
    const double end_mm = mean_regulation_mm(rows, 6);
    const RunStats stats = run_stats(rows, 0, 200);
    EXPECT_GT(start_mm, 500);
    EXPECT_LT(end_mm, stats.estimate.median_mm + 100);
    EXPECT_LT(end_mm, start_mm / 4);

    std::printf("%s: regulation error %.0f mm at the start, %.0f mm over 6-8 s; estimate error mean %.1f, median "
                "%.1f, max %.1f mm over %d frames (%.0f %% detected)\n",
                estimator, start_mm, end_mm, stats.estimate.mean_mm, stats.estimate.median_mm, stats.estimate.max_mm,
                stats.estimate.samples, 100 * stats.detected_share);
    RecordProperty(std::string(estimator) + "_estimate_median_mm", std::to_string(stats.estimate.median_mm));
    EXPECT_GT(stats.detected_share, 0.9);  // 100 % of these frames with either
    // At 2.5-3.2 m: paper's depth-as-range and linear angle (eqs 2-6) cost it about 4 % of the range with the
    // marker 0.5 m to the side (108 mm here); pnp's solved pose is within 2 %.
    EXPECT_LT(stats.estimate.median_mm, std::string(estimator) == kLedPnpEstimator ? 50 : 160);
  }
}

// The paper's position carries no attitude: its yaw is the simulated IMU's, the true relative heading within a
// few sigma of its 0.5 deg noise; pnp's is its own solution's, noisier at 2.5 m.
TEST(DockLed, PaperTakesItsYawFromTheImu) {
  const std::vector<DockFrame> rows = run(find_dock_scenario("led-regulate-0"), led_settings(kLedPaperEstimator, 1, 2),
                                          nullptr);
  for (const DockFrame& row : rows) EXPECT_NEAR(row.estimate.yaw_deg, row.truth.yaw_deg, 5 * kImuYawSigmaDeg);
}

// The marker switched off from 1 s for good: lost after docking.lost_s, searching (a yaw sweep) for
// search_timeout_s, then the fail-safe: every thruster at neutral and no effort to the end.
TEST(DockLed, MarkerGoneForGoodEndsWithTheThrustersAtNeutral) {
  DockScenario scenario = find_dock_scenario("led-regulate-0");
  scenario.blackouts = {{1.0, 1e9}};
  DockSettings settings = led_settings(kLedPaperEstimator, 1, 4);
  settings.docking.search_timeout_s = 1.5;
  const std::vector<DockFrame> rows = run(scenario, settings, nullptr);
  ASSERT_FALSE(rows.empty());
  bool searched = false;
  for (const DockFrame& row : rows) {
    EXPECT_EQ(row.detected, row.time_s < 1.0) << row.time_s;
    searched = searched || row.state == DockState::search;
    // 1 s + lost_s 0.5 s + search_timeout_s 1.5 s, and a frame to spare.
    if (row.time_s < 3.05) continue;
    EXPECT_EQ(row.state, DockState::failsafe) << row.time_s;
    for (double v : row.volts) EXPECT_EQ(v, kNeutralVolts) << row.time_s;
    for (double e : row.effort) EXPECT_EQ(e, 0.0) << row.time_s;
  }
  EXPECT_TRUE(searched);
  EXPECT_EQ(rows.back().state, DockState::failsafe);
}

TEST(DockLed, UnknownEstimatorIsAUsageErrorListingTheKnown) {
  DockSettings settings;
  settings.estimator = "sonar";
  try {
    DockRun loop(find_dock_scenario("led-regulate-0"), settings);
    FAIL() << "no error";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "unknown estimator 'sonar' (known: stereo, led-paper, led-pnp)");
  }
}

}  // namespace
}  // namespace dualeye::dock
