// summary.json of `dualeye dock`: the statistics of seeded runs by hand, and the file's keys and nulls.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "host/dock/summary_json.hpp"
#include "dualeye/errors.hpp"
#include "support/test_support.hpp"

namespace dualeye::dock {
namespace {

DockOutcome outcome(std::uint64_t seed, bool docked, double time_s, double error_mm) {
  DockOutcome run;
  run.scenario = "pool-docking";
  run.seed = seed;
  run.docked = docked;
  run.time_to_dock_s = docked ? time_s : -1;
  run.final_error_mm = error_mm;
  run.final_state = docked ? DockState::done : DockState::servo;
  run.final_reason = docked ? "back at the servo pose" : "y error 41 mm > 35 mm";
  return run;
}

TEST(DockSummary, StatisticsOfSeededRunsByHand) {
  const std::vector<DockOutcome> runs = {outcome(1, true, 8, 4), outcome(2, false, 0, 120), outcome(3, true, 10, 6),
                                         outcome(4, true, 9, 2)};
  const SummaryStats stats = summary_stats(runs);
  EXPECT_EQ(stats.docked, 3);
  EXPECT_DOUBLE_EQ(stats.success_rate, 0.75);
  EXPECT_DOUBLE_EQ(stats.median_time_to_dock_s, 9);   // of 8, 9, 10: the undocked run has no time
  EXPECT_DOUBLE_EQ(stats.median_final_error_mm, 5);   // of 2, 4, 6, 120: between the middle two
  EXPECT_DOUBLE_EQ(summary_stats({outcome(1, false, 0, 50)}).median_time_to_dock_s, -1);
}

TEST(DockSummary, OneRunHasTheIssuesKeysAndNullForNoDock) {
  test::ScratchDir dir("dock-summary");
  write_summary_json(dir / "one.json", {"pool-docking", "papers-rov", "pid", 7, {outcome(7, false, 0, 80)}, "stereo"});
  const std::string json = test::read_text(dir / "one.json");
  for (const char* key : {"\"scenario\": \"pool-docking\"", "\"seed\": 7", "\"docked\": false",
                          "\"time_to_dock_s\": null", "\"final_error_mm\": 80.00"})
    EXPECT_NE(json.find(key), std::string::npos) << key << " in\n" << json;
  EXPECT_EQ(json.find("success_rate"), std::string::npos);
}

TEST(DockSummary, SeveralRunsAddTheSuccessRateAndEachResult) {
  test::ScratchDir dir("dock-summary");
  write_summary_json(dir / "many.json", {"disturbance", "papers-rov", "pid", 1,
                                         {outcome(1, true, 30, 3), outcome(2, false, 0, 90)}, "stereo"});
  const std::string json = test::read_text(dir / "many.json");
  for (const char* key : {"\"runs\": 2", "\"success_rate\": 0.5000", "\"median_time_to_dock_s\": 30.000",
                          "\"docked\": false", "\"results\": ["})
    EXPECT_NE(json.find(key), std::string::npos) << key << " in\n" << json;
  EXPECT_NE(json.find("\"seed\": 2"), std::string::npos);
}

TEST(DockSummary, UnwritablePathIsAnInputErrorNamingIt) {
  const DockSummary summary{"pool-docking", "papers-rov", "pid", 1, {outcome(1, true, 8, 4)}, "stereo"};
  try {
    write_summary_json("/nonexistent-dir/summary.json", summary);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/summary.json"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dualeye::dock
