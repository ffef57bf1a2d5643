// Pure pursuit of the goal with time-to-collision braking: steer along the arc through the
// goal (drawn over at least `lookahead`), drive at a target speed that falls near the goal,
// and brake to a stop while a shown obstacle, moving at its shown velocity, would meet the
// robot's bounding disc within `ttc_brake`. A simple reactive baseline, and the law that
// examples/controllers/ ships as a plug-in (the same arithmetic, so the same trajectory).
#pragma once

#include <memory>
#include <optional>

#include "config/validation_proof.h"
#include "controllers/controller.h"

namespace testbed::controllers {

// The least time (s) until a shown obstacle, at its shown velocity, meets the robot's
// bounding disc (grown by `margin`, m) with the robot moving straight at its speed; 0 when
// they overlap, +inf when none approaches.
double TimeToCollision(const Observation& obs, double margin);

struct PurePursuitState final : ControllerState {
  long braking_steps = 0;
};

class PurePursuitController final : public Controller {
 public:
  // Throws config::ConfigError when its law is not pure_pursuit or, without the proof that
  // it was checked as part of its scene, when ValidateController rejects the configuration.
  PurePursuitController(const ControllerConfig& config, double wheelbase,
                        std::optional<config::ValidationProof> proof = std::nullopt);

  std::unique_ptr<ControllerState> MakeState() const override;
  // Per step: ttc (s), braking (flag); per run: braking_steps.
  const LawDiagnostics& Diagnostics() const override;
  std::vector<double> RunValues(const ControllerState& state) const override;

 protected:
  ControlOutput DoCompute(const Observation& obs, ControllerState* state) const override;

 private:
  PurePursuitConfig config_;
};

}  // namespace testbed::controllers
