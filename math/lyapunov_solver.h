// Solver for the symmetric Lyapunov equation MᵀX + XM = C (n×n, n ≤ ~12) as the
// n(n+1)/2 linear system of its symmetric Kronecker form, by Gaussian elimination with
// partial pivoting, for a sequence of M whose "fixed" rows stay the same (Newton's steps).
//
// For n ≤ 12 the elimination is cheaper than Bartels–Stewart (no Schur decomposition).
// Newton's method on the Riccati equation solves one of these per step with M = A − BK:
// the rows of M where B is zero are rows of A. The unknowns X(i, j) with i and j both
// such fixed rows have operator columns made of A alone, so the first elimination steps
// (those columns, ordered first) choose the same pivots and multipliers in every step:
// they are done once (the first Solve after Reset) and replayed on the other ("free")
// columns. It is the same elimination as on the whole matrix, the unknowns in another
// order. For the SDRE pair (B = [0; I₂]) 6 of the 15 columns are fixed, which leaves a
// 9×9 elimination per step. Fixed n: all storage inside the object, trivially copyable.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <type_traits>
#include <vector>

namespace testbed::math {

template <int N>
class LyapunovSolver {
 public:
  static constexpr int kV = N == Eigen::Dynamic ? Eigen::Dynamic : N * (N + 1) / 2;  // unknowns
  using MatN = Eigen::Matrix<double, N, N>;
  using RowMask = Eigen::Matrix<bool, N, 1>;

  LyapunovSolver() = default;  // unusable until Reset
  LyapunovSolver(int n, const RowMask& fixed) { Reset(n, fixed); }

  // Starts a new sequence: n×n, fixed(i) when row i of M is the same in every Solve (the
  // caller's promise). Keeps the storage: a fixed-size solver reset writes no array.
  void Reset(int n, const RowMask& fixed);

  // False when the operator is singular to working precision (M has eigenvalues with
  // λᵢ + λⱼ ≈ 0) or the data are not finite. The first call also prepares the fixed part.
  bool Solve(const MatN& M, const MatN& C, MatN* X);

  // The same operator as the last successful Solve, a new right-hand side: only the
  // recorded elimination is applied to C, then back substitution (a chord step's solve).
  // Leaves the factorisation untouched, so a later solve may use it too.
  bool SolveAgain(const MatN& C, MatN* X) const;

  bool factored() const { return factored_; }  // SolveAgain may run

  // Whether `other` is a solver of the same equation shape (n and fixed rows), so that its
  // factorisation may stand in for this one's in a chord step.
  bool SameShape(const LyapunovSolver& other) const {
    if constexpr (N == Eigen::Dynamic) return false;  // layouts are per object there
    return layout_ != nullptr && layout_ == other.layout_;
  }

 private:
  // Two doubles that the compiler keeps in one SSE register: the row updates of the
  // elimination go through whole, 16-byte aligned pairs (a scalar version is ~1.5×
  // slower; loads that span two recent 8-byte stores also defeat store-to-load
  // forwarding, so only assembly and back substitution touch single lanes).
#if defined(__GNUC__) || defined(__clang__)
  typedef double Pair __attribute__((vector_size(16)));
#else
  struct Pair {
    double v[2];
    double& operator[](int i) { return v[i]; }
    double operator[](int i) const { return v[i]; }
    Pair& operator-=(const Pair& o) { v[0] -= o.v[0]; v[1] -= o.v[1]; return *this; }
    friend Pair operator*(const Pair& a, const Pair& b) {
      return Pair{a.v[0] * b.v[0], a.v[1] * b.v[1]};
    }
  };
#endif

  struct Term { int dest, source; };                     // dest += M.data()[source]
  struct Multiplier { int row, pivot; double factor; };  // blocks: row −= factor · pivot

  // Where every coefficient of the operator goes; depends on n and the mask only. Block e
  // is equation (k, l) in packed order; its fixed columns are fixed_[e·nz + c], its free
  // columns and right-hand side (column v) the doubles of free_ from e·2·free_pairs.
  struct Layout {
    int n = 0, v = 0, nz = 0, free_pairs = 0;
    Eigen::Matrix<int, N, N> column;  // unknown X(i, j) → column
    std::vector<Term> fixed_terms;    // from fixed rows of M into fixed columns
    std::vector<Term> base_terms;     // from fixed rows of M into free columns
    std::vector<Term> varying_terms;  // from the other rows of M (free columns)
    std::vector<Term> rhs_terms;      // C(k, l) into column v, block e's at [e]
  };

  static Layout MakeLayout(int n, const RowMask& fixed);
  static const Layout& CachedLayout(const RowMask& fixed);
  const Layout& layout() const;

  // The SDRE pair's shape (n = 5, three rows of B zero): its kernels are instantiated with
  // these sizes as constants, so that the compiler unrolls their short loops.
  static constexpr int kSdreV = 15, kSdreNz = 6, kSdreFreePairs = 5;
  bool IsSdreShape() const;

  // The kernels take the sizes as template constants when V > 0, else from the layout.
  template <int V, int NZ, int FP>
  bool SolveShaped(const MatN& M, const MatN& C, MatN* X);
  template <int V, int NZ, int FP>
  void Prepare(const MatN& M);
  template <int V, int NZ>
  void EliminateFixed();
  template <int V, int NZ, int FP>
  void Assemble(const MatN& M, const MatN& C);
  template <int V, int NZ, int FP>
  bool EliminateFree(double tiny);
  template <int V, int NZ, int FP>
  bool BackSubstitute(const double* rhs, int rhs_stride, MatN* X) const;

  template <class Container>
  static void Resize(Container* c, size_t size) {
    if constexpr (kV == Eigen::Dynamic) c->resize(size);
  }
  double* FreeDoubles() { return reinterpret_cast<double*>(free_.data()); }
  const double* FreeDoubles() const { return reinterpret_cast<const double*>(free_.data()); }

  static constexpr size_t kFixedV = kV == Eigen::Dynamic ? 1 : kV;
  template <class T, size_t Fixed>
  using Storage = std::conditional_t<kV == Eigen::Dynamic, std::vector<T>,
                                     std::array<T, (kV == Eigen::Dynamic ? 1 : Fixed)>>;

  const Layout* layout_ = nullptr;  // fixed n: a per-process table (CachedLayout)
  std::conditional_t<N == Eigen::Dynamic, Layout, char> own_layout_{};
  bool prepared_ = false;
  bool factored_ = false;       // the last Solve succeeded: SolveAgain may run
  double min_fixed_pivot_ = 0;  // smallest |pivot| of the prepared steps
  int replay_count_ = 0, free_replay_count_ = 0;
  // Left uninitialised (written before read): zero-filling them per solve costs more than
  // a step of the elimination.
  Storage<double, kFixedV * kFixedV> fixed_;                // fixed columns, per block
  Storage<Pair, kFixedV*((kFixedV + 2) / 2)> free_, base_;  // free columns and rhs
  Storage<int, kFixedV> perm_, prepared_perm_;              // position → block
  Storage<double, kFixedV> inverse_pivot_;
  Storage<Multiplier, kFixedV * kFixedV> replay_, free_replay_;
};

extern template class LyapunovSolver<5>;
extern template class LyapunovSolver<Eigen::Dynamic>;

}  // namespace testbed::math
