// The damped direct solver converges to the damped modal sums: the modal extensible ring with the
// local damping model (solver/include/ringtire/transfer.h, DampingModel::local: sidewall dashpots c_w, c_v and the
// ring's Kelvin-Voigt beta, diagonal in the order n) against the direct finite-difference solver
// with the same dashpots in space (DirectDamping), free system and Cases I/II/III (the modal Cases
// by the generic receptance synthesis of Section 7.4), with the observed order measured from three
// grids and asserted. A second, independent formulation (the exact per-harmonic Fourier solution of
// tests/direct_reference.h) checks the modal local model itself.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <ringtire/frf_functions.h>
#include <ringtire/direct.h>
#include <ringtire/synthesis.h>
#include <ringtire/transfer.h>
#include "tests/direct_reference.h"

namespace ringtire {
namespace {

// The order, finest-grid and exactness tolerances of the refinement are those of
// tests/direct_reference.h (kOrderLow ... kTolExact): the modal sum stands in for the exact
// solution as N = 400 and the tail leave it far below the grid error.
// Modal local model against the exact Fourier solution with the same dashpots, each element on the
// scale sqrt(|H_ii H_kk|) of its row and column (elements that vanish at Omega = 0 are round-off):
// the two differ by their tails, the Fourier reference's n^-2 Euler-Maclaurin tail beyond
// |n| = 20000 and the modal expansion beyond N = 400; for H11 (tangential, terms falling as n^-2)
// that is 3e-6, elsewhere below 1e-7.
constexpr double kTolSecondFormulation = 1e-5;

struct DampedCase {
  std::string name;
  TireParams p;
  double Omega_rad_s;
  double beta_s;  // Kelvin-Voigt ring damping [s]
  std::vector<double> omegas_rad_s;
};

FrfOptions modal_options(const DampedCase& s) {
  FrfOptions fo;
  fo.ring = RingType::extensible;
  fo.damping = DampingModel::local;
  fo.ring_damping_s = s.beta_s;
  fo.Omega_rad_s = s.Omega_rad_s;
  fo.modes = 400;
  return fo;
}

DirectDamping direct_damping(const DampedCase& s) {
  DirectDamping d = relative_damping(s.p);  // c_w, c_v from lambda
  d.beta = s.beta_s;
  return d;
}

cdouble modal_value(const TransferMatrix& T, const CaseValues& cv, const std::string& n) {
  if (n[1] >= '1' && n[1] <= '5') return T.T(n[1] - '1', n[2] - '1');
  return cv.get(static_cast<CaseFunction>(find_function(n)->row));
}

void check_damped_convergence(const DampedCase& s, const std::vector<std::string>& names) {
  const FrfModel modal(s.p, modal_options(s));
  FrfWorkspace mws(modal);
  DirectOptions opt;
  opt.Omega_rad_s = s.Omega_rad_s;
  opt.damping = direct_damping(s);
  for (double w : s.omegas_rad_s) {
    TransferMatrix T;
    evaluate_transfer(modal, mws, w, T);
    ASSERT_TRUE(T.finite);
    const CaseValues cv = case_functions_generic(T.T);
    const std::vector<DirectPoint> pts = test::direct_on_refinement_grids(s.p, opt, w);
    for (const auto& n : names) {
      test::expect_second_order(pts, n, modal_value(T, cv, n),
                                s.name + " omega " + std::to_string(w) + " " + n);
    }
  }
}

const std::vector<std::string> kAll{"H11", "H12", "H13", "H14", "H22", "H25", "H33", "H44", "H52",
                                    "Ha1", "Ha2", "Hb1", "Hb2", "Hb3", "Hg1", "Hg2", "Hg3"};
// At Omega = 0 the longitudinal-vertical couplings vanish (Section 7.5): H12, Ha2, Hb2, Hb3, Hg2.
const std::vector<std::string> kNonRotating{"H11", "H13", "H14", "H22", "H25", "H33", "H44", "H52",
                                            "Ha1", "Hb1", "Hg1", "Hg3"};

TEST(DirectDamped, DampedBohmTireAtRestConvergesToTheLocalModalModelAtSecondOrder) {
  // with the ring's Kelvin-Voigt damping as well (at Omega = 0 its rate is resolved exactly)
  check_damped_convergence({"bohm Omega=0", preset("bohm"), 0.0, 1e-5, {150.0, 1500.0}},
                           kNonRotating);
}

TEST(DirectDamped, DampedRotatingBohmTireConvergesToTheLocalModalModelAtSecondOrder) {
  check_damped_convergence({"bohm Omega=100", preset("bohm"), 100.0, 0.0, {150.0, 700.0}}, kAll);
}

TEST(DirectDamped, DampedRandomParameterSetConvergesToTheLocalModalModelAtSecondOrder) {
  TireParams p = test::random_tire(20261213);
  p.lambda = 0.03;
  check_damped_convergence({"random Omega=60", p, 60.0, 0.0, {200.0, 600.0}}, kAll);
}

TEST(DirectDamped, LocalModalModelEqualsTheExactFourierSolutionWithTheSameDashpots) {
  const std::vector<DampedCase> setups{
      {"bohm Omega=0 beta", preset("bohm"), 0.0, 1e-5, {30.0, 150.0, 800.0}},
      {"bohm Omega=100", preset("bohm"), 100.0, 0.0, {30.0, 150.0, 700.0}},
      {"bohm Omega=100 beta", preset("bohm"), 100.0, 2e-5, {150.0, 700.0}},
      {"random Omega=60", test::random_tire(20261213), 60.0, 0.0, {200.0, 600.0}}};
  for (const auto& s : setups) {
    const FrfModel modal(s.p, modal_options(s));
    FrfWorkspace mws(modal);
    for (double w : s.omegas_rad_s) {
      TransferMatrix T;
      evaluate_transfer(modal, mws, w, T);
      const test::H5 H =
          test::fourier_H(s.p, PressureTerm::follower, s.Omega_rad_s, direct_damping(s), w, 20000);
      const auto at = [&](int i, int k) {
        return H[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)];
      };
      for (int i = 0; i < 5; ++i) {
        for (int k = 0; k < 5; ++k) {
          const double scale = std::sqrt(std::abs(at(i, i)) * std::abs(at(k, k)));
          EXPECT_LT(std::abs(T.T(i, k) - at(i, k)), kTolSecondFormulation * scale)
              << s.name << " omega " << w << " H" << i + 1 << k + 1;
        }
      }
    }
  }
}

TEST(DirectDamped, LocalModelWithoutDampingIsTheUndampedModel) {
  // lambda = 0, beta = 0: every damping model is the undamped one (a limit)
  constexpr double kTolUndamped = 1e-12;
  TireParams p = preset("bohm");
  p.lambda = 0.0;
  FrfOptions a;
  a.ring = RingType::extensible;
  a.Omega_rad_s = 50.0;
  FrfOptions b = a;
  b.damping = DampingModel::local;
  const FrfModel ma(p, a), mb(p, b);
  FrfWorkspace wa(ma), wb(mb);
  for (double w : {40.0, 300.0}) {
    TransferMatrix ta, tb;
    evaluate_transfer(ma, wa, w, ta);
    evaluate_transfer(mb, wb, w, tb);
    EXPECT_LT((ta.T - tb.T).norm(), kTolUndamped * ta.T.norm()) << w;
  }
}

TEST(DirectDamped, LocalDampingDissipatesAtTheDrivingPoint) {
  // passivity: Im H22 < 0 (a dissipative driving point) at every frequency, for each dashpot alone
  TireParams p = preset("bohm");
  for (double beta : {0.0, 1e-5}) {
    FrfOptions o;
    o.ring = RingType::extensible;
    o.damping = DampingModel::local;
    o.ring_damping_s = beta;
    if (beta > 0.0) p.lambda = 0.0;
    const FrfModel m(p, o);
    FrfWorkspace ws(m);
    for (double w = 10.0; w < 3000.0; w *= 1.37) {
      TransferMatrix T;
      evaluate_transfer(m, ws, w, T);
      EXPECT_LT(T.T(1, 1).imag(), 0.0) << "beta " << beta << " omega " << w;
    }
  }
}

TEST(DirectDamped, LocalDampingModelRejectsTheInextensibleRingAndBadBeta) {
  TireParams p = preset("bohm");
  FrfOptions o;
  o.damping = DampingModel::local;
  EXPECT_THROW(FrfModel(p, o), InputError);
  o.ring = RingType::extensible;
  o.ring_damping_s = -1e-5;
  EXPECT_THROW(FrfModel(p, o), InputError);
  FrfOptions t;
  t.ring = RingType::extensible;
  t.ring_damping_s = 1e-5;  // beta with the thesis model
  EXPECT_THROW(FrfModel(p, t), InputError);
  EXPECT_EQ(parse_damping_model("local"), DampingModel::local);
}

}  // namespace
}  // namespace ringtire
