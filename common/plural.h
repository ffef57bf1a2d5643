// A count with its noun, for console lines and messages: "1 grid point", "2 grid points",
// never "1 grid points" nor "run(s)".
#pragma once

#include <string>
#include <string_view>

namespace testbed::common {

// "N noun", the noun in the plural (noun + "s": every noun the testbed counts is regular)
// unless N is 1.
std::string Counted(long long n, std::string_view noun);

}  // namespace testbed::common
