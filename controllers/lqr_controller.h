// LQR baseline of the paper (§4): the Jacobian of the bicycle model at a working
// point, one Riccati solve with constant Q and R, and a constant gain.
#pragma once

#include <Eigen/Core>

#include "controllers/controller.h"

namespace testbed::controllers {

// ∂f/∂s at (θ, v, φ) of the working point, in error coordinates, for wheelbase L (m).
Eigen::Matrix<double, 5, 5> LinearizedA(const WorkingPoint& wp, double wheelbase);

// K = R⁻¹ Bᵀ P for the linearised pair. Throws std::invalid_argument when the Riccati
// equation has no stabilising solution at this working point.
Eigen::Matrix<double, 2, 5> LqrGain(const WorkingPoint& wp, double wheelbase,
                                    const Eigen::Matrix<double, 5, 1>& q_diag,
                                    const Eigen::Vector2d& r_diag,
                                    const math::CareOptions& options);

}  // namespace testbed::controllers
