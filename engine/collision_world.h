// Collision world of one run: the robot's body box and the obstacles' shapes. A plant
// sets the poses every physics step; Bullet (btCollisionWorld, box-box / GJK-EPA
// narrowphase) decides contacts, and clearances come from exact closed-form distances:
// Clearance() between the footprints in the plane (robot and obstacles stand on the
// same ground), Distance() between the upright 3-D shapes.
//
// Sign convention: positive is a gap, negative a penetration depth (the least
// translation that separates them). The planar clearance bounds the 3-D distance from
// below, so an obstacle lower than the body's underside (a small sphere) can have a
// negative clearance without a contact.
//
// Why clearances are not Bullet's: Bullet is single precision here and its GJK
// (btGjkPairDetector) stops early on the near-degenerate simplices of two vertical
// extrusions, reading up to ~1.5 mm too far near the body's vertical edges, and costs
// 0.4–2.4 µs a call, more than the whole per-step budget while an obstacle is being
// approached. BulletDistance() keeps Bullet's query for cross-checks.
//
// Margins: Bullet's boxes and cylinders get a 0.1 mm margin, which lies inside their
// extents, so Bullet's shapes are the nominal ones with edges rounded by 0.1 mm (the
// default 0.04 m would round the body's corners by 4 cm and miss corner contacts by up
// to 1.7 cm). Contacts() then agrees with the sign of Distance() except within a thin
// band that is Bullet's float accuracy, measured over 2·10⁵ near-touching poses each:
// box obstacles exact (box-box algorithm, < 1e-7 m); spheres miss overlaps < 0.05 mm;
// cylinders miss overlaps < 1.2 mm (0.3% of those samples) and can touch 0.1 mm early.
//
// Not thread-safe (Contacts() runs Bullet; BulletDistance() uses scratch solvers).
#pragma once

#include <optional>
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "config/validation_proof.h"
#include "engine/plant.h"
#include "scene/scene.h"

namespace testbed::engine {

class CollisionWorld {
 public:
  // Robot body: a box body_length × body_width × body_height whose rear face lies
  // body_rear_overhang behind the rear axle, bottom at wheel_radius above the ground.
  // Obstacles: their shapes standing on the ground (z = 0), yaw from the shape (boxes).
  // Until SetPoses, the robot is at (0, 0, 0) and obstacle i at its motion.start.
  // Throws config::ConfigError for a robot or obstacles ValidateRobot / ValidateObstacles
  // reject, unless given the proof that they were checked as part of their scene.
  CollisionWorld(const scene::RobotConfig& robot, const std::vector<scene::ObstacleConfig>& obstacles,
                 std::optional<config::ValidationProof> proof = std::nullopt);
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  // Robot rear-axle pose (x (m), y (m), θ (rad)) and obstacle centres (m), one per
  // obstacle (std::invalid_argument otherwise). Bullet's objects follow at the next
  // Contacts() that runs Bullet.
  void SetPoses(const Eigen::Vector3d& robot_pose, const std::vector<Eigen::Vector2d>& obstacle_xy);

  // The obstacles (by ascending index) whose contact manifolds with the robot hold a
  // point at distance ≤ 0 after Bullet's collision detection on the current poses, each
  // with its deepest such point (on the obstacle, world frame); the robot part is the
  // body (-1), there is no impulse.
  // Manifolds are emptied before each detection, so no point from an earlier pose can
  // survive. Bullet is skipped when every obstacle is farther than the contact breaking
  // threshold (≥ 0.02 m, by the bound or by Distance()): every point would come from
  // this step's narrowphase, which cannot put shapes that far apart at distance ≤ 0
  // (Bullet's distances measured at most 0.15 mm low, 1.6 mm high), so the answer is
  // the same, empty. By the same argument Bullet's world holds only the obstacles within
  // that threshold when it runs.
  std::vector<PlantContact> Contacts();

  // Signed distance between the body's footprint rectangle and obstacle i's footprint
  // (a disc, or the box's rectangle) in the plane (m), double precision: the gap when
  // apart, minus the planar penetration depth when overlapping. The run's clearance.
  // Throws std::out_of_range for a bad index.
  double Clearance(int obstacle) const;

  // Exact signed surface-to-surface distance robot–obstacle i in 3-D (m), double
  // precision: the gap when apart; minus the minimum translation distance (lifting the
  // body over the obstacle included) when overlapping. Throws std::out_of_range.
  double Distance(int obstacle) const;

  // Bullet's own answer for Distance(i) (m): btGjkPairDetector with a Voronoi simplex
  // solver and GJK-EPA depth, margins accounted for. Single precision, up to ~1.5 mm
  // high near vertical edges, 0.4–2.4 µs; for cross-checks, not for per-step use.
  double BulletDistance(int obstacle) const;

  // min(current_min, min_i Clearance(i)). An obstacle whose cheap lower bound (planar
  // distance from the body's footprint to its centre minus its footprint's bounding
  // radius, itself ≥ centre distance minus both bounding-circle radii) is positive and
  // ≥ current_min + 1e-9 m is skipped: its Clearance is at least that bound, so the
  // result equals the unskipped minimum exactly.
  double MinClearance(double current_min) const;

  int obstacle_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace testbed::engine
