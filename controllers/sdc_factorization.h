// State-dependent coefficient (SDC) factorisation of the bicycle model in error
// coordinates (paper eq. 17–22, spec "SDC factorisation"): ė = A(s) e + B u.
// Pure math on Eigen types.
#pragma once

#include <Eigen/Core>

#include "controllers/bicycle_model.h"

namespace testbed::controllers {

using SdcMatrixA = Eigen::Matrix<double, 5, 5>;
using SdcMatrixB = Eigen::Matrix<double, 5, 2>;

struct SdcParams {
  double wheelbase = 0.5;                           // L (m)
  Eigen::Vector3d alpha = {0.3, 0.7, 0.5};          // α1, α2, α3 (dimensionless)
  double v_floor = 0.01;                            // |v| floor inside A only (m/s)
};

// (cos θ − 1)/θ, sin θ/θ and tan φ/φ, each with its limit at 0 (series near zero).
double CosMinusOneOverX(double x);
double SinOverX(double x);
double TanOverX(double x);

// e = (x − x_d, y − y_d, wrap(θ), v, φ).
StateVector ErrorCoordinates(const StateVector& s, const Eigen::Vector2d& goal);

// A(s) as in the spec, with θ wrapped and v floored (v_sdc = sign(v)·max(|v|, v_floor)).
SdcMatrixA SdcA(const StateVector& s, const SdcParams& params);

// A(s) without the floor: A(s)·e = f(s) exactly (used to test the factorisation).
SdcMatrixA SdcAUnfloored(const StateVector& s, const SdcParams& params);

// B = [0 0; 0 0; 0 0; 1 0; 0 1].
SdcMatrixB SdcB();

// Rank of the controllability matrix [B, AB, …, A⁴B] with relative tolerance tol.
int ControllabilityRank(const SdcMatrixA& A, const SdcMatrixB& B, double tol = 1e-9);

}  // namespace testbed::controllers
