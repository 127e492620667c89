// The LED marker YAML of paper 004's monocular tracker (docs/interface.md, "The LED marker file"): name, leds
// (name, color red|green|blue, diameter_mm, position_mm in the marker frame) and pairs by LED name. Both the
// LED pipeline (`dualeye ledtrack`) and the LED renderer read it.
#pragma once

#include <string>

#include "engine/model/led_marker.hpp"

namespace dualeye {

// UsageError naming the file and the key for an unknown key, a wrong type, an unknown colour or LED name, or a
// marker led::validate() refuses ("leds.yml: pairs[1]: the pair is listed twice").
led::LedMarker load_led_marker(const std::string& path);

// Writes what load_led_marker reads back identical; InputError when the file cannot be written.
void save_led_marker(const led::LedMarker& marker, const std::string& path);

}  // namespace dualeye
