// Benchmark (not a test): the direct solver's sparse factorization and solve per frequency, the
// two backends of solver/sparse_lu.cc: UMFPACK (symbolic analysis once, numeric factorization
// per frequency, a solve with iterative refinement) against KLU, the default (analysis once, a
// full factorization at the first frequency, klu_z_refactor with the same pivot sequence at the
// others, a solve with one step of refinement), on the free
// system A(omega) = A0 + omega A1 + omega^2 A2 of the direct model (bohm, Omega = 100 rad/s) at
// M = 360, 1440, 5760 grid points, 200 frequencies 50..950 rad/s. Prints the time per frequency
// of each, their ratio, the largest relative difference of the two solutions and each one's
// residual |A x - b| / (|A| |x|).
//
//   lu_bench
#include <algorithm>
#include <chrono>
#include <complex>
#include <cstdio>
#include <memory>
#include <vector>

#include <ringtire/detail/sparse_lu.h>
#include <ringtire/direct.h>

using namespace ringtire;
using cd = std::complex<double>;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main() {
  TireParams p = preset("bohm");
  std::vector<double> omegas;
  for (int k = 0; k < 200; ++k) omegas.push_back(50.0 + 4.5 * k + 0.123);
  std::printf(
      "direct solver, free system, bohm, Omega = 100 rad/s, %zu frequencies 50..950 rad/s\n"
      "%8s %8s %14s %14s %10s %12s\n",
      omegas.size(), "M", "unknowns", "UMFPACK [ms]", "KLU [ms]", "UMF/KLU", "max rel diff");
  for (int M : {360, 1440, 5760}) {
    DirectOptions opt;
    opt.grid = M;
    opt.Omega_rad_s = 100.0;
    const DirectModel model(p, opt);
    const int n = model.dofs().size();
    std::vector<int> cp(model.col_ptr.begin(), model.col_ptr.end());
    std::vector<int> ri(model.row_idx.begin(), model.row_idx.end());
    const std::size_t nnz = ri.size();
    std::vector<double> re(nnz), im(nnz), az(2 * nnz);
    // right-hand side: a unit radial force at node 0
    std::vector<double> b_re(static_cast<std::size_t>(n), 0.0), b_im(b_re);
    b_re[static_cast<std::size_t>(model.dofs().w(0))] = 1.0;
    std::vector<double> x_re(b_re.size()), x_im(b_re.size());
    std::vector<std::vector<cd>> x_umf(omegas.size(), std::vector<cd>(b_re.size()));
    auto fill = [&](double w) {
      for (std::size_t k = 0; k < nnz; ++k) {
        const cd v = model.a0[k] + w * model.a1[k] + w * w * model.a2[k];
        re[k] = v.real();
        im[k] = v.imag();
        az[2 * k] = v.real();
        az[2 * k + 1] = v.imag();
      }
    };
    // each backend of SparseLu as the direct solver runs it: best of three passes
    auto run = [&](LuBackend backend, std::vector<std::vector<cd>>& x) {
      double best = 1e30;
      for (int rep = 0; rep < 3; ++rep) {
        SparseLu lu(n, cp, ri, backend);
        const auto t0 = std::chrono::steady_clock::now();
        for (std::size_t i = 0; i < omegas.size(); ++i) {
          fill(omegas[i]);
          lu.factorize(re, im, 1e-14);
          lu.solve(b_re.data(), b_im.data(), x_re.data(), x_im.data());
          for (std::size_t j = 0; j < x_re.size(); ++j) x[i][j] = {x_re[j], x_im[j]};
        }
        best = std::min(best, seconds_since(t0) / static_cast<double>(omegas.size()));
      }
      return best;
    };
    std::vector<std::vector<cd>> x_klu = x_umf;
    const double t_umf = run(LuBackend::umfpack, x_umf);
    const double t_klu = run(LuBackend::klu, x_klu);
    // residual |A x - b|_inf / (|A|_inf |x|_inf) of a solution at omega
    auto residual = [&](double w, const std::vector<cd>& x) {
      fill(w);
      std::vector<cd> r(x.size(), 0.0);
      std::vector<double> row_norm(x.size(), 0.0);
      for (int c = 0; c < n; ++c) {
        for (int k = cp[static_cast<std::size_t>(c)]; k < cp[static_cast<std::size_t>(c) + 1];
             ++k) {
          const auto row = static_cast<std::size_t>(ri[static_cast<std::size_t>(k)]);
          const cd a(re[static_cast<std::size_t>(k)], im[static_cast<std::size_t>(k)]);
          r[row] += a * x[static_cast<std::size_t>(c)];
          row_norm[row] += std::abs(a);
        }
      }
      double rmax = 0.0, anorm = 0.0, xmax = 0.0;
      for (std::size_t j = 0; j < x.size(); ++j) {
        rmax = std::max(rmax, std::abs(r[j] - cd(b_re[j], b_im[j])));
        anorm = std::max(anorm, row_norm[j]);
        xmax = std::max(xmax, std::abs(x[j]));
      }
      return rmax / (anorm * xmax);
    };
    double res_umf = 0.0, res_klu = 0.0, worst = 0.0;
    for (std::size_t i = 0; i < omegas.size(); ++i) {
      double d = 0.0, size = 0.0;
      for (std::size_t j = 0; j < b_re.size(); ++j) {
        d = std::max(d, std::abs(x_klu[i][j] - x_umf[i][j]));
        size = std::max(size, std::abs(x_umf[i][j]));
      }
      worst = std::max(worst, d / size);
      if (i % 20 == 0) {
        res_umf = std::max(res_umf, residual(omegas[i], x_umf[i]));
        res_klu = std::max(res_klu, residual(omegas[i], x_klu[i]));
      }
    }
    std::printf("%8d %8d %14.3f %14.3f %10.2f %12.2e  residual UMFPACK %.1e KLU %.1e\n", M, n,
                1e3 * t_umf, 1e3 * t_klu, t_umf / t_klu, worst, res_umf, res_klu);
  }
  return 0;
}
