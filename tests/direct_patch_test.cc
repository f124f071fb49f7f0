// The finite contact patch of the direct solver (tread springs k2 over [phi_f, phi_r], Ch. 5):
// its static vertical stiffness against an independent static solve (Fourier flexibility of the
// fixed-wheel extensible ring with the tread springs collocated at Gauss points,
// patch_static_fz_fourier of reports/direct_report.h), and its limit
// to the point-contact Case I/II functions as the patch shrinks with a stiff tread.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include <Eigen/Dense>

#include <ringtire/direct.h>
#include "reports/direct_report.h"
#include "solver/ring_coefficients.h"

namespace ringtire {
namespace {

using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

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
  const double ref = patch_static_fz_fourier(p, patch, 32, 20000);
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
