// The renderer's realism knobs (host/sim/realism.hpp) against independent truth: the engine's sphere projection
// and lens model for where things land, the shading model's closed form where the scene makes it one (no lamp, no
// attenuation: a surface is ambient x albedo, the water its veil), the Gaussian's 10-90 % width for the blur.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "engine/geometry/camera_model.hpp"
#include "engine/geometry/sphere_projection.hpp"
#include "host/sim/realism.hpp"
#include "host/sim/renderer.hpp"
#include "host/sim/scenarios.hpp"

namespace dualeye::sim {
namespace {

constexpr int kRed = 0, kGreen = 1, kBlue = 2;  // default_marker's spheres

Transform facing_at(double z_mm) {
  Transform T;
  T.translation_mm = {0, 20, z_mm};
  return T;
}

// No lamp, no attenuation, full ambient light, no noise: every surface is ambient x albedo, flat to the pixel,
// and the water behind is its veil (a gradient from the top row to the bottom).
Scene flat_scene() {
  Scene scene = default_scene();
  scene.lighting.lamp_intensity = 0;
  scene.lighting.ambient = 1;
  scene.water.attenuation_per_m.setZero();
  scene.water.noise_sigma = 0;
  return scene;
}

std::uint8_t grey_level(double radiance) { return cv::saturate_cast<std::uint8_t>(255 * radiance); }
cv::Vec3b levels(const Eigen::Vector3d& bgr) { return {grey_level(bgr.x()), grey_level(bgr.y()), grey_level(bgr.z())}; }

// The pixel whose centre is nearest (x, y).
cv::Vec3b pixel_at(const cv::Mat& image, double x, double y) {
  return image.at<cv::Vec3b>(static_cast<int>(std::lround(y)), static_cast<int>(std::lround(x)));
}

Circle circle_of(const Scene& scene, const Transform& T_cam_marker, int sphere) {
  const Sphere& s = scene.marker.spheres[sphere];
  const SphereSilhouette silhouette =
      project_sphere(CameraModel(scene.rig.left), T_cam_marker.apply(s.center_marker_mm), s.diameter_mm / 2);
  EXPECT_TRUE(silhouette.visible);
  return silhouette.circle;
}

// The pixels whose centres lie between `from` and `to` radii of the circle (from <= d < to).
std::vector<cv::Point> annulus(const Circle& c, double from, double to) {
  std::vector<cv::Point> out;
  for (int row = static_cast<int>(c.cy_px - to) - 1; row <= c.cy_px + to + 1; ++row)
    for (int col = static_cast<int>(c.cx_px - to) - 1; col <= c.cx_px + to + 1; ++col) {
      const double d = std::hypot(col - c.cx_px, row - c.cy_px);
      if (d >= from && d < to) out.emplace_back(col, row);
    }
  return out;
}

double mean_channel(const cv::Mat& image, const std::vector<cv::Point>& pixels, int channel) {
  double sum = 0;
  for (const cv::Point& p : pixels) sum += image.at<cv::Vec3b>(p)[channel];
  return sum / static_cast<double>(pixels.size());
}

// FNV-1a over the pixels of both images, rows in order.
std::uint64_t checksum(const StereoFrame& frame) {
  std::uint64_t h = 1469598103934665603ull;
  for (const cv::Mat* image : {&frame.left, &frame.right})
    for (int r = 0; r < image->rows; ++r) {
      const std::uint8_t* p = image->ptr<std::uint8_t>(r);
      for (int k = 0; k < image->cols * image->channels(); ++k) h = (h ^ p[k]) * 1099511628211ull;
    }
  return h;
}

// --- defaults ---------------------------------------------------------------------------------------------------

// Recorded from main's renderer before the knobs existed (commit 99dab18: `dualeye render --scenario pool
// --frames 1`, frame 0, left and right PNGs read back and hashed like checksum() here; Debian 12, GCC, OpenCV 4.6).
// A change of the shading's arithmetic order, however harmless it looks, shows here.
TEST(RealismDefaults, PoolFrameZeroIsBitIdenticalToTheRendererBeforeTheKnobs) {
  const RenderScenario& pool = find_render_scenario("pool");
  std::uint64_t left = 0, right = 0;
  render_sequence(pool, 1, 1, [&](const SequenceFrame& f) {
    left = checksum({f.images.left, cv::Mat()});
    right = checksum({f.images.right, cv::Mat()});
  });
  EXPECT_EQ(left, 0xf8307e262e4ebf54ull);
  EXPECT_EQ(right, 0x0be708367e512debull);
}

TEST(RealismDefaults, TheKnobsDefaultsSetExplicitlyChangeNoPixel) {
  Scene explicit_defaults = default_scene();
  explicit_defaults.highlight = {0.12, 60};
  explicit_defaults.optics = {0, 0};
  explicit_defaults.rods.clear();
  explicit_defaults.mount_panels.clear();
  explicit_defaults.supersampling = 3;
  explicit_defaults.water.noise_sigma = 2;
  const Transform T = facing_at(650);
  const StereoFrame a = StereoRenderer(default_scene()).render(T, 5);
  const StereoFrame b = StereoRenderer(explicit_defaults).render(T, 5, {}, {});
  EXPECT_EQ(cv::norm(a.left, b.left, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(a.right, b.right, cv::NORM_INF), 0);
}

// --- the knobs by name ------------------------------------------------------------------------------------------

TEST(RealismKnobs, TheIssuesKnobsInOrderAndAllAppliesEveryOne) {
  std::vector<std::string> names;
  for (const RealismKnob& k : realism_knobs()) names.push_back(k.name);
  EXPECT_EQ(names, (std::vector<std::string>{"dark-limbs", "highlights", "blur", "jpeg", "noise", "one-sample",
                                              "rods"}));
  Scene all = default_scene(), one_by_one = default_scene();
  apply_realism(all, "all");
  for (const std::string& name : names) apply_realism(one_by_one, name);
  EXPECT_EQ(all.lighting.lamp_cam_mm, Eigen::Vector3d(75, 0, 0));
  EXPECT_EQ(all.lighting.ambient, 0.03);
  EXPECT_EQ(all.highlight.strength, 0.6);
  EXPECT_EQ(all.highlight.exponent, 40);
  EXPECT_EQ(all.optics.blur_sigma_px, 1.0);
  EXPECT_EQ(all.optics.jpeg_quality, 85);
  EXPECT_EQ(all.water.noise_sigma, 4);
  EXPECT_EQ(all.supersampling, 1);
  EXPECT_EQ(all.rods.size(), all.marker.spheres.size());
  EXPECT_EQ(all.mount_panels.size(), 1u);
  EXPECT_EQ(one_by_one.rods.size(), all.rods.size());
  EXPECT_EQ(one_by_one.optics.jpeg_quality, all.optics.jpeg_quality);
}

TEST(RealismKnobs, ACommaSeparatedListAppliesThoseAloneAndAnUnknownNameIsRefusedByName) {
  Scene scene = default_scene();
  apply_realism(scene, "blur,jpeg");
  EXPECT_EQ(scene.optics.blur_sigma_px, 1.0);
  EXPECT_EQ(scene.optics.jpeg_quality, 85);
  EXPECT_EQ(scene.highlight.strength, 0.12);
  EXPECT_EQ(scene.supersampling, 3);
  const std::pair<std::string, std::string> refused[] = {
      {"nope", "'nope'"}, {"blur,nope", "'nope'"}, {"blur,", "''"}, {"", "''"}, {"all,blur", "'all'"}};
  for (const auto& [list, named] : refused) {
    Scene s = default_scene();
    try {
      apply_realism(s, list);
      ADD_FAILURE() << "'" << list << "' was taken";
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("knob " + named), std::string::npos) << what;
      EXPECT_NE(what.find("one-sample"), std::string::npos) << what;
    }
  }
  EXPECT_THROW(find_realism_knob("all"), std::invalid_argument);
  EXPECT_EQ(find_realism_knob("rods").name, "rods");
}

// --- highlights -------------------------------------------------------------------------------------------------

// The point of a sphere where the lamp's mirror image sits for the camera: its normal halves the angle between
// the ways to the lamp and to the camera (fixed-point iteration from the centre's bisector).
Eigen::Vector3d mirror_point(const Eigen::Vector3d& centre, double radius, const Eigen::Vector3d& lamp) {
  Eigen::Vector3d p = centre;
  for (int it = 0; it < 50; ++it) {
    const Eigen::Vector3d n = ((lamp - p).normalized() + (-p).normalized()).normalized();
    p = centre + radius * n;
  }
  return p;
}

struct PixelStats {
  int min_channel = 255;  // over the pixels and channels
  int max_chroma = 0;     // max - min channel, over the pixels
};

// The pixel the mirror point projects to and its four neighbours.
PixelStats highlight_core(const Scene& scene, const cv::Mat& left, const Transform& T, int sphere) {
  const Sphere& s = scene.marker.spheres[sphere];
  const Eigen::Vector3d p = mirror_point(T.apply(s.center_marker_mm), s.diameter_mm / 2, scene.lighting.lamp_cam_mm);
  Eigen::Vector2d px;
  EXPECT_TRUE(CameraModel(scene.rig.left).project(p, px));
  const cv::Point at(static_cast<int>(std::lround(px.x())), static_cast<int>(std::lround(px.y())));
  PixelStats stats;
  for (const cv::Point& d : {cv::Point(0, 0), cv::Point(1, 0), cv::Point(-1, 0), cv::Point(0, 1), cv::Point(0, -1)}) {
    const cv::Vec3b v = left.at<cv::Vec3b>(at + d);
    const int lo = std::min({v[0], v[1], v[2]}), hi = std::max({v[0], v[1], v[2]});
    stats.min_channel = std::min(stats.min_channel, lo);
    stats.max_chroma = std::max(stats.max_chroma, hi - lo);
  }
  return stats;
}

// At 500-650 mm. Farther the lamp's inverse square and the water's longer path leave the core under white (at
// 900 mm BGR 157, 180, 226 on the red sphere): realism.hpp says so.
TEST(RealismHighlights, TheCoreAtTheMirrorPointSaturatesInEveryChannelWithoutHue) {
  Scene glossy = default_scene();
  apply_realism(glossy, "highlights");
  const StereoRenderer plain(default_scene()), strong(glossy);
  for (const double z : {500.0, 650.0}) {
    const Transform T = facing_at(z);
    const PixelStats with = highlight_core(glossy, strong.render(T, 3).left, T, kRed);
    const PixelStats without = highlight_core(glossy, plain.render(T, 3).left, T, kRed);
    // 250: 255 less a little over two noise sigmas, so noise cannot pull a clipped pixel under it.
    EXPECT_GE(with.min_channel, 250) << z << " mm";
    EXPECT_LE(with.max_chroma, 5) << z << " mm";
    // The default highlight leaves the red paint red under it.
    EXPECT_LT(without.min_channel, 200) << z << " mm";
    EXPECT_GT(without.max_chroma, 60) << z << " mm";
  }
}

// The water takes red from the highlight on its way: on the green and blue spheres the core is bright and nearly
// grey (below the classes' saturation floor, so the segmentation drops it) though red stays under 255.
TEST(RealismHighlights, OnTheGreenAndBlueSpheresTheCoreFallsOutOfItsHueClass) {
  Scene glossy = default_scene();
  apply_realism(glossy, "highlights");
  const Transform T = facing_at(650);
  const cv::Mat left = StereoRenderer(glossy).render(T, 3).left;
  for (const int sphere : {kGreen, kBlue}) {
    const PixelStats core = highlight_core(glossy, left, T, sphere);
    const double sat_min = glossy.marker.classes[glossy.marker.spheres[sphere].class_index].sat_min;
    EXPECT_LT(core.max_chroma, sat_min * 255) << sphere;
    EXPECT_GE(core.min_channel, 150) << sphere;
  }
}

// --- dark limbs -------------------------------------------------------------------------------------------------

// The red sphere's red channel on a ring 1-2 px inside its silhouette, over its middle (inside 0.3 radii).
double limb_to_centre(const Scene& scene, const Transform& T) {
  const cv::Mat left = StereoRenderer(scene).render(T, 4).left;
  const Circle c = circle_of(scene, T, kRed);
  constexpr int kRedChannel = 2;
  return mean_channel(left, annulus(c, c.r_px - 2, c.r_px - 1), kRedChannel) /
         mean_channel(left, annulus(c, 0, 0.3 * c.r_px), kRedChannel);
}

// The ring's pixels (1-2 px inside a 21 px radius, 0.91-0.95 radii) see the sphere's normal 65-72 degrees from
// the view, so a lamp by the cameras lights them at cos = 0.37 of the centre; the water's veil, the same on both,
// lifts that a little (measured: 0.44). The default's ambient light (0.25) lifts the limb to 0.57 of the centre.
TEST(RealismDarkLimbs, TheRingJustInsideTheSilhouetteIsMuchDarkerThanTheCentre) {
  Scene dark = default_scene();
  apply_realism(dark, "dark-limbs");
  const Transform T = facing_at(650);
  EXPECT_LT(limb_to_centre(dark, T), 0.48);
  EXPECT_GT(limb_to_centre(default_scene(), T), 0.54);
}

// --- blur -------------------------------------------------------------------------------------------------------

// 10-90 % rise of the red channel from the water to the red sphere's flat disk, across its left edge on the rows
// round its centre, in pixels (linear interpolation between pixel centres), averaged over the rows.
double edge_rise_px(const Scene& scene, const Transform& T) {
  const cv::Mat left = StereoRenderer(scene).render(T, 1).left;
  const Circle c = circle_of(scene, T, kRed);
  constexpr int kRedChannel = 2, kRows = 3, kReach = 10;
  const int edge = static_cast<int>(std::lround(c.cx_px - c.r_px));
  double sum = 0;
  for (int row = static_cast<int>(std::lround(c.cy_px)) - kRows; row <= std::lround(c.cy_px) + kRows; ++row) {
    auto at = [&](int col) { return static_cast<double>(left.at<cv::Vec3b>(row, col)[kRedChannel]); };
    const double water = at(edge - kReach), disk = at(edge + kReach);
    auto crossing = [&](double fraction) {
      const double level = water + fraction * (disk - water);
      for (int col = edge - kReach; col < edge + kReach; ++col)
        if ((at(col) - level) * (at(col + 1) - level) <= 0 && at(col + 1) != at(col))
          return col + (level - at(col)) / (at(col + 1) - at(col));
      ADD_FAILURE() << "no crossing of " << fraction << " on row " << row;
      return 0.0;
    };
    sum += crossing(0.9) - crossing(0.1);
  }
  return sum / (2 * kRows + 1);
}

// A step blurred by a Gaussian rises from 10 % to 90 % over 2 x 1.2816 sigma; the supersampled edge's own rise
// (about a pixel's box) adds to it in quadrature.
TEST(RealismBlur, TheEdgeRiseAcrossASilhouetteGrowsByTheGaussiansTenToNinetyWidth) {
  const Transform T = facing_at(400);  // a 35 px radius: the edge is straight over the rows measured
  const double sharp = edge_rise_px(flat_scene(), T);
  EXPECT_GT(sharp, 0.5);
  EXPECT_LT(sharp, 1.3);
  for (const double sigma : {1.0, 2.0}) {
    Scene blurred = flat_scene();
    blurred.optics.blur_sigma_px = sigma;
    const double expected = std::hypot(sharp, 2 * 1.2816 * sigma);
    EXPECT_NEAR(edge_rise_px(blurred, T), expected, 0.25) << "sigma " << sigma;
  }
  Scene knob = flat_scene();
  apply_realism(knob, "blur");
  EXPECT_NEAR(edge_rise_px(knob, T), std::hypot(sharp, 2.5632), 0.25);
}

// --- JPEG -------------------------------------------------------------------------------------------------------

double mean_abs_difference(const cv::Mat& a, const cv::Mat& b) {
  return cv::norm(a, b, cv::NORM_L1) / static_cast<double>(a.total() * a.channels());
}

TEST(RealismJpeg, TheFrameIsCompressedWithASmallLossThatGrowsAsTheQualityFalls) {
  Scene jpeg = default_scene();
  apply_realism(jpeg, "jpeg");
  Scene poor = default_scene();
  poor.optics.jpeg_quality = 20;
  const Transform T = facing_at(650);
  const StereoFrame raw = StereoRenderer(default_scene()).render(T, 6);
  const StereoFrame q85 = StereoRenderer(jpeg).render(T, 6), q20 = StereoRenderer(poor).render(T, 6);
  for (const auto& [raw_image, q85_image, q20_image] :
       {std::tie(raw.left, q85.left, q20.left), std::tie(raw.right, q85.right, q20.right)}) {
    const double loss85 = mean_abs_difference(raw_image, q85_image), loss20 = mean_abs_difference(raw_image, q20_image);
    EXPECT_GT(loss85, 0.1);
    EXPECT_LT(loss85, 3.0);
    EXPECT_GT(loss20, loss85);
  }
}

// --- one sample per pixel ---------------------------------------------------------------------------------------

// The red sphere's edge pixels (centres within a pixel of its silhouette) as coverage, (value - water) / (disk -
// water) in the red channel, rounded to ninths: the flat scene makes every sample the disk's or the water's.
std::set<int> edge_coverages(const Scene& scene, const Transform& T) {
  const cv::Mat left = StereoRenderer(scene).render(T, 1).left;
  const Circle c = circle_of(scene, T, kRed);
  const double disk = grey_level(scene.lighting.ambient * scene.albedo_bgr[kRed].z());
  std::set<int> ninths;
  for (const cv::Point& p : annulus(c, c.r_px - 1, c.r_px + 1)) {
    const double water = left.at<cv::Vec3b>(p.y, 0)[2];  // the same on the whole row
    const double coverage = (left.at<cv::Vec3b>(p)[2] - water) / (disk - water);
    ninths.insert(static_cast<int>(std::lround(9 * coverage)));
  }
  return ninths;
}

TEST(RealismOneSample, EdgePixelsAreAllOrNothingInsteadOfFractionalCoverage) {
  Scene one = flat_scene();
  apply_realism(one, "one-sample");
  const Transform T = facing_at(650);
  EXPECT_EQ(edge_coverages(one, T), (std::set<int>{0, 9}));
  EXPECT_GE(edge_coverages(flat_scene(), T).size(), 8u);
}

// --- rods and the mount -----------------------------------------------------------------------------------------

TEST(RealismRods, PixelsAlongEachRodsCentreLineAreTheRodsShade) {
  Scene scene = flat_scene();
  apply_realism(scene, "rods");
  ASSERT_EQ(scene.rods.size(), 3u);
  const Transform T = facing_at(650);
  const cv::Mat left = StereoRenderer(scene).render(T, 1).left;
  const CameraModel camera(scene.rig.left);
  int checked = 0;
  for (const Rod& rod : scene.rods) {
    const cv::Vec3b shade = levels(rod.albedo_bgr);
    for (double f = 0.55; f <= 0.85; f += 0.05) {
      const Eigen::Vector3d X = T.apply(rod.from_marker_mm + f * (rod.to_marker_mm - rod.from_marker_mm));
      Eigen::Vector2d px;
      ASSERT_TRUE(camera.project(X, px));
      const cv::Point at(static_cast<int>(std::lround(px.x())), static_cast<int>(std::lround(px.y())));
      bool by_a_sphere = false;  // the green sphere, nearer the cameras, hides the start of its rod
      for (int s = 0; s < 3; ++s) {
        const Circle c = circle_of(scene, T, s);
        by_a_sphere = by_a_sphere || std::hypot(at.x - c.cx_px, at.y - c.cy_px) < c.r_px + 2;
      }
      if (by_a_sphere) continue;
      const cv::Vec3b v = left.at<cv::Vec3b>(at);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(v[k], shade[k], 1) << "rod point " << f << " at " << at;
      ++checked;
    }
  }
  EXPECT_GE(checked, 15);
  // Behind the hub, outside the rods, the mount plate: its own shade, not the water's.
  const Panel& mount = scene.mount_panels[0];
  Eigen::Vector2d px;
  ASSERT_TRUE(camera.project(T.apply(mount.T_frame_panel.translation_mm + Eigen::Vector3d(40, 20, 0)), px));
  EXPECT_NEAR(pixel_at(left, px.x(), px.y())[1], grey_level(mount.albedo_bgr.y()), 1);
}

TEST(RealismRods, ARodInFrontOfASphereHidesItsPixelsAndNoMore) {
  Scene scene = flat_scene();
  const Eigen::Vector3d rod_grey = Eigen::Vector3d::Constant(0.4);
  // Across the red sphere (centre x -60, front at z -20), 10 mm nearer the cameras than its front.
  scene.rods.push_back({{-90, 0, -30}, {-30, 0, -30}, 6, rod_grey});
  const Transform T = facing_at(650);
  const cv::Mat left = StereoRenderer(scene).render(T, 1).left;
  const Circle c = circle_of(scene, T, kRed);
  const cv::Vec3b on_rod = pixel_at(left, c.cx_px, c.cy_px);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(on_rod[k], grey_level(0.4), 1);
  // Half a radius above and below the rod (3 mm, about 3 px, half thick): the red paint.
  const Eigen::Vector3d red = scene.albedo_bgr[kRed];
  for (const double dy : {-0.5 * c.r_px, 0.5 * c.r_px}) {
    const cv::Vec3b v = pixel_at(left, c.cx_px, c.cy_px + dy);
    EXPECT_NEAR(v[2], grey_level(red.z()), 1);
    EXPECT_NEAR(v[1], grey_level(red.y()), 1);
  }
}

// --- occluding plate --------------------------------------------------------------------------------------------

// The plate's outline in the left image, its edges projected point by point through the lens.
cv::Mat plate_mask(const Scene& scene, const Panel& plate) {
  const CameraModel camera(scene.rig.left);
  constexpr int kPerSide = 40, kShift = 8;
  const double hw = plate.width_mm / 2, hh = plate.height_mm / 2;
  const Eigen::Vector2d corners[4] = {{-hw, -hh}, {hw, -hh}, {hw, hh}, {-hw, hh}};
  std::vector<cv::Point> outline;
  for (int side = 0; side < 4; ++side)
    for (int k = 0; k < kPerSide; ++k) {
      const Eigen::Vector2d q = corners[side] + (corners[(side + 1) % 4] - corners[side]) * k / kPerSide;
      Eigen::Vector2d px;
      EXPECT_TRUE(camera.project(plate.T_frame_panel.apply({q.x(), q.y(), 0}), px));
      outline.emplace_back(std::lround(px.x() * (1 << kShift)), std::lround(px.y() * (1 << kShift)));
    }
  cv::Mat mask(scene.rig.left.height_px, scene.rig.left.width_px, CV_8U, cv::Scalar(0));
  cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{outline}, cv::Scalar(255), cv::LINE_8, kShift);
  return mask;
}

TEST(RealismOccludingPlate, ThePlateCoversTheSpheresDiskAndRingAndTheRendererDrawsItThere) {
  const Scene scene = flat_scene();
  const StereoRenderer renderer(scene);
  const double ring_scale = 1.5;  // the fitness's default negative ring (include/dualeye/config.hpp)
  for (const Transform& T : {facing_at(500), facing_at(900), find_render_scenario("pool").T_cam_marker(2.5)}) {
    const std::vector<Panel> plate = occluding_plate(scene, T, kRed);
    ASSERT_EQ(plate.size(), 1u);
    EXPECT_EQ(plate[0].width_mm, 100);  // 2.5 x the 40 mm sphere
    const cv::Mat mask = plate_mask(scene, plate[0]);
    const Circle c = circle_of(scene, T, kRed);
    const cv::Mat left = renderer.render(T, 1, {}, plate).left;
    const std::uint8_t dark = grey_level(plate[0].albedo_bgr.x());
    for (const cv::Point& p : annulus(c, 0, ring_scale * c.r_px)) {
      ASSERT_TRUE(mask.at<std::uint8_t>(p)) << p << " at z " << T.translation_mm.z();
      const cv::Vec3b v = left.at<cv::Vec3b>(p);
      ASSERT_TRUE(v == cv::Vec3b(dark, dark, dark)) << p << v;
    }
  }
  EXPECT_THROW(occluding_plate(scene, facing_at(650), 3), std::invalid_argument);
}

// --- scenarios --------------------------------------------------------------------------------------------------

TEST(RealismScenarios, HarshIsPoolWithEveryKnobAndHarshOccludedHidesTheRedSphereFromTwoSecondsFor1p7) {
  ASSERT_EQ(render_scenarios().front().name, "pool");
  const RenderScenario &pool = find_render_scenario("pool"), &harsh = find_render_scenario("harsh");
  const RenderScenario& occluded = find_render_scenario("harsh-occluded");
  EXPECT_FALSE(pool.occluders_cam);
  EXPECT_FALSE(harsh.occluders_cam);
  EXPECT_EQ(harsh.scene.supersampling, 1);
  EXPECT_EQ(harsh.scene.rods.size(), 3u);
  EXPECT_EQ(harsh.frames, pool.frames);
  for (const double t : {0.0, 2.5, 4.9})
    EXPECT_EQ(harsh.T_cam_marker(t).translation_mm, pool.T_cam_marker(t).translation_mm);
  ASSERT_TRUE(occluded.occluders_cam);
  for (const double t : {1.96, 3.71}) EXPECT_TRUE(occluded.occluders_cam(t, occluded.T_cam_marker(t)).empty()) << t;
  for (const double t : {2.0, 3.0, 3.69})
    EXPECT_EQ(occluded.occluders_cam(t, occluded.T_cam_marker(t)).size(), 1u) << t;

  // render_sequence draws them: at 2.5 s (frame 1 at 0.4 fps) the red sphere's middle is the plate's dark grey.
  std::vector<cv::Vec3b> middle;
  for (const RenderScenario* s : {&harsh, &occluded}) {
    RenderScenario slow = *s;
    slow.fps = 0.4;
    render_sequence(slow, 2, 1, [&](const SequenceFrame& f) {
      if (f.index != 1) return;
      const Circle c = circle_of(s->scene, f.T_cam_marker, kRed);
      middle.push_back(pixel_at(f.images.left, c.cx_px, c.cy_px));
    });
  }
  ASSERT_EQ(middle.size(), 2u);
  EXPECT_GT(middle[0][2], 150);  // red paint
  EXPECT_LT(middle[1][2], 60);   // the plate
}

}  // namespace
}  // namespace dualeye::sim
