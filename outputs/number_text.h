// How the outputs write a number: the shortest text that reads back as the same double
// (std::to_chars), so `1.791` and not `1.7910000000000001` or a 10-digit rounding. Used
// by every CSV; nlohmann::json writes JSON numbers the same way.
#pragma once

#include <string>

namespace testbed::outputs {

// Shortest round-trip text of `value`; "inf", "-inf", "nan" for the non-finite.
std::string NumberText(double value);

// Appends NumberText(value) to *out without a temporary string.
void AppendNumber(std::string* out, double value);

}  // namespace testbed::outputs
