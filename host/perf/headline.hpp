// `dualeye bench`'s headline set: fitness throughput per backend and population on the bench frame, each
// checked against the scalar reference on the same poses.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace dualeye::perf {

struct HeadlineOptions {
  std::vector<std::string> backends = {"reference", "simd", "vulkan"};
  std::vector<int> populations = {60, 1024, 16384, 65536};
  double min_time_s = 0.5;  // per row: calls repeat until this much time has passed (at least one call)
  std::string device;       // Vulkan device selector, as the config's `device`
  int threads = 0;          // simd threads; 0: one per hardware thread
};

struct HeadlineRow {
  std::string backend;  // the backend that actually ran (a missing Vulkan device falls back to simd)
  std::string requested;
  int population = 0;
  double evals_per_s = 0;
  double max_abs_diff = 0;  // largest |fitness - reference fitness| over the population
  double tolerance = 0;     // what counts as agreeing for this backend (docs/performance.md)
  bool agrees_with_reference = false;
};

struct HeadlineReport {
  std::string machine;  // CPU, hardware threads, SIMD target, Vulkan devices
  std::vector<HeadlineRow> rows;
};

// on_row is called as each row is measured (progress); notices are the backends' fall-back lines.
HeadlineReport run_headline(const HeadlineOptions& options, const std::function<void(const HeadlineRow&)>& on_row,
                            const std::function<void(const std::string&)>& notice);

// The papers evaluated 540 genes per 33 ms frame (60 genes x 9 generations).
inline constexpr double kPapersEvalsPerFrame = 540;
inline constexpr double kFrameS = 0.033;

}  // namespace dualeye::perf
