// Artificial-potential-field cost shaping: the state weight Q(e) of each SDRE cost
// variant of the spec ("Cost shaping"). Pure math, no I/O.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string_view>

#include "controllers/bicycle_model.h"

namespace testbed::controllers {

enum class CostVariant { kPpf, kMohammadi2016, kRostami2018, kNone };

std::string_view ToString(CostVariant variant);
std::optional<CostVariant> CostVariantFromString(std::string_view name);

struct CostParams {
  Eigen::Matrix<double, 5, 1> q_base = {50, 50, 1, 1, 30};  // Q_x, Q_y (1/m²), Q_θ (1/rad²),
                                                            // Q_v (s²/m²), Q_φ (1/rad²)
  double epsilon = 1e-3;  // ε of reg(z) = max(z, ε) (m²)
  double w = 1.0;         // weight w: ppf (dimensionless), mohammadi2016 (quoted 1000)
  double s = 1.0;         // ppf reliability coefficient s (1/m² scale, dimensionless here)
  double r_ob = 0.5;      // ppf / mohammadi2016 obstacle distance term r_ob (m² / m)
  double m = 5.0;         // rostami2018 gain m (dimensionless)
  double z = 2.0;         // rostami2018 exponent z (dimensionless)
  double rostami_offset = 0.1;  // rostami2018 denominator offset (m^z)
};

// Default CostParams for a variant (w = 1000 for mohammadi2016, w = 1 otherwise).
CostParams DefaultCostParams(CostVariant variant);

// Diagonal of Q(e). `e` are error coordinates; `robot_xy` and `obstacle_xy` (m) the
// robot position and the nearest obstacle centre (ignored when absent or for kNone).
Eigen::Matrix<double, 5, 1> ShapedQDiagonal(CostVariant variant, const CostParams& params,
                                            const StateVector& e,
                                            const Eigen::Vector2d& robot_xy,
                                            const std::optional<Eigen::Vector2d>& obstacle_xy);

}  // namespace testbed::controllers
