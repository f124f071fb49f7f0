// Convergence of the direct (finite-difference) solver to the exact Fourier solution of the
// extensible ring (tests/direct_reference.h), free system and Cases I/II/III, with the observed
// order measured from three grids (deal.II step-7 style) and asserted.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "tests/direct_reference.h"

namespace ringtire {
namespace {

using test::cd;

// The scheme is second order: the observed order from grids M, 2M, 4M lies in [1.8, 2.5] for every
// function that the grid resolves (H11 converges faster than h^2 at some frequencies, hence the
// wider upper bound for it).
constexpr double kOrderLow = 1.8;
constexpr double kOrderHigh = 2.5;
constexpr double kOrderHighH11 = 3.6;
// On the finest grid (M = 1440) away from resonances the relative error of every function is below
// 1 % (the largest, H22-type functions at 600-1500 rad/s, are 5e-3 to 8e-3: h^2 times the square of
// the order n ~ 10 that dominates there), and the Richardson value from M = 720 and 1440 below
// 0.1 %.
constexpr double kTolFinest = 1e-2;
constexpr double kTolExtrapolated = 1e-3;
// The functions of the orders n = 0, 1 only (H13, H33; H14, H44, H25, H52) are exact: the
// difference stencils are scaled to be exact on the first harmonic. Round-off level.
constexpr double kTolExact = 1e-8;

struct Case {
  std::string name;
  TireParams p;
  double Omega_rad_s;
  std::vector<double> omegas_rad_s;  // away from resonances
};

cd reference_value(const test::H5& H, const test::CaseValues& c, const std::string& n) {
  if (n[1] >= '1' && n[1] <= '5') {
    return H[static_cast<std::size_t>(n[1] - '1')][static_cast<std::size_t>(n[2] - '1')];
  }
  if (n == "Ha1") return c.Ha1;
  if (n == "Ha2") return c.Ha2;
  if (n == "Hb1") return c.Hb1;
  if (n == "Hb2") return c.Hb2;
  if (n == "Hb3") return c.Hb3;
  if (n == "Hg1") return c.Hg1;
  if (n == "Hg2") return c.Hg2;
  return c.Hg3;
}

void check_convergence(const Case& cs, const std::vector<std::string>& names) {
  DirectOptions opt;
  opt.order = 2;
  opt.Omega_rad_s = cs.Omega_rad_s;
  opt.damping = relative_damping(cs.p);
  // The ring's Kelvin-Voigt damping is exercised without rotation: with Omega != 0 its material
  // rate j (omega + n Omega) is resolved only for n << M by the central D1, which makes H11's error
  // irregular (docs/direct-solver.md).
  if (cs.Omega_rad_s == 0.0) opt.damping.beta = 1e-5;
  const std::vector<int> grids{360, 720, 1440};
  std::vector<std::unique_ptr<DirectWorkspace>> ws;
  for (int M : grids) {
    opt.grid = M;
    ws.push_back(std::make_unique<DirectWorkspace>(std::make_shared<const DirectModel>(cs.p, opt)));
  }
  for (double w : cs.omegas_rad_s) {
    const test::H5 H = test::fourier_H(cs.p, opt.pressure, cs.Omega_rad_s, opt.damping, w, 20000);
    const test::CaseValues cv = test::cases_from_H(H);
    std::vector<DirectPoint> pts;
    for (auto& s : ws) {
      pts.push_back(evaluate_point_contact(*s, w));
      ASSERT_TRUE(pts.back().free_status.ok() && pts.back().contact_status.ok() &&
                  pts.back().case2_status.ok());
    }
    for (const auto& n : names) {
      const cd ref = reference_value(H, cv, n);
      std::vector<double> err;
      for (const auto& pt : pts) err.push_back(std::abs(direct_function(pt, n) - ref) / std::abs(ref));
      const std::string where = cs.name + " omega " + std::to_string(w) + " " + n;
      if (n == "H13" || n == "H33" || n == "H14" || n == "H44" || n == "H25" || n == "H52") {
        EXPECT_LT(err[2], kTolExact) << where;
        continue;
      }
      const double order = std::log2(err[1] / err[2]);
      EXPECT_GE(order, kOrderLow) << where << " errors " << err[0] << " " << err[1] << " " << err[2];
      EXPECT_LE(order, n == "H11" ? kOrderHighH11 : kOrderHigh) << where;
      EXPECT_LT(err[2], kTolFinest) << where;
      const DirectPoint ex = richardson(pts[1], pts[2]);
      EXPECT_LT(std::abs(direct_function(ex, n) - ref), kTolExtrapolated * std::abs(ref)) << where;
    }
  }
}

const std::vector<std::string> kAll{"H11", "H12", "H13", "H14", "H22", "H25", "H33", "H44", "H52",
                                    "Ha1", "Ha2", "Hb1", "Hb2", "Hb3", "Hg1", "Hg2", "Hg3"};
// At Omega = 0 the longitudinal-vertical couplings vanish (Section 7.5): H12, Ha2, Hb2, Hb3, Hg2.
const std::vector<std::string> kNonRotating{"H11", "H13", "H14", "H22", "H25", "H33", "H44", "H52",
                                            "Ha1", "Hb1", "Hg1", "Hg3"};

TEST(DirectConvergence, RotatingBohmTireConvergesAtSecondOrderForAllFunctions) {
  TireParams p = preset("bohm");
  check_convergence({"bohm Omega=100", p, 100.0, {150.0, 700.0}}, kAll);
}

TEST(DirectConvergence, NonRotatingBohmTireConvergesAtSecondOrder) {
  TireParams p = preset("bohm");
  check_convergence({"bohm Omega=0", p, 0.0, {150.0, 1500.0}}, kNonRotating);
}

TEST(DirectConvergence, RandomParameterSetConvergesAtSecondOrder) {
  TireParams p = test::random_tire(20261213);
  p.lambda = 0.03;
  check_convergence({"random Omega=60", p, 60.0, {200.0, 600.0}}, kAll);
}

TEST(DirectConvergence, ConstrainedFunctionsAreUnchangedByTheSynthesisRoute) {
  // Cases I/II/III by direct elimination equal the receptance synthesis of Eqs. (7.13)-(7.19)
  // applied to the direct solver's own free H (same grid: only round-off differs).
  constexpr double kTolSynthesis = 1e-8;
  TireParams p = preset("bohm");
  DirectOptions opt;
  opt.grid = 360;
  opt.Omega_rad_s = 100.0;
  opt.damping = relative_damping(p);
  DirectWorkspace ws(std::make_shared<const DirectModel>(p, opt));
  for (double w : {80.0, 400.0, 1200.0}) {
    const DirectPoint pt = evaluate_point_contact(ws, w);
    const test::CaseValues cv = test::cases_from_H(pt.H);
    for (const char* n : {"Ha1", "Ha2", "Hb1", "Hb2", "Hb3", "Hg1", "Hg2", "Hg3"}) {
      const cd ref = reference_value(pt.H, cv, n);
      EXPECT_LT(std::abs(direct_function(pt, n) - ref), kTolSynthesis * std::abs(ref))
          << n << " at " << w;
    }
  }
}

}  // namespace
}  // namespace ringtire
