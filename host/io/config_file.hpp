// The tracker config YAML of the contract (search, ga, fitness, backend, rig); every key optional, unknown keys
// an error so a typo is never silently ignored.
#pragma once

#include <optional>
#include <string>

#include "dualeye/config.hpp"
#include "dualeye/pose.hpp"

namespace dualeye {

struct ConfigFile {
  TrackerConfig tracker;
  std::optional<Transform> T_H_cam;  // rig.T_H_cam when the file has it
};

// Throws UsageError naming the file and key ("cfg.yml: ga.populaton: unknown key").
ConfigFile load_config(const std::string& path);

}  // namespace dualeye
