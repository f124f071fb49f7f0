// Receptance synthesis of Ch. 7: the generic partitioned solve against the closed forms
// (7.15)-(7.22), and the resonance/antiresonance statements of Section 7.5.
#include <ringtire/frf_functions.h>
#include <ringtire/synthesis.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

#include <ringtire/transfer.h>

namespace ringtire {
namespace {

Matrix5c free_h(const FrfModel& m, double w) {
  FrfWorkspace ws(m);
  TransferMatrix t;
  evaluate_transfer(m, ws, w, t);
  return t.T;
}

// Two formulations of the same linear algebra; rounding only.
constexpr double kTolForms = 1e-10;

TEST(Synthesis, GenericPartitionedSolveEqualsTheClosedForms) {
  const TireParams p = preset("bohm");
  for (const auto damping : {DampingModel::thesis, DampingModel::relative}) {
    FrfOptions o;
    o.Omega_rad_s = 100.0;
    o.damping = damping;
    const FrfModel m(p, o);
    for (const double w : {40.0, 300.0, 777.0, 2100.0}) {
      const Matrix5c H = free_h(m, w);
      const auto c = case_functions_closed_form(H);
      const auto g = case_functions_generic(H);
      for (const auto f :
           {CaseFunction::Ha1, CaseFunction::Ha2, CaseFunction::Hb1, CaseFunction::Hb2,
            CaseFunction::Hb3, CaseFunction::Hg1, CaseFunction::Hg2, CaseFunction::Hg3}) {
        EXPECT_LT(std::abs(c.get(f) - g.get(f)), kTolForms * std::abs(c.get(f)))
            << static_cast<int>(f) << " at " << w;
      }
    }
  }
}

TEST(Synthesis, FixedAxleGivesEquation712) {
  // Eq. (7.12): with x = z = 0 the treadband driving point becomes H11 - H14^2/H44 and
  // H22 - H25^2/H55
  const TireParams p = preset("bohm");
  const FrfModel m(p, FrfOptions{});
  const Matrix5c H = free_h(m, 450.0);
  constexpr auto D = Prescribed::displacement;
  constexpr auto F = Prescribed::force;
  Vector5c in = Vector5c::Zero();
  in[1] = 1.0;  // unit p_w
  const auto r = synthesize(H, {F, F, F, D, D}, in);
  const cdouble ref = H(1, 1) - H(1, 4) * H(1, 4) / H(4, 4);
  EXPECT_LT(std::abs(r.u[1] - ref), kTolForms * std::abs(ref));
  EXPECT_TRUE(r.finite);
}

TEST(Synthesis, NonRotatingCrossFunctionsVanish) {
  const TireParams p = preset("bohm");
  const FrfModel m(p, FrfOptions{});
  for (const double w : {50.0, 600.0, 1800.0}) {
    const Matrix5c H = free_h(m, w);
    const auto g = case_functions_generic(H);
    // H12 = 0 exactly at Omega = 0, so the longitudinal responses to vertical inputs vanish
    EXPECT_LT(std::abs(g.Ha2), 1e-14 * std::abs(g.Ha1));
    EXPECT_LT(std::abs(g.Hb2), 1e-14 * std::abs(g.Hb1));
    // Theta_r / W on the scale F / W x Theta_r / F
    EXPECT_LT(std::abs(g.Hb3), 1e-14 * std::abs(g.Hb1) * std::abs(H(2, 0)));
    EXPECT_LT(std::abs(g.Hg2), 1e-14 * std::abs(g.Hg1));
  }
}

TEST(Synthesis, NamedCaseFunctionsOfTheRotatingExtensibleRingUseTheFullMatrix) {
  // docs/errata.md, D1: the rotating extensible ring has H23 = -H32 != 0 (and small H15, H24,
  // H45), which the closed forms (7.15)-(7.22) drop; evaluate_named must use the general synthesis.
  const TireParams p = preset("bohm");
  FrfOptions o;
  o.ring = RingType::extensible;
  o.Omega_rad_s = 100.0;
  const FrfModel m(p, o);
  FrfWorkspace ws(m);
  const auto fns = resolve_functions({"Hb3", "Hg1"}, o);
  std::vector<cdouble> v(2);
  const double w = 60.0;
  evaluate_named(m, ws, w, fns, Quantity::receptance, v);
  const Matrix5c H = free_h(m, w);
  EXPECT_GT(std::abs(H(1, 2)), 1e-3 * std::abs(H(1, 1)));  // H23 is not zero
  const auto g = case_functions_generic(H);
  EXPECT_LT(std::abs(v[0] - g.Hb3), kTolForms * std::abs(g.Hb3));
  EXPECT_LT(std::abs(v[1] - g.Hg1), kTolForms * std::abs(g.Hg1));
  EXPECT_GT(std::abs(case_functions_closed_form(H).Hb3 - g.Hb3), 0.1 * std::abs(g.Hb3));
}

// ---- the alpha_ij of Eq. (7.14) -----------------------------------------------------------------

// The free-system H of the in-extensible ring at speed and of the rotating extensible ring, whose
// H15, H23, H24, H45 are not zero (docs/errata.md, D1).
std::vector<Matrix5c> alpha_test_matrices() {
  const TireParams p = preset("bohm");
  std::vector<Matrix5c> out;
  for (const auto ring : {RingType::inextensible, RingType::extensible}) {
    FrfOptions o;
    o.ring = ring;
    o.Omega_rad_s = 100.0;
    const FrfModel m(p, o);
    for (const double w : {40.0, 300.0, 777.0, 2100.0}) out.push_back(free_h(m, w));
  }
  return out;
}

TEST(Alpha, EachColumnIsTheGenericSynthesisOfAUnitInput) {
  // Eq. (7.14) column j: the response to V, W, T, F_x, F_z = e_j with v, w prescribed; the
  // generic synthesis solves the partition by an LU factorization instead of the block formula.
  constexpr auto D = Prescribed::displacement;
  constexpr auto F = Prescribed::force;
  for (const Matrix5c& H : alpha_test_matrices()) {
    const AlphaMatrix al = alpha_matrix(H);
    ASSERT_TRUE(al.finite);
    for (int j = 0; j < 5; ++j) {
      Vector5c in = Vector5c::Zero();
      in[j] = 1.0;
      const auto r = synthesize(H, {D, D, F, F, F}, in);
      const Vector5c ref(r.f[0], r.f[1], r.u[2], r.u[3], r.u[4]);
      for (int i = 0; i < 5; ++i) {
        EXPECT_LT(std::abs(al.a(i, j) - ref[i]), kTolForms * std::abs(ref[i]) + 1e-300)
            << "alpha_" << i + 1 << j + 1;
      }
    }
  }
}

TEST(Alpha, GivesTheCaseFunctionsOfEquations715To722) {
  // Eqs. (7.15), (7.16): H_alpha1 = alpha52, H_alpha2 = alpha42; Eqs. (7.17)-(7.19) from the
  // alpha_ij; and with V = W = 0, Eq. (7.14) gives Case III directly: H_gamma1 = alpha55,
  // H_gamma2 = alpha45, H_gamma3 = alpha44 (Eqs. 7.20-7.22). Reference: the generic synthesis.
  for (const Matrix5c& H : alpha_test_matrices()) {
    const AlphaMatrix a = alpha_matrix(H);
    const auto g = case_functions_generic(H);
    const cdouble d2 = case2_determinant(H);
    const cdouble hb1 = (a(5, 4) * a(4, 2) - a(4, 4) * a(5, 2)) / d2;
    const cdouble hb2 = (a(4, 5) * a(5, 2) - a(5, 5) * a(4, 2)) / d2;
    const std::pair<cdouble, cdouble> pairs[] = {
        {a(5, 2), g.Ha1}, {a(4, 2), g.Ha2}, {hb1, g.Hb1},       {hb2, g.Hb2},
        {a(3, 2) + a(3, 4) * hb2 + a(3, 5) * hb1, g.Hb3},      {a(5, 5), g.Hg1},
        {a(4, 5), g.Hg2}, {a(4, 4), g.Hg3}};
    // the cross functions vanish at Omega = 0 only; here they are all non-zero
    for (const auto& [v, ref] : pairs) EXPECT_LT(std::abs(v - ref), kTolForms * std::abs(ref));
  }
}

TEST(Alpha, CaseTwoDeterminantIsTheRatioOfTheConstraintDeterminants) {
  // Schur complement: det H_{(v,w,x,z)} = det H_bb det(alpha_{(x,z)}), so the Case II determinant
  // is the 4x4 determinant of the constrained DOFs divided by H11 H22 - H12 H21. The 4x4
  // determinant comes from Eigen's LU, independent of the block formula.
  for (const Matrix5c& H : alpha_test_matrices()) {
    const int idx[4] = {0, 1, 3, 4};
    Eigen::Matrix4cd H4;
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) H4(i, j) = H(idx[i], idx[j]);
    }
    const cdouble ref = H4.determinant() / contact_determinant(H);
    EXPECT_LT(std::abs(case2_determinant(H) - ref), kTolForms * std::abs(ref));
  }
}

TEST(Alpha, SingularContactBlockIsAStatusNotAThrow) {
  Matrix5c H = Matrix5c::Identity();
  H(0, 0) = 0.0;
  H(1, 1) = 0.0;  // H11 H22 - H12 H21 = 0
  EXPECT_FALSE(alpha_matrix(H).finite);
  EXPECT_TRUE(std::isnan(case2_determinant(H).real()));
}

TEST(Alpha, NamedDeterminantsAreTheSynthesisDeterminants) {
  const TireParams p = preset("bohm");
  for (const auto ring : {RingType::inextensible, RingType::extensible}) {
    FrfOptions o;
    o.ring = ring;
    o.Omega_rad_s = 100.0;
    const FrfModel m(p, o);
    FrfWorkspace ws(m);
    const auto fns = resolve_functions({"det", "det_alpha", "H22"}, o);
    const double w = 333.0;
    std::vector<cdouble> v(3), mob(3);
    ASSERT_TRUE(evaluate_named(m, ws, w, fns, Quantity::receptance, v));
    ASSERT_TRUE(evaluate_named(m, ws, w, fns, Quantity::mobility, mob));
    const Matrix5c H = free_h(m, w);
    EXPECT_LT(std::abs(v[0] - contact_determinant(H)), kTolForms * std::abs(v[0]));
    EXPECT_LT(std::abs(v[1] - case2_determinant(H)), kTolForms * std::abs(v[1]));
    // a product of two receptances: the mobility carries (j omega)^2 = -omega^2
    EXPECT_LT(std::abs(mob[0] + w * w * v[0]), kTolForms * std::abs(mob[0]));
    EXPECT_EQ(function_unit(*fns[0], Quantity::receptance), "m^2/N^2");
    EXPECT_EQ(function_unit(*fns[1], Quantity::mobility), "m^2/(N^2 s^2)");
  }
}

// ---- Section 7.5 --------------------------------------------------------------------------------
//
// Undamped (lambda = 0) every function below is real on the real frequency axis: at Omega = 0
// trivially, at speed because H12 = -H21 is imaginary while H11, H22, H41, H52, ... are real. So
// resonances (poles of Y, zeros of 1/Y) and antiresonances (zeros of X) are sign changes of real
// functions, found by bisection to 1e-10 rad/s: an exact comparison, not a peak-picking one.

using Fn = std::function<double(double)>;

// Zeros of g on [lo, hi]: sign changes on the grid, bisected; a sign change through a pole (|g|
// grows towards the crossing) is dropped. Whether |g| fell is read at the final bracket's ends,
// not at its midpoint: within 1e-10 rad/s of a resonance the partitioned solve behind g may
// overflow, so the value at one point there says nothing.
std::vector<double> zeros_of(const Fn& g, double lo, double hi, double step) {
  std::vector<double> out;
  double a = lo, ga = g(a);
  for (double b = lo + step; b <= hi; b += step) {
    const double gb = g(b);
    if (std::isfinite(ga) && std::isfinite(gb) && (ga < 0.0) != (gb < 0.0)) {
      double x0 = a, x1 = b, g0 = ga, g1 = gb;
      for (int it = 0; it < 100 && x1 - x0 > 1e-10; ++it) {
        const double xm = 0.5 * (x0 + x1), gm = g(xm);
        if ((gm < 0.0) == (g0 < 0.0)) {
          x0 = xm;
          g0 = gm;
        } else {
          x1 = xm;
          g1 = gm;
        }
      }
      const double ends = std::max(std::abs(g0), std::abs(g1));
      if (ends < std::min(std::abs(ga), std::abs(gb))) out.push_back(0.5 * (x0 + x1));
    }
    a = b;
    ga = gb;
  }
  return out;
}

// Rounding only: the undamped functions are evaluated in double precision on both sides.
constexpr double kTolCoincide = 1e-6;                     // rad/s
constexpr double kLo = 20.0, kHi = 2500.0, kStep = 0.25;  // rad/s

struct Section75 : ::testing::Test {
  TireParams p = [] {
    TireParams q = preset("bohm");
    q.lambda = 0.0;
    return q;
  }();
  static Fn real_of(const FrfModel& m, std::function<cdouble(const Matrix5c&)> pick) {
    return [&m, pick](double w) { return pick(free_h(m, w)).real(); };
  }
  static Fn inverse_of(const FrfModel& m, std::function<cdouble(const Matrix5c&)> pick) {
    return [&m, pick](double w) { return (1.0 / pick(free_h(m, w))).real(); };
  }
  static std::function<cdouble(const Matrix5c&)> case_fn(CaseFunction f) {
    return [f](const Matrix5c& H) { return case_functions_generic(H).get(f); };
  }
};

// A pole of Y at x: |Y(x)| exceeds its values 1 rad/s to either side by this factor. At a zero
// of X bisected to 1e-10 rad/s the undamped |Y| is ~1e8 times its background.
constexpr double kPoleContrast = 1e4;

void expect_poles_at(const Fn& abs_y, const std::vector<double>& xs, const char* what) {
  for (const double x : xs) {
    EXPECT_GT(abs_y(x), kPoleContrast * std::max(abs_y(x - 1.0), abs_y(x + 1.0)))
        << what << " has no pole at " << x << " rad/s";
  }
}
// Every element of found lies within tol of an element of ref.
void expect_subset(const std::vector<double>& found, const std::vector<double>& ref, double tol,
                   const char* what) {
  for (const double x : found) {
    double best = std::numeric_limits<double>::infinity();
    for (const double r : ref) best = std::min(best, std::abs(x - r));
    EXPECT_LT(best, tol) << what << " pole at " << x << " rad/s";
  }
}
// X vanishes at each x: |X(x)| is below its values 1 rad/s to either side by kPoleContrast.
void expect_zeros_at(const Fn& abs_x, const std::vector<double>& xs, const char* what) {
  for (const double x : xs) {
    EXPECT_LT(kPoleContrast * abs_x(x), std::min(abs_x(x - 1.0), abs_x(x + 1.0)))
        << what << " does not vanish at " << x << " rad/s";
  }
}
Fn abs_of(const FrfModel& m, std::function<cdouble(const Matrix5c&)> pick) {
  return [&m, pick](double w) { return std::abs(pick(free_h(m, w))); };
}

TEST_F(Section75, AlphaOneAndGammaOneResonateAtEveryAntiresonanceOfH22) {
  const FrfModel m(p, FrfOptions{});
  const auto anti =
      zeros_of(real_of(m, [](const Matrix5c& H) { return H(1, 1); }), kLo, kHi, kStep);
  ASSERT_GE(anti.size(), 8u);
  const auto a1 = zeros_of(inverse_of(m, case_fn(CaseFunction::Ha1)), kLo, kHi, kStep);
  ASSERT_EQ(a1.size(), anti.size());
  for (std::size_t i = 0; i < anti.size(); ++i) {
    EXPECT_NEAR(a1[i], anti[i], kTolCoincide) << "H_alpha1 pole " << i;
  }
  // H_gamma1 = H55 - H52^2/H22 has a zero within a few 1e-3 rad/s of each pole at the higher
  // orders, so its poles are checked at the antiresonances directly (all of them, the second
  // included: docs/errata.md, entry T4), and every pole the grid does resolve is one of them.
  expect_poles_at(abs_of(m, case_fn(CaseFunction::Hg1)), anti, "H_gamma1");
  expect_subset(zeros_of(inverse_of(m, case_fn(CaseFunction::Hg1)), kLo, kHi, kStep), anti,
                kTolCoincide, "H_gamma1");
}

// Section 7.5: the higher peaks of H_beta1 approach the H22 antiresonances (about 1 rad/s, bohm).
constexpr double kTolBeta1 = 1.5;  // rad/s

TEST_F(Section75, BetaOneLacksTheLowestPeakAndApproachesTheHigherAntiresonances) {
  const FrfModel m(p, FrfOptions{});
  const auto anti =
      zeros_of(real_of(m, [](const Matrix5c& H) { return H(1, 1); }), kLo, kHi, kStep);
  const auto b1 = zeros_of(inverse_of(m, case_fn(CaseFunction::Hb1)), kLo, kHi, kStep);
  ASSERT_GE(anti.size(), 8u);
  ASSERT_EQ(b1.size() + 1, anti.size());
  EXPECT_GT(b1[0], anti[0] + 10.0);  // no pole at the lowest antiresonance
  EXPECT_GT(std::abs(b1[0] - anti[1]),
            kTolBeta1);  // the first pole is elsewhere (docs/errata.md, T5)
  for (std::size_t i = 2; i < anti.size(); ++i) {
    EXPECT_LT(b1[i - 1], anti[i]) << "from below, pole " << i;
    EXPECT_NEAR(b1[i - 1], anti[i], kTolBeta1) << "pole " << i;
  }
}

TEST_F(Section75, GammaThreeResonatesAtTheAntiresonancesOfH11) {
  const FrfModel m(p, FrfOptions{});
  const auto anti =
      zeros_of(real_of(m, [](const Matrix5c& H) { return H(0, 0); }), kLo, kHi, kStep);
  ASSERT_GE(anti.size(), 5u);
  expect_poles_at(abs_of(m, case_fn(CaseFunction::Hg3)), anti, "H_gamma3");
  expect_subset(zeros_of(inverse_of(m, case_fn(CaseFunction::Hg3)), kLo, kHi, kStep), anti,
                kTolCoincide, "H_gamma3");
}

TEST_F(Section75, AtSpeedTheResonancesSitAtTheZerosOfTheConstraintDeterminants) {
  FrfOptions o;
  o.Omega_rad_s = 100.0;
  const FrfModel m(p, o);
  auto det_bb = [](const Matrix5c& H) { return H(0, 0) * H(1, 1) - H(0, 1) * H(1, 0); };
  const auto zeros = zeros_of(real_of(m, det_bb), kLo, kHi, kStep);
  ASSERT_GE(zeros.size(), 10u);
  for (const auto f : {CaseFunction::Ha1, CaseFunction::Hg1}) {
    expect_poles_at(abs_of(m, case_fn(f)), zeros, f == CaseFunction::Ha1 ? "H_alpha1" : "H_gamma1");
    // and conversely every pole the grid resolves is a zero of the determinant (a list
    // comparison would miss zeros that sit next to a pole of the determinant)
    expect_zeros_at(abs_of(m, det_bb), zeros_of(inverse_of(m, case_fn(f)), kLo, kHi, kStep),
                    "H11 H22 - H12 H21");
  }
  // Case II: alpha44 alpha55 - alpha45 alpha54 of Eq. (7.17)
  auto det_alpha = [](const Matrix5c& H) {
    const cdouble d = H(0, 0) * H(1, 1) - H(0, 1) * H(1, 0);
    const cdouble a44 = H(3, 3) - H(3, 0) * H(1, 1) * H(0, 3) / d;
    const cdouble a45 = H(3, 0) * H(0, 1) * H(1, 4) / d;
    const cdouble a54 = H(4, 1) * H(1, 0) * H(0, 3) / d;
    const cdouble a55 = H(4, 4) - H(4, 1) * H(0, 0) * H(1, 4) / d;
    return a44 * a55 - a45 * a54;
  };
  const auto zeros2 = zeros_of(real_of(m, det_alpha), kLo, kHi, kStep);
  const auto poles2 = zeros_of(inverse_of(m, case_fn(CaseFunction::Hb1)), kLo, kHi, kStep);
  ASSERT_GE(zeros2.size(), 8u);
  expect_poles_at(abs_of(m, case_fn(CaseFunction::Hb1)), zeros2, "H_beta1");
  expect_zeros_at(abs_of(m, det_alpha), poles2, "alpha44 alpha55 - alpha45 alpha54");
}

}  // namespace
}  // namespace ringtire
