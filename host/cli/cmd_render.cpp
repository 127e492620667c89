// `dualeye render`: a synthetic stereo sequence with its truth, in the layout `track` reads. The simulator or
// POV-Ray (--renderer povray) renders the frames; saving them and reporting progress are the CLI's. With --led, the
// LED marker's one-camera sequences instead (host/cli/render_led.hpp).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>

#include "host/cli/commands.hpp"
#include "host/cli/render_led.hpp"
#include "dualeye/errors.hpp"
#include "host/io/progress.hpp"
#include "host/io/sequence_writer.hpp"
#include "host/sim/led_sequences.hpp"
#include "host/sim/povray.hpp"
#include "host/sim/realism.hpp"
#include "host/sim/scenarios.hpp"

namespace dualeye::cli {
namespace {

struct RenderOptions {
  std::string renderer = "sim", scenario, out, realism, led;
  int frames = -1;
  std::uint64_t seed = 1;
  bool list = false, renderer_given = false;
};

template <class Scenarios>
bool has_name(const Scenarios& scenarios, const std::string& name) {
  return std::any_of(scenarios.begin(), scenarios.end(), [&](const auto& s) { return s.name == name; });
}

// An unknown name is refused with the asked renderer's list; a scenario of one renderer asked of the other is a
// usage error naming both.
void check_scenario(const RenderOptions& o) {
  const bool povray = o.renderer == "povray", povray_name = has_name(sim::povray_conditions(), o.scenario);
  if (!povray_name && !has_name(sim::render_scenarios(), o.scenario))
    povray ? (void)sim::find_povray_condition(o.scenario) : (void)sim::find_render_scenario(o.scenario);
  if (povray != povray_name)
    throw UsageError("render: --scenario " + o.scenario + " is a " + (povray ? "sim" : "povray") +
                     " scenario, not one of --renderer " + o.renderer + "'s");
}

void save_sequence(const RenderOptions& o, const std::string& name, int frames, const StereoRig& rig,
                   const Marker& marker,
                   const std::function<void(const std::function<void(const sim::SequenceFrame&)>&)>& render) {
  SequenceWriter writer(o.out, rig, marker);
  Progress progress("render " + name, frames);
  render([&](const sim::SequenceFrame& f) {
    writer.write(f.index, f.time_s, f.T_cam_marker, f.images.left, f.images.right);
    progress.update(f.index + 1);
  });
  writer.finish();
  progress.finish(frames);
}

int run_render(const RenderOptions& o) {
  if (o.list) {
    for (const sim::RenderScenario& s : sim::render_scenarios())
      std::printf("%-14s %s\n", s.name.c_str(), s.description.c_str());
    for (const sim::PovCondition& c : sim::povray_conditions())
      std::printf("%-14s %s\n", c.name.c_str(), c.description.c_str());
    std::printf("realism knobs (--realism NAME[,NAME...] or all; sim scenarios only):\n");
    for (const sim::RealismKnob& k : sim::realism_knobs())
      std::printf("  %-12s %s\n", k.name.c_str(), k.description.c_str());
    std::printf("LED conditions (--led NAME[,NAME...] or all; one camera, frame_%%04d.png):\n");
    for (const sim::LedCondition& c : sim::led_conditions())
      std::printf("  %-17s %s\n", c.name.c_str(), c.description.c_str());
    return 0;
  }
  if (!o.led.empty()) {
    // The LED sequences have their own camera, marker and look: the stereo options do not apply to them.
    if (!o.scenario.empty() || o.renderer_given || !o.realism.empty())
      throw UsageError("render: --led takes none of --scenario, --renderer and --realism");
    if (o.out.empty()) throw UsageError("render: --out DIR is required");
    return run_render_led(o.led, o.out, o.frames, o.seed);
  }
  RenderOptions opt = o;
  if (opt.scenario.empty()) opt.scenario = o.renderer == "povray" ? "pov-pool" : "pool";
  check_scenario(opt);
  // Not CLI11's required(): --list needs no output folder.
  if (opt.out.empty()) throw UsageError("render: --out DIR is required");
  if (opt.renderer == "povray") {
    // POV-Ray's conditions carry their own realism, written into their scene text.
    if (!opt.realism.empty()) throw UsageError("render: --realism applies to --renderer sim only");
    const sim::PovCondition& c = sim::find_povray_condition(opt.scenario);
    const sim::PovSetup setup = sim::povray_setup();
    const int frames = opt.frames < 0 ? c.frames : opt.frames;
    // The cache is shared by every render of the corpus on this machine: a rerun renders nothing.
    const std::string cache = (std::filesystem::temp_directory_path() / "dualeye-povray").string();
    save_sequence(opt, c.name, frames, setup.rig, setup.marker,
                  [&](const auto& sink) { sim::render_povray_sequence(c, setup, frames, opt.seed, cache, sink); });
    // POV-Ray's PNGs are sRGB-encoded, host/sim's are not: the config that tells track so.
    const std::string config = (std::filesystem::path(opt.out) / "config.yml").string();
    std::ofstream file(config);
    file << "refine: {pixel_encoding: " << sim::pixel_encoding(c) << "}\n";
    if (!file.flush()) throw InputError("render: cannot write " + config);
    return 0;
  }
  sim::RenderScenario scenario = sim::find_render_scenario(opt.scenario);
  try {
    if (!opt.realism.empty()) sim::apply_realism(scenario.scene, opt.realism);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("render: --realism: ") + e.what());
  }
  const int frames = opt.frames < 0 ? scenario.frames : opt.frames;
  save_sequence(opt, scenario.name, frames, scenario.scene.rig, scenario.scene.marker,
                [&](const auto& sink) { sim::render_sequence(scenario, frames, opt.seed, sink); });
  return 0;
}

}  // namespace

Runner add_render_command(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render", "render a synthetic stereo sequence (left/%04d.png, right/%04d.png, calib.yml, marker.yml, truth.csv)");
  CLI::Option* renderer =
      cmd->add_option("--renderer", o->renderer, "sim (the simulator) or povray (the POV-Ray corpus, pov-* scenarios)")
          ->check(CLI::IsMember({"sim", "povray"}))
          ->capture_default_str();
  cmd->add_option("--scenario", o->scenario, "scenario name (see --list; default pool, or pov-pool with povray)");
  cmd->add_option("--out", o->out, "output folder, created if missing");
  cmd->add_option("--frames", o->frames, "number of frames (default: the scenario's)")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--seed", o->seed, "sensor noise seed")->capture_default_str();
  cmd->add_option("--realism", o->realism,
                  "realism knobs applied to a sim scenario's scene, comma-separated, or all");
  cmd->add_option("--led", o->led,
                  "LED marker conditions, comma-separated, or all: OUT/<condition>/frame_%04d.png and truth.csv");
  cmd->add_flag("--list", o->list, "list the scenarios, the realism knobs and the LED conditions with one line each");
  return [o, renderer] {
    o->renderer_given = renderer->count() > 0;
    return run_render(*o);
  };
}

}  // namespace dualeye::cli
