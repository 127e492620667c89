// A recording (host/live/stereo_recorder.hpp) played back as a live source for `servo --replay DIR`.
#pragma once

#include <filesystem>
#include <memory>

#include "host/live/live_stereo.hpp"

namespace dualeye::live {

// Every recorded pair in order, lock-step (never a timeout, never a drop), with the recorded left_s, right_s,
// time_s and pair index exactly and the images bit-identical to what was written; `grabbed` is the moment
// next() delivers it; ended after the last. frame_period_s is 1 / recording.json's fps. InputError naming the
// file (and row or line) for a bad recording: frames.csv or recording.json missing or unparsable, or a video
// with fewer or more frames than frames.csv has rows.
std::unique_ptr<LiveStereo> open_replay(const std::filesystem::path& dir);

}  // namespace dualeye::live
