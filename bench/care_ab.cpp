// In-process A/B of two builds of the Riccati solver (shared libraries made by
// tools/care_ab.sh from two source trees, each behind bench/care_ab_adapter.cpp) on the
// warm path of the recorded SDRE run (bench/sdre_problems.h), as the controller calls it:
// each library keeps its own warm start along the sequence. The two advance in lockstep,
// problem by problem, each solve timed once, which of the two goes first alternating by
// problem and round, so that both see the same minutes of this drifting machine (separate
// runs of one binary differ by up to ±5%). Reports b/a for either order and combined.
#include <dlfcn.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "bench/sdre_problems.h"

namespace {

using namespace testbed::bench;

volatile double g_sink;  // keeps the timed solves from being optimised away

// One loaded library: its three entry points (bench/care_ab_adapter.cpp).
struct Library {
  void* (*open)() = nullptr;
  void (*close)(void*) = nullptr;
  int (*solve)(void*, const double*, const double*, const double*, const double*, double*,
               int*) = nullptr;
};

template <class F>
void Bind(void* handle, const char* name, F* f, const std::string& path) {
  void* symbol = dlsym(handle, name);
  if (symbol == nullptr) {
    std::fprintf(stderr, "care_ab: %s has no %s\n", path.c_str(), name);
    std::exit(2);
  }
  *f = reinterpret_cast<F>(symbol);
}

Library Load(const std::string& path) {
  // RTLD_LOCAL: the two builds' symbols (hidden anyway) never resolve to one another.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    std::fprintf(stderr, "care_ab: cannot load %s: %s\n", path.c_str(), dlerror());
    std::exit(2);
  }
  Library lib;
  Bind(handle, "testbed_care_ab_open", &lib.open, path);
  Bind(handle, "testbed_care_ab_close", &lib.close, path);
  Bind(handle, "testbed_care_ab_solve", &lib.solve, path);
  return lib;
}

struct Answer {
  Mat5 P;
  int status = 0, iterations = 0;
};

// One library's sequence.
class Run {
 public:
  Run(const Library& lib, const SdreProblems& s) : lib_(lib), s_(s), sequence_(lib.open()) {}
  ~Run() { lib_.close(sequence_); }
  Run(const Run&) = delete;
  Run& operator=(const Run&) = delete;

  Answer Solve(size_t k) {
    Answer a;
    const SdreProblem& p = s_.problems[k];
    a.status = lib_.solve(sequence_, p.A.data(), s_.B.data(), p.Q.data(), s_.R.data(),
                          a.P.data(), &a.iterations);
    return a;
  }
  double TimedSolve(size_t k) {
    return OnceNs([&] { g_sink = Solve(k).P(0, 0); });
  }

 private:
  const Library& lib_;
  const SdreProblems& s_;
  void* sequence_;
};

// Whether both give the same answers along the sequence, and how accurate they are.
void CompareAnswers(const Library& a, const Library& b, const SdreProblems& s) {
  Run ra(a, s), rb(b, s);
  double diff = 0, worst_a = 0, worst_b = 0;
  long iterations_a = 0, iterations_b = 0;
  int failures_a = 0, failures_b = 0;
  for (size_t k = 0; k < s.problems.size(); ++k) {
    const Answer x = ra.Solve(k), y = rb.Solve(k);
    failures_a += x.status != 0;
    failures_b += y.status != 0;
    iterations_a += x.iterations;
    iterations_b += y.iterations;
    if (x.status != 0 || y.status != 0) continue;
    diff = std::max(diff, (x.P - y.P).norm() / x.P.norm());
    worst_a = std::max(worst_a, Residual(s, s.problems[k], x.P));
    worst_b = std::max(worst_b, Residual(s, s.problems[k], y.P));
  }
  const double n = static_cast<double>(s.problems.size());
  std::printf("answers on %zu problems: max |P_a - P_b|/|P_a| %.2e, worst residual a %.2e "
              "b %.2e, failures a %d b %d, mean iterations a %.3f b %.3f\n",
              s.problems.size(), diff, worst_a, worst_b, failures_a, failures_b,
              static_cast<double>(iterations_a) / n, static_cast<double>(iterations_b) / n);
}

// Per-problem times of one round: ta[k], tb[k] for k ≥ 1 (problem 0 is the cold start),
// and which of the two went first at k.
struct Round {
  std::vector<double> ta, tb;
  std::vector<bool> a_first;
};

Round TimeRound(const Library& a, const Library& b, const SdreProblems& s, int round) {
  // Which sequence is allocated first alternates too, so that the heap addresses of the
  // two warm starts (and their cache sets) swap between rounds.
  std::optional<Run> ra, rb;
  if (round % 2 == 0) {
    ra.emplace(a, s);
    rb.emplace(b, s);
  } else {
    rb.emplace(b, s);
    ra.emplace(a, s);
  }
  ra->Solve(0);
  rb->Solve(0);
  Round r;
  for (size_t k = 1; k < s.problems.size(); ++k) {
    const bool a_first = (k + static_cast<size_t>(round)) % 2 == 0;
    double ta, tb;
    if (a_first) {
      ta = ra->TimedSolve(k);
      tb = rb->TimedSolve(k);
    } else {
      tb = rb->TimedSolve(k);
      ta = ra->TimedSolve(k);
    }
    r.ta.push_back(ta);
    r.tb.push_back(tb);
    r.a_first.push_back(a_first);
  }
  return r;
}

// Median over problems of b's time over a's, each problem's times being its medians over
// the rounds in which the given one went first (either order when `order` is -1).
double MedianRatio(const std::vector<Round>& rounds, int order) {
  const size_t n = rounds[0].ta.size();
  std::vector<double> ratios;
  for (size_t k = 0; k < n; ++k) {
    std::vector<double> ta, tb;
    for (const Round& r : rounds) {
      if (order >= 0 && r.a_first[k] != (order == 1)) continue;
      ta.push_back(r.ta[k]);
      tb.push_back(r.tb[k]);
    }
    if (!ta.empty()) ratios.push_back(Median(tb) / Median(ta));
  }
  return Median(ratios);
}

double MedianTime(const std::vector<Round>& rounds, bool of_a) {
  std::vector<double> per_problem;
  for (size_t k = 0; k < rounds[0].ta.size(); ++k) {
    std::vector<double> t;
    for (const Round& r : rounds) t.push_back(of_a ? r.ta[k] : r.tb[k]);
    per_problem.push_back(Median(t));
  }
  return Median(per_problem);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: care_ab LIB_A LIB_B [ROUNDS >= 2]\n"
                         "  (tools/care_ab.sh builds the libraries from two source trees)\n");
    return 2;
  }
  const int rounds = argc > 3 ? std::atoi(argv[3]) : 200;
  if (rounds < 2) {
    std::fprintf(stderr, "care_ab: ROUNDS must be at least 2, got '%s'\n", argv[3]);
    return 2;
  }
  const Library a = Load(argv[1]), b = Load(argv[2]);
  const SdreProblems& s = PaperRun();
  CompareAnswers(a, b, s);
  std::vector<Round> all;
  for (int r = 0; r < rounds; ++r) {
    all.push_back(TimeRound(a, b, s, r));
    const std::vector<Round> one{all.back()};
    std::printf("round %d: median a %.1f ns, b %.1f ns, b/a %.4f\n", r, MedianTime(one, true),
                MedianTime(one, false), MedianRatio(one, -1));
  }
  const double a_first = MedianRatio(all, 1), b_first = MedianRatio(all, 0);
  std::printf("median a %.1f ns, b %.1f ns (per problem over %d rounds)\n",
              MedianTime(all, true), MedianTime(all, false), rounds);
  std::printf("b/a %.4f (a first %.4f, b first %.4f)\n", std::sqrt(a_first * b_first), a_first,
              b_first);
  return 0;
}
