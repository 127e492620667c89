// Frame sources (host/io/frame_source): image sequences, videos and side-by-side frames are paired frame by
// frame, and every missing, corrupt or mismatched frame is an InputError that names the file and the frame.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "dualeye/errors.hpp"
#include "host/io/frame_source.hpp"
#include "support/expect_error.hpp"
#include "support/test_support.hpp"

namespace dualeye {
namespace {

namespace fs = std::filesystem;
using test::error_of;
using test::ScratchDir;
using test::write_text;

class FrameSource : public ::testing::Test {
 protected:
  // Frame i of a side is filled with a grey level that encodes the side and i, to check the pairing.
  static cv::Scalar shade(int side, int i) { return cv::Scalar::all(10 + 100 * side + 10 * i); }

  void write_frames(const std::string& side, int count, cv::Size size = {64, 48}, int first = 0) {
    fs::create_directories(dir_ / side);
    for (int i = first; i < first + count; ++i)
      cv::imwrite(file(side, i), cv::Mat(size, CV_8UC3, shade(side == "right", i)));
  }
  std::string file(const std::string& side, int index) const {
    char name[32];
    std::snprintf(name, sizeof name, "/%04d.png", index);
    return dir_ / side + name;
  }
  std::string pattern(const std::string& side) const { return dir_ / side + "/%04d.png"; }

  // What reading frame 2 of `frames` frames says, with frame 2 removed on `sides`; frames 0 and 1 read.
  std::string error_at_frame_2(int frames, std::initializer_list<const char*> sides) {
    write_frames("left", frames);
    write_frames("right", frames);
    for (const char* side : sides) fs::remove(file(side, 2));
    const auto source = open_stereo_pair(pattern("left"), pattern("right"));
    cv::Mat left, right;
    EXPECT_TRUE(source->read(left, right));
    EXPECT_TRUE(source->read(left, right));
    return error_of<InputError>([&] { source->read(left, right); });
  }

  ScratchDir dir_{"io-frames"};
};

TEST_F(FrameSource, ReadsAPairOfSequencesToTheEnd) {
  write_frames("left", 3);
  write_frames("right", 3);
  const auto source = open_stereo_pair(pattern("left"), pattern("right"));
  EXPECT_EQ(source->frame_count(), 3);
  EXPECT_EQ(source->fps(), 0);
  cv::Mat left, right;
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(source->read(left, right));
    ASSERT_EQ(left.type(), CV_8UC3);
    EXPECT_EQ(left.size(), cv::Size(64, 48));
    EXPECT_EQ(left.at<cv::Vec3b>(0, 0)[0], shade(0, i)[0]);
    EXPECT_EQ(right.at<cv::Vec3b>(0, 0)[0], shade(1, i)[0]);
  }
  EXPECT_FALSE(source->read(left, right));
}

TEST_F(FrameSource, SequenceMayStartAtOne) {
  write_frames("left", 2, {64, 48}, 1);
  write_frames("right", 2, {64, 48}, 1);
  const auto source = open_stereo_pair(pattern("left"), pattern("right"));
  cv::Mat left, right;
  ASSERT_TRUE(source->read(left, right));
  EXPECT_EQ(left.at<cv::Vec3b>(0, 0)[0], shade(0, 1)[0]);
}

TEST_F(FrameSource, MissingRightFrameInTheMiddleIsNamed) {
  EXPECT_EQ(error_at_frame_2(4, {"right"}), pattern("right") + ": frame 2 missing, but " + file("right", 3) +
                                                       " exists: the sequence has a gap (" + file("right", 2) + ")");
}

// Cutting the sequence at a gap on both sides would drop the frames after it without a word.
TEST_F(FrameSource, GapOnBothSidesIsNamedNotTheEnd) {
  EXPECT_EQ(error_at_frame_2(5, {"left", "right"}), pattern("left") + ": frame 2 missing, but " +
                                                               file("left", 4) + " exists: the sequence has a gap (" +
                                                               file("left", 2) + ")");
}

TEST_F(FrameSource, RightSequenceStartingLaterIsNotPairedOffByOne) {
  write_frames("left", 3, {64, 48}, 0);
  write_frames("right", 3, {64, 48}, 1);
  const auto source = open_stereo_pair(pattern("left"), pattern("right"));
  cv::Mat left, right;
  EXPECT_CONTAINS(error_of<InputError>([&] { source->read(left, right); }), pattern("right") + ": frame 0 missing");
}

TEST_F(FrameSource, SizesThatDifferAreNamed) {
  write_frames("left", 1, {64, 48});
  write_frames("right", 1, {80, 60});
  const auto source = open_stereo_pair(pattern("left"), pattern("right"));
  cv::Mat left, right;
  EXPECT_EQ(error_of<InputError>([&] { source->read(left, right); }), "frame 0: left 64x48 and right 80x60 differ");
}

TEST_F(FrameSource, CorruptImageIsNamed) {
  write_frames("left", 3);
  write_frames("right", 3);
  write_text(file("left", 1), "not a png");
  const auto source = open_stereo_pair(pattern("left"), pattern("right"));
  cv::Mat left, right;
  ASSERT_TRUE(source->read(left, right));
  EXPECT_EQ(error_of<InputError>([&] { source->read(left, right); }),
            pattern("left") + ": frame 1 is not a PNG, JPEG, BMP, TIFF or PNM image (" + file("left", 1) + ")");
  // A PNG cut in half: libpng's own complaint is the reason, and it is not printed beside ours.
  const std::string png = test::read_text(file("left", 0));
  write_text(file("left", 1), png.substr(0, png.size() / 2));
  EXPECT_EQ(error_of<InputError>([&] { source->read(left, right); }),
            pattern("left") + ": frame 1 cannot be decoded: libpng error: Read Error (" + file("left", 1) + ")");
}

TEST_F(FrameSource, SourceThatDoesNotOpenIsNamed) {
  write_frames("right", 1);
  const auto opening = [&](const std::string& left, const std::string& right) {
    return error_of<InputError>([&] { open_stereo_pair(left, right); });
  };
  EXPECT_EQ(opening(pattern("left"), pattern("right")).rfind(pattern("left") + ": cannot open", 0), 0u);
  EXPECT_EQ(opening(pattern("right"), pattern("left")).rfind(pattern("left") + ": cannot open", 0), 0u)
      << "the side that takes the other's first index must exist too";
  const std::string video = dir_ / "missing.avi";
  EXPECT_EQ(error_of<InputError>([&] { open_side_by_side(video); }), video + ": cannot open");
  const std::string bad_pattern = dir_ / "left/%s.png";
  EXPECT_CONTAINS(error_of<InputError>([&] { open_side_by_side(bad_pattern); }), bad_pattern + ": cannot open");
}

TEST_F(FrameSource, GreyImagesAreDeliveredAsBgr) {
  fs::create_directories(dir_ / "grey");
  cv::imwrite(dir_ / "grey/0000.png", cv::Mat(48, 64, CV_8UC1, cv::Scalar(77)));
  write_frames("right", 1);
  const auto source = open_stereo_pair(dir_ / "grey/%04d.png", pattern("right"));
  cv::Mat left, right;
  ASSERT_TRUE(source->read(left, right));
  EXPECT_EQ(left.type(), CV_8UC3);
  EXPECT_EQ(left.at<cv::Vec3b>(5, 5), cv::Vec3b(77, 77, 77));
}

TEST_F(FrameSource, SideBySideIsSplitInHalves) {
  fs::create_directories(dir_ / "sbs");
  cv::Mat both(48, 128, CV_8UC3, cv::Scalar(255, 0, 0));
  both.colRange(64, 128).setTo(cv::Scalar(0, 0, 255));
  cv::imwrite(dir_ / "sbs/0000.png", both);
  const auto source = open_side_by_side(dir_ / "sbs/%04d.png");
  cv::Mat left, right;
  ASSERT_TRUE(source->read(left, right));
  EXPECT_EQ(left.size(), cv::Size(64, 48));
  EXPECT_EQ(right.size(), cv::Size(64, 48));
  EXPECT_EQ(left.at<cv::Vec3b>(10, 63), cv::Vec3b(255, 0, 0));
  EXPECT_EQ(right.at<cv::Vec3b>(10, 0), cv::Vec3b(0, 0, 255));
  EXPECT_FALSE(source->read(left, right));
}

TEST_F(FrameSource, SideBySideOfOddWidthIsAnError) {
  fs::create_directories(dir_ / "sbs");
  cv::imwrite(dir_ / "sbs/0000.png", cv::Mat(48, 129, CV_8UC3, cv::Scalar::all(0)));
  const auto source = open_side_by_side(dir_ / "sbs/%04d.png");
  cv::Mat left, right;
  EXPECT_CONTAINS(error_of<InputError>([&] { source->read(left, right); }), "frame 0 is 129 pixels wide");
}

TEST_F(FrameSource, VideoThatEndsBeforeTheOtherIsNamed) {
  const auto write_video = [&](const std::string& name, int frames) {
    cv::VideoWriter writer(dir_ / name, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, {64, 48});
    ASSERT_TRUE(writer.isOpened());
    for (int i = 0; i < frames; ++i) writer.write(cv::Mat(48, 64, CV_8UC3, shade(0, i)));
  };
  write_video("left.avi", 3);
  write_video("right.avi", 2);
  const auto source = open_stereo_pair(dir_ / "left.avi", dir_ / "right.avi");
  EXPECT_EQ(source->frame_count(), 3);
  EXPECT_DOUBLE_EQ(source->fps(), 10);
  cv::Mat left, right;
  ASSERT_TRUE(source->read(left, right));
  ASSERT_TRUE(source->read(left, right));
  EXPECT_EQ(error_of<InputError>([&] { source->read(left, right); }), dir_ / "right.avi" + ": frame 2 missing");
}

// A video's times are its own (frame / its rate), whatever rate an image sequence would be given; a sequence's
// are frame / the rate it was opened with.
TEST_F(FrameSource, AVideosTimesAreItsFramesOverItsRateAndASequencesOverTheGivenRate) {
  for (const char* side : {"left.avi", "right.avi"}) {
    cv::VideoWriter writer(dir_ / side, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 12.5, {64, 48});
    ASSERT_TRUE(writer.isOpened());
    for (int i = 0; i < 4; ++i) writer.write(cv::Mat(48, 64, CV_8UC3, shade(0, i)));
  }
  write_frames("left", 4);
  write_frames("right", 4);
  const auto video = open_stereo_pair(dir_ / "left.avi", dir_ / "right.avi", 7);
  const auto sequence = open_stereo_pair(pattern("left"), pattern("right"), 7);
  cv::Mat left, right;
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(video->read(left, right));
    ASSERT_TRUE(sequence->read(left, right));
    EXPECT_NEAR(video->time_s(), i / 12.5, 1e-9) << "frame " << i;
    EXPECT_NEAR(sequence->time_s(), i / 7.0, 1e-9) << "frame " << i;
  }
}

}  // namespace
}  // namespace dualeye
