#include "controllers/lqr_controller.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace testbed::controllers {

Eigen::Matrix<double, 5, 5> LinearizedA(const WorkingPoint& wp, double wheelbase) {
  Eigen::Matrix<double, 5, 5> A = Eigen::Matrix<double, 5, 5>::Zero();
  const double c = std::cos(wp.theta), s = std::sin(wp.theta);
  const double cphi = std::cos(wp.phi);
  A(0, 2) = -wp.v * s;
  A(0, 3) = c;
  A(1, 2) = wp.v * c;
  A(1, 3) = s;
  A(2, 3) = std::tan(wp.phi) / wheelbase;
  A(2, 4) = wp.v / (wheelbase * cphi * cphi);
  return A;
}

Eigen::Matrix<double, 2, 5> LqrGain(const WorkingPoint& wp, double wheelbase,
                                    const Eigen::Matrix<double, 5, 1>& q_diag,
                                    const Eigen::Vector2d& r_diag,
                                    const math::CareOptions& options) {
  const Eigen::MatrixXd A = LinearizedA(wp, wheelbase);
  const Eigen::MatrixXd B = SdcB();
  const Eigen::MatrixXd Q = q_diag.asDiagonal();
  const Eigen::MatrixXd R = r_diag.asDiagonal();
  const math::CareResult result = math::SolveCare(A, B, Q, R, options);
  if (result.status != math::CareStatus::kOk) {
    std::ostringstream msg;
    msg << "LqrGain: no stabilising Riccati solution at working point (theta=" << wp.theta
        << ", v=" << wp.v << ", phi=" << wp.phi << "): " << math::ToString(result.status);
    throw std::invalid_argument(msg.str());
  }
  return result.K;
}

}  // namespace testbed::controllers
