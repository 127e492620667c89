// The marker YAML of the contract: name, spheres (color, diameter_mm, center_mm), optional colors.
#pragma once

#include <string>

#include "dualeye/marker.hpp"

namespace dualeye {

// Throws UsageError naming the file and key (e.g. "marker.yml: spheres[1].diameter_mm: must be > 0").
// Built-in red/green/blue classes are present unless the file's `colors` overrides them.
Marker load_marker(const std::string& path);
void save_marker(const Marker& marker, const std::string& path);

}  // namespace dualeye
