#include "controllers/sdre_controller.h"

#include "controllers/cost_shaping.h"

namespace testbed::controllers {
namespace {

// The configuration, once CheckedLaw has found its SDRE law valid.
const ControllerConfig& Checked(const ControllerConfig& config, double wheelbase,
                                const std::optional<config::ValidationProof>& proof) {
  CheckedLaw<SdreConfig>(config, wheelbase, proof, "SdreController");
  return config;
}

}  // namespace

SdreController::SdreController(const ControllerConfig& config, double wheelbase,
                               std::optional<config::ValidationProof> proof)
    : config_(Checked(config, wheelbase, proof)),
      sdc_{wheelbase, sdre().alpha, sdre().v_floor} {}

std::unique_ptr<ControllerState> SdreController::MakeState() const {
  return std::make_unique<SdreState>();
}

ControlOutput SdreController::DoCompute(const Observation& obs, ControllerState* state) const {
  SdreState& memory = static_cast<SdreState&>(*state);
  const StateVector e = ErrorCoordinates(obs.state, obs.goal);
  const Eigen::Vector2d xy = obs.state.head<2>();
  const RiccatiWeights& w = sdre().weights;
  const Eigen::Matrix<double, 5, 1> q_diag =
      ShapedQDiagonal(sdre().cost, {w.q_base, sdre().epsilon, e, xy, NearestObstacleCentre(xy, obs.obstacles)});

  // Fixed-size solver: no heap allocation on the per-step hot path.
  const Eigen::Matrix<double, 5, 5> Q = q_diag.asDiagonal();
  const Eigen::Matrix2d R = w.r_diag.asDiagonal();
  const SdcMatrixA A = SdcA(obs.state, sdc_);
  // The cold path while the warm start is empty; a failed solve leaves it as it was.
  const math::CareResult5x2 result = math::SolveCareWarm5x2(A, SdcB(), Q, R, &memory.care, w.riccati);
  ControlOutput out;
  const bool ok = result.status == math::CareStatus::kOk;
  SetRiccatiStep(q_diag, result.status, result.relative_residual, !ok, &memory, &out);
  if (ok) {
    memory.last_k = result.K;
    out.warm_solve = result.used_warm_start;
    out.u = -result.K * e;
    return out;
  }
  // Documented fallback: hold the last stabilising gain; with none yet, command zero.
  out.u = memory.last_k ? InputVector(-*memory.last_k * e) : InputVector::Zero();
  return out;
}

}  // namespace testbed::controllers
