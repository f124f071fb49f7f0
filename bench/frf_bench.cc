// Throughput of the transfer functions (Ch. 6) and the Case I/II/III syntheses (Ch. 7).
//
//   build/bench/frf_bench            N = 100, 1000 frequencies 1-500 Hz, bohm, Omega = 100 rad/s
//
// Prints frequency points per second on one core for all 13 H functions plus all 8 case
// functions, for the model (precomputed coefficients, closed-form T_mn, tail correction) and for
// two baselines measured in the same run: a straightforward scalar loop that recomputes the
// coefficients and uses std::complex arithmetic at every frequency, and the literal assembly sum
// T_dn T_mn T_fn with dense inverses (Eq. 6.10). The ratios are the figures of merit.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "solver/ring_coefficients.h"
#include <ringtire/frf_functions.h>
#include <ringtire/synthesis.h>
#include <ringtire/transfer.h>

namespace {

using namespace ringtire;
using Clock = std::chrono::steady_clock;

// The straightforward scalar implementation of Eq. (6.13) with Eq. (4.9) damping: coefficients
// recomputed per frequency, std::complex arithmetic, no tail.
Matrix5c scalar_h(const TireParams& p, double Omega, int N, double w) {
  const double piR = std::numbers::pi * p.R;
  const cdouble s{0.0, w};
  const auto wm = wheel_modal(p, Frame::nonrotating, Omega);
  auto damper = [&](double m, double k) { return 2.0 * p.lambda * std::sqrt(m * k); };
  const auto c0 = inextensible_modal(p, PressureTerm::follower, Frame::nonrotating, 0, Omega);
  const cdouble d0 = c0.m * s * s + damper(c0.m, c0.k) * s + c0.k;
  const cdouble dr = wm.m_r * s * s + damper(wm.m_r, wm.k_r) * s + wm.k_r;
  const cdouble det0 = d0 * dr - wm.k_0r * wm.k_0r;
  const auto c1 = inextensible_modal(p, PressureTerm::follower, Frame::nonrotating, 1, Omega);
  const cdouble d1 = c1.m * s * s + damper(c1.m, c1.k) * s + c1.k;
  const cdouble da = wm.m_a * s * s + damper(wm.m_a, wm.k_a) * s + wm.k_a;
  const cdouble det1 = d1 * da - wm.k_12 * wm.k_12;
  cdouble s11 = da / det1, s12 = 0.0, s22 = da / det1;
  for (int n = 2; n <= N; ++n) {
    const auto c = inextensible_modal(p, PressureTerm::follower, Frame::nonrotating, n, Omega);
    const cdouble d = c.m * s * s + damper(c.m, c.k) * s + c.k;
    const cdouble den = d * d + c.g * c.g * s * s;
    const cdouble t11 = d / den, t12 = -c.g * s / den;
    s11 += t11;
    s12 += static_cast<double>(n) * t12;
    s22 += static_cast<double>(n * n) * t11;
  }
  Matrix5c H = Matrix5c::Zero();
  const cdouble t14 = wm.k_12 / det1 / piR;
  H(0, 0) = (0.5 * dr / det0 + s11) / piR;
  H(0, 1) = -s12 / piR;
  H(1, 0) = s12 / piR;
  H(1, 1) = s22 / piR;
  H(0, 2) = H(2, 0) = -wm.k_0r / det0 / (2.0 * piR);
  H(2, 2) = d0 / det0 / (2.0 * piR);
  H(0, 3) = H(3, 0) = t14;
  H(1, 4) = H(4, 1) = -t14;
  H(3, 3) = H(4, 4) = d1 / det1 / piR;
  return H;
}

template <class F>
double seconds(F&& f) {
  const auto t0 = Clock::now();
  f();
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

int main() {
  const TireParams p = preset("bohm");
  FrfOptions o;
  o.Omega_rad_s = 100.0;
  o.modes = 100;
  std::vector<double> grid;
  for (int i = 0; i < 1000; ++i)
    grid.push_back(2.0 * std::numbers::pi * std::pow(500.0, i / 999.0));
  std::vector<const FunctionInfo*> fns;
  for (const auto& f : function_table()) {
    if (f.kind == FunctionKind::free_h || f.kind == FunctionKind::case_fn) fns.push_back(&f);
  }
  std::vector<cdouble> out(fns.size());
  double sink = 0.0;
  const int reps = 20;

  const double t_build = seconds([&] {
                           for (int r = 0; r < reps; ++r) {
                             const FrfModel model(p, o);
                             sink += model.coefficients().tail_.s22[0].real();
                           }
                         }) /
                         reps;
  const FrfModel model(p, o);  // built once per parameter set
  FrfWorkspace ws(model);
  const double t_model = seconds([&] {
    for (int r = 0; r < reps; ++r) {
      for (const double w : grid) {
        evaluate_named(model, ws, w, fns, Quantity::receptance, out);
        sink += out[5].real();
      }
    }
  });
  const double t_scalar = seconds([&] {
    for (int r = 0; r < reps; ++r) {
      for (const double w : grid) {
        const Matrix5c H = scalar_h(p, o.Omega_rad_s, o.modes, w);
        const auto c = case_functions_closed_form(H);
        sink += H(1, 1).real() + c.Hg1.real();
      }
    }
  });
  const int reps_assembly = 2;
  FrfOptions oa = o;
  oa.tail = false;
  const double t_assembly = seconds([&] {
    for (int r = 0; r < reps_assembly; ++r) {
      for (const double w : grid) {
        const auto T = transfer_by_assembly(p, oa, w);
        const auto c = case_functions_generic(T.T);
        sink += T.T(1, 1).real() + c.Hg1.real();
      }
    }
  });
  FrfOptions oe = o;
  oe.ring = RingType::extensible;
  const FrfModel model_e(p, oe);
  FrfWorkspace ws_e(model_e);
  const double t_ext = seconds([&] {
    for (int r = 0; r < reps / 4; ++r) {
      for (const double w : grid) {
        evaluate_named(model_e, ws_e, w, fns, Quantity::receptance, out);
        sink += out[5].real();
      }
    }
  });
  const double pts = static_cast<double>(grid.size());
  const double r_model = reps * pts / t_model;
  const double r_scalar = reps * pts / t_scalar;
  const double r_assembly = reps_assembly * pts / t_assembly;
  const double r_ext = (reps / 4) * pts / t_ext;
  std::printf(
      "frf_bench: bohm, Omega = 100 rad/s, N = 100, %zu frequencies 1-500 Hz, %zu functions "
      "(13 H + 8 case) per point, one core\n",
      grid.size(), fns.size());
  std::printf("  model (precomputed, closed-form T_mn, tail) : %10.0f points/s\n", r_model);
  std::printf("  straightforward scalar loop (no tail)        : %10.0f points/s   ratio %.1f\n",
              r_scalar, r_model / r_scalar);
  std::printf("  assembly T_dn T_mn T_fn, dense inverses      : %10.0f points/s   ratio %.1f\n",
              r_assembly, r_model / r_assembly);
  std::printf(
      "  extensible ring model (n = -N..N)            : %10.0f points/s   ratio %.2f to "
      "the in-extensible model\n",
      r_ext, r_ext / r_model);
  std::printf(
      "  model construction (coefficients + tail sums to n = %d): %.2f ms, i.e. %.0f "
      "frequency points\n",
      kTailOrders, 1e3 * t_build, t_build * r_model);
  std::printf("  (checksum %.3e)\n", sink);
  return 0;
}
