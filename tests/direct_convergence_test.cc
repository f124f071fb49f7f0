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

// The order and finest-grid tolerances are those of tests/direct_reference.h (kOrderLow ...
// kTolExact). The Richardson value from M = 720 and 1440 is within 0.1 % of the reference.
constexpr double kTolExtrapolated = 1e-3;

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
  for (double w : cs.omegas_rad_s) {
    const test::H5 H = test::fourier_H(cs.p, opt.pressure, cs.Omega_rad_s, opt.damping, w, 20000);
    const test::CaseValues cv = test::cases_from_H(H);
    const std::vector<DirectPoint> pts = test::direct_on_refinement_grids(cs.p, opt, w);
    for (const auto& n : names) {
      const cd ref = reference_value(H, cv, n);
      const std::string where = cs.name + " omega " + std::to_string(w) + " " + n;
      test::expect_second_order(pts, n, ref, where);
      if (test::only_orders_0_1(n)) continue;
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
