// `dualeye track`: stereo frames in, one pose per frame out (CSV or JSONL), optionally an overlay.
#include <optional>
#include <stdexcept>
#include <string>

#include "dualeye/tracker.hpp"
#include "host/cli/commands.hpp"
#include "host/io/calibration_file.hpp"
#include "host/io/config_file.hpp"
#include "host/io/errors.hpp"
#include "host/io/frame_source.hpp"
#include "host/io/marker_file.hpp"
#include "host/io/overlay_writer.hpp"
#include "host/io/pose_writer.hpp"
#include "host/io/progress.hpp"
#include "host/io/image_view.hpp"

namespace dualeye::cli {
namespace {

struct TrackOptions {
  std::string calib, marker, config, left, right, sbs, out, overlay, backend;
  long frames = -1;
  double fps = 0;
};


TrackerConfig tracker_config(const TrackOptions& o, StereoRig& rig) {
  TrackerConfig config;
  if (!o.config.empty()) {
    ConfigFile file = load_config(o.config);
    config = file.tracker;
    if (file.T_H_cam) rig.T_H_cam = *file.T_H_cam;
  }
  if (!o.backend.empty()) config.backend = o.backend;
  return config;
}

std::unique_ptr<StereoSource> open_source(const TrackOptions& o) {
  if (!o.sbs.empty()) {
    if (!o.left.empty() || !o.right.empty()) throw UsageError("--sbs excludes --left/--right");
    return open_side_by_side(o.sbs);
  }
  if (o.left.empty() || o.right.empty()) throw UsageError("need --left and --right, or --sbs");
  return open_stereo_pair(o.left, o.right);
}

int run_track(const TrackOptions& o) {
  StereoRig rig = load_calibration(o.calib);
  const Marker marker = load_marker(o.marker);
  const TrackerConfig config = tracker_config(o, rig);
  std::unique_ptr<StereoSource> source = open_source(o);
  PoseWriter writer(o.out);

  cv::Mat left, right;
  if (!source->read(left, right)) throw InputError((o.sbs.empty() ? o.left : o.sbs) + ": no frames");
  check_image_size(rig, o.calib, left.cols, left.rows);

  std::optional<Tracker> tracker;
  try {
    tracker.emplace(rig, marker, config);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const double fps = o.fps > 0 ? o.fps : (source->fps() > 0 ? source->fps() : 30.0);
  std::optional<OverlayWriter> overlay;
  if (!o.overlay.empty()) overlay.emplace(o.overlay, fps);

  long total = source->frame_count();
  if (o.frames >= 0 && (total < 0 || o.frames < total)) total = o.frames;
  Progress progress("track", total);
  long frame = 0;
  do {
    PoseRow row{frame, frame / fps, tracker->track(view_of(left), view_of(right))};
    writer.write(row);
    if (overlay) overlay->write(left, right, marker, tracker->project(row.result.T_cam_marker), row.result.fitness);
    progress.update(++frame);
  } while ((o.frames < 0 || frame < o.frames) && source->read(left, right));
  progress.finish(frame);
  return 0;
}

}  // namespace

Runner add_track_command(CLI::App& app) {
  auto o = std::make_shared<TrackOptions>();
  CLI::App* cmd = app.add_subcommand("track", "track the marker through a stereo sequence, one pose per frame");
  cmd->add_option("--calib", o->calib, "stereo calibration: one FileStorage file, or intrinsics,extrinsics")
      ->required();
  cmd->add_option("--marker", o->marker, "marker YAML (spheres, colors)")->required();
  cmd->add_option("--config", o->config, "tracker config YAML (search, ga, fitness, backend, rig)");
  cmd->add_option("--left", o->left, "left source: image pattern (left/%04d.png), video, camera index, pipeline");
  cmd->add_option("--right", o->right, "right source, as --left");
  cmd->add_option("--sbs", o->sbs, "one side-by-side stereo source instead of --left/--right");
  cmd->add_option("--out", o->out, "pose output: .csv or .jsonl")->required();
  cmd->add_option("--overlay", o->overlay, "write frames with the model drawn: a video (.avi/.mp4) or a folder");
  cmd->add_option("--backend", o->backend, "fitness backend: auto | cpu | reference | simd | vulkan (overrides the config)");
  cmd->add_option("--frames", o->frames, "stop after N frames");
  cmd->add_option("--fps", o->fps, "frame rate for time_s when the source does not give one (default 30)");
  return [o] { return run_track(*o); };
}

}  // namespace dualeye::cli
