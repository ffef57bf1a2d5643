// The SDRE controller of the paper: every control step, Q(e) from the cost shaping, the
// SDC pair (A(s), B), a warm-started Riccati solve and u = −R⁻¹BᵀP e.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>

#include "config/validation_proof.h"
#include "controllers/controller.h"
#include "controllers/riccati_diagnostics.h"
#include "controllers/sdc_factorization.h"
#include "math/care_solver.h"

namespace testbed::controllers {

struct SdreState final : RiccatiLawState {
  // The Riccati warm start: the last stabilising solve's P and Newton operator (empty
  // before the first), updated in place by each solve.
  math::CareWarmStart5x2 care;
  std::optional<Eigen::Matrix<double, 2, 5>> last_k;  // last good gain (fallback)
};

class SdreController final : public Controller {
 public:
  // Throws config::ConfigError when its law is not SDRE or, without the proof that it was
  // checked as part of its scene, when ValidateController rejects the configuration.
  SdreController(const ControllerConfig& config, double wheelbase, std::optional<config::ValidationProof> proof = std::nullopt);

  const ControllerConfig& config() const { return config_; }
  const SdcParams& sdc() const { return sdc_; }
  std::unique_ptr<ControllerState> MakeState() const override;
  const LawDiagnostics& Diagnostics() const override { return RiccatiDiagnostics(); }
  std::vector<double> RunValues(const ControllerState& state) const override { return RiccatiRunValues(state); }

 protected:
  // When the Riccati equation has no stabilising solution, u = −K_prev e with the last
  // good gain (u = 0 if there is none yet) and `fallback` is set.
  ControlOutput DoCompute(const Observation& obs, ControllerState* state) const override;
  ControlOutput NonFinite(const Observation&, ControllerState* state) const override { return RiccatiNonFinite(state); }

 private:
  const SdreConfig& sdre() const { return std::get<SdreConfig>(config_.law); }

  ControllerConfig config_;
  SdcParams sdc_;
};

}  // namespace testbed::controllers
