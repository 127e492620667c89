// Each subcommand registers its options on the CLI and returns the function that runs it. Runners return the
// exit code or throw UsageError (exit 2) / InputError (exit 3); main turns those into one line on stderr.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace dualeye::cli {

using Runner = std::function<int()>;

Runner add_track_command(CLI::App& app);
Runner add_ledtrack_command(CLI::App& app);
Runner add_render_command(CLI::App& app);
Runner add_compare_command(CLI::App& app);
Runner add_dock_command(CLI::App& app);
Runner add_servo_command(CLI::App& app);
Runner add_scenarios_command(CLI::App& app);
Runner add_bench_command(CLI::App& app);
Runner add_fullsearch_command(CLI::App& app);
Runner add_gasweep_command(CLI::App& app);
Runner add_config_doc_command(CLI::App& app);
Runner add_hil_command(CLI::App& app);

}  // namespace dualeye::cli
