// The hidden siblings a run gives its output directory NAME while it replaces it: the
// staging directory it writes into (`.NAME.testbed-staging`) and, where the file system
// cannot swap two directories in one step, the previous outputs moved aside
// (`.NAME.testbed-old`). A user's directory must never be taken for one of them, so a
// scene name or an output directory's name may neither start with '.' nor end in either
// suffix.
#pragma once

#include <string>
#include <string_view>

namespace testbed::common {

inline constexpr std::string_view kStagingSuffix = ".testbed-staging";
inline constexpr std::string_view kPreviousSuffix = ".testbed-old";

// ".NAME.testbed-staging" and ".NAME.testbed-old".
std::string StagingName(std::string_view dir_name);
std::string PreviousName(std::string_view dir_name);

// Why `name` cannot name an output directory ("starts with '.'", ...), or "" when it can.
std::string ReservedNameProblem(std::string_view name);

}  // namespace testbed::common
