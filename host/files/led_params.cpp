#include "host/files/led_params.hpp"

#include <stdexcept>
#include <vector>

#include "engine/model/shown.hpp"

namespace dualeye::led {
namespace {

using config::closed;
using config::key;
using P = LedParams;

std::vector<config::Key<LedParams>> make_led_keys() {
  const config::Rule byte{.bounds = closed(0, 255)};
  return {
      key<&P::method>("led.method", {.words = {kPaperMethod, kPnpMethod}},
                      "ledtrack: paper (eqs 1-7, position only) or pnp (6-DoF by solvePnP)"),
      key<&P::white_v_min>("led.white_v_min", byte, "white mask: V at least this, 0..255"),
      key<&P::white_s_max>("led.white_s_max", byte, "white mask: S at most this, 0..255"),
      key<&P::min_area_px>("led.min_area_px", {.bounds = config::at_least(0)},
                           "area filter: the contour's pixels from, px"),
      key<&P::max_area_px>("led.max_area_px", {.bounds = config::above(0)},
                           "area filter: the contour's pixels up to, px"),
      key<&P::min_circularity>("led.min_circularity", {.bounds = closed(0, 1)},
                               "shape filter: the contour's pixels / their minimum enclosing circle's area, at least"),
      key<&P::max_jump_px>("led.max_jump_px", {.bounds = config::above(0)},
                           "noise filter: a contour survives within this of one of the last frames', px"),
      key<&P::history_frames>("led.history_frames", {.bounds = closed(1, 1000)},
                              "noise filter: the frames remembered (none seen in them: every contour passes)"),
      key<&P::hue_half_width_deg>("led.hue_half_width_deg", {.bounds = config::open_closed(0, 60)},
                                  "colour masks: hue within this of red 0, green 120, blue 240, degrees"),
      key<&P::colour_s_min>("led.colour_s_min", byte, "colour masks: S at least this, 0..255"),
      key<&P::colour_v_min>("led.colour_v_min", byte, "colour masks: V at least this, 0..255"),
      key<&P::colour_radius_factor>("led.colour_radius_factor", {.bounds = closed(1, 20)},
                                    "colour detection: circle radius over the contour's enclosing radius"),
      key<&P::colour_min_px>("led.colour_min_px", {.bounds = closed(1, 1 << 20)},
                             "colour detection: the winning colour's pixels at least this, else dropped"),
      key<&P::colour_reach_px>("led.colour_reach_px", {.bounds = closed(0, 100)},
                               "colour detection: the circle grows up to this far until a colour has its pixels, px"),
      key<&P::relation_tolerance_mm>("led.relation_tolerance_mm", {.bounds = config::at_least(0)},
                                     "disposition: marker x or y differences up to this make no relation, mm"),
      key<&P::relation_min_angle_deg>("led.relation_min_angle_deg", {.bounds = config::closed_open(0, 45)},
                                      "disposition: lights on a line under this from the other axis: no relation, deg"),
      key<&P::velocity_time_constant_s>("led.velocity_time_constant_s", {.bounds = config::at_least(0)},
                                        "velocities: first-order low-pass time constant (0: none), s"),
      key<&P::pnp_max_reprojection_px>("led.pnp_max_reprojection_px", {.bounds = config::above(0)},
                                       "pnp: no pose when the reprojection RMS is above this, px"),
      key<&P::max_assignments>("led.max_assignments", {.bounds = closed(1, 1000000)},
                               "disposition check: at most this many light assignments visited (pnp: solved) a frame"),
  };
}

}  // namespace

std::span<const config::Key<LedParams>> led_keys() {
  static const std::vector<config::Key<LedParams>> keys = make_led_keys();
  return keys;
}

void validate(const LedParams& params) {
  config::check_all(led_keys(), params);
  if (!(params.min_area_px < params.max_area_px))
    config::refuse("led.min_area_px", "< led.max_area_px " + shown(params.max_area_px), shown(params.min_area_px));
}

}  // namespace dualeye::led
