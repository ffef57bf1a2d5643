// The barrier of the CBF safety filter for one obstacle (docs/cbf.md): the robot's body
// box bounded by a disc whose centre p sits ahead of the rear axle, so that p̈ is affine in
// both inputs (a, ω); the obstacle's footprint bounded by a disc; h = ‖p − p_o‖ − D and
// the second-order (HOCBF) row ḧ + (k1 + k2)·ḣ + k1·k2·h ≥ 0, made robust to an obstacle
// acceleration of at most ā. Pure math: no I/O.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "controllers/bicycle_model.h"
#include "controllers/observation.h"
#include "controllers/robot_geometry.h"

namespace testbed::controllers {

// The disc bounding the body box: its centre `offset` ahead of the rear axle (m) on the
// heading, its radius the box's half diagonal about that centre (m).
struct RobotDisc {
  double offset = 0.0;  // m
  double radius = 0.0;  // m
};
RobotDisc RobotDiscOf(const RobotGeometry& g);

// The disc centre's motion at state s: position (m), velocity (m/s), and its acceleration
// p̈ = G·u + drift (m/s²) for the input u = (a, ω).
struct DiscMotion {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  Eigen::Vector2d p_dot = Eigen::Vector2d::Zero();
  Eigen::Matrix2d G = Eigen::Matrix2d::Zero();      // columns: ∂p̈/∂a (1), ∂p̈/∂ω (m/rad)
  Eigen::Vector2d drift = Eigen::Vector2d::Zero();  // m/s²
};
DiscMotion DiscMotionAt(const StateVector& s, double wheelbase, double offset);

// One obstacle's row: the constraint normal·u ≥ bound (m/s²) is ψ2 ≥ 0 for the worst
// obstacle acceleration of norm ≤ ā.
struct BarrierRow {
  double h = 0.0;                                    // gap between the discs minus margin (m)
  double h_dot = 0.0;                                // m/s
  Eigen::Vector2d normal = Eigen::Vector2d::Zero();  // ∂ψ2/∂u: (1, m/rad)
  double bound = 0.0;                                // m/s²
};

struct BarrierParameters {
  double distance = 0.0;     // D: robot disc radius + obstacle disc radius + margin (m)
  double k1 = 2.0, k2 = 2.0;  // class-K gains (1/s)
  double accel_bound = 0.0;  // ā (m/s²)
};

// The row for an obstacle whose centre is at `centre` (m) moving at `velocity` (m/s), or
// nothing when the two centres coincide (no direction to keep apart along).
std::optional<BarrierRow> ObstacleBarrierRow(const DiscMotion& robot, const Eigen::Vector2d& centre,
                                             const Eigen::Vector2d& velocity, const BarrierParameters& p);

}  // namespace testbed::controllers
