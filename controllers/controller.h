// A feedback controller for the bicycle model: SDRE with an APF-shaped cost, or the
// LQR baseline. `Controller` is the constant model; `ControllerMemory` is the mutable
// state carried between control steps (Riccati warm start, held gain, counters).
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "controllers/bicycle_model.h"
#include "controllers/cost_shaping.h"
#include "controllers/sdc_factorization.h"
#include "math/care_solver.h"

namespace testbed::controllers {

enum class ControllerType { kSdre, kLqr };
std::string_view ToString(ControllerType type);

// Linearisation point of the LQR baseline (paper §4).
struct WorkingPoint {
  double theta = 0.7;  // heading (rad)
  double v = 1.42;     // speed (m/s)
  double phi = 0.33;   // steering angle (rad)
};

struct ControllerConfig {
  ControllerType type = ControllerType::kSdre;
  CostVariant cost = CostVariant::kPpf;
  CostParams cost_params;                  // Q base weights and APF constants
  Eigen::Vector2d r_diag = {5.0, 5.0};     // R_a (s⁴/m²), R_ω (s²/rad²)
  SdcParams sdc;                           // wheelbase, α, v_floor
  WorkingPoint working_point;              // LQR only
  math::CareOptions care;                  // Riccati acceptance thresholds
};

// What the controller sees at a control step.
struct Observation {
  StateVector state;                        // measured s
  Eigen::Vector2d goal;                     // (x_d, y_d) (m)
  std::vector<Eigen::Vector2d> obstacles;   // obstacle centres (m)
};

struct ControllerMemory {
  // The Riccati warm starts: care[current] is the last stabilising solve's (its P and
  // Newton operator, empty before the first), the other receives the next solve's.
  std::array<math::CareWarmStart5x2, 2> care;
  int current = 0;
  std::optional<Eigen::Matrix<double, 2, 5>> last_k;  // last good gain (fallback)
  long steps = 0;          // control steps computed
  long failures = 0;       // steps without a stabilising Riccati solution
  long warm_solves = 0;    // steps answered by the warm (Newton–Kleinman) path

  const math::CareWarmStart5x2& warm_start() const { return care[current]; }
};

struct ControlOutput {
  InputVector u = InputVector::Zero();                         // commanded (a, ω)
  Eigen::Matrix<double, 5, 1> q_diag = Eigen::Matrix<double, 5, 1>::Zero();  // Q(e) used
  math::CareStatus status = math::CareStatus::kOk;             // this step's Riccati status
  bool fallback = false;      // true when u came from the documented fallback
  double relative_residual = 0.0;  // this step's Riccati residual (dimensionless)
};

class Controller {
 public:
  // Validates the configuration; for LQR solves the Riccati equation once.
  // Throws std::invalid_argument naming the offending value.
  explicit Controller(const ControllerConfig& config);

  const ControllerConfig& config() const { return config_; }

  // One control step. Never throws for numerical trouble: when the Riccati equation has
  // no stabilising solution, u = −K_prev e with the last good gain (u = 0 if there is
  // none yet), `fallback` is set and memory->failures is incremented. A non-finite
  // measurement gives u = 0, status kInvalidInput, and is counted the same way.
  ControlOutput Compute(const Observation& obs, ControllerMemory* memory) const;

 private:
  ControlOutput ComputeSdre(const Observation& obs, ControllerMemory* memory) const;

  ControllerConfig config_;
  Eigen::Matrix<double, 2, 5> lqr_gain_ = Eigen::Matrix<double, 2, 5>::Zero();
};

// Index of the obstacle centre nearest to `xy`, or nullopt when there is none.
std::optional<Eigen::Vector2d> NearestObstacle(const Eigen::Vector2d& xy,
                                               const std::vector<Eigen::Vector2d>& obstacles);

}  // namespace testbed::controllers
