// What `dualeye servo` needs to see the vehicle `dualeye hil` simulates, written by `dualeye hil --setup DIR`:
//   calib.yml        the scenario's rig (the format `track --calib` reads)
//   marker.yml       the scenario's marker
//   config.yml       the tracker config the dock scenario runs with (ga.seed = the seed), rig.T_H_cam when the
//                    rig's mount is not the default one, vehicle, control.law, the docking keys the scenario
//                    changes, and control.driver.{path, params} (the UDP driver to the command port) when given
//   left.pipeline    one line: the GStreamer receiver pipeline of the left stream (servo --left), when given
//   right.pipeline   the same for the right stream
// Each file appears whole (written beside, then renamed), so a program waiting for it never reads half of one.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "host/dock/dock_scenario.hpp"

namespace dualeye::hil {

// Ports of the run; 0: not given (that file or key is left out).
struct HilPorts {
  int left = 0, right = 0, command = 0;
};

// The text of config.yml. driver_path: the UDP driver plug-in, named with the command port (ports.command > 0).
std::string hil_config_text(const dock::DockScenario& scenario, std::uint64_t seed, const HilPorts& ports,
                            const std::string& driver_path);

// Creates `dir` if missing and writes the files; InputError naming the path when one cannot be written.
void write_hil_setup(const std::filesystem::path& dir, const dock::DockScenario& scenario, std::uint64_t seed,
                     const HilPorts& ports, const std::string& driver_path);

}  // namespace dualeye::hil
