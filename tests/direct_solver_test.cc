// The direct solver's machinery: symbolic analysis once per system, numeric failure as a status,
// misuse as InputError naming the option.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>
#include <functional>
#include <memory>
#include <string>

#include <ringtire/detail/sparse_lu.h>
#include <ringtire/direct.h>

namespace ringtire {
namespace {

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(DirectSolver, SymbolicAnalysisIsDoneOncePerSystemAndReusedAcrossFrequencies) {
  const TireParams p = preset("bohm");
  DirectOptions opt;
  opt.grid = 180;
  opt.Omega_rad_s = 80.0;
  opt.damping = relative_damping(p);
  DirectWorkspace ws(std::make_shared<const DirectModel>(p, opt));
  constexpr int kPoints = 25;
  for (int k = 0; k < kPoints; ++k) {
    const DirectPoint pt = evaluate_point_contact(ws, 10.0 + 40.0 * k);
    ASSERT_TRUE(pt.free_status.ok() && pt.contact_status.ok() && pt.case2_status.ok());
  }
  for (DirectSystem* s : {&ws.free_system(), &ws.contact_system(), &ws.case2_system()}) {
    EXPECT_EQ(s->symbolic_count(), 1);
    EXPECT_EQ(s->numeric_count(), kPoints);  // one numeric factorization per frequency
  }
  // a selection skips the factorizations of the groups not asked for
  DirectSelection only_free;
  only_free.contact = false;
  only_free.case2 = false;
  evaluate_point_contact(ws, 123.0, only_free);
  EXPECT_EQ(ws.free_system().numeric_count(), kPoints + 1);
  EXPECT_EQ(ws.contact_system().numeric_count(), kPoints);
}

// KLU (the default) against UMFPACK, two libraries on the same free system at M = 720: the
// solution to the system's conditioning (both solves refine once; the ring's finite differences
// have a condition number near 1e8 at this grid) and the determinant that the direct natural
// frequencies search the zeros of, a product of 1443 pivots with different pivot orders (3.4e-9
// measured at 40 rad/s, the worst frequency).
constexpr double kTolLuSolution = 1e-8;
constexpr double kTolLuDeterminant = 1e-7;

TEST(DirectSolver, KluAndUmfpackGiveTheSameSolutionAndDeterminant) {
  const TireParams p = preset("bohm");
  DirectOptions opt;
  opt.grid = 720;
  opt.Omega_rad_s = 100.0;
  const DirectModel model(p, opt);
  const int n = model.dofs().size();
  std::vector<int> cp(model.col_ptr.begin(), model.col_ptr.end());
  std::vector<int> ri(model.row_idx.begin(), model.row_idx.end());
  SparseLu klu(n, cp, ri, LuBackend::klu), umf(n, cp, ri, LuBackend::umfpack);
  std::vector<double> re(ri.size()), im(ri.size());
  std::vector<double> b_re(static_cast<std::size_t>(n), 0.0), b_im(b_re);
  b_re[static_cast<std::size_t>(model.dofs().w(0))] = 1.0;
  b_im[static_cast<std::size_t>(model.dofs().z())] = 0.5;
  std::vector<double> xk_re(b_re.size()), xk_im(b_re.size()), xu_re(b_re.size()),
      xu_im(b_re.size());
  // a sweep, so that KLU refactorizes with its first pivot sequence
  for (double w = 40.0; w < 1000.0; w += 97.0) {
    for (std::size_t k = 0; k < ri.size(); ++k) {
      const std::complex<double> v = model.a0[k] + w * model.a1[k] + w * w * model.a2[k];
      re[k] = v.real();
      im[k] = v.imag();
    }
    ASSERT_EQ(klu.factorize(re, im, 1e-14), FactorStatus::ok) << w;
    ASSERT_EQ(umf.factorize(re, im, 1e-14), FactorStatus::ok) << w;
    klu.solve(b_re.data(), b_im.data(), xk_re.data(), xk_im.data());
    umf.solve(b_re.data(), b_im.data(), xu_re.data(), xu_im.data());
    double diff = 0.0, size = 0.0;
    for (std::size_t j = 0; j < b_re.size(); ++j) {
      diff =
          std::max(diff, std::abs(std::complex<double>(xk_re[j] - xu_re[j], xk_im[j] - xu_im[j])));
      size = std::max(size, std::abs(std::complex<double>(xu_re[j], xu_im[j])));
    }
    EXPECT_LE(diff, kTolLuSolution * size) << "omega " << w;
    const ScaledDeterminant dk = klu.determinant(), du = umf.determinant();
    const std::complex<double> ratio =
        dk.mantissa / du.mantissa * std::pow(10.0, dk.exponent10 - du.exponent10);
    EXPECT_NEAR(ratio.real(), 1.0, kTolLuDeterminant) << "omega " << w;
    EXPECT_NEAR(ratio.imag(), 0.0, kTolLuDeterminant) << "omega " << w;
  }
  EXPECT_EQ(klu.symbolic_count(), 1);
}

TEST(DirectSolver, AnUndampedRigidBodyPointIsASingularStatusNotAnAbort) {
  // omega = 0 without damping: the free system has the rigid rotation and translations as exact
  // null vectors (the stencils are exact on the harmonics 0 and 1).
  const TireParams p = preset("bohm");
  DirectOptions opt;
  opt.grid = 360;
  DirectWorkspace ws(std::make_shared<const DirectModel>(p, opt));
  DirectPoint pt;
  ASSERT_NO_THROW(pt = evaluate_point_contact(ws, 0.0));
  EXPECT_EQ(pt.free_status.factor, FactorStatus::singular);
  EXPECT_TRUE(std::isnan(pt.H[3][3].real()));
  // the constrained systems are regular there: V = W = 0 at G holds ring and wheel
  EXPECT_TRUE(pt.contact_status.ok());
  EXPECT_TRUE(pt.case2_status.ok());
  // and the free system is regular again at a finite frequency
  EXPECT_TRUE(evaluate_point_contact(ws, 50.0).free_status.ok());
}

TEST(DirectSolver, TheFreeWheelTendsToTheRigidBodyAtLowFrequency) {
  // With the relative damping (no dampers to ground) the free H44 tends to -1/(M omega^2),
  // M = m + 2 pi R rhoA: the exact null vectors of the rigid translation make this hold on any
  // grid. At 2 rad/s the sidewall resonance (~ 400 rad/s) corrects it by (2/400)^2 ~ 2.5e-5.
  constexpr double kTolRigid = 1e-4;
  const TireParams p = preset("bohm");
  DirectOptions opt;
  opt.grid = 180;
  opt.damping = relative_damping(p);
  DirectWorkspace ws(std::make_shared<const DirectModel>(p, opt));
  const double w = 2.0;
  const DirectPoint pt = evaluate_point_contact(ws, w);
  ASSERT_TRUE(pt.free_status.ok());
  const double M = p.m + p.ring_mass_kg();
  EXPECT_NEAR(pt.H[3][3].real(), -1.0 / (M * w * w), kTolRigid / (M * w * w));
}

TEST(DirectSolver, InvalidOptionsNameTheOptionAndTheAllowedRange) {
  const TireParams p = preset("bohm");
  DirectOptions opt;
  opt.grid = 8;
  EXPECT_NE(message_of([&] { DirectModel m(p, opt); }).find("'grid'"), std::string::npos);
  opt.grid = 64;
  opt.order = 3;
  EXPECT_NE(message_of([&] { DirectModel m(p, opt); }).find("'order'"), std::string::npos);
  opt.order = 2;
  opt.damping.c_w = -1.0;
  EXPECT_NE(message_of([&] { DirectModel m(p, opt); }).find("c_w"), std::string::npos);
  opt.damping.c_w = 0.0;
  ContactPatch patch;
  patch.phi_f_rad = 0.1;
  patch.phi_r_rad = 0.2;
  EXPECT_NE(message_of([&] { DirectModel m(p, opt, patch); }).find("contact-patch"),
            std::string::npos);
  EXPECT_NE(message_of([&] { DirectWorkspace ws(std::make_shared<const DirectModel>(p, opt));
                             direct_function(evaluate_point_contact(ws, 10.0), "H99"); })
                .find("unknown function 'H99'"),
            std::string::npos);
  EXPECT_NE(message_of([&] { PatchWorkspace ws(std::make_shared<const DirectModel>(p, opt)); })
                .find("contact patch"),
            std::string::npos);
}

}  // namespace
}  // namespace ringtire
