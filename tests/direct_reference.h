#pragma once
// Independent references for the direct solver's tests: the EXACT Fourier solution of the
// extensible ring, Eqs. (2.23) with the wheel, per harmonic e^{j n phi} in the non-rotating frame
// (rotating-frame frequency omega + n Omega, Eq. 3.24), with the same physical damping as the direct
// solver. It shares nothing with the finite differences but the equations of the thesis and the
// per-order stiffness of Eq. (3.3) (solver/ring_coefficients.h). The constrained functions are
// obtained from its free H by the receptance synthesis of Section 7.4 (Eqs. 7.13-7.19).

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include <ringtire/direct.h>
#include "solver/ring_coefficients.h"

namespace ringtire::test {

using cd = std::complex<double>;
using H5 = std::array<std::array<cd, 5>, 5>;

/// The ring's 2x2 operator of harmonic n at space-fixed frequency omega, without the foundation
/// (which couples to the wheel and is added separately).
/// The bohm tire with R, rhoA, m, Ir, EI, EA, kw, kv, p0 each scaled by a factor drawn uniformly
/// from [0.7, 1.4] with the given seed: a reproducible "random parameter set".
inline TireParams random_tire(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> f(0.7, 1.4);
  TireParams p = preset("bohm");
  for (double* v : {&p.R, &p.rhoA, &p.m, &p.Ir, &p.EI, &p.EA, &p.kw, &p.kv, &p.p0}) *v *= f(rng);
  return p;
}

inline Eigen::Matrix2cd ring_operator(const TireParams& p, PressureTerm pressure, double Omega,
                                      const DirectDamping& dmp, int n, double omega) {
  const ExtensibleStiffness k = extensible_stiffness(p, pressure, n, Omega);  // Eq. (3.3)
  const double wn = omega + n * Omega;  // rotating-frame frequency of the harmonic
  const cd j{0.0, 1.0};
  const double nn = n;
  const double a = p.EI / std::pow(p.R, 4), e = p.EA / (p.R * p.R);
  Eigen::Matrix2cd Z;
  // Eq. (3.11): -w^2 M + j w G + K, G = [[0, -2 rhoA Omega], [2 rhoA Omega, 0]]
  Z << k.k11 - p.kw - wn * wn * p.rhoA, j * k.k12 + j * wn * (-2.0 * p.rhoA * Omega),
      -j * k.k12 + j * wn * (2.0 * p.rhoA * Omega), k.k22 - p.kv - wn * wn * p.rhoA;
  // Kelvin-Voigt ring damping on the elastic part of (3.3)
  Eigen::Matrix2cd E;
  E << a * nn * nn * nn * nn + e, j * (a * nn * nn * nn + e * nn), -j * (a * nn * nn * nn + e * nn),
      (a + e) * nn * nn;
  Z += j * wn * dmp.beta * E;
  return Z;
}

/// Free transfer matrix H of Eq. (6.12) (rows V, W, Theta_r, X, Z; columns P_v, P_w, T, F_x, F_z)
/// at the contact point phi0 = -90 degrees, from harmonics |n| <= N plus the n^-2 tail.
inline H5 fourier_H(const TireParams& p, PressureTerm pressure, double Omega,
                    const DirectDamping& dmp, double omega, int N) {
  const double pi = std::numbers::pi;
  const double R = p.R;
  const double phi0 = -0.5 * pi;
  const cd j{0.0, 1.0};
  H5 H{};
  // n in {-1, 0, 1} with the wheel: unknowns w_-1 v_-1 w_0 v_0 w_1 v_1 theta x z
  Eigen::Matrix<cd, 9, 9> A = Eigen::Matrix<cd, 9, 9>::Zero();
  const auto iw = [](int n) { return 2 * (n + 1); };
  const auto iv = [](int n) { return 2 * (n + 1) + 1; };
  constexpr int it = 6, ix = 7, iz = 8;
  for (int n = -1; n <= 1; ++n) {
    const Eigen::Matrix2cd Z = ring_operator(p, pressure, Omega, dmp, n, omega);
    const double wn = omega + n * Omega;
    const cd Kw = p.kw + j * wn * dmp.c_w, Kv = p.kv + j * wn * dmp.c_v;
    A(iw(n), iw(n)) += Z(0, 0) + Kw;
    A(iw(n), iv(n)) += Z(0, 1);
    A(iv(n), iw(n)) += Z(1, 0);
    A(iv(n), iv(n)) += Z(1, 1) + Kv;
    // harmonic n of x cos phi + z sin phi and of x sin phi - z cos phi
    const cd cx = n == 0 ? 0.0 : 0.5, cz = n == 0 ? cd{0.0} : -j * (0.5 * n);
    const cd sx = n == 0 ? cd{0.0} : -j * (0.5 * n), sz = n == 0 ? 0.0 : -0.5;
    A(iw(n), ix) -= Kw * cx;  // Eq. (2.15): w~ = w - x cos - z sin
    A(iw(n), iz) -= Kw * cz;
    A(iv(n), ix) += Kv * sx;  // v~ = v + x sin - z cos - R theta
    A(iv(n), iz) += Kv * sz;
    if (n == 0) A(iv(n), it) -= Kv * R;
    // wheel rows: forces of the sidewall on the wheel, Eqs. (2.23c-e) with the dampers
    //   theta: -R^2 int Kv v~ dphi; x: -R int (Kw w~ cos - Kv v~ sin); z: -R int (Kw w~ sin + Kv v~ cos)
    // with int g e^{j n phi} {1, cos, sin} dphi = {2 pi d_n0, pi d_|n|1, j n pi d_|n|1}
    const cd icos = n == 0 ? 0.0 : pi, isin = n == 0 ? cd{0.0} : j * (pi * n);
    const cd ione = n == 0 ? 2.0 * pi : 0.0;
    // coefficients of w~_n and v~_n in the wheel rows
    const cd th_v = -R * R * ione * Kv;
    const cd x_w = -R * icos * Kw, x_v = R * isin * Kv;
    const cd z_w = -R * isin * Kw, z_v = -R * icos * Kv;
    // w~_n = w_n - cx x - cz z; v~_n = v_n + sx x + sz z - R theta d_n0
    const auto add_row = [&](int row, cd cw, cd cv) {
      A(row, iw(n)) += cw;
      A(row, ix) += -cw * cx + cv * sx;
      A(row, iz) += -cw * cz + cv * sz;
      A(row, iv(n)) += cv;
      if (n == 0) A(row, it) += -cv * R;
    };
    add_row(it, 0.0, th_v);
    add_row(ix, x_w, x_v);
    add_row(iz, z_w, z_v);
  }
  A(it, it) += -p.Ir * omega * omega;
  A(ix, ix) += -p.m * omega * omega;
  A(iz, iz) += -p.m * omega * omega;
  const Eigen::PartialPivLU<Eigen::Matrix<cd, 9, 9>> lu(A);
  for (int k = 0; k < 5; ++k) {
    Eigen::Matrix<cd, 9, 1> b = Eigen::Matrix<cd, 9, 1>::Zero();
    for (int n = -1; n <= 1; ++n) {
      const cd q = std::exp(-j * (n * phi0)) / (2.0 * pi * R);  // point force P/R delta(phi - phi0)
      if (k == 0) b(iv(n)) = q;
      if (k == 1) b(iw(n)) = q;
    }
    if (k == 2) b(it) = 1.0;
    if (k == 3) b(ix) = 1.0;
    if (k == 4) b(iz) = 1.0;
    const Eigen::Matrix<cd, 9, 1> u = lu.solve(b);
    cd V = 0.0, W = 0.0;
    for (int n = -1; n <= 1; ++n) {
      V += u(iv(n)) * std::exp(j * (n * phi0));
      W += u(iw(n)) * std::exp(j * (n * phi0));
    }
    H[0][static_cast<std::size_t>(k)] = V;
    H[1][static_cast<std::size_t>(k)] = W;
    H[2][static_cast<std::size_t>(k)] = u(it);
    H[3][static_cast<std::size_t>(k)] = u(ix);
    H[4][static_cast<std::size_t>(k)] = u(iz);
  }
  // |n| >= 2: ring only, driving point: (1 / 2 pi R) [Z_n + diag(kw, kv)]^-1
  for (int sgn : {-1, 1}) {
    Eigen::Matrix2cd last = Eigen::Matrix2cd::Zero();
    for (int m = 2; m <= N; ++m) {
      const int n = sgn * m;
      const double wn = omega + n * Omega;
      Eigen::Matrix2cd Z = ring_operator(p, pressure, Omega, dmp, n, omega);
      Z(0, 0) += p.kw + j * wn * dmp.c_w;
      Z(1, 1) += p.kv + j * wn * dmp.c_v;
      const Eigen::Matrix2cd G = Z.inverse() / (2.0 * pi * R);
      H[0][0] += G(1, 1);
      H[0][1] += G(1, 0);
      H[1][0] += G(0, 1);
      H[1][1] += G(0, 0);
      last = G;
    }
    // tail sum_{m > N} c / m^2 with c = N^2 G_N (Euler-Maclaurin)
    const double Nd = N;
    const double tail = Nd * Nd * (1.0 / Nd - 0.5 / (Nd * Nd) + 1.0 / (6.0 * Nd * Nd * Nd));
    H[0][0] += last(1, 1) * tail;
    H[0][1] += last(1, 0) * tail;
    H[1][0] += last(0, 1) * tail;
    H[1][1] += last(0, 0) * tail;
  }
  return H;
}

/// Constrained functions from a free H by the receptance synthesis of Section 7.4: boundary DOFs
/// b = (V, W), remainder r = (Theta_r, X, Z); alpha of Eqs. (7.13)/(7.14).
struct CaseValues {
  cd Ha1, Ha2, Hb1, Hb2, Hb3, Hg1, Hg2, Hg3;
};
inline CaseValues cases_from_H(const H5& H) {
  Eigen::Matrix2cd Hbb;
  Eigen::Matrix<cd, 2, 3> Hbr;
  Eigen::Matrix<cd, 3, 2> Hrb;
  Eigen::Matrix3cd Hrr;
  for (int i = 0; i < 5; ++i) {
    for (int k = 0; k < 5; ++k) {
      const cd v = H[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)];
      if (i < 2 && k < 2) Hbb(i, k) = v;
      if (i < 2 && k >= 2) Hbr(i, k - 2) = v;
      if (i >= 2 && k < 2) Hrb(i - 2, k) = v;
      if (i >= 2 && k >= 2) Hrr(i - 2, k - 2) = v;
    }
  }
  const Eigen::Matrix2cd Hi = Hbb.inverse();
  Eigen::Matrix<cd, 5, 5> al;  // Eq. (7.13)
  al.block<2, 2>(0, 0) = Hi;
  al.block<2, 3>(0, 2) = -Hi * Hbr;
  al.block<3, 2>(2, 0) = Hrb * Hi;
  al.block<3, 3>(2, 2) = Hrr - Hrb * Hi * Hbr;
  const auto a = [&](int r, int c) { return al(r - 1, c - 1); };  // alpha_rc, 1-based
  CaseValues cv;
  cv.Ha1 = a(5, 2);  // Eq. (7.15)
  cv.Ha2 = a(4, 2);  // Eq. (7.16)
  const cd den = a(4, 4) * a(5, 5) - a(4, 5) * a(5, 4);
  cv.Hb1 = (a(5, 4) * a(4, 2) - a(4, 4) * a(5, 2)) / den;  // Eq. (7.17)
  cv.Hb2 = (a(4, 5) * a(5, 2) - a(5, 5) * a(4, 2)) / den;  // Eq. (7.18)
  cv.Hb3 = a(3, 2) + a(3, 4) * cv.Hb2 + a(3, 5) * cv.Hb1;  // Eq. (7.19)
  cv.Hg1 = a(5, 5);  // Eq. (7.20), with V = W = 0
  cv.Hg2 = a(4, 5);  // Eq. (7.21)
  cv.Hg3 = a(4, 4);  // Eq. (7.22)
  return cv;
}

// ---- grid refinement: the observed order of the direct solver ---------------------------------

/// The grids of the refinement tests: M, 2M, 4M.
inline const std::vector<int> kRefinementGrids{360, 720, 1440};
// The scheme is second order: the observed order log2(e(2M)/e(4M)) from M = 360, 720, 1440 lies in
// [1.8, 2.5] for every function the grid resolves; H11 converges faster than h^2 at some
// frequencies (its error changes sign between the orders that dominate it), hence its wider
// upper bound.
inline constexpr double kOrderLow = 1.8;
inline constexpr double kOrderHigh = 2.5;
inline constexpr double kOrderHighH11 = 3.6;
// On the finest grid (M = 1440) away from resonances the relative error of every function is
// below 1 % (the largest, H22-type functions at 600-1500 rad/s, are h^2 times the square of the
// order n ~ 10 that dominates there).
inline constexpr double kTolFinest = 1e-2;
// The functions of the orders n = 0, 1 only (H13, H33, H14, H44, H25, H52) are exact: the
// difference stencils are scaled to be exact on the first harmonic. Round-off level.
inline constexpr double kTolExact = 1e-8;

inline bool only_orders_0_1(const std::string& n) {
  return n == "H13" || n == "H33" || n == "H14" || n == "H44" || n == "H25" || n == "H52";
}

/// The direct solver at omega on each grid of kRefinementGrids (opt.grid is set per grid); every
/// constraint group must be regular there.
inline std::vector<DirectPoint> direct_on_refinement_grids(const TireParams& p, DirectOptions opt,
                                                           double omega_rad_s) {
  std::vector<DirectPoint> pts;
  for (int M : kRefinementGrids) {
    opt.grid = M;
    DirectWorkspace ws(std::make_shared<const DirectModel>(p, opt));
    pts.push_back(evaluate_point_contact(ws, omega_rad_s));
    EXPECT_TRUE(pts.back().free_status.ok() && pts.back().contact_status.ok() &&
                pts.back().case2_status.ok())
        << "M = " << M << ", omega " << omega_rad_s;
  }
  return pts;
}

/// Asserts the convergence of function n on the refinement grids to `ref`: exact for the orders
/// n = 0, 1 only, otherwise the observed order in [kOrderLow, kOrderHigh(H11)] and the finest grid
/// within kTolFinest.
inline void expect_second_order(const std::vector<DirectPoint>& pts, const std::string& n,
                                std::complex<double> ref, const std::string& where) {
  std::vector<double> err;
  for (const auto& pt : pts) err.push_back(std::abs(direct_function(pt, n) - ref) / std::abs(ref));
  if (only_orders_0_1(n)) {
    EXPECT_LT(err[2], kTolExact) << where;
    return;
  }
  const double order = std::log2(err[1] / err[2]);
  EXPECT_GE(order, kOrderLow) << where << " errors " << err[0] << " " << err[1] << " " << err[2];
  EXPECT_LE(order, n == "H11" ? kOrderHighH11 : kOrderHigh) << where;
  EXPECT_LT(err[2], kTolFinest) << where;
}

}  // namespace ringtire::test
