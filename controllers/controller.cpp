#include "controllers/controller.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "controllers/lqr_controller.h"

namespace testbed::controllers {
namespace {

template <typename T>
void Require(bool ok, const char* what, const T& value) {
  if (ok) return;
  std::ostringstream msg;
  msg << "Controller: " << what << " (got " << value << ")";
  throw std::invalid_argument(msg.str());
}

void Validate(const ControllerConfig& c) {
  Require(c.r_diag.allFinite() && (c.r_diag.array() > 0).all(),
          "R must be positive definite", c.r_diag.transpose());
  Require(c.cost_params.q_base.allFinite() && (c.cost_params.q_base.array() >= 0).all(),
          "Q must be positive semi-definite", c.cost_params.q_base.transpose());
  Require(std::isfinite(c.sdc.wheelbase) && c.sdc.wheelbase > 0, "wheelbase must be > 0",
          c.sdc.wheelbase);
  Require(c.sdc.v_floor > 0, "v_floor must be > 0", c.sdc.v_floor);
  Require(c.cost_params.epsilon > 0, "epsilon must be > 0", c.cost_params.epsilon);
  Require(c.sdc.alpha[0] != c.sdc.alpha[1] && c.sdc.alpha[2] != 0,
          "alpha needs alpha1 != alpha2 and alpha3 != 0", c.sdc.alpha.transpose());
}

}  // namespace

std::string_view ToString(ControllerType type) {
  return type == ControllerType::kSdre ? "sdre" : "lqr";
}

std::optional<Eigen::Vector2d> NearestObstacle(const Eigen::Vector2d& xy,
                                               const std::vector<Eigen::Vector2d>& obstacles) {
  std::optional<Eigen::Vector2d> best;
  double best_d2 = 0.0;
  for (const Eigen::Vector2d& ob : obstacles) {
    const double d2 = (ob - xy).squaredNorm();
    if (!best || d2 < best_d2) {
      best = ob;
      best_d2 = d2;
    }
  }
  return best;
}

Controller::Controller(const ControllerConfig& config) : config_(config) {
  Validate(config_);
  if (config_.type == ControllerType::kLqr) {
    lqr_gain_ = LqrGain(config_.working_point, config_.sdc.wheelbase,
                        config_.cost_params.q_base, config_.r_diag, config_.care);
  }
}

ControlOutput Controller::Compute(const Observation& obs, ControllerMemory* memory) const {
  ++memory->steps;
  if (!obs.state.allFinite()) {
    // Nothing sensible can be computed from a non-finite measurement: command zero.
    ++memory->failures;
    ControlOutput out;
    out.status = math::CareStatus::kInvalidInput;
    out.fallback = true;
    return out;
  }
  if (config_.type == ControllerType::kSdre) return ComputeSdre(obs, memory);
  ControlOutput out;
  out.u = -lqr_gain_ * ErrorCoordinates(obs.state, obs.goal);
  out.q_diag = config_.cost_params.q_base;
  return out;
}

ControlOutput Controller::ComputeSdre(const Observation& obs, ControllerMemory* memory) const {
  const StateVector e = ErrorCoordinates(obs.state, obs.goal);
  const Eigen::Vector2d xy = obs.state.head<2>();
  ControlOutput out;
  out.q_diag = ShapedQDiagonal(config_.cost, config_.cost_params, e, xy,
                               NearestObstacle(xy, obs.obstacles));

  // Fixed-size solver: no heap allocation on the per-step hot path.
  const Eigen::Matrix<double, 5, 5> Q = out.q_diag.asDiagonal();
  const Eigen::Matrix2d R = config_.r_diag.asDiagonal();
  const SdcMatrixA A = SdcA(obs.state, config_.sdc);
  const int next = 1 - memory->current;  // the cold path while the start is empty
  const math::CareResult5x2 result = math::SolveCareWarm5x2(
      A, SdcB(), Q, R, memory->care[memory->current], &memory->care[next], config_.care);
  out.status = result.status;
  out.relative_residual = result.relative_residual;

  if (result.status == math::CareStatus::kOk) {
    memory->current = next;
    memory->last_k = result.K;
    if (result.used_warm_start) ++memory->warm_solves;
    out.u = -result.K * e;
    return out;
  }
  // Documented fallback: hold the last stabilising gain; with none yet, command zero.
  ++memory->failures;
  out.fallback = true;
  out.u = memory->last_k ? InputVector(-*memory->last_k * e) : InputVector::Zero();
  return out;
}

}  // namespace testbed::controllers
