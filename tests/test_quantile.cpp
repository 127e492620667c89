// stats::quantile against values worked by hand from its definition (linear interpolation between order
// statistics, h = q (n - 1)), and its edges: one sample, q = 0 and 1, empty input, NaN and infinite samples.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "engine/stats/quantile.hpp"

namespace dualeye {
namespace {

using stats::median;
using stats::quantile;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(Quantile, OddCountIsInterpolatedBetweenOrderStatistics) {
  const std::vector<double> v = {3, 1, 2};  // sorted 1, 2, 3: h = 2 q
  EXPECT_EQ(median(v), 2);
  EXPECT_EQ(quantile(v, 0), 1);
  EXPECT_EQ(quantile(v, 1), 3);
  EXPECT_DOUBLE_EQ(quantile(v, 0.25), 1.5);  // h = 0.5
  EXPECT_DOUBLE_EQ(quantile(v, 0.9), 2.8);   // h = 1.8
}

TEST(Quantile, EvenCountsMedianIsTheMeanOfTheMiddleTwo) {
  const std::vector<double> v = {4, 1, 3, 2};  // sorted 1, 2, 3, 4: h = 3 q
  EXPECT_EQ(median(v), 2.5);
  EXPECT_EQ(quantile(v, 0), 1);
  EXPECT_EQ(quantile(v, 1), 4);
  EXPECT_DOUBLE_EQ(quantile(v, 0.9), 3.7);  // h = 2.7: not the nearest rank (4) nor the lower one (3)
  EXPECT_EQ(median({10, -6}), 2);
  EXPECT_EQ(median({2, 2, 2, 5}), 2);  // ties
}

TEST(Quantile, ResultOnASampleIsThatSampleExactly) {
  EXPECT_EQ(median({0.3, 0.1, 0.2}), 0.2);
  std::vector<double> hundred;
  for (int i = 100; i >= 0; --i) hundred.push_back(i * 0.01);
  EXPECT_EQ(quantile(hundred, 0.25), 25 * 0.01);
}

TEST(Quantile, OneSampleIsEveryQuantile) {
  for (double q : {0.0, 0.3, 0.5, 1.0}) EXPECT_EQ(quantile({7.5}, q), 7.5);
}

TEST(Quantile, EmptyOrNaNSamplesGiveNaN) {
  EXPECT_TRUE(std::isnan(median({})));
  EXPECT_TRUE(std::isnan(quantile({}, 0)));
  EXPECT_TRUE(std::isnan(median({1, kNaN, 3})));
  EXPECT_TRUE(std::isnan(quantile({kNaN, 1, 2}, 1)));
}

TEST(Quantile, InfiniteSamplesAreOrderedAsNumbers) {
  EXPECT_EQ(quantile({1, kInf}, 0), 1);
  EXPECT_EQ(quantile({1, kInf}, 1), kInf);
  EXPECT_EQ(median({kInf, 1, 2, kInf}), kInf);  // between 2 and inf
  EXPECT_EQ(median({kInf, kInf}), kInf);
  EXPECT_EQ(median({-kInf, 0, 5}), 0);
}

TEST(Quantile, QOutsideTheUnitIntervalIsRejected) {
  for (double q : {-0.01, 1.01, kNaN}) EXPECT_THROW(quantile({1, 2}, q), std::invalid_argument) << q;
}

}  // namespace
}  // namespace dualeye
