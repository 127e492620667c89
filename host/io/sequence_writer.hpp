// A stereo sequence on disk in the layout `dualeye track`, `compare` and `gasweep` read: left/%04d.png,
// right/%04d.png, calib.yml, marker.yml and truth.csv (frame,time_s,x_mm,y_mm,z_mm,qw,qx,qy,qz). `dualeye render`
// saves the simulator's frames through it.
#pragma once

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "dualeye/camera.hpp"
#include "dualeye/marker.hpp"
#include "dualeye/pose.hpp"

namespace dualeye {

class SequenceWriter {
 public:
  // Creates out_dir with left/ and right/, writes calib.yml, marker.yml and truth.csv's header. Throws
  // InputError naming the folder or file that cannot be written.
  SequenceWriter(const std::string& out_dir, const StereoRig& rig, const Marker& marker);
  // Frame `frame`'s images as left/%04d.png and right/%04d.png, and its truth row. Throws InputError.
  void write(int frame, double time_s, const Transform& T_cam_marker, const cv::Mat& left, const cv::Mat& right);
  // Flushes truth.csv; throws InputError when it could not be written.
  void finish();

 private:
  std::filesystem::path out_;
  std::string truth_path_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> truth_;
};

}  // namespace dualeye
