#include <ringtire/detail/sparse_lu.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include <umfpack.h>

namespace ringtire {
namespace {
// The ring's pattern is structurally symmetric (central differences, symmetric wheel coupling):
// UMFPACK's symmetric strategy (AMD on A + A^T, diagonal pivots preferred) keeps the fill small.
void set_controls(double control[UMFPACK_CONTROL]) {
  umfpack_zi_defaults(control);
  control[UMFPACK_STRATEGY] = UMFPACK_STRATEGY_SYMMETRIC;
}
}  // namespace

const char* to_string(FactorStatus s) {
  switch (s) {
    case FactorStatus::ok: return "ok";
    case FactorStatus::singular: return "singular";
    case FactorStatus::failed: return "failed";
  }
  return "unknown";
}

SparseLu::SparseLu(int n, std::vector<int> col_ptr, std::vector<int> row_idx)
    : n_(n), col_ptr_(std::move(col_ptr)), row_idx_(std::move(row_idx)) {
  const std::size_t nnz = row_idx_.size();
  const std::vector<double> ones(nnz, 1.0), zeros(nnz, 0.0);
  double control[UMFPACK_CONTROL];
  double info[UMFPACK_INFO];
  set_controls(control);
  const int status = umfpack_zi_symbolic(n_, n_, col_ptr_.data(), row_idx_.data(), ones.data(),
                                         zeros.data(), &symbolic_, control, info);
  if (status != UMFPACK_OK) {
    throw std::runtime_error("UMFPACK symbolic analysis failed with status " +
                             std::to_string(status));
  }
  ++symbolic_count_;
}

SparseLu::~SparseLu() { release(); }

SparseLu::SparseLu(SparseLu&& other) noexcept { *this = std::move(other); }

SparseLu& SparseLu::operator=(SparseLu&& other) noexcept {
  if (this != &other) {
    release();
    n_ = other.n_;
    col_ptr_ = std::move(other.col_ptr_);
    row_idx_ = std::move(other.row_idx_);
    re_ = std::move(other.re_);
    im_ = std::move(other.im_);
    symbolic_ = std::exchange(other.symbolic_, nullptr);
    numeric_ = std::exchange(other.numeric_, nullptr);
    rcond_ = other.rcond_;
    symbolic_count_ = other.symbolic_count_;
    numeric_count_ = other.numeric_count_;
  }
  return *this;
}

void SparseLu::release() {
  if (numeric_ != nullptr) umfpack_zi_free_numeric(&numeric_);
  if (symbolic_ != nullptr) umfpack_zi_free_symbolic(&symbolic_);
  numeric_ = nullptr;
  symbolic_ = nullptr;
}

FactorStatus SparseLu::factorize(const std::vector<double>& re, const std::vector<double>& im,
                                 double singular_rcond) {
  if (numeric_ != nullptr) umfpack_zi_free_numeric(&numeric_);
  numeric_ = nullptr;
  re_ = re;
  im_ = im;
  double control[UMFPACK_CONTROL];
  double info[UMFPACK_INFO];
  set_controls(control);
  const int status = umfpack_zi_numeric(col_ptr_.data(), row_idx_.data(), re_.data(), im_.data(),
                                        symbolic_, &numeric_, control, info);
  ++numeric_count_;
  rcond_ = info[UMFPACK_RCOND];
  if (status == UMFPACK_WARNING_singular_matrix) return FactorStatus::singular;
  if (status != UMFPACK_OK) {
    if (numeric_ != nullptr) umfpack_zi_free_numeric(&numeric_);
    numeric_ = nullptr;
    return FactorStatus::failed;
  }
  if (!(rcond_ >= singular_rcond)) return FactorStatus::singular;  // also catches NaN
  return FactorStatus::ok;
}

void SparseLu::solve(const double* b_re, const double* b_im, double* x_re, double* x_im) const {
  double control[UMFPACK_CONTROL];
  double info[UMFPACK_INFO];
  set_controls(control);
  umfpack_zi_solve(UMFPACK_A, col_ptr_.data(), row_idx_.data(), re_.data(), im_.data(), x_re, x_im,
                   b_re, b_im, numeric_, control, info);
}

ScaledDeterminant SparseLu::determinant() const {
  double mx = 0.0, mz = 0.0, ex = 0.0;
  umfpack_zi_get_determinant(&mx, &mz, &ex, numeric_, nullptr);
  return {{mx, mz}, ex};
}

}  // namespace ringtire
