// `dualeye fullsearch` end to end on a clean rendered frame: the grid's best agrees with the GA's within 1 mm
// and with the rendered truth within 2 mm, the GA's fitness is within a margin of the grid's best, so is the
// fitness at the truth, the heat map is written with the genes on it, and every bad input
// is exit 2 or 3 with one line naming the option or frame.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "host/analysis/heatmap_figure.hpp"
#include "host/io/csv_table.hpp"
#include "support/test_support.hpp"

namespace dualeye {
namespace {

namespace fs = std::filesystem;
using test::expect_failure;
using test::run_dualeye;
using test::ScratchDir;

constexpr int kFrames = 31;  // frames 0..30: the default search frame is the last
// On this clean pool frame the fitness falls about 0.045 per mm off its peak (measured on the grid: 0.981 at the
// top, 0.93 at 1 mm, 0.87 at 2 mm). A GA within half a millimetre of the top loses at most 0.02...
constexpr double kPeakTopMargin = 0.02;
// ...and the grid point nearest the truth is at most half a cell's diagonal (0.71 mm) from it.
constexpr double kTruthCellMargin = 0.035;

// "label a_mm=1.5 b=2" -> {a_mm: 1.5, b: 2} for the stdout line starting with `label`.
std::map<std::string, double> fields(const std::string& out, const std::string& label) {
  std::istringstream lines(out);
  std::map<std::string, double> values;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(label, 0) != 0) continue;
    std::istringstream words(line);
    for (std::string word; words >> word;)
      if (const auto eq = word.find('='); eq != std::string::npos) {
        try {
          values[word.substr(0, eq)] = std::stod(word.substr(eq + 1));
        } catch (const std::exception&) {  // backend=simd: not a number
        }
      }
  }
  return values;
}

class FullSearchCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    seq_ = new ScratchDir("fullsearch-cli");
    const auto r = run_dualeye("render --scenario pool --frames " + std::to_string(kFrames) + " --out '" +
                               seq_->path().string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    run_ = new test::CommandResult(run_dualeye(command() + " --out '" + (*seq_ / "heat.png") + "' --csv '" +
                                               (*seq_ / "grid.csv") + "'"));
  }
  static void TearDownTestSuite() {
    delete run_;
    delete seq_;
  }
  static std::string seq(const std::string& name) { return *seq_ / name; }
  static std::string command(const std::string& left = seq("left/%04d.png")) {
    return "fullsearch --calib '" + seq("calib.yml") + "' --marker '" + seq("marker.yml") + "' --left '" + left +
           "' --right '" + seq("right/%04d.png") + "'";
  }

  static ScratchDir* seq_;
  static test::CommandResult* run_;
  ScratchDir tmp_{"fullsearch-case"};
};
ScratchDir* FullSearchCli::seq_ = nullptr;
test::CommandResult* FullSearchCli::run_ = nullptr;

TEST_F(FullSearchCli, GridAndGaAgreeWithinOneMillimetreAndTheTruthWithinTwo) {
  ASSERT_EQ(run_->exit_code, 0) << run_->err;
  const auto ga = fields(run_->out, "ga_best"), grid = fields(run_->out, "grid_best");
  const auto summary = fields(run_->out, "distance_mm");
  ASSERT_EQ(summary.at("frame"), 30);
  EXPECT_LE(summary.at("distance_mm"), 1.0) << run_->out;
  EXPECT_LE(std::abs(ga.at("x_mm") - grid.at("x_mm")), 1.0);
  EXPECT_LE(std::abs(ga.at("y_mm") - grid.at("y_mm")), 1.0);
  // The GA sits on the top of the peak, not on its flank: the grid around it finds little more fitness.
  EXPECT_LE(grid.at("fitness") - ga.at("fitness"), kPeakTopMargin) << run_->out;
  EXPECT_GE(ga.at("fitness"), 0.6) << "detected";

  const CsvTable truth(seq("truth.csv"));
  const double true_x = truth.at(30, truth.column("x_mm")), true_y = truth.at(30, truth.column("y_mm"));
  EXPECT_NEAR(grid.at("x_mm"), true_x, 2.0);
  EXPECT_NEAR(grid.at("y_mm"), true_y, 2.0);
  // And the peak is the truth's: the grid point nearest the rendered pose scores within the margin of the best.
  const CsvTable cells(seq("grid.csv"));
  const std::size_t cx = cells.column("x_mm"), cy = cells.column("y_mm"), cf = cells.column("fitness");
  std::size_t nearest = 0;
  for (std::size_t r = 1; r < cells.rows(); ++r)
    if (std::hypot(cells.at(r, cx) - true_x, cells.at(r, cy) - true_y) <
        std::hypot(cells.at(nearest, cx) - true_x, cells.at(nearest, cy) - true_y))
      nearest = r;
  EXPECT_LE(grid.at("fitness") - cells.at(nearest, cf), kTruthCellMargin)
      << "at x " << cells.at(nearest, cx) << " y " << cells.at(nearest, cy);
  EXPECT_NE(run_->err.find("fullsearch"), std::string::npos) << "progress on stderr";
}

TEST_F(FullSearchCli, WritesTheHeatMapWithTheGenesAndTheGrid) {
  ASSERT_EQ(run_->exit_code, 0) << run_->err;
  const cv::Mat png = cv::imread(seq("heat.png"));
  ASSERT_FALSE(png.empty());
  EXPECT_EQ(png.cols, analysis::kFigureWidthPx);
  EXPECT_EQ(png.rows, analysis::kFigureHeightPx);
  // Pure white never occurs in viridis: white pixels on the map are gene dots.
  const cv::Mat map =
      png(cv::Rect(analysis::kMapLeftPx, analysis::kMapTopPx, analysis::kMapSizePx, analysis::kMapSizePx));
  cv::Mat white;
  cv::inRange(map, cv::Scalar(255, 255, 255), cv::Scalar(255, 255, 255), white);
  EXPECT_GT(cv::countNonZero(white), 0);
  // The GA's best is the grid's centre: the cross sits at the map's centre.
  EXPECT_EQ(map.at<cv::Vec3b>(analysis::kMapSizePx / 2, analysis::kMapSizePx / 2), cv::Vec3b(0, 0, 255));

  const CsvTable grid(seq("grid.csv"));
  EXPECT_EQ(grid.rows(), 41u * 41u);
  EXPECT_NO_THROW(grid.column("x_mm"));
  EXPECT_NO_THROW(grid.column("fitness"));
}

TEST_F(FullSearchCli, TheGasRotationIsAtTheGridsPeakWithinADegree) {
  const auto r = run_dualeye(command() + " --axes rx,ry --out '" + (tmp_ / "r.png") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto ga = fields(r.out, "ga_best"), grid = fields(r.out, "grid_best");
  EXPECT_EQ(ga.at("rx_deg"), 0) << "rotation axes count from the GA's rotation";
  EXPECT_LE(fields(r.out, "distance_deg").at("distance_deg"), 1.0) << r.out;
  EXPECT_LE(grid.at("fitness") - ga.at("fitness"), kPeakTopMargin) << r.out;
}

TEST_F(FullSearchCli, BadAxesAreExit2NamingTheOption) {
  const std::string out = " --out '" + (tmp_ / "h.png") + "'";
  expect_failure(run_dualeye(command() + out + " --axes x,x"), 2, "--axes 'x,x': the two axes must differ");
  expect_failure(run_dualeye(command() + out + " --axes x,w"), 2, "unknown axis 'w'");
  expect_failure(run_dualeye(command() + out + " --axes z"), 2, "--axes 'z'");
}

TEST_F(FullSearchCli, NonPositiveStepOrRangeAndHugeGridsAreExit2) {
  const std::string out = " --out '" + (tmp_ / "h.png") + "'";
  expect_failure(run_dualeye(command() + out + " --step 0"), 2, "--step 0");
  expect_failure(run_dualeye(command() + out + " --range -5"), 2, "--range -5");
  expect_failure(run_dualeye(command() + out + " --range 5000"), 2, "more than 4000000");
  expect_failure(run_dualeye(command() + out + " --step-deg 0"), 2, "--step-deg 0");
  EXPECT_FALSE(fs::exists(tmp_ / "h.png"));
}

TEST_F(FullSearchCli, AFrameBeyondTheSequenceIsExit3NamingIt) {
  expect_failure(run_dualeye(command() + " --out '" + (tmp_ / "h.png") + "' --frame 99"), 3, "--frame 99");
}

TEST_F(FullSearchCli, AnUnreadableFrameIsExit3NamingIt) {
  fs::create_directories(tmp_.path() / "left");
  for (int i = 0; i < 5; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "left/%04d.png", i);
    fs::copy_file(seq(name), tmp_ / name);
  }
  test::write_text(tmp_ / "left/0005.png", "not a png");
  expect_failure(run_dualeye(command(tmp_ / "left/%04d.png") + " --out '" + (tmp_ / "h.png") + "' --frame 5"), 3,
                 "frame 5");
}

}  // namespace
}  // namespace dualeye
