#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "dualeye/marker.hpp"
#include "engine/segmentation/classify_row.hpp"
#include "engine/segmentation/hsv.hpp"
#include "engine/segmentation/segmented_image.hpp"
#include "host/io/image_view.hpp"

namespace dualeye {
namespace {


// Distance on a circle of the given period.
double circular_distance(double a, double b, double period) {
  const double d = std::fmod(std::abs(a - b), period);
  return std::min(d, period - d);
}

// Compares bgr_to_hsv with OpenCV on every pixel: the float conversion (hue already in degrees, no
// quantisation) tightly, and the 8-bit one (hue 0..255 for 0..360) within its quantisation.
void expect_matches_opencv(const cv::Mat& bgr) {
  cv::Mat hsv8, bgr32, hsv32;
  cv::cvtColor(bgr, hsv8, cv::COLOR_BGR2HSV_FULL);
  bgr.convertTo(bgr32, CV_32FC3);  // unscaled: OpenCV's float path takes v as is, s and h are scale-free
  cv::cvtColor(bgr32, hsv32, cv::COLOR_BGR2HSV_FULL);
  int failures = 0;
  for (int row = 0; row < bgr.rows && failures < 10; ++row) {
    for (int col = 0; col < bgr.cols && failures < 10; ++col) {
      const cv::Vec3b px = bgr.at<cv::Vec3b>(row, col);
      const Hsv got = bgr_to_hsv(px[0], px[1], px[2]);
      const cv::Vec3b q8 = hsv8.at<cv::Vec3b>(row, col);
      const cv::Vec3f qf = hsv32.at<cv::Vec3f>(row, col);
      const bool in_range = got.h_deg >= 0 && got.h_deg < 360;
      const bool as_float = circular_distance(got.h_deg, qf[0], 360) < 1e-3 && std::abs(got.s - qf[1]) < 1e-5 &&
                            std::abs(got.v - qf[2] / 255) < 1e-6;
      const bool as_8bit = circular_distance(got.h_deg * 256.0 / 360.0, q8[0], 256) <= 1.0 &&
                           std::abs(got.s * 255 - q8[1]) <= 1.0 && std::abs(got.v * 255 - q8[2]) < 1e-3;
      const bool ok = in_range && as_float && as_8bit;
      if (!ok) {
        ++failures;
        ADD_FAILURE() << "bgr (" << int(px[0]) << "," << int(px[1]) << "," << int(px[2]) << "): got h=" << got.h_deg
                      << " s=" << got.s << " v=" << got.v << "; OpenCV float h=" << qf[0] << " s=" << qf[1]
                      << " v=" << qf[2] << ", 8-bit h=" << int(q8[0]) << " s=" << int(q8[1]) << " v=" << int(q8[2]);
      }
    }
  }
}

TEST(Hsv, MatchesOpenCvOnRandomImage) {
  cv::Mat bgr(384, 512, CV_8UC3);
  cv::setRNGSeed(7);
  cv::randu(bgr, cv::Scalar::all(0), cv::Scalar::all(256));
  expect_matches_opencv(bgr);
}

TEST(Hsv, MatchesOpenCvOnEveryColour) {
  cv::Mat bgr(256, 256, CV_8UC3);
  for (int b = 0; b < 256; ++b) {
    for (int g = 0; g < 256; ++g) {
      for (int r = 0; r < 256; ++r) bgr.at<cv::Vec3b>(g, r) = cv::Vec3b(b, g, r);
    }
    expect_matches_opencv(bgr);
    if (HasFailure()) return;
  }
}

TEST(Hsv, MatchesOpenCvOnHandPickedColours) {
  // Primaries, secondaries (channel ties decide the hue branch), greys, black, white, hues just either side of
  // 0/360, and single-step differences (the largest hue scale).
  const std::vector<cv::Vec3b> colours = {
      {0, 0, 255},     {0, 255, 0},     {255, 0, 0},    {0, 255, 255},   {255, 255, 0},  {255, 0, 255},
      {0, 0, 0},       {1, 1, 1},       {128, 128, 128}, {255, 255, 255}, {1, 0, 255},    {0, 1, 255},
      {255, 254, 255}, {254, 255, 255}, {0, 0, 1},      {1, 0, 0},       {0, 1, 0},      {100, 101, 100},
      {101, 100, 100}, {100, 100, 101}, {40, 0, 230},   {0, 40, 230},    {20, 200, 30},  {210, 40, 20},
  };
  cv::Mat bgr(1, static_cast<int>(colours.size()), CV_8UC3);
  for (std::size_t i = 0; i < colours.size(); ++i) bgr.at<cv::Vec3b>(0, static_cast<int>(i)) = colours[i];
  expect_matches_opencv(bgr);
}

TEST(Hsv, PrimaryHuesInDegrees) {
  EXPECT_FLOAT_EQ(bgr_to_hsv(0, 0, 255).h_deg, 0);
  EXPECT_FLOAT_EQ(bgr_to_hsv(0, 255, 0).h_deg, 120);
  EXPECT_FLOAT_EQ(bgr_to_hsv(255, 0, 0).h_deg, 240);
  EXPECT_FLOAT_EQ(bgr_to_hsv(255, 0, 255).h_deg, 300);
  const Hsv grey = bgr_to_hsv(90, 90, 90);
  EXPECT_EQ(grey.h_deg, 0);
  EXPECT_EQ(grey.s, 0);
  EXPECT_FLOAT_EQ(grey.v, 90.0f / 255.0f);
}

HueClass hue_class(double lo, double hi, double sat_min = 0.35, double val_min = 0.15) {
  return {"test", lo, hi, sat_min, val_min};
}

TEST(InClass, WrappingRedRange) {
  const HueClass red = hue_class(340, 20);
  for (float h : {340.0f, 350.0f, 359.9f, 0.0f, 10.0f, 20.0f}) EXPECT_TRUE(in_class({h, 1, 1}, red)) << h;
  for (float h : {339.9f, 20.1f, 180.0f, 90.0f, 270.0f}) EXPECT_FALSE(in_class({h, 1, 1}, red)) << h;
}

TEST(InClass, PlainRange) {
  const HueClass green = hue_class(80, 160);
  for (float h : {80.0f, 120.0f, 160.0f}) EXPECT_TRUE(in_class({h, 1, 1}, green)) << h;
  for (float h : {79.9f, 160.1f, 0.0f, 350.0f}) EXPECT_FALSE(in_class({h, 1, 1}, green)) << h;
}

TEST(InClass, SaturationAndValueMinima) {
  const HueClass red = hue_class(340, 20, 0.35, 0.15);
  EXPECT_TRUE(in_class({0, 0.35f, 0.15f}, red));
  EXPECT_FALSE(in_class({0, 0.34f, 1.0f}, red));
  EXPECT_FALSE(in_class({0, 1.0f, 0.14f}, red));
  EXPECT_FALSE(in_class({0, 0.0f, 1.0f}, red));  // grey has hue 0 but no saturation
}

// Pixels whose exact hue or saturation is a class bound belong to the class (the bounds are inclusive).
TEST(InClass, PixelsExactlyOnTheBounds) {
  const HueClass red = hue_class(340, 20, 0.35, 0.15);
  EXPECT_TRUE(in_class(bgr_to_hsv(0, 85, 255), red));     // hue 60 * 85 / 255 = 20
  EXPECT_FALSE(in_class(bgr_to_hsv(0, 86, 255), red));    // hue 20.2
  EXPECT_TRUE(in_class(bgr_to_hsv(85, 0, 255), red));     // hue 340
  EXPECT_FALSE(in_class(bgr_to_hsv(86, 0, 255), red));    // hue 339.8
  EXPECT_TRUE(in_class(bgr_to_hsv(130, 130, 200), red));  // s = 70 / 200 = 0.35
  EXPECT_FALSE(in_class(bgr_to_hsv(131, 131, 200), red)); // s = 0.345
  EXPECT_TRUE(in_class(bgr_to_hsv(0, 0, 39), red));       // v = 0.153
  EXPECT_FALSE(in_class(bgr_to_hsv(0, 0, 38), red));      // v = 0.149
}

TEST(BuiltinHueClasses, ContractRanges) {
  const std::vector<HueClass> classes = builtin_hue_classes();
  ASSERT_EQ(classes.size(), 3u);
  const std::array<std::array<double, 2>, 3> ranges = {{{340, 20}, {80, 160}, {190, 260}}};
  const std::array<const char*, 3> names = {"red", "green", "blue"};
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(classes[k].name, names[k]);
    EXPECT_EQ(classes[k].hue_lo_deg, ranges[k][0]);
    EXPECT_EQ(classes[k].hue_hi_deg, ranges[k][1]);
    EXPECT_EQ(classes[k].sat_min, 0.35);
    EXPECT_EQ(classes[k].val_min, 0.15);
  }
}

// Colours whose classes are worked out by hand (hue = 60 * ... per max channel), so the masks are known without
// running the conversion under test. Classes: red, green, blue (built-in), then "warm" [300, 30] overlapping red.
struct PaletteColour {
  cv::Vec3b bgr;
  std::array<bool, 4> member;  // red, green, blue, warm
};
const std::vector<PaletteColour>& palette() {
  static const std::vector<PaletteColour> colours = {
      {{0, 0, 230}, {true, false, false, true}},     // hue 0
      {{40, 0, 230}, {true, false, false, true}},    // hue 349.6
      {{20, 200, 30}, {false, true, false, false}},  // hue 116.7
      {{210, 40, 20}, {false, false, true, false}},  // hue 233.7
      {{200, 0, 220}, {false, false, false, true}},  // hue 305.5: warm only
      {{128, 128, 128}, {false, false, false, false}},
      {{0, 0, 20}, {false, false, false, false}},      // red hue, v 0.08 below val_min
      {{150, 150, 200}, {false, false, false, false}},  // red hue, s 0.25 below sat_min
      {{0, 220, 220}, {false, false, false, false}},    // hue 60
  };
  return colours;
}

std::vector<HueClass> palette_classes() {
  std::vector<HueClass> classes = builtin_hue_classes();
  classes.push_back({"warm", 300, 30, 0.35, 0.15});
  return classes;
}

struct PaletteImage {
  cv::Mat bgr;
  cv::Mat1i index;  // palette entry per pixel
};

PaletteImage random_palette_image(int width, int height, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(palette().size()) - 1);
  PaletteImage img{cv::Mat(height, width, CV_8UC3), cv::Mat1i(height, width)};
  for (int row = 0; row < height; ++row) {
    for (int col = 0; col < width; ++col) {
      img.index(row, col) = pick(rng);
      img.bgr.at<cv::Vec3b>(row, col) = palette()[img.index(row, col)].bgr;
    }
  }
  return img;
}

TEST(Segment, LabelsAreTheFirstMatchingClass) {
  const PaletteImage img = random_palette_image(53, 41, 3);
  const SegmentedImage seg = segment(view_of(img.bgr), palette_classes());
  ASSERT_EQ(seg.width(), 53);
  ASSERT_EQ(seg.height(), 41);
  ASSERT_EQ(seg.num_classes(), 4);
  ASSERT_EQ(seg.labels().size(), 53u * 41u);
  for (int row = 0; row < 41; ++row) {
    for (int col = 0; col < 53; ++col) {
      const auto& member = palette()[img.index(row, col)].member;
      int expected = 0;
      for (int k = 3; k >= 0; --k) expected = member[k] ? k + 1 : expected;
      ASSERT_EQ(seg.labels()[row * 53 + col], expected) << "pixel " << col << "," << row;
    }
  }
}

TEST(Segment, RowCountMatchesBruteForceForRandomSpans) {
  const int width = 67, height = 29;
  // A view into a wider image, so the row stride differs from 3 * width.
  const PaletteImage wide = random_palette_image(width + 9, height, 11);
  const cv::Mat roi = wide.bgr(cv::Rect(4, 0, width, height));
  const SegmentedImage seg = segment(view_of(roi), palette_classes());

  std::mt19937 rng(5);
  std::uniform_int_distribution<int> col_dist(-20, width + 20), row_dist(-3, height + 2), class_dist(0, 3);
  for (int trial = 0; trial < 20000; ++trial) {
    const int k = class_dist(rng), row = row_dist(rng);
    const int lo = col_dist(rng), hi = col_dist(rng);
    int expected = 0;
    if (row >= 0 && row < height) {
      for (int col = std::max(lo, 0); col <= std::min(hi, width - 1); ++col) {
        expected += palette()[wide.index(row, col + 4)].member[k];
      }
    }
    ASSERT_EQ(seg.row_count(k, row, lo, hi), expected)
        << "class " << k << " row " << row << " cols " << lo << ".." << hi;
  }
}

TEST(Segment, PrefixRowsHaveWidthPlusOneEntries) {
  const PaletteImage img = random_palette_image(17, 5, 2);
  const SegmentedImage seg = segment(view_of(img.bgr), palette_classes());
  for (int k = 0; k < 4; ++k) {
    for (int row = 0; row < 5; ++row) {
      const std::int32_t* prefix = seg.prefix_row(k, row);
      int running = 0;
      EXPECT_EQ(prefix[0], 0);
      for (int col = 0; col < 17; ++col) {
        running += palette()[img.index(row, col)].member[k];
        EXPECT_EQ(prefix[col + 1], running);
      }
    }
  }
}

// The vectorised row classifier against the scalar bgr_to_hsv + in_class on every one of the 2^24 colours, with
// classes whose bounds sit exactly on values pixels take (hue 20, 120, s 0.35, v 40/255) and one that wraps.
TEST(ClassifyRow, EveryColourAsTheScalarFunctions) {
  std::vector<HueClass> classes = palette_classes();
  classes.push_back({"edges", 20, 120, 7.0 / 20.0, 40.0 / 255.0});
  classes.push_back({"all", 0, 360, 0, 0});
  std::vector<ClassBounds> bounds;
  for (const HueClass& c : classes) bounds.push_back(bounds_of(c));
  const int width = 4096, n = static_cast<int>(classes.size());
  std::vector<std::uint8_t> bgr(3 * width), hits(static_cast<std::size_t>(n) * width), labels(width);
  long mismatches = 0;
  for (int row = 0; row < 4096; ++row) {  // row = b * 16 + g / 16, col = (g % 16) * 256 + r
    for (int col = 0; col < width; ++col) {
      bgr[3 * col] = static_cast<std::uint8_t>(row >> 4);
      bgr[3 * col + 1] = static_cast<std::uint8_t>(((row & 15) << 4) | (col >> 8));
      bgr[3 * col + 2] = static_cast<std::uint8_t>(col & 255);
    }
    classify_row(bgr.data(), width, bounds, hits.data(), labels.data());
    for (int col = 0; col < width; ++col) {
      const Hsv hsv = bgr_to_hsv(bgr[3 * col], bgr[3 * col + 1], bgr[3 * col + 2]);
      int label = 0;
      for (int k = n - 1; k >= 0; --k) {
        const bool hit = in_class(hsv, classes[k]);
        mismatches += hits[static_cast<std::size_t>(k) * width + col] != hit;
        if (hit) label = k + 1;
      }
      mismatches += labels[col] != label;
    }
  }
  EXPECT_EQ(mismatches, 0);
}

TEST(Segment, EmptyImageAndNoClasses) {
  const SegmentedImage empty = segment(ImageViewBGR{}, builtin_hue_classes());
  EXPECT_EQ(empty.width(), 0);
  EXPECT_EQ(empty.row_count(0, 0, 0, 10), 0);
  const PaletteImage img = random_palette_image(8, 4, 1);
  const SegmentedImage none = segment(view_of(img.bgr), {});
  EXPECT_EQ(none.num_classes(), 0);
  for (std::uint8_t label : none.labels()) EXPECT_EQ(label, 0);
}

}  // namespace
}  // namespace dualeye
