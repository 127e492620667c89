// Hardware-in-the-loop against the simulator, with real parts only: a `dualeye hil` child process, real UDP
// sockets on 127.0.0.1, real GStreamer RTP streams read back with cv::VideoCapture, and the real
// dualeye_udp_driver.so loaded through load_driver, as `dualeye servo` loads it.
#include <gtest/gtest.h>

#include <dlfcn.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <mutex>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include "dualeye/control.hpp"
#include "host/dock/dock_scenario.hpp"
#include "host/dock/dock_setup.hpp"
#include "host/dock/dock_world.hpp"
#include "host/hil/command_socket.hpp"
#include "host/hil/rtp_stream.hpp"
#include "host/files/calibration_file.hpp"
#include "host/files/config_file.hpp"
#include "host/io/csv_table.hpp"
#include "host/files/marker_file.hpp"
#include "host/net/udp_socket.hpp"
#include "host/sim/vehicle.hpp"
#include "support/background_process.hpp"
#include "support/test_support.hpp"

namespace dualeye {
namespace {

using Clock = std::chrono::steady_clock;
using test::BackgroundProcess;
using test::ScratchDir;

const std::string kDriver = DUALEYE_UDP_DRIVER;

// A UDP socket on 127.0.0.1, on a port the OS picked: what the driver sends to, or a port held busy.
class UdpListener {
 public:
  int port() const { return socket_.port(); }
  // The next datagram, or "" after timeout_ms.
  std::string receive(int timeout_ms) {
    const auto datagram = socket_.receive(std::chrono::milliseconds(timeout_ms));
    return datagram ? std::string(datagram->begin(), datagram->end()) : "";
  }

 private:
  net::UdpReceiver socket_;
};

// A port free now (the OS's pick, released at once) for a child process to bind.
int free_port() { return UdpListener().port(); }

std::string endpoint(int port) { return "endpoint=127.0.0.1:" + std::to_string(port); }

const std::vector<ThrusterSpec>& rov_thrusters() {
  static const std::vector<ThrusterSpec> thrusters = sim::find_vehicle("papers-rov").thrusters;
  return thrusters;
}

// Full thrust forward (+x in H): below 2.5 V a thruster pushes along its positive direction.
std::vector<double> full_forward(const std::vector<ThrusterSpec>& thrusters) {
  std::vector<double> volts;
  for (const ThrusterSpec& t : thrusters)
    volts.push_back(t.effect[0] > 0 ? 0.0 : t.effect[0] < 0 ? kMaxVolts : kNeutralVolts);
  return volts;
}

// ---- the plug-in on its own

TEST(UdpDriver, EachSendIsOneJsonLineThatParsesBackToTheVoltsSent) {
  UdpListener board;
  auto driver = load_driver(kDriver, endpoint(board.port()), rov_thrusters());
  // Values that a short decimal form would not give back exactly.
  std::vector<double> volts{0.1, 1.0 / 3.0, 4.999999999999999, kNeutralVolts};
  driver->send({12.366666666666667, volts, {}, false});
  const std::string line = board.receive(2000);
  ASSERT_FALSE(line.empty()) << "no datagram arrived";
  EXPECT_EQ(line.back(), '\n');
  EXPECT_EQ(line.rfind("{\"time_s\":", 0), 0u) << line;
  // Read back with strtod, not the project's parser: the format on the wire is the contract.
  const std::size_t open = line.find("\"volts\":[");
  ASSERT_NE(open, std::string::npos) << line;
  EXPECT_EQ(std::strtod(line.c_str() + 10, nullptr), 12.366666666666667);
  const char* cursor = line.c_str() + open + 9;
  for (double sent : volts) {
    char* end = nullptr;
    EXPECT_EQ(std::strtod(cursor, &end), sent) << line;
    ASSERT_NE(end, cursor) << line;
    cursor = end + 1;  // past the comma, or the closing bracket
  }
  EXPECT_STREQ(cursor - 1, "]}\n");

  // And the vehicle's side reads the very same command.
  const auto parsed = hil::parse_command(line);
  ASSERT_TRUE(parsed);
  EXPECT_EQ(parsed->volts, volts);
  EXPECT_EQ(parsed->time_s, 12.366666666666667);
}

TEST(UdpDriver, IsAVersionOnePlugin) {
  void* library = dlopen(kDriver.c_str(), RTLD_NOW | RTLD_LOCAL);
  ASSERT_NE(library, nullptr) << dlerror();
  const auto version = reinterpret_cast<std::uint32_t (*)()>(dlsym(library, "dualeye_plugin_abi_version"));
  ASSERT_NE(version, nullptr);
  EXPECT_EQ(version(), 1u);
  EXPECT_NE(dlsym(library, "dualeye_driver_send"), nullptr);
  EXPECT_EQ(dlsym(library, "dualeye_driver_send_v2"), nullptr);
  dlclose(library);
}

TEST(UdpDriver, NoListenerIsNotAFailure) {
  const int nobody = free_port();
  auto driver = load_driver(kDriver, endpoint(nobody), rov_thrusters());
  std::vector<double> volts(rov_thrusters().size(), kNeutralVolts);
  // The first send draws the ICMP port-unreachable that a connected socket would report on the next ones.
  for (int i = 0; i < 5; ++i) EXPECT_NO_THROW(driver->send(neutral_command(i * 0.033, volts)));
}

TEST(UdpDriver, NonFiniteVoltIsAFailure) {
  UdpListener board;
  auto driver = load_driver(kDriver, endpoint(board.port()), rov_thrusters());
  std::vector<double> volts(rov_thrusters().size(), kNeutralVolts);
  volts[1] = std::nan("");
  EXPECT_THROW(driver->send({1.0, volts, {}, false}), std::runtime_error);
  EXPECT_EQ(board.receive(200), "");
}

TEST(UdpDriver, BadParamsDoNotLoad) {
  for (const std::string params :
       {"", "endpoint=", "endpoint=127.0.0.1", "endpoint=127.0.0.1:", "endpoint=127.0.0.1:0", "endpoint=127.0.0.1:65536",
        "endpoint=127.0.0.1:80x", "endpoint=localhost:5600", "endpoint=::1:5600", "endpoint=300.0.0.1:5600",
        "port=5600", " endpoint=127.0.0.1:5600"})
    EXPECT_THROW(load_driver(kDriver, params, rov_thrusters()), std::runtime_error) << "'" << params << "'";
}

// ---- the datagram format on the vehicle's side

TEST(HilCommand, ParsesTheDriversLineAndRefusesOthers) {
  const auto ok = hil::parse_command(" { \"volts\" : [ 0 , 5 ] , \"time_s\" : 3.5 }\n");
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->volts, (std::vector<double>{0, 5}));
  EXPECT_EQ(ok->time_s, 3.5);
  for (const char* bad : {"", "{}", "{\"time_s\":1}", "{\"volts\":[1]}", "{\"time_s\":1,\"volts\":[1,]}",
                          "{\"time_s\":1,\"volts\":[nan]}", "{\"time_s\":1,\"volts\":[1]} x",
                          "{\"time_s\":1,\"volts\":[1],\"extra\":2}", "{\"time_s\":1,\"time_s\":2,\"volts\":[1]}"})
    EXPECT_FALSE(hil::parse_command(bad)) << bad;
}

// ---- dualeye hil, end to end

struct HilRun {
  ScratchDir dir{"hil"};
  int left = free_port(), right = free_port(), command = free_port();
  std::string setup = dir / "setup", out = dir / "out";
  std::vector<std::string> args(const std::string& scenario, int seed, double quiet_s) const {
    return {"hil", "--scenario", scenario, "--seed", std::to_string(seed), "--left-port", std::to_string(left),
            "--right-port", std::to_string(right), "--command-port", std::to_string(command), "--setup", setup,
            "--out", out, "--quiet-s", std::to_string(quiet_s)};
  }
};

bool wait_for_file(const std::string& path, BackgroundProcess& process, double timeout_s) {
  const auto until = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (!std::filesystem::exists(path)) {
    if (Clock::now() > until || !process.running()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

// One camera's stream read on its own thread, as servo's capture threads do: every frame counted with its
// arrival time, the latest kept.
class StreamReader {
 public:
  StreamReader(const std::string& pipeline, int port, cv::Size size)
      : capture_(pipeline, cv::CAP_GSTREAMER), port_(port), size_(size) {
    if (capture_.isOpened()) thread_ = std::thread([this] { read(); });
  }
  ~StreamReader() { stop(); }
  bool opened() const { return capture_.isOpened(); }
  // OpenCV's GStreamer capture blocks in read() until a frame comes, and `dualeye hil` may have ended: frames of
  // our own go to the port until the thread has seen that it is done.
  void stop() {
    done_ = true;
    if (!thread_.joinable()) return;
    while (!finished_) {
      hil::RtpStream("127.0.0.1", port_, size_.width, size_.height, 30).write(cv::Mat::zeros(size_, CV_8UC3));
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    thread_.join();
  }
  // Frames that arrived within [from, to].
  int frames_between(Clock::time_point from, Clock::time_point to) const {
    const std::lock_guard<std::mutex> guard(lock_);
    int n = 0;
    for (Clock::time_point t : arrivals_)
      if (t >= from && t <= to) ++n;
    return n;
  }
  int frames() const {
    const std::lock_guard<std::mutex> guard(lock_);
    return static_cast<int>(arrivals_.size());
  }
  cv::Mat latest() const {
    const std::lock_guard<std::mutex> guard(lock_);
    return latest_.clone();
  }

 private:
  void read() {
    cv::Mat image;
    while (!done_ && capture_.read(image)) {
      const std::lock_guard<std::mutex> guard(lock_);
      latest_ = image.clone();
      arrivals_.push_back(Clock::now());
    }
    finished_ = true;
  }
  cv::VideoCapture capture_;
  int port_;
  cv::Size size_;
  std::thread thread_;
  std::atomic<bool> done_{false}, finished_{false};
  mutable std::mutex lock_;
  cv::Mat latest_;
  std::vector<Clock::time_point> arrivals_;
};

double spread(const cv::Mat& image) {
  cv::Scalar mean, stddev;
  cv::meanStdDev(image, mean, stddev);
  return stddev[0] + stddev[1] + stddev[2];
}

TEST(Hil, ServoSideSeesTheVehicleAndDrivesIt) {
  const dock::DockScenario& scenario = dock::find_dock_scenario("pool-docking");
  const int seed = 4;
  HilRun run;
  BackgroundProcess hil(DUALEYE_BINARY, run.args(scenario.name, seed, 1.0));
  ASSERT_TRUE(wait_for_file(run.setup + "/right.pipeline", hil, 20)) << hil.err();

  // The setup loads through the project's own loaders and describes this scenario's vehicle.
  const StereoRig rig = load_calibration(run.setup + "/calib.yml");
  EXPECT_EQ(rig.left.width_px, scenario.scene.rig.left.width_px);
  EXPECT_DOUBLE_EQ(rig.left.fx_px, scenario.scene.rig.left.fx_px);
  EXPECT_NEAR((rig.T_right_left.translation_mm - scenario.scene.rig.T_right_left.translation_mm).norm(), 0, 1e-9);
  const Marker marker = load_marker(run.setup + "/marker.yml");
  ASSERT_EQ(marker.spheres.size(), scenario.scene.marker.spheres.size());
  EXPECT_DOUBLE_EQ(marker.spheres[1].diameter_mm, scenario.scene.marker.spheres[1].diameter_mm);
  const ConfigFile config = load_config(run.setup + "/config.yml");
  EXPECT_EQ(config.dock.vehicle, scenario.vehicle);
  EXPECT_EQ(config.dock.driver_path, std::filesystem::canonical(kDriver).string());
  EXPECT_EQ(config.dock.driver_params, endpoint(run.command));
  EXPECT_EQ(config.tracker.ga.seed, static_cast<unsigned>(seed));
  ASSERT_TRUE(config.T_H_cam);
  EXPECT_NEAR((config.T_H_cam->translation_mm - scenario.scene.rig.T_H_cam.translation_mm).norm(), 0, 1e-9);
  EXPECT_NEAR(config.T_H_cam->rotation.angularDistance(scenario.scene.rig.T_H_cam.rotation), 0, 1e-9);

  // Before any command the vehicle is held at its start: the image is the scenario's first one, bit for bit
  // (raw RTP is lossless). Not the first frame received: the receiver may have joined it halfway.
  const CameraIntrinsics& l = scenario.scene.rig.left;
  const CameraIntrinsics& r = scenario.scene.rig.right;
  StreamReader left(test::read_text(run.setup + "/left.pipeline"), run.left, {l.width_px, l.height_px});
  StreamReader right(test::read_text(run.setup + "/right.pipeline"), run.right, {r.width_px, r.height_px});
  ASSERT_TRUE(left.opened() && right.opened());
  const auto locked_until = Clock::now() + std::chrono::seconds(10);
  while ((left.frames() < 3 || right.frames() < 3) && Clock::now() < locked_until)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_GE(left.frames(), 3) << hil.err();
  ASSERT_GE(right.frames(), 3);
  const dock::DockSettings defaults;
  const sim::VehicleProfile profile = dock::dock_vehicle(scenario, defaults);
  const dock::StationGeometry station;
  dock::DockWorld world(scenario, profile, station,
                        dock::dock_rod_tip_H_mm(station, dock::dock_docking_params(scenario, defaults)), seed);
  const sim::StereoFrame expected = world.render(0, 0).images;
  const cv::Mat held_left = left.latest(), held_right = right.latest();
  ASSERT_EQ(held_left.size(), expected.left.size());
  ASSERT_EQ(held_right.size(), expected.right.size());
  EXPECT_EQ(cv::norm(held_left, expected.left, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(held_right, expected.right, cv::NORM_INF), 0);
  EXPECT_GT(spread(held_left), 10) << "a uniform image";
  EXPECT_GT(cv::norm(held_left, held_right, cv::NORM_L1), 0) << "left and right are the same image";

  // Full thrust forward for 2 s through the real driver, as servo would send it.
  auto driver = load_driver(config.dock.driver_path, config.dock.driver_params, profile.thrusters);
  const std::vector<double> forward = full_forward(profile.thrusters);
  const auto commanding = Clock::now();
  int sent = 0;
  while (Clock::now() - commanding < std::chrono::seconds(2)) {
    driver->send({sent / scenario.fps, forward, {}, false});
    ++sent;
    std::this_thread::sleep_until(commanding + std::chrono::duration<double>(sent / scenario.fps));
  }
  const auto stopped = Clock::now();
  const double rate = left.frames_between(commanding, stopped) / std::chrono::duration<double>(stopped - commanding).count();
  EXPECT_GT(rate, 0.5 * scenario.fps);
  EXPECT_LT(rate, 1.5 * scenario.fps);
  EXPECT_GT(cv::norm(left.latest(), expected.left, cv::NORM_L1), 0) << "the view did not change as the vehicle moved";

  // Silence from the driver's side ends the run after --quiet-s, with its outputs written.
  const std::optional<int> code = hil.wait(15);
  ASSERT_TRUE(code) << "still running after the commands stopped";
  EXPECT_EQ(*code, 0) << hil.err();
  const auto ended = Clock::now();
  EXPECT_GT(std::chrono::duration<double>(ended - stopped).count(), 0.9);
  left.stop();
  right.stop();
  const std::string summary = test::read_text(run.out + "/summary.json");
  EXPECT_NE(summary.find("\"commands_received\": " + std::to_string(sent)), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"ended\": \"quiet\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"scenario\": \"pool-docking\""), std::string::npos) << summary;
  EXPECT_NE(hil.out().find("pool-docking: not docked"), std::string::npos) << hil.out();

  // truth.csv: the vehicle went forward, so the marker came closer in H (x shrinks), by what 2 s of full
  // thrust can do: no more than the undamped, instantly full thrust would give.
  const CsvTable truth(run.out + "/truth.csv");
  ASSERT_GT(truth.rows(), static_cast<std::size_t>(2 * scenario.fps));
  const std::size_t x = truth.column("true_x_mm"), y = truth.column("true_y_mm"), t = truth.column("time_s");
  const std::size_t one_second = static_cast<std::size_t>(scenario.fps);
  EXPECT_DOUBLE_EQ(truth.at(one_second, t), 1.0);
  double thrust_n = 0;
  for (const ThrusterSpec& s : profile.thrusters) thrust_n += s.effect[0] > 0 ? s.max_thrust_n : 0;
  const double most_mm = 1000 * thrust_n / (profile.mass_kg + profile.added_mass[0]) / 2;  // in the first second
  const double moved_mm = truth.at(0, x) - truth.at(one_second, x);
  EXPECT_GT(moved_mm, 0.2 * most_mm) << "the marker's x in H: " << truth.at(0, x) << " -> " << truth.at(one_second, x);
  EXPECT_LT(moved_mm, most_mm);
  EXPECT_NEAR(truth.at(one_second, y), truth.at(0, y), 0.1 * moved_mm) << "forward thrust moved it sideways";
  for (std::size_t i = 0; i < profile.thrusters.size(); ++i)
    EXPECT_EQ(truth.at(one_second, truth.column("v_" + profile.thrusters[i].name)), forward[i]);
  // Frames at the scenario's rate from the first command to the end (2 s of commands, 1 s of quiet).
  EXPECT_NEAR(truth.at(truth.rows() - 1, t), 3.0, 0.7);
}

TEST(Hil, SignalEndsTheRunWithItsOutputs) {
  HilRun run;
  BackgroundProcess hil(DUALEYE_BINARY, run.args("pool-docking", 1, 30));
  ASSERT_TRUE(wait_for_file(run.setup + "/right.pipeline", hil, 20)) << hil.err();
  auto driver = load_driver(kDriver, endpoint(run.command), rov_thrusters());
  std::vector<double> volts(rov_thrusters().size(), kNeutralVolts);
  driver->send(neutral_command(0, volts));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  hil.signal(SIGTERM);
  const std::optional<int> code = hil.wait(10);
  ASSERT_TRUE(code);
  EXPECT_EQ(*code, 0) << hil.err();
  const std::string summary = test::read_text(run.out + "/summary.json");
  EXPECT_NE(summary.find("\"ended\": \"signal\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"commands_received\": 1,"), std::string::npos) << summary;
}

TEST(Hil, NothingConnectedIsAnInputError) {
  HilRun run;
  const auto r = test::run_dualeye("hil --left-port " + std::to_string(run.left) + " --right-port " +
                                       std::to_string(run.right) + " --command-port " + std::to_string(run.command) +
                                       " --out '" + run.out + "' --connect-s 1",
                                   60);
  test::expect_failure(r, 3, "nothing connected");
  EXPECT_FALSE(std::filesystem::exists(run.out + "/summary.json"));
}

TEST(Hil, BusyCommandPortIsAnInputError) {
  UdpListener busy;
  const auto r = test::run_dualeye("hil --left-port " + std::to_string(free_port()) + " --right-port " +
                                       std::to_string(free_port()) + " --command-port " + std::to_string(busy.port()),
                                   60);
  test::expect_failure(r, 3, "--command-port " + std::to_string(busy.port()));
}

TEST(Hil, BadOptionsAreUsageErrors) {
  test::expect_failure(test::run_dualeye("hil --left-port 5600 --right-port 5601", 60), 2, "--command-port");
  test::expect_failure(test::run_dualeye("hil --left-port 0 --right-port 5601 --command-port 5602", 60), 2,
                       "--left-port");
  test::expect_failure(test::run_dualeye("hil --left-port 5600 --right-port 5601 --command-port 5602 --host nowhere", 60),
                       2, "--host");
  test::expect_failure(test::run_dualeye("hil --setup /tmp/x --scenario no-such", 60), 2, "no-such");
}

TEST(Hil, SetupAloneWritesTheFilesAndExits) {
  ScratchDir dir("hil-setup");
  const auto r = test::run_dualeye("hil --scenario disturbance --seed 7 --setup '" + dir / "s" + "'", 60);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"calib.yml", "marker.yml", "config.yml"})
    EXPECT_TRUE(std::filesystem::exists(dir / ("s/" + std::string(name)))) << name;
  EXPECT_FALSE(std::filesystem::exists(dir / "s/left.pipeline"));  // no port, no stream to describe
  const ConfigFile config = load_config(dir / "s/config.yml");
  EXPECT_TRUE(config.dock.driver_path.empty());
  // The scenario regulates first: its docking key is in the config, so servo waits as `dock` does.
  EXPECT_EQ(config.dock.docking.not_before_s, dock::find_dock_scenario("disturbance").not_before_s);
  EXPECT_EQ(config.tracker.ga.seed, 7u);
}

}  // namespace
}  // namespace dualeye
