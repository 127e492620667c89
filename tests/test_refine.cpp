// Sub-pixel refinement on rendered truth: the smooth fitness agrees with the pixel fitness and is continuous,
// refining the GA's pose lowers the median position error, and with one sphere hidden the occlusion hold keeps
// the pose on track. Each sequence is rendered and tracked once for the suite (SetUpTestSuite).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "dualeye/tracker.hpp"
#include "engine/fitness/reference_backend.hpp"
#include "engine/refine/refine_pose.hpp"
#include "engine/refine/smooth_fitness.hpp"
#include "engine/stats/quantile.hpp"
#include "engine/segmentation/segmented_image.hpp"
#include "host/io/image_view.hpp"
#include "host/sim/renderer.hpp"
#include "host/sim/scenarios.hpp"

namespace dualeye {
namespace {

constexpr int kAcquireFrames = 30;  // the first second: the GA's acquisition, never scored
constexpr int kScoredFrames = 60;
constexpr int kHideFrames = 15, kGapFrames = 10;

struct FrameRecord {
  Transform truth, ga, held, unheld;
  int hidden = -1;  // the sphere the renderer left out, -1 none
  double ga_smooth = 0;
  RefineResult held_result, unheld_result;
  double held_us = 0, unheld_us = 0;
};

// A stereo frame kept whole, for the tests that probe the fitness around the truth.
struct KeptFrame {
  Transform truth;
  SegmentedImage left, right;
};

struct Sequence {
  const sim::RenderScenario* scenario = nullptr;
  std::unique_ptr<StereoModel> stereo;
  std::vector<FrameRecord> frames;
  std::vector<KeptFrame> kept;
};

double error_mm(const Transform& a, const Transform& b) { return (a.translation_mm - b.translation_mm).norm(); }
double error_deg(const Transform& a, const Transform& b) { return rotation_angle_deg(a.rotation, b.rotation); }

using stats::median;

// `hidden(f)`: the sphere left out of frame f, -1 none.
Sequence run(const std::string& name, int frames, int (*hidden)(int)) {
  Sequence seq;
  seq.scenario = &sim::find_render_scenario(name);
  const sim::RenderScenario& s = *seq.scenario;
  const StereoRig& rig = s.scene.rig;
  seq.stereo.reset(new StereoModel{CameraModel(rig.left), CameraModel(rig.right), rig.T_right_left});
  const sim::StereoRenderer renderer(s.scene);
  TrackerConfig config;
  config.refine.enabled = false;  // the GA's raw pose; the test refines it itself
  Tracker tracker(rig, s.scene.marker, config);
  RefineParams held_params, unheld_params;
  unheld_params.hold_hidden_rotation = false;
  bool have_previous = false;
  Transform previous;
  for (int f = 0; f < frames; ++f) {
    FrameRecord r;
    r.truth = s.T_cam_marker(f / s.fps);
    r.hidden = hidden(f);
    const sim::StereoFrame frame =
        renderer.render(r.truth, 1000 + f, r.hidden >= 0 ? std::vector<int>{r.hidden} : std::vector<int>{});
    r.ga = tracker.track(view_of(frame.left), view_of(frame.right)).T_cam_marker;
    const SegmentedImage left = segment(view_of(frame.left), s.scene.marker.classes);
    const SegmentedImage right = segment(view_of(frame.right), s.scene.marker.classes);
    r.ga_smooth = SmoothFitness(*seq.stereo, s.scene.marker, left, right, config.fitness.ring_scale)(r.ga);
    const auto timed = [&](const RefineParams& p, const Transform* prev, double& us) {
      const auto t0 = std::chrono::steady_clock::now();
      RefineResult out = refine_pose(*seq.stereo, s.scene.marker, left, right, config.fitness.ring_scale, r.ga, p, prev);
      us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
      return out;
    };
    r.held_result = timed(held_params, have_previous ? &previous : nullptr, r.held_us);
    r.unheld_result = timed(unheld_params, nullptr, r.unheld_us);
    r.held = r.held_result.T_cam_marker;
    r.unheld = r.unheld_result.T_cam_marker;
    if (r.held_result.hidden_count == 0) previous = r.held, have_previous = true;
    if (f >= kAcquireFrames && r.hidden < 0 && f % 6 == 0 && seq.kept.size() < 5) {
      seq.kept.push_back({r.truth, left, right});
    }
    seq.frames.push_back(r);
  }
  return seq;
}

// pool: a second to acquire, two all seen (scored), then each sphere hidden in turn for half a second with
// a third of a second seen between, so the hold has a fully seen pose to keep the angle from.
int pool_hidden(int f) {
  const int first = kAcquireFrames + kScoredFrames;
  if (f < first) return -1;
  const int period = kHideFrames + kGapFrames, k = (f - first) / period;
  return k < 3 && (f - first) % period < kHideFrames ? k : -1;
}
int none_hidden(int) { return -1; }

// A class-0 disk of lattice points (col - 30.3)^2 + (row - 25.6)^2 <= 12^2 in a 64x48 image.
SegmentedImage synthetic_disk() {
  SegmentedImage image(64, 48, 1);
  for (int row = 0; row < 48; ++row) {
    std::int32_t* prefix = image.prefix_row(0, row);
    prefix[0] = 0;
    for (int col = 0; col < 64; ++col) {
      const double dx = col - 30.3, dy = row - 25.6;
      prefix[col + 1] = prefix[col] + (dx * dx + dy * dy <= 144 ? 1 : 0);
    }
  }
  return image;
}

TEST(SmoothSphereScore, ScoresTheMatchingCircleNearOneAndFarOffCirclesZero) {
  const SegmentedImage image = synthetic_disk();
  // A lattice disk scores a little under 1: an edge cell is in only when its centre is, and then counts with the
  // fraction of it the chord covers (the score's level, not where its peak is: the loss is the same either way).
  EXPECT_NEAR(smooth_sphere_score(image, 0, {30.3, 25.6, 12}, 1.5), 1.0, 0.04);
  EXPECT_NEAR(smooth_sphere_score(image, 0, {30.3, 25.6, 12}, 1.0), 1.0, 0.04);  // no ring
  // Twice the radius: the disk's pixels over four times the area.
  EXPECT_NEAR(smooth_sphere_score(image, 0, {30.3, 25.6, 24}, 1.0), 0.25, 0.01);
  EXPECT_EQ(smooth_sphere_score(image, 0, {1e12, 25.6, 12}, 1.5), 0.0);
  EXPECT_EQ(smooth_sphere_score(image, 0, {30.3, -1e12, 12}, 1.5), 0.0);
  EXPECT_EQ(smooth_sphere_score(image, 0, {30.3, 25.6, 0}, 1.5), 0.0);
  EXPECT_EQ(smooth_sphere_score(image, 0, {NAN, 25.6, 12}, 1.5), 0.0);
  // Half a pixel off, the score drops by about the uncovered strip: 2 * (2r * 0.5) / (pi r^2).
  const double shifted = smooth_sphere_score(image, 0, {30.8, 25.6, 12}, 1.5);
  EXPECT_NEAR(1.0 - shifted, 2 * 12.0 / (M_PI * 144), 0.03);
}

class Refine : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    pool_ = new Sequence(run("pool", kAcquireFrames + kScoredFrames + 3 * (kHideFrames + kGapFrames) - kGapFrames,
                             pool_hidden));
    wide_ = new Sequence(run("wide-lens", kAcquireFrames + kScoredFrames, none_hidden));
  }
  static void TearDownTestSuite() {
    delete pool_;
    delete wide_;
    pool_ = wide_ = nullptr;
  }
  static Sequence* pool_;
  static Sequence* wide_;
};
Sequence* Refine::pool_ = nullptr;
Sequence* Refine::wide_ = nullptr;

TEST_F(Refine, SmoothFitnessAtTheTruthAgreesWithThePixelFitness) {
  for (Sequence* seq : {pool_, wide_}) {
    const sim::Scene& scene = seq->scenario->scene;
    ASSERT_FALSE(seq->kept.empty());
    FitnessParams fp;
    ReferenceBackend pixel(scene.rig, scene.marker, fp);
    for (const KeptFrame& k : seq->kept) {
      pixel.set_frame(k.left, k.right);
      const double p = pixel.evaluate_detail(k.truth).fitness;
      const double s = SmoothFitness(*seq->stereo, scene.marker, k.left, k.right, fp.ring_scale)(k.truth);
      std::printf("[ %s ] at the truth: pixel fitness %.4f, smooth %.4f\n", seq->scenario->name.c_str(), p, s);
      EXPECT_NEAR(s, p, 0.05);
    }
  }
}

// Shifting the pose by 1 um steps over 2 mm: the pixel fitness jumps (a lattice point crosses an edge) and is
// flat between, the smooth one moves a little at every step and never by a pixel's jump.
TEST_F(Refine, SmoothFitnessIsContinuousInSubPixelShifts) {
  const sim::Scene& scene = pool_->scenario->scene;
  const KeptFrame& k = pool_->kept.front();
  FitnessParams fp;
  ReferenceBackend pixel(scene.rig, scene.marker, fp);
  pixel.set_frame(k.left, k.right);
  const SmoothFitness smooth(*pool_->stereo, scene.marker, k.left, k.right, fp.ring_scale);
  for (int axis = 0; axis < 3; ++axis) {
    double max_pixel_jump = 0, max_smooth_jump = 0, prev_p = 0, prev_s = 0;
    int pixel_changes = 0, smooth_changes = 0;
    const int steps = 2000;
    for (int i = 0; i <= steps; ++i) {
      Transform T = k.truth;
      T.translation_mm[axis] += -1.0 + 2.0 * i / steps;
      const double p = pixel.evaluate_detail(T).fitness, s = smooth(T);
      if (i > 0) {
        max_pixel_jump = std::max(max_pixel_jump, std::abs(p - prev_p));
        max_smooth_jump = std::max(max_smooth_jump, std::abs(s - prev_s));
        pixel_changes += p != prev_p;
        smooth_changes += s != prev_s;
      }
      prev_p = p, prev_s = s;
    }
    std::printf("[ pool ] axis %d, 1 um steps over 2 mm: pixel fitness changed at %d steps (largest jump %.2e), "
                "smooth at %d (largest step %.2e)\n",
                axis, pixel_changes, max_pixel_jump, smooth_changes, max_smooth_jump);
    EXPECT_GT(smooth_changes, steps * 9 / 10);
    EXPECT_LT(max_smooth_jump, 0.25 * max_pixel_jump);
  }
}

TEST_F(Refine, NeverLowersTheSmoothFitness) {
  for (Sequence* seq : {pool_, wide_}) {
    double us = 0, evaluations = 0;
    int max_evaluations = 0, calls = 0;
    for (const FrameRecord& r : seq->frames) {
      EXPECT_GE(r.unheld_result.smooth_fitness, r.ga_smooth);
      if (!r.held_result.held_rotation) {
        EXPECT_GE(r.held_result.smooth_fitness, r.ga_smooth);
      }
      us += r.unheld_us, evaluations += r.unheld_result.evaluations, ++calls;
      max_evaluations = std::max(max_evaluations, r.unheld_result.evaluations);
    }
    std::printf("[ %s ] refine: %.0f evaluations (max %d), %.0f us per call, %.1f us per evaluation\n",
                seq->scenario->name.c_str(),
                evaluations / calls, max_evaluations, us / calls, us / evaluations);
  }
  // The reported value is the returned pose's.
  const KeptFrame& k = pool_->kept.front();
  const sim::Scene& scene = pool_->scenario->scene;
  const Transform start = pool_->frames[kAcquireFrames].ga;
  const RefineResult r = refine_pose(*pool_->stereo, scene.marker, k.left, k.right, 1.5, start, RefineParams{}, nullptr);
  EXPECT_EQ(r.smooth_fitness,
            SmoothFitness(*pool_->stereo, scene.marker, k.left, k.right, 1.5)(r.T_cam_marker, r.silhouette_scale));
}

TEST_F(Refine, DisabledReturnsTheStartPose) {
  const KeptFrame& k = pool_->kept.front();
  const sim::Scene& scene = pool_->scenario->scene;
  RefineParams params;
  params.enabled = false;
  const Transform start = pool_->frames[kAcquireFrames].ga;
  const RefineResult r = refine_pose(*pool_->stereo, scene.marker, k.left, k.right, 1.5, start, params, &start);
  EXPECT_EQ(r.T_cam_marker.translation_mm, start.translation_mm);
  EXPECT_EQ(r.T_cam_marker.rotation.coeffs(), start.rotation.coeffs());
  EXPECT_EQ(r.hidden_count, 0);
  EXPECT_FALSE(r.held_rotation);
  EXPECT_EQ(r.evaluations, 1);
}

TEST_F(Refine, LowersTheMedianPositionError) {
  for (Sequence* seq : {pool_, wide_}) {
    std::vector<double> raw, refined, raw_deg, refined_deg;
    for (int f = kAcquireFrames; f < kAcquireFrames + kScoredFrames; ++f) {
      const FrameRecord& r = seq->frames[f];
      raw.push_back(error_mm(r.ga, r.truth));
      refined.push_back(error_mm(r.unheld, r.truth));
      raw_deg.push_back(error_deg(r.ga, r.truth));
      refined_deg.push_back(error_deg(r.unheld, r.truth));
    }
    std::printf("[ %s ] median error over %zu frames: GA %.2f mm %.2f deg, refined %.2f mm %.2f deg\n",
                seq->scenario->name.c_str(), raw.size(), median(raw), median(raw_deg), median(refined),
                median(refined_deg));
    EXPECT_LT(median(refined), median(raw));
  }
}

TEST_F(Refine, HoldsTheHiddenSpheresAngle) {
  for (int sphere = 0; sphere < 3; ++sphere) {
    std::vector<double> ga, held, unheld;
    int held_frames = 0;
    for (const FrameRecord& r : pool_->frames) {
      if (r.hidden != sphere) continue;
      ga.push_back(error_mm(r.ga, r.truth));
      held.push_back(error_mm(r.held, r.truth));
      unheld.push_back(error_mm(r.unheld, r.truth));
      held_frames += r.held_result.held_rotation && r.held_result.hidden_sphere == sphere;
      EXPECT_FALSE(r.unheld_result.held_rotation);
    }
    std::printf("[ pool, sphere %d hidden ] %zu frames, held in %d; median position error GA %.2f, refined "
                "unheld %.2f, held %.2f mm\n",
                sphere, held.size(), held_frames, median(ga), median(unheld), median(held));
    EXPECT_GE(held_frames, static_cast<int>(held.size()) * 8 / 10);
    EXPECT_LE(median(held), 3.0);
    // Hiding green, the line through red and blue passes through the marker origin: the angle about it moves no
    // reported position, held and unheld agree within the noise of 15 frames.
    EXPECT_LE(median(held), median(unheld) + 0.25);
  }
}

}  // namespace
}  // namespace dualeye
