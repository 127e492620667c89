// The figure of docs/tracking.md, "Lighting adaptation": the pool sequence under the dimming sweep of
// test_adaptation, tracked with the marker's fixed ranges and with adaptation; fitness, position error and the
// left camera's adapted ranges against time. `adaptation_figure [out.png]`.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "dualeye/tracker.hpp"
#include "host/io/image_view.hpp"
#include "host/io/plot.hpp"
#include "host/sim/condition_sweeps.hpp"
#include "host/sim/renderer.hpp"
#include "host/sim/scenarios.hpp"

int main(int argc, char** argv) {
  using namespace dualeye;
  const std::string out = argc > 1 ? argv[1] : "adaptation-dimming.png";
  constexpr int kFrames = 150;
  const sim::RenderScenario& pool = sim::find_render_scenario("pool");
  sim::StereoRenderer renderer(pool.scene);
  TrackerConfig fixed_config;
  fixed_config.adaptation.enabled = false;
  Tracker fixed(pool.scene.rig, pool.scene.marker, fixed_config), adapted(pool.scene.rig, pool.scene.marker, {});

  const std::vector<HueClass>& base = pool.scene.marker.classes;
  TimeFigure fig;
  fig.title = "Lighting adaptation: pool, lamp dimmed to 8 % from 0.7 s to 2.2 s (left camera's ranges)";
  PlotPanel lamp{"lamp intensity", {{"lamp", {}}}}, fitness{"best fitness", {{"fixed ranges", {}}, {"adapted", {}}}, {0.6}};
  PlotPanel error{"position error (mm)", {{"fixed ranges", {}}, {"adapted", {}}}, {}, 0, 40};
  PlotPanel val{"val_min", {}}, sat{"sat_min", {}}, hue{"hue bounds, shift from the marker's (deg)", {}};
  for (const HueClass& c : base) {
    val.series.push_back({c.name, {}});
    sat.series.push_back({c.name, {}});
    hue.series.push_back({c.name + " lo", {}});
    hue.series.push_back({c.name + " hi", {}});
  }
  for (int i = 0; i < kFrames; ++i) {
    const double t = i / pool.fps;
    const sim::Lighting light = sim::dimming_sweep(t, pool.scene.lighting);
    renderer.set_lighting(light);
    const Transform truth = pool.T_cam_marker(t);
    const sim::StereoFrame frame = renderer.render(truth, 1000 + i);
    const TrackResult f = fixed.track(view_of(frame.left), view_of(frame.right));
    const TrackResult a = adapted.track(view_of(frame.left), view_of(frame.right));
    fig.time_s.push_back(t);
    lamp.series[0].y.push_back(light.lamp_intensity);
    fitness.series[0].y.push_back(f.fitness);
    fitness.series[1].y.push_back(a.fitness);
    error.series[0].y.push_back(std::min(40.0, (f.T_cam_marker.translation_mm - truth.translation_mm).norm()));
    error.series[1].y.push_back(std::min(40.0, (a.T_cam_marker.translation_mm - truth.translation_mm).norm()));
    for (std::size_t k = 0; k < base.size(); ++k) {
      const HueClass& c = a.hue_classes[0][k];
      val.series[k].y.push_back(c.val_min);
      sat.series[k].y.push_back(c.sat_min);
      hue.series[2 * k].y.push_back(std::remainder(c.hue_lo_deg - base[k].hue_lo_deg, 360.0));
      hue.series[2 * k + 1].y.push_back(std::remainder(c.hue_hi_deg - base[k].hue_hi_deg, 360.0));
    }
    if (i % 30 == 29)
      std::printf("t %.1f s: fitness fixed %.2f adapted %.2f; val_min %.3f %.3f %.3f\n", t, f.fitness, a.fitness,
                  val.series[0].y.back(), val.series[1].y.back(), val.series[2].y.back());
  }
  fig.panels = {lamp, fitness, error, val, sat, hue};
  write_figure_png(fig, out);
  std::printf("wrote %s\n", out.c_str());
  return 0;
}
