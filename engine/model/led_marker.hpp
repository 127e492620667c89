// The active marker of paper 004: point lights (LEDs) of known colours at known positions, and the pairs whose
// known lengths give the range. The stereo tracker's Marker (include/dualeye/marker.hpp) is a different object:
// spheres seen by their surface colour, not lights seen by their glow.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace dualeye::led {

// The colours a light's halo is classified into (paper 004, section II.G: the predominant RGB mask).
enum class LedColour { red, green, blue };
const char* to_string(LedColour colour);

struct Led {
  std::string name;  // "A"; unique within the marker
  // In the marker frame, mm. The marker frame lies like the camera frame of a camera squarely facing the
  // marker: x to the viewer's right, y down, z away from the viewer (the stereo marker's convention).
  Eigen::Vector3d position_mm = Eigen::Vector3d::Zero();
  LedColour colour = LedColour::red;
  double diameter_mm = 0;  // the lit emitter's diameter
};

struct LedMarker {
  std::string name;
  std::vector<Led> leds;
  // The pairs whose lengths give the range (eqs 1-2), as indices into leds, each pair once.
  std::vector<std::pair<int, int>> pairs;

  // The pair's length in the marker, mm (d_i of eq 2).
  double pair_length_mm(std::size_t pair) const;
};

// std::invalid_argument naming the light or pair ("leds[2] and leds[3] coincide", "pairs[1]: index 7 ...")
// unless the marker has 3 to kMaxLeds lights with unique non-empty names, finite positions within
// kMaxLedExtentMm of the origin, no two closer than their radii together, positive finite diameters, and at
// least one pair, each of two different lights, none repeated.
inline constexpr int kMaxLeds = 32;
inline constexpr double kMaxLedExtentMm = 10000;
void validate(const LedMarker& marker);

// Paper 004's five lights A-E, left to right (its fig. 1): blue B and red D are the references, the green
// lights A, C and E sit above them; the pairs AB, BC, BD, CD and DE (section II.I). The paper gives no
// dimensions; these are ours: a marker 400 mm wide, 10 mm emitters.
LedMarker default_led_marker();

}  // namespace dualeye::led
