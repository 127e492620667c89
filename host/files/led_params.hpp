// The `led` section of the config file: the thresholds of paper 004's LED pipeline (host/led) and the choice of
// its estimator. Every key has a range; led_keys() is the table the reader and docs/config.md use.
#pragma once

#include <span>
#include <string>

#include "engine/model/config_key.hpp"

namespace dualeye::led {

// Defaults for the paper's setting: an 800x600 stream at 25 fps from the BlueROV2's low-light camera (about 80
// degrees across, so fx near 480 px), a marker 400 mm wide at 1 to 4 m. How each was chosen is on its line.
struct LedParams {
  std::string method = "paper";  // "paper" (eqs 1-7) or "pnp" (the 6-DoF pose, the paper's future work)

  // II.D: a light's centre saturates the sensor to white whatever its colour, so white is high V and low S
  // (OpenCV's 0..255 scales). The same mask in every lighting, as the paper uses it.
  int white_v_min = 220;
  int white_s_max = 70;

  // II.F area limits, contour area in px: a 10 mm emitter at 4 m is about 1 px across, but its saturated glow a
  // few; 3 px keeps the single hot pixels of sensor noise out. 2000 px is a glow 50 px across, nearer than 0.3 m.
  double min_area_px = 3;
  double max_area_px = 2000;
  // II.F shape: contour area over its minimum enclosing circle's. A rasterised disc of 2-3 px gives ~0.6, a
  // larger one over 0.8; sun rays and glints on the surface are streaks well under 0.5.
  double min_circularity = 0.5;
  // II.F noise: a contour survives when within this of a contour seen in the last history_frames frames. At
  // 25 fps a vehicle crossing at 0.5 m/s at 1 m moves ~10 px a frame; 40 px leaves room for its turns.
  double max_jump_px = 40;
  int history_frames = 5;  // 0.2 s at 25 fps

  // II.G colour: hue windows centred on red 0, green 120 and blue 240 degrees, this wide on each side; a pixel
  // counts when also saturated and bright enough (0..255). The halo is searched in a circle this many times the
  // contour's enclosing radius; fewer than colour_min_px pixels of the winning colour drops the contour.
  double hue_half_width_deg = 40;
  int colour_s_min = 90;
  int colour_v_min = 60;
  double colour_radius_factor = 3;
  int colour_min_px = 4;

  // II.I disposition: two lights are left/right (above/below) of each other when their marker x (y) differ by
  // more than this; a smaller difference makes no relation. 20 mm keeps the default marker's 30 mm steps.
  double relation_tolerance_mm = 20;

  // II.L velocities: the first-order low-pass after the derivative, its time constant. 0.2 s = 5 frames.
  double velocity_time_constant_s = 0.2;

  // pnp: refused when the best assignment's reprojection RMS is above this (0.5 px of centroid noise gives
  // ~0.5 px RMS, a wrong assignment tens of px).
  double pnp_max_reprojection_px = 3;
  // Both methods: at most this many consistent assignments of candidates to lights are visited per frame (the
  // default marker with its five lights found has 16; distractors of the marker's colours multiply them).
  int max_assignments = 2000;
};

// The method names, as the file writes them.
inline constexpr const char* kPaperMethod = "paper";
inline constexpr const char* kPnpMethod = "pnp";

std::span<const config::Key<LedParams>> led_keys();

// Every key's rule and the cross-key ones (min_area_px < max_area_px); std::invalid_argument naming the key.
void validate(const LedParams& params);

}  // namespace dualeye::led
