// The bound a configuration number must respect, as the schema declares it: the checks of
// the validation functions and the constraints column of docs/scene-format.md both come
// from it.
#pragma once

#include <limits>
#include <string>
#include <string_view>

#include "config/config_issue.h"

namespace testbed::config {

struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  bool lo_open = false;  // lo < v instead of lo <= v
  double hi = std::numeric_limits<double>::infinity();
  bool hi_open = false;     // v < hi instead of v <= hi
  std::string_view hi_name;  // how messages write hi ("pi/2"); "" = the number
  std::string_view why;      // the reason, added to a violation's message
  std::string_view lo_name;  // how messages write lo ("-pi/2"); "" = the number

  constexpr bool Contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  constexpr bool Bounded() const {
    return lo != -std::numeric_limits<double>::infinity() ||
           hi != std::numeric_limits<double>::infinity();
  }
};

inline constexpr Range kAnyNumber{};
inline constexpr Range kPositive{0.0, true};
inline constexpr Range kNonNegative{0.0, false};
inline constexpr Range kAtLeastOne{1.0, false};

// "must be > 0 m, found -1 m" at `key`, or nothing when v is finite and lies in the range.
// Integers read as "must be a positive integer, found 0".
MaybeIssue CheckRange(double v, const Range& range, std::string_view unit, const std::string& key,
                      bool integer = false);

// The range as the docs write it: "> 0", "≥ 0 and < π/2", "16 … 8192"; "" when unbounded.
std::string RangeText(const Range& range, bool integer);

// A number in a message with 12 significant digits ("0.0105", "1e+20"), as the loader's
// messages have always printed them.
std::string MessageNumber(double v);

// A number as messages and canonical scenes write it: the shortest text that reads back
// to the same double ("0.1", "1e-09", "50").
std::string FormatNumber(double v);

}  // namespace testbed::config
