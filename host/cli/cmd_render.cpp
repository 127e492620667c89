// `dualeye render`: a synthetic stereo sequence with its truth, in the layout `track` reads. The simulator
// renders the frames; saving them and reporting progress are the CLI's.
#include <cstdint>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "host/cli/commands.hpp"
#include "dualeye/errors.hpp"
#include "host/io/progress.hpp"
#include "host/io/sequence_writer.hpp"
#include "host/sim/realism.hpp"
#include "host/sim/scenarios.hpp"

namespace dualeye::cli {
namespace {

struct RenderOptions {
  std::string scenario = "pool", out, realism;
  int frames = -1;
  std::uint64_t seed = 1;
  bool list = false;
};

int run_render(const RenderOptions& o) {
  if (o.list) {
    for (const sim::RenderScenario& s : sim::render_scenarios())
      std::printf("%-14s %s\n", s.name.c_str(), s.description.c_str());
    std::printf("realism knobs (--realism NAME[,NAME...] or all):\n");
    for (const sim::RealismKnob& k : sim::realism_knobs())
      std::printf("  %-12s %s\n", k.name.c_str(), k.description.c_str());
    return 0;
  }
  sim::RenderScenario scenario = sim::find_render_scenario(o.scenario);
  try {
    if (!o.realism.empty()) sim::apply_realism(scenario.scene, o.realism);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("render: --realism: ") + e.what());
  }
  // Not CLI11's required(): --list needs no output folder.
  if (o.out.empty()) throw UsageError("render: --out DIR is required");
  const int frames = o.frames < 0 ? scenario.frames : o.frames;
  SequenceWriter writer(o.out, scenario.scene.rig, scenario.scene.marker);
  Progress progress("render " + scenario.name, frames);
  sim::render_sequence(scenario, frames, o.seed, [&](const sim::SequenceFrame& f) {
    writer.write(f.index, f.time_s, f.T_cam_marker, f.images.left, f.images.right);
    progress.update(f.index + 1);
  });
  writer.finish();
  progress.finish(frames);
  return 0;
}

}  // namespace

Runner add_render_command(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render", "render a synthetic stereo sequence (left/%04d.png, right/%04d.png, calib.yml, marker.yml, truth.csv)");
  cmd->add_option("--scenario", o->scenario, "scenario name (see --list)")->capture_default_str();
  cmd->add_option("--out", o->out, "output folder, created if missing");
  cmd->add_option("--frames", o->frames, "number of frames (default: the scenario's)")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--seed", o->seed, "sensor noise seed")->capture_default_str();
  cmd->add_option("--realism", o->realism, "realism knobs applied to the scenario's scene, comma-separated, or all");
  cmd->add_flag("--list", o->list, "list the scenarios and the realism knobs with one line each");
  return [o] { return run_render(*o); };
}

}  // namespace dualeye::cli
