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

  // II.F area limits, the contour's pixels: a 10 mm emitter at 4 m is about 1 px across and its clipped core 1-4
  // px (led-pool and led-surface at 3-4 m: the smallest core 1 px in 2 of 352 frames, 2 px in 31), so every core
  // passes; a hot pixel of sensor noise has no halo and fails the colour check. 2000 px is a core 50 px across,
  // nearer than 0.3 m.
  double min_area_px = 1;
  double max_area_px = 2000;
  // II.F shape: the contour's pixels over its minimum enclosing circle's area (the circle round the pixels
  // themselves, not their centres). A disc of any size gives 0.65-1; a core of 3 px in a line, the least a light
  // 1-2 px across clips to (led-pool and led-surface at 2-3 m, the lowest there), 0.42; a line of 4 px 0.32, and
  // sun rays and glints on the surface are longer streaks, well under that.
  double min_circularity = 0.4;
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
  // ... and when that circle holds too few, it grows a pixel at a time up to this much farther, to the first
  // radius where a colour has colour_min_px. The glow's width does not scale with the core: its hue shows only
  // where it falls below the clip level, past the fringe where its second channel clips too, and a far light's
  // core is 1-2 px across. On led-pool and led-surface the hue lies at most 4.3 px past the paper's circle (at
  // 1-2 m, the fringe), within 1.2 at 2-4 m; the glow model (host/sim, the lens' 2 px plus the water's 1.2 px/m:
  // 6.8 px at 4 m) puts it about one e-folding farther at one stop more exposure. 8 is that: see
  // docs/led-monocular.md, which says this default was set knowing led-high-exposure needs 7.
  double colour_reach_px = 8;

  // II.I disposition: two lights are left/right (above/below) of each other when their marker x (y) differ by
  // more than this; a smaller difference makes no relation. 20 mm keeps the default marker's 30 mm steps.
  double relation_tolerance_mm = 20;
  // ... and when the line between them is at least this steep against the other axis (a vertical relation: this
  // far from the horizontal). Perspective and roll turn such a line in the image: on led-pool and led-surface the
  // default marker's lines 8.5 degrees from level (A-C, C-E) swap above/below at 1-2 m with the marker yawed and
  // off the axis, those at 11 degrees (A-D, B-E) come within 1.5 degrees of it, those at 31 and more stay 21
  // degrees clear; 20 keeps the steep ones, which alone tell a surface reflection, and drops the rest.
  double relation_min_angle_deg = 20;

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
