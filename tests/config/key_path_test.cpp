// Key paths as the command line writes them: keys, indices, their columns, and errors.
#include "config/key_path.h"

#include <gtest/gtest.h>

namespace testbed::config {
namespace {

TEST(KeyPath, ParsesKeysAndIndicesWithTheirColumns) {
  std::string error;
  const KeyPath p = ParseKeyPath("obstacles[10].motion.waypoints[1][0]", 7, &error);
  ASSERT_TRUE(error.empty()) << error;
  ASSERT_EQ(p.size(), 6u);
  EXPECT_EQ(p[0].key, "obstacles");
  EXPECT_EQ(p[0].column, 7);
  EXPECT_TRUE(p[1].is_index());
  EXPECT_EQ(p[1].index, 10u);
  EXPECT_EQ(p[1].column, 16);
  EXPECT_EQ(p[2].key, "motion");
  EXPECT_EQ(p[4].index, 1u);
  EXPECT_EQ(p[5].index, 0u);
  EXPECT_EQ(FormatKeyPath(p, p.size()), "obstacles[10].motion.waypoints[1][0]");
  EXPECT_EQ(FormatKeyPath(p, 3), "obstacles[10].motion");
}

TEST(KeyPath, RejectsWhatIsNotAPath) {
  for (const char* bad : {"", ".a", "a.", "a..b", "[0]", "a[", "a[x]", "a[1", "a b", "a-b", "a]"}) {
    std::string error;
    EXPECT_TRUE(ParseKeyPath(bad, 1, &error).empty()) << bad;
    EXPECT_FALSE(error.empty()) << bad;
  }
  std::string error;
  ParseKeyPath("robot..mass", 7, &error);
  EXPECT_EQ(error, "expected a key (letters, digits, '_') at column 13");
}

// Item 9 of the reliability issue: an index past size_t once read as 0 (obstacle 0).
TEST(KeyPath, AnIndexTooLargeIsAnErrorAtTheIndex) {
  for (const std::string number : {"18446744073709551616", "99999999999999999999", "184467440737095516150"}) {
    std::string error;
    EXPECT_TRUE(ParseKeyPath("obstacles[" + number + "].shape.radius", 1, &error).empty()) << number;
    EXPECT_EQ(error, "index " + number + " is too large at column 11") << number;
  }
  std::string error;
  const KeyPath largest = ParseKeyPath("a[18446744073709551615]", 1, &error);
  ASSERT_EQ(largest.size(), 2u) << error;
  EXPECT_EQ(largest[1].index, 18446744073709551615u);
  // Leading zeros are the same index: the sweep loader compares parsed paths.
  EXPECT_EQ(ParseKeyPath("a[007]", 1, &error)[1].index, 7u);
}

}  // namespace
}  // namespace testbed::config
