// The marker YAML (name, spheres: color, diameter_mm, center_mm; optional colors): the loader
// include/dualeye/files.hpp makes public, and the writer.
#pragma once

#include <string>

#include "dualeye/files.hpp"
#include "dualeye/marker.hpp"

namespace dualeye {

void save_marker(const Marker& marker, const std::string& path);

}  // namespace dualeye
