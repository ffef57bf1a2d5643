// The SDRE controller's Riccati problems that the CARE benchmarks solve: (a) the (A, Q)
// sequence of a closed-loop SDRE run of the paper's "constant-velocity" scene with each
// step's warm start, (b) random states; SLICOT's SB02MD as the reference solver; and the
// per-problem timing helper. Shared by riccati_bench and the in-process A/B (care_ab).
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "controllers/bicycle_model.h"
#include "controllers/cost_shaping.h"
#include "controllers/sdc_factorization.h"
#include "math/care_solver.h"

namespace testbed::bench {

using testbed::controllers::StateVector;
using testbed::controllers::InputVector;
using Mat5 = Eigen::Matrix<double, 5, 5>;
using Mat52 = Eigen::Matrix<double, 5, 2>;
using Mat2 = Eigen::Matrix<double, 2, 2>;
namespace ctl = testbed::controllers;
namespace tmath = testbed::math;

// One Riccati problem of the sequence, with the warm start the controller would use.
struct Case {
  Mat5 A;
  Mat5 Q;
  Mat5 P0;           // previous control step's stabilising P (warm start)
  bool has_p0 = false;
  tmath::CareWarmStart5x2 start;  // what the controller passes: P0 and its operator
};

struct Setup {
  Mat52 B = ctl::SdcB();
  Mat2 R = Eigen::Vector2d(5.0, 5.0).asDiagonal();  // R_a (s⁴/m²), R_ω (s²/rad²)
  Mat5 G = B * R.inverse() * B.transpose();           // for SB02MD, formed once
};

inline const Setup& TheSetup() {
  static const Setup setup;
  return setup;
}

inline double Residual(const Mat5& A, const Mat5& Q, const Mat5& P) {
  const Setup& s = TheSetup();
  return tmath::CareRelativeResidual(A, s.B, Q, s.R, P);
}

// ---- (a) the SDRE trajectory ------------------------------------------------------

inline StateVector Rk4(const StateVector& s, const InputVector& u, double dt, double L) {
  const StateVector k1 = ctl::BicycleDynamics(s, u, L);
  const StateVector k2 = ctl::BicycleDynamics(s + 0.5 * dt * k1, u, L);
  const StateVector k3 = ctl::BicycleDynamics(s + 0.5 * dt * k2, u, L);
  const StateVector k4 = ctl::BicycleDynamics(s + dt * k3, u, L);
  return s + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// Scene "constant-velocity" (spec/paper-scenarios.md): start (−3, 3, 0, 0, 0), goal (3, 1),
// obstacle from (0, 2) at (−0.2, −0.2) m/s, ppf cost with Q base (50, 50, 1, 1, 30),
// R = diag(5, 5); RK4 at 1 ms, SDRE every 10 ms (zero-order hold), 10 s, |φ| ≤ 0.6 rad.
// The control is the SDRE law itself, solved as the controller does (each step's warm
// start from the previous solve; a failed step holds the last good gain). Records every
// control step's problem.
inline std::vector<Case> BuildTrajectory() {
  const Setup& setup = TheSetup();
  const ctl::SdcParams sdc;
  const ctl::PpfCost cost;
  const ctl::QDiagonal q_base(50, 50, 1, 1, 30);
  const double epsilon = ctl::SdreConfig{}.epsilon;
  const Eigen::Vector2d goal(3.0, 1.0);
  const Eigen::Vector2d ob0(0.0, 2.0), ob_v(-0.2, -0.2);
  constexpr double kDt = 1e-3, kPhiMax = 0.6;
  constexpr int kStepsPerControl = 10, kControlSteps = 1000;

  std::vector<Case> cases;
  StateVector s;
  s << -3.0, 3.0, 0.0, 0.0, 0.0;
  InputVector u = InputVector::Zero();
  Eigen::Matrix<double, 2, 5> K = Eigen::Matrix<double, 2, 5>::Zero();
  tmath::CareWarmStart5x2 start, next;
  for (int k = 0; k < kControlSteps; ++k) {
    const double t = k * kStepsPerControl * kDt;
    const StateVector e = ctl::ErrorCoordinates(s, goal);
    const Eigen::Vector2d xy = s.head<2>();
    Case c;
    c.A = ctl::SdcA(s, sdc);
    c.Q = ctl::ShapedQDiagonal(cost, {q_base, epsilon, e, xy, ob0 + t * ob_v}).asDiagonal();
    c.has_p0 = start.has_p();
    c.P0 = start.P();
    c.start = start;
    const tmath::CareResult5x2 r =
        tmath::SolveCareWarm5x2(c.A, setup.B, c.Q, setup.R, start, &next);
    if (r.status == tmath::CareStatus::kOk) K = r.K;
    start = next;  // a copy of start when the step failed
    u = -K * e;
    cases.push_back(c);
    for (int i = 0; i < kStepsPerControl; ++i) {
      s = Rk4(s, u, kDt, sdc.wheelbase);
      s[ctl::kPhi] = std::clamp(s[ctl::kPhi], -kPhiMax, kPhiMax);
    }
  }
  return cases;
}

inline const std::vector<Case>& Trajectory() {
  static const std::vector<Case> cases = BuildTrajectory();
  return cases;
}

// Steps with a warm start (all but the first).
inline const std::vector<Case>& WarmCases() {
  static const std::vector<Case> cases = [] {
    std::vector<Case> out;
    for (const Case& c : Trajectory())
      if (c.has_p0) out.push_back(c);
    return out;
  }();
  return cases;
}

// ---- (b) random states --------------------------------------------------------------

// θ ∈ (−π, π], v ∈ [−2, 2] m/s, φ ∈ [−0.6, 0.6] rad, robot and obstacle positions in
// [−5, 5]² m, goal (3, 1), ppf cost as in (a). Fixed seed.
inline std::vector<Case> BuildRandom() {
  const ctl::SdcParams sdc;
  const ctl::PpfCost cost;
  const ctl::QDiagonal q_base(50, 50, 1, 1, 30);
  const double epsilon = ctl::SdreConfig{}.epsilon;
  const Eigen::Vector2d goal(3.0, 1.0);
  std::mt19937_64 rng(20240601);
  std::uniform_real_distribution<double> pos(-5.0, 5.0), theta(-std::numbers::pi, std::numbers::pi),
      speed(-2.0, 2.0), steer(-0.6, 0.6);
  std::vector<Case> cases(1000);
  for (Case& c : cases) {
    StateVector s;
    s << pos(rng), pos(rng), theta(rng), speed(rng), steer(rng);
    const Eigen::Vector2d obstacle(pos(rng), pos(rng));
    const StateVector e = ctl::ErrorCoordinates(s, goal);
    c.A = ctl::SdcA(s, sdc);
    c.Q = ctl::ShapedQDiagonal(cost, {q_base, epsilon, e, s.head<2>(), obstacle}).asDiagonal();
  }
  return cases;
}

inline const std::vector<Case>& RandomCases() {
  static const std::vector<Case> cases = BuildRandom();
  return cases;
}

// ---- SLICOT SB02MD ----------------------------------------------------------------

#ifdef TESTBED_HAVE_SLICOT
extern "C" void sb02md_(const char* dico, const char* hinv, const char* uplo, const char* scal,
                        const char* sort, const int* n, double* a, const int* lda, double* g,
                        const int* ldg, double* q, const int* ldq, double* rcond, double* wr,
                        double* wi, double* s, const int* lds, double* u, const int* ldu,
                        int* iwork, double* dwork, const int* ldwork, int* bwork, int* info,
                        long dico_len, long hinv_len, long uplo_len, long scal_len,
                        long sort_len);

// Workspace for one SB02MD call on n = 5 (column-major, as Eigen's default).
struct Sb02md {
  static constexpr int kN = 5, kN2 = 10, kLdwork = 64 * kN;
  Mat5 a, g, x;
  Eigen::Matrix<double, kN2, kN2> s, u;
  double wr[kN2], wi[kN2], dwork[kLdwork], rcond = 0;
  int iwork[kN2], bwork[kN2], info = 0;

  // Solves AᵀX + XA − XGX + Q = 0 (DICO='C', SCAL='N', SORT='S'); X in x, INFO in info.
  int Solve(const Mat5& A, const Mat5& G, const Mat5& Q) {
    a = A;
    g = G;
    x = Q;
    const int n = kN, lds = kN2, ldw = kLdwork;
    sb02md_("C", "D", "U", "N", "S", &n, a.data(), &n, g.data(), &n, x.data(), &n, &rcond, wr,
            wi, s.data(), &lds, u.data(), &lds, iwork, dwork, &ldw, bwork, &info, 1, 1, 1, 1,
            1);
    return info;
  }
};
#endif

// Mean time of kReps back-to-back calls of f (one clock read per batch), in ns.
template <class F>
inline double BatchNs(F&& f) {
  constexpr int kReps = 20;
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < kReps; ++k) f();
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / kReps;
}

}  // namespace testbed::bench
