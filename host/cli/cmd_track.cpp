// `dualeye track`: stereo frames in, one pose per frame out (CSV or JSONL), optionally an overlay, and one
// summary line on stderr at the end of a run that succeeded.
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "dualeye/tracker.hpp"
#include "engine/stats/quantile.hpp"
#include "host/cli/commands.hpp"
#include "host/cli/option_checks.hpp"
#include "host/cli/stereo_inputs.hpp"
#include "host/io/image_view.hpp"
#include "host/io/number_format.hpp"
#include "host/io/overlay_drawing.hpp"
#include "host/io/overlay_writer.hpp"
#include "host/io/pose_writer.hpp"
#include "host/io/progress.hpp"

namespace dualeye::cli {
namespace {

struct TrackOptions {
  StereoInputOptions in;
  std::string out, overlay;
  long frames = -1;
};

// What the run's rows add up to, as one line: "track: 40 frames, 38 detected, median fitness 0.912, median
// 31.2 ms per frame" (the tracker's frame_ms, the column of that name). Medians of the rows the pose output
// has, so a script can check the line against the file.
class TrackSummary {
 public:
  void add(const TrackResult& r) {
    fitness_.push_back(r.fitness);
    frame_ms_.push_back(r.times.frame_ms);
    detected_ += r.detected ? 1 : 0;
  }
  std::string line() const {
    return "track: " + std::to_string(fitness_.size()) + " frames, " + std::to_string(detected_) +
           " detected, median fitness " + fixed(stats::median(fitness_), 3) + ", median " +
           fixed(stats::median(frame_ms_), 1) + " ms per frame";
  }

 private:
  std::vector<double> fitness_, frame_ms_;
  long detected_ = 0;
};

int run_track(const TrackOptions& o) {
  StereoInputs in = open_stereo_inputs(o.in);
  PoseWriter writer(o.out);
  Tracker tracker = make_tracker(in);
  std::optional<OverlayWriter> overlay;
  if (!o.overlay.empty()) overlay.emplace(o.overlay, in.source->fps() > 0 ? in.source->fps() : o.in.fps);

  long total = in.source->frame_count();
  if (o.frames >= 0 && (total < 0 || o.frames < total)) total = o.frames;
  Progress progress("track", total);
  TrackSummary summary;
  // time_s counts from the first frame, whatever the base of the source's clock (a camera's is its uptime).
  const double first_s = in.source->time_s();
  long frame = 0;
  do {
    const double time_s = in.source->time_s() - first_s;
    PoseRow row{frame, time_s, tracker.track(view_of(in.left), view_of(in.right), time_s)};
    writer.write(row);
    summary.add(row.result);
    if (overlay)
      overlay->write(draw_overlay(in.left, in.right, tracker,
                                  {frame, time_s, row.result.T_cam_marker, row.result.fitness, row.result.detected}));
    progress.update(++frame);
  } while ((o.frames < 0 || frame < o.frames) && in.source->read(in.left, in.right));
  progress.finish(frame);
  std::fprintf(stderr, "%s\n", summary.line().c_str());
  return 0;
}

}  // namespace

Runner add_track_command(CLI::App& app) {
  auto o = std::make_shared<TrackOptions>();
  CLI::App* cmd = app.add_subcommand("track", "track the marker through a stereo sequence, one pose per frame");
  add_stereo_input_options(*cmd, o->in);
  cmd->add_option("--out", o->out, "pose output: .csv or .jsonl, or - for JSONL on stdout")->required();
  cmd->add_option("--overlay", o->overlay, "write frames with the model drawn: a video (.avi/.mp4) or a folder");
  cmd->add_option("--frames", o->frames, "stop after N frames")->check(CLI::Range(1L, kMaxFrames));
  cmd->add_option("--fps", o->in.fps,
                  "frame rate of an image sequence, for time_s (default 30); a video, camera or pipeline gives its "
                  "own times")
      ->check(positive_up_to(1000));
  return [o] { return run_track(*o); };
}

}  // namespace dualeye::cli
