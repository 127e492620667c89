// The overlay (host/io/overlay_drawing, overlay_writer): on a rendered frame, the axes at the marker origin's
// projection, outlines that never take their sphere's hue, nothing drawn elsewhere; written as images or a video.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "dualeye/errors.hpp"
#include "dualeye/tracker.hpp"
#include "host/io/overlay_drawing.hpp"
#include "host/io/overlay_writer.hpp"
#include "host/sim/renderer.hpp"
#include "support/expect_error.hpp"
#include "support/test_support.hpp"

namespace dualeye {
namespace {

namespace fs = std::filesystem;
using test::error_of;
using test::ScratchDir;
using test::write_text;

// A rendered frame of the default scene and the overlay drawn on it at the true pose.
class OverlayDrawing : public ::testing::Test {
 protected:
  OverlayDrawing() : tracker_(scene_.rig, scene_.marker, cpu_config()) {
    frame_ = sim::StereoRenderer(scene_).render(T_cam_marker_, 3);
    cv::hconcat(frame_.left, frame_.right, plain_);
    drawn_ = draw_overlay(frame_.left, frame_.right, tracker_, {12, 0.4, T_cam_marker_, 0.97, true});
    cv::Mat diff;
    cv::absdiff(plain_, drawn_, diff);
    cv::cvtColor(diff, changed_, cv::COLOR_BGR2GRAY);
    changed_ = changed_ > 0;
  }
  static TrackerConfig cpu_config() {
    TrackerConfig config;
    config.backend = "cpu";
    return config;
  }
  // Where `point_marker` (marker frame, mm) lands in camera `camera` (0 left, 1 right), in the side-by-side picture.
  cv::Point2d project(int camera, const Eigen::Vector3d& point_marker) const {
    const StereoRig& rig = scene_.rig;
    const Transform T = camera == 0 ? T_cam_marker_ : rig.T_right_left * T_cam_marker_;
    const CameraIntrinsics& c = camera == 0 ? rig.left : rig.right;
    const Eigen::Vector3d X = T.apply(point_marker);
    std::vector<cv::Point2d> out;
    cv::projectPoints(std::vector<cv::Point3d>{{X.x(), X.y(), X.z()}}, cv::Vec3d::all(0), cv::Vec3d::all(0),
                      cv::Matx33d(c.fx_px, 0, c.cx_px, 0, c.fy_px, c.cy_px, 0, 0, 1), c.distortion, out);
    return out[0] + cv::Point2d(camera * frame_.left.cols, 0);
  }
  bool changed(cv::Point p) const { return changed_.at<unsigned char>(p) != 0; }

  sim::Scene scene_ = sim::default_scene();
  // Turned 15 degrees about y so that no axis points straight at the camera.
  Transform T_cam_marker_{Eigen::Quaterniond(Eigen::AngleAxisd(15 * M_PI / 180, Eigen::Vector3d::UnitY())),
                          Eigen::Vector3d(0, 20, 650)};
  Tracker tracker_;
  sim::StereoFrame frame_;
  cv::Mat plain_, drawn_, changed_;
};

// Whether a pixel falls in a hue class, by the class's definition (include/dualeye/marker.hpp), worked out here.
bool in_class(const cv::Vec3b& bgr, const HueClass& c) {
  const double b = bgr[0] / 255.0, g = bgr[1] / 255.0, r = bgr[2] / 255.0;
  const double max = std::max({r, g, b}), min = std::min({r, g, b}), chroma = max - min;
  if (max <= 0 || chroma / max < c.sat_min || max < c.val_min || chroma <= 0) return false;
  double hue = max == r ? 60 * std::fmod((g - b) / chroma + 6, 6) : max == g ? 60 * ((b - r) / chroma + 2)
                                                                             : 60 * ((r - g) / chroma + 4);
  return c.hue_lo_deg <= c.hue_hi_deg ? hue >= c.hue_lo_deg && hue <= c.hue_hi_deg
                                      : hue >= c.hue_lo_deg || hue <= c.hue_hi_deg;
}

// The axes start at the marker origin's projection in each view and run along the projected axes; nothing changes
// in the picture but the axes, the sphere outlines, the text block and the L / R labels.
TEST_F(OverlayDrawing, AxesStartAtTheMarkerOriginAndOnlyTheExpectedPixelsChange) {
  double length_mm = 0;  // the marker's extent: the farthest sphere surface from the origin
  for (const Sphere& s : scene_.marker.spheres)
    length_mm = std::max(length_mm, s.center_marker_mm.norm() + s.diameter_mm / 2);
  const int width = frame_.left.cols;
  cv::Mat expected(drawn_.size(), CV_8UC1, cv::Scalar(0));
  for (int camera = 0; camera < 2; ++camera) {
    const cv::Point2d origin = project(camera, Eigen::Vector3d::Zero());
    EXPECT_TRUE(changed(origin)) << "camera " << camera;
    for (int axis = 0; axis < 3; ++axis) {
      const cv::Point2d end = project(camera, Eigen::Vector3d::Unit(axis) * length_mm);
      EXPECT_TRUE(changed((origin + end) / 2)) << "camera " << camera << " axis " << axis;
      cv::line(expected, origin, end, 255, 8);
    }
    cv::rectangle(expected, {camera * width + width - 40, 0}, {camera * width + width - 1, 42}, 255, cv::FILLED);
  }
  for (const ProjectedSphere& p : tracker_.project(T_cam_marker_))
    if (p.visible)
      cv::circle(expected, {cvRound(p.cx_px) + p.camera * width, cvRound(p.cy_px)}, cvRound(p.r_px), 255, 9);
  const cv::Rect text(0, 0, 540, 84);
  expected(text).setTo(255);
  EXPECT_GT(cv::countNonZero(changed_(text)), 300) << "the text block is drawn";
  cv::Mat unexpected = changed_ & ~expected;
  EXPECT_EQ(cv::countNonZero(unexpected), 0) << "pixels changed away from the axes, outlines, text and labels";
}

// No outline pixel reads as its sphere's own class, however it lies over the sphere.
TEST_F(OverlayDrawing, OutlinesAreNotInTheirSpheresOwnClass) {
  const int width = frame_.left.cols;
  cv::Mat axes(drawn_.size(), CV_8UC1, cv::Scalar(0));  // near the axes, where their own colours are drawn
  for (int camera = 0; camera < 2; ++camera)
    for (int axis = 0; axis < 3; ++axis)
      cv::line(axes, project(camera, Eigen::Vector3d::Zero()), project(camera, Eigen::Vector3d::Unit(axis) * 90),
               255, 9);
  for (const ProjectedSphere& p : tracker_.project(T_cam_marker_)) {
    if (!p.visible) continue;
    const Sphere& sphere = scene_.marker.spheres[p.sphere];
    const HueClass& own = scene_.marker.classes[sphere.class_index];
    cv::Mat ring(drawn_.size(), CV_8UC1, cv::Scalar(0));
    cv::circle(ring, {cvRound(p.cx_px) + p.camera * width, cvRound(p.cy_px)}, cvRound(p.r_px), 255, 7);
    int outline = 0, in_own = 0, sphere_before = 0;
    for (int y = 0; y < ring.rows; ++y)
      for (int x = 0; x < ring.cols; ++x) {
        if (!ring.at<unsigned char>(y, x) || axes.at<unsigned char>(y, x)) continue;
        sphere_before += in_class(plain_.at<cv::Vec3b>(y, x), own);
        if (!changed({x, y})) continue;
        ++outline;
        in_own += in_class(drawn_.at<cv::Vec3b>(y, x), own);
      }
    SCOPED_TRACE(sphere.color + " camera " + std::to_string(p.camera));
    EXPECT_GT(sphere_before, 20) << "the ring lies partly on the sphere itself";
    EXPECT_GT(outline, 50);
    EXPECT_EQ(in_own, 0) << "of " << outline << " outline pixels";
  }
}

TEST(OverlayWriter, WritesAVideo) {
  ScratchDir dir("io-overlay");
  const std::string path = dir / "overlay.avi";
  {
    OverlayWriter writer(path, 30);
    const cv::Mat frame(48, 64, CV_8UC3, cv::Scalar::all(40));
    cv::Mat both;
    cv::hconcat(frame, frame, both);
    for (int i = 0; i < 3; ++i) writer.write(both);
  }
  cv::VideoCapture video(path);
  ASSERT_TRUE(video.isOpened());
  EXPECT_EQ(video.get(cv::CAP_PROP_FRAME_COUNT), 3);
  EXPECT_EQ(video.get(cv::CAP_PROP_FRAME_WIDTH), 128);
}

TEST(OverlayWriter, FolderThatCannotBeCreatedIsNamed) {
  ScratchDir dir("io-overlay");
  const std::string file = dir / "a-file";
  write_text(file, "x");
  EXPECT_CONTAINS(error_of<InputError>([&] { OverlayWriter writer(file + "/overlay", 0); }), file + "/overlay");
  EXPECT_CONTAINS(error_of<InputError>([&] { OverlayWriter writer(file + "/overlay.avi", 0); }), file + "/overlay.avi");
}

}  // namespace
}  // namespace dualeye
