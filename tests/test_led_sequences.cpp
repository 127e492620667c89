// Paper 004's pipeline (host/led) in-process on rendered LED sequences with their truth (host/sim/led_sequences):
// the two conditions that hold everything the pipeline filters against at once, the water surface's reflections,
// sun rays and distractor lights, a stop under and a stop over the default exposure, every frame of the 24 s path
// at 1-4 m with yaw to 30 deg. Sensor noise seed 2, which none of the defaults was chosen on (they were chosen on
// led-pool and led-surface with seed 1, but for led.colour_reach_px, set knowing led-high-exposure's seed 1 needs
// 7 px: docs/led-monocular.md, "Measured"). Per condition: the marker identified on >= 95 % of the frames with every
// light, overall and at 1-2, 2-3 and 3-4 m; no pose on a frame without it; pnp's median position error within 2 %
// of the range and no more than paper's; paper's error growing with the marker's yaw. bench/bench_ledtrack runs
// all five conditions.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "host/analysis/led_evaluation.hpp"

namespace dualeye::analysis {
namespace {

constexpr std::uint64_t kSeed = 2;

void check_condition(const std::string& name) {
  led::LedParams paper, pnp;
  pnp.method = led::kPnpMethod;
  const std::vector<led::LedParams> params{paper, pnp};
  const auto scores = evaluate_led_sequence(sim::LedSequence(sim::find_led_condition(name)), params, kSeed);
  const auto every = [](const LedFrameScore&) { return true; };
  const LedSummary by_paper = summarise(scores[0], every), by_pnp = summarise(scores[1], every);
  // The path's truth: 600 frames, of which those with the lights off or the camera turned away have no marker.
  ASSERT_GT(by_paper.complete, 400);
  ASSERT_GT(by_paper.without, 100);
  for (const LedSummary& s : {by_paper, by_pnp}) {
    EXPECT_GE(s.detected_pct(), 95) << s.identified << " of " << s.complete << " frames with the full marker";
    EXPECT_EQ(s.false_poses, 0) << "of " << s.without << " frames without the marker";
  }
  EXPECT_LE(by_pnp.median_error_pct, 2) << by_pnp.median_error_mm << " mm";
  EXPECT_LE(by_pnp.median_error_mm, by_paper.median_error_mm);
  // At each range too: the far frames, where a light is a core of 1-4 px, are where the pipeline used to lose it.
  for (const auto& [lo, hi] : {std::pair{1000., 2000.}, {2000., 3000.}, {3000., 4100.}}) {
    const LedSummary a = summarise(scores[0], range_band(lo, hi)), b = summarise(scores[1], range_band(lo, hi));
    ASSERT_GT(a.complete, 50) << lo << " mm";
    EXPECT_GE(a.detected_pct(), 95) << "paper from " << lo << " mm";
    EXPECT_GE(b.detected_pct(), 95) << "pnp from " << lo << " mm";
    EXPECT_LE(b.median_error_pct, 2) << "pnp from " << lo << " mm";
    EXPECT_LE(b.median_error_mm, a.median_error_mm) << "from " << lo << " mm";
  }
  // paper assumes the marker's frame parallel to the camera's: yawed, its pairs look shorter by cos yaw and eq 2
  // puts it farther (10 % at 25 deg), which pnp's full pose does not suffer.
  const LedSummary square = summarise(scores[0], yaw_band(0, 10)), oblique = summarise(scores[0], yaw_band(20, 31));
  ASSERT_GT(square.identified, 50);
  ASSERT_GT(oblique.identified, 50);
  EXPECT_GT(oblique.median_error_pct, 1.5 * square.median_error_pct);
  EXPECT_LT(summarise(scores[1], yaw_band(20, 31)).median_error_pct, oblique.median_error_pct / 3);
}

TEST(LedSequences, LowExposureWithReflectionsAndDistractors) { check_condition("led-low-exposure"); }

TEST(LedSequences, HighExposureWithReflectionsAndDistractors) { check_condition("led-high-exposure"); }

}  // namespace
}  // namespace dualeye::analysis
