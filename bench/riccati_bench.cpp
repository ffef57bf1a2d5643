// Riccati (CARE) solver benchmarks: our warm (Newton–Kleinman) and cold (matrix sign)
// paths against SLICOT SB02MD (Laub's Schur method) on the SDRE controller's 5×2
// problems: (a) the (A, Q) sequence of a closed-loop SDRE run of the paper's
// "constant-velocity" scene, (b) random states. Counters report the worst relative
// residual (CareRelativeResidual) of every answer the solver itself reports as a success.
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <algorithm>
#include <vector>

#include "bench/sdre_problems.h"
#include "math/care_solver.h"

namespace {

using namespace testbed::bench;  // problem sets, SB02MD, BatchNs

// ---- benchmark bodies --------------------------------------------------------------

// The benchmark's own time is the mean over the cycled sequence. Its median over the
// problems is measured here: each problem solved kReps times back to back (one clock
// read per batch), the per-problem mean taken, then the median (and 90th percentile)
// over problems, in ns. Reported as counters next to the benchmark's own timing.
template <class Solve>
void PerProblemTimes(benchmark::State& state, size_t count, Solve solve) {
  std::vector<double> ns(count);
  for (size_t i = 0; i < count; ++i) ns[i] = BatchNs([&] { solve(i); });
  std::sort(ns.begin(), ns.end());
  state.counters["median_ns"] = ns[ns.size() / 2];
  state.counters["p90_ns"] = ns[ns.size() * 9 / 10];
}

#ifdef TESTBED_HAVE_SLICOT
// The same per-problem timing, alternating with SB02MD problem by problem, so that both
// medians come from the same minutes of this machine (its speed drifts by ±20% between
// benchmarks). Reports SB02MD's median and the ratio of the two medians.
template <class Solve>
void InterleavedWithSb02md(benchmark::State& state, const std::vector<Case>& cases,
                           Solve solve) {
  const Setup& s = TheSetup();
  Sb02md sb;
  std::vector<double> ours(cases.size()), theirs(cases.size());
  for (size_t i = 0; i < cases.size(); ++i) {
    ours[i] = BatchNs([&] { solve(i); });
    theirs[i] = BatchNs([&] { benchmark::DoNotOptimize(sb.Solve(cases[i].A, s.G, cases[i].Q)); });
  }
  std::sort(ours.begin(), ours.end());
  std::sort(theirs.begin(), theirs.end());
  const double median_ours = ours[ours.size() / 2], median_theirs = theirs[theirs.size() / 2];
  state.counters["interleaved_median_ns"] = median_ours;
  state.counters["interleaved_sb02md_median_ns"] = median_theirs;
  state.counters["interleaved_ratio_to_sb02md"] = median_ours / median_theirs;
}
#endif

void SetCounters(benchmark::State& state, double worst, int failures, int n) {
  state.SetItemsProcessed(state.iterations());
  state.counters["worst_residual"] = worst;
  state.counters["failures"] = failures;
  state.counters["problems"] = n;
}

// The warm path on the trajectory; solve(case) returns its CareResult5x2.
template <class Solve>
void WarmBody(benchmark::State& state, Solve solve) {
  const std::vector<Case>& cases = WarmCases();
  size_t i = 0;
  for (auto _ : state) {
    tmath::CareResult5x2 r = solve(cases[i]);
    benchmark::DoNotOptimize(r);
    if (++i == cases.size()) i = 0;
  }
  double worst = 0, iterations = 0;
  int failures = 0, cold = 0, steps_le2 = 0, steps3 = 0, steps_ge4 = 0;
  for (const Case& c : cases) {
    const tmath::CareResult5x2 r = solve(c);
    if (r.status != tmath::CareStatus::kOk) { ++failures; continue; }
    worst = std::max(worst, Residual(c.A, c.Q, r.P));
    iterations += r.iterations;
    if (!r.used_warm_start) {
      ++cold;
    } else {
      (r.iterations <= 2 ? steps_le2 : r.iterations == 3 ? steps3 : steps_ge4) += 1;
    }
  }
  SetCounters(state, worst, failures, static_cast<int>(cases.size()));
  const auto warm = [&](size_t k) { benchmark::DoNotOptimize(solve(cases[k])); };
  PerProblemTimes(state, cases.size(), warm);
#ifdef TESTBED_HAVE_SLICOT
  InterleavedWithSb02md(state, cases, warm);
#endif
  state.counters["fell_back_to_cold"] = cold;
  // Steps of the solves the warm path kept: Newton steps (a Lyapunov solve each) and
  // chord steps (a back substitution each).
  state.counters["warm_steps_le2"] = steps_le2;
  state.counters["warm_steps_3"] = steps3;
  state.counters["warm_steps_ge4"] = steps_ge4;
  state.counters["mean_iterations"] =
      static_cast<double>(iterations) / static_cast<double>(std::max<size_t>(1, cases.size() - failures));
}

// What the SDRE controller calls: the previous step's warm start (P and its operator).
void BM_OursWarm_Trajectory(benchmark::State& state) {
  const Setup& s = TheSetup();
  tmath::CareWarmStart5x2 next;
  WarmBody(state, [&](const Case& c) {
    return tmath::SolveCareWarm5x2(c.A, s.B, c.Q, s.R, c.start, &next);
  });
}
BENCHMARK(BM_OursWarm_Trajectory);

// The same from the previous P alone (SolveCareWarm5x2 with P0, no operator).
void BM_OursWarmFromP0_Trajectory(benchmark::State& state) {
  const Setup& s = TheSetup();
  WarmBody(state, [&](const Case& c) { return tmath::SolveCareWarm5x2(c.A, s.B, c.Q, s.R, c.P0); });
}
BENCHMARK(BM_OursWarmFromP0_Trajectory);

// The same through the MatrixXd API (what a caller holding dynamic matrices pays).
void BM_OursWarmDynamicApi_Trajectory(benchmark::State& state) {
  const Setup& s = TheSetup();
  const Eigen::MatrixXd B = s.B, R = s.R;
  std::vector<Eigen::MatrixXd> A, Q, P0;
  for (const Case& c : WarmCases()) {
    A.emplace_back(c.A);
    Q.emplace_back(c.Q);
    P0.emplace_back(c.P0);
  }
  size_t i = 0;
  for (auto _ : state) {
    tmath::CareResult r = tmath::SolveCareWarm(A[i], B, Q[i], R, P0[i]);
    benchmark::DoNotOptimize(r);
    if (++i == A.size()) i = 0;
  }
  double worst = 0;
  int failures = 0;
  for (size_t k = 0; k < A.size(); ++k) {
    const tmath::CareResult r = tmath::SolveCareWarm(A[k], B, Q[k], R, P0[k]);
    if (r.status != tmath::CareStatus::kOk) { ++failures; continue; }
    worst = std::max(worst, tmath::CareRelativeResidual(A[k], B, Q[k], R, r.P));
  }
  SetCounters(state, worst, failures, static_cast<int>(A.size()));
  PerProblemTimes(state, A.size(), [&](size_t k) {
    benchmark::DoNotOptimize(tmath::SolveCareWarm(A[k], B, Q[k], R, P0[k]));
  });
}
BENCHMARK(BM_OursWarmDynamicApi_Trajectory);

void ColdBody(benchmark::State& state, const std::vector<Case>& cases) {
  const Setup& s = TheSetup();
  size_t i = 0;
  for (auto _ : state) {
    const Case& c = cases[i];
    tmath::CareResult5x2 r = tmath::SolveCare5x2(c.A, s.B, c.Q, s.R);
    benchmark::DoNotOptimize(r);
    if (++i == cases.size()) i = 0;
  }
  double worst = 0;
  int failures = 0;
  for (const Case& c : cases) {
    const tmath::CareResult5x2 r = tmath::SolveCare5x2(c.A, s.B, c.Q, s.R);
    if (r.status != tmath::CareStatus::kOk) { ++failures; continue; }
    worst = std::max(worst, Residual(c.A, c.Q, r.P));
  }
  SetCounters(state, worst, failures, static_cast<int>(cases.size()));
  const auto cold = [&](size_t k) {
    const Case& c = cases[k];
    benchmark::DoNotOptimize(tmath::SolveCare5x2(c.A, s.B, c.Q, s.R));
  };
  PerProblemTimes(state, cases.size(), cold);
#ifdef TESTBED_HAVE_SLICOT
  InterleavedWithSb02md(state, cases, cold);
#endif
}

void BM_OursCold_Trajectory(benchmark::State& state) { ColdBody(state, WarmCases()); }
BENCHMARK(BM_OursCold_Trajectory);

void BM_OursCold_RandomStates(benchmark::State& state) { ColdBody(state, RandomCases()); }
BENCHMARK(BM_OursCold_RandomStates);

#ifdef TESTBED_HAVE_SLICOT
// SB02MD reports success with INFO = 0; it has no check of its own answer, so its worst
// residual is over every INFO = 0 answer (including near-singular states).
void Sb02mdBody(benchmark::State& state, const std::vector<Case>& cases) {
  const Setup& s = TheSetup();
  Sb02md solver;
  size_t i = 0;
  for (auto _ : state) {
    const Case& c = cases[i];
    benchmark::DoNotOptimize(solver.Solve(c.A, s.G, c.Q));
    benchmark::DoNotOptimize(solver.x);
    if (++i == cases.size()) i = 0;
  }
  double worst = 0;
  int failures = 0;
  for (const Case& c : cases) {
    if (solver.Solve(c.A, s.G, c.Q) != 0) { ++failures; continue; }
    worst = std::max(worst, Residual(c.A, c.Q, solver.x));
  }
  SetCounters(state, worst, failures, static_cast<int>(cases.size()));
  PerProblemTimes(state, cases.size(), [&](size_t k) {
    const Case& c = cases[k];
    benchmark::DoNotOptimize(solver.Solve(c.A, s.G, c.Q));
  });
}

void BM_Sb02md_Trajectory(benchmark::State& state) { Sb02mdBody(state, WarmCases()); }
BENCHMARK(BM_Sb02md_Trajectory);

void BM_Sb02md_RandomStates(benchmark::State& state) { Sb02mdBody(state, RandomCases()); }
BENCHMARK(BM_Sb02md_RandomStates);
#endif

}  // namespace

BENCHMARK_MAIN();
