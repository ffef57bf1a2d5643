// Bullet collision world holding the robot's body box and the obstacles' shapes. Poses
// are set from a plant every physics step; Bullet's contacts give collisions and its
// GJK/EPA distance queries give surface-to-surface clearance.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "engine/scene.h"

namespace testbed::engine {

class CollisionWorld {
 public:
  // Robot body: a box body_length × body_width × body_height whose rear face lies
  // body_rear_overhang behind the rear axle, bottom at wheel_radius above the ground.
  // Obstacles: their shapes standing on the ground (z = 0), yaw from the shape.
  CollisionWorld(const RobotConfig& robot, const std::vector<ObstacleConfig>& obstacles);
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  // Robot rear-axle pose (x (m), y (m), θ (rad)) and obstacle centres (m), one per obstacle.
  void SetPoses(const Eigen::Vector3d& robot_pose, const std::vector<Eigen::Vector2d>& obstacle_xy);

  // Runs Bullet's collision detection on the current poses; returns the indices of the
  // obstacles whose contact manifolds with the robot hold a point at distance ≤ 0.
  std::vector<int> Contacts();

  // Surface-to-surface distance robot–obstacle i (m); ≤ 0 when touching/penetrating.
  double Distance(int obstacle) const;

  // min(current_min, min_i Distance(i)); obstacles whose bounding-circle lower bound
  // is already ≥ current_min are skipped (the result is the same, only cheaper).
  double MinClearance(double current_min) const;

  int obstacle_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace testbed::engine
