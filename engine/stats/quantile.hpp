// Quantiles of a sample, one definition for the whole project (the tracker's hue adaptation, the analysis and
// bench tables, the tests' thresholds), so that a median printed in one place is the median meant in another.
#pragma once

#include <vector>

namespace dualeye::stats {

// The q-quantile of `samples` by linear interpolation between order statistics (Hyndman and Fan's type 7, the
// default of R and numpy): with the samples sorted, x_0 <= ... <= x_{n-1}, and h = q (n - 1), it is
// x_floor(h) + (h - floor(h)) (x_floor(h)+1 - x_floor(h)). So q = 0 is the least sample, q = 1 the greatest, and
// the median of an even count is the mean of the middle two. A result that falls on a sample is that sample
// exactly.
// Empty samples, or any NaN among them: NaN (a statistic of unknown samples is unknown, and NaN cannot be
// ordered). q outside [0, 1], or NaN: std::invalid_argument.
double quantile(std::vector<double> samples, double q);

// quantile(samples, 0.5).
double median(std::vector<double> samples);

}  // namespace dualeye::stats
