// A feedback law for the bicycle model, as a run composes it: a nominal controller (SDRE
// with a shaped cost, or the LQR baseline) and optional input filters (control_stack.h).
// A Controller is constant (the model); what changes between control steps lives in the
// ControllerState it makes (the context), so one controller serves any number of runs.
#pragma once

#include <optional>
#include <Eigen/Core>
#include <memory>

#include "config/validation_proof.h"
#include "controllers/bicycle_model.h"
#include "controllers/controller_config.h"
#include "controllers/observation.h"
#include "math/care_options.h"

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
  InputVector u = InputVector::Zero();                          // commanded (a, ω)
  InputVector u_nominal = InputVector::Zero();  // the nominal law's u, before any filter
  Eigen::Matrix<double, 5, 1> q_diag = Eigen::Matrix<double, 5, 1>::Zero();  // Q(e) used
  math::CareStatus status = math::CareStatus::kOk;              // this step's Riccati status
  bool fallback = false;          // u came from the documented fallback (counted as a failure)
  bool warm_solve = false;        // the warm-started Riccati path answered
  double relative_residual = 0.0; // this step's Riccati residual (dimensionless)
  FilterStep filter;
};

class Controller {
 public:
  virtual ~Controller() = default;

  virtual std::unique_ptr<ControllerState> MakeState() const = 0;

  // One control step. Never throws for numerical trouble: a non-finite measured state
  // gives u = 0, status kInvalidInput and `fallback`; each controller documents its own
  // fallback for the rest.
  ControlOutput Compute(const Observation& obs, ControllerState* state) const;

 protected:
  // Compute with a finite measured state.
  virtual ControlOutput DoCompute(const Observation& obs, ControllerState* state) const = 0;
};

// The nominal law the configuration names, for a robot of this wheelbase (m). Throws
// config::ConfigError for a configuration that ValidateController rejects, unless given
// the proof that it was checked as part of its scene.
std::unique_ptr<Controller> MakeController(const ControllerConfig& config, double wheelbase,
                                           std::optional<config::ValidationProof> proof = std::nullopt);

}  // namespace testbed::controllers
