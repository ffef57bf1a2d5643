// What the laws that solve a Riccati equation (SDRE, LQR) write besides their input: per
// control step the state weights Q(e) used, the solve's status and relative residual and
// whether the documented fallback answered; per run the steps without a stabilising
// solution (`riccati_failures`, the fallbacks).
#pragma once

#include <Eigen/Core>

#include "controllers/controller.h"
#include "math/care_options.h"

namespace testbed::controllers {

const LawDiagnostics& RiccatiDiagnostics();
inline constexpr const char* kRiccatiFailures = "riccati_failures";  // the run value's name

// The state of a Riccati law over a run: what its run value counts.
struct RiccatiLawState : ControllerState {
  long failures = 0;  // control steps answered by the fallback
};

// One step's values of RiccatiDiagnostics().step into out->step_values; a fallback is
// counted in *state.
void SetRiccatiStep(const Eigen::Matrix<double, 5, 1>& q_diag, math::CareStatus status, double relative_residual,
                    bool fallback, RiccatiLawState* state, ControlOutput* out);

// One step's values read back (from ControlOutput::step_values or ControlSample::law_values).
struct RiccatiStep {
  Eigen::Matrix<double, 5, 1> q_diag = Eigen::Matrix<double, 5, 1>::Zero();  // Q(e) used
  math::CareStatus status = math::CareStatus::kOk;
  double relative_residual = 0.0;  // dimensionless
  bool fallback = false;           // u came from the documented fallback (a failure)
};
RiccatiStep RiccatiStepOf(const std::vector<double>& step_values);
inline RiccatiStep RiccatiStepOf(const ControlOutput& out) { return RiccatiStepOf(out.step_values); }

// The run values of a RiccatiLawState.
std::vector<double> RiccatiRunValues(const ControllerState& state);

// The non-finite-state output of a Riccati law: u = 0, Q = 0, status invalid_input, a
// fallback (so a failure).
ControlOutput RiccatiNonFinite(ControllerState* state);

}  // namespace testbed::controllers
