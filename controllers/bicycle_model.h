// Kinematic bicycle model of a car-like robot (paper eq. 13): state s = (x, y, θ, v, φ)
// with (x, y) the rear-axle midpoint, input u = (a, ω). Shared by controllers and plants.
#pragma once

#include <Eigen/Core>

namespace testbed::controllers {

using StateVector = Eigen::Matrix<double, 5, 1>;  // x (m), y (m), θ (rad), v (m/s), φ (rad)
using InputVector = Eigen::Matrix<double, 2, 1>;  // a (m/s²), ω (rad/s)

enum StateIndex { kX = 0, kY = 1, kTheta = 2, kV = 3, kPhi = 4 };
enum InputIndex { kAccel = 0, kSteerRate = 1 };

// ṡ = f(s, u) for wheelbase L (m).
StateVector BicycleDynamics(const StateVector& s, const InputVector& u, double wheelbase);

// Wraps an angle (rad) to (−π, π].
double WrapAngle(double angle);

}  // namespace testbed::controllers
