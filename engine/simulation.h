// One run of a scene: the plant stepped at dt, the controller at control_period with a
// zero-order hold, obstacles moved along their motions, Bullet collision detection and
// clearance every physics step, metrics and the per-control-step trajectory recorded.
#pragma once

#include <memory>
#include <vector>

#include "controllers/observation.h"
#include "engine/metrics.h"
#include "engine/plant.h"
#include "engine/scene.h"
#include "math/care_solver.h"

namespace testbed::engine {

// One row of the trajectory, recorded at every control step.
struct ControlSample {
  double time = 0.0;                                             // s
  controllers::StateVector state = controllers::StateVector::Zero();  // measured s
  controllers::InputVector commanded = controllers::InputVector::Zero();  // controller's u
  controllers::InputVector applied = controllers::InputVector::Zero();    // after saturation
  std::vector<Eigen::Vector2d> obstacles;                        // centres (m)
  Eigen::Matrix<double, 5, 1> q_diag = Eigen::Matrix<double, 5, 1>::Zero();  // Q(e)
  math::CareStatus status = math::CareStatus::kOk;
  double relative_residual = 0.0;
  bool fallback = false;
};

// Receives the run as it happens (renderers, live plots). Default: ignore everything.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void OnControlStep(const ControlSample& /*sample*/) {}
  // What the controller is given at that control step, just before it computes.
  virtual void OnObservation(const controllers::Observation& /*observation*/) {}
  virtual void OnPhysicsStep(double /*t*/, const controllers::StateVector& /*s*/,
                             const std::vector<Eigen::Vector2d>& /*obstacles*/) {}
  // Right after OnPhysicsStep, from plants with real bodies (the dynamic plant), when
  // WantsBodyPoses() (reading them costs a little every step).
  virtual bool WantsBodyPoses() const { return false; }
  virtual void OnBodyPoses(double /*t*/, const RobotBodyPoses& /*poses*/) {}
};

struct RunResult {
  RunMetrics metrics;
  std::vector<ControlSample> trajectory;
};

// Builds the scene's plant (kinematic or Bullet dynamic). Throws std::invalid_argument
// for an invalid robot or dynamics configuration.
std::unique_ptr<Plant> MakePlant(const Scene& scene);

// Runs the scene to its end (or first collision when stop_on_collision). Throws
// std::invalid_argument for an invalid scene; numerical trouble is reported in metrics.
RunResult RunScene(const Scene& scene, RunObserver* observer = nullptr);

}  // namespace testbed::engine
