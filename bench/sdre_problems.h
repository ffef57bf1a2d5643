// The SDRE controller's Riccati problems that the CARE benchmarks solve: (a) the sequence
// of a closed-loop run of a scene by the product's own runner and plant (one problem per
// control step: A(s) at the measured state, the Q(e) the controller reported), (b) random
// states; SLICOT's SB02MD as the reference solver; timing helpers. Shared by
// riccati_bench and the in-process A/B of two solver builds (care_ab).
#pragma once

#include <Eigen/Core>
#include <chrono>
#include <string>
#include <vector>

namespace testbed::bench {

using Mat5 = Eigen::Matrix<double, 5, 5>;
using Mat52 = Eigen::Matrix<double, 5, 2>;
using Mat2 = Eigen::Matrix<double, 2, 2>;

struct SdreProblem {
  Mat5 A;  // SDC factor A(s)
  Mat5 Q;  // shaped state weight (diagonal)
};

// Problems sharing the controller's B and R.
struct SdreProblems {
  Mat52 B;
  Mat2 R;  // R_a (s⁴/m²), R_ω (s²/rad²) on the diagonal
  Mat5 G;  // B R⁻¹ Bᵀ, formed once (SB02MD's input)
  std::vector<SdreProblem> problems;
};

// Runs the scene file (its plant, its SDRE controller) to its end with engine::RunScene
// and records every control step's problem, in order. Throws std::invalid_argument when
// the scene's controller is not an SDRE one.
SdreProblems RecordSdreRun(const std::string& scene_path);

// (a) scenes/paper/constant-velocity-ppf.yaml on the kinematic plant (recorded once).
const SdreProblems& PaperRun();

// (b) 1000 random states: θ ∈ (−π, π], v ∈ [−2, 2] m/s, φ ∈ [−0.6, 0.6] rad, robot and
// obstacle positions in [−5, 5]² m, with PaperRun()'s goal, cost, B and R. Fixed seed.
const SdreProblems& RandomStates();

// |AᵀP + PA − PGP + Q| relative (math::CareRelativeResidual) for problem set s.
double Residual(const SdreProblems& s, const SdreProblem& p, const Mat5& P);

#ifdef TESTBED_HAVE_SLICOT
// Workspace for SB02MD (Laub's Schur method) on n = 5, column-major as Eigen's default.
struct Sb02md {
  static constexpr int kN = 5, kN2 = 10, kLdwork = 64 * kN;
  Mat5 a, g, x;
  Eigen::Matrix<double, kN2, kN2> s, u;
  double wr[kN2], wi[kN2], dwork[kLdwork], rcond = 0;
  int iwork[kN2], bwork[kN2], info = 0;

  // Solves AᵀX + XA − XGX + Q = 0 (DICO='C', SCAL='N', SORT='S'); X in x, returns INFO.
  int Solve(const Mat5& A, const Mat5& G, const Mat5& Q);
};
#endif

// Mean time of kReps back-to-back calls of f (one clock read per batch), in ns.
template <class F>
double BatchNs(F&& f) {
  constexpr int kReps = 20;
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < kReps; ++k) f();
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / kReps;
}

// Time of one call of f, in ns, less the clock's own cost (ClockOverheadNs): for calls
// that change state (a warm start updated in place) and so cannot be repeated.
double ClockOverheadNs();
template <class F>
double OnceNs(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::nano>(t1 - t0).count() - ClockOverheadNs();
}

double Median(std::vector<double> v);  // math::UnsortedQuantile(v, 0.5)

}  // namespace testbed::bench
