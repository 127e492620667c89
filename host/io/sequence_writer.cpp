#include "host/io/sequence_writer.hpp"

#include <system_error>

#include <Eigen/Geometry>

#include "host/files/calibration_file.hpp"
#include "dualeye/errors.hpp"
#include "host/files/marker_file.hpp"
#include "host/io/image_file.hpp"

namespace dualeye {
namespace {

void make_dir(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string() + ": cannot create: " + ec.message());
}

}  // namespace

SequenceWriter::SequenceWriter(const std::string& out_dir, const StereoRig& rig, const Marker& marker)
    : out_(out_dir), truth_path_((out_ / "truth.csv").string()), truth_(nullptr, &std::fclose) {
  make_dir(out_ / "left");
  make_dir(out_ / "right");
  save_calibration(rig, (out_ / "calib.yml").string());
  save_marker(marker, (out_ / "marker.yml").string());
  truth_.reset(std::fopen(truth_path_.c_str(), "w"));
  if (!truth_) throw InputError(truth_path_ + ": cannot write");
  std::fprintf(truth_.get(), "frame,time_s,x_mm,y_mm,z_mm,qw,qx,qy,qz\n");
}

void SequenceWriter::write(int frame, double time_s, const Transform& T_cam_marker, const cv::Mat& left,
                           const cv::Mat& right) {
  char name[16];
  std::snprintf(name, sizeof name, "%04d.png", frame);
  write_image_file((out_ / "left" / name).string(), left);
  write_image_file((out_ / "right" / name).string(), right);
  const Eigen::Quaterniond q = canonical(T_cam_marker.rotation);
  const Eigen::Vector3d& t = T_cam_marker.translation_mm;
  std::fprintf(truth_.get(), "%d,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", frame, time_s, t.x(), t.y(), t.z(),
               q.w(), q.x(), q.y(), q.z());
}

void SequenceWriter::finish() {
  if (std::fflush(truth_.get()) != 0) throw InputError(truth_path_ + ": cannot write");
}

}  // namespace dualeye
