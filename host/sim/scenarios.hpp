// Named synthetic sequences for `dualeye render`: a scene plus a marker trajectory. The simulator renders them;
// saving them is the caller's (host/io/sequence_writer.hpp).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dualeye/pose.hpp"
#include "host/sim/renderer.hpp"
#include "host/sim/scene.hpp"

namespace dualeye::sim {

struct RenderScenario {
  std::string name;
  std::string description;  // one line, for `dualeye render --help` / listings
  Scene scene;
  int frames = 90;
  double fps = 30;
  std::function<Transform(double time_s)> T_cam_marker;  // the truth at each frame time
  // Panels in front of the marker at each frame time, in the left camera frame (StereoRenderer::render's
  // occluders); empty: none.
  std::function<std::vector<Panel>(double time_s, const Transform& T_cam_marker)> occluders_cam = {};
};

// Built-in scenarios; the first is the default.
const std::vector<RenderScenario>& render_scenarios();
// Throws std::invalid_argument listing the known names when `name` is not one of them.
const RenderScenario& find_render_scenario(const std::string& name);

// One frame of a rendered sequence: its index and time, the truth, both images.
struct SequenceFrame {
  int index = 0;
  double time_s = 0;
  Transform T_cam_marker;
  StereoFrame images;
};

// The sensor noise seed of frame `frame` of a sequence rendered with `seed`.
std::uint64_t frame_seed(std::uint64_t seed, int frame);

// Renders frames 0 .. frames-1 of the scenario, 1/fps apart, with its occluders at each frame's time, and hands
// each to `sink` in order. Frame f's sensor noise comes from (seed, f) alone, so a frame is the same whichever
// frames are rendered around it.
void render_sequence(const RenderScenario& scenario, int frames, std::uint64_t seed,
                     const std::function<void(const SequenceFrame&)>& sink);

}  // namespace dualeye::sim
