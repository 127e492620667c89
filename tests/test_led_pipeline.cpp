// Paper 004's pipeline (host/led), step by step on constructed images whose answer is known by construction:
// each filter has a contour that fails it and no other, the noise filter a jump, the disposition check a
// surface reflection and a marker of another shape read from its file, and the whole pipeline a drawn marker.
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include "host/files/led_marker_file.hpp"
#include "host/led/disposition.hpp"
#include "host/led/led_pipeline.hpp"
#include "host/led/light_segmentation.hpp"
#include "host/led/noise_filter.hpp"
#include "host/led/undistortion.hpp"
#include "support/led_frames.hpp"
#include "support/test_support.hpp"

namespace dualeye::led {
namespace {

using test::draw_light;
using test::led_camera;

const LedParams kParams;

// Every blob of the frame that reaches the filters, measured.
std::vector<Blob> blobs_of(const cv::Mat& bgr, const LedParams& params = kParams) {
  cv::Mat hsv, mask;
  to_hsv(bgr, hsv);
  white_mask(hsv, params, mask);
  std::vector<Contour> contours;
  find_contours(mask, contours);
  std::vector<Blob> blobs;
  for (const Contour& c : contours) blobs.push_back(measure(c));
  return blobs;
}

cv::Mat dark() { return cv::Mat(600, 800, CV_8UC3, cv::Scalar(20, 25, 15)); }

TEST(LedUndistortion, MovesADistortedLightToItsPinholePosition) {
  CameraIntrinsics camera = led_camera();
  camera.distortion = {-0.25, 0.08, 0, 0, 0};  // barrel, as a wide underwater lens
  // A point 35 degrees off the axis: the distortion moves it tens of px toward the centre.
  const Transform T{Eigen::Quaterniond::Identity(), {700, 400, 1000}};
  led::LedMarker one = default_led_marker();
  const cv::Point2d raw = test::project_lights(one, camera, T)[3];
  CameraIntrinsics pinhole = camera;
  pinhole.distortion.clear();
  const cv::Point2d ideal = test::project_lights(one, pinhole, T)[3];
  ASSERT_GT(cv::norm(raw - ideal), 20) << "the test needs a distortion that matters";
  cv::Mat frame = dark();
  draw_light(frame, raw, 4, LedColour::red);
  cv::Mat undistorted;
  Undistortion(camera).apply(frame, undistorted);
  const std::vector<Blob> blobs = blobs_of(undistorted);
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_LT(cv::norm(blobs[0].centre_px - ideal), 0.5) << "the undistorted image keeps K: the pinhole position";
}

TEST(LedUndistortion, WithoutDistortionTheFrameIsUsedAsItIs) {
  const cv::Mat frame = dark();
  cv::Mat out;
  Undistortion(led_camera()).apply(frame, out);
  EXPECT_EQ(out.data, frame.data);
}

TEST(LedSegmentation, HsvAndTheWhiteMask) {
  cv::Mat frame = dark();
  frame(cv::Rect(0, 0, 10, 10)).setTo(cv::Scalar(255, 255, 255));  // white
  frame(cv::Rect(20, 0, 10, 10)).setTo(cv::Scalar(255, 0, 0));     // saturated blue
  frame(cv::Rect(40, 0, 10, 10)).setTo(cv::Scalar(150, 150, 150));  // grey, not bright
  frame(cv::Rect(60, 0, 10, 10)).setTo(cv::Scalar(230, 240, 255));  // warm white: S 25
  cv::Mat hsv, mask;
  to_hsv(frame, hsv);
  EXPECT_EQ(hsv.at<cv::Vec3b>(5, 25), cv::Vec3b(120, 255, 255)) << "blue is 240 degrees, OpenCV's 120";
  white_mask(hsv, kParams, mask);
  EXPECT_EQ(mask.at<uchar>(5, 5), 255);
  EXPECT_EQ(mask.at<uchar>(5, 25), 0);
  EXPECT_EQ(mask.at<uchar>(5, 45), 0);
  EXPECT_EQ(mask.at<uchar>(5, 65), 255);
  EXPECT_EQ(cv::countNonZero(mask), 200);
}

TEST(LedSegmentation, ContoursAreTheOuterOnesOnly) {
  cv::Mat frame = dark();
  cv::circle(frame, {100, 100}, 10, cv::Scalar(255, 255, 255), 2);  // a ring: one outer contour, not two
  cv::circle(frame, {300, 100}, 5, cv::Scalar(255, 255, 255), cv::FILLED);
  EXPECT_EQ(blobs_of(frame).size(), 2u);
}

TEST(LedSegmentation, MeasuresADiscWhereItWasDrawn) {
  cv::Mat frame = dark();
  draw_light(frame, {123.25, 211.75}, 6, LedColour::green);
  const std::vector<Blob> blobs = blobs_of(frame);
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_NEAR(blobs[0].centre_px.x, 123.25, 0.2);
  EXPECT_NEAR(blobs[0].centre_px.y, 211.75, 0.2);
  EXPECT_NEAR(blobs[0].radius_px, 6, 1);
}

TEST(LedFilters, AContourThatFailsOnlyTheAreaLimits) {
  cv::Mat frame = dark();
  draw_light(frame, {200, 200}, 40, LedColour::red, 1.2);  // a disc 80 px across: round, far too big
  const std::vector<Blob> big = blobs_of(frame);
  ASSERT_EQ(big.size(), 1u);
  EXPECT_FALSE(passes_area(big[0], kParams)) << "area " << big[0].area_px;
  EXPECT_TRUE(passes_shape(big[0], kParams)) << "the big disc fails on its area alone";
  // The lower limit counts pixels: with 3, two hot pixels fail and an L of three passes.
  LedParams three = kParams;
  three.min_area_px = 3;
  cv::Mat tiny = dark();
  tiny.at<cv::Vec3b>(300, 300) = cv::Vec3b(255, 255, 255);
  tiny.at<cv::Vec3b>(300, 301) = cv::Vec3b(255, 255, 255);
  ASSERT_EQ(blobs_of(tiny).size(), 1u);
  EXPECT_FALSE(passes_area(blobs_of(tiny)[0], three));
  EXPECT_TRUE(passes_shape(blobs_of(tiny)[0], three)) << "two pixels side by side are round enough";
  tiny.at<cv::Vec3b>(301, 300) = cv::Vec3b(255, 255, 255);
  EXPECT_TRUE(passes_area(blobs_of(tiny)[0], three));
}

TEST(LedSegmentation, AContoursAreaIsItsPixels) {
  // cv::contourArea, the area inside the path through the pixel centres, is 0 for one pixel or a line, 1 for a
  // 2x2 square: a far light's core of a few pixels would read as nothing.
  const auto area_of = [](const cv::Rect& r) {
    cv::Mat frame = dark();
    frame(r).setTo(cv::Scalar(255, 255, 255));
    const std::vector<Blob> blobs = blobs_of(frame);
    EXPECT_EQ(blobs.size(), 1u);
    return blobs.empty() ? -1.0 : blobs[0].area_px;
  };
  EXPECT_EQ(area_of({100, 100, 1, 1}), 1);
  EXPECT_EQ(area_of({100, 100, 2, 2}), 4);
  EXPECT_EQ(area_of({100, 100, 3, 1}), 3);
  EXPECT_EQ(area_of({100, 100, 7, 5}), 35);
  cv::Mat disc = dark();
  cv::circle(disc, {300, 300}, 9, cv::Scalar(255, 255, 255), cv::FILLED);
  cv::Mat hsv, mask;
  to_hsv(disc, hsv);
  white_mask(hsv, kParams, mask);
  EXPECT_EQ(blobs_of(disc)[0].area_px, cv::countNonZero(mask));
  // The enclosing radius reaches the pixels' outer edges: half a pixel past their centres.
  cv::Mat one = dark();
  one.at<cv::Vec3b>(50, 50) = cv::Vec3b(255, 255, 255);
  EXPECT_NEAR(blobs_of(one)[0].radius_px, 0.5, 1e-3);
}

TEST(LedFilters, TheColourIsTheNearestHueBeyondAClippedHalo) {
  // A far light at high exposure: a core 3 px across, its glow clipped in two channels (cyan, no colour's hue)
  // out to 5 px, its own green from there to 7 px; past that a neighbour's red, more of it, from 9 to 13 px.
  cv::Mat frame = dark();
  const cv::Point c(300, 300);
  cv::circle(frame, c, 13, cv::Scalar(0, 0, 255), cv::FILLED);
  cv::circle(frame, c, 8, dark().at<cv::Vec3b>(0, 0), cv::FILLED);
  cv::circle(frame, c, 7, cv::Scalar(0, 255, 0), cv::FILLED);
  cv::circle(frame, c, 5, cv::Scalar(255, 255, 0), cv::FILLED);
  cv::circle(frame, c, 1, cv::Scalar(255, 255, 255), cv::FILLED);
  cv::Mat hsv;
  to_hsv(frame, hsv);
  const std::vector<Blob> blobs = blobs_of(frame);
  ASSERT_EQ(blobs.size(), 1u);
  LedParams paper_circle = kParams;
  paper_circle.colour_reach_px = 0;
  EXPECT_FALSE(predominant_colour(colour_counts(hsv, blobs[0], paper_circle), paper_circle).has_value())
      << "3 x the core's radius holds only the clipped cyan";
  const auto counts = colour_counts(hsv, blobs[0], kParams);
  EXPECT_EQ(predominant_colour(counts, kParams), LedColour::green);
  EXPECT_EQ(counts[0], 0) << "the search stops where green first has its pixels, short of the red";
  LedParams wide = kParams;
  wide.colour_radius_factor = 10;  // the paper's circle alone, this wide, takes in the red and loses the light
  wide.colour_reach_px = 0;
  EXPECT_EQ(predominant_colour(colour_counts(hsv, blobs[0], wide), wide), LedColour::red);
}

TEST(LedFilters, AThreePixelLineIsALightAndAFourPixelLineAStreak) {
  // The least a light 1-2 px across clips to is 3 px in a line (0.42 of its enclosing circle); 4 px in a line
  // (0.32) is the shortest streak. Both pass the area limits.
  for (const int length : {3, 4}) {
    cv::Mat frame = dark();
    frame(cv::Rect(100, 100, length, 1)).setTo(cv::Scalar(255, 255, 255));
    const std::vector<Blob> blobs = blobs_of(frame);
    ASSERT_EQ(blobs.size(), 1u);
    EXPECT_TRUE(passes_area(blobs[0], kParams));
    EXPECT_EQ(passes_shape(blobs[0], kParams), length == 3) << length << " px: " << blobs[0].area_px;
  }
}

TEST(LedFilters, AContourThatFailsOnlyTheShapeFilter) {
  cv::Mat frame = dark();
  cv::rectangle(frame, cv::Rect(100, 100, 60, 4), cv::Scalar(255, 255, 255), cv::FILLED);  // a sun ray's streak
  const std::vector<Blob> blobs = blobs_of(frame);
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_TRUE(passes_area(blobs[0], kParams)) << "area " << blobs[0].area_px;
  EXPECT_FALSE(passes_shape(blobs[0], kParams));
  cv::Mat disc = dark();
  draw_light(disc, {100, 100}, 4, LedColour::blue);
  EXPECT_TRUE(passes_shape(blobs_of(disc)[0], kParams)) << "a light of the same area passes";
}

TEST(LedFilters, ALightThatFailsOnlyTheColourCheck) {
  cv::Mat frame = dark();
  draw_light(frame, {300, 300}, 5, LedColour::green);
  cv::circle(frame, {500, 300}, 5, cv::Scalar(255, 255, 255), cv::FILLED, cv::LINE_AA);  // white, no halo
  cv::Mat hsv;
  to_hsv(frame, hsv);
  std::vector<Blob> blobs = blobs_of(frame);
  ASSERT_EQ(blobs.size(), 2u);
  std::sort(blobs.begin(), blobs.end(), [](const Blob& a, const Blob& b) { return a.centre_px.x < b.centre_px.x; });
  NoiseFilter noise(kParams);
  std::vector<Blob> kept = blobs;
  noise.apply(kept);
  EXPECT_EQ(kept.size(), 2u) << "both pass the noise filter (no history)";
  for (const Blob& b : blobs) EXPECT_TRUE(passes_area(b, kParams) && passes_shape(b, kParams));
  const auto green = colour_counts(hsv, blobs[0], kParams);
  EXPECT_GT(green[1], 50);
  EXPECT_EQ(green[0] + green[2], 0);
  EXPECT_EQ(predominant_colour(green, kParams), LedColour::green);
  EXPECT_EQ(colour_counts(hsv, blobs[1], kParams), (std::array<int, 3>{0, 0, 0}));
  EXPECT_FALSE(predominant_colour(colour_counts(hsv, blobs[1], kParams), kParams).has_value());
}

TEST(LedFilters, ThePredominantColourWinsAndTheCircleBoundsTheSearch) {
  cv::Mat frame = dark();
  draw_light(frame, {300, 300}, 5, LedColour::red);
  cv::circle(frame, {300, 300 + 30}, 3, cv::Scalar(255, 0, 0), cv::FILLED);  // blue, outside 3 x the radius
  cv::Mat hsv;
  to_hsv(frame, hsv);
  const Blob blob = blobs_of(frame)[0];
  const auto counts = colour_counts(hsv, blob, kParams);
  EXPECT_EQ(counts[2], 0) << "the blue spot lies beyond the circle";
  EXPECT_EQ(predominant_colour(counts, kParams), LedColour::red);
}

Blob blob_at(double x, double y) { return Blob{{x, y}, 3, 28}; }

TEST(LedNoiseFilter, DropsAJumpAndTakesALightThatPersists) {
  LedParams params;
  params.history_frames = 3;
  NoiseFilter noise(params);
  std::vector<Blob> frame{blob_at(100, 100)};
  noise.apply(frame);
  EXPECT_EQ(frame.size(), 1u) << "no history: everything passes";
  frame = {blob_at(110, 100), blob_at(500, 400)};
  noise.apply(frame);
  ASSERT_EQ(frame.size(), 1u) << "the light that appeared 400 px away is dropped";
  EXPECT_EQ(frame[0].centre_px.x, 110);
  frame = {blob_at(120, 100), blob_at(505, 400)};
  noise.apply(frame);
  EXPECT_EQ(frame.size(), 2u) << "seen in the frame before: it persists and passes";
}

TEST(LedNoiseFilter, AfterHistoryFramesWithNothingEverythingPassesAgain) {
  LedParams params;
  params.history_frames = 2;
  NoiseFilter noise(params);
  std::vector<Blob> frame{blob_at(100, 100)};
  noise.apply(frame);
  std::vector<Blob> nothing;
  noise.apply(nothing);
  frame = {blob_at(600, 500)};
  noise.apply(frame);
  EXPECT_TRUE(frame.empty()) << "one empty frame: (100, 100) is still remembered";
  noise.apply(nothing);
  noise.apply(nothing);
  frame = {blob_at(600, 500)};
  noise.apply(frame);
  EXPECT_EQ(frame.size(), 1u) << "history_frames frames without a contour: the marker is acquired anew";
}

// Candidates at the marker's projection facing the camera at `T`.
std::vector<LedCandidate> candidates_of(const LedMarker& marker, const Transform& T) {
  std::vector<LedCandidate> out;
  const auto at = test::project_lights(marker, led_camera(), T);
  for (std::size_t i = 0; i < at.size(); ++i) out.push_back({Blob{at[i], 3, 28}, marker.leds[i].colour});
  return out;
}

const Transform kFacing{Eigen::Quaterniond::Identity(), {0, 150, 1500}};

TEST(LedDisposition, RelationsComeFromTheMarker) {
  const Relations r = disposition_relations(default_led_marker(), 20, 0);
  // B (blue, -100, 0) and D (red, 100, 0): D right of B, no vertical relation (same y).
  EXPECT_EQ(r[1][3].right, 1);
  EXPECT_EQ(r[1][3].below, 0);
  EXPECT_EQ(r[3][1].right, -1);
  // A (green, -200, -60) above B: B is below A.
  EXPECT_EQ(r[0][1].below, 1);
  // C (0, -90) is above A (-60) by 30 mm, more than the tolerance; E (200, -60) level with A.
  EXPECT_EQ(r[0][2].below, -1);
  EXPECT_EQ(r[0][4].below, 0);
  EXPECT_EQ(disposition_relations(default_led_marker(), 40, 0)[0][2].below, 0) << "30 mm is within 40";
  // A and C lie on a line 8.5 degrees from level (30 mm down over 200 across), A and B 31 degrees (60 over 100):
  // at a 20 degree minimum A-C keeps only its left/right relation, A-B both.
  const Relations steep = disposition_relations(default_led_marker(), 20, 20);
  EXPECT_EQ(steep[0][2].below, 0);
  EXPECT_EQ(steep[0][2].right, 1);
  EXPECT_EQ(steep[0][1].below, 1);
  EXPECT_EQ(steep[0][1].right, 1);
  EXPECT_EQ(disposition_relations(default_led_marker(), 20, 32)[0][1].below, 0) << "31 degrees is under 32";
}

TEST(LedDisposition, TheDefaultsKeepTheMarkerRolledTenDegreesAndStillRejectTheReflection) {
  // Rolled 10 degrees (clockwise in the image) C drops below A's level: A-C's 30 mm step flips, which the
  // default minimum angle leaves out, while the mirror image still breaks A-B's and D-E's steeper relations.
  const LedMarker marker = default_led_marker();
  const LedParams defaults;
  const Relations relations =
      disposition_relations(marker, defaults.relation_tolerance_mm, defaults.relation_min_angle_deg);
  const Transform rolled{Eigen::Quaterniond(Eigen::AngleAxisd(10 * std::numbers::pi / 180, Eigen::Vector3d::UnitZ())),
                         {0, 150, 1500}};
  const std::vector<LedCandidate> real = candidates_of(marker, rolled);
  ASSERT_GT(real[2].blob.centre_px.y, real[0].blob.centre_px.y) << "C is below A in the image";
  EXPECT_EQ(identify(marker, relations, real, 2000), (Assignment{0, 1, 2, 3, 4}));
  EXPECT_EQ(assigned_lights(identify(marker, disposition_relations(marker, 20, 0), real, 2000)), 4)
      << "with every relation kept, one of A, C, E is lost";
  std::vector<LedCandidate> mirrored;
  for (LedCandidate c : real) {
    c.blob.centre_px.y = 2 * (real[2].blob.centre_px.y - 100) - c.blob.centre_px.y;
    mirrored.push_back(c);
  }
  EXPECT_EQ(assigned_lights(identify(marker, relations, mirrored, 2000)), 0);
}

TEST(LedDisposition, IdentifiesTheMarkerWhateverTheCandidatesOrder) {
  const LedMarker marker = default_led_marker();
  std::vector<LedCandidate> candidates = candidates_of(marker, kFacing);
  std::reverse(candidates.begin(), candidates.end());
  const Assignment a = identify(marker, disposition_relations(marker, 20, 0), candidates, 2000);
  EXPECT_EQ(a, (Assignment{4, 3, 2, 1, 0}));
}

TEST(LedDisposition, ASurfaceReflectionIsRejected) {
  const LedMarker marker = default_led_marker();
  const Relations relations = disposition_relations(marker, 20, 0);
  std::vector<LedCandidate> real = candidates_of(marker, kFacing);
  // The water surface 100 px above the highest light, C: the mirror image lies above it, upside down.
  std::vector<LedCandidate> mirrored;
  for (LedCandidate c : real) {
    c.blob.centre_px.y = 2 * (real[2].blob.centre_px.y - 100) - c.blob.centre_px.y;
    mirrored.push_back(c);
  }
  EXPECT_EQ(assigned_lights(identify(marker, relations, mirrored, 2000)), 0) << "the reflection alone is no marker";
  std::vector<LedCandidate> both = mirrored;
  both.insert(both.end(), real.begin(), real.end());
  EXPECT_EQ(identify(marker, relations, both, 2000), (Assignment{5, 6, 7, 8, 9})) << "the real lights, not a mix";
}

TEST(LedDisposition, AFourLightSquareFromItsFile) {
  test::ScratchDir dir("led-square");
  test::write_text(dir / "square.yml",
                   "name: square\nleds:\n"
                   "  - {name: TL, color: red, diameter_mm: 10, position_mm: [-100, -100, 0]}\n"
                   "  - {name: TR, color: green, diameter_mm: 10, position_mm: [100, -100, 0]}\n"
                   "  - {name: BL, color: green, diameter_mm: 10, position_mm: [-100, 100, 0]}\n"
                   "  - {name: BR, color: blue, diameter_mm: 10, position_mm: [100, 100, 0]}\n"
                   "pairs: [[TL, TR], [TL, BL], [TR, BR], [BL, BR]]\n");
  const LedMarker square = load_led_marker(dir / "square.yml");
  const Relations relations = disposition_relations(square, 20, 0);
  std::vector<LedCandidate> candidates = candidates_of(square, kFacing);
  std::swap(candidates[1], candidates[2]);  // the two greens in the other order
  EXPECT_EQ(identify(square, relations, candidates, 2000), (Assignment{0, 2, 1, 3}))
      << "the greens told apart by where they lie, not by their order";
  // Turned upside down the greens swap places and red and blue break their relations: not this marker.
  std::vector<LedCandidate> flipped = candidates;
  for (LedCandidate& c : flipped) c.blob.centre_px.y = 600 - c.blob.centre_px.y;
  const Assignment none = identify(square, relations, flipped, 2000);
  EXPECT_LT(assigned_lights(none), 4);
}

TEST(LedPipelineRun, FindsTheDrawnMarkerAmongADistractorAndAStreak) {
  const LedMarker marker = default_led_marker();
  const CameraIntrinsics camera = led_camera();
  cv::Mat frame = test::marker_frame(marker, camera, kFacing);
  draw_light(frame, {700, 80}, 4, LedColour::green);                                          // a stray green light
  cv::rectangle(frame, cv::Rect(50, 500, 80, 3), cv::Scalar(255, 255, 255), cv::FILLED);      // a streak
  LedPipeline pipeline(camera, marker, kParams);
  const LedEstimate e = pipeline.process(frame, 0);
  EXPECT_EQ(pipeline.candidates().size(), 6u) << "five lights and the stray one: the streak is filtered";
  ASSERT_TRUE(e.identified);
  EXPECT_EQ(e.lights, 5);
  const auto truth = test::project_lights(marker, camera, kFacing);
  for (std::size_t i = 0; i < truth.size(); ++i)
    EXPECT_LT(cv::norm(pipeline.candidates()[e.assignment[i]].blob.centre_px - truth[i]), 0.5) << i;
}

TEST(LedPipelineRun, NothingIdentifiedWithoutTheMarker) {
  LedPipeline pipeline(led_camera(), default_led_marker(), kParams);
  cv::Mat frame = dark();
  draw_light(frame, {200, 200}, 4, LedColour::green);
  draw_light(frame, {300, 220}, 4, LedColour::red);
  const LedEstimate e = pipeline.process(frame, 0);
  EXPECT_FALSE(e.identified);
  EXPECT_TRUE(std::isnan(e.range_mm));
}

}  // namespace
}  // namespace dualeye::led
