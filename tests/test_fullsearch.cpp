// The full search on its own: the grid finds a known peak, its axes and size rules, and the figure draws the
// genes where the layout says.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "host/analysis/grid_search.hpp"
#include "host/analysis/heatmap_figure.hpp"

namespace dualeye::analysis {
namespace {

// A cone peaked at (x, z) = (3.4, 701.2) mm: the grid's best is the grid point nearest to it.
void cone(std::span<const Transform> poses, std::span<double> fitness) {
  for (std::size_t i = 0; i < poses.size(); ++i)
    fitness[i] = 1 - 0.01 * std::hypot(poses[i].translation_mm.x() - 3.4, poses[i].translation_mm.z() - 701.2);
}

Transform centre() {
  Transform t;
  t.translation_mm = {0, -5, 700};
  return t;
}

TEST(FullSearch, FindsTheNearestGridPointToThePeakAndKeepsTheOtherAxes) {
  GridSpec spec;
  spec.axes = {0, 2};
  spec.range_mm = 10;
  spec.step_mm = 0.5;
  std::vector<double> seen_y;
  const GridResult grid = full_search(
      [&](std::span<const Transform> poses, std::span<double> fitness) {
        for (const Transform& p : poses) seen_y.push_back(p.translation_mm.y());
        cone(poses, fitness);
      },
      centre(), spec);
  EXPECT_EQ(grid.n, (std::array<long, 2>{41, 41}));
  EXPECT_EQ(grid.fitness.size(), 41u * 41u);
  EXPECT_DOUBLE_EQ(grid.best.value[0], 3.5);
  EXPECT_DOUBLE_EQ(grid.best.value[1], 701.0);
  for (const double y : seen_y) ASSERT_EQ(y, -5);
  EXPECT_DOUBLE_EQ(grid.value(0, 0), -10);
  EXPECT_DOUBLE_EQ(grid.value(1, 40), 710);
}

TEST(FullSearch, RotationAxesTurnAboutTheCameraAxesThroughTheMarker) {
  // Peak: x = 3.4 mm and the centre's rotation turned 2.3 degrees about the camera's z axis.
  const Eigen::Quaterniond target(Eigen::AngleAxisd(2.3 * std::numbers::pi / 180, Eigen::Vector3d::UnitZ()));
  const auto fitness = [&](std::span<const Transform> poses, std::span<double> out) {
    for (std::size_t i = 0; i < poses.size(); ++i) {
      EXPECT_EQ(poses[i].translation_mm.z(), 700) << "a turn leaves the marker in place";
      out[i] = 1 - std::abs(poses[i].translation_mm.x() - 3.4) -
               rotation_angle_deg(poses[i].rotation, target * centre().rotation);
    }
  };
  GridSpec spec;
  spec.axes = parse_axes("x,rz");
  const GridResult grid = full_search(fitness, centre(), spec);
  EXPECT_EQ(grid.n, (std::array<long, 2>{41, 41}));
  EXPECT_DOUBLE_EQ(grid.best.value[0], 3);
  EXPECT_DOUBLE_EQ(grid.best.value[1], 2.5);
  Transform turned = centre();
  turned.rotation = Eigen::AngleAxisd(-3 * std::numbers::pi / 180, Eigen::Vector3d::UnitY()) * turned.rotation;
  spec.axes = parse_axes("ry,z");
  const GridPoint p = on_axes(spec, centre(), turned, 0);
  EXPECT_NEAR(p.value[0], -3, 1e-9);
  EXPECT_DOUBLE_EQ(p.value[1], 700);
  EXPECT_EQ(gap_text(spec, p, {{0, 700}, 0}, GapStyle::prose), "ry 3.000 deg, z 0.000 mm");
  EXPECT_EQ(gap_text(spec, p, {{0, 700}, 0}, GapStyle::key_value), "difference_ry_deg=3.000 difference_z_mm=0.000");
  spec.axes = parse_axes("x,y");
  EXPECT_EQ(gap_text(spec, {{3, 4}, 0}, {{0, 0}, 0}, GapStyle::prose), "5.000 mm");
  EXPECT_EQ(gap_text(spec, {{3, 4}, 0}, {{0, 0}, 0}, GapStyle::key_value), "distance_mm=5.000");
}

TEST(FullSearch, LargeGridsAreScoredInBatchesWithProgress) {
  GridSpec spec;
  spec.range_mm = 150;  // 301 x 301 = 90601 points: two batches
  long calls = 0, last = 0;
  const GridResult grid = full_search(cone, centre(), spec, [&](long done, long total) {
    ++calls;
    last = done;
    EXPECT_EQ(total, 301 * 301);
  });
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(last, 301 * 301);
  EXPECT_EQ(grid.fitness.size(), 301u * 301u);
}

TEST(FullSearch, AxesAndSizesAreChecked) {
  EXPECT_EQ(parse_axes("y,z"), (std::array<int, 2>{1, 2}));
  EXPECT_THROW(parse_axes("x,x"), std::invalid_argument);
  EXPECT_THROW(parse_axes("x,w"), std::invalid_argument);
  EXPECT_THROW(parse_axes("x"), std::invalid_argument);
  EXPECT_EQ(parse_axes("x,rz"), (std::array<int, 2>{0, 5}));
  GridSpec spec;
  spec.step_mm = 0;
  EXPECT_THROW(points_per_axis(spec, 0), std::invalid_argument);
  spec.step_mm = 1;
  spec.range_mm = 2.5;
  EXPECT_EQ(points_per_axis(spec, 0), 5);
  spec.range_mm = 1e4;  // 20001^2 points
  EXPECT_THROW(full_search(cone, centre(), spec), std::invalid_argument);
}

TEST(FullSearchFigure, HasTheDocumentedSizeAndDrawsTheGenesWhereTheAxesMapThem) {
  GridSpec spec;
  spec.axes = {0, 2};
  const GridResult grid = full_search(cone, centre(), spec);
  const GridPoint gene{{-12.0, 708.0}, 0};
  const FullSearchFigure figure{grid, on_axes(spec, centre(), centre(), 1.0), {gene}, 7};
  const cv::Mat image = render_full_search(figure);
  ASSERT_EQ(image.cols, kFigureWidthPx);
  ASSERT_EQ(image.rows, kFigureHeightPx);
  const HeatmapAxes axes = heatmap_axes(grid);
  const cv::Vec3b at_gene =
      image.at<cv::Vec3b>(cvRound(axes.up.to_px(gene.value[1])), cvRound(axes.across.to_px(gene.value[0])));
  EXPECT_EQ(at_gene, cv::Vec3b(255, 255, 255));
  // The GA's best is the grid's centre, so its cross is at the map's centre.
  const cv::Vec3b at_best = image.at<cv::Vec3b>(kMapTopPx + kMapSizePx / 2, kMapLeftPx + kMapSizePx / 2);
  EXPECT_EQ(at_best, cv::Vec3b(0, 0, 255));
}

}  // namespace
}  // namespace dualeye::analysis
