// Time-series figures: ticks at round numbers, the documented image size, and what lands on which pixels (a
// series on its row, a gap where the data is NaN, a band's tint over its columns, a marker on its column),
// checked on the rendered image.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "dualeye/errors.hpp"
#include "host/io/plot.hpp"
#include "host/io/plot_axes.hpp"
#include "support/expect_error.hpp"
#include "support/test_support.hpp"

namespace dualeye {
namespace {

using plot::FigureLayout;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<double> times(double from, double to, double step) {
  std::vector<double> t;
  for (int i = 0; from + i * step <= to + 1e-9; ++i) t.push_back(from + i * step);
  return t;
}

bool near_colour(const cv::Vec3b& pixel, const cv::Scalar& colour, int tolerance) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(int(pixel[c]) - int(std::lround(colour[c]))) > tolerance) return false;
  return true;
}

bool is_dark(const cv::Vec3b& p) { return p[0] < 110 && p[1] < 110 && p[2] < 110; }

// Interior rows of a frame (its edge lines left out).
int first_row(const cv::Rect& f) { return f.y + 1; }
int last_row(const cv::Rect& f) { return f.y + f.height - 2; }

int column(const FigureLayout& layout, double t) { return static_cast<int>(std::lround(layout.time.to_px(t))); }

// ---------------------------------------------------------------------------------------------------------------
// Ticks and ranges

TEST(PlotTicks, StepsAreOneTwoTwoAndAHalfOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(plot::nice_step(10, 5), 2);       // raw 2
  EXPECT_DOUBLE_EQ(plot::nice_step(7, 5), 2);        // raw 1.4
  EXPECT_DOUBLE_EQ(plot::nice_step(1, 4), 0.25);     // raw 0.25
  EXPECT_DOUBLE_EQ(plot::nice_step(100, 4), 25);     // raw 25
  EXPECT_DOUBLE_EQ(plot::nice_step(45, 5), 10);      // raw 9
  EXPECT_DOUBLE_EQ(plot::nice_step(3, 1), 5);        // raw 3
  EXPECT_DOUBLE_EQ(plot::nice_step(0.3, 3), 0.1);    // raw 0.1
  EXPECT_DOUBLE_EQ(plot::nice_step(60, 13), 5);      // raw 4.6
  EXPECT_DOUBLE_EQ(plot::nice_step(2200, 4), 1000);  // raw 550
  EXPECT_DOUBLE_EQ(plot::nice_step(0.004, 4), 0.001);
  EXPECT_DOUBLE_EQ(plot::nice_step(0.0042, 4), 0.002);  // raw 0.00105
  EXPECT_EQ(plot::nice_step(0, 5), 0);
  EXPECT_EQ(plot::nice_step(-1, 5), 0);
  EXPECT_EQ(plot::nice_step(kNaN, 5), 0);
  EXPECT_EQ(plot::nice_step(std::numeric_limits<double>::infinity(), 5), 0);
}

void expect_ticks(double lo, double hi, int target, const std::vector<double>& expected) {
  const std::vector<double> ticks = plot::nice_ticks(lo, hi, target);
  ASSERT_EQ(ticks.size(), expected.size()) << lo << ".." << hi;
  for (std::size_t i = 0; i < ticks.size(); ++i) EXPECT_NEAR(ticks[i], expected[i], 1e-12) << lo << ".." << hi;
}

TEST(PlotTicks, TicksAreTheStepsMultiplesInsideTheRange) {
  expect_ticks(-22, 22, 5, {-20, -10, 0, 10, 20});
  expect_ticks(0.05, 0.95, 4, {0.25, 0.5, 0.75});
  expect_ticks(0, 10, 5, {0, 2, 4, 6, 8, 10});  // the ends themselves
  expect_ticks(0.1, 0.7, 6, {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7});
  expect_ticks(-3.7, -1.2, 5, {-3.5, -3, -2.5, -2, -1.5});
  expect_ticks(1, 1, 4, {});
  const std::vector<double> around_zero = plot::nice_ticks(-0.3, 0.3, 3);
  ASSERT_EQ(around_zero.size(), 3u);
  EXPECT_FALSE(std::signbit(around_zero[1]));
}

TEST(PlotTicks, LabelsHaveTheDecimalsTheStepNeeds) {
  EXPECT_EQ(plot::tick_label(2.5, 2.5), "2.5");
  EXPECT_EQ(plot::tick_label(5, 2.5), "5.0");
  EXPECT_EQ(plot::tick_label(0.25, 0.25), "0.25");
  EXPECT_EQ(plot::tick_label(0.75, 0.25), "0.75");
  EXPECT_EQ(plot::tick_label(-10, 5), "-10");
  EXPECT_EQ(plot::tick_label(1000, 250), "1000");
  EXPECT_EQ(plot::tick_label(0.3, 0.1), "0.3");
  EXPECT_EQ(plot::tick_label(-1e-17, 0.1), "0.0");
  EXPECT_EQ(plot::tick_label(-0.0, 1), "0");
}

TEST(PlotRanges, TimeRangeCopesWithNoTimesOneTimeAndGaps) {
  const auto expect_range = [](const std::vector<double>& t, double lo, double hi) {
    const plot::Range r = plot::time_range(t);
    EXPECT_DOUBLE_EQ(r.lo, lo);
    EXPECT_DOUBLE_EQ(r.hi, hi);
  };
  expect_range({}, 0, 1);
  expect_range({4}, 3, 5);
  expect_range({4, 4, 4}, 3, 5);
  expect_range({kNaN, 2, 3, kNaN, 8}, 2, 8);
  expect_range({0, 60}, 0, 60);  // no padding along time
}

TEST(PlotRanges, ValueRangeIsTheDataPaddedWithTheGuidesOrTheGivenOne) {
  const auto expect_range = [](const PlotPanel& panel, double lo, double hi) {
    const plot::Range r = plot::value_range(panel);
    EXPECT_NEAR(r.lo, lo, 1e-12);
    EXPECT_NEAR(r.hi, hi, 1e-12);
  };
  expect_range(PlotPanel{"", {{"a", {0, 10}}}, {}, 0, 0}, -0.5, 10.5);     // 5% of 10
  expect_range(PlotPanel{"", {{"a", {0, 1}}}, {2}, 0, 0}, -0.1, 2.1);      // the guide included
  expect_range(PlotPanel{"", {{"a", {2, 2, 2}}}, {}, 0, 0}, 1.8, 2.2);     // constant: 10%
  expect_range(PlotPanel{"", {{"a", {0, 0}}}, {}, 0, 0}, -0.5, 0.5);       // constant 0
  expect_range(PlotPanel{"", {{"a", {kNaN, kNaN}}}, {}, 0, 0}, 0, 1);      // all NaN
  expect_range(PlotPanel{"", {}, {}, 0, 0}, 0, 1);                         // no data
  expect_range(PlotPanel{"", {}, {0.6}, 0, 0}, 0.54, 0.66);                // only a guide
  expect_range(PlotPanel{"", {{"a", {5, 50}}}, {100}, -1, 1}, -1, 1);      // given: as given
  expect_range(PlotPanel{"", {{"a", {0, 10}}}, {}, 3, 3}, -0.5, 10.5);     // lo >= hi: the data's
  expect_range(PlotPanel{"", {{"a", {0, 10}}}, {}, kNaN, 1}, -0.5, 10.5);  // NaN: the data's
  const double inf = std::numeric_limits<double>::infinity();
  expect_range(PlotPanel{"", {{"a", {inf, 1, -inf, 3}}}, {}, 0, 0}, 0.9, 3.1);  // infinities ignored
}

// ---------------------------------------------------------------------------------------------------------------
// Layout

TimeFigure empty_panels(int count, std::vector<double> time_s = times(0, 10, 0.5)) {
  TimeFigure figure;
  figure.title = "test";
  figure.time_s = std::move(time_s);
  for (int i = 0; i < count; ++i) figure.panels.push_back({"panel " + std::to_string(i), {}, {}, 0, 0});
  return figure;
}

TEST(PlotLayout, ImageIsTitleBandLegendPanelsAndBottomMargin) {
  TimeFigure figure = empty_panels(3);
  cv::Mat image = render_figure(figure);
  EXPECT_EQ(image.cols, 1400);
  EXPECT_EQ(image.rows, plot::kTitleHeightPx + 3 * 190 + plot::kBottomMarginPx);
  EXPECT_EQ(image.type(), CV_8UC3);

  figure.bands.push_back({1, 2, "search"});
  image = render_figure(figure, 900, 150);
  EXPECT_EQ(image.cols, 900);
  EXPECT_EQ(image.rows, plot::kTitleHeightPx + plot::kBandLegendHeightPx + 3 * 150 + plot::kBottomMarginPx);

  const FigureLayout layout = plot::layout_figure(figure, 900, 150);
  EXPECT_EQ(layout.size, image.size());
  ASSERT_EQ(layout.panels.size(), 3u);
  for (int p = 0; p < 3; ++p) {
    const cv::Rect& f = layout.panels[p].frame;
    EXPECT_EQ(f.y, plot::kTitleHeightPx + plot::kBandLegendHeightPx + p * 150 + plot::kPanelTitlePx);
    EXPECT_EQ(f.height, 150 - plot::kPanelTitlePx - plot::kPanelGapPx);
    EXPECT_EQ(f.x, layout.panels[0].frame.x);  // a shared time axis
    EXPECT_EQ(f.x + f.width, 900 - plot::kRightMarginPx);
  }
}

TEST(PlotLayout, AxesMapTheRangesOntoTheFramesEdgeRowsAndColumns) {
  TimeFigure figure = empty_panels(2, times(5, 65, 1));
  figure.panels[1].y_lo = -20, figure.panels[1].y_hi = 30;
  const FigureLayout layout = plot::layout_figure(figure, 1400, 190);
  const cv::Rect& f = layout.panels[1].frame;
  EXPECT_DOUBLE_EQ(layout.time.to_px(5), f.x);
  EXPECT_DOUBLE_EQ(layout.time.to_px(65), f.x + f.width - 1);
  EXPECT_DOUBLE_EQ(layout.time.to_px(35), f.x + (f.width - 1) / 2.0);
  EXPECT_DOUBLE_EQ(layout.panels[1].y.to_px(30), f.y);
  EXPECT_DOUBLE_EQ(layout.panels[1].y.to_px(-20), f.y + f.height - 1);
  EXPECT_DOUBLE_EQ(layout.panels[1].y.to_px(5), f.y + (f.height - 1) / 2.0);
  // about 13 time ticks across 1300 px: every 5 s from 5 to 65
  EXPECT_DOUBLE_EQ(layout.time_step, 5);
  EXPECT_EQ(layout.time_ticks.size(), 13u);
  EXPECT_DOUBLE_EQ(layout.panels[1].y_step, 10);
}

TEST(PlotLayout, RefusesImagesTooSmallToDraw) {
  EXPECT_THROW(render_figure(empty_panels(1), 100, 190), std::invalid_argument);
  EXPECT_THROW(render_figure(empty_panels(1), 1400, 20), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------------------------
// Pixels

TEST(PlotPixels, ConstantSeriesIsDrawnOnItsRowAndNowhereElse) {
  TimeFigure figure = empty_panels(2, times(0, 20, 0.25));
  figure.panels[1].y_lo = 0, figure.panels[1].y_hi = 10;
  figure.panels[1].series.push_back({"", std::vector<double>(figure.time_s.size(), 2.5)});
  const cv::Mat image = render_figure(figure);
  const FigureLayout layout = plot::layout_figure(figure, 1400, 190);
  const cv::Rect& f = layout.panels[1].frame;
  const int row = static_cast<int>(std::lround(layout.panels[1].y.to_px(2.5)));
  // 2.5 of 0..10 is three quarters of the way down the frame
  EXPECT_NEAR(row, f.y + 0.75 * (f.height - 1), 0.5);

  const cv::Scalar colour = plot::series_colour(0);
  int on_row = 0;
  for (int x = f.x + 1; x <= f.x + f.width - 2; ++x) {
    bool found = false;
    for (int y = row - 1; y <= row + 1; ++y) found = found || near_colour(image.at<cv::Vec3b>(y, x), colour, 24);
    on_row += found;
  }
  EXPECT_GE(on_row, (f.width - 2) * 95 / 100);
  for (int y = first_row(f); y <= last_row(f); ++y) {
    if (std::abs(y - row) <= 3) continue;
    for (int x = f.x + 1; x <= f.x + f.width - 2; ++x)
      ASSERT_FALSE(near_colour(image.at<cv::Vec3b>(y, x), colour, 60)) << "at row " << y << ", series row " << row;
  }
  // and not in the other panel
  const cv::Rect& other = layout.panels[0].frame;
  for (int y = first_row(other); y <= last_row(other); ++y)
    for (int x = other.x + 1; x <= other.x + other.width - 2; ++x)
      ASSERT_FALSE(near_colour(image.at<cv::Vec3b>(y, x), colour, 60));
}

TEST(PlotPixels, NaNLeavesAGapInTheLine) {
  TimeFigure figure = empty_panels(1, times(0, 10, 0.1));
  std::vector<double> y(figure.time_s.size(), 5.0);
  for (std::size_t i = 0; i < y.size(); ++i)
    if (figure.time_s[i] > 3.95 && figure.time_s[i] < 6.05) y[i] = kNaN;  // 4.0 .. 6.0 missing
  figure.panels[0].series.push_back({"", y});
  figure.panels[0].series.push_back({"", std::vector<double>(y.size(), kNaN)});  // all NaN: nothing at all
  const cv::Mat image = render_figure(figure);
  const FigureLayout layout = plot::layout_figure(figure, 1400, 190);
  const cv::Rect& f = layout.panels[0].frame;
  const cv::Scalar colour = plot::series_colour(0);
  const auto column_has_colour = [&](int x) {
    for (int row = first_row(f); row <= last_row(f); ++row)
      if (near_colour(image.at<cv::Vec3b>(row, x), colour, 60)) return true;
    return false;
  };
  for (int x = column(layout, 3.9) + 3; x <= column(layout, 6.1) - 3; ++x)
    ASSERT_FALSE(column_has_colour(x)) << "column " << x << " in the gap";
  for (int x = column(layout, 0.5); x <= column(layout, 3.8); ++x) ASSERT_TRUE(column_has_colour(x)) << x;
  for (int x = column(layout, 6.2); x <= column(layout, 9.5); ++x) ASSERT_TRUE(column_has_colour(x)) << x;
  for (int row = first_row(f); row <= last_row(f); ++row)
    for (int x = f.x + 1; x <= f.x + f.width - 2; ++x)
      ASSERT_FALSE(near_colour(image.at<cv::Vec3b>(row, x), plot::series_colour(1), 40));
}

TEST(PlotPixels, BandOrderFixesColoursAndTheLegendListsOnlyUsedLabels) {
  TimeFigure figure = empty_panels(1);
  figure.band_order = {"search", "servo", "docking"};
  figure.bands = {{2, 6, "docking"}};
  const cv::Mat image = render_figure(figure);
  const FigureLayout layout = plot::layout_figure(figure, 1400, 190);
  const cv::Rect& f = layout.panels.front().frame;
  // "docking" is third in the order: the third colour, although it is the only band.
  EXPECT_TRUE(near_colour(image.at<cv::Vec3b>((first_row(f) + last_row(f)) / 2 + 3, column(layout, 4.1)),
                          plot::band_tint(2), 3));
  int legend_unused = 0, legend_used = 0;
  for (int row = plot::kTitleHeightPx; row < plot::kTitleHeightPx + plot::kBandLegendHeightPx; ++row)
    for (int x = 0; x < image.cols; ++x) {
      legend_unused += near_colour(image.at<cv::Vec3b>(row, x), plot::band_tint(0), 3);
      legend_used += near_colour(image.at<cv::Vec3b>(row, x), plot::band_tint(2), 3);
    }
  EXPECT_EQ(legend_unused, 0);
  EXPECT_GT(legend_used, 100);
}

TEST(PlotPixels, BandTintsItsColumnsInEveryPanelAndSameLabelSameColour) {
  TimeFigure figure = empty_panels(2);
  figure.bands = {{2, 4.5, "search"}, {4.5, 6, "approach"}, {7, 8.5, "search"}};
  const cv::Mat image = render_figure(figure);
  const FigureLayout layout = plot::layout_figure(figure, 1400, 190);
  const auto tinted_share = [&](const cv::Rect& f, int x, const cv::Scalar& tint) {
    int tinted = 0;
    for (int row = first_row(f); row <= last_row(f); ++row)
      tinted += near_colour(image.at<cv::Vec3b>(row, x), tint, 3);
    return double(tinted) / (last_row(f) - first_row(f) + 1);
  };
  const cv::Scalar search = plot::band_tint(0), approach = plot::band_tint(1);
  EXPECT_GT(search[0] + search[1] + search[2], 3 * 180.0);  // light
  EXPECT_NE(search, approach);
  for (const plot::PanelLayout& panel : layout.panels) {
    // inside: nearly every row (grid lines cross it); edges: the band's first and last columns
    for (const double t : {2.3, 3.4, 7.2, 8.3})
      EXPECT_GT(tinted_share(panel.frame, column(layout, t), search), 0.9) << t;
    EXPECT_GT(tinted_share(panel.frame, column(layout, 2) + 1, search), 0.9);
    EXPECT_GT(tinted_share(panel.frame, column(layout, 8.5) - 1, search), 0.9);
    EXPECT_GT(tinted_share(panel.frame, column(layout, 5.2), approach), 0.9);
    // outside: white or grid, never tinted
    for (const double t : {1.2, 6.6, 9.2}) {
      const int x = column(layout, t);
      for (int row = first_row(panel.frame); row <= last_row(panel.frame); ++row) {
        const cv::Vec3b p = image.at<cv::Vec3b>(row, x);
        ASSERT_TRUE(p[0] == p[1] && p[1] == p[2]) << "tinted at t " << t;
      }
    }
    for (int x = column(layout, 2) - 3; x >= column(layout, 2) - 6; --x)
      EXPECT_EQ(tinted_share(panel.frame, x, search), 0);
  }
  // the legend row under the title shows the tints
  int legend_search = 0, legend_approach = 0;
  for (int row = plot::kTitleHeightPx; row < plot::kTitleHeightPx + plot::kBandLegendHeightPx; ++row)
    for (int x = 0; x < image.cols; ++x) {
      legend_search += near_colour(image.at<cv::Vec3b>(row, x), search, 3);
      legend_approach += near_colour(image.at<cv::Vec3b>(row, x), approach, 3);
    }
  EXPECT_GT(legend_search, 100);
  EXPECT_GT(legend_approach, 100);
}

TEST(PlotPixels, MarkerIsAThinDarkLineThroughEveryPanel) {
  TimeFigure figure = empty_panels(3);
  figure.markers = {{7.3, ""}};
  const cv::Mat image = render_figure(figure);
  const FigureLayout layout = plot::layout_figure(figure, 1400, 190);
  const int x = column(layout, 7.3);
  for (const plot::PanelLayout& panel : layout.panels) {
    const cv::Rect& f = panel.frame;
    int dark = 0;
    for (int row = first_row(f); row <= last_row(f); ++row) dark += is_dark(image.at<cv::Vec3b>(row, x));
    EXPECT_EQ(dark, last_row(f) - first_row(f) + 1);
    for (const int dx : {-3, -2, 2, 3})
      for (int row = first_row(f); row <= last_row(f); ++row)
        ASSERT_FALSE(is_dark(image.at<cv::Vec3b>(row, x + dx))) << "column " << x + dx;
  }
}

TEST(PlotPixels, MarkerLabelsSitAtTheTopOfTheFirstPanelOnly) {
  TimeFigure figure = empty_panels(2);
  figure.markers = {{3, "docking"}, {3.1, "latched"}};  // close: the second goes a row lower
  const cv::Mat image = render_figure(figure);
  const FigureLayout layout = plot::layout_figure(figure, 1400, 190);
  const auto dark_in = [&](const cv::Rect& area) {
    int dark = 0;
    for (int row = area.y; row < area.y + area.height; ++row)
      for (int x = area.x; x < area.x + area.width; ++x) dark += is_dark(image.at<cv::Vec3b>(row, x));
    return dark;
  };
  const int x = column(layout, 3.1) + 3;
  for (int p = 0; p < 2; ++p) {
    const cv::Rect& f = layout.panels[p].frame;
    const int upper = dark_in({x, f.y + 2, 60, 17}), lower = dark_in({x, f.y + 20, 60, 17});
    if (p == 0) {
      EXPECT_GT(upper, 20);
      EXPECT_GT(lower, 20);
    } else {
      EXPECT_EQ(upper + lower, 0);
    }
  }
}

TEST(PlotPixels, SeriesLegendShowsEachColourAtTheTopRight) {
  TimeFigure figure = empty_panels(1);
  for (const char* label : {"port", "starboard", "vertical"})
    figure.panels[0].series.push_back({label, std::vector<double>(figure.time_s.size(), kNaN)});
  const cv::Mat image = render_figure(figure);
  const cv::Rect f = plot::layout_figure(figure, 1400, 190).panels[0].frame;
  for (int s = 0; s < 3; ++s) {
    int count = 0;
    for (int row = f.y - plot::kPanelTitlePx; row < f.y; ++row)
      for (int x = f.x + f.width / 2; x < f.x + f.width; ++x)
        count += near_colour(image.at<cv::Vec3b>(row, x), plot::series_colour(s), 30);
    EXPECT_GT(count, 15) << "series " << s;
  }
}

TEST(PlotPixels, DegenerateFiguresStillRender) {
  const auto expect_renders = [](const TimeFigure& figure, const std::string& what) {
    cv::Mat image;
    EXPECT_NO_THROW(image = render_figure(figure)) << what;
    EXPECT_EQ(image.rows, plot::kTitleHeightPx + (figure.bands.empty() ? 0 : plot::kBandLegendHeightPx) +
                              int(figure.panels.size()) * 190 + plot::kBottomMarginPx)
        << what;
  };
  expect_renders(TimeFigure{}, "nothing at all");
  TimeFigure no_times = empty_panels(2, {});
  no_times.panels[0].series.push_back({"a", {}});
  no_times.markers = {{0.5, "m"}};
  no_times.bands = {{0.2, 0.4, "b"}};
  expect_renders(no_times, "no times");
  TimeFigure one_time = empty_panels(1, {3});
  one_time.panels[0].series.push_back({"a", {1}});
  expect_renders(one_time, "one time");
  TimeFigure same_times = empty_panels(1, {3, 3, 3});
  same_times.panels[0].series.push_back({"a", {1, 2, 3}});
  expect_renders(same_times, "time span zero");
  TimeFigure odd = empty_panels(3, times(0, 1, 0.1));
  odd.panels[0].series.push_back({"nan", std::vector<double>(odd.time_s.size(), kNaN)});
  odd.panels[1].series.push_back({"constant", std::vector<double>(odd.time_s.size(), -7)});
  odd.panels[2].series.push_back({"huge", std::vector<double>(odd.time_s.size(), 1e300)});
  odd.panels[2].series[0].y[3] = -1e300;
  odd.panels[2].y_lo = 0, odd.panels[2].y_hi = 1;  // far off the given range
  odd.markers = {{-5, "before"}, {kNaN, "nan"}, {0.5, ""}};
  odd.bands = {{0.9, 0.1, "reversed"}, {5, 6, "outside"}, {kNaN, 1, "nan"}};
  expect_renders(odd, "odd values");
}

// ---------------------------------------------------------------------------------------------------------------
// Errors and the file

TEST(PlotErrors, SeriesOfTheWrongLengthIsNamed) {
  TimeFigure figure = empty_panels(2);
  figure.panels[1].title = "yaw error (deg)";
  figure.panels[1].series.push_back({"right eye", {1, 2, 3}});
  try {
    render_figure(figure);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_CONTAINS(message, "yaw error (deg)");
    EXPECT_CONTAINS(message, "right eye");
    EXPECT_CONTAINS(message, "3 values");
  }
}

TEST(PlotFile, UnwritablePathThrowsInputErrorNamingIt) {
  test::ScratchDir dir("plot");
  const std::string path = dir / "no/such/folder/report.png";
  try {
    write_figure_png(empty_panels(1), path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_CONTAINS(std::string(e.what()), path);
  }
}

// A figure shaped like dock's report: 6 panels over 60 s, 5 markers, 4 bands. Written to
// $DUALEYE_PLOT_SAMPLE as well when that is set, to look at.
TimeFigure docking_like_figure() {
  TimeFigure figure;
  figure.title = "dualeye dock: run 3, sea-water tank";
  figure.time_s = times(0, 60, 0.1);
  const std::size_t n = figure.time_s.size();
  const auto series = [&](const std::string& label, auto f) {
    PlotSeries s{label, {}};
    for (std::size_t i = 0; i < n; ++i) s.y.push_back(f(figure.time_s[i]));
    return s;
  };
  const auto decay = [](double t, double from, double amplitude, double tau) {
    return t < from ? amplitude : amplitude * std::exp(-(t - from) / tau);
  };
  PlotPanel fitness{"fitness",
                    {series("fitness",
                            [](double t) {
                              return t < 6 ? kNaN : 0.85 + 0.05 * std::sin(t) - (t > 30.5 && t < 31.5 ? 0.4 : 0);
                            })},
                    {0.6},
                    0,
                    1.05};
  PlotPanel x{"x error (mm)",
              {series("x", [&](double t) { return t < 6 ? kNaN : decay(t, 12, 600, 8) + 3 * std::sin(3 * t); })},
              {},
              0,
              0};
  PlotPanel y{"y error (mm)",
              {series("y", [&](double t) { return t < 6 ? kNaN : decay(t, 12, -80, 5) + 8 * std::sin(1.3 * t); })},
              {-20, 20},
              0,
              0};
  PlotPanel z{"z error (mm)",
              {series("z", [&](double t) { return t < 6 ? kNaN : decay(t, 10, 45, 6) + 5 * std::cos(t); })},
              {-20, 20},
              0,
              0};
  PlotPanel yaw{"yaw error (deg)",
                {series("yaw", [&](double t) { return t < 6 ? kNaN : decay(t, 10, 12, 7) + std::sin(0.7 * t); })},
                {-3, 3},
                0,
                0};
  PlotPanel thrust{"thrust (N)",
                   {series("surge", [](double t) { return t < 40 ? 8 * std::tanh(t / 10) : 2; }),
                    series("sway", [](double t) { return 3 * std::sin(0.5 * t) * std::exp(-t / 30); }),
                    series("heave", [](double t) { return -2 + std::cos(0.8 * t); }),
                    series("yaw", [](double t) { return 1.5 * std::sin(0.3 * t + 1); })},
                   {},
                   0,
                   0};
  figure.panels = {fitness, x, y, z, yaw, thrust};
  figure.markers = {{6, "found"}, {12, "approach"}, {30.5, "lost"}, {31.5, "found"}, {45, "docked"}};
  figure.bands = {{0, 6, "search"}, {6, 30.5, "approach"}, {30.5, 31.5, "search"}, {31.5, 45, "final"}};
  return figure;
}

TEST(PlotFile, WritesAReadablePngOfTheRenderedSize) {
  test::ScratchDir dir("plot");
  const TimeFigure figure = docking_like_figure();
  const std::string path = dir / "report.png";
  write_figure_png(figure, path);
  const cv::Mat back = cv::imread(path, cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(back.empty());
  const cv::Mat rendered = render_figure(figure);
  EXPECT_EQ(back.size(), rendered.size());
  EXPECT_EQ(back.type(), CV_8UC3);
  EXPECT_EQ(cv::norm(back, rendered, cv::NORM_INF), 0);  // lossless
  EXPECT_EQ(rendered.rows, plot::kTitleHeightPx + plot::kBandLegendHeightPx + 6 * 190 + plot::kBottomMarginPx);
  if (const char* sample = std::getenv("DUALEYE_PLOT_SAMPLE")) write_figure_png(figure, sample);
}

}  // namespace
}  // namespace dualeye
