// One value a control law declares (a trajectory column's or a run value) as the CSV
// outputs write it: a count as a whole number, a flag as 0 or 1, a label as its text, a
// number in its shortest exact text; a value that is not finite as "nan", "inf", "-inf".
// trajectory.csv and a sweep's results.csv both write law values through it.
#pragma once

#include <string>

#include "controllers/law_diagnostics.h"

namespace testbed::outputs {

void AppendLawValue(std::string* out, const controllers::DiagnosticColumn& column, double value);
std::string LawValueText(const controllers::DiagnosticColumn& column, double value);

}  // namespace testbed::outputs
