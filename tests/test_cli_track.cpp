// `dualeye track` end to end on a rendered sequence, and every bad-input case of the contract through the binary:
// exit code and the one line that names the file, key or frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/stats/quantile.hpp"
#include "host/io/csv_table.hpp"
#include "support/test_support.hpp"

namespace dualeye {
namespace {

namespace fs = std::filesystem;
using test::run_dualeye;
using test::ScratchDir;

constexpr int kFrames = 40;

class TrackCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    seq_ = new ScratchDir("track-cli");
    const auto r = run_dualeye("render --scenario pool --frames " + std::to_string(kFrames) + " --out '" +
                               seq_->path().string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() { delete seq_; }

  static std::string seq(const std::string& name) { return *seq_ / name; }
  // The track command line over the shared sequence, with any of its files replaced.
  static std::string track(const std::string& calib = seq("calib.yml"), const std::string& marker = seq("marker.yml"),
                           const std::string& left = seq("left/%04d.png"),
                           const std::string& right = seq("right/%04d.png")) {
    return "track --calib '" + calib + "' --marker '" + marker + "' --left '" + left + "' --right '" + right + "'";
  }
  // A copy of the left and right frames, so a test can damage one without touching the shared sequence.
  static void copy_frames(const ScratchDir& dir, int count) {
    fs::create_directories(dir.path() / "left");
    fs::create_directories(dir.path() / "right");
    for (int i = 0; i < count; ++i)
      for (const char* side : {"left", "right"}) {
        char name[32];
        std::snprintf(name, sizeof name, "%s/%04d.png", side, i);
        fs::copy_file(seq(name), dir / name);
      }
  }

  ScratchDir tmp_{"track-case"};
  static ScratchDir* seq_;
};
ScratchDir* TrackCli::seq_ = nullptr;

TEST_F(TrackCli, TracksTheRenderedSequenceWithinTwoMillimetres) {
  const std::string out = tmp_ / "poses.csv";
  const auto r = run_dualeye(track() + " --out '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("frames"), std::string::npos) << "progress on stderr";

  const CsvTable poses(out), truth(seq("truth.csv"));
  ASSERT_EQ(poses.rows(), static_cast<std::size_t>(kFrames));
  std::vector<double> errors;
  for (std::size_t i = 15; i < poses.rows(); ++i) {  // cold start allowance: the contract's 15 frames
    Eigen::Vector3d d;
    for (int k = 0; k < 3; ++k) {
      const std::string col = std::string(1, "xyz"[k]) + "_mm";
      d[k] = poses.at(i, poses.column(col)) - truth.at(i, truth.column(col));
    }
    errors.push_back(d.norm());
    EXPECT_EQ(poses.at(i, poses.column("detected")), 1.0) << "frame " << i;
  }
  EXPECT_LE(stats::median(errors), 2.0);
}

TEST_F(TrackCli, WritesJsonlAndAnOverlayFolder) {
  const std::string out = tmp_ / "poses.jsonl", overlay = tmp_ / "overlay";
  const auto r = run_dualeye(track() + " --frames 3 --out '" + out + "' --overlay '" + overlay + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(out);
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) {
    ++lines;
    for (const char* key : {"\"frame\"", "\"fitness\"", "\"x_mm\"", "\"qw\"", "\"hx_mm\"", "\"frame_ms\""})
      EXPECT_NE(line.find(key), std::string::npos) << key << " in " << line;
  }
  EXPECT_EQ(lines, 3);
  const auto pngs = std::distance(fs::directory_iterator(overlay), fs::directory_iterator{});
  EXPECT_EQ(pngs, 3);
  const cv::Mat first = cv::imread((fs::path(overlay) / "0000.png").string());
  EXPECT_EQ(first.cols, 2 * 640) << "left and right side by side";
}

// --out - streams the same JSONL objects to stdout, one per frame, and nothing else goes there: the line for
// each frame names its frame, in order.
TEST_F(TrackCli, OutDashStreamsJsonlToStdout) {
  const auto r = run_dualeye(track() + " --frames 4 --out -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::stringstream lines(r.out);
  std::string line;
  int frame = 0;
  while (std::getline(lines, line)) {
    EXPECT_EQ(line.rfind("{\"frame\":" + std::to_string(frame) + ",", 0), 0u) << line;
    EXPECT_EQ(line.back(), '}');
    EXPECT_NE(line.find("\"hx_mm\""), std::string::npos);
    ++frame;
  }
  EXPECT_EQ(frame, 4);
}

struct BadCase {
  int exit_code;
  std::string names;  // what the message must mention
};

void expect_failure(const test::CommandResult& r, const BadCase& expected) {
  test::expect_failure(r, expected.exit_code, expected.names);
}

// Writes a calibration with OpenCV's own FileStorage, leaving out `skip` and overriding image_width.
void write_calibration(const std::string& path, const std::string& skip, int width) {
  cv::FileStorage fs(path, cv::FileStorage::WRITE);
  const cv::Mat K = (cv::Mat_<double>(3, 3) << 700, 0, 319.5, 0, 700, 239.5, 0, 0, 1);
  const cv::Mat D = cv::Mat::zeros(1, 5, CV_64F), R = cv::Mat::eye(3, 3, CV_64F);
  const cv::Mat T = (cv::Mat_<double>(3, 1) << -150, 0, 0);
  for (auto [key, m] : {std::pair{"M1", K}, {"D1", D}, {"M2", K}, {"D2", D}, {"R", R}, {"T", T}})
    if (skip != key) fs << key << m;
  fs << "image_width" << width << "image_height" << 480;
}

TEST_F(TrackCli, MissingCalibrationKeyIsExit2NamingTheKey) {
  const std::string calib = tmp_ / "calib.yml";
  write_calibration(calib, "M2", 640);
  expect_failure(run_dualeye(track(calib) + " --out '" + tmp_ / "p.csv'"), {2, "M2"});
}

TEST_F(TrackCli, MalformedCalibrationIsExit2NamingTheFile) {
  const std::string calib = tmp_ / "broken.yml";
  test::write_text(calib, "%YAML:1.0\nM1: [this is: not { a matrix\n");
  expect_failure(run_dualeye(track(calib) + " --out '" + tmp_ / "p.csv'"), {2, "broken.yml"});
}

TEST_F(TrackCli, CalibrationImageSizeThatDoesNotMatchTheFramesIsExit2) {
  const std::string calib = tmp_ / "calib800.yml";
  write_calibration(calib, "", 800);
  expect_failure(run_dualeye(track(calib) + " --out '" + tmp_ / "p.csv'"), {2, "calib800.yml"});
}

TEST_F(TrackCli, MarkerWithoutSpheresIsExit2NamingTheKey) {
  const std::string marker = tmp_ / "marker.yml";
  test::write_text(marker, "name: empty\n");
  expect_failure(run_dualeye(track(seq("calib.yml"), marker) + " --out '" + tmp_ / "p.csv'"), {2, "spheres"});
}

TEST_F(TrackCli, UnknownConfigKeyIsExit2NamingTheKey) {
  const std::string config = tmp_ / "cfg.yml";
  test::write_text(config, "ga: {populaton: 80}\n");
  expect_failure(run_dualeye(track() + " --config '" + config + "' --out '" + tmp_ / "p.csv'"), {2, "populaton"});
}

TEST_F(TrackCli, OutOfRangeConfigValueIsExit2NamingTheKey) {
  const std::string config = tmp_ / "cfg.yml";
  test::write_text(config, "ga: {selection_rate: 1.5}\n");
  expect_failure(run_dualeye(track() + " --config '" + config + "' --out '" + tmp_ / "p.csv'"),
                 {2, "selection_rate"});
}

TEST_F(TrackCli, UnknownBackendIsExit2) {
  expect_failure(run_dualeye(track() + " --backend warp-drive --out '" + tmp_ / "p.csv'"), {2, "warp-drive"});
}

TEST_F(TrackCli, SourceThatDoesNotOpenIsExit3NamingIt) {
  const std::string missing = "/nonexistent/left/%04d.png";
  expect_failure(run_dualeye(track(seq("calib.yml"), seq("marker.yml"), missing) + " --out '" + tmp_ / "p.csv'"),
                 {3, missing});
}

TEST_F(TrackCli, UnreadableFrameIsExit3AndTheRowsBeforeStayValid) {
  copy_frames(tmp_, 8);
  test::write_text(tmp_ / "right/0005.png", "not a png");
  const std::string out = tmp_ / "p.csv";
  const auto r = run_dualeye(track(seq("calib.yml"), seq("marker.yml"), tmp_ / "left/%04d.png",
                                   tmp_ / "right/%04d.png") +
                             " --out '" + out + "'");
  expect_failure(r, {3, "frame 5"});
  const CsvTable rows(out);  // parses, header and all: the file is valid
  EXPECT_EQ(rows.rows(), 5u);
}

TEST_F(TrackCli, LeftAndRightSizesThatDifferAreExit3) {
  copy_frames(tmp_, 3);
  for (int i = 0; i < 3; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "right/%04d.png", i);
    cv::Mat m = cv::imread(tmp_ / name), small;
    cv::resize(m, small, cv::Size(320, 240));
    cv::imwrite(tmp_ / name, small);
  }
  expect_failure(run_dualeye(track(seq("calib.yml"), seq("marker.yml"), tmp_ / "left/%04d.png",
                                   tmp_ / "right/%04d.png") +
                             " --out '" + tmp_ / "p.csv'"),
                 {3, "320x240"});
}

TEST_F(TrackCli, UnknownOutputFormatIsExit2) {
  expect_failure(run_dualeye(track() + " --out '" + tmp_ / "poses.txt'"), {2, "poses.txt"});
}

TEST(Cli, NoSubcommandIsExit2AndHelpIsExit0) {
  EXPECT_EQ(run_dualeye("").exit_code, 2);
  const auto help = run_dualeye("track --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--calib"), std::string::npos);
}

}  // namespace
}  // namespace dualeye
