// Counts read as English: the plural for every count but 1 (0 too).
#include "common/plural.h"

#include <gtest/gtest.h>

namespace testbed::common {
namespace {

TEST(Counted, OneIsSingularEveryOtherCountPlural) {
  EXPECT_EQ(Counted(1, "grid point"), "1 grid point");
  EXPECT_EQ(Counted(2, "grid point"), "2 grid points");
  EXPECT_EQ(Counted(0, "run"), "0 runs");
  EXPECT_EQ(Counted(1LL << 40, "thread"), "1099511627776 threads");
}

}  // namespace
}  // namespace testbed::common
