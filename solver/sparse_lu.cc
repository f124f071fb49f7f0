#include <ringtire/detail/sparse_lu.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include <klu.h>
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

SparseLu::SparseLu(int n, std::vector<int> col_ptr, std::vector<int> row_idx, LuBackend backend)
    : n_(n), col_ptr_(std::move(col_ptr)), row_idx_(std::move(row_idx)), backend_(backend) {
  const std::size_t nnz = row_idx_.size();
  if (backend_ == LuBackend::klu) {
    auto* common = new klu_common;
    klu_defaults(common);
    klu_common_ = common;
    symbolic_ = klu_analyze(n_, col_ptr_.data(), row_idx_.data(), common);
    if (symbolic_ == nullptr) {
      throw std::runtime_error("KLU symbolic analysis failed with status " +
                               std::to_string(common->status));
    }
    az_.resize(2 * nnz);
    work_.resize(2 * static_cast<std::size_t>(n_));
    resid_.resize(2 * static_cast<std::size_t>(n_));
    ++symbolic_count_;
    return;
  }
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
    backend_ = other.backend_;
    klu_common_ = std::exchange(other.klu_common_, nullptr);
    klu_factored_ = other.klu_factored_;
    klu_pivot_rcond_ = other.klu_pivot_rcond_;
    az_ = std::move(other.az_);
    work_ = std::move(other.work_);
    resid_ = std::move(other.resid_);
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
  if (backend_ == LuBackend::klu) {
    auto* common = static_cast<klu_common*>(klu_common_);
    if (common != nullptr) {
      auto* num = static_cast<klu_numeric*>(numeric_);
      auto* sym = static_cast<klu_symbolic*>(symbolic_);
      if (num != nullptr) klu_z_free_numeric(&num, common);
      if (sym != nullptr) klu_free_symbolic(&sym, common);
      delete common;
    }
    klu_common_ = nullptr;
  } else {
    if (numeric_ != nullptr) umfpack_zi_free_numeric(&numeric_);
    if (symbolic_ != nullptr) umfpack_zi_free_symbolic(&symbolic_);
  }
  numeric_ = nullptr;
  symbolic_ = nullptr;
}

FactorStatus SparseLu::factorize_klu(double singular_rcond) {
  auto* common = static_cast<klu_common*>(klu_common_);
  auto* sym = static_cast<klu_symbolic*>(symbolic_);
  for (std::size_t k = 0; k < re_.size(); ++k) {
    az_[2 * k] = re_[k];
    az_[2 * k + 1] = im_[k];
  }
  ++numeric_count_;
  // The pivot sequence of the last full factorization is reused while it stays sound: a
  // refactorization whose pivots have lost more than a factor 1e3 of that factorization's
  // rcond is redone with partial pivoting.
  bool done = false;
  if (klu_factored_) {
    const int ok = klu_z_refactor(col_ptr_.data(), row_idx_.data(), az_.data(), sym,
                                  static_cast<klu_numeric*>(numeric_), common);
    done = ok == 1 && klu_z_rcond(sym, static_cast<klu_numeric*>(numeric_), common) == 1 &&
           common->rcond >= 1e-3 * klu_pivot_rcond_;
  }
  if (!done) {
    auto* num = static_cast<klu_numeric*>(numeric_);
    if (num != nullptr) klu_z_free_numeric(&num, common);
    numeric_ = klu_z_factor(col_ptr_.data(), row_idx_.data(), az_.data(), sym, common);
    klu_factored_ = numeric_ != nullptr;
    if (numeric_ == nullptr) {
      rcond_ = 0.0;
      return common->status == KLU_SINGULAR ? FactorStatus::singular : FactorStatus::failed;
    }
    klu_z_rcond(sym, static_cast<klu_numeric*>(numeric_), common);
    klu_pivot_rcond_ = common->rcond;
  }
  rcond_ = common->rcond;  // min |U_ii| / max |U_ii|, as UMFPACK's estimate
  if (!(rcond_ >= singular_rcond)) return FactorStatus::singular;  // also catches NaN
  return FactorStatus::ok;
}

void SparseLu::solve_klu(const double* b_re, const double* b_im, double* x_re, double* x_im) const {
  auto* common = static_cast<klu_common*>(klu_common_);
  auto* sym = static_cast<klu_symbolic*>(symbolic_);
  auto* num = static_cast<klu_numeric*>(numeric_);
  const auto n = static_cast<std::size_t>(n_);
  for (std::size_t i = 0; i < n; ++i) {
    work_[2 * i] = b_re[i];
    work_[2 * i + 1] = b_im[i];
  }
  klu_z_solve(sym, num, n_, 1, work_.data(), common);
  // one step of iterative refinement: r = b - A x, x += A \ r
  for (std::size_t i = 0; i < n; ++i) {
    resid_[2 * i] = b_re[i];
    resid_[2 * i + 1] = b_im[i];
  }
  for (std::size_t c = 0; c < n; ++c) {
    const double xr = work_[2 * c], xi = work_[2 * c + 1];
    for (int k = col_ptr_[c]; k < col_ptr_[c + 1]; ++k) {
      const auto r = static_cast<std::size_t>(row_idx_[static_cast<std::size_t>(k)]);
      const double ar = az_[2 * static_cast<std::size_t>(k)];
      const double ai = az_[2 * static_cast<std::size_t>(k) + 1];
      resid_[2 * r] -= ar * xr - ai * xi;
      resid_[2 * r + 1] -= ar * xi + ai * xr;
    }
  }
  klu_z_solve(sym, num, n_, 1, resid_.data(), common);
  for (std::size_t i = 0; i < n; ++i) {
    x_re[i] = work_[2 * i] + resid_[2 * i];
    x_im[i] = work_[2 * i + 1] + resid_[2 * i + 1];
  }
}

FactorStatus SparseLu::factorize(const std::vector<double>& re, const std::vector<double>& im,
                                 double singular_rcond) {
  re_ = re;
  im_ = im;
  if (backend_ == LuBackend::klu) return factorize_klu(singular_rcond);
  if (numeric_ != nullptr) umfpack_zi_free_numeric(&numeric_);
  numeric_ = nullptr;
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
  if (backend_ == LuBackend::klu) {
    solve_klu(b_re, b_im, x_re, x_im);
    return;
  }
  double control[UMFPACK_CONTROL];
  double info[UMFPACK_INFO];
  set_controls(control);
  umfpack_zi_solve(UMFPACK_A, col_ptr_.data(), row_idx_.data(), re_.data(), im_.data(), x_re, x_im,
                   b_re, b_im, numeric_, control, info);
}

namespace {
/// The sign of a permutation (its parity from the cycle decomposition).
double permutation_sign(const int* perm, int n) {
  std::vector<char> seen(static_cast<std::size_t>(n), 0);
  double sign = 1.0;
  for (int i = 0; i < n; ++i) {
    if (seen[static_cast<std::size_t>(i)]) continue;
    int length = 0;
    for (int j = i; !seen[static_cast<std::size_t>(j)]; j = perm[j]) {
      seen[static_cast<std::size_t>(j)] = 1;
      ++length;
    }
    if (length % 2 == 0) sign = -sign;
  }
  return sign;
}
/// m 10^e kept with 1 <= |m| < 10.
void normalize(std::complex<double>& m, double& e) {
  const double a = std::abs(m);
  if (a == 0.0 || !std::isfinite(a)) return;
  const double shift = std::floor(std::log10(a));
  m /= std::pow(10.0, shift);
  e += shift;
}
}  // namespace

ScaledDeterminant SparseLu::determinant() const {
  if (backend_ == LuBackend::klu) {
    // P (R \ A) Q = L U with unit L: det A = prod(Rs) sign(P) sign(Q) prod(diag U)
    const auto* num = static_cast<const klu_numeric*>(numeric_);
    const auto* sym = static_cast<const klu_symbolic*>(symbolic_);
    const auto* udiag = static_cast<const double*>(num->Udiag);
    std::complex<double> m = permutation_sign(num->Pnum, n_) * permutation_sign(sym->Q, n_);
    double e = 0.0;
    for (int i = 0; i < n_; ++i) {
      const auto k = static_cast<std::size_t>(i);
      m *= std::complex<double>(udiag[2 * k], udiag[2 * k + 1]);
      if (num->Rs != nullptr) m *= num->Rs[k];
      if (i % 16 == 15) normalize(m, e);
    }
    normalize(m, e);
    return {m, e};
  }
  double mx = 0.0, mz = 0.0, ex = 0.0;
  umfpack_zi_get_determinant(&mx, &mz, &ex, numeric_, nullptr);
  return {{mx, mz}, ex};
}

}  // namespace ringtire
