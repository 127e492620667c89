// `dualeye dock` and `dualeye scenarios` through the binary: the README's main job docks and leaves its files;
// bad input gives the contract's exit code and one line naming what was wrong.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "support/test_support.hpp"

namespace dualeye {
namespace {

namespace fs = std::filesystem;
using test::read_text;
using test::run_dualeye;
using test::ScratchDir;
using test::write_text;

// run.csv has text cells (state, event): split it by hand. The header gives the column names.
struct RunCsv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  explicit RunCsv(const std::string& text) {
    std::istringstream lines(text);
    std::string line;
    for (bool first = true; std::getline(lines, line); first = false) {
      std::vector<std::string> cells;
      std::istringstream fields(line);
      for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
      (first ? header : rows.emplace_back()) = cells;
    }
  }
  std::size_t column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::runtime_error("no column " + name);
    return it - header.begin();
  }
};

TEST(DockCli, ScenariosListsEveryScenarioOfTheIssue) {
  const auto r = run_dualeye("scenarios");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"pool-docking", "disturbance", "occlusion", "lighting", "turbid", "bubbles",
                           "moving-marker", "current", "active-dark", "pool", "wide-lens"})
    EXPECT_NE(r.out.find(std::string("  ") + name + " "), std::string::npos) << name << " missing in\n" << r.out;
}

TEST(DockCli, DefaultRunDocksAndWritesItsFiles) {
  ScratchDir dir("dock-cli");
  const auto r = run_dualeye("dock --out '" + dir.path().string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("pool-docking: docked at"), std::string::npos) << r.out;

  const std::string summary = read_text(dir / "summary.json");
  EXPECT_NE(summary.find("\"docked\": true"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"scenario\": \"pool-docking\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"seed\": 1"), std::string::npos) << summary;

  // run.csv: the states in the order of the strategy, the rod in the hole at the end of docking.
  const RunCsv csv(read_text(dir / "run.csv"));
  ASSERT_GT(csv.rows.size(), 100u);
  for (const char* column : {"frame", "time_s", "state", "fitness", "detected", "est_x_mm", "true_x_mm", "sp_x_mm",
                             "err_y_mm", "est_err_z_mm", "v_h_left", "thrust_lateral_n", "rod_depth_mm", "event"})
    EXPECT_NO_THROW(csv.column(column)) << column;
  // The states in the strategy's order, each entered once.
  std::vector<std::string> states;
  for (const auto& row : csv.rows)
    if (states.empty() || states.back() != row[csv.column("state")]) states.push_back(row[csv.column("state")]);
  const std::vector<std::string> expected_tail = {"docking", "docked", "stay", "launch", "done"};
  ASSERT_GE(states.size(), expected_tail.size());
  EXPECT_EQ(std::vector<std::string>(states.end() - expected_tail.size(), states.end()), expected_tail);
  // The rod reached docked_depth (15 mm) inside the hole, by the simulator's ground truth.
  double deepest = -1e9;
  for (const auto& row : csv.rows) deepest = std::max(deepest, std::stod(row[csv.column("rod_depth_mm")]));
  EXPECT_GT(deepest, 15.0);

  const cv::Mat report = cv::imread(dir / "report.png");
  EXPECT_FALSE(report.empty());
}

TEST(DockCli, UnknownScenarioIsAUsageError) {
  ScratchDir dir("dock-cli-scenario");
  const auto r = run_dualeye("dock --scenario nope --out '" + (dir / "out") + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("dualeye: unknown scenario 'nope' (known: pool-docking"), std::string::npos) << r.err;
}

TEST(DockCli, BadConfigKeysAreNamed) {
  ScratchDir dir("dock-cli-bad");
  struct Case {
    const char* yaml;
    const char* expected;
  };
  for (const Case& c : {Case{"control: {kp: [1, 2]}\n", "control.kp: expected a list of 4 numbers"},
                        Case{"control: {law: bang-bang}\n", "control.law"},
                        Case{"docking: {stay: 3}\n", "docking.stay: unknown key"},
                        Case{"docking: {stay_s: -1}\n", "docking.stay_s"},
                        Case{"control: {linearise_dead_band: maybe}\n", "expected true or false"}}) {
    write_text(dir / "cfg.yml", c.yaml);
    const auto r = run_dualeye("dock --config '" + (dir / "cfg.yml") + "' --out '" + (dir / "out") + "'");
    EXPECT_EQ(r.exit_code, 2) << c.yaml;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.yaml << " gave: " << r.err;
    EXPECT_NE(r.err.find("cfg.yml"), std::string::npos) << r.err;
  }
}

TEST(DockCli, UnknownBackendIsAUsageError) {
  ScratchDir dir("dock-cli-backend");
  test::expect_failure(run_dualeye("dock --backend gpu --out '" + (dir / "out") + "'"), 2,
                       "backend: must be auto, cpu, reference, simd or vulkan, got 'gpu'");
}

TEST(DockCli, UnknownEstimatorIsAUsageError) {
  ScratchDir dir("dock-cli-estimator");
  test::expect_failure(run_dualeye("dock --estimator sonar --out '" + (dir / "out") + "'"), 2,
                       "unknown estimator 'sonar' (known: stereo, led-paper, led-pnp)");
}

// The same scenario and seed with the LED pipeline: summary.json names it, run.csv has its estimate and the truth.
TEST(DockCli, LedEstimatorRunNamesItselfAndFillsTheEstimate) {
  ScratchDir dir("dock-cli-led");
  const auto r = run_dualeye("dock --scenario led-regulate-0 --estimator led-pnp --duration 1 --out '" +
                             dir.path().string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string summary = read_text(dir / "summary.json");
  EXPECT_NE(summary.find("\"estimator\": \"led-pnp\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"controller\": \"sta\""), std::string::npos) << summary;
  const RunCsv csv(read_text(dir / "run.csv"));
  ASSERT_EQ(csv.rows.size(), 25u);
  int detected = 0;
  for (const auto& row : csv.rows) {
    if (row[csv.column("detected")] != "1") continue;
    ++detected;
    // The marker is 2.5-3.5 m ahead: the estimate there, within 100 mm of the truth in x.
    EXPECT_GT(std::stod(row[csv.column("est_x_mm")]), 2400);
    EXPECT_LT(std::abs(std::stod(row[csv.column("est_err_x_mm")])), 100);
  }
  EXPECT_GT(detected, 15);
}

TEST(DockCli, UnknownVehicleIsAUsageError) {
  ScratchDir dir("dock-cli-vehicle");
  const auto r = run_dualeye("dock --vehicle submarine --out '" + (dir / "out") + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown vehicle 'submarine'"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace dualeye
