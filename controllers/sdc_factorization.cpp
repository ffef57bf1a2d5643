#include "controllers/sdc_factorization.h"

#include <Eigen/Dense>
#include <cmath>

namespace testbed::controllers {
namespace {

// Below this |x| the ratios use their Taylor series: the truncation error of the
// terms kept is below 1e-17 relative, and no cancellation occurs.
constexpr double kSeriesThreshold = 1e-3;

SdcMatrixA BuildA(double theta, double v, double phi, const SdcParams& p) {
  const double a1 = p.alpha[0], a2 = p.alpha[1], a3 = p.alpha[2];
  const double L = p.wheelbase;
  SdcMatrixA A = SdcMatrixA::Zero();
  A(0, 2) = a1 * v * CosMinusOneOverX(theta);
  A(0, 3) = (1.0 - a1) * (std::cos(theta) - 1.0) + 1.0;
  A(1, 2) = a2 * v * SinOverX(theta);
  A(1, 3) = (1.0 - a2) * std::sin(theta);
  A(2, 3) = (1.0 - a3) * std::tan(phi) / L;
  A(2, 4) = a3 * (v / L) * TanOverX(phi);
  return A;
}

}  // namespace

double CosMinusOneOverX(double x) {
  if (std::abs(x) < kSeriesThreshold) {
    const double x2 = x * x;  // −x/2 + x³/24 − x⁵/720
    return x * (-0.5 + x2 * (1.0 / 24.0 - x2 / 720.0));
  }
  // cos x − 1 = −2 sin²(x/2): no cancellation, unlike the textbook form.
  const double h = std::sin(0.5 * x);
  return -2.0 * h * h / x;
}

double SinOverX(double x) {
  if (std::abs(x) < kSeriesThreshold) {
    const double x2 = x * x;  // 1 − x²/6 + x⁴/120
    return 1.0 + x2 * (-1.0 / 6.0 + x2 / 120.0);
  }
  return std::sin(x) / x;
}

double TanOverX(double x) {
  if (std::abs(x) < kSeriesThreshold) {
    const double x2 = x * x;  // 1 + x²/3 + 2x⁴/15
    return 1.0 + x2 * (1.0 / 3.0 + 2.0 * x2 / 15.0);
  }
  return std::tan(x) / x;
}

StateVector ErrorCoordinates(const StateVector& s, const Eigen::Vector2d& goal) {
  StateVector e = s;
  e[kX] -= goal.x();
  e[kY] -= goal.y();
  e[kTheta] = WrapAngle(s[kTheta]);
  return e;
}

SdcMatrixA SdcA(const StateVector& s, const SdcParams& params) {
  const double v = s[kV];
  const double v_sdc = (v < 0.0 ? -1.0 : 1.0) * std::max(std::abs(v), params.v_floor);
  return BuildA(WrapAngle(s[kTheta]), v_sdc, s[kPhi], params);
}

SdcMatrixA SdcAUnfloored(const StateVector& s, const SdcParams& params) {
  return BuildA(WrapAngle(s[kTheta]), s[kV], s[kPhi], params);
}

SdcMatrixB SdcB() {
  SdcMatrixB B = SdcMatrixB::Zero();
  B(3, 0) = 1.0;
  B(4, 1) = 1.0;
  return B;
}

int ControllabilityRank(const SdcMatrixA& A, const SdcMatrixB& B, double tol) {
  Eigen::Matrix<double, 5, 10> C;
  Eigen::Matrix<double, 5, 2> block = B;
  for (int k = 0; k < 5; ++k) {
    C.middleCols<2>(2 * k) = block;
    block = A * block;
  }
  Eigen::JacobiSVD<Eigen::Matrix<double, 5, 10>> svd(C);
  const auto& sv = svd.singularValues();
  int rank = 0;
  for (int i = 0; i < sv.size(); ++i) rank += sv[i] > tol * sv[0] ? 1 : 0;
  return rank;
}

}  // namespace testbed::controllers
