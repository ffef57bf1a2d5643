// Sample quantiles by linear interpolation between order statistics (Hyndman & Fan type 7,
// numpy's and R's default): the sweeps' summaries, a run's filter times, the benchmarks'
// medians and percentiles. No I/O.
#pragma once

#include <vector>

namespace testbed::math {

// Quantile p ∈ [0, 1] of values sorted in ascending order; NaN for no values.
double Quantile(const std::vector<double>& sorted, double p);

// The same of values in any order (the copy is sorted).
double UnsortedQuantile(std::vector<double> values, double p);

}  // namespace testbed::math
