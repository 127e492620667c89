// The robustness benchmark's render effects against what they must do to the segmentation: glare whitens part of
// every sphere and spots of the water, repeatably per seed; the active (LED) marker's spheres are in their active
// classes while the glow round them and the dark water are not, and the tracker follows it where the passive
// marker is lost.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "dualeye/tracker.hpp"
#include "engine/segmentation/hsv.hpp"
#include "engine/stats/quantile.hpp"
#include "host/io/image_view.hpp"
#include "host/sim/glare.hpp"
#include "host/sim/renderer.hpp"
#include "host/sim/scenarios.hpp"
#include "support/test_support.hpp"

namespace dualeye::sim {
namespace {

cv::Mat camera_matrix(const CameraIntrinsics& c) {
  return (cv::Mat_<double>(3, 3) << c.fx_px, 0, c.cx_px, 0, c.fy_px, c.cy_px, 0, 0, 1);
}

struct Disk {
  cv::Point2d centre;
  double radius_px;
};

// Where sphere s lands in one camera (0 left, 1 right) with the marker at T (left camera frame).
Disk disk_of(const Scene& scene, const Transform& T, int s, int camera) {
  const CameraIntrinsics& cam = camera == 0 ? scene.rig.left : scene.rig.right;
  Eigen::Vector3d C = T.apply(scene.marker.spheres[s].center_marker_mm);
  if (camera == 1) C = scene.rig.T_right_left.apply(C);
  std::vector<cv::Point2d> pixel;
  cv::projectPoints(std::vector<cv::Point3d>{{C.x(), C.y(), C.z()}}, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0),
                    camera_matrix(cam), cam.distortion, pixel);
  return {pixel[0], cam.fx_px * scene.marker.spheres[s].diameter_mm / 2 / C.z()};
}

// Pixels whose distance from the disk's centre lies in [inner, outer) disk radii.
std::vector<cv::Point> annulus(const Disk& d, double inner, double outer, cv::Size size) {
  std::vector<cv::Point> points;
  const int reach = static_cast<int>(std::ceil(outer * d.radius_px));
  for (int y = static_cast<int>(d.centre.y) - reach; y <= static_cast<int>(d.centre.y) + reach; ++y)
    for (int x = static_cast<int>(d.centre.x) - reach; x <= static_cast<int>(d.centre.x) + reach; ++x) {
      const double r = std::hypot(x - d.centre.x, y - d.centre.y) / d.radius_px;
      if (r >= inner && r < outer && x >= 0 && y >= 0 && x < size.width && y < size.height) points.emplace_back(x, y);
    }
  return points;
}

Hsv hsv_at(const cv::Mat& image, const cv::Point& p) {
  const cv::Vec3b& px = image.at<cv::Vec3b>(p);
  return bgr_to_hsv(px[0], px[1], px[2]);
}

// Glare's "hue turned white": bright and nearly grey.
bool near_white(const Hsv& hsv) { return hsv.s < 0.1f && hsv.v > 0.85f; }

template <class Pred>
double share(const cv::Mat& image, const std::vector<cv::Point>& points, Pred pred) {
  int n = 0;
  for (const cv::Point& p : points) n += pred(hsv_at(image, p));
  return points.empty() ? 0 : static_cast<double>(n) / points.size();
}

const cv::Mat& image_of(const StereoFrame& f, int camera) { return camera == 0 ? f.left : f.right; }

StereoFrame copy_of(const StereoFrame& f) { return {f.left.clone(), f.right.clone()}; }

int count_near_white(const cv::Mat& image) {
  int n = 0;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) n += near_white(hsv_at(image, {x, y}));
  return n;
}

// ---- Glare

// Centroid of the near-white pixels of a disk.
cv::Point2d white_centroid(const cv::Mat& image, const std::vector<cv::Point>& disk) {
  cv::Point2d sum(0, 0);
  int n = 0;
  for (const cv::Point& p : disk)
    if (near_white(hsv_at(image, p))) sum += cv::Point2d(p), ++n;
  return n > 0 ? sum / n : cv::Point2d(-1, -1);
}

TEST(Glare, HighlightsBlowOutPartOfEverySphere) {
  const RenderScenario& pool = find_render_scenario("pool");
  const StereoRenderer renderer(pool.scene);
  const GlareField highlights_only(0, 1);
  for (double t : {0.0, 2.0}) {
    const Transform T = pool.T_cam_marker(t);
    const StereoFrame plain = renderer.render(T, 3);
    StereoFrame glared = copy_of(plain);
    highlights_only.draw(pool.scene, T, t, glared);
    for (int camera = 0; camera < 2; ++camera)
      for (int i = 0; i < 3; ++i) {
        const Disk d = disk_of(pool.scene, T, i, camera);
        const std::vector<cv::Point> disk = annulus(d, 0, 1, plain.left.size());
        EXPECT_EQ(share(image_of(plain, camera), disk, near_white), 0) << "camera " << camera << ", sphere " << i;
        const double white = share(image_of(glared, camera), disk, near_white);
        EXPECT_GT(white, 0.08) << "camera " << camera << ", sphere " << i << ", t " << t;
        EXPECT_LT(white, 0.25) << "camera " << camera << ", sphere " << i << ", t " << t;
        // The lamp 80 mm above the cameras at 650 mm: its mirror image a few degrees above each disk's centre.
        EXPECT_LT(white_centroid(image_of(glared, camera), disk).y, d.centre.y - 0.3)
            << "camera " << camera << ", sphere " << i;
      }
  }
}

// A lamp 400 mm to the side at 650 mm: the mirror point turns 16 degrees that way, 0.27 radii off the centre.
TEST(Glare, AHighlightSitsTowardsTheLamp) {
  Scene scene = find_render_scenario("pool").scene;
  scene.lighting.lamp_cam_mm = {400, 0, 0};
  const Transform T = find_render_scenario("pool").T_cam_marker(0);
  StereoFrame frame = StereoRenderer(scene).render(T, 3);
  GlareField(0, 1).draw(scene, T, 0, frame);
  for (int i = 0; i < 3; ++i) {
    const Disk d = disk_of(scene, T, i, 0);
    const cv::Point2d c = white_centroid(frame.left, annulus(d, 0, 1, frame.left.size()));
    EXPECT_GT(c.x - d.centre.x, 0.15 * d.radius_px) << "sphere " << i;
    EXPECT_NEAR(c.y, d.centre.y, 0.1 * d.radius_px) << "sphere " << i;
  }
}

TEST(Glare, AHiddenSphereHasNoHighlight) {
  const RenderScenario& pool = find_render_scenario("pool");
  const Transform T = pool.T_cam_marker(0);
  StereoFrame frame = StereoRenderer(pool.scene).render(T, 3, {1});
  GlareField(0, 1).draw(pool.scene, T, 0, frame, {1});
  for (int camera = 0; camera < 2; ++camera) {
    const std::vector<cv::Point> disk = annulus(disk_of(pool.scene, T, 1, camera), 0, 1, frame.left.size());
    EXPECT_EQ(share(image_of(frame, camera), disk, near_white), 0) << "camera " << camera;
  }
}

TEST(Glare, SpotsWhitenTheWaterRepeatablyPerSeedAndTime) {
  const RenderScenario& pool = find_render_scenario("pool");
  const Transform T = pool.T_cam_marker(0);
  const StereoFrame water = StereoRenderer(pool.scene).render(T, 3, {0, 1, 2});
  const auto glared = [&](int spots, std::uint64_t seed, double t) {
    StereoFrame f = copy_of(water);
    GlareField(spots, seed).draw(pool.scene, T, t, f, {0, 1, 2});
    return f;
  };
  const StereoFrame a = glared(8, 5, 0.5), again = glared(8, 5, 0.5), other_seed = glared(8, 6, 0.5),
                    later = glared(8, 5, 1.0), none = glared(0, 5, 0.5);
  EXPECT_EQ(cv::norm(a.left, again.left, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(a.right, again.right, cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(a.left, other_seed.left, cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(a.left, later.left, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(none.left, water.left, cv::NORM_INF), 0);
  EXPECT_EQ(count_near_white(water.left), 0);
  // Each housing port has glints of its own: the two images differ beyond the parallax of a scene.
  EXPECT_GT(cv::norm(a.left - water.left, a.right - water.right, cv::NORM_INF), 0);
  // Eight spots of radius 5-30 px, each with a blown-out core of half that radius, whatever falls off the edge.
  for (const cv::Mat* image : {&a.left, &a.right}) {
    EXPECT_GT(count_near_white(*image), 8 * 20);
    EXPECT_LT(count_near_white(*image), 8 * 4000);
  }
}

// ---- Active marker in dark, turbid water

// The active-dark scenario and its passive twin (the same scene with painted spheres and the built-in classes);
// building each renderer takes a second or two, so it is done once.
class ActiveDark : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = new RenderScenario(find_render_scenario("active-dark"));
    active_ = new StereoRenderer(scenario_->scene);
    Scene passive = scenario_->scene;
    passive.active_marker = false;
    passive.marker.classes = builtin_hue_classes();
    passive_ = new StereoRenderer(passive);
    T_ = new Transform(scenario_->T_cam_marker(0.5));
    frame_ = new StereoFrame(active_->render(*T_, 3));
    empty_ = new StereoFrame(active_->render(*T_, 3, {0, 1, 2}));
  }
  static void TearDownTestSuite() {
    delete scenario_, delete active_, delete passive_, delete T_, delete frame_, delete empty_;
  }
  static const Scene& scene() { return scenario_->scene; }

  struct Tracked {
    int scored = 0, detected = 0;
    std::vector<double> errors_mm;  // of every scored frame, detected or not
  };
  // 45 frames at 30 fps, scored from 1 s on (the first second is the GA's acquisition, as in bench_robustness).
  static Tracked track(const StereoRenderer& renderer) {
    Tracker tracker(renderer.scene().rig, renderer.scene().marker, TrackerConfig{});
    Tracked out;
    for (int i = 0; i < 45; ++i) {
      const double t = i / scenario_->fps;
      const Transform truth = scenario_->T_cam_marker(t);
      const StereoFrame f = renderer.render(truth, 1000 + i);
      const TrackResult r = tracker.track(view_of(f.left), view_of(f.right));
      if (t < 1.0) continue;
      ++out.scored, out.detected += r.detected;
      out.errors_mm.push_back((r.T_cam_marker.translation_mm - truth.translation_mm).norm());
    }
    return out;
  }

  static RenderScenario* scenario_;
  static StereoRenderer *active_, *passive_;
  static Transform* T_;
  static StereoFrame *frame_, *empty_;
};
RenderScenario* ActiveDark::scenario_ = nullptr;
StereoRenderer* ActiveDark::active_ = nullptr;
StereoRenderer* ActiveDark::passive_ = nullptr;
Transform* ActiveDark::T_ = nullptr;
StereoFrame* ActiveDark::frame_ = nullptr;
StereoFrame* ActiveDark::empty_ = nullptr;

TEST_F(ActiveDark, SpheresAreInTheirActiveClass) {
  for (int camera = 0; camera < 2; ++camera)
    for (int i = 0; i < 3; ++i) {
      const HueClass& cls = scene().marker.classes[scene().marker.spheres[i].class_index];
      const std::vector<cv::Point> disk = annulus(disk_of(scene(), *T_, i, camera), 0, 0.9, frame_->left.size());
      EXPECT_GT(share(image_of(*frame_, camera), disk, [&](const Hsv& h) { return in_class(h, cls); }), 0.99)
          << "camera " << camera << ", sphere " << i;
    }
}

bool in_any(const Hsv& h, const std::vector<HueClass>& classes) {
  for (const HueClass& cls : classes)
    if (in_class(h, cls)) return true;
  return false;
}

// The fitness counts class pixels in a ring out to 1.5 radii as evidence against a pose: the glow must stay out.
TEST_F(ActiveDark, TheGlowRoundASphereIsVisibleButInNoActiveClass) {
  for (int camera = 0; camera < 2; ++camera) {
    const cv::Mat& image = image_of(*frame_, camera);
    for (int i = 0; i < 3; ++i) {
      const Disk d = disk_of(scene(), *T_, i, camera);
      const std::vector<cv::Point> ring = annulus(d, 1.1, 1.5, image.size()), near = annulus(d, 1.1, 1.3, image.size());
      EXPECT_EQ(share(image, ring, [&](const Hsv& h) { return in_any(h, scene().marker.classes); }), 0)
          << "camera " << camera << ", sphere " << i;
      double glow = 0, water = 0;
      for (const cv::Point& p : near) glow += hsv_at(image, p).v, water += hsv_at(image_of(*empty_, camera), p).v;
      EXPECT_GT((glow - water) / near.size(), 0.05) << "camera " << camera << ", sphere " << i;
    }
  }
}

TEST_F(ActiveDark, DarkWaterIsInNoActiveClass) {
  for (const cv::Mat* image : {&empty_->left, &empty_->right})
    for (int y = 0; y < image->rows; ++y)
      for (int x = 0; x < image->cols; ++x) ASSERT_FALSE(in_any(hsv_at(*image, {x, y}), scene().marker.classes));
}

// The halo is light scattered by the water: clear water, scattering less, glows less round the same sphere.
TEST_F(ActiveDark, ClearWaterGlowsLessThanTurbid) {
  Scene clear = scene();
  clear.water = Water{};
  clear.water.veil_bgr = scene().water.veil_bgr;
  Scene turbid = scene();
  for (Scene* s : {&clear, &turbid}) s->water.noise_sigma = 0;
  const StereoRenderer clear_renderer(clear), turbid_renderer(turbid);
  const StereoFrame c = clear_renderer.render(*T_, 1), c_empty = clear_renderer.render(*T_, 1, {0, 1, 2});
  const StereoFrame t = turbid_renderer.render(*T_, 1), t_empty = turbid_renderer.render(*T_, 1, {0, 1, 2});
  for (int i = 0; i < 3; ++i) {
    const std::vector<cv::Point> near = annulus(disk_of(scene(), *T_, i, 0), 1.1, 1.3, c.left.size());
    double clear_glow = 0, turbid_glow = 0;
    for (const cv::Point& p : near) {
      clear_glow += hsv_at(c.left, p).v - hsv_at(c_empty.left, p).v;
      turbid_glow += hsv_at(t.left, p).v - hsv_at(t_empty.left, p).v;
    }
    EXPECT_GT(turbid_glow, 1.2 * clear_glow) << "sphere " << i;
  }
}

TEST_F(ActiveDark, TheTrackerFollowsTheActiveMarker) {
  const Tracked active = track(*active_);
  std::printf("active marker: detected %d of %d frames, median error %.2f mm\n", active.detected, active.scored,
              stats::median(active.errors_mm));
  EXPECT_EQ(active.detected, active.scored);
  EXPECT_LT(stats::median(active.errors_mm), 3.0);
}

TEST_F(ActiveDark, ThePassiveMarkerIsLostThere) {
  const Tracked passive = track(*passive_);
  std::printf("passive marker: detected %d of %d frames, median error %.1f mm\n", passive.detected, passive.scored,
              stats::median(passive.errors_mm));
  EXPECT_EQ(passive.detected, 0);
  EXPECT_GT(stats::median(passive.errors_mm), 20.0);
}

}  // namespace
}  // namespace dualeye::sim
