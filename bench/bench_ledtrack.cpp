// Paper 004's LED pipeline (host/led) on the rendered LED sequences (host/sim/led_sequences.hpp), both methods, a
// plain program (like bench_robustness). Modes:
//   bench_ledtrack [matrix] [seed]  the Markdown tables of docs/led-monocular.md's "Measured": per condition and
//                                   method the frames with the full marker identified, the poses on frames
//                                   without it and the median position error, by range band; the `paper`
//                                   estimator's error by |yaw|; where the marker's lights are lost, step by step
//   bench_ledtrack time [seed]      the pipeline's time per 800x600 frame on one thread, per condition and method
// Every frame of each sequence is run in order (the noise filter needs them all); seed is the sensor noise's.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "host/analysis/led_evaluation.hpp"
#include "host/led/led_pipeline.hpp"

namespace dualeye {
namespace {

using analysis::LedFrameScore;
using analysis::LedSummary;

struct Band {
  const char* label;
  double lo, hi;
};
constexpr Band kRanges[] = {{"1-2 m", 1000, 2000}, {"2-3 m", 2000, 3000}, {"3-4 m", 3000, 4100}};
constexpr Band kYaws[] = {{"0-10°", 0, 10}, {"10-20°", 10, 20}, {"20-30°", 20, 31}};

std::vector<led::LedParams> methods() {
  led::LedParams paper, pnp;
  pnp.method = led::kPnpMethod;
  return {paper, pnp};
}

std::string cell(const LedSummary& s) {
  char text[96];
  if (s.identified == 0)
    std::snprintf(text, sizeof text, "%.0f %%, –", s.detected_pct());
  else
    std::snprintf(text, sizeof text, "%.0f %%, %.1f (%.2f %%)", s.detected_pct(), s.median_error_mm,
                  s.median_error_pct);
  return text;
}

void matrix(std::uint64_t seed) {
  std::vector<LedFrameScore> all[2];  // per method, every condition's frames
  std::vector<std::pair<std::string, std::vector<LedFrameScore>>> paper_runs;
  std::printf(
      "Every frame of each condition's 600 (24 s at 25 fps), sensor noise seed %llu, both methods at their "
      "defaults. Detected: the frames with every light in view and lit on which the marker was identified; "
      "error: the marker origin's, median over those frames, mm (%% of the true range).\n\n",
      static_cast<unsigned long long>(seed));
  std::printf("| condition | method | detected | poses without the marker | median error | 1-2 m | 2-3 m | 3-4 m |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  const std::vector<led::LedParams> params = methods();
  for (const sim::LedCondition& c : sim::led_conditions()) {
    const sim::LedSequence sequence(c);
    const auto scores = analysis::evaluate_led_sequence(sequence, params, seed);
    for (std::size_t m = 0; m < params.size(); ++m) {
      const LedSummary whole = analysis::summarise(scores[m], [](const LedFrameScore&) { return true; });
      std::printf("| %s | %s | %d/%d (%.1f %%) | %d/%d | %.1f mm (%.2f %%) |", c.name.c_str(), params[m].method.c_str(),
                  whole.identified, whole.complete, whole.detected_pct(), whole.false_poses, whole.without,
                  whole.median_error_mm, whole.median_error_pct);
      for (const Band& b : kRanges)
        std::printf(" %s |", cell(analysis::summarise(scores[m], analysis::range_band(b.lo, b.hi))).c_str());
      std::printf("\n");
      all[m].insert(all[m].end(), scores[m].begin(), scores[m].end());
    }
    paper_runs.emplace_back(c.name, scores[0]);
  }
  std::printf(
      "\nEach band's cell: detected, median error mm (%% of range); 3-4 m includes the path's farthest frames, to 4.0 "
      "m.\n\n");

  std::printf(
      "The error by the marker's true |yaw|, every condition's frames with the full marker together (paper "
      "assumes the marker's frame parallel to the camera's):\n\n");
  std::printf("| method |");
  for (const Band& b : kYaws) std::printf(" %s: frames, median error |", b.label);
  std::printf("\n|---|---|---|---|\n");
  for (std::size_t m = 0; m < params.size(); ++m) {
    std::printf("| %s |", params[m].method.c_str());
    for (const Band& b : kYaws) {
      const LedSummary s = analysis::summarise(all[m], analysis::yaw_band(b.lo, b.hi));
      std::printf(" %d: %.1f mm (%.2f %%) |", s.identified, s.median_error_mm, s.median_error_pct);
    }
    std::printf("\n");
  }

  std::printf(
      "\nWhere the lights are lost (paper's run): of the frames with the full marker, those on which every "
      "light is still found after each step.\n\n| condition | band | frames |");
  for (int s = 0; s < analysis::kLedSteps; ++s) std::printf(" %s |", analysis::led_step_name(analysis::LedStep(s)));
  std::printf("\n|---|---|---|");
  for (int s = 0; s < analysis::kLedSteps; ++s) std::printf("---|");
  std::printf("\n");
  for (const auto& [name, scores] : paper_runs)
    for (const Band& b : kRanges) {
      int frames = 0;
      std::array<int, analysis::kLedSteps> kept{};
      for (const LedFrameScore& f : scores) {
        if (!f.marker_complete || f.range_mm < b.lo || f.range_mm >= b.hi) continue;
        ++frames;
        for (int s = 0; s < analysis::kLedSteps; ++s) kept[s] += f.surviving[s] == f.lights_in_view ? 1 : 0;
      }
      std::printf("| %s | %s | %d |", name.c_str(), b.label, frames);
      for (const int k : kept) std::printf(" %d |", k);
      std::printf("\n");
    }
}

void timing(std::uint64_t seed) {
  cv::setNumThreads(1);
  std::printf(
      "One thread (cv::setNumThreads(1)), every frame of each condition's 600 in order, rendering excluded: "
      "the mean, the 95th percentile and the slowest frame of LedPipeline::process, ms.\n\n");
  std::printf(
      "| condition | method | mean (ms) | p95 (ms) | slowest (ms) | frames/s (mean) |\n|---|---|---|---|---|---|\n");
  for (const sim::LedCondition& c : sim::led_conditions()) {
    const sim::LedSequence sequence(c);
    std::vector<cv::Mat> frames;
    for (int k = 0; k < sequence.frames(); ++k) frames.push_back(sequence.render(k, seed));
    for (const led::LedParams& p : methods()) {
      led::LedPipeline pipeline(c.scene.camera, c.scene.marker, p);
      std::vector<double> ms;
      int identified = 0;
      for (int k = 0; k < sequence.frames(); ++k) {
        const auto start = std::chrono::steady_clock::now();
        identified += pipeline.process(frames[k], k / c.fps).identified ? 1 : 0;
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
      }
      if (identified == 0) {
        std::fprintf(stderr, "bench_ledtrack: %s %s identified nothing\n", c.name.c_str(), p.method.c_str());
        std::exit(1);
      }
      const double mean = std::accumulate(ms.begin(), ms.end(), 0.0) / static_cast<double>(ms.size());
      std::sort(ms.begin(), ms.end());
      std::printf("| %s | %s | %.2f | %.2f | %.2f | %.0f |\n", c.name.c_str(), p.method.c_str(), mean,
                  ms[ms.size() * 95 / 100], ms.back(), 1000 / mean);
    }
  }
}

}  // namespace
}  // namespace dualeye

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "matrix";
  const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  if (mode == "matrix")
    dualeye::matrix(seed);
  else if (mode == "time")
    dualeye::timing(seed);
  else {
    std::fprintf(stderr, "usage: bench_ledtrack [matrix|time] [seed]\n");
    return 2;
  }
  return 0;
}
