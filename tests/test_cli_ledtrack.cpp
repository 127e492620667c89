// `dualeye ledtrack` end to end: an image sequence written from constructed frames (the default marker's lights
// drawn at the projections of known poses, through a distorting lens, with a frame without the marker), read
// back through the binary with each method, the output compared with the poses it was drawn from.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <regex>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "dualeye/camera.hpp"
#include "host/files/calibration_file.hpp"
#include "host/io/csv_table.hpp"
#include "support/led_frames.hpp"
#include "support/test_support.hpp"

namespace dualeye {
namespace {

using test::run_dualeye;

constexpr int kFrames = 6;
constexpr int kEmptyFrame = 3;  // no marker in it

// The marker 1.2-1.45 m ahead, moving right and away, turned by `yaw_deg` about its vertical axis.
Transform pose_at(int frame, double yaw_deg) {
  Transform T;
  T.rotation = Eigen::AngleAxisd(yaw_deg * std::numbers::pi / 180, Eigen::Vector3d::UnitY());
  T.translation_mm = {-60.0 + 20 * frame, 40, 1200.0 + 50 * frame};
  return T;
}

CameraIntrinsics lens() {
  CameraIntrinsics c = test::led_camera();
  c.distortion = {-0.18, 0.04, 0, 0, 0};
  return c;
}

class LedTrackCli : public ::testing::Test {
 protected:
  // Frames of the marker at `yaw_deg`, their calibration, and the run's CSV.
  CsvTable run(double yaw_deg, const std::string& method) {
    const std::string dir = dir_ / ("yaw" + std::to_string(static_cast<int>(yaw_deg)));
    std::filesystem::create_directories(dir);
    for (int f = 0; f < kFrames; ++f) {
      cv::Mat frame = test::marker_frame(led::default_led_marker(), lens(), pose_at(f, yaw_deg));
      if (f == kEmptyFrame) frame.setTo(cv::Scalar(20, 25, 15));
      char name[32];
      std::snprintf(name, sizeof name, "/%04d.png", f);
      cv::imwrite(dir + name, frame);
    }
    save_mono_calibration(lens(), dir + "/camera.yml");
    test::write_text(dir + "/cfg.yml", "led: {method: " + method + "}\n");
    const std::string out = dir + "/poses-" + method + ".csv";
    const auto r = run_dualeye("ledtrack --calib '" + dir + "/camera.yml' --config '" + dir + "/cfg.yml' --source '" +
                               dir + "/%04d.png' --out '" + out + "' --fps 25");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const std::regex summary("ledtrack: 6 frames, 5 identified \\(" + method + "\\), median 5 lights, median [0-9.]+ "
                             "ms per frame\n");
    EXPECT_TRUE(std::regex_search(r.err, summary)) << r.err;
    return CsvTable(out, {"frame", "time_s", "identified", "lights", "x_mm", "y_mm", "z_mm", "range_mm", "vx_mm_s",
                          "yaw_deg", "reproj_px"});
  }
  double at(const CsvTable& t, int row, const std::string& column) { return t.at(row, t.column(column)); }

  test::ScratchDir dir_{"ledtrack-cli"};
};

TEST_F(LedTrackCli, PnpGivesTheDrawnPosesAndNothingWithoutTheMarker) {
  const CsvTable t = run(20, "pnp");
  ASSERT_EQ(t.rows(), static_cast<std::size_t>(kFrames));
  for (int f = 0; f < kFrames; ++f) {
    SCOPED_TRACE(f);
    EXPECT_NEAR(at(t, f, "time_s"), f / 25.0, 1e-6);
    if (f == kEmptyFrame) {
      EXPECT_EQ(at(t, f, "identified"), 0);
      EXPECT_TRUE(std::isnan(at(t, f, "x_mm")) && std::isnan(at(t, f, "yaw_deg")));
      continue;
    }
    EXPECT_EQ(at(t, f, "identified"), 1);
    EXPECT_EQ(at(t, f, "lights"), 5);
    const Eigen::Vector3d truth = pose_at(f, 20).translation_mm;
    const Eigen::Vector3d got(at(t, f, "x_mm"), at(t, f, "y_mm"), at(t, f, "z_mm"));
    // Drawn discs are found to ~0.1 px (test_led_pipeline) and the lens is undone to ~0.1 px: an error of
    // a few tenths of a pixel on a marker ~300 px wide, well under 1 % of the range.
    EXPECT_LT((got - truth).norm(), 0.01 * truth.norm());
    EXPECT_NEAR(at(t, f, "range_mm"), truth.norm(), 0.01 * truth.norm());
    // The marker turned 20 degrees about its vertical axis is a yaw of 20 degrees (docs/frames.md).
    EXPECT_NEAR(std::abs(at(t, f, "yaw_deg")), 20, 1.5);
    EXPECT_LT(at(t, f, "reproj_px"), 1);
  }
  // The velocity: 0 at the first estimate, then toward the drawn 20 mm a frame = 500 mm/s across.
  EXPECT_EQ(at(t, 0, "vx_mm_s"), 0);
  EXPECT_GT(at(t, 2, "vx_mm_s"), 0);
  EXPECT_LT(at(t, 2, "vx_mm_s"), 500 * 1.2);
}

TEST_F(LedTrackCli, PaperFacingTheCameraIsWithinItsOwnApproximation) {
  const CsvTable t = run(0, "paper");
  ASSERT_EQ(t.rows(), static_cast<std::size_t>(kFrames));
  for (int f = 0; f < kFrames; ++f) {
    SCOPED_TRACE(f);
    if (f == kEmptyFrame) {
      EXPECT_EQ(at(t, f, "identified"), 0);
      continue;
    }
    EXPECT_EQ(at(t, f, "lights"), 5);
    const Eigen::Vector3d truth = pose_at(f, 0).translation_mm;
    // Facing the camera every pair is seen square-on: eq 2 gives the depth, within the centroids' error.
    EXPECT_NEAR(at(t, f, "range_mm"), truth.z(), 0.01 * truth.z());
    const Eigen::Vector3d got(at(t, f, "x_mm"), at(t, f, "y_mm"), at(t, f, "z_mm"));
    // Within 60 mm of the centre the linear angle law of eqs 3-4 costs under 10 % of the offset (the offset
    // here is under 60 mm and 40 mm down), so the error stays under 2 % of the range.
    EXPECT_LT((got - truth).norm(), 0.02 * truth.norm());
    EXPECT_TRUE(std::isnan(at(t, f, "yaw_deg")) && std::isnan(at(t, f, "reproj_px"))) << "paper has no attitude";
  }
}

TEST_F(LedTrackCli, JsonlOnStdoutWritesNullsForTheFramesWithoutAMarker) {
  run(0, "paper");
  const std::string dir = dir_ / "yaw0";
  const auto r = run_dualeye("ledtrack --calib '" + dir + "/camera.yml' --source '" + dir + "/%04d.png' --out -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> lines;
  std::istringstream out(r.out);
  for (std::string line; std::getline(out, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), static_cast<std::size_t>(kFrames));
  EXPECT_NE(lines[0].find("\"method\":\"paper\""), std::string::npos) << lines[0];
  EXPECT_NE(lines[kEmptyFrame].find("\"identified\":0,\"lights\":0,\"method\":\"paper\",\"x_mm\":null"),
            std::string::npos)
      << lines[kEmptyFrame];
}

}  // namespace
}  // namespace dualeye
