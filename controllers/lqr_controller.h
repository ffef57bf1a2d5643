// LQR baseline of the paper (§4): the Jacobian of the bicycle model at a working point,
// one Riccati solve with constant Q and R, and a constant gain on the error coordinates.
#pragma once

#include <optional>
#include <Eigen/Core>
#include <memory>

#include "config/validation_proof.h"
#include "controllers/controller.h"
#include "controllers/riccati_diagnostics.h"

namespace testbed::controllers {

// ∂f/∂s at (θ, v, φ) of the working point, in error coordinates, for wheelbase L (m).
Eigen::Matrix<double, 5, 5> LinearizedA(const WorkingPoint& wp, double wheelbase);

struct LqrSolution {
  Eigen::Matrix<double, 2, 5> K = Eigen::Matrix<double, 2, 5>::Zero();  // valid when kOk
  math::CareStatus status = math::CareStatus::kNoConvergence;
};

// K = R⁻¹ Bᵀ P for the linearised pair, or the status saying why there is none.
LqrSolution SolveLqr(const WorkingPoint& wp, double wheelbase,
                     const Eigen::Matrix<double, 5, 1>& q_diag, const Eigen::Vector2d& r_diag,
                     const math::CareOptions& options);

class LqrController final : public Controller {
 public:
  // Throws config::ConfigError when its law is not LQR or, without the proof that it was
  // checked as part of its scene, when ValidateController rejects the configuration (no
  // stabilising solution at the working point included).
  LqrController(const ControllerConfig& config, double wheelbase, std::optional<config::ValidationProof> proof = std::nullopt);

  const Eigen::Matrix<double, 2, 5>& gain() const { return gain_; }
  std::unique_ptr<ControllerState> MakeState() const override;
  const LawDiagnostics& Diagnostics() const override { return RiccatiDiagnostics(); }
  std::vector<double> RunValues(const ControllerState& state) const override { return RiccatiRunValues(state); }

 protected:
  ControlOutput DoCompute(const Observation& obs, ControllerState* state) const override;
  ControlOutput NonFinite(const Observation&, ControllerState* state) const override { return RiccatiNonFinite(state); }

 private:
  LqrController(const LqrConfig& lqr, double wheelbase);  // checked

  Eigen::Matrix<double, 5, 1> q_base_;
  Eigen::Matrix<double, 2, 5> gain_;
};

}  // namespace testbed::controllers
