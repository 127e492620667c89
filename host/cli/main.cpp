// dualeye: stereo model-based pose tracking of a 3D marker. Subcommands register themselves in commands.hpp;
// here every failure becomes one line on stderr and the contract's exit code (2 usage/config, 3 input).
#include <algorithm>
#include <cstdio>
#include <new>
#include <string>
#include <exception>
#include <map>
#include <stdexcept>
#include <utility>

#include <CLI/CLI.hpp>
#include <opencv2/core/utility.hpp>

#include "host/cli/commands.hpp"
#include "dualeye/errors.hpp"
#include "dualeye/version.hpp"

namespace {

// One line whatever the message holds: a third-party text may carry its own line breaks.
int report(const char* what, int code) {
  std::string line = what;
  std::replace(line.begin(), line.end(), '\n', ' ');
  std::fprintf(stderr, "dualeye: %s\n", line.c_str());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  // OpenCV's own error printer would add multi-line noise before our one-line message.
  cv::redirectError([](int, const char*, const char*, const char*, int, void*) { return 0; });

  CLI::App app{"dualeye: real-time stereo pose tracking of a three-sphere marker (RM-GA, model-based)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("dualeye ") + dualeye::version(), "print the version and exit");
  std::map<CLI::App*, dualeye::cli::Runner> runners;
  // Each adder creates exactly one subcommand: the newest one is its.
  auto add = [&](dualeye::cli::Runner (*adder)(CLI::App&)) {
    dualeye::cli::Runner run = adder(app);
    runners[app.get_subcommands([](CLI::App*) { return true; }).back()] = std::move(run);
  };
  add(dualeye::cli::add_track_command);
  add(dualeye::cli::add_ledtrack_command);
  add(dualeye::cli::add_render_command);
  add(dualeye::cli::add_compare_command);
  add(dualeye::cli::add_dock_command);
  add(dualeye::cli::add_servo_command);
  add(dualeye::cli::add_scenarios_command);
  add(dualeye::cli::add_bench_command);
  add(dualeye::cli::add_fullsearch_command);
  add(dualeye::cli::add_gasweep_command);
  add(dualeye::cli::add_config_doc_command);
  add(dualeye::cli::add_hil_command);

  // CLI11 would say only "A subcommand is required" of a misspelt one.
  const auto is_subcommand = [&](const char* word) {
    return std::any_of(runners.begin(), runners.end(), [&](const auto& entry) { return entry.first->check_name(word); });
  };
  if (argc > 1 && argv[1][0] != '-' && !is_subcommand(argv[1]))
    return report(("unknown subcommand '" + std::string(argv[1]) + "' (see --help)").c_str(), 2);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return report(e.what(), 2);
  }
  try {
    for (auto& [sub, run] : runners)
      if (sub->parsed()) return run();
    return report("no subcommand given (see --help)", 2);
  } catch (const dualeye::UsageError& e) {
    return report(e.what(), 2);
  } catch (const dualeye::InputError& e) {
    return report(e.what(), 3);
  } catch (const std::invalid_argument& e) {
    // The engine and the simulator reject a bad parameter (a config value, a scenario or vehicle name, a scene
    // the renderer cannot draw) with std::invalid_argument naming it: a usage error wherever it comes from.
    return report(e.what(), 2);
  } catch (const std::bad_alloc&) {
    // The contract has no code for "too big": the input or a setting asked for it, so it is the input's.
    return report("out of memory: an input or a setting asks for more memory than this machine has", 3);
  } catch (const std::exception& e) {
    // Anything else (a library's own exception on a file it could not take) happened while reading or
    // processing the input: exit 1 is not in the contract.
    return report(e.what(), 3);
  } catch (...) {
    return report("failed with an exception of unknown type", 3);
  }
}
