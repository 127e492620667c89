// Overlay output (host/io/overlay_writer): the model is drawn in its own half in the class colour, as images or as
// a video.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "dualeye/errors.hpp"
#include "host/io/overlay_writer.hpp"
#include "support/expect_error.hpp"
#include "support/test_support.hpp"

namespace dualeye {
namespace {

namespace fs = std::filesystem;
using test::error_of;
using test::ScratchDir;
using test::write_text;

TEST(OverlayWriter, DrawsTheModelInItsHalfInTheClassColour) {
  ScratchDir dir("io-overlay");
  const std::string folder = dir / "overlay";
  const Marker marker = default_marker();  // red, green, blue
  const cv::Mat left(120, 160, CV_8UC3, cv::Scalar::all(0)), right = left.clone();
  std::vector<ProjectedSphere> model = {{0, 0, true, 40, 60, 20}, {1, 2, true, 110, 60, 20}, {1, 1, false, 40, 60, 20}};
  {
    OverlayWriter writer(folder, 0);
    writer.write(left, right, marker, model, 0.93);
    writer.write(left, right, marker, model, 0.5);
  }
  EXPECT_TRUE(fs::exists(folder + "/0001.png"));
  const cv::Mat image = cv::imread(folder + "/0000.png");
  ASSERT_EQ(image.size(), cv::Size(320, 120));
  // Sum of each channel along the circle of each sphere: its class colour dominates.
  const auto colour_on_circle = [&](double cx, double cy, double r) {
    cv::Scalar sum;
    for (int k = 0; k < 360; ++k) {
      const cv::Point p(cvRound(cx + r * std::cos(k * M_PI / 180)), cvRound(cy + r * std::sin(k * M_PI / 180)));
      const cv::Vec3b c = image.at<cv::Vec3b>(p);
      sum += cv::Scalar(c[0], c[1], c[2]);
    }
    return sum;
  };
  // Red's range [340, 20] wraps: its centre is hue 0, pure red. Blue's [190, 260] centres on 225, blue with
  // a quarter of green.
  const cv::Scalar red = colour_on_circle(40, 60, 20), blue = colour_on_circle(160 + 110, 60, 20);
  EXPECT_GT(red[2], 10 * (red[0] + red[1] + 1));
  EXPECT_GT(blue[0], 3 * blue[1]);
  EXPECT_GT(blue[1], 10 * (blue[2] + 1));
  EXPECT_EQ(colour_on_circle(160 + 40, 60, 20), cv::Scalar::all(0)) << "an invisible sphere is not drawn";
  EXPECT_EQ(image.at<cv::Vec3b>(60, 40), cv::Vec3b(0, 0, 0)) << "only the outline is drawn";
}

TEST(OverlayWriter, WritesAVideo) {
  ScratchDir dir("io-overlay");
  const std::string path = dir / "overlay.avi";
  {
    OverlayWriter writer(path, 30);
    const cv::Mat frame(48, 64, CV_8UC3, cv::Scalar::all(40));
    for (int i = 0; i < 3; ++i) writer.write(frame, frame, default_marker(), {}, 0.1);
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
