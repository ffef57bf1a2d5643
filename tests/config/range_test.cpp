// Bounds: the messages of a violation, the docs' text, and numbers written so that they
// read back to the same double.
#include "config/range.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>

namespace testbed::config {
namespace {

TEST(Range, MessagesNameTheBoundTheUnitAndTheReason) {
  EXPECT_EQ(CheckRange(-1, kPositive, "m", "k")->message, "must be > 0 m, found -1 m");
  EXPECT_EQ(CheckRange(-1, kNonNegative, "", "k")->message, "must be >= 0, found -1");
  const Range steer{0, true, std::numbers::pi / 2, true, "pi/2", "tan phi is singular there"};
  EXPECT_EQ(CheckRange(1.6, steer, "rad", "k")->message,
            "must be < pi/2 rad (tan phi is singular there), found 1.6 rad");
  EXPECT_EQ(CheckRange(0, kAtLeastOne, "", "k", true)->message, "must be a positive integer, found 0");
  EXPECT_EQ(CheckRange(-2, {0, false}, "", "k", true)->message, "must be an integer >= 0, found -2");
  EXPECT_EQ(CheckRange(9000, {16, false, 8192, false}, "pixels", "k", true)->message,
            "must lie in 16..8192 pixels, found 9000");
  EXPECT_EQ(CheckRange(std::numeric_limits<double>::infinity(), kAnyNumber, "", "k")->message,
            "must be a finite number, found inf");
  EXPECT_EQ(CheckRange(-0.5, kPositive, "m", "robot.mass")->key(), "robot.mass");
  EXPECT_FALSE(CheckRange(0.5, kPositive, "m", "k"));
  EXPECT_FALSE(CheckRange(0, kNonNegative, "m", "k"));
}

TEST(Range, DocsText) {
  EXPECT_EQ(RangeText(kPositive, false), "> 0");
  EXPECT_EQ(RangeText(kNonNegative, false), "≥ 0");
  EXPECT_EQ(RangeText({0, true, std::numbers::pi / 2, true, "pi/2"}, false), "> 0 and < π/2");
  EXPECT_EQ(RangeText({16, false, 8192, false}, true), "16 … 8192");
  EXPECT_EQ(RangeText(kAnyNumber, false), "");
}

TEST(Range, FormatNumberIsShortAndExact) {
  EXPECT_EQ(FormatNumber(0.1), "0.1");
  EXPECT_EQ(FormatNumber(50), "50");
  EXPECT_EQ(FormatNumber(1e-9), "1e-09");
  EXPECT_EQ(FormatNumber(-0.0), "-0");
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::uint64_t> bits;
  for (int i = 0; i < 10000; ++i) {
    const std::uint64_t b = bits(rng);
    double v;
    std::memcpy(&v, &b, sizeof v);
    if (!std::isfinite(v)) continue;
    const std::string text = FormatNumber(v);
    double back = 0;
    std::from_chars(text.data(), text.data() + text.size(), back);
    EXPECT_EQ(back, v) << text;
  }
}

}  // namespace
}  // namespace testbed::config
