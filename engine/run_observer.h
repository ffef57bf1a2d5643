// What a run shows while it happens: one ControlSample per control step and, to a
// RunObserver (the renderer's recorder, live plots), every physics step's state, the
// controller's observation and, from plants with bodies, their poses. Plain data: an
// observer needs no plant or motion header.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "controllers/bicycle_model.h"
#include "controllers/controller.h"
#include "controllers/observation.h"
#include "controllers/robot_geometry.h"
#include "engine/sensing_sample.h"

namespace testbed::engine {

// One row of the trajectory, recorded at every control step.
struct ControlSample {
  double time = 0.0;                                             // s
  controllers::StateVector state = controllers::StateVector::Zero();  // measured s
  controllers::InputVector commanded = controllers::InputVector::Zero();  // controller's u
  controllers::InputVector applied = controllers::InputVector::Zero();    // after saturation
  std::vector<Eigen::Vector2d> obstacles;                        // centres (m)
  std::vector<double> clearances;  // per obstacle: planar signed distance to the robot (m)
  std::vector<double> law_values;  // the nominal law's step diagnostics (LawDiagnostics::step)
  controllers::InputVector nominal = controllers::InputVector::Zero();  // before the filter
  controllers::FilterStep filter;                                 // what the filter did
  std::optional<SensingSample> sensing;  // what the controller was shown, with a sensing block
};

// Receives the run as it happens (renderers, live plots). Default: ignore everything.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void OnControlStep(const ControlSample& /*sample*/) {}
  // What the controller is given at that control step, just before it computes.
  virtual void OnObservation(const controllers::Observation& /*observation*/) {}
  // Once at t = 0 (the start), then after every physics step: the measured state and the
  // obstacle centres (m).
  virtual void OnPhysicsStep(double /*t*/, const controllers::StateVector& /*s*/,
                             const std::vector<Eigen::Vector2d>& /*obstacles*/) {}
  // Right after OnPhysicsStep, from plants with real bodies (the dynamic plant), when
  // WantsBodyPoses() (reading them costs a little every step).
  virtual bool WantsBodyPoses() const { return false; }
  virtual void OnBodyPoses(double /*t*/, const controllers::RobotBodyPoses& /*poses*/) {}
};

}  // namespace testbed::engine
