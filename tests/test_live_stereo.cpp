// Live stereo (host/live): the pairing by time on its own, then real GStreamer pipelines, paced files, a capture
// thread that fails and a stalled UDP stream, each through the capture threads `dualeye servo` reads.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "dualeye/errors.hpp"
#include "host/io/source_clock.hpp"
#include "host/live/live_stereo.hpp"
#include "host/live/pairing.hpp"
#include "support/expect_error.hpp"
#include "support/test_support.hpp"

namespace dualeye::live {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using test::error_of;
using test::ScratchDir;

// A frame whose one pixel tells which it was.
LiveFrame frame(double time_s, int tag) { return {cv::Mat(1, 1, CV_8UC1, cv::Scalar(tag)), time_s, Clock::now()}; }
int tag(const LiveFrame& f) { return f.image.at<unsigned char>(0, 0); }

TEST(Pairing, FramesWithinTheToleranceArePaired) {
  Pairing pairing(0.010);
  pairing.add(Camera::left, frame(1.000, 1));
  EXPECT_FALSE(pairing.has_pair());
  pairing.add(Camera::right, frame(1.009, 2));
  const auto pair = pairing.take();
  ASSERT_TRUE(pair);
  EXPECT_EQ(tag(pair->left), 1);
  EXPECT_EQ(tag(pair->right), 2);
  EXPECT_FALSE(pairing.take());  // once
  EXPECT_EQ(pairing.unpaired(), 0);
  EXPECT_EQ(pairing.overwritten(), 0);
}

TEST(Pairing, TheOlderFrameOutOfTheToleranceIsDroppedAsUnpaired) {
  Pairing pairing(0.010);
  pairing.add(Camera::left, frame(1.000, 1));
  pairing.add(Camera::right, frame(1.011, 2));  // 11 ms later: the left one can never pair now
  EXPECT_FALSE(pairing.has_pair());
  EXPECT_EQ(pairing.unpaired(), 1);
  EXPECT_FALSE(pairing.waiting(Camera::left));
  EXPECT_TRUE(pairing.waiting(Camera::right));
  pairing.add(Camera::left, frame(1.020, 3));  // within 10 ms of the waiting right frame
  const auto pair = pairing.take();
  ASSERT_TRUE(pair);
  EXPECT_EQ(tag(pair->left), 3);
  EXPECT_EQ(tag(pair->right), 2);
  pairing.add(Camera::right, frame(1.040, 4));
  pairing.add(Camera::left, frame(1.060, 5));  // now the right one is the older
  EXPECT_EQ(pairing.unpaired(), 2);
  EXPECT_TRUE(pairing.waiting(Camera::left));
  EXPECT_EQ(pairing.overwritten(), 0);
}

TEST(Pairing, NewerFramesOverwriteUnusedOnesAndTheNewestPairIsTaken) {
  Pairing pairing(0.010);
  pairing.add(Camera::left, frame(1.000, 1));
  pairing.add(Camera::left, frame(1.033, 2));  // the first left frame was never used
  EXPECT_EQ(pairing.overwritten(), 1);
  pairing.add(Camera::right, frame(1.035, 3));
  ASSERT_TRUE(pairing.has_pair());
  pairing.add(Camera::left, frame(1.066, 4));  // the pair is not taken before the next one is made
  pairing.add(Camera::right, frame(1.068, 5));
  EXPECT_EQ(pairing.overwritten(), 3);  // 1, then the untaken pair's two frames
  const auto pair = pairing.take();
  ASSERT_TRUE(pair);
  EXPECT_EQ(tag(pair->left), 4);
  EXPECT_EQ(tag(pair->right), 5);
  EXPECT_EQ(pairing.unpaired(), 0);
}

TEST(SourceClock, KeepsTheSourcesSpacingAndForgivesAQueuedFirstFrame) {
  SourceClock clock;
  const Clock::time_point t0 = Clock::now();
  const auto at = [&](double s) { return t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s)); };
  // The first frame waited 50 ms in a queue; the next ones are grabbed 2 ms after their own time (100 s base).
  EXPECT_DOUBLE_EQ(clock.time_s(100.000, at(0.050)), steady_s(at(0.050)));
  EXPECT_NEAR(clock.time_s(100.033, at(0.035)), steady_s(at(0.035)), 1e-9);
  EXPECT_NEAR(clock.time_s(100.066, at(0.069)) - steady_s(at(0.035)), 0.033, 1e-9);  // spacing of the source's
  EXPECT_DOUBLE_EQ(clock.time_s(100.066, at(0.080)), steady_s(at(0.080)));  // a repeated time: the grab's
  EXPECT_DOUBLE_EQ(clock.time_s(std::nullopt, at(0.090)), steady_s(at(0.090)));
}

// Collects the pairs a source gives until `until` or its end; the statuses seen are counted.
struct Played {
  std::vector<LivePair> pairs;
  int timeouts = 0;
  bool ended = false;
};
Played play(LiveStereo& source, Clock::duration until, std::chrono::milliseconds pause = 0ms) {
  Played r;
  const Clock::time_point stop = Clock::now() + until;
  while (Clock::now() < stop) {
    LivePair pair;
    const LiveStatus status = source.next(pair, 500ms);
    if (status == LiveStatus::ended) {
      r.ended = true;
      break;
    }
    if (status == LiveStatus::timeout) ++r.timeouts;
    if (status == LiveStatus::pair) r.pairs.push_back(pair);
    std::this_thread::sleep_for(pause);
  }
  return r;
}

std::string test_pipeline(const std::string& extra = "") {
  return "videotestsrc is-live=true " + extra +
         " ! video/x-raw,format=BGR,width=320,height=240,framerate=30/1 ! appsink";
}

double median_spacing(const std::vector<LivePair>& pairs, double LivePair::*time) {
  std::vector<double> gaps;
  for (std::size_t i = 1; i < pairs.size(); ++i) gaps.push_back(pairs[i].*time - pairs[i - 1].*time);
  std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
  return gaps[gaps.size() / 2];
}

// Two free-running cameras are out of phase by anything up to a frame, so they pair at every frame only when
// the tolerance is at least half a period.
constexpr double kHalfPeriod = 0.017;

TEST(LiveStereo, TwoLivePipelinesPairAtTheirRate) {
  const auto source = open_live_pair(test_pipeline(), test_pipeline("pattern=ball"), {kHalfPeriod, 0});
  EXPECT_NEAR(source->frame_period_s(), 1.0 / 30, 1e-9);
  const Played r = play(*source, 1500ms);
  const LiveCounters counters = source->counters();
  ASSERT_FALSE(r.ended);
  // About 45 frames each; far fewer pairs only when the machine is very busy (the tests share two cores).
  EXPECT_GE(counters.frames_left, 30);
  EXPECT_GE(counters.frames_right, 30);
  ASSERT_GE(r.pairs.size(), 10u) << "unpaired " << counters.unpaired << ", overwritten " << counters.overwritten;
  const LivePair& last = r.pairs.back();
  EXPECT_EQ(last.left.size(), cv::Size(320, 240));
  EXPECT_EQ(last.left.type(), CV_8UC3);
  EXPECT_EQ(last.index, static_cast<long>(r.pairs.size()) - 1);
  // The ball moves: pairs kept since the first still hold their own pixels, not a buffer a later grab reused.
  EXPECT_GT(cv::norm(r.pairs.front().right, last.right, cv::NORM_INF), 0);
  EXPECT_NEAR(median_spacing(r.pairs, &LivePair::left_s), 1.0 / 30, 0.010);  // most pairs are a frame apart
  EXPECT_NEAR(median_spacing(r.pairs, &LivePair::right_s), 1.0 / 30, 0.010);
  for (const LivePair& pair : r.pairs) {
    EXPECT_LE(std::abs(pair.left_s - pair.right_s), kHalfPeriod);
    EXPECT_DOUBLE_EQ(pair.time_s, (pair.left_s + pair.right_s) / 2);
    EXPECT_LE(pair.time_s, steady_s(Clock::now()));  // on the steady clock, in the past
    EXPECT_GT(pair.time_s, steady_s(Clock::now()) - 3);
  }
  EXPECT_EQ(counters.pairs, static_cast<long>(r.pairs.size()));
  EXPECT_GE(counters.frames_left, counters.pairs);
  EXPECT_GE(counters.frames_right, counters.pairs);
}

TEST(LiveStereo, APipelineThatStopsEndsTheStream) {
  const auto source = open_live_pair(test_pipeline("num-buffers=10"), test_pipeline(), {kHalfPeriod, 0});
  const Played r = play(*source, 5s);
  EXPECT_TRUE(r.ended);
  EXPECT_GE(r.pairs.size(), 5u);
  EXPECT_LE(r.pairs.size(), 10u);
  EXPECT_LE(source->counters().frames_left, 10);
  LivePair pair;
  EXPECT_EQ(source->next(pair, 10ms), LiveStatus::ended);  // and stays so
}

TEST(LiveStereo, ASlowConsumerGetsTheNewestPairAndTheRestCountAsOverwritten) {
  const auto source = open_live_pair(test_pipeline(), test_pipeline(), {kHalfPeriod, 0});
  const Played r = play(*source, 1200ms, 100ms);
  ASSERT_GE(r.pairs.size(), 8u);
  const LiveCounters counters = source->counters();
  EXPECT_GT(counters.overwritten, 2 * static_cast<long>(r.pairs.size()));  // about 2 of 3 frames per camera
  // A queue would hand out ever older frames (100 ms per call, 33 ms per frame); the newest is a frame old.
  // (A busy machine may hold a capture thread back for a while, so single gaps are not checked.)
  const double mean_gap = (r.pairs.back().time_s - r.pairs.front().time_s) / (r.pairs.size() - 1);
  EXPECT_GT(mean_gap, 0.066);
  EXPECT_LT(steady_s(Clock::now()) - r.pairs.back().time_s, 0.2);
}

// Every grabbed frame was delivered in a pair or counted as dropped: none is lost without a count, but for
// one that may still wait for a partner when the other camera has ended.
void expect_every_frame_accounted_for(const LiveStereo& source, const Played& r, long frames) {
  const LiveCounters c = source.counters();
  EXPECT_EQ(c.frames_left, frames);
  EXPECT_EQ(c.frames_right, frames);
  EXPECT_EQ(c.pairs, static_cast<long>(r.pairs.size()));
  const long accounted = 2 * c.pairs + c.overwritten + c.unpaired;
  EXPECT_GE(accounted, 2 * frames - 1);
  EXPECT_LE(accounted, 2 * frames);
}

// The index of the first pair's frame, from its pixel (index * `step`).
int first_frame(const Played& r, int step) { return (r.pairs[0].left.at<cv::Vec3b>(0, 0)[0] + step / 2) / step; }

class LiveFiles : public ::testing::Test {
 protected:
  // `count` frames whose pixel (0, 0) is the frame's index.
  std::string write_sequence(const std::string& side, int count) {
    std::filesystem::create_directories(dir_ / side);
    for (int i = 0; i < count; ++i) cv::imwrite(file(side, i), cv::Mat(48, 64, CV_8UC3, cv::Scalar::all(i)));
    return dir_ / side + "/%04d.png";
  }
  std::string file(const std::string& side, int index) const {
    char name[32];
    std::snprintf(name, sizeof name, "/%04d.png", index);
    return dir_ / side + name;
  }

  ScratchDir dir_{"live-files"};
};

TEST_F(LiveFiles, AnImageSequencePlaysAtTheGivenRateInRealTime) {
  const std::string left = write_sequence("left", 20), right = write_sequence("right", 20);
  const Clock::time_point start = Clock::now();
  const auto source = open_live_pair(left, right, {0.010, 30});
  EXPECT_NEAR(source->frame_period_s(), 1.0 / 30, 1e-12);
  const Played r = play(*source, 5s);
  const double took = std::chrono::duration<double>(Clock::now() - start).count();
  EXPECT_TRUE(r.ended);
  EXPECT_GT(took, 0.55);  // 19 frame periods after the first
  EXPECT_LT(took, 1.5);
  expect_every_frame_accounted_for(*source, r, 20);
  ASSERT_GE(r.pairs.size(), 10u);  // a consumer that waits gets them all, unless the machine is very busy
  for (const LivePair& pair : r.pairs) {
    const int frame = pair.left.at<cv::Vec3b>(0, 0)[0];
    EXPECT_EQ(pair.right.at<cv::Vec3b>(0, 0)[0], frame);
    EXPECT_EQ(pair.left_s, pair.right_s);  // both due at the same moment
    EXPECT_NEAR(pair.time_s - r.pairs[0].time_s, (frame - first_frame(r, 1)) / 30.0, 1e-6);
  }
}

TEST_F(LiveFiles, AVideoPlaysAtItsOwnRate) {
  const std::string video = dir_ / "both.avi";
  {
    cv::VideoWriter writer(video, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 20, {128, 48});
    ASSERT_TRUE(writer.isOpened());
    for (int i = 0; i < 10; ++i) writer.write(cv::Mat(48, 128, CV_8UC3, cv::Scalar::all(20 * i)));
  }
  const Clock::time_point start = Clock::now();
  const auto source = open_live_side_by_side(video, {0.010, 30});  // its own 20 fps, not the option's
  EXPECT_NEAR(source->frame_period_s(), 1.0 / 20, 1e-9);
  const Played r = play(*source, 5s);
  const double took = std::chrono::duration<double>(Clock::now() - start).count();
  EXPECT_TRUE(r.ended);
  EXPECT_GT(took, 0.40);  // 9 periods of 50 ms
  EXPECT_LT(took, 1.5);
  expect_every_frame_accounted_for(*source, r, 10);
  ASSERT_GE(r.pairs.size(), 5u);
  EXPECT_EQ(r.pairs[0].left.size(), cv::Size(64, 48));
  for (const LivePair& pair : r.pairs) {
    const int frame = (pair.left.at<cv::Vec3b>(0, 0)[0] + 10) / 20;  // MJPG is lossy
    EXPECT_NEAR(pair.time_s - r.pairs[0].time_s, (frame - first_frame(r, 20)) * 0.05, 1e-6);
  }
}

TEST_F(LiveFiles, ACaptureThreadThatFailsThrowsInTheCallersThread) {
  const std::string left = write_sequence("left", 10), right = write_sequence("right", 10);
  test::write_text(file("right", 5), std::string("\x89PNG\r\n\x1a\n", 8) + "not really");
  const auto source = open_live_pair(left, right, {0.010, 100});
  const std::string expected = right + ": frame 5 cannot be decoded";
  long pairs = 0;
  const std::string error = error_of<InputError>([&] {
    LivePair pair;
    for (int i = 0; i < 100; ++i)
      if (source->next(pair, 500ms) == LiveStatus::pair) ++pairs;
  });
  EXPECT_EQ(error.substr(0, expected.size()), expected) << error;
  EXPECT_LE(pairs, 5);
  LivePair pair;
  EXPECT_EQ(error_of<InputError>([&] { source->next(pair, 10ms); }), error);  // never lost
}

TEST_F(LiveFiles, ASourceThatDoesNotOpenIsNamed) {
  const std::string left = write_sequence("left", 3);
  EXPECT_EQ(error_of<InputError>([&] { open_live_pair(left, dir_ / "none.avi", {}); }), dir_ / "none.avi" + ": cannot open");
}

// A UDP stream that stops sending, as a camera on a tether that is cut: a grab then blocks for good.
TEST(LiveStereo, AStalledStreamTimesOutAndTheDestructorDoesNotHang) {
  const int port = 20000 + getpid() % 20000;
  cv::VideoWriter sender("appsrc ! video/x-raw,format=BGR,width=128,height=48,framerate=30/1 ! rtpvrawpay mtu=60000"
                         " ! udpsink host=127.0.0.1 sync=false port=" + std::to_string(port),
                         cv::CAP_GSTREAMER, 0, 30, {128, 48});
  ASSERT_TRUE(sender.isOpened());
  std::atomic<bool> sending = true;
  std::thread frames([&] {
    const cv::Mat image(48, 128, CV_8UC3, cv::Scalar(1, 2, 3));
    while (sending) {
      sender.write(image);
      std::this_thread::sleep_for(33ms);
    }
  });
  auto source = open_live_side_by_side(
      "udpsrc port=" + std::to_string(port) +
          " caps=\"application/x-rtp,media=video,clock-rate=90000,encoding-name=RAW,sampling=BGR,depth=(string)8,"
          "width=(string)128,height=(string)48,payload=96\" ! rtpvrawdepay ! videoconvert ! appsink sync=false "
          "max-buffers=1 drop=true",
      {});
  LivePair pair;
  EXPECT_EQ(source->next(pair, 2s), LiveStatus::pair);
  sending = false;
  frames.join();
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(source->next(pair, 300ms), LiveStatus::timeout);  // a stall is not an end
  const Clock::time_point start = Clock::now();
  source.reset();
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), 3.0);
}

}  // namespace
}  // namespace dualeye::live
