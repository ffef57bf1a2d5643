#include "controllers/controller.h"

#include "controllers/lqr_controller.h"
#include "controllers/sdre_controller.h"

namespace testbed::controllers {

ControlOutput Controller::Compute(const Observation& obs, ControllerState* state) const {
  if (!obs.state.allFinite()) {
    // Nothing sensible can be computed from a non-finite measurement: command zero.
    ControlOutput out;
    out.status = math::CareStatus::kInvalidInput;
    out.fallback = true;
    return out;
  }
  return DoCompute(obs, state);
}

std::unique_ptr<Controller> MakeController(const ControllerConfig& config, double wheelbase,
                                           std::optional<config::ValidationProof> proof) {
  if (std::holds_alternative<LqrConfig>(config.law)) {
    return std::make_unique<LqrController>(config, wheelbase, proof);
  }
  return std::make_unique<SdreController>(config, wheelbase, proof);
}

}  // namespace testbed::controllers
