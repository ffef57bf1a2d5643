// The plant interface: what turns the controller's (a, ω) into motion, one physics step
// at a time, and what the controller measures back. Implemented by the ideal kinematic
// plant and by the Bullet dynamic plant.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "controllers/bicycle_model.h"
#include "controllers/robot_geometry.h"

namespace testbed::engine {

// A robot–obstacle contact a plant found during one physics step.
struct PlantContact {
  int obstacle = 0;                                    // index into Scene::obstacles
  int robot_part = -1;                                 // -1 chassis, 0..3 wheel (FL, FR, RL, RR)
  Eigen::Vector3d point = Eigen::Vector3d::Zero();     // on the obstacle, world frame (m)
  std::optional<double> impulse;                       // normal impulse of the step (N·s);
                                                       // none on the kinematic plant
};

class Plant {
 public:
  virtual ~Plant() = default;
  // Obstacle centres (m) and velocities (m/s) during the next Step, one per obstacle.
  // Plants without obstacle bodies ignore them.
  virtual void SetObstacles(const std::vector<Eigen::Vector2d>& /*centres*/,
                            const std::vector<Eigen::Vector2d>& /*velocities*/) {}
  // A disturbance on the robot's motion during the following steps: a longitudinal
  // acceleration (m/s²) and a yaw rate (rad/s), as each plant realises them. Zero at first.
  virtual void SetDisturbance(const Eigen::Vector2d& disturbance) = 0;
  // Advances one physics step dt with the input held constant.
  virtual void Step(const controllers::InputVector& u) = 0;
  // The state the controller sees: (x, y) of the rear-axle midpoint (m), yaw (rad),
  // longitudinal speed (m/s), bicycle-equivalent steering angle (rad).
  virtual controllers::StateVector Measured() const = 0;
  // Simulated time since the start (s).
  virtual double time() const = 0;
  // Angle between the chassis' up axis and the vertical (rad): 0 on the kinematic plant;
  // beyond π/2 the dynamic robot has rolled over.
  virtual double tilt() const { return 0.0; }
  // True when the plant detects robot–obstacle contacts itself (StepContacts); otherwise
  // the runner's collision world does, at the measured pose.
  virtual bool DetectsContacts() const { return false; }
  // Contacts found during the last Step (poses at the step's start), at most one per
  // obstacle: the point with the largest impulse.
  virtual const std::vector<PlantContact>& StepContacts() const {
    static const std::vector<PlantContact> kNone;
    return kNone;
  }
  // Overwrites the centres (m) of the obstacles this plant moves itself (free bodies);
  // leaves the others, which follow their prescribed motions.
  virtual void FreeObstacleCentres(std::vector<Eigen::Vector2d>* /*centres*/) const {}
  // The same for their velocities (m/s).
  virtual void FreeObstacleVelocities(std::vector<Eigen::Vector2d>* /*velocities*/) const {}
  // The bodies' poses when the plant has bodies (the dynamic plant); none otherwise.
  virtual std::optional<controllers::RobotBodyPoses> BodyPoses() const { return std::nullopt; }
};

}  // namespace testbed::engine
