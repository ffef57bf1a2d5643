// What a control law writes besides its input, declared once when it is built: columns of
// trajectory.csv (one value per control step) and values of the run (metrics.json and a
// sweep's results.csv). A law without any writes none.
#pragma once

#include <string>
#include <vector>

namespace testbed::controllers {

struct DiagnosticColumn {
  // How a value is written: a number (shortest exact text, "nan", "inf"), a whole number,
  // a flag (0 or 1) or one of `labels` (the value is its index).
  enum class Kind { kNumber, kCount, kFlag, kLabel };
  std::string name;
  Kind kind = Kind::kNumber;
  std::vector<std::string> labels;  // kLabel
};

struct LawDiagnostics {
  std::vector<DiagnosticColumn> step;  // ControlOutput::step_values, in this order
  std::vector<DiagnosticColumn> run;   // Controller::RunValues, in this order
};

}  // namespace testbed::controllers
