// Artificial-potential-field cost shaping: the state weight Q(e) of each SDRE cost of the
// spec ("Cost shaping"), one evaluation per cost struct of controller_config.h. Pure math.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "controllers/bicycle_model.h"
#include "controllers/controller_config.h"

namespace testbed::controllers {

using QDiagonal = Eigen::Matrix<double, 5, 1>;

// What every shaping reads at one control step.
struct ShapingInput {
  QDiagonal q_base;                           // base weights (units as ControllerConfig::q_base)
  double epsilon = 1e-3;                      // ε of reg(z) = max(z, ε) (m²)
  StateVector e;                              // error coordinates
  Eigen::Vector2d robot_xy;                   // rear-axle midpoint (m)
  std::optional<Eigen::Vector2d> obstacle_xy; // nearest obstacle centre (m), if any
};

// Diagonal of Q(e); the base weights when there is no obstacle.
QDiagonal ShapedQDiagonal(const CostConfig& cost, const ShapingInput& in);

QDiagonal ShapedQ(const PpfCost& cost, const ShapingInput& in);
QDiagonal ShapedQ(const Mohammadi2016Cost& cost, const ShapingInput& in);
QDiagonal ShapedQ(const Rostami2018Cost& cost, const ShapingInput& in);
QDiagonal ShapedQ(const NoCost& cost, const ShapingInput& in);

}  // namespace testbed::controllers
