// The finite contact patch of the direct solver (tread springs k2 over [phi_f, phi_r], Ch. 5):
// its static vertical stiffness against an independent static solve (Fourier flexibility of the
// fixed-wheel extensible ring with the tread springs collocated at Gauss points), and its limit
// to the point-contact Case I/II functions as the patch shrinks with a stiff tread.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include <Eigen/Dense>

#include "solver/direct.h"
#include "solver/ring_coefficients.h"

namespace ringtire {
namespace {

using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

/// Gauss-Legendre nodes and weights on [a, b].
void gauss_legendre(int q, double a, double b, std::vector<double>& x, std::vector<double>& w) {
  x.assign(static_cast<std::size_t>(q), 0.0);
  w.assign(static_cast<std::size_t>(q), 0.0);
  for (int i = 0; i < q; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (q + 0.5));
    double dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= q; ++k) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = q * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-15) break;
    }
    x[static_cast<std::size_t>(i)] = 0.5 * (a + b) + 0.5 * (b - a) * z;
    w[static_cast<std::size_t>(i)] = (b - a) / ((1.0 - z * z) * dp * dp);
  }
}

/// Static vertical force on the fixed axle per unit road displacement, Omega = 0, wheel fixed:
/// tread forces q_w = -k2 (w - W cos psi), q_v = -kt (v + W sin psi) at Q Gauss points, ring
/// displacements from the Fourier flexibility of Eq. (3.3) summed over |n| <= N.
double static_fz_per_w(const TireParams& p, const ContactPatch& pt, int Q, int N) {
  std::vector<double> psi, wq;
  gauss_legendre(Q, pt.phi_f_rad, pt.phi_r_rad, psi, wq);
  const cd j{0.0, 1.0};
  // G[(a, ka), (b, kb)]: displacement ka (0 = w, 1 = v) at psi_a per unit point force kb at psi_b
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(2 * Q, 2 * Q);
  std::vector<cd> e(static_cast<std::size_t>(Q)), step(static_cast<std::size_t>(Q));
  for (int a = 0; a < Q; ++a) {
    e[static_cast<std::size_t>(a)] = std::exp(-j * (N * psi[static_cast<std::size_t>(a)]));
    step[static_cast<std::size_t>(a)] = std::exp(j * psi[static_cast<std::size_t>(a)]);
  }
  for (int n = -N; n <= N; ++n) {
    const ExtensibleStiffness k = extensible_stiffness(p, PressureTerm::follower, n, 0.0);
    Eigen::Matrix2cd K;
    K << k.k11, j * k.k12, -j * k.k12, k.k22;  // Eq. (3.3), w = sum w_n e^{j n phi}
    const Eigen::Matrix2cd F = K.inverse() / (2.0 * kPi * p.R);
    for (int a = 0; a < Q; ++a) {
      for (int b = 0; b < Q; ++b) {
        const cd ee = e[static_cast<std::size_t>(a)] * std::conj(e[static_cast<std::size_t>(b)]);
        for (int ka = 0; ka < 2; ++ka) {
          for (int kb = 0; kb < 2; ++kb) G(2 * a + ka, 2 * b + kb) += (F(ka, kb) * ee).real();
        }
      }
    }
    for (int a = 0; a < Q; ++a) e[static_cast<std::size_t>(a)] *= step[static_cast<std::size_t>(a)];
  }
  // (I + S G W) q = S r: S the tread stiffnesses, W the point-force weights R w_b
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(2 * Q, 2 * Q);
  Eigen::VectorXd rhs(2 * Q);
  for (int a = 0; a < Q; ++a) {
    const double ka = pt.k2, kv = pt.tangential_tied ? pt.kt : 0.0;
    for (int b = 0; b < 2 * Q; ++b) {
      const double wb = p.R * wq[static_cast<std::size_t>(b / 2)];
      A(2 * a, b) += ka * G(2 * a, b) * wb;
      A(2 * a + 1, b) += kv * G(2 * a + 1, b) * wb;
    }
    rhs(2 * a) = ka * std::cos(psi[static_cast<std::size_t>(a)]);
    rhs(2 * a + 1) = -kv * std::sin(psi[static_cast<std::size_t>(a)]);
  }
  const Eigen::VectorXd q = A.partialPivLu().solve(rhs);
  // F_z = -(vertical tread force on the ring) = R int (cos psi q_w - sin psi q_v) dpsi
  double fz = 0.0;
  for (int a = 0; a < Q; ++a) {
    const double s = psi[static_cast<std::size_t>(a)];
    fz += p.R * wq[static_cast<std::size_t>(a)] * (std::cos(s) * q(2 * a) - std::sin(s) * q(2 * a + 1));
  }
  return fz;
}

TEST(DirectPatch, LowFrequencyVerticalForceOnTheFixedAxleIsTheStaticStiffness) {
  // Patch edges on grid nodes (trapezoidal shares): the grid error is O(h^2), 6e-4 at M = 720 and
  // 2e-4 at M = 1440; the Richardson value from both agrees with the Gauss-Fourier static solve
  // (converged to 1e-8 in Q and N) to about 1e-6.
  constexpr double kTolStaticFine = 5e-4;
  constexpr double kTolStaticExtrapolated = 1e-5;
  // omega = 1 rad/s is far below the first fixed-axle resonance (~ 500 rad/s): the dynamic force
  // differs from the static one by about (omega / omega_1)^2 ~ 4e-6.
  constexpr double kTolLowFrequency = 1e-4;
  const TireParams p = preset("bohm");
  ContactPatch patch;
  patch.phi_f_rad = -6.0 * kDeg;
  patch.phi_r_rad = 6.0 * kDeg;
  patch.k2 = p.k2;
  patch.kt = p.k2;
  DirectOptions opt;
  opt.damping = relative_damping(p);
  std::vector<PatchPoint> st;
  for (int M : {720, 1440}) {
    opt.grid = M;
    PatchWorkspace ws(std::make_shared<const DirectModel>(p, opt, patch));
    st.push_back(evaluate_patch(ws, 0.0));
    ASSERT_TRUE(st.back().fixed_axle_status.ok());
    // the tread holds the free wheel too: no rigid-body mode left
    EXPECT_TRUE(st.back().free_axle_status.ok());
    if (M == 1440) {
      const PatchPoint lo = evaluate_patch(ws, 1.0);
      EXPECT_LT(std::abs(lo.Fz - st.back().Fz), kTolLowFrequency * std::abs(st.back().Fz));
    }
  }
  const double ref = static_fz_per_w(p, patch, 32, 20000);
  EXPECT_NEAR(st[1].Fz.real(), ref, kTolStaticFine * std::abs(ref));
  const double extrapolated = (4.0 * st[1].Fz.real() - st[0].Fz.real()) / 3.0;
  EXPECT_NEAR(extrapolated, ref, kTolStaticExtrapolated * std::abs(ref));
  EXPECT_LT(std::abs(st[1].Fz.imag()), 1e-12 * std::abs(ref));
  // Omega = 0: no longitudinal force from a vertical road input
  EXPECT_LT(std::abs(st[1].Fx), 1e-9 * std::abs(st[1].Fz));
}

TEST(DirectPatch, ShrinkingStiffPatchTendsToThePointContactCaseIAndII) {
  // The patch of length L carries a total tread stiffness k2 R L = 1e10 N/m (and as much
  // tangentially), 5e4 times the ring's local radial stiffness; as L -> 0 the patch functions tend
  // to Case I (Z/W, X/W) and Case II (Fz/W, Fx/W) of the point contact (a patch of one cell is a
  // penalty form of V = 0, W prescribed: 1e-5).
  constexpr double kTotalStiffness = 1e10;  // [N/m]
  constexpr double kTolPoint = 2e-3;        // at L = 1 grid cell
  const TireParams p = preset("bohm");
  DirectOptions opt;
  opt.grid = 720;
  opt.Omega_rad_s = 50.0;
  opt.damping = relative_damping(p);
  DirectWorkspace pw(std::make_shared<const DirectModel>(p, opt));
  const double h = 2.0 * kPi / opt.grid;
  for (double w : {150.0, 600.0}) {
    const DirectPoint pt = evaluate_point_contact(pw, w);
    std::vector<std::array<double, 4>> err;  // Z/W, X/W, Fz/W, Fx/W against Ha1, Ha2, Hb1, Hb2
    for (int cells : {9, 3, 1}) {
      ContactPatch patch;
      patch.phi_f_rad = -0.5 * cells * h;
      patch.phi_r_rad = 0.5 * cells * h;
      patch.k2 = kTotalStiffness / (p.R * cells * h);
      patch.kt = patch.k2;
      PatchWorkspace ws(std::make_shared<const DirectModel>(p, opt, patch));
      const PatchPoint pp = evaluate_patch(ws, w);
      ASSERT_TRUE(pp.free_axle_status.ok() && pp.fixed_axle_status.ok());
      err.push_back({std::abs(pp.Z - pt.Ha1) / std::abs(pt.Ha1),
                     std::abs(pp.X - pt.Ha2) / std::abs(pt.Ha2),
                     std::abs(pp.Fz - pt.Hb1) / std::abs(pt.Hb1),
                     std::abs(pp.Fx - pt.Hb2) / std::abs(pt.Hb2)});
    }
    for (std::size_t f = 0; f < 4; ++f) {
      EXPECT_LT(err[1][f], err[0][f]) << w << " function " << f;
      EXPECT_LT(err[2][f], err[1][f]) << w << " function " << f;
      EXPECT_LT(err[2][f], kTolPoint) << w << " function " << f;
    }
  }
}

TEST(DirectPatch, AutomaticPatchComesFromTheContactSolverAndIsSymmetricAtRest) {
  // Omega = 0: the contact solution is symmetric (Section 5.5, phi_f = -phi_r); the patch it gives
  // holds the fixed axle with a positive static stiffness. A non-converging contact input (here a
  // negative deflection) is an InputError.
  const TireParams p = preset("bohm");
  const ContactPatch patch = contact_patch_from_deflection(p, 0.0, 0.02);
  EXPECT_NEAR(patch.phi_f_rad, -patch.phi_r_rad, 1e-9);
  EXPECT_GT(patch.phi_r_rad, 0.05);
  EXPECT_LT(patch.phi_r_rad, 0.6);
  DirectOptions opt;
  opt.grid = 720;
  PatchWorkspace ws(std::make_shared<const DirectModel>(p, opt, patch));
  const PatchPoint st = evaluate_patch(ws, 0.0);
  ASSERT_TRUE(st.fixed_axle_status.ok());
  EXPECT_GT(st.Fz.real(), 0.0);
  EXPECT_THROW(contact_patch_from_deflection(p, 0.0, -0.01), InputError);
}

}  // namespace
}  // namespace ringtire
