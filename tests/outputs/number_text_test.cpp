// Numbers in the outputs: the shortest text that reads back as the same double.
#include "outputs/number_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>

namespace testbed::outputs {
namespace {

TEST(NumberText, IsTheShortestTextThatReadsBackExactly) {
  EXPECT_EQ(NumberText(1.791), "1.791");
  EXPECT_EQ(NumberText(0.1 + 0.2), "0.30000000000000004");  // a different double: all its digits
  EXPECT_EQ(NumberText(0.0), "0");
  EXPECT_EQ(NumberText(-2.5), "-2.5");
  EXPECT_EQ(NumberText(1e-300), "1e-300");
  EXPECT_EQ(NumberText(std::numeric_limits<double>::infinity()), "inf");
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1e6, 1e6);
  for (int i = 0; i < 10000; ++i) {
    const double v = u(rng) * std::pow(10.0, static_cast<int>(rng() % 40) - 20);
    const std::string text = NumberText(v);
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), v) << text;
    EXPECT_LE(text.size(), 24u);
  }
}

}  // namespace
}  // namespace testbed::outputs
