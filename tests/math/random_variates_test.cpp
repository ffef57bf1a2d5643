#include "math/random_variates.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace testbed::math {
namespace {

struct Moments {
  double mean = 0.0;
  double stddev = 0.0;
};

template <class Draw>
Moments Sample(int n, Draw draw) {
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = draw();
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n;
  return {mean, std::sqrt((sum2 - n * mean * mean) / (n - 1))};
}

TEST(Normal, SampleMomentsMatchTheParameters) {
  CounterRng rng(11, 0);
  const int n = 200000;
  const Moments m = Sample(n, [&] { return Normal(&rng, 2.0, 0.5); });
  // |mean - μ| < 4σ/√n, |s/σ - 1| < 4/√(2n).
  EXPECT_LT(std::abs(m.mean - 2.0), 4 * 0.5 / std::sqrt(n));
  EXPECT_LT(std::abs(m.stddev / 0.5 - 1.0), 4 / std::sqrt(2.0 * n));
}

TEST(Normal, TailFractionsMatchTheGaussian) {
  CounterRng rng(12, 0);
  const int n = 200000;
  int beyond_1 = 0, beyond_2 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = std::abs(Normal(&rng, 0.0, 1.0));
    beyond_1 += x > 1.0;
    beyond_2 += x > 2.0;
  }
  // P(|X| > 1) = 0.3173, P(|X| > 2) = 0.0455; 5 binomial standard deviations.
  EXPECT_NEAR(beyond_1 / double(n), 0.3173, 5 * std::sqrt(0.3173 * 0.6827 / n));
  EXPECT_NEAR(beyond_2 / double(n), 0.0455, 5 * std::sqrt(0.0455 * 0.9545 / n));
}

TEST(UniformReal, StaysInItsIntervalWithTheRightMean) {
  CounterRng rng(13, 0);
  const int n = 100000;
  const Moments m = Sample(n, [&] {
    const double x = UniformReal(&rng, -3.0, 5.0);
    EXPECT_GE(x, -3.0);
    EXPECT_LT(x, 5.0);
    return x;
  });
  const double sigma = 8.0 / std::sqrt(12.0);
  EXPECT_LT(std::abs(m.mean - 1.0), 4 * sigma / std::sqrt(n));
  EXPECT_LT(std::abs(m.stddev / sigma - 1.0), 0.02);
  EXPECT_EQ(UniformReal(&rng, 2.5, 2.5), 2.5);
}

TEST(UniformInteger, CoversEveryValueEvenly) {
  CounterRng rng(14, 0);
  const int n = 70000;
  std::vector<int> counts(7, 0);
  for (int i = 0; i < n; ++i) {
    const std::int64_t k = UniformInteger(&rng, -3, 3);
    ASSERT_GE(k, -3);
    ASSERT_LE(k, 3);
    ++counts[static_cast<size_t>(k + 3)];
  }
  // Pearson's χ² with 6 degrees of freedom: P(χ² > 22.46) = 0.001.
  double chi2 = 0.0;
  for (int c : counts) chi2 += (c - n / 7.0) * (c - n / 7.0) / (n / 7.0);
  EXPECT_LT(chi2, 22.46);
}

TEST(UniformInteger, HandlesSingleValuesAndTheWholeRange) {
  CounterRng rng(15, 0);
  EXPECT_EQ(UniformInteger(&rng, 4, 4), 4);
  const std::int64_t lo = INT64_MIN, hi = INT64_MAX;
  const std::int64_t x = UniformInteger(&rng, lo, hi);
  EXPECT_GE(x, lo);
  EXPECT_LE(x, hi);
}

TEST(Variates, ConsumeAFixedNumberOfDraws) {
  CounterRng rng(16, 0);
  UniformReal(&rng, 0, 1);
  EXPECT_EQ(rng.draws(), 1u);
  Normal(&rng, 0, 1);
  EXPECT_EQ(rng.draws(), 3u);
}

}  // namespace
}  // namespace testbed::math
