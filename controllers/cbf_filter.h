// The control-barrier-function safety filter (docs/cbf.md): each control step, the input
// closest to the nominal one in ‖·‖_W that keeps one HOCBF row per obstacle within range
// (relaxed by slacks δ ≥ 0 weighted by ρ when they cannot all hold), the speed and steering-angle rows and the hard
// bounds |a| ≤ max_accel, |ω| ≤ max_steer_rate, found by math::SolveQp. When the nominal
// input already satisfies every row it is returned unchanged, bit for bit.
#pragma once

#include <optional>

#include "config/validation_proof.h"
#include "controllers/cbf_barrier.h"
#include "controllers/control_stack.h"
#include "controllers/input_limits.h"
#include "controllers/safety_filter_config.h"

namespace testbed::controllers {

class CbfFilter final : public InputFilter {
 public:
  // At most this many obstacle rows per step (the nearest by h): the QP has one slack per row.
  static constexpr int kMaxObstacleRows = 14;

  // Throws config::ConfigError for a configuration ValidateSafetyFilter rejects, unless
  // given the proof that it was checked as part of its scene.
  CbfFilter(const CbfFilterConfig& config, const InputLimits& limits, double wheelbase, double control_period,
            std::optional<config::ValidationProof> proof = std::nullopt);

  std::unique_ptr<ControllerState> MakeState() const override;
  void Filter(const Observation& obs, ControlOutput* out, ControllerState* state) const override;

 private:
  CbfFilterConfig config_;
  InputLimits limits_;
  double wheelbase_;
};

}  // namespace testbed::controllers
