// One version of the Riccati solver behind a C interface, so that tools/care_ab.sh can
// build two versions (two source trees) as shared libraries and bench/care_ab can load
// both into one process. Compiled against the version's own math/care_solver.h; it calls
// the sequence API as that version's SDRE controller does: in place (one warm start), or
// with a start and a next warm start swapped after each good solve (older versions).
#include "math/care_solver.h"

namespace {

namespace tmath = testbed::math;
using Mat5 = Eigen::Matrix<double, 5, 5>;
using Mat52 = Eigen::Matrix<double, 5, 2>;
using Mat2 = Eigen::Matrix<double, 2, 2>;

template <class Warm>
concept InPlace = requires(const Mat5& a, const Mat52& b, const Mat2& r, Warm* w) {
  tmath::SolveCareWarm5x2(a, b, a, r, w, tmath::CareOptions{});
};

// Older versions: a start and a next warm start, swapped after each good solve.
template <class Warm>
struct Sequence {
  Warm warm[2];
  int current = 0;

  tmath::CareResult5x2 Solve(const Mat5& A, const Mat52& B, const Mat5& Q, const Mat2& R) {
    const int next = 1 - current;
    const tmath::CareResult5x2 r =
        tmath::SolveCareWarm5x2(A, B, Q, R, warm[current], &warm[next], tmath::CareOptions{});
    if (r.status == tmath::CareStatus::kOk) current = next;
    return r;
  }
};

template <class Warm>
  requires InPlace<Warm>
struct Sequence<Warm> {
  Warm warm;

  tmath::CareResult5x2 Solve(const Mat5& A, const Mat52& B, const Mat5& Q, const Mat2& R) {
    return tmath::SolveCareWarm5x2(A, B, Q, R, &warm, tmath::CareOptions{});
  }
};

using TheSequence = Sequence<tmath::CareWarmStart5x2>;

}  // namespace

#define TESTBED_CARE_AB_EXPORT extern "C" __attribute__((visibility("default")))

// A new sequence (empty warm start: its first solve is cold).
TESTBED_CARE_AB_EXPORT void* testbed_care_ab_open() { return new TheSequence(); }

TESTBED_CARE_AB_EXPORT void testbed_care_ab_close(void* sequence) {
  delete static_cast<TheSequence*>(sequence);
}

// The sequence's next solve. A, Q: 5×5, B: 5×2, R: 2×2, column-major; P receives the
// answer (25 doubles). Returns the status as an int (0 = ok) and the iterations.
TESTBED_CARE_AB_EXPORT int testbed_care_ab_solve(void* sequence, const double* A,
                                                 const double* B, const double* Q,
                                                 const double* R, double* P, int* iterations) {
  const tmath::CareResult5x2 r = static_cast<TheSequence*>(sequence)->Solve(
      Eigen::Map<const Mat5>(A), Eigen::Map<const Mat52>(B), Eigen::Map<const Mat5>(Q),
      Eigen::Map<const Mat2>(R));
  Eigen::Map<Mat5> answer(P);
  answer = r.P;
  *iterations = r.iterations;
  return static_cast<int>(r.status);
}
