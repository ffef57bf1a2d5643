// Riccati (CARE) solver benchmarks: our warm (Newton–Kleinman) and cold (matrix sign)
// paths against SLICOT SB02MD (Laub's Schur method) on the SDRE controller's 5×2
// problems: (a) the sequence of a closed-loop run of the paper's "constant-velocity"
// scene recorded from the product's runner, (b) random states. Counters report the worst
// relative residual (CareRelativeResidual) of every answer the solver itself reports as a
// success.
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <algorithm>
#include <vector>

#include "bench/sdre_problems.h"
#include "math/care_solver.h"
#include "math/quantile.h"

namespace {

using namespace testbed::bench;
namespace tmath = testbed::math;

// Every problem's stabilising P from the product's own warm sequence (the previous
// step's P is problem k's warm start "from P0").
const std::vector<Mat5>& SequenceAnswers() {
  static const std::vector<Mat5> answers = [] {
    const SdreProblems& s = PaperRun();
    std::vector<Mat5> out;
    tmath::CareWarmStart5x2 warm;
    for (const SdreProblem& p : s.problems) {
      tmath::SolveCareWarm5x2(p.A, s.B, p.Q, s.R, &warm);
      out.push_back(warm.P());  // the last good P when this step failed
    }
    return out;
  }();
  return answers;
}

void SetCounters(benchmark::State& state, double worst, int failures, size_t n) {
  state.SetItemsProcessed(state.iterations());
  state.counters["worst_residual"] = worst;
  state.counters["failures"] = failures;
  state.counters["problems"] = static_cast<double>(n);
}

// Per-problem times (ns) → median and 90th percentile counters.
void TimeCounters(benchmark::State& state, const std::vector<double>& ns,
                  const std::string& prefix = "") {
  state.counters[prefix + "median_ns"] = tmath::UnsortedQuantile(ns, 0.5);
  state.counters[prefix + "p90_ns"] = tmath::UnsortedQuantile(ns, 0.9);
}

// ---- the warm path as the controller calls it: in sequence, in place ----------------

// One pass over the sequence from a fresh warm start: problem 0 (cold) untimed, each
// later solve timed once (OnceNs); with SB02MD interleaved problem by problem when
// `sb` is set, so that both come from the same minutes of this drifting machine.
struct Pass {
  std::vector<double> ours, sb02md;
};
Pass WarmPass(bool with_sb02md) {
  const SdreProblems& s = PaperRun();
  tmath::CareWarmStart5x2 warm;
  Pass pass;
  tmath::SolveCareWarm5x2(s.problems[0].A, s.B, s.problems[0].Q, s.R, &warm);
#ifdef TESTBED_HAVE_SLICOT
  Sb02md sb;
#endif
  for (size_t k = 1; k < s.problems.size(); ++k) {
    const SdreProblem& p = s.problems[k];
    pass.ours.push_back(OnceNs([&] {
      benchmark::DoNotOptimize(tmath::SolveCareWarm5x2(p.A, s.B, p.Q, s.R, &warm));
    }));
#ifdef TESTBED_HAVE_SLICOT
    if (with_sb02md)
      pass.sb02md.push_back(OnceNs([&] { benchmark::DoNotOptimize(sb.Solve(p.A, s.G, p.Q)); }));
#else
    (void)with_sb02md;
#endif
  }
  return pass;
}

// Each problem's time is its median over kPasses passes.
std::vector<double> PerProblem(const std::vector<std::vector<double>>& passes) {
  std::vector<double> out(passes[0].size());
  std::vector<double> column(passes.size());
  for (size_t k = 0; k < out.size(); ++k) {
    for (size_t r = 0; r < passes.size(); ++r) column[r] = passes[r][k];
    out[k] = Median(column);
  }
  return out;
}

void BM_OursWarm_Trajectory(benchmark::State& state) {
  const SdreProblems& s = PaperRun();
  tmath::CareWarmStart5x2 after_first;
  tmath::SolveCareWarm5x2(s.problems[0].A, s.B, s.problems[0].Q, s.R, &after_first);
  tmath::CareWarmStart5x2 warm = after_first;
  size_t k = 1;
  for (auto _ : state) {
    const SdreProblem& p = s.problems[k];
    benchmark::DoNotOptimize(tmath::SolveCareWarm5x2(p.A, s.B, p.Q, s.R, &warm));
    if (++k == s.problems.size()) {
      k = 1;
      state.PauseTiming();
      warm = after_first;
      state.ResumeTiming();
    }
  }
  // Accuracy and the path the solves took, over one pass.
  warm = after_first;
  double worst = 0, iterations = 0;
  int failures = 0, cold = 0, steps_le2 = 0, steps3 = 0, steps_ge4 = 0;
  for (size_t j = 1; j < s.problems.size(); ++j) {
    const SdreProblem& p = s.problems[j];
    const tmath::CareResult5x2 r = tmath::SolveCareWarm5x2(p.A, s.B, p.Q, s.R, &warm);
    if (r.status != tmath::CareStatus::kOk) { ++failures; continue; }
    worst = std::max(worst, Residual(s, p, r.P));
    iterations += r.iterations;
    if (!r.used_warm_start) {
      ++cold;
    } else {
      (r.iterations <= 2 ? steps_le2 : r.iterations == 3 ? steps3 : steps_ge4) += 1;
    }
  }
  const size_t n = s.problems.size() - 1;
  SetCounters(state, worst, failures, n);
  constexpr int kPasses = 11;
  std::vector<std::vector<double>> ours, theirs;
  for (int r = 0; r < kPasses; ++r) {
    Pass pass = WarmPass(/*with_sb02md=*/r % 2 == 0);
    ours.push_back(std::move(pass.ours));
    if (!pass.sb02md.empty()) theirs.push_back(std::move(pass.sb02md));
  }
  TimeCounters(state, PerProblem(ours));
  if (!theirs.empty()) {
    const std::vector<double> sb = PerProblem(theirs);
    TimeCounters(state, sb, "interleaved_sb02md_");
    state.counters["ratio_to_sb02md"] =
        tmath::UnsortedQuantile(PerProblem(ours), 0.5) / tmath::UnsortedQuantile(sb, 0.5);
  }
  state.counters["fell_back_to_cold"] = cold;
  // Steps of the solves the warm path kept: Newton steps (a Lyapunov solve each) and
  // chord steps (a back substitution each).
  state.counters["warm_steps_le2"] = steps_le2;
  state.counters["warm_steps_3"] = steps3;
  state.counters["warm_steps_ge4"] = steps_ge4;
  state.counters["mean_iterations"] = iterations / static_cast<double>(std::max<size_t>(1, n - static_cast<size_t>(failures)));
}
BENCHMARK(BM_OursWarm_Trajectory);

// ---- stateless solves, timed per problem (BatchNs) -----------------------------------

template <class Solve>
void PerProblemTimes(benchmark::State& state, size_t count, Solve solve) {
  std::vector<double> ns(count);
  for (size_t i = 0; i < count; ++i) ns[i] = BatchNs([&] { solve(i); });
  TimeCounters(state, ns);
}

// The warm path from the previous P alone (no operator).
void BM_OursWarmFromP0_Trajectory(benchmark::State& state) {
  const SdreProblems& s = PaperRun();
  const std::vector<Mat5>& P = SequenceAnswers();
  const auto solve = [&](size_t k) {  // k ≥ 1
    const SdreProblem& p = s.problems[k];
    return tmath::SolveCareWarm5x2(p.A, s.B, p.Q, s.R, P[k - 1]);
  };
  size_t k = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solve(k));
    if (++k == s.problems.size()) k = 1;
  }
  double worst = 0;
  int failures = 0;
  for (size_t j = 1; j < s.problems.size(); ++j) {
    const tmath::CareResult5x2 r = solve(j);
    if (r.status != tmath::CareStatus::kOk) { ++failures; continue; }
    worst = std::max(worst, Residual(s, s.problems[j], r.P));
  }
  SetCounters(state, worst, failures, s.problems.size() - 1);
  PerProblemTimes(state, s.problems.size() - 1,
                  [&](size_t i) { benchmark::DoNotOptimize(solve(i + 1)); });
}
BENCHMARK(BM_OursWarmFromP0_Trajectory);

// The same through the MatrixXd API (what a caller holding dynamic matrices pays).
void BM_OursWarmDynamicApi_Trajectory(benchmark::State& state) {
  const SdreProblems& s = PaperRun();
  const Eigen::MatrixXd B = s.B, R = s.R;
  std::vector<Eigen::MatrixXd> A, Q, P0;
  for (size_t k = 1; k < s.problems.size(); ++k) {
    A.emplace_back(s.problems[k].A);
    Q.emplace_back(s.problems[k].Q);
    P0.emplace_back(SequenceAnswers()[k - 1]);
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
  SetCounters(state, worst, failures, A.size());
  PerProblemTimes(state, A.size(), [&](size_t k) {
    benchmark::DoNotOptimize(tmath::SolveCareWarm(A[k], B, Q[k], R, P0[k]));
  });
}
BENCHMARK(BM_OursWarmDynamicApi_Trajectory);

#ifdef TESTBED_HAVE_SLICOT
// The same per-problem timing, alternating with SB02MD problem by problem.
template <class Solve>
void InterleavedWithSb02md(benchmark::State& state, const SdreProblems& s, size_t first,
                           Solve solve) {
  Sb02md sb;
  std::vector<double> ours, theirs;
  for (size_t i = first; i < s.problems.size(); ++i) {
    const SdreProblem& p = s.problems[i];
    ours.push_back(BatchNs([&] { solve(i); }));
    theirs.push_back(BatchNs([&] { benchmark::DoNotOptimize(sb.Solve(p.A, s.G, p.Q)); }));
  }
  TimeCounters(state, ours, "interleaved_");
  TimeCounters(state, theirs, "interleaved_sb02md_");
  state.counters["ratio_to_sb02md"] = tmath::UnsortedQuantile(ours, 0.5) / tmath::UnsortedQuantile(theirs, 0.5);
}
#endif

// first = 1 on the run's sequence: the problems the warm path solves.
void ColdBody(benchmark::State& state, const SdreProblems& s, size_t first) {
  const auto solve = [&](size_t k) {
    const SdreProblem& p = s.problems[k];
    return tmath::SolveCare5x2(p.A, s.B, p.Q, s.R);
  };
  size_t i = first;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solve(i));
    if (++i == s.problems.size()) i = first;
  }
  double worst = 0;
  int failures = 0;
  for (size_t k = first; k < s.problems.size(); ++k) {
    const tmath::CareResult5x2 r = solve(k);
    if (r.status != tmath::CareStatus::kOk) { ++failures; continue; }
    worst = std::max(worst, Residual(s, s.problems[k], r.P));
  }
  SetCounters(state, worst, failures, s.problems.size() - first);
  PerProblemTimes(state, s.problems.size() - first,
                  [&](size_t k) { benchmark::DoNotOptimize(solve(k + first)); });
#ifdef TESTBED_HAVE_SLICOT
  InterleavedWithSb02md(state, s, first, [&](size_t k) { benchmark::DoNotOptimize(solve(k)); });
#endif
}

void BM_OursCold_Trajectory(benchmark::State& state) { ColdBody(state, PaperRun(), 1); }
BENCHMARK(BM_OursCold_Trajectory);

void BM_OursCold_RandomStates(benchmark::State& state) { ColdBody(state, RandomStates(), 0); }
BENCHMARK(BM_OursCold_RandomStates);

#ifdef TESTBED_HAVE_SLICOT
// SB02MD reports success with INFO = 0; it has no check of its own answer, so its worst
// residual is over every INFO = 0 answer (including near-singular states).
void Sb02mdBody(benchmark::State& state, const SdreProblems& s, size_t first) {
  Sb02md solver;
  size_t i = first;
  for (auto _ : state) {
    const SdreProblem& p = s.problems[i];
    benchmark::DoNotOptimize(solver.Solve(p.A, s.G, p.Q));
    benchmark::DoNotOptimize(solver.x);
    if (++i == s.problems.size()) i = first;
  }
  double worst = 0;
  int failures = 0;
  for (size_t k = first; k < s.problems.size(); ++k) {
    const SdreProblem& p = s.problems[k];
    if (solver.Solve(p.A, s.G, p.Q) != 0) { ++failures; continue; }
    worst = std::max(worst, Residual(s, p, solver.x));
  }
  SetCounters(state, worst, failures, s.problems.size() - first);
  PerProblemTimes(state, s.problems.size() - first, [&](size_t k) {
    const SdreProblem& p = s.problems[k + first];
    benchmark::DoNotOptimize(solver.Solve(p.A, s.G, p.Q));
  });
}

void BM_Sb02md_Trajectory(benchmark::State& state) { Sb02mdBody(state, PaperRun(), 1); }
BENCHMARK(BM_Sb02md_Trajectory);

void BM_Sb02md_RandomStates(benchmark::State& state) { Sb02mdBody(state, RandomStates(), 0); }
BENCHMARK(BM_Sb02md_RandomStates);
#endif

}  // namespace

BENCHMARK_MAIN();
