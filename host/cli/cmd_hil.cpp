// `dualeye hil`: hardware-in-the-loop against the simulator. This process is the vehicle: it takes thruster
// commands on a UDP port (from plugins/udp_driver, loaded by `dualeye servo`) and streams its two cameras back as
// RTP, in real time. --setup DIR writes what servo needs to see it (hil_setup.hpp); truth.csv and summary.json
// in --out say what really happened (hil_outputs.hpp).
#include <arpa/inet.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <system_error>

#include "host/cli/commands.hpp"
#include "host/cli/option_checks.hpp"
#include "host/dock/dock_scenario.hpp"
#include "host/hil/hil_outputs.hpp"
#include "host/hil/hil_run.hpp"
#include "host/hil/hil_setup.hpp"
#include "dualeye/errors.hpp"
#include "host/io/output_dir.hpp"

namespace dualeye::cli {
namespace {

struct HilCliOptions {
  std::string scenario = "pool-docking", out = "hil-out", setup, driver;
  std::uint64_t seed = 1;
  hil::HilOptions run;
};

std::atomic<bool> stop_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");

extern "C" void request_stop(int) { stop_requested = true; }

// The UDP driver is built beside the binary (plugins/CMakeLists.txt).
std::string default_driver_path() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw InputError("hil: cannot find the dualeye binary's folder (give --driver): " + error.message());
  return (self.parent_path() / "dualeye_udp_driver.so").string();
}

int run_hil_command(HilCliOptions& o) {
  const dock::DockScenario& scenario = dock::find_dock_scenario(o.scenario);
  const hil::HilOptions& run = o.run;
  const bool ports = run.left_port > 0 && run.right_port > 0 && run.command_port > 0;
  if (!ports && o.setup.empty())
    throw UsageError("hil: --left-port, --right-port and --command-port are required (or --setup DIR alone)");
  in_addr parsed{};
  if (inet_pton(AF_INET, run.host.c_str(), &parsed) != 1)
    throw UsageError("hil: --host: expected an IPv4 address such as 127.0.0.1, got '" + run.host + "'");

  std::optional<hil::HilVehicle> vehicle;
  if (ports) {
    make_output_dir(o.out);
    // Listening and streaming before the setup appears: a servo started on seeing the files finds the vehicle.
    vehicle.emplace(scenario, o.seed, run);
  }
  if (!o.setup.empty()) {
    std::string driver = o.driver;
    if (run.command_port > 0) {
      if (driver.empty()) driver = default_driver_path();
      driver = std::filesystem::absolute(driver).string();
      if (!std::filesystem::is_regular_file(driver))
        throw InputError("hil: " + driver +
                         ": no UDP driver plug-in there (build dualeye_udp_driver or give --driver)");
    }
    hil::write_hil_setup(o.setup, scenario, o.seed, {run.left_port, run.right_port, run.command_port}, driver);
  }
  if (!vehicle) return 0;

  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  std::fprintf(stderr, "hil %s (seed %llu): streaming left to %s:%d, right to %s:%d; commands on UDP port %d\n",
               scenario.name.c_str(), static_cast<unsigned long long>(o.seed), run.host.c_str(), run.left_port,
               run.host.c_str(), run.right_port, run.command_port);
  const hil::HilOutcome outcome = vehicle->run(stop_requested);
  const std::filesystem::path out(o.out);
  hil::write_truth_csv((out / "truth.csv").string(), outcome);
  hil::write_hil_summary_json((out / "summary.json").string(), outcome);
  std::printf("%s: %s\n", scenario.name.c_str(), hil::describe(outcome).c_str());
  return 0;
}

}  // namespace

Runner add_hil_command(CLI::App& app) {
  auto o = std::make_shared<HilCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "hil", "hardware-in-the-loop: the simulated vehicle takes thruster commands over UDP and streams its cameras");
  const auto port = CLI::Range(1, 65535);
  cmd->add_option("--scenario", o->scenario, "dock scenario (see `dualeye scenarios`)")->capture_default_str();
  cmd->add_option("--seed", o->seed, "start pose, station, noise and bubbles, as `dualeye dock --seed`")
      ->capture_default_str();
  cmd->add_option("--left-port", o->run.left_port, "UDP port the left camera's RTP stream goes to")->check(port);
  cmd->add_option("--right-port", o->run.right_port, "UDP port the right camera's RTP stream goes to")->check(port);
  cmd->add_option("--command-port", o->run.command_port, "UDP port the thruster commands arrive on")->check(port);
  cmd->add_option("--host", o->run.host, "IPv4 address the streams go to")->capture_default_str();
  cmd->add_option("--out", o->out, "folder for truth.csv and summary.json, created if missing")->capture_default_str();
  cmd->add_option("--duration", o->run.duration_s, "seconds after the first command (default: the scenario's)")
      ->check(positive_up_to(kMaxDockDurationS));
  cmd->add_option("--setup", o->setup,
                  "write calib.yml, marker.yml, config.yml, left/right.pipeline here for servo; alone: only that");
  cmd->add_option("--quiet-s", o->run.quiet_s, "end the run this long after the last command")
      ->check(positive_up_to(kMaxDockDurationS))
      ->capture_default_str();
  cmd->add_option("--connect-s", o->run.connect_s, "exit 3 when no command came within this long")
      ->check(positive_up_to(kMaxDockDurationS))
      ->capture_default_str();
  cmd->add_option("--driver", o->driver, "the UDP driver plug-in config.yml names (default: beside the binary)");
  return [o] { return run_hil_command(*o); };
}

}  // namespace dualeye::cli
