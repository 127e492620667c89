#include "host/cli/stereo_inputs.hpp"

#include <stdexcept>

#include "host/files/calibration_file.hpp"
#include "host/files/config_file.hpp"
#include "dualeye/errors.hpp"
#include "host/files/marker_file.hpp"

namespace dualeye::cli {
namespace {

TrackerConfig tracker_config(const StereoInputOptions& o, StereoRig& rig) {
  TrackerConfig config = o.start;
  if (!o.config.empty()) {
    ConfigFile file = load_config(o.config, o.start);
    config = file.tracker;
    if (file.T_H_cam) rig.T_H_cam = *file.T_H_cam;
  }
  if (!o.backend.empty()) config.backend = o.backend;
  return config;
}

std::unique_ptr<StereoSource> open_source(const StereoInputOptions& o) {
  if (!o.sbs.empty()) {
    if (!o.left.empty() || !o.right.empty()) throw UsageError("--sbs excludes --left/--right");
    return open_side_by_side(o.sbs, o.fps);
  }
  if (o.left.empty() || o.right.empty()) throw UsageError("need --left and --right, or --sbs");
  return open_stereo_pair(o.left, o.right, o.fps);
}

}  // namespace

void add_stereo_input_options(CLI::App& cmd, StereoInputOptions& o) {
  cmd.add_option("--calib", o.calib, "stereo calibration: one FileStorage file, or intrinsics,extrinsics")
      ->required();
  cmd.add_option("--marker", o.marker, "marker YAML (spheres, colors)")->required();
  cmd.add_option("--config", o.config, "tracker config YAML (search, ga, fitness, backend, rig)");
  cmd.add_option("--left", o.left, "left source: image pattern (left/%04d.png), video, camera index, pipeline");
  cmd.add_option("--right", o.right, "right source, as --left");
  cmd.add_option("--sbs", o.sbs, "one side-by-side stereo source instead of --left/--right");
  cmd.add_option("--backend", o.backend,
                 "fitness backend: auto | cpu | reference | simd | vulkan (overrides the config)");
}

StereoInputs open_stereo_inputs(const StereoInputOptions& o) {
  StereoInputs in;
  in.rig = load_calibration(o.calib);
  in.marker = load_marker(o.marker);
  in.config = tracker_config(o, in.rig);
  in.source = open_source(o);
  if (!in.source->read(in.left, in.right)) throw InputError(source_name(o) + ": no frames");
  check_image_size(in.rig, o.calib, in.left.cols, in.left.rows);
  return in;
}

Tracker make_tracker(const StereoInputs& in) {
  try {
    return Tracker(in.rig, in.marker, in.config);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

std::string source_name(const StereoInputOptions& o) { return o.sbs.empty() ? o.left : o.sbs; }

}  // namespace dualeye::cli
