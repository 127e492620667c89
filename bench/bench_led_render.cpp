// One 800x600 frame of each LED condition (host/sim/led_sequences.hpp), rendered on one thread: the renderer's cost
// per frame, without the PNG encoding `dualeye render --led` adds. Each benchmark checks that the frame holds the
// marker's white cores, so a broken path cannot look fast.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>

#include <opencv2/core.hpp>

#include "host/sim/led_sequences.hpp"

namespace dualeye {
namespace {

void BM_LedFrame(benchmark::State& state, const std::string& condition, int frame) {
  cv::setNumThreads(1);
  const sim::LedSequence sequence(sim::find_led_condition(condition));
  cv::Mat image;
  for (auto _ : state) {
    image = sequence.render(frame, 1);
    benchmark::DoNotOptimize(image.data);
  }
  int white = 0;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b& p = image.at<cv::Vec3b>(y, x);
      white += std::min({p[0], p[1], p[2]}) >= 250;
    }
  if (white == 0) state.SkipWithError("the frame has no white core");
  state.counters["white_px"] = white;
}

// Frame 0: the marker at 2.5 m with every light in view.
BENCHMARK_CAPTURE(BM_LedFrame, pool, std::string("led-pool"), 0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LedFrame, surface, std::string("led-surface"), 0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LedFrame, distractors, std::string("led-distractors"), 0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LedFrame, low_exposure, std::string("led-low-exposure"), 0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_LedFrame, high_exposure, std::string("led-high-exposure"), 0)->Unit(benchmark::kMillisecond);
// Frame 450 (18 s): the marker at 1 m, where its glows are widest.
BENCHMARK_CAPTURE(BM_LedFrame, high_exposure_near, std::string("led-high-exposure"), 450)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dualeye

BENCHMARK_MAIN();
