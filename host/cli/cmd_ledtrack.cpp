// `dualeye ledtrack`: paper 004's monocular LED-marker positioning. One camera's frames in, one row per frame
// out (CSV or JSONL), and one summary line on stderr at the end of a run that succeeded; `track`'s shape.
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "dualeye/errors.hpp"
#include "engine/stats/quantile.hpp"
#include "host/cli/commands.hpp"
#include "host/cli/option_checks.hpp"
#include "host/files/calibration_file.hpp"
#include "host/files/config_file.hpp"
#include "host/files/led_marker_file.hpp"
#include "host/io/mono_source.hpp"
#include "host/io/number_format.hpp"
#include "host/io/progress.hpp"
#include "host/io/source_clock.hpp"
#include "host/led/led_pipeline.hpp"
#include "host/led/led_pose_writer.hpp"

namespace dualeye::cli {
namespace {

struct LedTrackOptions {
  std::string calib, marker, config, source, out;
  long frames = -1;
  double fps = kDefaultFps;
};

// "ledtrack: 40 frames, 38 identified (pnp), median 5 lights, median 1.9 ms per frame": the medians over the
// identified rows (the lights) and over all rows (the pipeline's time per frame, not written per row).
class LedTrackSummary {
 public:
  void add(const led::LedEstimate& e, double ms) {
    frame_ms_.push_back(ms);
    if (e.identified) lights_.push_back(e.lights);
  }
  std::string line(const std::string& method) const {
    return "ledtrack: " + std::to_string(frame_ms_.size()) + " frames, " + std::to_string(lights_.size()) +
           " identified (" + method + "), median " + (lights_.empty() ? "0" : fixed(stats::median(lights_), 0)) +
           " lights, median " + fixed(stats::median(frame_ms_), 1) + " ms per frame";
  }

 private:
  std::vector<double> frame_ms_, lights_;
};

led::LedParams led_params(const LedTrackOptions& o) {
  return o.config.empty() ? led::LedParams{} : load_config(o.config).led;
}

int run_ledtrack(const LedTrackOptions& o) {
  CameraIntrinsics camera = load_mono_calibration(o.calib);
  const led::LedMarker marker = o.marker.empty() ? led::default_led_marker() : load_led_marker(o.marker);
  const led::LedParams params = led_params(o);
  StampedSource source(open_mono(o.source), o.fps);
  if (!source.grab(0)) throw InputError(o.source + ": no frames");
  cv::Mat frame = source->retrieve(0);
  check_image_size(camera, o.calib, frame.cols, frame.rows);
  const cv::Size size = frame.size();
  led::LedPipeline pipeline(camera, marker, params);
  led::LedPoseWriter writer(o.out);

  long total = source->frame_count();
  if (o.frames >= 0 && (total < 0 || o.frames < total)) total = o.frames;
  Progress progress("ledtrack", total);
  LedTrackSummary summary;
  // time_s counts from the first frame, whatever the base of the source's clock (a camera's is its uptime).
  const double first_s = source.time_s();
  long index = 0;
  while (true) {
    const double time_s = source.time_s() - first_s;
    const auto start = std::chrono::steady_clock::now();
    const led::LedEstimate estimate = pipeline.process(frame, time_s);
    summary.add(estimate, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    writer.write({index, time_s, params.method, estimate});
    progress.update(++index);
    if ((o.frames >= 0 && index >= o.frames) || !source.grab(index)) break;
    frame = source->retrieve(index);
    if (frame.size() != size)
      source->fail(index, "is " + size_text(frame.size()) + ", the first frame " + size_text(size));
  }
  progress.finish(index);
  std::fprintf(stderr, "%s\n", summary.line(params.method).c_str());
  return 0;
}

}  // namespace

Runner add_ledtrack_command(CLI::App& app) {
  auto o = std::make_shared<LedTrackOptions>();
  CLI::App* cmd =
      app.add_subcommand("ledtrack", "position an LED marker from one camera (paper 004), one row per frame");
  cmd->add_option("--calib", o->calib,
                  "one-camera calibration: FileStorage (camera_matrix, distortion_coefficients) or ROS camera_info")
      ->required();
  cmd->add_option("--marker", o->marker, "LED marker YAML (leds, pairs); default: paper 004's five lights");
  cmd->add_option("--config", o->config, "config YAML; ledtrack reads its led section");
  cmd->add_option("--source", o->source, "image pattern (frames/%04d.png), video, camera index or pipeline")
      ->required();
  cmd->add_option("--out", o->out, "output: .csv or .jsonl, or - for JSONL on stdout")->required();
  cmd->add_option("--frames", o->frames, "stop after N frames")->check(CLI::Range(1L, kMaxFrames));
  cmd->add_option("--fps", o->fps,
                  "frame rate of an image sequence, for time_s (default 30); a video, camera or pipeline gives its "
                  "own times")
      ->check(positive_up_to(1000));
  return [o] { return run_ledtrack(*o); };
}

}  // namespace dualeye::cli
