#include "controllers/cost_shaping.h"

#include <algorithm>
#include <cmath>
#include <variant>

namespace testbed::controllers {
namespace {

double Reg(double z, double eps) { return std::max(z, eps); }

// The squared distances every shaping uses: ρ² to the goal, d² to the obstacle.
struct Distances {
  double ex2, ey2, rho2, d2;
};

Distances DistancesOf(const ShapingInput& in) {
  const double ex2 = in.e[kX] * in.e[kX];
  const double ey2 = in.e[kY] * in.e[kY];
  return {ex2, ey2, ex2 + ey2, (in.robot_xy - *in.obstacle_xy).squaredNorm()};
}

// Q = diag(obs / reg(e_x²), obs / reg(e_y²), 1, 1, 1): the form of the two earlier costs.
QDiagonal ObstacleForm(double obs, const Distances& d, double epsilon) {
  QDiagonal q;
  q << obs / Reg(d.ex2, epsilon), obs / Reg(d.ey2, epsilon), 1.0, 1.0, 1.0;
  return q;
}

}  // namespace

QDiagonal ShapedQDiagonal(const CostConfig& cost, const ShapingInput& in) {
  if (!in.obstacle_xy) return in.q_base;
  return std::visit([&in](const auto& c) { return ShapedQ(c, in); }, cost);
}

QDiagonal ShapedQ(const PpfCost& c, const ShapingInput& in) {
  const Distances d = DistancesOf(in);
  const double ppf_inv = (c.r_ob + c.s * d.d2) / (c.w * Reg(d.rho2, in.epsilon));
  QDiagonal q = in.q_base;
  q[kX] += ppf_inv / Reg(d.ex2, in.epsilon);
  q[kY] += ppf_inv / Reg(d.ey2, in.epsilon);
  return q;
}

QDiagonal ShapedQ(const Mohammadi2016Cost& c, const ShapingInput& in) {
  const Distances d = DistancesOf(in);
  return ObstacleForm(c.w * d.rho2 / (c.r_ob + std::sqrt(d.d2)), d, in.epsilon);
}

QDiagonal ShapedQ(const Rostami2018Cost& c, const ShapingInput& in) {
  const Distances d = DistancesOf(in);
  const double r_at = std::sqrt(d.rho2);
  const double r_rep_z = std::pow(std::sqrt(d.d2), c.z) + c.offset;
  const double obs = c.m * std::pow(r_at, c.z) / r_rep_z + std::pow(r_at, c.z - 1.0) / r_rep_z;
  return ObstacleForm(obs, d, in.epsilon);
}

QDiagonal ShapedQ(const NoCost&, const ShapingInput& in) { return in.q_base; }

}  // namespace testbed::controllers
