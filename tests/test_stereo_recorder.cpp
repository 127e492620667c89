// Recording a live run and replaying it (host/live/stereo_recorder, host/live/replay): the replay gives back
// every pair with bit-identical images and exactly the recorded times, and a damaged recording is an
// InputError naming the file and the row.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "dualeye/errors.hpp"
#include "host/live/live_stereo.hpp"
#include "host/live/replay.hpp"
#include "host/live/stereo_recorder.hpp"
#include "support/expect_error.hpp"
#include "support/test_support.hpp"

namespace dualeye::live {
namespace {

using namespace std::chrono_literals;
using test::error_of;
using test::ScratchDir;

// Noise (no codec can predict it) and times with all their digits in use.
std::vector<LivePair> noisy_pairs(int count, cv::Size size) {
  cv::RNG rng(7);
  std::vector<LivePair> pairs(count);
  for (int i = 0; i < count; ++i) {
    LivePair& pair = pairs[i];
    pair.left.create(size, CV_8UC3);
    pair.right.create(size, CV_8UC3);
    rng.fill(pair.left, cv::RNG::UNIFORM, 0, 256);
    rng.fill(pair.right, cv::RNG::UNIFORM, 0, 256);
    pair.left_s = 81234.567890123456 + i / 30.0 + rng.uniform(0.0, 1e-3);
    pair.right_s = pair.left_s + rng.uniform(-0.01, 0.01);
    pair.time_s = (pair.left_s + pair.right_s) / 2;
    pair.index = 3 * i;  // not every pair of a run need be recorded
  }
  return pairs;
}

bool identical(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

void record(const std::filesystem::path& dir, const std::vector<LivePair>& pairs, double fps) {
  StereoRecorder recorder(dir, fps);
  for (const LivePair& pair : pairs) recorder.write(pair);
  recorder.close();
}

// The replay of `dir` gives back exactly `recorded`, in order: bit-identical images, the same times to the last
// bit; then it ends.
void expect_replay_of(const std::filesystem::path& dir, const std::vector<LivePair>& recorded, double fps) {
  const auto replay = open_replay(dir);
  EXPECT_DOUBLE_EQ(replay->frame_period_s(), 1 / fps);
  LivePair pair;
  for (const LivePair& original : recorded) {
    ASSERT_EQ(replay->next(pair, 0ms), LiveStatus::pair);
    EXPECT_TRUE(identical(pair.left, original.left)) << "pair " << original.index;
    EXPECT_TRUE(identical(pair.right, original.right)) << "pair " << original.index;
    EXPECT_EQ(pair.left_s, original.left_s);  // exactly, not nearly
    EXPECT_EQ(pair.right_s, original.right_s);
    EXPECT_EQ(pair.time_s, original.time_s);
    EXPECT_EQ(pair.index, original.index);
    EXPECT_LT(std::chrono::steady_clock::now() - pair.grabbed, 1s);
  }
  EXPECT_EQ(replay->next(pair, 0ms), LiveStatus::ended);
  EXPECT_EQ(replay->counters().pairs, static_cast<long>(recorded.size()));
}

std::vector<std::string> lines(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}
void write_lines(const std::filesystem::path& file, const std::vector<std::string>& text) {
  std::ofstream out(file);
  for (const std::string& line : text) out << line << '\n';
}

class Recording : public ::testing::Test {
 protected:
  std::filesystem::path dir() const { return scratch_.path() / "dive"; }
  ScratchDir scratch_{"recording"};
};

TEST_F(Recording, ReplayGivesBackEveryPairBitIdenticalWithItsExactTimes) {
  const std::vector<LivePair> pairs = noisy_pairs(12, {160, 120});
  record(dir(), pairs, 29.97);
  expect_replay_of(dir(), pairs, 29.97);
}

TEST_F(Recording, RawVideoReplaysBitIdenticalToo) {
  const std::vector<LivePair> pairs = noisy_pairs(5, {160, 120});
  StereoRecorder recorder(dir(), 30, recording::VideoFormat::raw);
  for (const LivePair& pair : pairs) recorder.write(pair);
  recorder.close();
  EXPECT_TRUE(std::filesystem::is_regular_file(dir() / "left.avi"));
  EXPECT_FALSE(std::filesystem::exists(dir() / "left.mkv"));
  expect_replay_of(dir(), pairs, 30);
}

TEST_F(Recording, ALiveSideBySideRunReplaysAsItWasSeen) {
  // Halves of one frame are views with a stride: the recorder must write them as pictures, not as memory.
  std::filesystem::create_directories(scratch_.path() / "sbs");
  cv::RNG rng(3);
  for (int i = 0; i < 6; ++i) {
    cv::Mat frame(48, 128, CV_8UC3);
    rng.fill(frame, cv::RNG::UNIFORM, 0, 256);
    char name[32];
    std::snprintf(name, sizeof name, "sbs/%04d.png", i);
    cv::imwrite(scratch_ / name, frame);
  }
  const auto live = open_live_side_by_side(scratch_ / "sbs/%04d.png", {0.010, 60});
  std::vector<LivePair> seen;
  {
    StereoRecorder recorder(dir(), 1 / live->frame_period_s());
    for (LivePair pair; live->next(pair, 1s) == LiveStatus::pair;) {
      recorder.write(pair);
      seen.push_back(pair);
    }
  }  // closed by the destructor
  ASSERT_GE(seen.size(), 3u);
  expect_replay_of(dir(), seen, 60);
}

TEST_F(Recording, AFullQueueMakesTheWriterWaitAndLosesNothing) {
  const std::vector<LivePair> pairs = noisy_pairs(30, {320, 240});  // FFV1 of noise: about 10 ms a frame
  StereoRecorder recorder(dir(), 30);
  for (const LivePair& pair : pairs) recorder.write(pair);  // far faster than the encoder
  recorder.close();
  EXPECT_GT(recorder.waits(), 0);
  expect_replay_of(dir(), pairs, 30);
}

TEST_F(Recording, ATruncatedRecordingIsNamedWithTheRow) {
  record(dir(), noisy_pairs(5, {64, 48}), 30);
  const std::filesystem::path csv = dir() / "frames.csv";
  std::vector<std::string> rows = lines(csv);
  ASSERT_EQ(rows.size(), 6u);  // the header and 5 pairs
  const std::string left = (dir() / "left.mkv").string();

  rows.pop_back();  // a table that stops before the videos do
  write_lines(csv, rows);
  {
    const auto replay = open_replay(dir());
    LivePair pair;
    for (int i = 0; i < 4; ++i) ASSERT_EQ(replay->next(pair, 0ms), LiveStatus::pair);
    EXPECT_EQ(error_of<InputError>([&] { replay->next(pair, 0ms); }),
              left + ": has more frames than the 4 rows of " + csv.string());
  }
  rows.push_back(rows.back());
  rows.push_back(rows.back());  // videos that stop before the table does
  write_lines(csv, rows);
  {
    const auto replay = open_replay(dir());
    LivePair pair;
    for (int i = 0; i < 5; ++i) ASSERT_EQ(replay->next(pair, 0ms), LiveStatus::pair);
    EXPECT_EQ(error_of<InputError>([&] { replay->next(pair, 0ms); }),
              left + ": ends after 5 frames, but " + csv.string() + " has 6 rows (row 6 has no frame)");
  }
}

TEST_F(Recording, BadTablesAndMissingFilesAreNamed) {
  record(dir(), noisy_pairs(3, {64, 48}), 30);
  const std::filesystem::path csv = dir() / "frames.csv";
  const std::vector<std::string> rows = lines(csv);
  std::vector<std::string> bad = rows;
  bad[2] = "3,81234.6,81234.6x,81234.6";
  write_lines(csv, bad);
  EXPECT_EQ(error_of<InputError>([&] { open_replay(dir()); }),
            csv.string() + ": line 3, column left_s: '81234.6x' is not a number");
  write_lines(csv, rows);
  const std::string json = (dir() / "recording.json").string();
  test::write_text(json, "{\"fps\": 30, \"video\": \"h264\"}");
  EXPECT_EQ(error_of<InputError>([&] { open_replay(dir()); }), json + ": \"video\" is 'h264', not ffv1 or raw");
  test::write_text(json, "{\"fps\": \"fast\", \"video\": \"ffv1\"}");
  EXPECT_EQ(error_of<InputError>([&] { open_replay(dir()); }), json + ": no positive \"fps\" number");
  std::filesystem::remove(csv);
  EXPECT_EQ(error_of<InputError>([&] { open_replay(dir()); }), csv.string() + ": cannot open");
  EXPECT_EQ(error_of<InputError>([&] { open_replay(scratch_.path() / "nowhere"); }),
            (scratch_.path() / "nowhere" / "frames.csv").string() + ": cannot open");
}

TEST_F(Recording, AFolderThatCannotBeMadeIsNamed) {
  test::write_text(scratch_ / "file", "x");
  const std::filesystem::path under_a_file = scratch_.path() / "file" / "dive";
  const std::string error = error_of<InputError>([&] { StereoRecorder(under_a_file, 30); });
  EXPECT_EQ(error.rfind(under_a_file.string() + ": cannot create", 0), 0u) << error;
}

}  // namespace
}  // namespace dualeye::live
