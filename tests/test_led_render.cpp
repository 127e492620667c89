// The LED renderer (host/sim/led_*) against truth computed here: where a light's white core lies (OpenCV's
// projectPoints of its centre through the distorted lens), how large it is (the emitter's disc at its distance),
// the halo's hue (the LED's colour class), the mirror images in the water surface (where the mirror point projects,
// and only where the reflection is total and in view), what the exposure does, that frames without the marker
// hold none of its light, and that a seed gives the same frames.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <tuple>
#include <utility>
#include <vector>

#include "host/sim/led_renderer.hpp"
#include "host/sim/led_sequences.hpp"
#include "host/sim/scenarios.hpp"

namespace dualeye::sim {
namespace {

constexpr int kCoreGrey = 250;  // a clipped pixel reads 255 less the sensor noise (sigma 2)

cv::Point2d project(const CameraIntrinsics& c, const Eigen::Vector3d& p_cam) {
  const cv::Mat K = (cv::Mat_<double>(3, 3) << c.fx_px, 0, c.cx_px, 0, c.fy_px, c.cy_px, 0, 0, 1);
  std::vector<cv::Point2d> pixel;
  cv::projectPoints(std::vector<cv::Point3d>{{p_cam.x(), p_cam.y(), p_cam.z()}}, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0),
                    K, c.distortion, pixel);
  return pixel[0];
}

bool white(const cv::Vec3b& px) { return std::min({px[0], px[1], px[2]}) >= kCoreGrey; }

// The white pixels within `reach` px of `near`: how many, and their centroid.
struct Core {
  int area = 0;
  cv::Point2d centroid;
};
Core core_near(const cv::Mat& image, cv::Point2d near, double reach) {
  Core core;
  for (int y = std::max(0, static_cast<int>(near.y - reach));
       y <= std::min(image.rows - 1, static_cast<int>(near.y + reach)); ++y)
    for (int x = std::max(0, static_cast<int>(near.x - reach));
         x <= std::min(image.cols - 1, static_cast<int>(near.x + reach)); ++x)
      if (std::hypot(x - near.x, y - near.y) <= reach && white(image.at<cv::Vec3b>(y, x))) {
        ++core.area;
        core.centroid += cv::Point2d(x, y);
      }
  if (core.area > 0) core.centroid /= core.area;
  return core;
}

// Connected white regions in the whole image.
int white_blobs(const cv::Mat& image) {
  cv::Mat mask(image.size(), CV_8U);
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) mask.at<uchar>(y, x) = white(image.at<cv::Vec3b>(y, x)) ? 255 : 0;
  cv::Mat labels;
  return cv::connectedComponents(mask, labels, 8) - 1;
}

LedView facing(const Eigen::Vector3d& t_mm, double yaw_deg = 0) {
  LedView view;
  view.T_cam_marker.translation_mm = t_mm;
  view.T_cam_marker.rotation = Eigen::AngleAxisd(yaw_deg * std::numbers::pi / 180, Eigen::Vector3d::UnitY());
  return view;
}

// Three lights, one of each colour, 600 mm apart: their halos stay apart out to 4 m.
led::LedMarker wide_marker() {
  led::LedMarker m;
  m.name = "wide";
  m.leds = {{"R", {-600, 0, 0}, led::LedColour::red, 10},
            {"G", {0, 0, 0}, led::LedColour::green, 10},
            {"B", {600, 0, 0}, led::LedColour::blue, 10}};
  m.pairs = {{0, 1}, {1, 2}};
  return m;
}

// OpenCV's HSV (hue 0-180): the pixels within `reach` of `near` that are not white, saturated and bright, in the
// hue band of `colour`.
bool in_hue_band(int hue, led::LedColour colour) {
  switch (colour) {
    case led::LedColour::red:
      return hue <= 10 || hue >= 170;
    case led::LedColour::green:
      return hue >= 45 && hue <= 85;
    case led::LedColour::blue:
      return hue >= 100 && hue <= 130;
  }
  return false;
}

cv::Vec3b hsv_of(const cv::Vec3b& bgr) {
  cv::Mat px(1, 1, CV_8UC3, bgr), hsv;
  cv::cvtColor(px, hsv, cv::COLOR_BGR2HSV);
  return hsv.at<cv::Vec3b>(0, 0);
}

int halo_pixels(const cv::Mat& image, cv::Point2d near, double reach, led::LedColour colour) {
  int count = 0;
  for (int y = std::max(0, static_cast<int>(near.y - reach));
       y <= std::min(image.rows - 1, static_cast<int>(near.y + reach)); ++y)
    for (int x = std::max(0, static_cast<int>(near.x - reach));
         x <= std::min(image.cols - 1, static_cast<int>(near.x + reach)); ++x) {
      if (std::hypot(x - near.x, y - near.y) > reach) continue;
      const cv::Vec3b h = hsv_of(image.at<cv::Vec3b>(y, x));
      count += h[1] >= 100 && h[2] >= 100 && in_hue_band(h[0], colour);
    }
  return count;
}

// The median hue and saturation (OpenCV's 0-180, 0-255) of the pixels [inner, inner + 2) px from `centre`.
std::pair<int, int> ring_hue_saturation(const cv::Mat& image, cv::Point2d centre, int inner) {
  std::vector<int> hues, saturations;
  for (int y = static_cast<int>(centre.y) - inner - 3; y <= static_cast<int>(centre.y) + inner + 3; ++y)
    for (int x = static_cast<int>(centre.x) - inner - 3; x <= static_cast<int>(centre.x) + inner + 3; ++x) {
      const double d = std::hypot(x - centre.x, y - centre.y);
      if (d < inner || d >= inner + 2) continue;
      const cv::Vec3b h = hsv_of(image.at<cv::Vec3b>(y, x));
      hues.push_back(h[0]);
      saturations.push_back(h[1]);
    }
  std::nth_element(hues.begin(), hues.begin() + hues.size() / 2, hues.end());
  std::nth_element(saturations.begin(), saturations.begin() + saturations.size() / 2, saturations.end());
  return {hues[hues.size() / 2], saturations[saturations.size() / 2]};
}

LedView facing_at(double x_mm, double y_mm, double z_mm, double yaw_deg = 0) {
  return facing({x_mm, y_mm, z_mm}, yaw_deg);
}

double disc_radius_px(const LedScene& scene, const led::Led& led, double range_mm) {
  return scene.camera.fx_px * led.diameter_mm / 2 / range_mm;
}

TEST(LedRender, TheWhiteCoreLiesAtTheDistortedProjectionOfTheLightsCentre) {
  const LedScene scene = default_led_scene();
  const LedRenderer renderer(scene);
  const cv::Mat K = (cv::Mat_<double>(3, 3) << scene.camera.fx_px, 0, scene.camera.cx_px, 0, scene.camera.fy_px,
                     scene.camera.cy_px, 0, 0, 1);
  double largest_distortion_px = 0;
  for (const LedView& view : {facing_at(-330, 170, 1000, 20), facing_at(250, -120, 1500, -25), facing_at(0, 0, 2500)}) {
    const cv::Mat image = renderer.render(view, 11);
    for (const led::Led& led : scene.marker.leds) {
      const Eigen::Vector3d p = view.T_cam_marker.apply(led.position_mm);
      const cv::Point2d expected = project(scene.camera, p);
      const Core core = core_near(image, expected, 6);
      ASSERT_GT(core.area, 0) << led.name << " at " << p.transpose();
      EXPECT_LT(cv::norm(core.centroid - expected), 0.4) << led.name << " at " << p.transpose();
      const cv::Point2d pinhole(scene.camera.cx_px + scene.camera.fx_px * p.x() / p.z(),
                                scene.camera.cy_px + scene.camera.fy_px * p.y() / p.z());
      largest_distortion_px = std::max(largest_distortion_px, cv::norm(pinhole - expected));
    }
  }
  // The lens moves the outer lights by more than the tolerance many times over: a renderer without it would fail.
  EXPECT_GT(largest_distortion_px, 4.0);
}

// A pixel clips white once the disc covers more than a few percent of it (the disc is some 30 times the clip level
// in its weakest channel), so the core is the disc plus part of the ring of pixels its edge crosses: at least the
// disc's area and at most that of the disc grown by one pixel, at the default exposure and 1-2 m.
TEST(LedRender, TheCoresAreaIsTheEmittersDiscAtItsDistance) {
  const LedScene scene = default_led_scene();
  const LedRenderer renderer(scene);
  for (double z : {1000.0, 2000.0}) {
    const LedView view = facing_at(0, 40, z);
    const cv::Mat image = renderer.render(view, 5);
    for (const led::Led& led : scene.marker.leds) {
      const Eigen::Vector3d p = view.T_cam_marker.apply(led.position_mm);
      const double r = disc_radius_px(scene, led, p.norm());
      const Core core = core_near(image, project(scene.camera, p), 3 * r + 3);
      EXPECT_GE(core.area, std::numbers::pi * r * r) << led.name << " at " << z << " mm";
      EXPECT_LE(core.area, std::numbers::pi * (r + 1) * (r + 1)) << led.name << " at " << z << " mm";
    }
  }
}

TEST(LedRender, TheHaloHasTheLedsHueAndIsSaturated) {
  LedScene scene = default_led_scene();
  scene.marker = wide_marker();
  const LedRenderer renderer(scene);
  for (double z : {1000.0, 2500.0, 4000.0}) {
    const LedView view = facing_at(0, 40, z);
    const cv::Mat image = renderer.render(view, 7);
    for (const led::Led& led : scene.marker.leds) {
      const cv::Point2d centre = project(scene.camera, view.T_cam_marker.apply(led.position_mm));
      const int own = halo_pixels(image, centre, 25, led.colour);
      EXPECT_GT(own, 100) << led.name << " at " << z << " mm";
      // The most saturated 2 px ring out to 13 px: near, the glow's second channel clips too round the core (red
      // turns orange there, green and blue cyan), so the LED's own hue is strongest a few glow widths out.
      int best_saturation = 0, its_hue = -1;
      for (int inner = 1; inner <= 11; inner += 2) {
        const auto [hue, saturation] = ring_hue_saturation(image, centre, inner);
        if (saturation > best_saturation) std::tie(its_hue, best_saturation) = std::pair(hue, saturation);
      }
      EXPECT_GE(best_saturation, 170) << led.name << " at " << z << " mm";
      EXPECT_TRUE(in_hue_band(its_hue, led.colour)) << led.name << " at " << z << " mm: hue " << its_hue;
      for (led::LedColour other : {led::LedColour::red, led::LedColour::green, led::LedColour::blue})
        if (other != led.colour) {
          EXPECT_LT(halo_pixels(image, centre, 25, other), own / 20)
              << led.name << " at " << z << " mm looks " << led::to_string(other);
        }
    }
  }
}

// No ripple, so the mirror image is exact: the surface 800 mm above the camera, the marker's top lights 440 mm below
// it at 3 m (their mirror images 21 deg up, in view) or 1.1 m below it at 1.5 m (53 deg up, out of view).
TEST(LedRender, AReflectionLiesAtTheMirrorImageAndOnlyWhereTheMirrorIsInView) {
  LedScene scene = default_led_scene();
  scene.surface.present = true;
  scene.surface.height_mm = 800;
  scene.surface.ripple_slope_rad = 0;
  scene.surface.ripple_stretch = 0;
  const LedRenderer renderer(scene);
  const LedView near_surface = facing_at(100, -350, 3000);
  const cv::Mat image = renderer.render(near_surface, 3);
  for (const led::Led& led : scene.marker.leds) {
    const Eigen::Vector3d p = near_surface.T_cam_marker.apply(led.position_mm);
    const Eigen::Vector3d mirror(p.x(), -2 * 800 - p.y(), p.z());  // across the plane y = -800
    const cv::Point2d expected = project(scene.camera, mirror);
    const Core core = core_near(image, expected, 4);
    ASSERT_GT(core.area, 0) << led.name;
    EXPECT_LT(cv::norm(core.centroid - expected), 0.5) << led.name;
  }
  EXPECT_EQ(white_blobs(image), 10);  // five lights, five mirror images

  const cv::Mat deep = renderer.render(facing_at(0, 300, 1500), 3);
  EXPECT_EQ(white_blobs(deep), 5);
}

TEST(LedRender, TheSurfaceReflectsTotallyOnlyBeyondTheCriticalAngle) {
  // The mirror image of (0, -700, z) across y = -800 is (0, -900, z); asin(1 / 1.333) = 48.6 deg.
  EXPECT_TRUE(totally_reflected({0, -700, 3000}, 800));   // 73 deg from the vertical
  EXPECT_TRUE(totally_reflected({0, -700, 1200}, 800));   // 53 deg
  EXPECT_FALSE(totally_reflected({0, -700, 700}, 800));   // 38 deg: inside Snell's window
  EXPECT_FALSE(totally_reflected({0, -900, 3000}, 800));  // above the surface
}

TEST(LedRender, RipplesMoveAndStretchTheReflectionButNotTheLight) {
  LedScene scene = default_led_scene();
  scene.surface.present = true;
  const LedRenderer renderer(scene);
  LedView view = facing_at(100, -350, 3000);
  const led::Led& c = scene.marker.leds[2];
  const Eigen::Vector3d p = view.T_cam_marker.apply(c.position_mm);
  const cv::Point2d mirror = project(scene.camera, {p.x(), -2 * scene.surface.height_mm - p.y(), p.z()});
  const cv::Point2d light = project(scene.camera, p);
  double lowest = 1e9, highest = -1e9, light_moved = 0;
  const Core light0 = core_near(renderer.render(view, 1), light, 4);
  for (int k = 0; k < 13; ++k) {
    view.time_s = 0.1 * k;
    const cv::Mat image = renderer.render(view, 1);
    const Core reflection = core_near(image, mirror, 8);
    ASSERT_GT(reflection.area, 0) << view.time_s;
    lowest = std::min(lowest, reflection.centroid.y);
    highest = std::max(highest, reflection.centroid.y);
    light_moved = std::max(light_moved, cv::norm(core_near(image, light, 4).centroid - light0.centroid));
  }
  EXPECT_GT(highest - lowest, 1.0);
  EXPECT_LT(light_moved, 0.3);
  const std::vector<SeenLight> seen = seen_lights(scene, view);
  for (const SeenLight& s : seen)
    if (s.kind == SeenLight::Kind::reflection) {
      EXPECT_GT(s.stretch, 1);
    }
}

TEST(LedRender, LowExposureShrinksTheHalosAndKeepsTheCoresWhiteHighExposureBloomsThem) {
  LedScene scene = default_led_scene();
  scene.marker = wide_marker();
  for (double z : {1000.0, 4000.0}) {
    const LedView view = facing_at(0, 40, z);
    std::vector<std::vector<int>> cores, halos;  // per gain, per light
    for (double gain : {0.5, 1.0, 2.0}) {
      scene.sensor.gain = gain;
      const cv::Mat image = LedRenderer(scene).render(view, 9);
      cores.emplace_back();
      halos.emplace_back();
      for (const led::Led& led : scene.marker.leds) {
        const cv::Point2d centre = project(scene.camera, view.T_cam_marker.apply(led.position_mm));
        cores.back().push_back(core_near(image, centre, 30).area);
        halos.back().push_back(halo_pixels(image, centre, 30, led.colour));
      }
    }
    for (std::size_t i = 0; i < scene.marker.leds.size(); ++i) {
      const std::string what = scene.marker.leds[i].name + " at " + std::to_string(z) + " mm";
      EXPECT_GT(cores[0][i], 0) << what;
      EXPECT_LE(cores[0][i], cores[1][i]) << what;
      EXPECT_LE(cores[1][i], cores[2][i]) << what;
      EXPECT_LT(halos[0][i], halos[1][i]) << what;
      EXPECT_LE(halos[1][i], halos[2][i]) << what;
      // Near, the high exposure clips the glow's weakest channel too; far, the low one leaves the halo faint.
      if (z == 1000) {
        EXPECT_GT(cores[2][i], 3 * cores[1][i] / 2) << what;
      } else {
        EXPECT_LT(halos[0][i], halos[1][i] / 5) << what;
      }
    }
  }
}

TEST(LedRender, TruthFlagsLightsOutOfViewAndTurnedAway) {
  const LedScene scene = default_led_scene();
  // A at x = -1100 mm at 1 m: normalised radius 1.1, which the lens' barrel takes to 1.1 (1 - 0.1 1.1^2) = 0.967,
  // u = 401.3 - 477 0.967 = -60; D at x = -800: u = 44, in view.
  const LedTruth off_left = led_truth(scene, facing_at(-900, 0, 1000));
  EXPECT_FALSE(off_left.lights[0].in_view);
  EXPECT_TRUE(off_left.lights[3].in_view);
  EXPECT_TRUE(off_left.marker_in_view);
  EXPECT_FALSE(off_left.marker_complete);
  const LedTruth turned = led_truth(scene, facing_at(0, 0, 2000, 100));
  EXPECT_EQ(turned.lights_in_view, 0);
  EXPECT_FALSE(turned.lights[2].lit);
  const LedView view = facing_at(120, -60, 1800, 15);
  const LedTruth truth = led_truth(scene, view);
  EXPECT_TRUE(truth.marker_complete);
  for (std::size_t i = 0; i < truth.lights.size(); ++i) {
    const cv::Point2d p = project(scene.camera, view.T_cam_marker.apply(scene.marker.leds[i].position_mm));
    EXPECT_NEAR(truth.lights[i].pixel.x(), p.x, 1e-9);
    EXPECT_NEAR(truth.lights[i].pixel.y(), p.y, 1e-9);
  }
}

double yaw_deg(const Transform& T) {
  const Eigen::Vector3d z = T.rotation * Eigen::Vector3d::UnitZ();
  return std::atan2(z.x(), z.z()) * 180 / std::numbers::pi;
}

TEST(LedRender, TheSequencesCoverOneToFourMetresAndThirtyDegreesOfYawWithStretchesWithoutTheMarker) {
  for (const LedCondition& c : led_conditions()) {
    const LedSequence sequence(c);
    EXPECT_EQ(sequence.frames(), 600) << c.name;
    EXPECT_EQ(c.fps, 25) << c.name;
    double nearest = 1e9, farthest = 0, most_yaw = 0;
    int complete = 0, lights_off = 0, out_of_view = 0;
    for (const LedFrame& f : sequence.truth()) {
      const Transform T_world_marker = T_cam_world(f.view.camera_pan_deg).inverse() * f.view.T_cam_marker;
      if (f.truth.marker_complete) {
        ++complete;
        nearest = std::min(nearest, f.view.T_cam_marker.translation_mm.norm());
        farthest = std::max(farthest, f.view.T_cam_marker.translation_mm.norm());
        most_yaw = std::max(most_yaw, std::abs(yaw_deg(T_world_marker)));
      }
      if (!f.view.lights_on) ++lights_off;
      if (f.view.lights_on && !f.truth.marker_in_view) ++out_of_view;
    }
    EXPECT_LT(nearest, 1100) << c.name;
    EXPECT_GT(farthest, 3900) << c.name;
    EXPECT_GT(most_yaw, 28) << c.name;
    EXPECT_GT(complete, 450) << c.name;
    EXPECT_GE(lights_off, 50) << c.name;
    EXPECT_GE(out_of_view, 40) << c.name;
  }
}

// The other lights sit where the marker never is: every seen marker light at least 50 px from each, on every frame.
TEST(LedRender, TheDistractorLightsNeverComeNearTheMarkersLights) {
  for (const LedCondition& c : led_conditions()) {
    const LedSequence sequence(c);
    for (const LedFrame& f : sequence.truth())
      for (const Distractor& d : c.scene.distractors) {
        const Eigen::Vector3d p = T_cam_world(f.view.camera_pan_deg).apply(d.position_world_mm);
        if (p.z() <= 0) continue;
        const cv::Point2d distractor = project(c.scene.camera, p);
        for (const LedLightTruth& light : f.truth.lights)
          if (light.in_view && light.lit) {
            EXPECT_GT(std::hypot(light.pixel.x() - distractor.x, light.pixel.y() - distractor.y), 50)
                << c.name << " frame " << f.index << " " << light.name << " by " << d.name;
          }
      }
  }
}

// A frame without the marker is the frame its scene gives with the marker's lights switched off: bit for bit while
// they are off (no mirror image of them remains), and while they are out of view but for the glow of a light just
// outside the image, which reaches in at its edge (within 40 px: a glow's reach at 1 m a stop up) and makes no white
// pixel there.
TEST(LedRender, FramesWithoutTheMarkerHoldNoneOfItsLight) {
  constexpr int kEdgeBandPx = 40;
  for (const char* name : {"led-surface", "led-high-exposure"}) {
    const LedCondition& c = find_led_condition(name);
    const LedSequence sequence(c);
    const LedRenderer renderer(c.scene);
    int checked = 0, touched = 0;
    for (const LedFrame& f : sequence.truth()) {
      if (f.truth.marker_in_view) continue;
      LedView dark = f.view;
      dark.lights_on = false;
      const cv::Mat expected = renderer.render(dark, frame_seed(1, f.index)), image = sequence.render(f.index, 1);
      ++checked;
      if (!f.view.lights_on) {
        EXPECT_EQ(cv::norm(image, expected, cv::NORM_INF), 0) << name << " frame " << f.index;
        continue;
      }
      bool differs = false;
      for (int y = 0; y < image.rows; ++y)
        for (int x = 0; x < image.cols; ++x) {
          const cv::Vec3b &a = image.at<cv::Vec3b>(y, x), &b = expected.at<cv::Vec3b>(y, x);
          if (a == b) continue;
          differs = true;
          const int from_edge = std::min({x, y, image.cols - 1 - x, image.rows - 1 - y});
          EXPECT_LT(from_edge, kEdgeBandPx) << name << " frame " << f.index << " at " << x << ", " << y;
          EXPECT_FALSE(white(a) && !white(b)) << name << " frame " << f.index << " at " << x << ", " << y;
        }
      touched += differs;
    }
    EXPECT_GT(checked, 100) << name;
    EXPECT_LE(touched, 4) << name;  // the frames at the ends of the pan, a light just past the image's side
  }
}

TEST(LedRender, AFrameIsTheSameForTheSameSeedAndDiffersForAnother) {
  const LedCondition& c = find_led_condition("led-distractors");
  const LedSequence a(c), b(c, 40);
  const cv::Mat frame = a.render(30, 4);
  EXPECT_EQ(cv::norm(frame, a.render(30, 4), cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(frame, b.render(30, 4), cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(frame, a.render(30, 5), cv::NORM_INF), 0);
  EXPECT_THROW(b.frame(40), std::out_of_range);
}

TEST(LedRender, AnUnknownConditionIsRefusedWithTheKnownNames) {
  try {
    find_led_condition("led-lake");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("led-high-exposure"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dualeye::sim
