#include "math/quantile.h"

#include <gtest/gtest.h>

#include <cmath>

namespace testbed::math {
namespace {

TEST(Quantile, InterpolatesBetweenOrderStatistics) {
  const std::vector<double> v = {1, 2, 3, 4};
  EXPECT_EQ(Quantile(v, 0.0), 1.0);
  EXPECT_EQ(Quantile(v, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(Quantile(v, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(Quantile(v, 0.1), 1.3);  // numpy.quantile([1, 2, 3, 4], 0.1)
  EXPECT_TRUE(std::isnan(Quantile({}, 0.5)));
}

TEST(Quantile, MedianOfAnOddCountIsTheMiddleValue) {
  const std::vector<double> v = {-2, 0.5, 7};
  EXPECT_EQ(Quantile(v, 0.0), -2.0);
  EXPECT_EQ(Quantile(v, 0.5), 0.5);
  EXPECT_EQ(Quantile(v, 1.0), 7.0);
  EXPECT_DOUBLE_EQ(Quantile(v, 0.75), 3.75);  // numpy.quantile([-2, 0.5, 7], 0.75)
}

TEST(Quantile, OneValueIsEveryQuantile) {
  for (const double p : {0.0, 0.01, 0.5, 0.99, 1.0}) EXPECT_EQ(Quantile({3.5}, p), 3.5) << p;
}

TEST(UnsortedQuantile, SortsItsCopyFirst) {
  EXPECT_DOUBLE_EQ(UnsortedQuantile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(UnsortedQuantile({10, 0}, 0.99), 9.9);
  EXPECT_TRUE(std::isnan(UnsortedQuantile({}, 0.5)));
}

}  // namespace
}  // namespace testbed::math
