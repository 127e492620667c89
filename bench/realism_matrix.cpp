#include "bench/realism_matrix.hpp"

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "engine/stats/quantile.hpp"
#include "host/baseline/versus_baseline.hpp"
#include "host/io/image_view.hpp"
#include "host/sim/povray.hpp"
#include "host/sim/realism.hpp"
#include "host/sim/renderer.hpp"
#include "host/sim/scenarios.hpp"

namespace dualeye::bench {
namespace {

std::string cells(const baseline::MethodErrors& m) {
  char text[96];
  if (m.error_mm.empty()) std::snprintf(text, sizeof text, "%5.1f %% | – | –", 100 * m.detected());
  else
    std::snprintf(text, sizeof text, "%5.1f %% | %+.2f | %.2f", 100 * m.detected(), stats::median(m.bias_mm),
                  stats::median(m.error_mm));
  return text;
}

void print(const baseline::VersusBaseline& v, const std::string& name, double depth_mm) {
  std::printf("| %s | %.0f | %s | %s |\n", name.c_str(), depth_mm, cells(v.tracker()).c_str(),
              cells(v.baseline()).c_str());
  std::fflush(stdout);
}

// The pool scenario's sway moved to rest at depth_mm, with `knobs` applied ("" for none) and, when plate_s > 0,
// the occluding plate over the red sphere for that long from 1.5 s.
void run_sim(const std::string& name, const std::string& knobs, double depth_mm, double plate_s, int frames) {
  sim::RenderScenario s = sim::find_render_scenario("pool");
  if (!knobs.empty()) sim::apply_realism(s.scene, knobs);
  const sim::StereoRenderer renderer(s.scene);
  const int score_from = static_cast<int>(s.fps);  // the first second
  baseline::VersusBaseline scorer(s.scene.rig, s.scene.marker, score_from);
  for (int i = 0; i < frames; ++i) {
    const double t = i / s.fps;
    Transform truth = s.T_cam_marker(t);
    truth.translation_mm.z() += depth_mm - s.T_cam_marker(0).translation_mm.z();
    const bool plated = plate_s > 0 && t >= 1.5 && t < 1.5 + plate_s;
    const std::vector<sim::Panel> plate = plated ? sim::occluding_plate(s.scene, truth, 0) : std::vector<sim::Panel>{};
    const sim::StereoFrame images = renderer.render(truth, 1000 + i, {}, plate);
    scorer.frame(i, truth, view_of(images.left), view_of(images.right));
  }
  print(scorer, name, depth_mm);
}

void run_povray(const sim::PovCondition& c, const std::string& cache) {
  const sim::PovSetup setup = sim::povray_setup();
  const int score_from = static_cast<int>(c.fps);  // the first second
  TrackerConfig config;
  config.refine.pixel_encoding = sim::pixel_encoding(c);  // the tracker told what the frames are, as a user would
  baseline::VersusBaseline scorer(setup.rig, setup.marker, score_from, config);
  double depth_sum = 0;
  sim::render_povray_sequence(c, setup, c.frames, 1, cache, [&](const sim::SequenceFrame& f) {
    scorer.frame(f.index, f.T_cam_marker, view_of(f.images.left), view_of(f.images.right));
    depth_sum += f.T_cam_marker.translation_mm.z();
  });
  print(scorer, "POV-Ray " + c.name, depth_sum / c.frames);
}

}  // namespace

void print_realism_matrix(int sim_frames, const std::string& povray_cache) {
  std::printf("host/sim: the pool sway at each depth, %d frames at 30 fps; POV-Ray: each condition's own sequence "
              "(docs/povray-corpus.md). Scored from 1 s on. Per method: detected | median depth bias z (mm) | "
              "median position error (mm)\n\n",
              sim_frames);
  std::printf("| condition | depth mm | dualeye: detected | dualeye: bias | dualeye: median | baseline: detected | "
              "baseline: bias | baseline: median |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  std::vector<std::pair<std::string, std::string>> rows = {{"clean", ""}};
  for (const sim::RealismKnob& k : sim::realism_knobs()) rows.push_back({k.name, k.name});
  rows.push_back({"all knobs", "all"});
  for (double depth : {550.0, 850.0}) {
    for (const auto& [name, knobs] : rows) run_sim(name, knobs, depth, 0, sim_frames);
    run_sim("all knobs, plate over red 1.7 s", "all", depth, 1.7, sim_frames);
  }
  for (const sim::PovCondition& c : sim::povray_conditions()) run_povray(c, povray_cache);
}

}  // namespace dualeye::bench
