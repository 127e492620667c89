// The renderer's realism as named knobs: the physics of imagery that host/sim's defaults do not make (soft small
// highlights, supersampled edges, a sharp lens, lossless frames), each a change of a Scene, for `dualeye render
// --realism` and bench_robustness's realism matrix (each knob alone and all together). Issue 15 measured the
// tracker's depth biased 2.3-5 mm toward the cameras on such imagery; its numbers set the values.
//
// dark-limbs: the lamp beside the cameras, between them, and little ambient light. A sphere's limb then faces
// away from the lamp and gets almost nothing but the water's veil, so its silhouette shrinks toward the lit middle
// in the class segmentation.
//
// highlights: a strong, larger Blinn-Phong highlight (strength 0.6, exponent 40). Its core saturates and loses its
// hue, so a hole opens in the disk's hue class at the mirror point: at 500 mm white on every sphere (65-117 px);
// at 650 mm white on the red sphere, 255, 255, 212-240 on the green and blue (red, which the water eats first,
// falls short); at 800-900 mm the lamp's inverse square and the longer path leave it at 60-90 % of white and
// coloured (red sphere at 900 mm: BGR 157, 180, 226). A strength of about 2 would clip every sphere's core at 900 mm.
//
// blur: a Gaussian point spread function of 1 px before the sensor, as a real lens and port have. It spreads each
// silhouette's edge over about 2.56 sigma (10-90 %) and moves where its class boundary lies.
//
// jpeg: each camera's frame through a JPEG encoder at quality 85, as a compressed camera stream delivers it: 8x8
// block artefacts and chroma subsampling at the edges.
//
// noise: sensor noise of 4 grey levels (Gaussian) instead of the pool's 2.
//
// one-sample: one sample per pixel: a silhouette's edge pixels are all or nothing (aliased), as in a renderer that
// does not anti-alias.
//
// rods: the marker on its support: a 6 mm grey rod from each sphere to a hub 40 mm behind the marker's centre and
// a 120 x 60 mm dark grey mount plate behind the hub. Seen past the spheres they hide the water of the fitness's
// ring and, at an angle, parts of the disks.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "dualeye/pose.hpp"
#include "host/sim/scene.hpp"

namespace dualeye::sim {

struct RealismKnob {
  std::string name;
  std::string description;  // one line, for `dualeye render --list`
  std::function<void(Scene&)> apply;
};

// In the order above.
const std::vector<RealismKnob>& realism_knobs();
// Throws std::invalid_argument listing the known names; "all" is not a knob.
const RealismKnob& find_realism_knob(const std::string& name);
// `names`: knob names separated by commas, or "all" (every knob, in order). Throws std::invalid_argument naming
// an unknown one.
void apply_realism(Scene& scene, const std::string& names);

// An occluding plate larger than a sphere, so that it covers the sphere's ring too: a dark square of side 2.5 x that
// sphere's diameter, 30 mm in front of sphere `sphere` toward the left camera and facing it, for the marker at
// T_cam_marker this frame; in the left camera frame, for StereoRenderer::render's occluders. Throws
// std::invalid_argument for a sphere index the marker does not have.
std::vector<Panel> occluding_plate(const Scene& scene, const Transform& T_cam_marker, int sphere);

}  // namespace dualeye::sim
