#pragma once
// A complex sparse LU solver for a fixed sparsity pattern (SuiteSparse), the symbolic analysis
// (ordering) done once per pattern and the numeric factorization redone for every new set of
// values, e.g. once per frequency of a sweep. Two backends:
//   klu     (default) KLU: block triangular form and AMD once, a partial-pivoting factorization at
//           the first values, then klu_z_refactor with the same pivot sequence (a full
//           factorization again when the pivots degrade), one step of iterative refinement per
//           solve. On the direct model's ring it is 4x (M = 360) to 200x (M = 5760) faster per
//           frequency than UMFPACK (bench/lu_bench.cc).
//   umfpack UMFPACK with its symmetric strategy and iterative refinement.
//
// The pattern is given in compressed sparse column form (column pointers, row indices, sorted
// within each column). The object owns the UMFPACK handles; it is movable, not copyable, and not
// thread-safe (one per thread, as the per-thread workspace of a sweep).

#include <complex>
#include <cstdint>
#include <vector>

namespace ringtire {

/// Outcome of a numeric factorization. Numeric failure is a value, not an exception.
enum class FactorStatus {
  ok,        ///< factorized; solves are valid
  singular,  ///< the matrix is singular to working precision (e.g. an undamped pole)
  failed,    ///< UMFPACK reported an error (out of memory, invalid matrix)
};
const char* to_string(FactorStatus s);

/// det = mantissa * 10^exponent10 (UMFPACK's scaled form, safe from overflow).
struct ScaledDeterminant {
  std::complex<double> mantissa;
  double exponent10 = 0.0;
};

enum class LuBackend { klu, umfpack };

class SparseLu {
 public:
  /// n x n pattern in CSC form (col_ptr.size() == n + 1). Runs the symbolic analysis on the
  /// pattern (the ordering depends on the pattern only). Throws std::runtime_error if the
  /// library rejects the pattern (a programming error, not a numeric condition).
  SparseLu(int n, std::vector<int> col_ptr, std::vector<int> row_idx,
           LuBackend backend = LuBackend::klu);
  ~SparseLu();
  SparseLu(SparseLu&& other) noexcept;
  SparseLu& operator=(SparseLu&& other) noexcept;
  SparseLu(const SparseLu&) = delete;
  SparseLu& operator=(const SparseLu&) = delete;

  /// Numeric factorization for values in the pattern's order (re, im split). A previous
  /// factorization is released. `singular_rcond`: a factorization whose reciprocal condition
  /// estimate (min |U_ii| / max |U_ii|) is below it is reported as singular.
  FactorStatus factorize(const std::vector<double>& re, const std::vector<double>& im,
                         double singular_rcond);
  /// Solves A x = b with the last successful factorization (with one step of iterative
  /// refinement). b and x have n entries, split into real and imaginary parts.
  void solve(const double* b_re, const double* b_im, double* x_re, double* x_im) const;

  [[nodiscard]] ScaledDeterminant determinant() const;
  [[nodiscard]] double rcond() const { return rcond_; }
  [[nodiscard]] int size() const { return n_; }
  [[nodiscard]] std::int64_t symbolic_count() const { return symbolic_count_; }
  [[nodiscard]] std::int64_t numeric_count() const { return numeric_count_; }
  [[nodiscard]] LuBackend backend() const { return backend_; }

 private:
  void release();
  FactorStatus factorize_klu(double singular_rcond);
  void solve_klu(const double* b_re, const double* b_im, double* x_re, double* x_im) const;
  int n_ = 0;
  std::vector<int> col_ptr_;
  std::vector<int> row_idx_;
  std::vector<double> re_, im_;  // the values of the current factorization (for refinement)
  void* symbolic_ = nullptr;
  void* numeric_ = nullptr;
  double rcond_ = 0.0;
  std::int64_t symbolic_count_ = 0;
  std::int64_t numeric_count_ = 0;
  LuBackend backend_ = LuBackend::klu;
  void* klu_common_ = nullptr;    // klu_common
  bool klu_factored_ = false;     // numeric_ holds a factorization whose pivots can be reused
  double klu_pivot_rcond_ = 0.0;  // rcond of the last full factorization
  mutable std::vector<double> az_, work_, resid_;  // interleaved values, solve scratch
};

}  // namespace ringtire
