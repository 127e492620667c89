// The tracker config YAML of the contract (search, ga, fitness, backend, rig) and dualeye's extensions; every
// key optional, unknown keys an error so a typo is never silently ignored. docs/config.md lists every key.
#pragma once

#include <optional>
#include <string>

#include "dualeye/config.hpp"
#include "dualeye/control.hpp"
#include "dualeye/docking.hpp"
#include "dualeye/pose.hpp"

namespace dualeye {

// What `dualeye dock` reads on top of the tracker's keys: the control law, the docking strategy, the vehicle.
struct DockConfig {
  ControlParams control;
  bool law_given = false;  // control.law was in the file (it then wins over a scenario's own law)
  DockingParams docking;
  std::string vehicle;     // "" when absent: the scenario's
  std::string driver_path, driver_params;  // control.driver: {path, params}
};

struct ConfigFile {
  TrackerConfig tracker;
  std::optional<Transform> T_H_cam;  // rig.T_H_cam when the file has it
  DockConfig dock;                   // `track` ignores these sections
};

// The file's keys over `start` (the defaults, or the papers' preset for gasweep); a `preset` key in the file
// replaces `start`, wherever it is written. Throws UsageError naming the file and key
// ("cfg.yml: ga.populaton: unknown key", "cfg.yml: ga.islands: must be in 1..64, got 1000000000").
ConfigFile load_config(const std::string& path, const TrackerConfig& start);
ConfigFile load_config(const std::string& path);  // over the defaults

}  // namespace dualeye
