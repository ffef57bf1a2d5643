// What a run steps every control period: a nominal controller followed by input filters,
// each of which may change the input commanded so far (a safety filter keeping a barrier
// condition, say). The stack is itself a Controller; its state holds the nominal's and
// every filter's.
#pragma once

#include <optional>
#include <memory>
#include <vector>

#include "config/validation_proof.h"
#include "controllers/controller.h"
#include "controllers/input_limits.h"

namespace testbed::controllers {

class InputFilter {
 public:
  virtual ~InputFilter() = default;
  virtual std::unique_ptr<ControllerState> MakeState() const = 0;
  // Changes out->u, the input commanded so far, for this observation.
  virtual void Filter(const Observation& obs, ControlOutput* out, ControllerState* state) const = 0;
};

class ControlStack final : public Controller {
 public:
  explicit ControlStack(std::shared_ptr<const Controller> nominal,
                        std::vector<std::unique_ptr<InputFilter>> filters = {});

  const Controller& nominal() const { return *nominal_; }
  std::unique_ptr<ControllerState> MakeState() const override;
  // The nominal law's.
  const LawDiagnostics& Diagnostics() const override { return nominal_->Diagnostics(); }
  std::vector<double> RunValues(const ControllerState& state) const override;

 protected:
  ControlOutput DoCompute(const Observation& obs, ControllerState* state) const override;
  // The nominal law's, with no filter run.
  ControlOutput NonFinite(const Observation& obs, ControllerState* state) const override;

 private:
  std::shared_ptr<const Controller> nominal_;  // constant: may serve other runs at once
  std::vector<std::unique_ptr<InputFilter>> filters_;
};

// What a stack needs of the robot and of the loop that steps it.
struct StackSetting {
  double wheelbase = 0.5;        // L (m)
  InputLimits limits;            // what a safety filter enforces
  double control_period = 0.01;  // s
};

// The scene's controller block as a stack: its nominal law (`nominal`, or MakeController's
// when null) and its safety filter, if any. Throws config::ConfigError like
// MakeController (not with the proof that the block was checked as part of its scene, but
// a plug-in's loading whatever the proof).
ControlStack MakeControlStack(const ControllerConfig& config, const StackSetting& setting,
                              std::optional<config::ValidationProof> proof = std::nullopt,
                              std::shared_ptr<const Controller> nominal = nullptr);

}  // namespace testbed::controllers
