// The progress line: bar, share, amount, rate and time left; nothing when off, and the
// last line when forced, even off a terminal (where tests run).
#include "app/progress_bar.h"

#include <gtest/gtest.h>

#include <string>

namespace testbed::app {
namespace {

TEST(ProgressBar, TheLineSaysHowFarHowFastAndHowLong) {
  const ProgressBar bar("simulating", 20.0, "s", ProgressBar::Mode::kOff);
  const std::string half = bar.Line(10.0, 2.0);
  EXPECT_NE(half.find("simulating"), std::string::npos) << half;
  EXPECT_NE(half.find("[###############               ]"), std::string::npos) << half;
  EXPECT_NE(half.find(" 50%"), std::string::npos) << half;
  EXPECT_NE(half.find("10 / 20 s"), std::string::npos) << half;
  EXPECT_NE(half.find("5 x real time"), std::string::npos) << half;
  EXPECT_NE(half.find("2 s left"), std::string::npos) << half;
  const std::string done = bar.Line(20.0, 4.0);
  EXPECT_NE(done.find("100%"), std::string::npos) << done;
  EXPECT_EQ(done.find("left"), std::string::npos) << done;
  const ProgressBar frames("rendering", 300, "frames", ProgressBar::Mode::kOff);
  EXPECT_NE(frames.Line(100, 10.0).find("10 frames/s, 20 s left"), std::string::npos) << frames.Line(100, 10.0);
  EXPECT_NE(ProgressBar("long", 1e6, "s", ProgressBar::Mode::kOff).Line(1, 1).find("h "), std::string::npos);
}

}  // namespace
}  // namespace testbed::app
