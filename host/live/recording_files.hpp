// The files a recording folder is made of (host/live/stereo_recorder.hpp), named once for the recorder and the
// replay.
#pragma once

#include <filesystem>

namespace dualeye::live::recording {

inline std::filesystem::path left_video(const std::filesystem::path& dir) { return dir / "left.mkv"; }
inline std::filesystem::path right_video(const std::filesystem::path& dir) { return dir / "right.mkv"; }
inline std::filesystem::path frames_csv(const std::filesystem::path& dir) { return dir / "frames.csv"; }
inline std::filesystem::path info_json(const std::filesystem::path& dir) { return dir / "recording.json"; }

}  // namespace dualeye::live::recording
