#include "outputs/law_value_text.h"

#include <cmath>

#include "outputs/number_text.h"

namespace testbed::outputs {

void AppendLawValue(std::string* out, const controllers::DiagnosticColumn& column, double value) {
  using K = controllers::DiagnosticColumn::Kind;
  if (!std::isfinite(value)) {  // a non-finite state's step: no count, flag or label to speak of
    AppendNumber(out, value);
    return;
  }
  switch (column.kind) {
    case K::kNumber: AppendNumber(out, value); return;
    case K::kCount:
      if (std::abs(value) < 9.2e18) {  // within long
        out->append(std::to_string(static_cast<long>(value)));
      } else {
        AppendNumber(out, value);
      }
      return;
    case K::kFlag: out->append(value != 0.0 ? "1" : "0"); return;
    case K::kLabel:
      if (value >= 0 && value < static_cast<double>(column.labels.size())) {
        out->append(column.labels[static_cast<size_t>(value)]);
      }
      return;
  }
}


std::string LawValueText(const controllers::DiagnosticColumn& column, double value) {
  std::string text;
  AppendLawValue(&text, column, value);
  return text;
}

}  // namespace testbed::outputs
