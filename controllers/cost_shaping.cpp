#include "controllers/cost_shaping.h"

#include <algorithm>
#include <cmath>

namespace testbed::controllers {
namespace {

double Reg(double z, double eps) { return std::max(z, eps); }

}  // namespace

std::string_view ToString(CostVariant variant) {
  switch (variant) {
    case CostVariant::kPpf: return "ppf";
    case CostVariant::kMohammadi2016: return "mohammadi2016";
    case CostVariant::kRostami2018: return "rostami2018";
    case CostVariant::kNone: return "none";
  }
  return "?";
}

std::optional<CostVariant> CostVariantFromString(std::string_view name) {
  for (CostVariant v : {CostVariant::kPpf, CostVariant::kMohammadi2016,
                        CostVariant::kRostami2018, CostVariant::kNone}) {
    if (ToString(v) == name) return v;
  }
  return std::nullopt;
}

CostParams DefaultCostParams(CostVariant variant) {
  CostParams p;
  if (variant == CostVariant::kMohammadi2016) p.w = 1000.0;
  return p;
}

Eigen::Matrix<double, 5, 1> ShapedQDiagonal(CostVariant variant, const CostParams& p,
                                            const StateVector& e,
                                            const Eigen::Vector2d& robot_xy,
                                            const std::optional<Eigen::Vector2d>& obstacle_xy) {
  Eigen::Matrix<double, 5, 1> q = p.q_base;
  if (variant == CostVariant::kNone || !obstacle_xy) return q;

  const double ex2 = e[kX] * e[kX];
  const double ey2 = e[kY] * e[kY];
  const double rho2 = ex2 + ey2;
  const double d2 = (robot_xy - *obstacle_xy).squaredNorm();
  const double rx = Reg(ex2, p.epsilon);
  const double ry = Reg(ey2, p.epsilon);

  switch (variant) {
    case CostVariant::kPpf: {
      const double ppf_inv = (p.r_ob + p.s * d2) / (p.w * Reg(rho2, p.epsilon));
      q[kX] = p.q_base[kX] + ppf_inv / rx;
      q[kY] = p.q_base[kY] + ppf_inv / ry;
      break;
    }
    case CostVariant::kMohammadi2016: {
      const double obs = p.w * rho2 / (p.r_ob + std::sqrt(d2));
      q << obs / rx, obs / ry, 1.0, 1.0, 1.0;
      break;
    }
    case CostVariant::kRostami2018: {
      const double r_at = std::sqrt(rho2);
      const double r_rep_z = std::pow(std::sqrt(d2), p.z) + p.rostami_offset;
      const double obs = p.m * std::pow(r_at, p.z) / r_rep_z + std::pow(r_at, p.z - 1.0) / r_rep_z;
      q << obs / rx, obs / ry, 1.0, 1.0, 1.0;
      break;
    }
    case CostVariant::kNone: break;
  }
  return q;
}

}  // namespace testbed::controllers
