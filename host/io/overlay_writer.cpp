#include "host/io/overlay_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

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

// The centre of the class's hue range (through 0/360 when it wraps) at full saturation and value.
cv::Scalar class_colour(const Marker& marker, int sphere) {
  const int index = marker.spheres.at(sphere).class_index;
  if (index < 0 || index >= static_cast<int>(marker.classes.size())) return {255, 255, 255};
  const HueClass& hue = marker.classes[index];
  const double centre_deg = hue.hue_lo_deg <= hue.hue_hi_deg
                                ? (hue.hue_lo_deg + hue.hue_hi_deg) / 2
                                : std::fmod((hue.hue_lo_deg + hue.hue_hi_deg + 360) / 2, 360);
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(centre_deg / 2, 255, 255)), bgr;  // OpenCV's 8-bit hue is 0..180
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
  return {double(c[0]), double(c[1]), double(c[2])};
}

// Dashed as in the papers' figures, so the image under the model stays visible; dashes about 7 px long at any
// radius, at least 8 round the circle. Each dash has a dark edge, or a red dash on the red sphere it matches
// would vanish.
void dashed_circle(cv::Mat& image, double cx_px, double cy_px, double r_px, const cv::Scalar& colour) {
  constexpr double kPeriodPx = 12, kDashFraction = 0.6;
  constexpr int kShift = 4;  // sub-pixel centre and radius, in 1/16 px
  constexpr double kScale = 1 << kShift;
  const int dashes = std::max(8, cvRound(2 * CV_PI * r_px / kPeriodPx));
  const double step_deg = 360.0 / dashes;
  const cv::Point centre(cvRound(cx_px * kScale), cvRound(cy_px * kScale));
  const cv::Size axes(cvRound(r_px * kScale), cvRound(r_px * kScale));
  for (const auto& [pen, width] : {std::pair{cv::Scalar(20, 20, 20), 4}, std::pair{colour, 2}})
    for (int k = 0; k < dashes; ++k)
      cv::ellipse(image, centre, axes, 0, k * step_deg, (k + kDashFraction) * step_deg, pen, width, cv::LINE_AA,
                  kShift);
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

void OverlayWriter::write(const cv::Mat& left, const cv::Mat& right, const Marker& marker,
                          const std::vector<ProjectedSphere>& model, double fitness) {
  cv::Mat canvas;
  cv::hconcat(left, right, canvas);
  for (const ProjectedSphere& sphere : model) {
    if (!sphere.visible) continue;
    // Drawn into its own half, so a circle near the edge is clipped there rather than spilling over.
    cv::Mat half = sphere.camera == 0 ? canvas.colRange(0, left.cols) : canvas.colRange(left.cols, canvas.cols);
    dashed_circle(half, sphere.cx_px, sphere.cy_px, sphere.r_px, class_colour(marker, sphere.sphere));
  }
  char text[32];
  std::snprintf(text, sizeof text, "fitness %.2f", fitness);
  cv::putText(canvas, text, {10, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.8, {0, 0, 0}, 4, cv::LINE_AA);
  cv::putText(canvas, text, {10, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.8, {255, 255, 255}, 2, cv::LINE_AA);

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
