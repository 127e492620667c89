// The files a recording folder is made of (host/live/stereo_recorder.hpp), named once for the recorder and the
// replay.
#pragma once

#include <filesystem>
#include <string>

namespace dualeye::live::recording {

// How the two videos are stored, named in recording.json's "video".
enum class VideoFormat {
  ffv1,  // FFV1 in .mkv: lossless and compressed, but about 37 ms a 640x480 frame here, one core
  raw,   // uncompressed BGRA in .avi (fourcc RGBA): about 5 ms a 640x480 frame, 1.2 MB each
};
inline const char* format_name(VideoFormat format) { return format == VideoFormat::ffv1 ? "ffv1" : "raw"; }
inline std::filesystem::path video(const std::filesystem::path& dir, const std::string& side, VideoFormat format) {
  return dir / (side + (format == VideoFormat::ffv1 ? ".mkv" : ".avi"));
}
inline std::filesystem::path frames_csv(const std::filesystem::path& dir) { return dir / "frames.csv"; }
inline std::filesystem::path info_json(const std::filesystem::path& dir) { return dir / "recording.json"; }

}  // namespace dualeye::live::recording
