// `dualeye track` end to end on a rendered sequence, and every bad-input case of the contract through the binary:
// exit code and the one line that names the file, key or frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "dualeye/camera.hpp"
#include "dualeye/control.hpp"
#include "engine/stats/quantile.hpp"
#include "host/io/csv_table.hpp"
#include "host/io/sequence_writer.hpp"
#include "host/sim/renderer.hpp"
#include "support/test_support.hpp"

namespace dualeye {
namespace {

namespace fs = std::filesystem;
using test::run_dualeye;
using test::ScratchDir;

constexpr int kFrames = 40;

// The summary line a run that succeeded ends with on stderr, read back.
struct Summary {
  long frames = 0, detected = 0;
  double median_fitness = 0, median_frame_ms = 0;
};
std::optional<Summary> summary_of(const std::string& err) {
  static const std::regex line(
      R"(track: (\d+) frames, (\d+) detected, median fitness ([0-9.]+), median ([0-9.]+) ms per frame\n)");
  std::smatch m;
  if (!std::regex_search(err, m, line)) return std::nullopt;
  return Summary{std::stol(m[1]), std::stol(m[2]), std::stod(m[3]), std::stod(m[4])};
}

std::vector<double> column(const CsvTable& table, const std::string& name) {
  std::vector<double> out;
  for (std::size_t i = 0; i < table.rows(); ++i) out.push_back(table.at(i, table.column(name)));
  return out;
}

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
  ASSERT_TRUE(summary_of(r.err)) << "the summary goes to stderr: " << r.err;
  EXPECT_EQ(summary_of(r.err)->frames, 4);
}

// The summary line's numbers are the pose file's: its rows, its detected 1s, the medians of its fitness and
// frame_ms columns (to the line's decimals).
TEST_F(TrackCli, EndsWithASummaryLineThatMatchesThePoseFile) {
  const std::string out = tmp_ / "poses.csv";
  const auto r = run_dualeye(track() + " --frames 20 --out '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::optional<Summary> summary = summary_of(r.err);
  ASSERT_TRUE(summary) << r.err;
  const CsvTable poses(out);
  EXPECT_EQ(summary->frames, 20);
  EXPECT_EQ(summary->frames, static_cast<long>(poses.rows()));
  const std::vector<double> detected = column(poses, "detected");
  EXPECT_EQ(summary->detected, std::count(detected.begin(), detected.end(), 1.0));
  EXPECT_GT(summary->detected, 10) << "a sequence the tracker follows";
  EXPECT_NEAR(summary->median_fitness, stats::median(column(poses, "fitness")), 0.0005 + 1e-9);
  EXPECT_NEAR(summary->median_frame_ms, stats::median(column(poses, "frame_ms")), 0.05 + 1e-9);
  const std::size_t last_line = r.err.rfind('\n', r.err.size() - 2) + 1;  // r.err ends with the line's newline
  EXPECT_EQ(r.err.compare(last_line, 18, "track: 20 frames, "), 0) << "the last line: " << r.err;
}

// A video's frame times are its own: frame / its rate (12.5 fps here, not the 30 an image sequence defaults to,
// nor --fps, which is for image sequences).
TEST_F(TrackCli, TimeIsTheVideosFrameOverItsRate) {
  constexpr int kVideoFrames = 6;
  for (const char* side : {"left", "right"}) {
    cv::VideoWriter writer(tmp_ / (std::string(side) + ".avi"), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 12.5,
                           {640, 480});
    ASSERT_TRUE(writer.isOpened());
    for (int i = 0; i < kVideoFrames; ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "%s/%04d.png", side, i);
      writer.write(cv::imread(seq(name)));
    }
  }
  const std::string out = tmp_ / "poses.csv";
  const auto r = run_dualeye(track(seq("calib.yml"), seq("marker.yml"), tmp_ / "left.avi", tmp_ / "right.avi") +
                             " --fps 7 --out '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CsvTable poses(out);
  ASSERT_EQ(poses.rows(), static_cast<std::size_t>(kVideoFrames));
  for (std::size_t i = 0; i < poses.rows(); ++i) {
    EXPECT_EQ(poses.at(i, poses.column("frame")), static_cast<double>(i));
    EXPECT_NEAR(poses.at(i, poses.column("time_s")), i / 12.5, 1e-6) << "frame " << i;
  }
}

// A pipeline's times are the pipeline's own (the appsink's position, OpenCV's CAP_PROP_POS_MSEC, on the steady
// clock as servo stamps it: host/io/source_clock.hpp). A live source whose sink keeps only the newest buffer, as a
// camera's pipeline should: a frame's time is its buffer's running time, so the times step by whole frames of
// 80 ms (12.5 fps; more than one where the tracker was busy when the next came), but for the one correction the
// clock makes when a frame comes sooner after its own time than the first ones did (they waited in the sink while
// the tracker was built). Not frame / 30, nor the moments the frames were grabbed. A pipeline that is not live,
// into a sink that syncs and queues: the sink's position when each frame is taken, which only increases.
TEST_F(TrackCli, APipelinesTimesAreThePipelinesOwn) {
  constexpr double kPeriodS = 0.08;
  constexpr int kPipelineFrames = 10;
  const std::string caps = " ! video/x-raw,format=BGR,width=1280,height=480,framerate=25/2 ! ";
  const std::string live = "videotestsrc is-live=true" + caps + "appsink sync=false max-buffers=1 drop=true";
  const std::string synced = "videotestsrc" + caps + "appsink";
  for (const std::string& pipeline : {live, synced}) {
    SCOPED_TRACE(pipeline);
    const std::string out = tmp_ / "poses.csv";
    const auto r = run_dualeye("track --calib '" + seq("calib.yml") + "' --marker '" + seq("marker.yml") +
                               "' --sbs '" + pipeline + "' --frames " + std::to_string(kPipelineFrames) +
                               " --out '" + out + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::vector<double> t = column(CsvTable(out), "time_s");
    ASSERT_EQ(t.size(), static_cast<std::size_t>(kPipelineFrames));
    EXPECT_EQ(t[0], 0);
    int whole = 0;
    for (std::size_t i = 1; i < t.size(); ++i) {
      EXPECT_GT(t[i], t[i - 1]) << "frame " << i;
      const double frames = (t[i] - t[i - 1]) / kPeriodS;
      if (pipeline != live) continue;
      EXPECT_GE(std::round(frames), 1) << "frame " << i;
      EXPECT_NEAR(frames, std::round(frames), 0.015 / kPeriodS) << "frame " << i;
      whole += std::abs(frames - std::round(frames)) < 0.0005 / kPeriodS;
    }
    if (pipeline == live) {
      EXPECT_GE(whole, kPipelineFrames / 2) << "gaps of exactly whole frames";
    }
  }
}

// A still marker 650 mm ahead with R_H_marker = R_yaw * facing, rendered with fresh noise each frame.
void render_still(const std::string& dir, double yaw_deg, int frames) {
  const sim::Scene scene = sim::default_scene();
  const sim::StereoRenderer renderer(scene);
  const Eigen::Quaterniond facing = default_T_H_cam().rotation;
  const Eigen::Quaterniond R_H_marker(Eigen::AngleAxisd(yaw_deg * M_PI / 180, Eigen::Vector3d::UnitZ()) * facing);
  const Transform T_cam_marker = scene.rig.T_H_cam.inverse() * Transform{R_H_marker, Eigen::Vector3d(650, 0, 20)};
  SequenceWriter writer(dir, scene.rig, scene.marker);
  for (int i = 0; i < frames; ++i) {
    const sim::StereoFrame frame = renderer.render(T_cam_marker, 100 + i);
    writer.write(i, i / 30.0, T_cam_marker, frame.left, frame.right);
  }
  writer.finish();
}

// yaw, pitch, roll as track's CSV gives them (medians after the cold start), and the controller's yaw
// (axis_pose, as dock and servo compute it) of the same rows' poses.
struct Angles {
  double yaw = 0, pitch = 0, roll = 0, dock_yaw = 0;
};
Angles tracked_angles(const std::string& dir) {
  const std::string out = dir + "/poses.csv";
  const auto r = run_dualeye("track --calib '" + dir + "/calib.yml' --marker '" + dir + "/marker.yml' --left '" +
                             dir + "/left/%04d.png' --right '" + dir + "/right/%04d.png' --out '" + out + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const CsvTable poses(out);
  std::vector<double> yaw, pitch, roll, dock_yaw;
  for (std::size_t i = 10; i < poses.rows(); ++i) {
    const auto at = [&](const char* name) { return poses.at(i, poses.column(name)); };
    EXPECT_EQ(at("detected"), 1) << "frame " << i;
    yaw.push_back(at("yaw_deg"));
    pitch.push_back(at("pitch_deg"));
    roll.push_back(at("roll_deg"));
    const Transform T_cam_marker{Eigen::Quaterniond(at("qw"), at("qx"), at("qy"), at("qz")),
                                 Eigen::Vector3d(at("x_mm"), at("y_mm"), at("z_mm"))};
    dock_yaw.push_back(axis_pose(default_T_H_cam() * T_cam_marker, default_T_H_cam().rotation).yaw_deg);
  }
  return {stats::median(yaw), stats::median(pitch), stats::median(roll), stats::median(dock_yaw)};
}

// The columns' convention (docs/frames.md): a marker facing the cameras squarely is 0, 0, 0 (before issue 14:
// yaw 90, roll 90), and one turned +20 degrees about H's z is yaw +20, as dock and servo say it.
TEST_F(TrackCli, AnglesAreRelativeToFacingSquarelyAndAgreeWithDock) {
  for (const double yaw_deg : {0.0, 20.0}) {
    SCOPED_TRACE("yaw " + std::to_string(yaw_deg));
    const std::string dir = tmp_ / ("yaw" + std::to_string(static_cast<int>(yaw_deg)));
    render_still(dir, yaw_deg, 16);
    const Angles a = tracked_angles(dir);
    EXPECT_NEAR(a.yaw, yaw_deg, yaw_deg == 0 ? 1.0 : 1.5);
    EXPECT_NEAR(a.pitch, 0, 1.0);
    EXPECT_NEAR(a.roll, 0, 1.0);
    EXPECT_NEAR(a.dock_yaw, a.yaw, 0.01) << "track and dock agree on the same pose";
  }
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
  EXPECT_FALSE(summary_of(r.err)) << "no summary after a failure: " << r.err;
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
