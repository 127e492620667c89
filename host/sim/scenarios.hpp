// Named synthetic sequences for `dualeye render`: a scene plus a marker trajectory.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "dualeye/pose.hpp"
#include "host/sim/scene.hpp"

namespace dualeye::sim {

struct RenderScenario {
  std::string name;
  std::string description;  // one line, for `dualeye render --help` / listings
  Scene scene;
  int frames = 90;
  double fps = 30;
  std::function<Transform(double time_s)> T_cam_marker;  // the truth at each frame time
};

// Built-in scenarios; the first is the default.
const std::vector<RenderScenario>& render_scenarios();
// Throws UsageError listing the known names when `name` is not one of them.
const RenderScenario& find_render_scenario(const std::string& name);

// Writes left/%04d.png, right/%04d.png, calib.yml, marker.yml and truth.csv (frame,time_s,x_mm,y_mm,z_mm,
// qw,qx,qy,qz) into out_dir, creating it. `frames` < 0 keeps the scenario's count. Progress on stderr.
void render_sequence(const RenderScenario& scenario, const std::string& out_dir, int frames, std::uint64_t seed);

}  // namespace dualeye::sim
