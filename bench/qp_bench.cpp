// The dense QP solver (math/dense_qp.h) on problems of the safety filter's shape until the
// filter exists to record real ones: 2 inputs and 5 slacks; 5 barrier rows a_i·u + δ_i ≥ b_i
// whose normals and bounds are drawn around a robot among 5 obstacles, δ ≥ 0, |a| ≤ 5,
// |ω| ≤ 5, and 4 rows of degree one (speed and steering). 999 problems, each solved once
// per pass, 5 passes; reported: the median of the per-pass medians and of the per-pass
// 99th percentiles (the targets: ≤ 5 µs and ≤ 20 µs on a recorded trajectory).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "math/dense_qp.h"
#include "math/quantile.h"

namespace {

using testbed::math::QpProblem;
using testbed::math::UnsortedQuantile;
using Clock = std::chrono::steady_clock;

QpProblem FilterShaped(std::mt19937* rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  constexpr int kObstacles = 5, n = 2 + kObstacles, m = 2 * kObstacles + 4 + 4;
  QpProblem p;
  p.H = testbed::math::QpMatrix::Zero(n, n);
  p.H(0, 0) = 2.0;
  p.H(1, 1) = 2.0;
  for (int i = 2; i < n; ++i) p.H(i, i) = 2e6;  // ρ = 1e6
  p.g = testbed::math::QpVector::Zero(n);
  p.g(0) = -2.0 * 4.0 * normal(*rng);  // u_nom, often beyond the bounds
  p.g(1) = -2.0 * 4.0 * normal(*rng);
  p.C = testbed::math::QpRows::Zero(m, n);
  p.d = testbed::math::QpRowVector::Zero(m);
  int row = 0;
  for (int k = 0; k < kObstacles; ++k, ++row) {
    p.C(row, 0) = normal(*rng);
    p.C(row, 1) = normal(*rng);
    p.C(row, 2 + k) = 1.0;
    p.d(row) = normal(*rng);
  }
  for (int k = 0; k < kObstacles; ++k, ++row) p.C(row, 2 + k) = 1.0;  // δ ≥ 0
  for (int i = 0; i < 2; ++i) {
    p.C(row, i) = 1.0;
    p.d(row++) = -5.0;
    p.C(row, i) = -1.0;
    p.d(row++) = -5.0;
  }
  for (int i = 0; i < 4; ++i, ++row) {
    p.C(row, i % 2) = i < 2 ? -1.0 : 1.0;
    p.d(row) = -10.0 * std::abs(normal(*rng)) - 1.0;
  }
  return p;
}

}  // namespace

int main() {
  std::mt19937 rng(3);
  std::vector<QpProblem> problems;
  for (int k = 0; k < 999; ++k) problems.push_back(FilterShaped(&rng));
  std::vector<double> medians, p99s;
  int optimal = 0, iterations = 0;
  for (int pass = 0; pass < 5; ++pass) {
    std::vector<double> times;
    for (const QpProblem& p : problems) {
      const Clock::time_point t0 = Clock::now();
      const testbed::math::QpSolution s = testbed::math::SolveQp(p);
      times.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
      if (pass == 0) {
        optimal += s.status == testbed::math::QpStatus::kOptimal;
        iterations += s.iterations;
      }
    }
    medians.push_back(UnsortedQuantile(times, 0.5));
    p99s.push_back(UnsortedQuantile(times, 0.99));
  }
  std::printf("dense QP, 7 variables x 18 rows, 999 filter-shaped problems (%d optimal, %.2f steps each), 5 passes\n",
              optimal, iterations / 999.0);
  std::printf("  median of the medians %.2f us, median of the p99s %.2f us\n", UnsortedQuantile(medians, 0.5),
              UnsortedQuantile(p99s, 0.5));
  return 0;
}
