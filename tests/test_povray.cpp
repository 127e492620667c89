// The POV-Ray corpus (host/sim/povray) against truth that does not come from it: the pinhole model's exact sphere
// silhouettes (engine/geometry/sphere_projection) on POV-Ray's own images of a bright sphere, the blob baseline
// on a sequence `dualeye render --renderer povray` wrote, the cache, and the failures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "dualeye/errors.hpp"
#include "dualeye/files.hpp"
#include "engine/geometry/sphere_projection.hpp"
#include "engine/stats/quantile.hpp"
#include "host/baseline/blob_triangulation.hpp"
#include "host/io/csv_table.hpp"
#include "host/io/image_view.hpp"
#include "host/sim/povray.hpp"
#include "support/test_support.hpp"

namespace dualeye {
namespace {

using test::expect_failure;
using test::run_dualeye;
using test::ScratchDir;

// The build tree's cache (tests/CMakeLists.txt): a rerun of the suite renders nothing.
const std::string kCache = DUALEYE_POVRAY_CACHE;

// Sets an environment variable for one scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old, had_ = true;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() { had_ ? setenv(name_, old_.c_str(), 1) : unsetenv(name_); }

 private:
  const char* name_;
  std::string old_;
  bool had_ = false;
};

// One sphere glowing uniformly (emission only, no light, no noise) against black, written linearly and finely
// anti-aliased, so that a pixel's value is the fraction of it the silhouette covers.
sim::PovSetup one_sphere_setup() {
  sim::PovSetup s = sim::povray_setup();
  s.marker.spheres = {{"red", 0, 34, Eigen::Vector3d::Zero()}};
  return s;
}

sim::PovCondition silhouette_condition() {
  sim::PovCondition c;
  c.name = "test-silhouette";
  c.finish = "ambient 0 diffuse 0 emission 1";
  c.background = "background { rgb 0 }\n";
  c.antialias_threshold = 0.01;
  c.antialias_depth = 3;
  c.file_gamma = "1.0";
  c.noise_sigma = 0;
  return c;
}

struct Silhouette {
  double cx = 0, cy = 0, area = 0;
};

// Coverage-weighted centroid and area of the red channel; the sphere's red paint is 0.8 of full scale.
Silhouette measure(const cv::Mat& bgr) {
  Silhouette s;
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x) {
      const double coverage = bgr.at<cv::Vec3b>(y, x)[2] / (0.8 * 255);
      s.area += coverage;
      s.cx += coverage * x;
      s.cy += coverage * y;
    }
  s.cx /= s.area;
  s.cy /= s.area;
  return s;
}

// The image of the setup's sphere in both cameras at several places (centre, far left, right, up, down), against
// the pinhole model's exact ellipse: its centre is the silhouette's centroid (off axis it is not the projection of
// the sphere's centre), its area the silhouette's. A flipped axis, a half-pixel offset, a wrong right-camera pose
// or focal length would each miss by far more than the bounds.
TEST(PovrayCamera, SilhouettesMatchThePinholeModelInBothCameras) {
  const sim::PovSetup setup = one_sphere_setup();
  const sim::PovCondition condition = silhouette_condition();
  const CameraModel cameras[2] = {CameraModel(setup.rig.left), CameraModel(setup.rig.right)};
  const Eigen::Vector3d places[] = {{0, 0, 650}, {-120, 5, 700}, {200, 10, 600}, {10, -150, 650}, {-10, 160, 720}};
  double worst_offset = 0, worst_area = 0;
  for (const Eigen::Vector3d& place : places) {
    Transform T_cam_marker;
    T_cam_marker.translation_mm = place;
    const sim::StereoFrame frame = sim::render_povray(condition, setup, T_cam_marker, 0, kCache);
    for (int camera = 0; camera < 2; ++camera) {
      const Eigen::Vector3d center = camera == 0 ? place : setup.rig.T_right_left.apply(place);
      const SphereSilhouette predicted = project_sphere(cameras[camera], center, 17);
      ASSERT_TRUE(predicted.visible);
      const CameraIntrinsics& k = cameras[camera].intrinsics();
      const Ellipse& e = predicted.ellipse_norm;
      const double px = k.fx_px * e.center.x() + k.cx_px, py = k.fy_px * e.center.y() + k.cy_px;
      const double area = std::numbers::pi * e.semi_major * e.semi_minor * k.fx_px * k.fy_px;
      const Silhouette seen = measure(camera == 0 ? frame.left : frame.right);
      const double offset = std::hypot(seen.cx - px, seen.cy - py), area_error = seen.area / area - 1;
      std::printf(
          "camera %d at (%.0f, %.0f, %.0f): centroid (%.3f, %.3f) vs (%.3f, %.3f), off %.4f px; area %.1f vs "
          "%.1f px^2 (%+.3f %%)\n",
          camera, place.x(), place.y(), place.z(), seen.cx, seen.cy, px, py, offset, seen.area, area, 100 * area_error);
      EXPECT_LT(offset, 0.1) << "camera " << camera;
      EXPECT_LT(std::abs(area_error), 0.01) << "camera " << camera;
      worst_offset = std::max(worst_offset, offset);
      worst_area = std::max(worst_area, std::abs(area_error));
    }
  }
  std::printf("worst centroid offset %.4f px, worst area error %.3f %%\n", worst_offset, 100 * worst_area);
}

// The whole chain through the binary: the setup's calibration and marker as render writes them, its truth, and
// the images, agree to a few millimetres under the blob baseline (centroids triangulated), which knows nothing of
// POV-Ray.
TEST(PovrayCorpus, BlobBaselineOnAWrittenPoolSequenceIsWithinMillimetres) {
  const ScratchDir dir("povray-chain");
  const std::string out = dir / "seq";
  const auto r = run_dualeye("render --renderer povray --scenario pov-pool --frames 4 --seed 3 --out '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const StereoRig rig = load_calibration(out + "/calib.yml");
  const baseline::BlobTriangulation blobs(rig, load_marker(out + "/marker.yml"));
  const CsvTable truth(out + "/truth.csv");
  ASSERT_EQ(truth.rows(), 4u);
  std::vector<double> errors;
  for (int f = 0; f < 4; ++f) {
    auto cell = [&](const char* column) { return truth.at(f, truth.column(column)); };
    const Eigen::Vector3d t_mm(cell("x_mm"), cell("y_mm"), cell("z_mm"));
    const Eigen::Quaterniond q(cell("qw"), cell("qx"), cell("qy"), cell("qz"));
    char name[16];
    std::snprintf(name, sizeof name, "/%04d.png", f);
    const cv::Mat left = cv::imread(out + "/left" + name), right = cv::imread(out + "/right" + name);
    const baseline::BlobPose pose = blobs.estimate(view_of(left), view_of(right));
    ASSERT_TRUE(pose.T_cam_marker.has_value()) << "frame " << f << ": " << pose.failure;
    errors.push_back((pose.T_cam_marker->translation_mm - t_mm).norm());
    EXPECT_LT(rotation_angle_deg(pose.T_cam_marker->rotation, q), 3.0);
    std::printf("frame %d: baseline position error %.2f mm\n", f, errors.back());
  }
  EXPECT_LT(stats::median(errors), 4.0);
}

// Each condition looks the part without leaving the hue classes: the veil, the dim lamp, the highlights and the
// blur still leave every sphere a blob the baseline finds in both views, and its pose within a centimetre.
TEST(PovrayCorpus, EveryConditionsSpheresAreFoundByTheBlobBaseline) {
  const sim::PovSetup setup = sim::povray_setup();
  const baseline::BlobTriangulation blobs(setup.rig, setup.marker);
  for (const sim::PovCondition& c : sim::povray_conditions())
    for (const double t : {0.0, 3.0}) {
      const Transform truth = c.T_cam_marker(t);
      const sim::StereoFrame frame = sim::render_povray(c, setup, truth, 1, kCache);
      const baseline::BlobPose pose = blobs.estimate(view_of(frame.left), view_of(frame.right));
      ASSERT_TRUE(pose.T_cam_marker.has_value()) << c.name << " at " << t << " s: " << pose.failure;
      const double error = (pose.T_cam_marker->translation_mm - truth.translation_mm).norm();
      std::printf("%-12s t %.0f s: baseline position error %.2f mm at z %.0f mm\n", c.name.c_str(), t, error,
                  truth.translation_mm.z());
      EXPECT_LT(error, 10) << c.name << " at " << t << " s";
    }
}

TEST(PovrayCli, RendersTheSequenceLayout) {
  const ScratchDir dir("povray-cli");
  const std::string out = dir / "seq";
  const auto r = run_dualeye("render --renderer povray --scenario pov-pool --frames 2 --out '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* image : {"left/0000.png", "left/0001.png", "right/0000.png", "right/0001.png"})
    EXPECT_EQ(cv::imread(out + "/" + image).size(), cv::Size(720, 540)) << image;
  EXPECT_FALSE(std::filesystem::exists(out + "/left/0002.png"));
  EXPECT_TRUE(std::filesystem::exists(out + "/calib.yml"));
  EXPECT_TRUE(std::filesystem::exists(out + "/marker.yml"));
  EXPECT_EQ(load_tracker_config(out + "/config.yml").config.refine.pixel_encoding, "srgb");
  const std::string truth = test::read_text(out + "/truth.csv");
  EXPECT_EQ(std::count(truth.begin(), truth.end(), '\n'), 3) << truth;  // the header and two rows
}

TEST(PovrayCli, ScenarioOfTheOtherRendererIsAUsageError) {
  const ScratchDir dir("povray-cli-mismatch");
  expect_failure(run_dualeye("render --renderer povray --scenario pool --out '" + (dir / "a") + "'"), 2, "pool");
  expect_failure(run_dualeye("render --renderer povray --scenario pool --out '" + (dir / "a") + "'"), 2, "povray");
  expect_failure(run_dualeye("render --scenario pov-pool --out '" + (dir / "b") + "'"), 2, "pov-pool");
  expect_failure(run_dualeye("render --renderer sim --scenario pov-dim --out '" + (dir / "b") + "'"), 2, "sim");
  // An unknown name is refused with the asked renderer's names.
  expect_failure(run_dualeye("render --renderer povray --scenario nope --out '" + (dir / "a") + "'"), 2, "pov-turbid");
  EXPECT_FALSE(std::filesystem::exists(dir / "a"));
  const auto list = run_dualeye("render --list");
  ASSERT_EQ(list.exit_code, 0);
  for (const sim::PovCondition& c : sim::povray_conditions())
    EXPECT_NE(list.out.find(c.name), std::string::npos) << c.name;
}

// What povray's absence or failure looks like: one line naming povray, as an InputError.
void expect_povray_error(const std::string& executable, const std::string& work_dir, const std::string& named) {
  const ScopedEnv env("DUALEYE_POVRAY", executable);
  try {
    sim::render_povray(silhouette_condition(), one_sphere_setup(), Transform{}, 0, work_dir);
    ADD_FAILURE() << "no error with DUALEYE_POVRAY=" << executable;
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("povray"), std::string::npos) << message;
    EXPECT_NE(message.find(named), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(PovrayRender, MissingOrFailingPovrayIsAnInputErrorNamingIt) {
  const ScratchDir dir("povray-missing");
  expect_povray_error("dualeye-no-such-povray", dir / "work", "dualeye-no-such-povray");
  // `false` runs and fails; a scene POV-Ray refuses fails with its own diagnosis.
  expect_povray_error("false", dir / "work", "povray failed");
}

TEST(PovrayRender, ParseErrorCarriesPovraysDiagnosis) {
  const ScratchDir dir("povray-parse-error");
  sim::PovCondition broken = silhouette_condition();
  broken.finish = "no_such_keyword 1";
  try {
    sim::render_povray(broken, one_sphere_setup(), Transform{{1, 0, 0, 0}, {0, 0, 600}}, 0, dir / "work");
    ADD_FAILURE() << "a broken finish rendered";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("Parse Error"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

// A hit needs the stored scene text to match in full; then povray does not run at all (a failing executable
// stands in for it), and an entry whose text differs is rendered again, never returned.
TEST(PovrayRender, CacheServesOnlyTheSameSceneText) {
  const ScratchDir dir("povray-cache");
  const std::string work = dir / "work";
  const sim::PovSetup setup = one_sphere_setup();
  const sim::PovCondition c = silhouette_condition();
  const Transform T{{1, 0, 0, 0}, {0, 0, 600}};
  const sim::StereoFrame first = sim::render_povray(c, setup, T, 0, work);
  {
    const ScopedEnv env("DUALEYE_POVRAY", "false");
    const sim::StereoFrame again = sim::render_povray(c, setup, T, 0, work);
    EXPECT_EQ(cv::norm(first.left, again.left, cv::NORM_INF), 0);
    EXPECT_EQ(cv::norm(first.right, again.right, cv::NORM_INF), 0);
    Transform moved = T;
    moved.translation_mm.x() += 1;
    EXPECT_THROW(sim::render_povray(c, setup, moved, 0, work), InputError);
    // The stored text of the left image changed as a hash collision would leave it: a miss.
    int stored = 0;
    for (const auto& entry : std::filesystem::directory_iterator(work))
      if (entry.path().extension() == ".pov" && entry.path().stem().string().size() == 20 &&  // pov-<16 hex>
          test::read_text(entry.path()).find(", left camera;") != std::string::npos) {
        test::write_text(entry.path(), test::read_text(entry.path()) + "// changed\n");
        ++stored;
      }
    EXPECT_EQ(stored, 1);
    EXPECT_THROW(sim::render_povray(c, setup, T, 0, work), InputError);
  }
  const sim::StereoFrame rerendered = sim::render_povray(c, setup, T, 0, work);
  EXPECT_EQ(cv::norm(first.left, rerendered.left, cv::NORM_INF), 0);
}

// Noise is the seed's: the same seed gives the same frame, another seed another, about sigma apart.
TEST(PovrayRender, SensorNoiseIsSeeded) {
  const sim::PovCondition& c = sim::find_povray_condition("pov-pool");
  const sim::PovSetup setup = sim::povray_setup();
  const Transform T = c.T_cam_marker(0);
  const sim::StereoFrame a = sim::render_povray(c, setup, T, 5, kCache), b = sim::render_povray(c, setup, T, 5, kCache),
                         other = sim::render_povray(c, setup, T, 6, kCache);
  EXPECT_EQ(cv::norm(a.left, b.left, cv::NORM_INF), 0);
  cv::Mat diff;
  cv::subtract(a.left, other.left, diff, cv::noArray(), CV_32F);
  const double rms = cv::norm(diff, cv::NORM_L2) / std::sqrt(static_cast<double>(diff.total() * 3));
  EXPECT_NEAR(rms, std::sqrt(2.0) * c.noise_sigma, 0.5);
}

TEST(PovrayConditions, EveryConditionIsFoundAndStaysAt500To900Millimetres) {
  ASSERT_EQ(sim::povray_conditions().size(), 5u);
  for (const sim::PovCondition& c : sim::povray_conditions()) {
    EXPECT_EQ(&sim::find_povray_condition(c.name), &c);
    for (double t = 0; t < 20; t += 0.25) {
      const double z = c.T_cam_marker(t).translation_mm.z();
      EXPECT_GE(z, 500) << c.name;
      EXPECT_LE(z, 900) << c.name;
    }
  }
  try {
    sim::find_povray_condition("pool");
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pov-turbid"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dualeye
