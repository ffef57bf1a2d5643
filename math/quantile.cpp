#include "math/quantile.h"

#include <algorithm>
#include <cmath>

namespace testbed::math {

double Quantile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return NAN;
  const double h = (static_cast<double>(sorted.size()) - 1) * p;
  const auto lo = static_cast<size_t>(std::floor(h));
  const size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

double UnsortedQuantile(std::vector<double> values, double p) {
  std::sort(values.begin(), values.end());
  return Quantile(values, p);
}

}  // namespace testbed::math
