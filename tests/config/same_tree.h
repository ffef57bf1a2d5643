// Test helper: two config::Node trees hold the same kinds, texts, quoting and children
// (places aside).
#pragma once

#include <gtest/gtest.h>

#include "config/node.h"

namespace testbed::config {

inline void ExpectSameTree(const Node& a, const Node& b) {
  ASSERT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.text, b.text);
  EXPECT_EQ(a.quoted, b.quoted);
  ASSERT_EQ(a.items.size(), b.items.size());
  for (size_t i = 0; i < a.items.size(); ++i) ExpectSameTree(a.items[i], b.items[i]);
  ASSERT_EQ(a.entries.size(), b.entries.size());
  for (size_t i = 0; i < a.entries.size(); ++i) {
    EXPECT_EQ(a.entries[i].key, b.entries[i].key);
    ExpectSameTree(a.entries[i].value, b.entries[i].value);
  }
}

}  // namespace testbed::config
