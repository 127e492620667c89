// What `track` and `fullsearch` both read: calibration, marker, tracker config and a stereo source, from the
// same options with the same meaning, so the two commands cannot drift apart.
#pragma once

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "dualeye/tracker.hpp"
#include "host/io/frame_source.hpp"

namespace dualeye::cli {

struct StereoInputOptions {
  std::string calib, marker, config, left, right, sbs, backend;
  double fps = kDefaultFps;  // the rate of an image sequence, which has none of its own, for its frames' times
  TrackerConfig start;  // what the --config file's keys go over (gasweep: the papers' preset)
};

// --calib, --marker, --config, --left, --right, --sbs, --backend.
void add_stereo_input_options(CLI::App& cmd, StereoInputOptions& o);

struct StereoInputs {
  StereoRig rig;  // image size checked against the first frame
  Marker marker;
  TrackerConfig config;  // the file's, with --backend over it
  std::unique_ptr<StereoSource> source;
  cv::Mat left, right;  // the first frame
};

// Loads and opens everything and reads the first frame. Throws UsageError / InputError naming the file,
// option or frame.
StereoInputs open_stereo_inputs(const StereoInputOptions& o);
// The tracker on those inputs; UsageError when the config is unusable.
Tracker make_tracker(const StereoInputs& in);
// The source as the user named it, for messages.
std::string source_name(const StereoInputOptions& o);

}  // namespace dualeye::cli
