// `dualeye servo`: the live loop on the vehicle. Stereo cameras (or a replayed recording) in, the tracker, the
// docking strategy and the controller, commands out to the thruster-driver plug-in; run.csv, summary.json and
// report.png into --out, --record also both raw streams; the pose to MAVLink and JSON lines as configured.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "host/cli/commands.hpp"
#include "host/cli/option_checks.hpp"
#include "host/dock/dock_setup.hpp"
#include "host/dock/report.hpp"
#include "host/dock/run_csv.hpp"
#include "host/files/calibration_file.hpp"
#include "dualeye/errors.hpp"
#include "host/files/marker_file.hpp"
#include "host/io/output_dir.hpp"
#include "host/live/live_stereo.hpp"
#include "host/live/replay.hpp"
#include "host/live/stereo_recorder.hpp"
#include "host/servo/pose_outputs.hpp"
#include "host/servo/replay_plan.hpp"
#include "host/servo/servo_loop.hpp"
#include "host/servo/servo_summary.hpp"
#include "host/servo/stop_signal.hpp"

namespace dualeye::cli {
namespace {

namespace fs = std::filesystem;

struct ServoOptions {
  std::string calib, marker, config, left, right, sbs, replay, out = "servo-out", backend, mavlink, json;
  std::uint64_t seed = 1;
  double fps = 0;
  bool dry_run = false, record = false;
};

struct Setup {
  servo::ServoSettings settings;
  StereoRig rig;
  Marker marker;
  std::optional<Transform> T_H_cam;
};

Setup load_setup(const ServoOptions& o) {
  Setup s;
  dock::DockSettings& d = s.settings.dock;
  if (!o.config.empty()) {
    const ConfigFile file = dock::apply_config_file(d, o.config);
    s.settings.servo = file.servo;
    s.T_H_cam = file.T_H_cam;
  }
  if (!o.backend.empty()) d.tracker.backend = o.backend;
  d.seed = o.seed;
  s.settings.dry_run = o.dry_run;
  s.settings.calib_file = o.calib;
  s.rig = load_calibration(o.calib);
  if (s.T_H_cam) s.rig.T_H_cam = *s.T_H_cam;
  s.marker = load_marker(o.marker);
  return s;
}

void check_sources(const ServoOptions& o) {
  const int given = (!o.left.empty() || !o.right.empty()) + !o.sbs.empty() + !o.replay.empty();
  if (given != 1) throw UsageError("need one source: --left and --right, --sbs, or --replay");
  if ((!o.left.empty() || !o.right.empty()) && (o.left.empty() || o.right.empty()))
    throw UsageError("--left and --right go together");
  if (!o.replay.empty() && fs::weakly_canonical(o.replay) == fs::weakly_canonical(o.out))
    throw UsageError("--out " + o.out + ": a replay needs its own output folder, not the recording's");
}

std::unique_ptr<live::LiveStereo> open_source(const ServoOptions& o, const ServoConfig& config) {
  live::LiveOptions options;
  options.pair_tolerance_s = config.pair_tolerance_ms / 1000;
  options.fps = o.fps;
  if (!o.replay.empty()) return live::open_replay(fs::path(o.replay) / "record");
  if (!o.sbs.empty()) return live::open_live_side_by_side(o.sbs, options);
  return live::open_live_pair(o.left, o.right, options);
}

int run_servo(const ServoOptions& o) {
  check_sources(o);
  Setup setup = load_setup(o);
  const ServoConfig& config = setup.settings.servo;
  const servo::PoseTargets targets =
      servo::pose_targets(config, setup.settings.dock.config_file, o.mavlink, o.json);
  servo::PoseOutputs outputs(targets, config, default_T_H_cam().rotation, setup.rig.T_H_cam.rotation);
  std::optional<std::vector<servo::PlannedRow>> plan;
  if (!o.replay.empty()) plan = servo::load_replay_plan((fs::path(o.replay) / "run.csv").string());
  const fs::path out = make_output_dir(o.out);

  servo::ServoLoop loop(setup.rig, setup.marker, setup.settings);
  std::unique_ptr<live::LiveStereo> source;
  try {
    source = open_source(o, config);
  } catch (...) {
    loop.send_neutral();  // the driver is loaded: it hears neutral before the program says why it stops
    throw;
  }
  dock::RunCsv csv((out / "run.csv").string(), loop.thrusters(), dock::RunKind::live);
  dock::Report report(nullptr, loop.thrusters(), setup.settings.dock.tracker.fitness.detect_threshold);
  std::optional<live::StereoRecorder> recorder;
  // Uncompressed: FFV1 cannot keep up with two 640x480 streams at 30 fps on a 2-core PC (host/live).
  if (o.record)
    recorder.emplace(make_output_dir(out / "record"), 1.0 / source->frame_period_s(),
                     live::recording::VideoFormat::raw);

  const servo::ServoOutcome outcome = loop.run(
      *source,
      [&](const dock::DockFrame& row, const live::LivePair* pair, const TrackResult* result) {
        csv.write(row);
        report.add(row);
        outputs.send(row, result, pair ? pair->time_s : 0.0);
        if (recorder && pair) recorder->write(*pair);
      },
      servo::stop_on_signals(), plan ? &*plan : nullptr);
  // The capture threads go first: a frame they decode points stderr at a temporary file for that moment
  // (CapturedStderr), and the summary or the error line must not fall into it.
  source.reset();
  if (recorder) recorder->close();
  const std::string summary = servo::summary_line(outcome);
  write_figure_png(report.figure(summary), (out / "report.png").string());
  const servo::ServoRunInfo info{loop.vehicle_name(), loop.controller_name(),
                                 o.dry_run ? "" : setup.settings.dock.driver_path,
                                 o.replay.empty() ? (o.sbs.empty() ? o.left : o.sbs) : o.replay, o.right};
  servo::write_servo_summary_json((out / "summary.json").string(), outcome, info);
  // With --json - the poses own stdout; the summary goes where the progress of other commands goes.
  std::fprintf(outputs.uses_stdout() ? stderr : stdout, "%s\n", summary.c_str());
  if (outcome.error) std::rethrow_exception(outcome.error);
  return 0;
}

}  // namespace

Runner add_servo_command(CLI::App& app) {
  auto o = std::make_shared<ServoOptions>();
  CLI::App* cmd = app.add_subcommand("servo", "the live loop on the vehicle: stereo cameras in, thruster commands out");
  cmd->add_option("--calib", o->calib, "stereo calibration (as track's), with the image size or not")->required();
  cmd->add_option("--marker", o->marker, "marker YAML")->required();
  cmd->add_option("--config", o->config, "config YAML: tracker, control, docking, vehicle, servo sections");
  cmd->add_option("--left", o->left, "left camera: index, device path, GStreamer pipeline, video or image pattern");
  cmd->add_option("--right", o->right, "right camera, as --left");
  cmd->add_option("--sbs", o->sbs, "one side-by-side stereo source instead of --left/--right");
  cmd->add_option("--replay", o->replay, "replay a --record'ed run: its --out folder (record/ and run.csv)");
  cmd->add_option("--out", o->out, "output folder (run.csv, summary.json, report.png), created if missing")
      ->capture_default_str();
  cmd->add_option("--backend", o->backend, "fitness backend (auto | cpu | reference | simd | vulkan)");
  cmd->add_option("--seed", o->seed, "GA seed (a replay needs the recorded run's)")->capture_default_str();
  cmd->add_option("--fps", o->fps, "frame rate of image-sequence sources (default 30)")->check(positive_up_to(1000));
  cmd->add_option("--mavlink", o->mavlink, "host:port for MAVLink pose messages (overrides servo.mavlink.endpoint)");
  cmd->add_option("--json", o->json,
                  "host:port, or - for stdout: one JSON line per frame (overrides servo.json.endpoint)");
  cmd->add_flag("--dry-run", o->dry_run, "load no driver: run.csv logs what would have been sent");
  cmd->add_flag("--record", o->record, "also write both raw streams and their timestamps into --out/record");
  return [o] { return run_servo(*o); };
}

}  // namespace dualeye::cli
