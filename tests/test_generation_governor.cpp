// The live loop's deadline on its own: frame times in, generations per frame out, against the rule worked by
// hand (an over-run scales the generations by 0.8 x budget / frame time and drops at least one; fifteen calm
// frames in a row add one back; never outside [least, most]).
#include <gtest/gtest.h>

#include "host/servo/generation_governor.hpp"

namespace dualeye::servo {
namespace {

constexpr double kPeriod = 1.0 / 30;

TEST(GenerationGovernor, StartsAtTheConfigsGenerations) {
  const GenerationGovernor g(9, 1, kPeriod);
  EXPECT_EQ(g.generations(), 9);
  EXPECT_EQ(g.overruns(), 0);
}

TEST(GenerationGovernor, AnOverrunScalesDownInProportion) {
  GenerationGovernor g(9, 1, kPeriod);
  // 50 ms against 33.3 ms: floor(9 x 0.8 x 33.3 / 50) = floor(4.8) = 4.
  EXPECT_EQ(g.after_frame(0.050), 4);
  EXPECT_EQ(g.overruns(), 1);
  // Just over the budget: the proportional rule keeps 3 (floor(4 x 0.8 x 0.99)), at least one fewer.
  EXPECT_EQ(g.after_frame(kPeriod * 1.01), 3);
  EXPECT_EQ(g.overruns(), 2);
}

TEST(GenerationGovernor, NeverBelowTheFloorNorAboveTheConfig) {
  GenerationGovernor g(9, 3, kPeriod);
  for (int i = 0; i < 10; ++i) g.after_frame(1.0);  // a second a frame
  EXPECT_EQ(g.generations(), 3);
  for (int i = 0; i < 1000; ++i) g.after_frame(0.001);
  EXPECT_EQ(g.generations(), 9);
}

TEST(GenerationGovernor, CalmFramesRaiseOneAtATimeAndAnInBetweenFrameResetsTheCount) {
  GenerationGovernor g(9, 1, kPeriod);
  g.after_frame(0.1);  // floor(9 x 0.8 / 3) = 2
  ASSERT_EQ(g.generations(), 2);
  for (int i = 0; i < GenerationGovernor::kCalmFrames - 1; ++i) EXPECT_EQ(g.after_frame(0.010), 2);
  EXPECT_EQ(g.after_frame(0.010), 3);  // the fifteenth calm frame
  for (int i = 0; i < GenerationGovernor::kCalmFrames - 1; ++i) g.after_frame(0.010);
  g.after_frame(0.7 * kPeriod);  // inside the budget but not calm: the count starts again
  EXPECT_EQ(g.after_frame(0.010), 3);
  EXPECT_EQ(g.overruns(), 1);
}

TEST(GenerationGovernor, AFloorAboveTheConfigIsTheConfig) {
  GenerationGovernor g(4, 9, kPeriod);
  EXPECT_EQ(g.after_frame(1.0), 4);
}

}  // namespace
}  // namespace dualeye::servo
