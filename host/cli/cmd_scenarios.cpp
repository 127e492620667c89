// `dualeye scenarios`: every scenario name with one line each, docking runs first, then still sequences.
#include <cstdio>

#include "host/cli/commands.hpp"
#include "host/dock/dock_scenario.hpp"
#include "host/sim/scenarios.hpp"

namespace dualeye::cli {

Runner add_scenarios_command(CLI::App& app) {
  app.add_subcommand("scenarios", "list the scenarios of `dock` and `render` with one line each");
  return [] {
    std::printf("dock scenarios (dualeye dock --scenario NAME):\n");
    for (const dock::DockScenario& s : dock::dock_scenarios())
      std::printf("  %-20s %s\n", s.name.c_str(), s.description.c_str());
    std::printf("render scenarios (dualeye render --scenario NAME):\n");
    for (const sim::RenderScenario& s : sim::render_scenarios())
      std::printf("  %-20s %s\n", s.name.c_str(), s.description.c_str());
    return 0;
  };
}

}  // namespace dualeye::cli
