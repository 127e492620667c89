// The refinement's edge unmixing (engine/refine/edge_coverage.hpp) on constructed images whose coverage is known
// exactly: a disk drawn with its analytic per-pixel coverage (16 x 16 samples) over grey water. The unmixed
// coverage must match it, a limb darkened on one side (even below the water's brightness, or to the veil of the
// water in front of it) must not move the best disk centre the way it moves the hue class's, a grey rod touching
// the sphere must count as background, a highlight inside the disk must not count against it, and an
// sRGB-encoded image is unmixed after decoding it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include <opencv2/core.hpp>

#include "dualeye/marker.hpp"
#include "engine/refine/edge_coverage.hpp"
#include "engine/refine/smooth_fitness.hpp"
#include "engine/segmentation/segmented_image.hpp"
#include "host/io/image_view.hpp"

namespace dualeye {
namespace {

constexpr double kCx = 60.4, kCy = 57.7, kR = 20.3;
const cv::Vec3d kWater{92, 94, 82};  // BGR, the simulator's pool veil

// Share of pixel (col, row) inside the circle, from 16 x 16 samples.
double coverage(int col, int row) {
  int in = 0;
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 16; ++i) {
      const double x = col - 0.5 + (i + 0.5) / 16, y = row - 0.5 + (j + 0.5) / 16;
      in += (x - kCx) * (x - kCx) + (y - kCy) * (y - kCy) < kR * kR;
    }
  return in / 256.0;
}

const cv::Vec3d kRed{25, 20, 215}, kGreen{20, 180, 30};

// sRGB's encoding of a linear value, both on 0..255.
double srgb_encoded(double linear) {
  const double u = std::clamp(linear / 255.0, 0.0, 1.0);
  return 255.0 * (u <= 0.0031308 ? 12.92 * u : 1.055 * std::pow(u, 1 / 2.4) - 0.055);
}

// A sphere of colour `paint` whose brightness at column x is shade(x), over the water; `rod`: a bar of colour
// `rod_bgr` from the sphere's right edge outwards, `rod_half_px` either side of the centre's row, drawn over the
// water only. The colours blend in linear light; `srgb`: the image
// holds them sRGB-encoded, as a camera writes them. `veil`: the water in front of the sphere adds that share of the
// water's colour to it, so an unlit limb is veil x the water, not black. `highlight`: added to the sphere's colour
// at each column and row.
cv::Mat sphere_image(const std::function<double(double)>& shade, const cv::Vec3d& paint = kRed, bool rod = false,
                     bool srgb = false, double veil = 0,
                     const std::function<double(int, int)>& highlight = [](int, int) { return 0.0; },
                     const cv::Vec3d& rod_bgr = {150, 150, 150}, double rod_half_px = 2.5) {
  cv::Mat image(120, 130, CV_8UC3);
  for (int row = 0; row < image.rows; ++row)
    for (int col = 0; col < image.cols; ++col) {
      const double a = coverage(col, row);
      const cv::Vec3d sphere = paint * shade(col) + veil * kWater + cv::Vec3d::all(highlight(col, row));
      cv::Vec3d background = kWater;
      if (rod && col > kCx && std::abs(row - kCy) < rod_half_px) background = rod_bgr;
      cv::Vec3d c = a * sphere + (1 - a) * background;
      if (srgb)
        for (int k = 0; k < 3; ++k) c[k] = srgb_encoded(c[k]);
      image.at<cv::Vec3b>(row, col) = cv::Vec3b(cv::saturate_cast<uchar>(c[0]), cv::saturate_cast<uchar>(c[1]),
                                                cv::saturate_cast<uchar>(c[2]));
    }
  return image;
}

HueClass red() { return builtin_hue_classes()[0]; }
HueClass green() { return builtin_hue_classes()[1]; }

TEST(EdgeCoverage, MatchesTheAnalyticCoverageOfAUniformDisk) {
  const cv::Mat image = sphere_image([](double) { return 1.0; });
  const SegmentedImage segmented = segment(view_of(image), {red()});
  const EdgeCoverage unmixed(view_of(image), segmented, 0, {kCx, kCy, kR}, 1.95);
  ASSERT_FALSE(unmixed.empty());
  double worst = 0, total = 0;
  for (int row = 20; row < 100; ++row)
    for (int col = 20; col < 110; ++col) {
      const double alpha = unmixed.left_of(row, col + 0.5) - unmixed.left_of(row, col - 0.5);
      worst = std::max(worst, std::abs(alpha - coverage(col, row)));
      total += alpha;
    }
  std::printf("[ uniform ] worst pixel coverage error %.3f, area %.1f of %.1f px\n", worst, total, M_PI * kR * kR);
  EXPECT_LT(worst, 0.05);  // 8-bit quantisation of a 150-level contrast, and the ring's few grey levels
  EXPECT_NEAR(total, M_PI * kR * kR, 0.01 * M_PI * kR * kR);
}

// The best centre along x of the smooth score, scanned in 0.02 px steps about the truth.
template <class Score>
double best_cx(const Score& score) {
  double best = -1e9, at = 0;
  for (double dx = -1.5; dx <= 1.5; dx += 0.02) {
    const double s = score(Circle{kCx + dx, kCy, kR});
    if (s > best) best = s, at = kCx + dx;
  }
  return at;
}

TEST(EdgeCoverage, ALimbDarkenedOnOneSideDoesNotMoveTheCentre) {
  // Lit from the left: full brightness at the left edge, a fifth of it at the right (the class's val_min, 0.15,
  // cuts there).
  const cv::Mat image =
      sphere_image([](double x) { return 1.0 - 0.8 * std::clamp((x - (kCx - kR)) / (2 * kR), 0.0, 1.0); });
  const SegmentedImage segmented = segment(view_of(image), {red()});
  const EdgeCoverage unmixed(view_of(image), segmented, 0, {kCx, kCy, kR}, 1.95);
  ASSERT_FALSE(unmixed.empty());
  const double by_class = best_cx([&](const Circle& c) { return smooth_sphere_score(segmented, 0, c, 1.5); });
  const double by_unmixing = best_cx([&](const Circle& c) { return smooth_sphere_score(unmixed, segmented, c, 1.5); });
  std::printf("[ dark limb ] best centre x: class %+.2f px, unmixed %+.2f px from the truth\n", by_class - kCx,
              by_unmixing - kCx);
  EXPECT_LT(std::abs(by_unmixing - kCx), 0.1);
  EXPECT_GT(std::abs(by_class - kCx), 2 * std::abs(by_unmixing - kCx));  // what the unmixing is for
}

// The same lamp, the image sRGB-encoded: encoding lifts a dark blend's value towards the water's, so as read a
// half-covered pixel on the dark side looks less covered than one on the lit side, and the edge moves towards the
// lamp. Decoded first (refine.pixel_encoding: srgb), the centre stays.
TEST(EdgeCoverage, AnSrgbImageIsUnmixedInLinearLight) {
  const cv::Mat image = sphere_image(
      [](double x) { return 1.0 - 0.8 * std::clamp((x - (kCx - kR)) / (2 * kR), 0.0, 1.0); }, kRed, false, true);
  const SegmentedImage segmented = segment(view_of(image), {red()});
  const EdgeCoverage decoded(view_of(image), segmented, 0, {kCx, kCy, kR}, 1.95, true);
  const EdgeCoverage as_read(view_of(image), segmented, 0, {kCx, kCy, kR}, 1.95, false);
  ASSERT_FALSE(decoded.empty());
  ASSERT_FALSE(as_read.empty());
  const double by_decoded = best_cx([&](const Circle& c) { return smooth_sphere_score(decoded, segmented, c, 1.5); });
  const double by_as_read = best_cx([&](const Circle& c) { return smooth_sphere_score(as_read, segmented, c, 1.5); });
  std::printf("[ srgb ] best centre x: decoded %+.2f px, as read %+.2f px from the truth\n", by_decoded - kCx,
              by_as_read - kCx);
  // Pixel by pixel across the dark edge: decoded, the coverage drawn; as read, less.
  const int row = static_cast<int>(std::round(kCy));
  const auto worst_error = [&](const EdgeCoverage& unmixed) {
    double worst = 0;
    for (int col = static_cast<int>(kCx + kR) - 2; col <= static_cast<int>(kCx + kR) + 1; ++col)
      worst = std::max(worst, std::abs(unmixed.left_of(row, col + 0.5) - unmixed.left_of(row, col - 0.5) -
                                       coverage(col, row)));
    return worst;
  };
  std::printf("[ srgb ] dark edge's worst coverage error: decoded %.3f, as read %.3f\n", worst_error(decoded),
              worst_error(as_read));
  EXPECT_LT(worst_error(decoded), 0.02);
  EXPECT_GT(worst_error(as_read), 0.05);
  EXPECT_LT(std::abs(by_decoded - kCx), 0.1);
}

// A green limb that goes nearly black, darker than the water: its difference from the water no longer points
// green in chroma (towards red, the water's complement), so the chroma test alone would call it water and the
// edge on that side would move in. Darker than the water, it counts, with its coverage.
TEST(EdgeCoverage, AGreenLimbDarkerThanTheWaterStillCounts) {
  const auto shade = [](double x) { return 1.0 - 0.95 * std::clamp((x - (kCx - kR)) / (2 * kR), 0.0, 1.0); };
  const cv::Mat image = sphere_image(shade, kGreen);
  const SegmentedImage segmented = segment(view_of(image), {green()});
  const EdgeCoverage unmixed(view_of(image), segmented, 0, {kCx, kCy, kR}, 1.95);
  ASSERT_FALSE(unmixed.empty());
  const int row = static_cast<int>(std::round(kCy));
  for (int col = static_cast<int>(kCx + kR) - 3; col <= static_cast<int>(kCx + kR) + 1; ++col)
    EXPECT_NEAR(unmixed.left_of(row, col + 0.5) - unmixed.left_of(row, col - 0.5), coverage(col, row), 0.1) << col;
  const double by_unmixing = best_cx([&](const Circle& c) { return smooth_sphere_score(unmixed, segmented, c, 1.5); });
  std::printf("[ black limb ] best centre x: unmixed %+.2f px from the truth\n", by_unmixing - kCx);
  EXPECT_LT(std::abs(by_unmixing - kCx), 0.1);
}

// A grey rod differs from the water towards less blue-green, which is the red sphere's way too: the chroma test
// tells it from a green (or blue) sphere, not from a red one (docs/tracking.md says so).
TEST(EdgeCoverage, AGreyRodTouchingAGreenSphereIsBackground) {
  const cv::Mat image = sphere_image([](double) { return 1.0; }, kGreen, true);
  const SegmentedImage segmented = segment(view_of(image), {green()});
  const EdgeCoverage unmixed(view_of(image), segmented, 0, {kCx, kCy, kR}, 1.95);
  ASSERT_FALSE(unmixed.empty());
  const int row = static_cast<int>(std::round(kCy));
  for (int col = static_cast<int>(kCx + kR) + 2; col < 100; ++col)
    EXPECT_LT(unmixed.left_of(row, col + 0.5) - unmixed.left_of(row, col - 0.5), 0.05) << col;
  const double by_unmixing = best_cx([&](const Circle& c) { return smooth_sphere_score(unmixed, segmented, c, 1.5); });
  EXPECT_LT(std::abs(by_unmixing - kCx), 0.1);
}

// A dark rod (or a mount's edge) leaving the sphere: darker than the water, it would count as the sphere's unlit
// limb if the water beside it were taken for its background. The water is taken per 3 px of arc, so the rod's own
// colour is what its bins give the edge pixels beside it; the 24 sectors of the sphere's colour (15 degrees,
// 10 px of arc where the band is) would give them the water's, and count the rod's edge pixels about 0.45 over
// their coverage. Near its axis only: the rod is parallel-sided and the bins radial, so its outer rows at the
// edge take in some of the water's colour either side.
TEST(EdgeCoverage, ADarkRodLeavingTheSphereIsBackground) {
  const cv::Mat image = sphere_image([](double) { return 1.0; }, kGreen, true, false, 0,
                                     [](int, int) { return 0.0; }, {40, 40, 40}, 3.5);
  const SegmentedImage segmented = segment(view_of(image), {green()});
  const EdgeCoverage unmixed(view_of(image), segmented, 0, {kCx, kCy, kR}, 1.95);
  ASSERT_FALSE(unmixed.empty());
  double worst = 0;  // over the coverage drawn, at the edge within 1.5 px of the rod's axis
  for (int row = static_cast<int>(std::ceil(kCy - 1.5)); row < kCy + 1.5; ++row)
    for (int col = static_cast<int>(kCx + kR) - 3; col < 100; ++col)
      worst = std::max(worst, unmixed.left_of(row, col + 0.5) - unmixed.left_of(row, col - 0.5) - coverage(col, row));
  const double by_unmixing = best_cx([&](const Circle& c) { return smooth_sphere_score(unmixed, segmented, c, 1.5); });
  std::printf("[ dark rod ] worst excess coverage near the rod's axis %.2f, best centre x %+.2f px from the truth\n",
              worst, by_unmixing - kCx);
  EXPECT_LT(worst, 0.25);
  EXPECT_LT(std::abs(by_unmixing - kCx), 0.05);
}

// A white highlight on the lit side that leaves its pixels in the red class: unmixed, white reads as part water (it
// lies along the grey water's colour), and the disk would lose area on that side. Class pixels inside the band the
// sphere's colour comes from count whole.
TEST(EdgeCoverage, AHighlightInsideTheDiskDoesNotCountAgainstIt) {
  const auto highlight = [](int col, int row) {
    const double d2 = (col - (kCx - 6)) * (col - (kCx - 6)) + (row - kCy) * (row - kCy);
    return 60 * std::exp(-d2 / (2 * 4.0 * 4.0));
  };
  const cv::Mat image = sphere_image([](double) { return 1.0; }, kRed, false, false, 0, highlight);
  const SegmentedImage segmented = segment(view_of(image), {red()});
  ASSERT_GT(segmented.row_count(0, static_cast<int>(kCy), static_cast<int>(kCx) - 6, static_cast<int>(kCx) - 6), 0);
  const EdgeCoverage unmixed(view_of(image), segmented, 0, {kCx, kCy, kR}, 1.95);
  ASSERT_FALSE(unmixed.empty());
  double total = 0;
  for (int row = 20; row < 100; ++row) total += unmixed.left_of(row, 110) - unmixed.left_of(row, 19.5);
  const double by_unmixing = best_cx([&](const Circle& c) { return smooth_sphere_score(unmixed, segmented, c, 1.5); });
  std::printf("[ highlight ] area %.1f of %.1f px, best centre x %+.2f px from the truth\n", total, M_PI * kR * kR,
              by_unmixing - kCx);
  EXPECT_NEAR(total, M_PI * kR * kR, 0.01 * M_PI * kR * kR);
  EXPECT_LT(std::abs(by_unmixing - kCx), 0.05);
}

// Lit from the left, the right limb gets almost none of the lamp's light and shows the veil: 0.3 of the water's
// colour, as the water between sphere and camera scatters it. The band's colours lie on the line from that veil
// through the lit sphere; the unmixing finds its share and counts the veiled limb as covered, where taking it for
// black would count it 0.7 and move the centre towards the lamp.
TEST(EdgeCoverage, AVeiledLimbCountsAsCovered) {
  constexpr double kVeil = 0.3;
  const auto shade = [](double x) { return 1.0 - 0.95 * std::clamp((x - (kCx - kR)) / (2 * kR), 0.0, 1.0); };
  const cv::Mat image = sphere_image(shade, kRed, false, false, kVeil);
  const SegmentedImage segmented = segment(view_of(image), {red()});
  const EdgeColours colours(view_of(image), segmented, 0, {kCx, kCy, kR}, 1.95);
  ASSERT_TRUE(colours.usable());
  std::printf("[ veil ] estimated share %.3f (drawn %.2f)\n", colours.veil_estimate(), kVeil);
  EXPECT_NEAR(colours.veil_estimate(), kVeil, 0.03);
  const EdgeCoverage veiled(view_of(image), segmented, 0, colours, colours.veil_estimate());
  const EdgeCoverage black(view_of(image), segmented, 0, colours, 0);
  const double by_veil = best_cx([&](const Circle& c) { return smooth_sphere_score(veiled, segmented, c, 1.5); });
  const double by_black = best_cx([&](const Circle& c) { return smooth_sphere_score(black, segmented, c, 1.5); });
  std::printf("[ veil ] best centre x: veiled %+.2f px, unlit taken as black %+.2f px from the truth\n",
              by_veil - kCx, by_black - kCx);
  const int row = static_cast<int>(std::round(kCy));
  for (int col = static_cast<int>(kCx + kR) - 3; col <= static_cast<int>(kCx + kR) + 1; ++col)
    EXPECT_NEAR(veiled.left_of(row, col + 0.5) - veiled.left_of(row, col - 0.5), coverage(col, row), 0.05) << col;
  EXPECT_LT(std::abs(by_veil - kCx), 0.05);
  EXPECT_GT(std::abs(by_black - kCx), 2 * std::abs(by_veil - kCx));
}

}  // namespace
}  // namespace dualeye
