#include "host/live/live_stereo.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "dualeye/errors.hpp"
#include "host/io/mono_source.hpp"
#include "host/io/source_clock.hpp"
#include "host/live/pairing.hpp"

namespace dualeye::live {
namespace {

using Clock = std::chrono::steady_clock;

// How long the destructor waits for a capture thread to see the stop: far longer than a frame, so only a grab
// blocked on a stalled live source (a camera unplugged, a UDP stream that stopped) runs past it.
constexpr std::chrono::seconds kStopWait{1};

// One capture thread's source: one camera, or a side-by-side stream that feeds both.
struct Feed {
  std::unique_ptr<MonoSource> source;
  bool side_by_side = false;
  double fps = 0;  // the rate it plays at: its own, else LiveOptions::fps, else 30
  bool done = false;  // the thread has left its loop (guarded by State::mutex)
};

// What the capture threads and the caller share. The threads hold it too, so a thread still blocked in a grab
// when the owner gives up waiting for it (see ~CaptureThreads) never touches freed memory.
struct State {
  explicit State(double tolerance_s) : pairing(tolerance_s) {}
  std::mutex mutex;
  std::condition_variable changed;
  Pairing pairing;
  LiveCounters counters;
  std::vector<Feed> feeds;
  std::exception_ptr error;
  std::atomic<bool> stop = false;  // also read by a capture thread between frames, without the lock
  bool ended[2] = {false, false};  // per camera
};

double play_rate(const MonoSource& source, const LiveOptions& options) {
  if (source.fps() > 0) return source.fps();
  return options.fps > 0 ? options.fps : kDefaultFps;
}

void deliver(State& state, Camera camera, LiveFrame frame) {
  ++(camera == Camera::left ? state.counters.frames_left : state.counters.frames_right);
  state.pairing.add(camera, std::move(frame));
}

// Grabs and retrieves continuously until the stream ends, the owner stops it or a frame fails; a file waits
// for each frame's due time first. Every failure reaches the caller as an InputError naming the source.
void capture(const std::shared_ptr<State>& state, Feed& feed, Clock::time_point start) {
  MonoSource& source = *feed.source;
  SourceClock clock;
  try {
    for (long frame = 0;; ++frame) {
      std::optional<double> due_s;
      if (!source.real_time()) {
        const double at = file_time_s(source, frame, feed.fps);
        const auto due = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(at));
        std::unique_lock lock(state->mutex);
        if (state->changed.wait_until(lock, due, [&] { return state->stop.load(); })) break;
        due_s = steady_s(due);
      }
      if (state->stop) break;
      if (!source.grab(frame)) break;
      const Clock::time_point grabbed = Clock::now();
      const cv::Mat image = source.retrieve(frame);
      const double time_s = due_s ? *due_s : clock.time_s(source.time_s(frame), grabbed);
      const std::lock_guard lock(state->mutex);
      if (feed.side_by_side) {
        const auto [left, right] = split_halves(source, frame, image);
        deliver(*state, Camera::left, {left, time_s, grabbed});
        deliver(*state, Camera::right, {right, time_s, grabbed});
      } else {
        deliver(*state, &feed == &state->feeds.front() ? Camera::left : Camera::right, {image, time_s, grabbed});
      }
      state->changed.notify_all();
    }
  } catch (const InputError&) {
    const std::lock_guard lock(state->mutex);
    state->error = std::current_exception();
  } catch (const std::exception& e) {  // OpenCV's, an allocation's
    const std::lock_guard lock(state->mutex);
    state->error = std::make_exception_ptr(InputError(source.name() + ": stopped: " + e.what()));
  }
  const std::lock_guard lock(state->mutex);
  if (feed.side_by_side || &feed == &state->feeds.front()) state->ended[0] = true;
  if (feed.side_by_side || &feed == &state->feeds.back()) state->ended[1] = true;
  feed.done = true;
  state->changed.notify_all();
}

class CaptureThreads final : public LiveStereo {
 public:
  CaptureThreads(std::vector<Feed> feeds, const LiveOptions& options)
      : state_(std::make_shared<State>(options.pair_tolerance_s)),
        period_s_(1 / feeds.front().fps),
        names_(feeds.size() == 1 ? feeds.front().source->name()
                                 : feeds.front().source->name() + " and " + feeds.back().source->name()) {
    state_->feeds = std::move(feeds);
    const Clock::time_point start = Clock::now();  // one start for both, so two files' frames pair exactly
    for (Feed& feed : state_->feeds) threads_.emplace_back(capture, state_, std::ref(feed), start);
  }

  // A thread blocked in a grab cannot be woken through OpenCV (releasing a VideoCapture while another thread
  // is inside its grab() destroys the object under it), so after kStopWait it is left to finish by itself,
  // holding the state and its source; at process exit it simply ends.
  ~CaptureThreads() override {
    std::unique_lock lock(state_->mutex);
    state_->stop = true;
    state_->changed.notify_all();
    state_->changed.wait_for(lock, kStopWait, [&] {
      for (const Feed& feed : state_->feeds)
        if (!feed.done) return false;
      return true;
    });
    for (std::size_t i = 0; i < threads_.size(); ++i) {
      if (state_->feeds[i].done) {
        lock.unlock();
        threads_[i].join();
        lock.lock();
      } else {
        threads_[i].detach();
      }
    }
  }

  LiveStatus next(LivePair& out, std::chrono::milliseconds wait) override {
    std::unique_lock lock(state_->mutex);
    state_->changed.wait_for(lock, wait, [&] { return state_->error || state_->pairing.has_pair() || ended(); });
    if (state_->error) std::rethrow_exception(state_->error);
    std::optional<FramePair> pair = state_->pairing.take();
    if (!pair) return ended() ? LiveStatus::ended : LiveStatus::timeout;
    if (pair->left.image.size() != pair->right.image.size())
      throw InputError(names_ + ": left " + size_text(pair->left.image.size()) + " and right " +
                       size_text(pair->right.image.size()) + " differ");
    out.left = std::move(pair->left.image);
    out.right = std::move(pair->right.image);
    out.left_s = pair->left.time_s;
    out.right_s = pair->right.time_s;
    out.time_s = (out.left_s + out.right_s) / 2;
    out.grabbed = std::max(pair->left.grabbed, pair->right.grabbed);
    out.index = state_->counters.pairs++;
    return LiveStatus::pair;
  }

  double frame_period_s() const override { return period_s_; }
  bool real_time() const override {
    return std::any_of(state_->feeds.begin(), state_->feeds.end(), [](const Feed& f) { return f.source->real_time(); });
  }
  const std::string& name() const override { return names_; }

  LiveCounters counters() const override {
    const std::lock_guard lock(state_->mutex);
    LiveCounters counters = state_->counters;
    counters.unpaired = state_->pairing.unpaired();
    counters.overwritten = state_->pairing.overwritten();
    return counters;
  }

 private:
  // No pair can be made any more: a camera has ended with no frame waiting for a partner, or both have ended.
  bool ended() const {
    const bool left = state_->ended[0], right = state_->ended[1];
    return (left && (right || !state_->pairing.waiting(Camera::left))) ||
           (right && !state_->pairing.waiting(Camera::right));
  }

  std::shared_ptr<State> state_;
  std::vector<std::thread> threads_;
  double period_s_;
  std::string names_;
};

Feed feed(std::unique_ptr<MonoSource> source, bool side_by_side, const LiveOptions& options) {
  const double fps = play_rate(*source, options);
  return Feed{std::move(source), side_by_side, fps};
}

}  // namespace

std::unique_ptr<LiveStereo> open_live_pair(const std::string& left, const std::string& right, const LiveOptions& options) {
  auto left_source = open_mono(left, std::nullopt, GrabStderr::shown);
  auto right_source = open_mono(right, left_source->first_index(), GrabStderr::shown);
  std::vector<Feed> feeds;
  feeds.push_back(feed(std::move(left_source), false, options));
  feeds.push_back(feed(std::move(right_source), false, options));
  return std::make_unique<CaptureThreads>(std::move(feeds), options);
}

std::unique_ptr<LiveStereo> open_live_side_by_side(const std::string& source, const LiveOptions& options) {
  std::vector<Feed> feeds;
  feeds.push_back(feed(open_mono(source, std::nullopt, GrabStderr::shown), true, options));
  return std::make_unique<CaptureThreads>(std::move(feeds), options);
}

}  // namespace dualeye::live
