// `dualeye render` through the binary: the sequence on disk in the layout `track` reads, and its failures as the
// contract's one line and exit code.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "dualeye/marker.hpp"
#include "host/files/marker_file.hpp"
#include "support/test_support.hpp"

namespace dualeye {
namespace {

using test::expect_failure;
using test::run_dualeye;
using test::ScratchDir;

TEST(RenderCli, WritesFramesCalibrationMarkerAndTruth) {
  const ScratchDir dir("render-cli");
  const std::string out = dir / "seq";
  const auto r = run_dualeye("render --scenario pool --frames 3 --out '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* side : {"left", "right"})
    for (int f = 0; f < 3; ++f) {
      char name[32];
      std::snprintf(name, sizeof name, "%s/%04d.png", side, f);
      const cv::Mat image = cv::imread(out + "/" + name);
      ASSERT_FALSE(image.empty()) << name;
      EXPECT_EQ(image.size(), cv::Size(640, 480)) << name;
    }
  EXPECT_FALSE(std::filesystem::exists(out + "/left/0003.png"));
  EXPECT_TRUE(std::filesystem::exists(out + "/calib.yml"));
  EXPECT_TRUE(std::filesystem::exists(out + "/marker.yml"));

  const std::string truth = test::read_text(out + "/truth.csv");
  const std::string header = "frame,time_s,x_mm,y_mm,z_mm,qw,qx,qy,qz\n";
  ASSERT_EQ(truth.substr(0, header.size()), header);
  int frame = -1;
  double time_s, x, y, z, qw, qx, qy, qz;
  const char* row = truth.c_str() + header.size();
  for (int f = 0; f < 3; ++f) {
    ASSERT_EQ(std::sscanf(row, "%d,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &frame, &time_s, &x, &y, &z, &qw, &qx, &qy, &qz),
              9);
    EXPECT_EQ(frame, f);
    EXPECT_NEAR(time_s, f / 30.0, 1e-6);
    EXPECT_GE(qw, 0);
    EXPECT_NEAR(std::sqrt(qw * qw + qx * qx + qy * qy + qz * qz), 1.0, 1e-5);
    EXPECT_NEAR(z, 650, 40);
    row = std::strchr(row, '\n') + 1;
  }
  EXPECT_EQ(*row, '\0');
}

// The active marker's sequence carries the classes its LEDs are seen in, so `track` on it needs no other file.
TEST(RenderCli, TheActiveMarkersFileCarriesTheActiveClasses) {
  const ScratchDir dir("render-cli-active");
  const auto r = run_dualeye("render --scenario active-dark --frames 1 --out '" + (dir / "seq") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Marker marker = load_marker(dir / "seq/marker.yml");
  const std::vector<HueClass> expected = active_hue_classes();
  ASSERT_EQ(marker.classes.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(marker.classes[k].name, expected[k].name);
    EXPECT_EQ(marker.classes[k].sat_min, expected[k].sat_min);
    EXPECT_EQ(marker.classes[k].val_min, expected[k].val_min);
  }
}

TEST(RenderCli, AnUnknownScenarioIsAUsageErrorListingTheKnownOnes) {
  const ScratchDir dir("render-cli-scenario");
  const auto r = run_dualeye("render --scenario lake --out '" + (dir / "seq") + "'");
  expect_failure(r, 2, "unknown scenario 'lake'");
  EXPECT_NE(r.err.find("wide-lens"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "seq"));
}

// The realism knobs change the frames, not the layout: every knob at once still writes the sequence.
TEST(RenderCli, RealismAllWritesTheFramesAndChangesThem) {
  const ScratchDir dir("render-cli-realism");
  const auto plain = run_dualeye("render --frames 2 --out '" + (dir / "plain") + "'");
  const auto harsh = run_dualeye("render --realism all --frames 2 --out '" + (dir / "harsh") + "'");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  ASSERT_EQ(harsh.exit_code, 0) << harsh.err;
  for (const char* name : {"left/0000.png", "left/0001.png", "right/0000.png", "right/0001.png"}) {
    const cv::Mat a = cv::imread(dir / "plain/" + name), b = cv::imread(dir / "harsh/" + name);
    ASSERT_FALSE(b.empty()) << name;
    ASSERT_EQ(b.size(), a.size()) << name;
    EXPECT_GT(cv::norm(a, b, cv::NORM_INF), 0) << name;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "harsh/left/0002.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "harsh/truth.csv"));
}

TEST(RenderCli, AnUnknownRealismKnobIsAUsageErrorListingTheKnownOnes) {
  const ScratchDir dir("render-cli-realism-bad");
  const auto r = run_dualeye("render --realism blur,nope --frames 1 --out '" + (dir / "seq") + "'");
  expect_failure(r, 2, "'nope'");
  EXPECT_NE(r.err.find("dark-limbs"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "seq"));
}

TEST(RenderCli, ListNamesTheScenariosTheRealismKnobsAndTheLedConditions) {
  const auto r = run_dualeye("render --list");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"pool", "harsh-occluded", "dark-limbs", "highlights", "one-sample", "rods", "led-pool",
                           "led-high-exposure"})
    EXPECT_NE(r.out.find(name), std::string::npos) << name;
}

TEST(RenderCli, AnUnwritablePlaceIsAnInputErrorNamingIt) {
  const ScratchDir dir("render-cli-blocked");
  test::write_text(dir / "file", "not a folder");
  const std::string out = dir / "file/seq";
  expect_failure(run_dualeye("render --scenario pool --frames 1 --out '" + out + "'"), 3, out);
}

// One folder per LED condition with its 800x600 frames and a truth row per frame: frame 0 has the marker at 2.5 m
// straight ahead with every light seen.
TEST(RenderCli, LedWritesEachConditionsFramesAndTruth) {
  const ScratchDir dir("render-cli-led");
  const auto r = run_dualeye("render --led led-pool,led-surface --frames 2 --out '" + (dir / "seq") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* condition : {"led-pool", "led-surface"}) {
    const std::string folder = dir / "seq/" + condition;
    for (const char* name : {"/frame_0000.png", "/frame_0001.png"}) {
      const cv::Mat image = cv::imread(folder + name);
      ASSERT_FALSE(image.empty()) << condition << name;
      EXPECT_EQ(image.size(), cv::Size(800, 600)) << condition << name;
    }
    EXPECT_FALSE(std::filesystem::exists(folder + "/frame_0002.png"));
    const std::string truth = test::read_text(folder + "/truth.csv");
    std::string header = "frame,time_s,marker_in_view,marker_complete,lights_in_view,lights_on,x_mm,y_mm,z_mm,qw,qx,qy,"
                         "qz,camera_pan_deg";
    for (const char* led : {"A", "B", "C", "D", "E"})
      header += std::string(",") + led + "_u_px," + led + "_v_px," + led + "_seen";
    ASSERT_EQ(truth.substr(0, header.size() + 1), header + "\n") << condition;
    int frame = -1, in_view, complete, lights, on;
    double time_s, x, y, z;
    const char* row = truth.c_str() + header.size() + 1;
    for (int f = 0; f < 2; ++f) {
      ASSERT_EQ(std::sscanf(row, "%d,%lf,%d,%d,%d,%d,%lf,%lf,%lf", &frame, &time_s, &in_view, &complete, &lights, &on,
                            &x, &y, &z),
                9);
      EXPECT_EQ(frame, f);
      EXPECT_NEAR(time_s, f / 25.0, 1e-6);
      EXPECT_EQ(lights, 5);
      EXPECT_EQ(in_view + complete + on, 3);
      EXPECT_NEAR(z, 2500, 20);
      row = std::strchr(row, '\n') + 1;
    }
    EXPECT_EQ(*row, '\0');
  }
}

// The folder holds what `ledtrack` needs beside the frames: its calibration and marker are the ones the frames
// were rendered with, so pnp finds frame 0's marker where the truth has it (2.5 m ahead) within 2 % of range.
TEST(RenderCli, LedFoldersCalibrationAndMarkerAreWhatLedtrackReads) {
  const ScratchDir dir("render-cli-led-track");
  ASSERT_EQ(run_dualeye("render --led led-pool --frames 2 --out '" + (dir / "seq") + "'").exit_code, 0);
  const std::string folder = dir / "seq/led-pool";
  test::write_text(folder + "/pnp.yml", "led:\n  method: pnp\n");
  const auto r = run_dualeye("ledtrack --calib '" + folder + "/calib.yml' --marker '" + folder + "/leds.yml' --config '" +
                             folder + "/pnp.yml' --source '" + folder + "/frame_%04d.png' --fps 25 --out '" + folder +
                             "/poses.csv'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string poses = test::read_text(folder + "/poses.csv");
  const char* row = std::strchr(poses.c_str(), '\n') + 1;  // frame 0, after the header
  int frame = -1, identified = 0, lights = 0;
  double time_s, x, y, z;
  ASSERT_EQ(std::sscanf(row, "%d,%lf,%d,%d,pnp,%lf,%lf,%lf", &frame, &time_s, &identified, &lights, &x, &y, &z), 7)
      << row;
  EXPECT_EQ(identified, 1);
  EXPECT_EQ(lights, 5);
  const std::string truth = test::read_text(folder + "/truth.csv");
  const char* truth_row = std::strchr(truth.c_str(), '\n') + 1;
  double tx, ty, tz;
  int ints[5];
  ASSERT_EQ(std::sscanf(truth_row, "%d,%lf,%d,%d,%d,%d,%lf,%lf,%lf", &ints[0], &time_s, &ints[1], &ints[2], &ints[3],
                        &ints[4], &tx, &ty, &tz),
            9);
  EXPECT_LT(std::hypot(x - tx, y - ty, z - tz), 0.02 * std::hypot(tx, ty, tz));
}

TEST(RenderCli, AnUnknownLedConditionIsAUsageErrorListingTheKnownOnes) {
  const ScratchDir dir("render-cli-led-bad");
  const auto r = run_dualeye("render --led led-pool,led-lake --frames 1 --out '" + (dir / "seq") + "'");
  expect_failure(r, 2, "'led-lake'");
  EXPECT_NE(r.err.find("led-low-exposure"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "seq"));
}

TEST(RenderCli, LedTakesNoStereoOption) {
  const ScratchDir dir("render-cli-led-stereo");
  for (const char* option : {"--scenario pool", "--renderer sim", "--realism blur"})
    expect_failure(run_dualeye(std::string("render --led led-pool ") + option + " --out '" + (dir / "seq") + "'"), 2,
                   "--led");
  expect_failure(run_dualeye("render --led led-pool"), 2, "--out");
  EXPECT_FALSE(std::filesystem::exists(dir / "seq"));
}

}  // namespace
}  // namespace dualeye
