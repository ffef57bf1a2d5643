#include "controllers/lqr_controller.h"

#include <cmath>

#include "controllers/sdc_factorization.h"
#include "math/care_solver.h"

namespace testbed::controllers {

Eigen::Matrix<double, 5, 5> LinearizedA(const WorkingPoint& wp, double wheelbase) {
  Eigen::Matrix<double, 5, 5> A = Eigen::Matrix<double, 5, 5>::Zero();
  const double c = std::cos(wp.theta), s = std::sin(wp.theta);
  const double cphi = std::cos(wp.phi);
  A(0, 2) = -wp.v * s;
  A(0, 3) = c;
  A(1, 2) = wp.v * c;
  A(1, 3) = s;
  A(2, 3) = std::tan(wp.phi) / wheelbase;
  A(2, 4) = wp.v / (wheelbase * cphi * cphi);
  return A;
}

LqrSolution SolveLqr(const WorkingPoint& wp, double wheelbase,
                     const Eigen::Matrix<double, 5, 1>& q_diag, const Eigen::Vector2d& r_diag,
                     const math::CareOptions& options) {
  const Eigen::MatrixXd A = LinearizedA(wp, wheelbase);
  const Eigen::MatrixXd B = SdcB();
  const Eigen::MatrixXd Q = q_diag.asDiagonal();
  const Eigen::MatrixXd R = r_diag.asDiagonal();
  const math::CareResult result = math::SolveCare(A, B, Q, R, options);
  LqrSolution out;
  out.status = result.status;
  if (result.status == math::CareStatus::kOk) out.K = result.K;
  return out;
}

LqrController::LqrController(const ControllerConfig& config, double wheelbase,
                             std::optional<config::ValidationProof> proof)
    : LqrController(CheckedLaw<LqrConfig>(config, wheelbase, proof, "LqrController"), wheelbase) {}

LqrController::LqrController(const LqrConfig& lqr, double wheelbase)
    : q_base_(lqr.weights.q_base),
      gain_(SolveLqr(lqr.working_point, wheelbase, lqr.weights.q_base, lqr.weights.r_diag, lqr.weights.riccati).K) {}

std::unique_ptr<ControllerState> LqrController::MakeState() const {
  return std::make_unique<RiccatiLawState>();
}

ControlOutput LqrController::DoCompute(const Observation& obs, ControllerState* state) const {
  ControlOutput out;
  out.u = -gain_ * ErrorCoordinates(obs.state, obs.goal);
  SetRiccatiStep(q_base_, math::CareStatus::kOk, 0.0, false, static_cast<RiccatiLawState*>(state), &out);
  return out;
}

}  // namespace testbed::controllers
