// Paper 004's pipeline (host/led) on a rendered LED sequence (host/sim/led_sequences.hpp), scored against the
// sequence's truth frame by frame: whether the marker was identified, the position error of its origin, and for
// the diagnostics how many of the marker's lights survive each step of the pipeline. The LED tests and
// bench/bench_ledtrack share it.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "host/files/led_params.hpp"
#include "host/sim/led_sequences.hpp"

namespace dualeye::analysis {

// The pipeline's steps a light can be lost at, in its order: the white mask, contour detection, the area, shape
// and noise filters, colour detection (the colour found must be the light's own) and the disposition check (the
// light assigned to its own candidate; pnp: among the lights it solved with).
enum class LedStep { mask, contour, area, shape, noise, colour, disposition };
inline constexpr int kLedSteps = 7;
const char* led_step_name(LedStep step);

// A truth light is found at a step when a blob's centre lies within this of its undistorted pixel (the lights
// are 14 px apart at 4 m, a core's centroid within a pixel of the truth).
inline constexpr double kLedMatchPx = 3;

struct LedFrameScore {
  int frame = 0;
  bool marker_in_view = false, marker_complete = false;  // the truth's (host/sim/led_truth.hpp)
  double range_mm = 0;                                   // the truth's |t| of T_cam_marker
  double yaw_deg = 0;                                    // the truth's yaw (marker_attitude_rpy_deg)
  bool identified = false;
  double error_mm = 0;  // |estimated - true| marker origin, camera frame; 0 when not identified
  // The lights in view and lit that are still found after each step (LedStep's order).
  std::array<int, kLedSteps> surviving{};
  int lights_in_view = 0;
};

// Every frame of the sequence rendered with `seed`, in order (the noise filter needs every frame), through one
// LedPipeline per entry of `params`: result[m][k] is frame k under params[m].
std::vector<std::vector<LedFrameScore>> evaluate_led_sequence(const sim::LedSequence& sequence,
                                                              std::span<const led::LedParams> params,
                                                              std::uint64_t seed);

// Over the frames `in` selects: the frames with the full marker and how many were identified, the frames without
// the marker and the poses reported on them, the median error (mm, and % of the true range) where identified.
struct LedSummary {
  int complete = 0, identified = 0;
  int without = 0, false_poses = 0;
  double median_error_mm = 0, median_error_pct = 0;  // NaN when none identified
  double detected_pct() const { return complete > 0 ? 100.0 * identified / complete : 0; }
};
LedSummary summarise(const std::vector<LedFrameScore>& scores, const std::function<bool(const LedFrameScore&)>& in);

// The selectors the tables use: range in [lo, hi) mm, |yaw| in [lo, hi) deg.
std::function<bool(const LedFrameScore&)> range_band(double lo_mm, double hi_mm);
std::function<bool(const LedFrameScore&)> yaw_band(double lo_deg, double hi_deg);

}  // namespace dualeye::analysis
