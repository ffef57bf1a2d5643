#include "controllers/bicycle_model.h"

#include <cmath>
#include <numbers>

namespace testbed::controllers {

StateVector BicycleDynamics(const StateVector& s, const InputVector& u, double wheelbase) {
  StateVector ds;
  ds[kX] = s[kV] * std::cos(s[kTheta]);
  ds[kY] = s[kV] * std::sin(s[kTheta]);
  ds[kTheta] = s[kV] / wheelbase * std::tan(s[kPhi]);
  ds[kV] = u[kAccel];
  ds[kPhi] = u[kSteerRate];
  return ds;
}

double WrapAngle(double angle) {
  constexpr double kPi = std::numbers::pi;
  double wrapped = std::remainder(angle, 2.0 * kPi);  // in [−π, π]
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  return wrapped;
}

}  // namespace testbed::controllers
