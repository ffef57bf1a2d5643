// A feedback law for the bicycle model, as a run composes it: a nominal law (SDRE with a
// shaped cost, the LQR baseline, pure pursuit, a plug-in) and optional input filters
// (control_stack.h). A Controller is constant (the model); what changes between control
// steps lives in the ControllerState it makes (the context), so one controller serves any
// number of runs. Each law declares what it writes besides its input (law_diagnostics.h).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "config/validation_proof.h"
#include "controllers/bicycle_model.h"
#include "controllers/controller_config.h"
#include "controllers/law_diagnostics.h"
#include "controllers/observation.h"

namespace testbed::controllers {

// The mutable state of one controller over one run; each controller defines its own.
class ControllerState {
 public:
  virtual ~ControllerState() = default;
};

// What a safety filter did at one control step (zeros when the stack has none).
struct FilterStep {
  bool present = false;             // a safety filter ran
  int obstacle_rows = 0;            // obstacle barrier rows (obstacles within range)
  int active_obstacle_rows = 0;     // of those, in the QP's active set
  bool input_bound_active = false;  // |a| = max_accel or |ω| = max_steer_rate held u
  bool limit_active = false;        // a speed or steering-angle row held u
  double max_slack = 0.0;           // largest slack δ on an obstacle row (m/s²); 0: none needed
  double min_barrier = 0.0;         // smallest barrier h among the rows (m); +inf without rows
  bool failed = false;              // not solved (QP unsolved: u_nom clamped; state not finite: u_nom)
  double seconds = 0.0;             // wall time of the filter (printed, never written)
};

struct ControlOutput {
  InputVector u = InputVector::Zero();          // commanded (a, ω) (m/s², rad/s)
  InputVector u_nominal = InputVector::Zero();  // the nominal law's u, before any filter
  std::vector<double> step_values;  // the nominal law's LawDiagnostics::step, in order
  bool warm_solve = false;          // answered from a warm start (SDRE's Riccati path)
  FilterStep filter;
};

class Controller {
 public:
  virtual ~Controller() = default;

  virtual std::unique_ptr<ControllerState> MakeState() const = 0;

  // What the law writes besides its input; none by default.
  virtual const LawDiagnostics& Diagnostics() const;
  // The run's values of Diagnostics().run so far (after the last control step: the run's).
  virtual std::vector<double> RunValues(const ControllerState& state) const;

  // One control step. Never throws for numerical trouble: a non-finite measured state
  // gives u = 0 (NonFinite()); each controller documents its own fallback for the rest.
  // A law that cannot compute (a plug-in's error) throws LawError.
  ControlOutput Compute(const Observation& obs, ControllerState* state) const;

 protected:
  // Compute with a finite measured state.
  virtual ControlOutput DoCompute(const Observation& obs, ControllerState* state) const = 0;
  // The output for a non-finite measured state: u = 0, every step value NaN.
  virtual ControlOutput NonFinite(const Observation& obs, ControllerState* state) const;
};

// A law could not compute a step: the run fails (exit 1, a sweep's error row).
class LawError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The user interrupted a law as it computed (Ctrl-C in a Python law): not the run's
// failure but the end of what runs it; a sweep stops at once, without an error row.
class LawInterrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The configuration's law L, checked by ValidateController unless given the proof that it
// was checked as part of its scene; throws config::ConfigError (its what() starts with
// `context`) for a rejected configuration or another law. What every law's constructor
// calls first.
template <class L>
const L& CheckedLaw(const ControllerConfig& config, double wheelbase, const std::optional<config::ValidationProof>& proof,
                    std::string_view context) {
  if (!proof) config::ThrowIfIssue(context, ValidateController(config, wheelbase));
  if (const L* law = std::get_if<L>(&config.law)) return *law;
  throw config::ConfigError(context, config::Issue("type", "is '" + std::string(LawName(config.law)) + "', expected '" +
                                                               std::string(L::kName) + "'"));
}

// The nominal law the configuration names, for a robot of this wheelbase (m). Throws
// config::ConfigError for a configuration that ValidateController rejects, unless given
// the proof that it was checked as part of its scene; a plug-in is loaded and probed
// whatever the proof (its errors name `library` or `params`).
std::unique_ptr<Controller> MakeController(const ControllerConfig& config, double wheelbase,
                                           std::optional<config::ValidationProof> proof = std::nullopt);

}  // namespace testbed::controllers
