// A key path as the command line and messages write it: `controller.R`,
// `obstacles[0].motion.start`, `controller.Q[2]`.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace testbed::config {

struct KeySegment {
  std::string key;        // a map key, or "" for an index
  std::size_t index = 0;  // a sequence index, when key is ""
  int column = 1;         // 1-based position of the segment in the text it was parsed from

  bool is_index() const { return key.empty(); }
};

using KeyPath = std::vector<KeySegment>;

// Parses "a.b[2].c"; keys are letters, digits and '_'. On a syntax error returns an empty
// path and sets *error to what is wrong and, when given, *error_column to where (columns
// count from `first_column`).
KeyPath ParseKeyPath(std::string_view text, int first_column, std::string* error, int* error_column = nullptr);

// The dotted form of segments [0, end): "obstacles[0].motion".
std::string FormatKeyPath(const KeyPath& path, std::size_t end);

// Whether `a` is `b`, or one lies inside the other (`goal` and `goal.x`), segment by
// segment: `obstacles[00]` is `obstacles[0]`.
bool PathsOverlap(const KeyPath& a, const KeyPath& b);

}  // namespace testbed::config
