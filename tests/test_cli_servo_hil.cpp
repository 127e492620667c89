// `dualeye servo` end to end against `dualeye hil`, the simulator playing the vehicle in its own process: the two
// cameras come in as live RTP streams at 30 fps, the commands go out through the real dualeye_udp_driver.so, and
// the truth is hil's (truth.csv, summary.json). Nothing inside servo is simulated. Checks: it docks; a stalled
// source puts the thrusters at neutral within servo.watchdog_ms and one frame, latched or, with
// servo.recover_after_s, recovered; SIGTERM sends neutral before exit 0. (The ten-seed sweeps that docs/servo.md
// reports are scripts/hil-sweep.sh.)
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "host/io/csv_table.hpp"
#include "host/net/udp_socket.hpp"
#include "support/background_process.hpp"
#include "support/run_rows.hpp"
#include "support/test_support.hpp"

namespace dualeye {
namespace {

namespace fs = std::filesystem;
using test::BackgroundProcess;
using test::ScratchDir;

using Row = test::RunRow;
using test::read_run_rows;

// The first row whose event says the watchdog fired; rows.size() when none does.
std::size_t watchdog_row(const std::vector<Row>& rows) {
  std::size_t i = 0;
  while (i < rows.size() && rows[i].at("event").find("no fresh stereo pair") == std::string::npos) ++i;
  return i;
}

// A port free now (the OS's pick, released at once) for a child process to bind.
std::string free_port() { return std::to_string(net::UdpReceiver().port()); }

// One hil vehicle and one servo docking it.
class Dive {
 public:
  Dive(const ScratchDir& dir, double duration_s, const std::string& servo_config = "") : dir_(dir.path()) {
    hil_.emplace(DUALEYE_BINARY,
                 std::vector<std::string>{"hil", "--scenario", "pool-docking", "--seed", "1", "--left-port",
                                          free_port(), "--right-port", free_port(), "--command-port", free_port(),
                                          "--duration", std::to_string(duration_s), "--quiet-s", "1", "--setup",
                                          path("setup"), "--out", path("hil")});
    // hil writes the setup files once it listens and streams.
    for (int i = 0; i < 200 && !fs::exists(dir_ / "setup/right.pipeline"); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::string config = path("setup/config.yml");
    if (!servo_config.empty()) {  // the setup's keys with the test's appended
      config = path("servo.yml");
      test::write_text(config, test::read_text(path("setup/config.yml")) + servo_config);
    }
    servo_.emplace(DUALEYE_BINARY,
                   std::vector<std::string>{"servo", "--calib", path("setup/calib.yml"), "--marker",
                                            path("setup/marker.yml"), "--config", config, "--left",
                                            line("setup/left.pipeline"), "--right", line("setup/right.pipeline"),
                                            "--out", path("servo")});
  }
  BackgroundProcess& hil() { return *hil_; }
  BackgroundProcess& servo() { return *servo_; }
  std::vector<Row> servo_rows() const { return read_run_rows(path("servo/run.csv")); }
  std::string hil_summary() const { return test::read_text(path("hil/summary.json")); }
  std::string hil_truth() const { return path("hil/truth.csv"); }
  // Waits until servo has logged `rows` rows (about rows / 30 s), at most a minute.
  void wait_for_rows(std::size_t rows) const {
    for (int i = 0; i < 1200 && (!fs::exists(dir_ / "servo/run.csv") || servo_rows().size() < rows); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  // The stall of a camera link: hil stopped (SIGSTOP) for `stall`, then going on.
  void stall_source(std::chrono::milliseconds stall) {
    hil().signal(SIGSTOP);
    std::this_thread::sleep_for(stall);
    hil().signal(SIGCONT);
  }

 private:
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string line(const std::string& name) const {
    std::string text = test::read_text(path(name));
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    return text;
  }
  fs::path dir_;
  std::optional<BackgroundProcess> hil_, servo_;  // started in the constructor's body, in this order
};

// The closed loop through live streams: servo docks the vehicle (hil's ground truth), neutral until it first
// detects the marker (often in the first frame: the vehicle starts with it in view); when hil goes away the
// watchdog puts the thrusters at neutral on time; SIGTERM ends it with 0.
TEST(ServoHil, DocksTheVehicleThroughItsLiveStreams) {
  const ScratchDir dir("servo-hil-dock");
  Dive dive(dir, 25);
  ASSERT_TRUE(dive.hil().wait(60)) << dive.hil().err();
  EXPECT_NE(dive.hil_summary().find("\"docked\": true"), std::string::npos) << dive.hil_summary();
  std::this_thread::sleep_for(std::chrono::milliseconds(600));  // the watchdog's row is written
  dive.servo().signal(SIGTERM);
  ASSERT_EQ(dive.servo().wait(10), 0) << dive.servo().err();
  const std::vector<Row> rows = dive.servo_rows();
  ASSERT_GT(rows.size(), 300u);
  std::map<std::string, int> states;
  for (const Row& row : rows) ++states[row.at("state")];
  for (const char* state : {"servo", "docking", "docked", "stay", "launch"}) EXPECT_GT(states[state], 0) << state;
  for (std::size_t i = 0; i < rows.size() && rows[i].at("detected") == "0"; ++i)
    EXPECT_TRUE(test::all_neutral(rows[i])) << i;
  // hil's end: the last fresh pair, then the watchdog's neutral row 200 ms later, within one frame (33 ms).
  const std::size_t stall = watchdog_row(rows);
  ASSERT_LT(stall, rows.size());
  ASSERT_GT(stall, 0u);
  EXPECT_EQ(rows[stall - 1].at("fresh"), "1");
  const double late_s = std::stod(rows[stall].at("time_s")) - std::stod(rows[stall - 1].at("time_s"));
  EXPECT_GE(late_s, 0.2);
  EXPECT_LE(late_s, 0.2 + 1.0 / 30);
  EXPECT_TRUE(test::all_neutral(rows[stall]));
  EXPECT_EQ(rows.back().at("event"), "stopped by SIGTERM");
  EXPECT_TRUE(test::all_neutral(rows.back()));
  EXPECT_NE(dive.servo().out().find("ended: SIGTERM"), std::string::npos) << dive.servo().out();
}

// A source that stalls for 0.6 s while servo regulates: neutral from the watchdog's row on, within 200 ms and a
// frame of the last pair, and latched after the pairs come back; the vehicle got only neutral from then on
// (hil's truth), SIGTERM's neutral last.
TEST(ServoHil, AStalledSourceLatchesNeutralAndSigtermSendsNeutral) {
  const ScratchDir dir("servo-hil-stall");
  Dive dive(dir, 30);
  dive.wait_for_rows(90);  // about 3 s in: regulating
  dive.stall_source(std::chrono::milliseconds(600));
  dive.wait_for_rows(dive.servo_rows().size() + 60);
  dive.servo().signal(SIGTERM);
  ASSERT_EQ(dive.servo().wait(10), 0) << dive.servo().err();
  ASSERT_TRUE(dive.hil().wait(20));  // ends --quiet-s after the last command
  const std::vector<Row> rows = dive.servo_rows();
  const std::size_t stall = watchdog_row(rows);
  ASSERT_LT(stall, rows.size());
  ASSERT_GT(stall, 0u);
  EXPECT_LE(std::stod(rows[stall].at("time_s")) - std::stod(rows[stall - 1].at("time_s")), 0.2 + 1.0 / 30);
  int fresh_after = 0;
  for (std::size_t i = stall; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].at("state"), "failsafe") << i;
    EXPECT_TRUE(test::all_neutral(rows[i])) << i;
    fresh_after += rows[i].at("fresh") == "1";
  }
  EXPECT_GT(fresh_after, 20) << "the pairs came back, the fail-safe stayed";
  // hil applied what servo sent: commands that moved it before the stall, neutral at the end.
  const CsvTable truth(dive.hil_truth());
  std::vector<std::size_t> volts;
  for (const char* name : {"v_h_left", "v_h_right", "v_vertical", "v_lateral"}) volts.push_back(truth.column(name));
  bool moved = false;
  for (std::size_t r = 0; r < truth.rows(); ++r)
    for (std::size_t c : volts) moved |= truth.at(r, c) != 2.5;
  EXPECT_TRUE(moved);
  for (std::size_t c : volts) EXPECT_EQ(truth.at(truth.rows() - 1, c), 2.5);
}

// With servo.recover_after_s the same stall is a pause: after a second of fresh pairs the loop starts over
// (neutral until it sees the marker, then regulating again).
TEST(ServoHil, RecoveryAfterAStallWhenTheConfigAllowsIt) {
  const ScratchDir dir("servo-hil-recover");
  Dive dive(dir, 30, "servo:\n  recover_after_s: 1\n");
  dive.wait_for_rows(90);
  dive.stall_source(std::chrono::milliseconds(600));
  dive.wait_for_rows(dive.servo_rows().size() + 120);
  dive.servo().signal(SIGTERM);
  ASSERT_EQ(dive.servo().wait(10), 0) << dive.servo().err();
  const std::vector<Row> rows = dive.servo_rows();
  ASSERT_LT(watchdog_row(rows), rows.size());
  std::size_t cleared = 0;
  while (cleared < rows.size() && rows[cleared].at("event").find("fail-safe cleared") == std::string::npos) ++cleared;
  ASSERT_LT(cleared, rows.size());
  bool regulating = false;
  for (std::size_t i = cleared; i < rows.size(); ++i)
    regulating |= !test::all_neutral(rows[i]) && rows[i].at("state") != "failsafe";
  EXPECT_TRUE(regulating);
}

}  // namespace
}  // namespace dualeye
