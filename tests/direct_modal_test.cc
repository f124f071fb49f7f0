// The two solvers agree: the direct (finite-difference, UMFPACK) functions against the modal
// n-series of the extensible ring (solver/include/ringtire/transfer.h, tail-corrected), free system and Cases
// I/II/III by the generic receptance synthesis (solver/include/ringtire/synthesis.h), on the bohm preset and a random
// parameter set. Undamped (lambda = 0): the modal solver's damping models act per order n, which no
// spatially local damping reproduces.
//
// The rotating extensible ring has couplings that the point-contact matrix (6.12) of the thesis's
// in-extensible ring lacks: H23 = -H32 (torque -> radial breathing through the n = 0 Coriolis term)
// and small H15, H24, H45 (the n = +1 and n = -1 responses at omega +- Omega differ). The closed forms
// (7.15)-(7.22) drop them; the generic synthesis and the direct elimination keep them
// (docs/errata.md).

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <ringtire/frf_functions.h>
#include <ringtire/direct.h>
#include <ringtire/synthesis.h>
#include <ringtire/transfer.h>
#include "tests/direct_reference.h"

namespace ringtire {
namespace {

// Richardson value of the direct solver (order 2) from M = 720 and 1440 against the modal sum with
// N = 400 orders and the tail, away from resonances: the direct solver's remaining error is
// O(h^4 n^4) for the dominant order n, about 1e-5 at 150 rad/s and up to 5e-4 at 420 rad/s; at
// 900 rad/s (n ~ 10, and H22 close to an antiresonance) up to 2e-3. The modal sum's is below 1e-6.
constexpr double kTolAgreement = 5e-4;
constexpr double kTolAgreementHigh = 3e-3;  // omega > 500 rad/s

void compare(const std::string& what, const TireParams& p, double Omega,
             const std::vector<double>& omegas) {
  FrfOptions fo;
  fo.ring = RingType::extensible;
  fo.Omega_rad_s = Omega;
  fo.modes = 400;
  const FrfModel modal(p, fo);
  FrfWorkspace mws(modal);
  const std::vector<std::string> names = direct_function_names();

  DirectOptions opt;
  opt.Omega_rad_s = Omega;  // undamped: DirectOptions::damping stays zero
  opt.grid = 720;
  DirectWorkspace coarse(std::make_shared<const DirectModel>(p, opt));
  opt.grid = 1440;
  DirectWorkspace fine(std::make_shared<const DirectModel>(p, opt));

  for (double w : omegas) {
    TransferMatrix T;
    evaluate_transfer(modal, mws, w, T);
    ASSERT_TRUE(T.finite);
    const CaseValues cv = case_functions_generic(T.T);
    std::vector<cdouble> ref(names.size());
    for (std::size_t i = 0; i < names.size(); ++i) {
      const std::string& n = names[i];
      if (n[1] >= '1' && n[1] <= '5') {
        ref[i] = T.T(n[1] - '1', n[2] - '1');
      } else {
        ref[i] = cv.get(static_cast<CaseFunction>(find_function(n)->row));
      }
    }
    const DirectPoint pt = richardson(evaluate_point_contact(coarse, w), evaluate_point_contact(fine, w));
    ASSERT_TRUE(pt.free_status.ok() && pt.contact_status.ok() && pt.case2_status.ok());
    // functions that vanish identically (Omega = 0 couplings) are compared on the scale of their
    // companions: H12 with H11, Ha2 with Ha1, Hb2/Hb3 with Hb1 (per W), Hg2 with Hg1
    const auto scale = [&](std::size_t i) {
      const std::string& n = names[i];
      const auto at = [&](const char* m) {
        for (std::size_t k = 0; k < names.size(); ++k) {
          if (names[k] == m) return std::abs(ref[k]);
        }
        return 0.0;
      };
      double s = std::abs(ref[i]);
      if (n == "H12" || n == "H21") s = std::max(s, at("H11"));
      if (n == "Ha2") s = std::max(s, at("Ha1"));
      if (n == "Hb2") s = std::max(s, at("Hb1"));
      if (n == "Hb3") s = std::max(s, at("Hb1") / (p.kw * p.R));  // rad/m vs N/m
      if (n == "Hg2") s = std::max(s, at("Hg1"));
      return s;
    };
    for (std::size_t i = 0; i < names.size(); ++i) {
      const cdouble d = direct_function(pt, names[i]);
      const double tol = w > 500.0 ? kTolAgreementHigh : kTolAgreement;
      EXPECT_LT(std::abs(d - ref[i]), tol * scale(i))
          << what << " omega " << w << " " << names[i] << " direct " << d << " modal " << ref[i];
    }
  }
}

TEST(DirectModal, BothSolversAgreeOnTheBohmTireAtRest) {
  TireParams p = preset("bohm");
  p.lambda = 0.0;
  compare("bohm Omega=0", p, 0.0, {60.0, 150.0, 420.0, 900.0});
}

TEST(DirectModal, BothSolversAgreeOnTheRotatingBohmTire) {
  TireParams p = preset("bohm");
  p.lambda = 0.0;
  compare("bohm Omega=100", p, 100.0, {60.0, 150.0, 420.0, 900.0});
}

TEST(DirectModal, BothSolversAgreeOnARandomParameterSet) {
  TireParams p = test::random_tire(7);
  p.lambda = 0.0;
  compare("random Omega=70", p, 70.0, {60.0, 150.0, 420.0, 650.0});
}

}  // namespace
}  // namespace ringtire
