#include "controllers/riccati_diagnostics.h"

#include <string>

namespace testbed::controllers {

const LawDiagnostics& RiccatiDiagnostics() {
  using K = DiagnosticColumn::Kind;
  static const LawDiagnostics diagnostics = [] {
    LawDiagnostics d;
    for (const char* q : {"q_x", "q_y", "q_theta", "q_v", "q_phi"}) d.step.push_back({q, K::kNumber, {}});
    DiagnosticColumn status{"riccati_status", K::kLabel, {}};
    for (math::CareStatus s : {math::CareStatus::kOk, math::CareStatus::kInvalidInput, math::CareStatus::kNotStabilising,
                               math::CareStatus::kResidualTooLarge, math::CareStatus::kNoConvergence}) {
      status.labels.emplace_back(math::ToString(s));  // in enumeration order: the value is the index
    }
    d.step.push_back(status);
    d.step.push_back({"riccati_residual", K::kNumber, {}});
    d.step.push_back({"fallback", K::kFlag, {}});
    d.run.push_back({kRiccatiFailures, K::kCount, {}});
    return d;
  }();
  return diagnostics;
}

void SetRiccatiStep(const Eigen::Matrix<double, 5, 1>& q_diag, math::CareStatus status, double relative_residual,
                    bool fallback, RiccatiLawState* state, ControlOutput* out) {
  out->step_values.assign(q_diag.data(), q_diag.data() + 5);
  out->step_values.push_back(static_cast<double>(static_cast<int>(status)));
  out->step_values.push_back(relative_residual);
  out->step_values.push_back(fallback ? 1.0 : 0.0);
  if (fallback) ++state->failures;
}

RiccatiStep RiccatiStepOf(const std::vector<double>& v) {
  RiccatiStep step;
  if (v.size() != RiccatiDiagnostics().step.size()) return step;
  for (int i = 0; i < 5; ++i) step.q_diag[i] = v[static_cast<size_t>(i)];
  step.status = static_cast<math::CareStatus>(static_cast<int>(v[5]));
  step.relative_residual = v[6];
  step.fallback = v[7] != 0.0;
  return step;
}

std::vector<double> RiccatiRunValues(const ControllerState& state) {
  return {static_cast<double>(static_cast<const RiccatiLawState&>(state).failures)};
}

ControlOutput RiccatiNonFinite(ControllerState* state) {
  ControlOutput out;
  SetRiccatiStep(Eigen::Matrix<double, 5, 1>::Zero(), math::CareStatus::kInvalidInput, 0.0, true,
                 static_cast<RiccatiLawState*>(state), &out);
  return out;
}

}  // namespace testbed::controllers
