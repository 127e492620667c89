// The tracker against the feature-based baseline (host/baseline/) on rendered sequences under the conditions of
// issue 5: other cameras and markers (the render scenarios, the active marker in dark turbid water), a sphere
// hidden for a second, 60 bubbles per frame, glare, a light sweep, a dimming and a silt plume. Per condition:
// the share of frames each method reports a pose for, and its median position error against the rendered truth
// over those frames. `bench_robustness [frames]` prints a Markdown table; `bench_robustness realism [frames]
// [povray-cache]` the realism matrix instead (realism_matrix.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bench/realism_matrix.hpp"
#include "engine/stats/quantile.hpp"
#include "host/baseline/versus_baseline.hpp"
#include "host/io/image_view.hpp"
#include "host/sim/bubbles.hpp"
#include "host/sim/condition_sweeps.hpp"
#include "host/sim/glare.hpp"
#include "host/sim/renderer.hpp"
#include "host/sim/scenarios.hpp"

namespace dualeye {
namespace {

struct Condition {
  std::string name;
  const sim::RenderScenario* scenario;
  std::function<std::vector<int>(int frame)> hidden = [](int) { return std::vector<int>{}; };
  int bubbles = 0;
  int glare_spots = -1;  // -1: no glare; 0: highlights on the spheres only; n: and n glints in the water
  std::function<sim::Lighting(double t, const sim::Lighting& base)> lighting = {};
  std::function<sim::Water(double t, const sim::Water& base)> water = {};
};

// "detected | median" for one method, the table's two cells.
std::string cells(const baseline::MethodErrors& m) {
  char text[64];
  if (m.error_mm.empty()) std::snprintf(text, sizeof text, "%5.1f %% | – ", 100 * m.detected());
  else std::snprintf(text, sizeof text, "%5.1f %% | %.2f", 100 * m.detected(), stats::median(m.error_mm));
  return text;
}

void run(const Condition& c, int frames) {
  const sim::RenderScenario& s = *c.scenario;
  sim::StereoRenderer renderer(s.scene);
  const sim::BubbleField bubbles(c.bubbles, 7);
  std::optional<sim::GlareField> glare;
  if (c.glare_spots >= 0) glare.emplace(c.glare_spots, 7);
  // The first second is acquisition for the GA (the baseline needs none); both are scored after it.
  baseline::VersusBaseline scores(s.scene.rig, s.scene.marker, static_cast<int>(std::ceil(s.fps)));
  for (int i = 0; i < frames; ++i) {
    const double t = i / s.fps;
    const Transform truth = s.T_cam_marker(t);
    if (c.lighting) renderer.set_lighting(c.lighting(t, s.scene.lighting));
    if (c.water) renderer.set_water(c.water(t, s.scene.water));
    sim::StereoFrame frame = renderer.render(truth, 1000 + i, c.hidden(i));
    if (c.bubbles > 0) bubbles.draw(s.scene.rig, truth, t, frame);
    if (glare) glare->draw(renderer.scene(), truth, t, frame, c.hidden(i));
    scores.frame(i, truth, view_of(frame.left), view_of(frame.right));
  }
  std::printf("| %s | %s | %s |\n", c.name.c_str(), cells(scores.tracker()).c_str(),
              cells(scores.baseline()).c_str());
  std::fflush(stdout);
}

}  // namespace
}  // namespace dualeye

int main(int argc, char** argv) {
  using namespace dualeye;
  if (argc > 1 && std::string(argv[1]) == "realism") {
    bench::print_realism_matrix(argc > 2 ? std::atoi(argv[2]) : 90, argc > 3 ? argv[3] : "povray-cache");
    return 0;
  }
  const int frames = argc > 1 ? std::atoi(argv[1]) : 90;
  const sim::RenderScenario& pool = sim::find_render_scenario("pool");
  std::vector<Condition> conditions;
  for (const char* name : {"pool", "turbid", "wide-lens", "big-marker", "dim", "active-dark"})
    conditions.push_back({name, &sim::find_render_scenario(name)});
  const char* colours[] = {"red", "green", "blue"};
  for (int sphere = 0; sphere < 3; ++sphere) {
    // Hidden for one second in the middle of the scored frames.
    conditions.push_back({std::string("pool, ") + colours[sphere] + " hidden 1 s", &pool, [=](int i) {
                            return i >= 45 && i < 75 ? std::vector<int>{sphere} : std::vector<int>{};
                          }});
  }
  Condition bubbles{"pool, 60 bubbles", &pool};
  bubbles.bubbles = 60;
  conditions.push_back(bubbles);
  Condition sweep{"pool, light sweep (lamp 0.15-1.6, ambient 0.05-0.5)", &pool};
  sweep.lighting = sim::sine_sweep;
  conditions.push_back(sweep);
  Condition glare{"pool, glare (highlights on the spheres, 6 glints)", &pool};
  glare.glare_spots = 6;
  conditions.push_back(glare);
  Condition dimming{"pool, lamp dimmed to 8 % over 1.5 s", &pool};
  dimming.lighting = sim::dimming_sweep;
  conditions.push_back(dimming);
  Condition plume{"pool, silt plume (water to 2.5x turbid over 1.5 s)", &pool};
  plume.water = sim::silt_plume;
  conditions.push_back(plume);

  std::printf("%d frames per condition at 30 fps, scored from 1 s on; detection %% | median position error (mm)\n\n",
              frames);
  std::printf("| condition | dualeye: detected | dualeye: median mm | baseline: detected | baseline: median mm |\n");
  std::printf("|---|---|---|---|---|\n");
  for (const Condition& c : conditions) run(c, frames);
  return 0;
}
