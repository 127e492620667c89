// `dualeye servo` end to end through the binary on a rendered stereo sequence played as two live cameras at
// 30 fps: its logs, the replay of a recorded run row for row, the pose over MAVLink against the rendered truth,
// MANUAL_CONTROL from the shipped driver plug-in against the commands logged, the fail-safes a plug-in can cause,
// and the bad inputs of the contract. (The closed loop through a live stream is test_cli_servo_hil.)
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>
#include <vector>

#include <Eigen/Geometry>

#include "dualeye/camera.hpp"
#include "engine/stats/quantile.hpp"
#include "host/io/csv_table.hpp"
#include "host/mavlink/frame.hpp"
#include "host/mavlink/messages.hpp"
#include "host/net/udp_socket.hpp"
#include "support/run_rows.hpp"
#include "support/test_support.hpp"

namespace dualeye {
namespace {

namespace fs = std::filesystem;
using test::run_dualeye;
using test::ScratchDir;

constexpr int kFrames = 45;

using Row = test::RunRow;
using test::read_run_rows;

// Every datagram that reaches a loopback port while the receiver lives.
class Listener {
 public:
  Listener() : thread_([this] {
    while (!stop_) {
      if (auto d = socket_.receive(std::chrono::milliseconds(50))) {
        const std::lock_guard<std::mutex> guard(lock_);
        datagrams_.push_back(std::move(*d));
      }
    }
  }) {}
  ~Listener() {
    stop_ = true;
    thread_.join();
  }
  std::uint16_t port() const { return socket_.port(); }
  std::vector<std::vector<std::uint8_t>> take() {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the last datagrams in flight
    const std::lock_guard<std::mutex> guard(lock_);
    return datagrams_;
  }

 private:
  net::UdpReceiver socket_;
  std::atomic<bool> stop_{false};
  std::mutex lock_;
  std::vector<std::vector<std::uint8_t>> datagrams_;
  std::thread thread_;
};

class ServoCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    seq_ = new ScratchDir("servo-cli");
    const auto r = run_dualeye("render --scenario pool --frames " + std::to_string(kFrames) + " --out '" +
                               seq_->path().string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() { delete seq_; }
  static std::string seq(const std::string& name) { return *seq_ / name; }

  // servo over the shared sequence as two cameras, into `out`, with `extra` options.
  static test::CommandResult servo(const std::string& out, const std::string& extra) {
    return run_dualeye("servo --calib '" + seq("calib.yml") + "' --marker '" + seq("marker.yml") + "' --left '" +
                           seq("left/%04d.png") + "' --right '" + seq("right/%04d.png") + "' --out '" + out + "' " +
                           extra,
                       120);
  }
  ScratchDir tmp_{"servo-case"};
  static ScratchDir* seq_;
};
ScratchDir* ServoCli::seq_ = nullptr;

// The logs of a run on the sequence: one row per pair, the marker found, the end a neutral row that says why,
// and the summary line's numbers equal to summary.json's.
TEST_F(ServoCli, ARunOnTwoCamerasLogsEveryPairAndEndsNeutral) {
  const auto r = servo(tmp_ / "run", "--dry-run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("servo: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ended: source ended"), std::string::npos) << r.out;
  const std::vector<Row> rows = read_run_rows(tmp_ / "run/run.csv");
  ASSERT_GE(rows.size(), 5u);
  int detected = 0;
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
    EXPECT_EQ(rows[i].at("fresh"), "1");
    detected += rows[i].at("detected") == "1";
  }
  EXPECT_GE(detected, static_cast<int>(rows.size()) / 2);
  const Row& last = rows.back();
  EXPECT_EQ(last.at("fresh"), "0");
  EXPECT_EQ(last.at("state"), "failsafe");
  EXPECT_EQ(last.at("event"), "source ended");
  EXPECT_TRUE(test::all_neutral(last));
  const std::string summary = test::read_text(tmp_ / "run/summary.json");
  EXPECT_NE(summary.find("\"frames\": " + std::to_string(rows.size() - 1) + ","), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"end\": \"source ended\""), std::string::npos);
  EXPECT_TRUE(fs::file_size(tmp_ / "run/report.png") > 10000);
}

// Before the marker has been seen once, every command is neutral, whatever the strategy wants (a search sweep).
TEST_F(ServoCli, NeutralUntilTheFirstValidPose) {
  const std::string config = tmp_ / "blind.yml";
  test::write_text(config, "fitness: {detect_threshold: 1.0}\n");  // nothing ever reaches a perfect match
  const auto r = servo(tmp_ / "blind", "--dry-run --config '" + config + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<Row> rows = read_run_rows(tmp_ / "blind/run.csv");
  ASSERT_GE(rows.size(), 3u);
  for (const Row& row : rows) {
    EXPECT_EQ(row.at("detected"), "0");
    EXPECT_TRUE(test::all_neutral(row)) << row.at("frame");
  }
  EXPECT_NE(rows.front().at("event").find("neutral until the first valid pose"), std::string::npos);
}

// A recorded run replayed: the same frames, times and seed give the same states, commands and generations, row
// for row (the wall-clock columns aside).
TEST_F(ServoCli, AReplayedRunGivesTheSameCommandsRowForRow) {
  const auto recorded = servo(tmp_ / "live", "--dry-run --record");
  ASSERT_EQ(recorded.exit_code, 0) << recorded.err;
  const auto replayed = run_dualeye("servo --calib '" + seq("calib.yml") + "' --marker '" + seq("marker.yml") +
                                        "' --replay '" + tmp_ / "live" + "' --out '" + tmp_ / "again" + "' --dry-run",
                                    120);
  ASSERT_EQ(replayed.exit_code, 0) << replayed.err;
  const std::vector<Row> a = read_run_rows(tmp_ / "live/run.csv"), b = read_run_rows(tmp_ / "again/run.csv");
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GE(a.size(), 5u);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (const auto& [name, value] : a[i]) {
      if (name == "track_ms" || name == "frame_ms" || name == "latency_ms") continue;
      EXPECT_EQ(value, b[i].at(name)) << "row " << i << ", column " << name;
    }
  // And a replay cannot write over the recording it reads.
  test::expect_failure(run_dualeye("servo --calib '" + seq("calib.yml") + "' --marker '" + seq("marker.yml") +
                                   "' --replay '" + tmp_ / "live" + "' --out '" + tmp_ / "live" + "'"),
                       2, "--out");
}

// The truth as ArduSub should get it, written from the frames' definitions: the marker in H through the default
// mount, the dock frame D = the marker facing squarely, the vehicle's origin in D in metres.
Eigen::Vector3d vehicle_in_dock_m(const Eigen::Vector3d& t_cam_mm, const Eigen::Quaterniond& q_cam) {
  const Transform T_H_cam = default_T_H_cam();
  const Eigen::Matrix3d R_H_marker = T_H_cam.rotation.toRotationMatrix() * q_cam.toRotationMatrix();
  const Eigen::Vector3d t_H_marker = T_H_cam.rotation * t_cam_mm + T_H_cam.translation_mm;
  const Eigen::Matrix3d R_D_marker = T_H_cam.rotation.toRotationMatrix();  // facing: lies like the camera
  return R_D_marker * (-(R_H_marker.transpose() * t_H_marker)) / 1000.0;
}

// VISION_POSITION_ESTIMATE over UDP: every packet decodes with its CRC, the sequence runs on, a heartbeat comes
// first, and the positions are the rendered truth's in D within the tracker's accuracy (a few mm).
TEST_F(ServoCli, MavlinkCarriesTheTruePoseInTheDockFrame) {
  Listener listener;
  const auto r = servo(tmp_ / "mav", "--dry-run --mavlink 127.0.0.1:" + std::to_string(listener.port()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto datagrams = listener.take();
  ASSERT_FALSE(datagrams.empty());
  const CsvTable truth(seq("truth.csv"));
  const std::vector<Row> rows = read_run_rows(tmp_ / "mav/run.csv");
  int previous = -1, heartbeats = 0;
  std::vector<mavlink::VisionPositionEstimate> poses;
  for (const auto& d : datagrams) {
    std::string why;
    const auto frame = mavlink::decode(d, &why);
    ASSERT_TRUE(frame) << why;
    if (previous >= 0) {
      EXPECT_EQ(frame->sequence, (previous + 1) % 256);
    }
    previous = frame->sequence;
    EXPECT_EQ(frame->system_id, 1);
    EXPECT_EQ(frame->component_id, 197);
    if (frame->msgid == mavlink::Heartbeat::kId) ++heartbeats;
    if (frame->msgid == mavlink::VisionPositionEstimate::kId)
      poses.push_back(mavlink::VisionPositionEstimate::parse(frame->payload));
  }
  EXPECT_EQ(mavlink::decode(datagrams.front())->msgid, mavlink::Heartbeat::kId);
  EXPECT_GE(heartbeats, 1);
  // One position per detected row, in order; the row's time gives the frame (files play from frame 0 at 30 fps).
  std::vector<double> errors_mm;
  std::size_t next = 0;
  for (const Row& row : rows) {
    if (row.at("detected") != "1") continue;
    ASSERT_LT(next, poses.size());
    const auto& p = poses[next++];
    const auto k = static_cast<std::size_t>(std::lround(std::stod(row.at("time_s")) * 30));
    ASSERT_LT(k, truth.rows());
    const Eigen::Vector3d t(truth.at(k, truth.column("x_mm")), truth.at(k, truth.column("y_mm")),
                            truth.at(k, truth.column("z_mm")));
    const Eigen::Quaterniond q(truth.at(k, truth.column("qw")), truth.at(k, truth.column("qx")),
                               truth.at(k, truth.column("qy")), truth.at(k, truth.column("qz")));
    errors_mm.push_back(1000 * (Eigen::Vector3d(p.x, p.y, p.z) - vehicle_in_dock_m(t, q)).norm());
  }
  EXPECT_EQ(next, poses.size());
  ASSERT_GE(errors_mm.size(), 5u);
  EXPECT_LT(stats::median(errors_mm), 5.0);
}

// The shipped MANUAL_CONTROL driver plug-in: one packet per command, its axes the logged efforts x 1000 (z as
// ArduSub's throttle, 500 neutral, above 500 up), neutral at the end.
TEST_F(ServoCli, TheMavlinkDriverSendsTheLoggedEffortsAsManualControl) {
  Listener listener;
  const std::string config = tmp_ / "mav-driver.yml";
  test::write_text(config, std::string("control:\n  driver:\n    path: '") + DUALEYE_MAVLINK_DRIVER +
                               "'\n    params: 'endpoint=127.0.0.1:" + std::to_string(listener.port()) + "'\n");
  const auto r = servo(tmp_ / "drv", "--config '" + config + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<mavlink::ManualControl> commands;
  for (const auto& d : listener.take()) {
    const auto frame = mavlink::decode(d);
    ASSERT_TRUE(frame);
    if (frame->msgid == mavlink::ManualControl::kId) commands.push_back(mavlink::ManualControl::parse(frame->payload));
  }
  const std::vector<Row> rows = read_run_rows(tmp_ / "drv/run.csv");
  // One neutral command at start, then one per row.
  ASSERT_EQ(commands.size(), rows.size() + 1);
  EXPECT_EQ(commands.front().z, 500);
  EXPECT_EQ(commands.front().x, 0);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const mavlink::ManualControl& c = commands[i + 1];
    EXPECT_NEAR(c.x, 1000 * std::stod(rows[i].at("effort_x")), 1.0) << i;
    EXPECT_NEAR(c.y, 1000 * std::stod(rows[i].at("effort_y")), 1.0) << i;
    EXPECT_NEAR(c.z, 500 - 500 * std::stod(rows[i].at("effort_z")), 1.0) << i;
    EXPECT_NEAR(c.r, 1000 * std::stod(rows[i].at("effort_yaw")), 1.0) << i;
  }
  EXPECT_EQ(commands.back().z, 500);
  EXPECT_EQ(commands.back().r, 0);
}

// The pose as JSON lines on stdout, one per pair, with the contract's pose fields and the loop's own.
TEST_F(ServoCli, JsonLinesOnStdout) {
  const auto r = servo(tmp_ / "json", "--dry-run --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::stringstream lines(r.out);
  int count = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.empty()) continue;
    ++count;
    EXPECT_EQ(line.front(), '{');
    EXPECT_EQ(line.back(), '}');
    for (const char* key : {"\"frame\":", "\"x_mm\":", "\"fitness\":", "\"state\":", "\"volts\":", "\"latency_ms\":"})
      EXPECT_NE(line.find(key), std::string::npos) << key << " in " << line;
  }
  // One line per pair: run.csv's fresh rows. Its other rows are the stop's and, on a loaded machine where a pair
  // comes late, the watchdog's; neither has a pose (a CI run had 19 lines against 20 rows less the stop's).
  int pairs = 0;
  for (const auto& row : read_run_rows(tmp_ / "json/run.csv")) pairs += std::stod(row.at("fresh")) != 0;
  EXPECT_EQ(count, pairs);
  EXPECT_GT(pairs, 0);
  EXPECT_NE(r.err.find("servo: "), std::string::npos) << "the summary line moves to stderr";
}

// A controller that returns NaN and a driver that fails: neutral from that row on, the reason in run.csv's event,
// the run goes on to its end (exit 0) with the fault in summary.json.
TEST_F(ServoCli, APluginFaultLatchesNeutralWithItsReason) {
  const std::string nan_config = tmp_ / "nan.yml";
  test::write_text(nan_config, "control:\n  law: plugin\n  plugin:\n    path: '" DUALEYE_EXAMPLE_CONTROLLER
                               "'\n    params: nan\n");
  const std::string fail_config = tmp_ / "fail.yml";
  test::write_text(fail_config, "control:\n  driver:\n    path: '" DUALEYE_EXAMPLE_DRIVER "'\n    params: fail=5\n");
  for (const auto& [config, reason] : {std::pair{nan_config, std::string("non-finite voltage")},
                                       std::pair{fail_config, std::string("dualeye_driver_send_v2 returned 5")}}) {
    const std::string out = tmp_ / fs::path(config).stem().string();
    const auto r = servo(out, "--config '" + config + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::vector<Row> rows = read_run_rows(out + "/run.csv");
    bool faulted = false;
    for (const Row& row : rows) {
      if (!faulted && row.at("event").find(reason) != std::string::npos) faulted = true;
      if (faulted) {
        EXPECT_EQ(row.at("state"), "failsafe");
        EXPECT_TRUE(test::all_neutral(row)) << row.at("frame");
      }
    }
    EXPECT_TRUE(faulted) << reason;
    EXPECT_NE(test::read_text(out + "/summary.json").find(reason), std::string::npos);
  }
}

// A frame that cannot be decoded mid-run (a camera that fails): the neutral row says why, the logs are written,
// and the run ends with the contract's exit code and one line.
TEST_F(ServoCli, ASourceThatFailsMidRunEndsNeutralWithExit3) {
  for (const char* side : {"left", "right"}) {
    fs::create_directories(tmp_.path() / "broken" / side);
    for (int i = 0; i < 20; ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "%s/%04d.png", side, i);
      fs::copy_file(seq(name), tmp_.path() / "broken" / name);
    }
  }
  test::write_text(tmp_ / "broken/left/0012.png", "not a png");
  const auto r = run_dualeye("servo --calib '" + seq("calib.yml") + "' --marker '" + seq("marker.yml") + "' --left '" +
                                 tmp_ / "broken/left/%04d.png" + "' --right '" + tmp_ / "broken/right/%04d.png" +
                                 "' --out '" + tmp_ / "out" + "' --dry-run",
                             120);
  test::expect_failure(r, 3, "0012.png");
  const std::vector<Row> rows = read_run_rows(tmp_ / "out/run.csv");
  ASSERT_FALSE(rows.empty());
  EXPECT_NE(rows.back().at("event").find("source failed"), std::string::npos) << rows.back().at("event");
  EXPECT_TRUE(test::all_neutral(rows.back()));
  EXPECT_TRUE(fs::exists(tmp_ / "out/summary.json"));
}

// Two live GStreamer cameras that stop after a second (as an unplugged device does): a camera does not end, so
// this is an input error, exit 3 with one line, after the neutral row that says so.
TEST_F(ServoCli, ACameraStreamThatEndsIsAnInputError) {
  const std::string camera =
      "videotestsrc is-live=true num-buffers=30 ! video/x-raw,format=BGR,width=640,height=480,framerate=30/1 ! "
      "appsink";
  const auto r = run_dualeye("servo --calib '" + seq("calib.yml") + "' --marker '" + seq("marker.yml") + "' --left '" +
                                 camera + "' --right '" + camera + "' --out '" + tmp_ / "cams" + "' --dry-run",
                             60);
  test::expect_failure(r, 3, "the live stream ended");
  const std::vector<Row> rows = read_run_rows(tmp_ / "cams/run.csv");
  ASSERT_GE(rows.size(), 2u);
  EXPECT_NE(rows.back().at("event").find("source ended: "), std::string::npos) << rows.back().at("event");
  EXPECT_TRUE(test::all_neutral(rows.back()));
}

// What a user can get wrong before the loop starts: one line, exit 2 for usage and config, 3 for input.
TEST_F(ServoCli, BadInputsGetOneLineAndTheContractsExitCode) {
  const std::string base = "servo --calib '" + seq("calib.yml") + "' --marker '" + seq("marker.yml") + "' --out '" +
                           tmp_ / "bad" + "' ";
  const std::string cams = "--left '" + seq("left/%04d.png") + "' --right '" + seq("right/%04d.png") + "' ";
  test::expect_failure(run_dualeye(base), 2, "--left");
  test::expect_failure(run_dualeye(base + "--left '" + seq("left/%04d.png") + "'"), 2, "--right");
  test::expect_failure(run_dualeye(base + cams + "--sbs x.avi"), 2, "--sbs");
  test::expect_failure(run_dualeye(base + "--left /nonexistent/%04d.png --right /nonexistent/%04d.png"), 3,
                       "/nonexistent");
  test::expect_failure(run_dualeye(base + cams + "--mavlink 127.0.0.1:99999"), 2, "--mavlink");
  test::expect_failure(run_dualeye(base + cams + "--json nowhere"), 2, "--json");
  const std::string endpoint = tmp_ / "endpoint.yml";
  test::write_text(endpoint, "servo:\n  mavlink:\n    endpoint: 'host.invalid:14550'\n");
  test::expect_failure(run_dualeye(base + cams + "--config '" + endpoint + "'"), 2, "servo.mavlink.endpoint");
  const std::string driver = tmp_ / "driver.yml";
  test::write_text(driver, "control:\n  driver:\n    path: /nonexistent/driver.so\n");
  test::expect_failure(run_dualeye(base + cams + "--config '" + driver + "'"), 2, "control.driver.path");
  const std::string watchdog = tmp_ / "watchdog.yml";
  test::write_text(watchdog, "servo: {watchdog_ms: 0}\n");
  test::expect_failure(run_dualeye(base + cams + "--config '" + watchdog + "'"), 2, "servo.watchdog_ms");
  test::expect_failure(run_dualeye(base + "--replay '" + tmp_ / "no-recording" + "'"), 3, "no-recording");
}

}  // namespace
}  // namespace dualeye
