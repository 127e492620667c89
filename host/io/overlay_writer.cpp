#include "host/io/overlay_writer.hpp"

#include <cstdio>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>

#include "dualeye/errors.hpp"

namespace dualeye {
namespace {

namespace fs = std::filesystem;

bool is_video(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  return ext == ".avi" || ext == ".mp4" || ext == ".mkv";
}

int fourcc_for(const std::string& path) {
  return fs::path(path).extension() == ".mp4" ? cv::VideoWriter::fourcc('m', 'p', '4', 'v')
                                              : cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
}

}  // namespace

OverlayWriter::OverlayWriter(const std::string& path, double fps)
    : path_(path), fps_(fps > 0 ? fps : 25.0), video_(is_video(path)) {  // a video needs a rate; 25 when unknown
  const fs::path folder = video_ ? fs::path(path).parent_path() : fs::path(path);
  std::error_code error;
  if (!folder.empty()) fs::create_directories(folder, error);
  if (error || (!folder.empty() && !fs::is_directory(folder)))
    throw InputError(path + ": cannot create the overlay folder " + folder.string() +
                     (error ? ": " + error.message() : ""));
}

void OverlayWriter::write(const cv::Mat& canvas) {
  if (video_) {
    if (!writer_.isOpened() && !writer_.open(path_, fourcc_for(path_), fps_, canvas.size()))
      throw InputError(path_ + ": cannot create the video");
    writer_.write(canvas);
  } else {
    char name[16];
    std::snprintf(name, sizeof name, "%04ld.png", index_);
    const std::string file = (fs::path(path_) / name).string();
    if (!cv::imwrite(file, canvas)) throw InputError(file + ": cannot write");
  }
  ++index_;
}

}  // namespace dualeye
