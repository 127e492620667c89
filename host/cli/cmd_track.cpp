// `dualeye track`: stereo frames in, one pose per frame out (CSV or JSONL), optionally an overlay.
#include <optional>
#include <string>

#include "dualeye/tracker.hpp"
#include "host/cli/commands.hpp"
#include "host/cli/option_checks.hpp"
#include "host/cli/stereo_inputs.hpp"
#include "host/io/overlay_writer.hpp"
#include "host/io/pose_writer.hpp"
#include "host/io/progress.hpp"
#include "host/io/image_view.hpp"

namespace dualeye::cli {
namespace {

struct TrackOptions {
  StereoInputOptions in;
  std::string out, overlay;
  long frames = -1;
  double fps = 0;
};

int run_track(const TrackOptions& o) {
  StereoInputs in = open_stereo_inputs(o.in);
  PoseWriter writer(o.out);
  Tracker tracker = make_tracker(in);
  const double fps = o.fps > 0 ? o.fps : (in.source->fps() > 0 ? in.source->fps() : 30.0);
  std::optional<OverlayWriter> overlay;
  if (!o.overlay.empty()) overlay.emplace(o.overlay, fps);

  long total = in.source->frame_count();
  if (o.frames >= 0 && (total < 0 || o.frames < total)) total = o.frames;
  Progress progress("track", total);
  long frame = 0;
  do {
    const double time_s = frame / fps;
    PoseRow row{frame, time_s, tracker.track(view_of(in.left), view_of(in.right), time_s)};
    writer.write(row);
    if (overlay)
      overlay->write(in.left, in.right, in.marker, tracker.project(row.result.T_cam_marker), row.result.fitness);
    progress.update(++frame);
  } while ((o.frames < 0 || frame < o.frames) && in.source->read(in.left, in.right));
  progress.finish(frame);
  return 0;
}

}  // namespace

Runner add_track_command(CLI::App& app) {
  auto o = std::make_shared<TrackOptions>();
  CLI::App* cmd = app.add_subcommand("track", "track the marker through a stereo sequence, one pose per frame");
  add_stereo_input_options(*cmd, o->in);
  cmd->add_option("--out", o->out, "pose output: .csv or .jsonl")->required();
  cmd->add_option("--overlay", o->overlay, "write frames with the model drawn: a video (.avi/.mp4) or a folder");
  cmd->add_option("--frames", o->frames, "stop after N frames")->check(CLI::Range(1L, kMaxFrames));
  cmd->add_option("--fps", o->fps, "frame rate for time_s when the source does not give one (default 30)")
      ->check(positive_up_to(1000));
  return [o] { return run_track(*o); };
}

}  // namespace dualeye::cli
