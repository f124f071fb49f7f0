// Natural frequencies and modes (thesis Ch. 3) against the printed Table 3.2, the closed forms of
// the in-extensible ring (Eqs. 3.29-3.31), the printed characteristic polynomials (3.13)-(3.15),
// the limit EA -> infinity and the symmetries of Sections 3.6 and 3.7.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <ringtire/modes.h>
#include "solver/ring_coefficients.h"
#include "tests/test_support.h"

namespace ringtire {
namespace {

// Table 3.2 is printed with two decimals: a reproduction must agree to half a unit of the last
// digit, plus a little for the rounding of the printed inputs.
constexpr double kTable32TolRadS = 0.01;
// Two formulations of the same root (eigenproblem vs polynomial or closed form) in double
// precision: the polished roots agree to near machine precision relative to the root size.
constexpr double kSameRootRelTol = 1e-10;

std::vector<NaturalFrequency> flexible(const std::vector<NaturalFrequency>& all,
                                       FrequencySet set) {
  std::vector<NaturalFrequency> out;
  for (const auto& f : all) {
    if (f.set == set) out.push_back(f);
  }
  return out;
}

double root_of(const std::vector<NaturalFrequency>& all, FrequencySet set, Branch branch) {
  for (const auto& f : all) {
    if (f.set == set && f.branch == branch) return f.omega_rad_s;
  }
  ADD_FAILURE() << "no " << to_string(set) << " " << to_string(branch) << " root";
  return NAN;
}

// The pressure-term setting under which Table 3.2 was computed (docs/errata.md, entry 1).
PressureTerm table_32_pressure(int n) {
  return n >= 2 ? PressureTerm::omitted : PressureTerm::follower;
}

TEST(Modes, ReproducesTable32ForFixedAndFreeWheel) {
  const auto ref = test::read_reference_csv("table_3_2_natural_frequencies.csv");
  ASSERT_EQ(ref.rows.size(), 15u);
  const TireParams p = preset("bohm");
  for (std::size_t i = 0; i < ref.rows.size(); ++i) {
    const double Omega = ref.num(i, "Omega");
    const int n = static_cast<int>(ref.num(i, "n"));
    ModeOptions opt;
    opt.ring = RingType::inextensible;
    opt.pressure = table_32_pressure(n);
    opt.wheel = WheelType::fixed;
    const auto fixed = natural_frequencies(p, opt, n, Omega);
    opt.wheel = WheelType::free;
    const auto free = natural_frequencies(p, opt, n, Omega);
    SCOPED_TRACE("Omega = " + std::to_string(Omega) + ", n = " + std::to_string(n));
    EXPECT_NEAR(root_of(fixed, FrequencySet::low, Branch::forward), ref.num(i, "fixed_forward"),
                kTable32TolRadS);
    EXPECT_NEAR(-root_of(fixed, FrequencySet::low, Branch::backward),
                ref.num(i, "fixed_backward"), kTable32TolRadS);
    EXPECT_NEAR(root_of(free, FrequencySet::low, Branch::forward), ref.num(i, "free_forward"),
                kTable32TolRadS);
    EXPECT_NEAR(-root_of(free, FrequencySet::low, Branch::backward), ref.num(i, "free_backward"),
                kTable32TolRadS);
  }
}

TEST(Modes, ExtensibleEigenproblemRootsEqualThePrintedPolynomialRoots) {
  TireParams p = preset("bohm");
  for (PressureTerm pressure : {PressureTerm::follower, PressureTerm::omitted}) {
    for (WheelType wheel : {WheelType::fixed, WheelType::free}) {
      for (double Omega : {0.0, 50.0, 100.0, 200.0}) {
        for (int n : {0, 1, 2, 3, 4, 5, 8, 20, 60, 200}) {
          ModeOptions opt;
          opt.ring = RingType::extensible;
          opt.wheel = wheel;
          opt.pressure = pressure;
          const auto eig = natural_frequencies(p, opt, n, Omega);
          auto poly = polynomial_roots(characteristic_polynomial(p, pressure, wheel, n, Omega));
          std::sort(poly.begin(), poly.end(),
                    [](auto a, auto b) { return a.real() < b.real(); });
          SCOPED_TRACE(std::string(to_string(pressure)) + " " + to_string(wheel) +
                       " Omega=" + std::to_string(Omega) + " n=" + std::to_string(n));
          // Every eigenproblem root (rigid ones with their multiplicity 2) is a polynomial root.
          std::size_t expected = 0;
          for (const auto& f : eig) expected += f.set == FrequencySet::rigid ? 2 : 1;
          ASSERT_EQ(poly.size(), expected);
          double scale = 0.0;
          for (const auto& r : poly) scale = std::max(scale, std::abs(r));
          for (const auto& f : eig) {
            double best = INFINITY;
            for (const auto& r : poly) best = std::min(best, std::abs(r - f.omega_rad_s));
            // rigid double roots are resolved by the polynomial only to sqrt(eps)
            const double tol = f.set == FrequencySet::rigid ? 1e-6 * scale : kSameRootRelTol * scale;
            EXPECT_LT(best, tol) << "root " << f.omega_rad_s;
            EXPECT_EQ(f.growth_rad_s, 0.0);
          }
        }
      }
    }
  }
}

TEST(Modes, InextensibleRootsEqualTheClosedForms329To331) {
  const TireParams p = preset("bohm");
  const double rA = p.rhoA;
  const double R4 = std::pow(p.R, 4);
  const double pb = p.p0 * p.b / p.R;
  for (double Omega : {0.0, 30.0, 100.0, 250.0}) {
    ModeOptions opt;  // in-extensible, free wheel, follower term, rotating frame
    for (int n = 2; n <= 200; n += (n < 10 ? 1 : 47)) {
      const double n2 = double(n) * n;
      // Eq. (3.29)
      const double inner =
          (((p.EI / R4 + rA * Omega * Omega / (1 + n2)) * (1 - n2) - pb) * n2 * (1 - n2) + p.kv +
           p.kw * n2) / (rA * (1 + n2));
      const double centre = 2 * n * Omega / (1 + n2);
      const auto f = natural_frequencies(p, opt, n, Omega);
      const double tol = kSameRootRelTol * std::sqrt(inner);
      EXPECT_NEAR(root_of(f, FrequencySet::low, Branch::forward), centre + std::sqrt(inner), tol);
      EXPECT_NEAR(root_of(f, FrequencySet::low, Branch::backward), centre - std::sqrt(inner), tol);
    }
    // Eq. (3.30), n = 1, free wheel
    const double c1 = std::sqrt((2 * M_PI * p.R * rA + p.m) * (p.kw + p.kv) / (2 * rA * p.m));
    const auto f1 = natural_frequencies(p, opt, 1, Omega);
    EXPECT_NEAR(root_of(f1, FrequencySet::low, Branch::forward), Omega + c1, kSameRootRelTol * c1);
    EXPECT_NEAR(root_of(f1, FrequencySet::low, Branch::backward), Omega - c1, kSameRootRelTol * c1);
    EXPECT_DOUBLE_EQ(root_of(f1, FrequencySet::rigid, Branch::forward), Omega);
    // Eq. (3.31), n = 0, free wheel: independent of Omega
    const double c0 = std::sqrt((p.Ir + 2 * M_PI * rA * std::pow(p.R, 3)) / (p.Ir * rA) * p.kv);
    const auto f0 = natural_frequencies(p, opt, 0, Omega);
    EXPECT_NEAR(root_of(f0, FrequencySet::low, Branch::forward), c0, kSameRootRelTol * c0);
    EXPECT_DOUBLE_EQ(root_of(f0, FrequencySet::rigid, Branch::forward), 0.0);
  }
}

TEST(Modes, ExtensibleLowSetTendsToTheInextensibleRingAsEAGrows) {
  // Section 3.4.1: the low set approaches the in-extensible frequencies with an error of order
  // 1/K_e ~ R^2/EA, so ten times EA must give about a tenth of the difference.
  TireParams p = preset("bohm");
  for (int n : {0, 1, 2, 3, 5}) {
    for (Branch br : {Branch::forward, Branch::backward}) {
      ModeOptions in;
      ModeOptions ex;
      ex.ring = RingType::extensible;
      const double target = root_of(natural_frequencies(p, in, n, 50.0), FrequencySet::low, br);
      std::vector<double> diff;
      for (double EA : {1e8, 1e9, 1e10}) {
        p.EA = EA;
        diff.push_back(
            std::abs(root_of(natural_frequencies(p, ex, n, 50.0), FrequencySet::low, br) - target));
      }
      SCOPED_TRACE("n = " + std::to_string(n) + " " + to_string(br));
      EXPECT_LT(diff[2], 0.05);  // rad/s, at EA = 1e10 N
      EXPECT_NEAR(diff[1] / diff[0], 0.1, 0.02);
      EXPECT_NEAR(diff[2] / diff[1], 0.1, 0.02);
    }
  }
}

TEST(Modes, NoBifurcationAtZeroSpeed) {
  // Section 3.6: at Omega = 0 the characteristic equations are polynomials in omega^2.
  TireParams p = preset("bohm");
  for (RingType ring : {RingType::inextensible, RingType::extensible}) {
    for (WheelType wheel : {WheelType::fixed, WheelType::free}) {
      for (int n = 0; n <= 8; ++n) {
        ModeOptions opt;
        opt.ring = ring;
        opt.wheel = wheel;
        const auto f = natural_frequencies(p, opt, n, 0.0);
        for (FrequencySet set : {FrequencySet::low, FrequencySet::high}) {
          const auto roots = flexible(f, set);
          for (std::size_t i = 0; i < roots.size(); ++i) {
            EXPECT_NEAR(roots[i].omega_rad_s, -roots[roots.size() - 1 - i].omega_rad_s,
                        kSameRootRelTol * std::abs(roots[i].omega_rad_s));
          }
        }
      }
    }
  }
}

TEST(Modes, WheelDegreesOfFreedomChangeOnlyOrdersZeroAndOne) {
  // Section 3.7.
  const TireParams p = preset("bohm");
  for (RingType ring : {RingType::inextensible, RingType::extensible}) {
    for (double Omega : {0.0, 100.0}) {
      for (int n = 0; n <= 10; ++n) {
        ModeOptions fixed;
        fixed.ring = ring;
        fixed.wheel = WheelType::fixed;
        ModeOptions free = fixed;
        free.wheel = WheelType::free;
        const double a = root_of(natural_frequencies(p, fixed, n, Omega), FrequencySet::low,
                                 Branch::forward);
        const double b = root_of(natural_frequencies(p, free, n, Omega), FrequencySet::low,
                                 Branch::forward);
        if (n <= 1) {
          EXPECT_GT(std::abs(a - b), 10.0) << "n = " << n;
        } else {
          EXPECT_EQ(a, b) << "n = " << n;
        }
      }
    }
  }
}

TEST(Modes, NonRotatingFirstOrderFrequencyDoesNotDependOnSpeed) {
  // Section 3.6: with omega' = omega - n Omega (Eq. 3.24) the n = 1 roots of Eq. (3.30) are
  // +-omega_1^0 at every speed.
  const TireParams p = preset("bohm");
  ModeOptions opt;
  opt.frame = Frame::nonrotating;
  const auto f0 = natural_frequencies(p, opt, 1, 0.0);
  for (double Omega : {25.0, 100.0, 400.0, 800.0}) {
    const auto f = natural_frequencies(p, opt, 1, Omega);
    for (Branch br : {Branch::forward, Branch::backward}) {
      EXPECT_NEAR(root_of(f, FrequencySet::low, br), root_of(f0, FrequencySet::low, br),
                  kSameRootRelTol * 600.0);
    }
    EXPECT_NEAR(root_of(f, FrequencySet::rigid, Branch::forward), 0.0, 1e-12);
  }
}

TEST(Modes, BackwardBranchHasItsMinimumAtTheSpeedOfEquation332) {
  const TireParams p = preset("bohm");
  const double rA = p.rhoA;
  const double R4 = std::pow(p.R, 4);
  const double pb = p.p0 * p.b / p.R;
  ModeOptions opt;
  for (int n = 2; n <= 6; ++n) {
    const double n2 = double(n) * n;
    // Eq. (3.32)
    const double Omega_min = std::sqrt(
        4 * (1 + n2) / (rA * std::pow(1 - n2, 2) * n2 * (n2 * n2 - 2 * n2 - 3)) *
        ((p.EI / R4 * (1 - n2) - pb) * n2 * (1 - n2) + p.kv + p.kw * n2));
    // Golden-section search of |omega_backward(Omega)| on the solver.
    auto mag = [&](double Omega) {
      return std::abs(root_of(natural_frequencies(p, opt, n, Omega), FrequencySet::low,
                              Branch::backward));
    };
    double a = 0.0;
    double b = 3.0 * Omega_min;
    const double g = (std::sqrt(5.0) - 1.0) / 2.0;
    double c = b - g * (b - a);
    double d = a + g * (b - a);
    for (int it = 0; it < 80; ++it) {
      if (mag(c) < mag(d)) {
        b = d;
      } else {
        a = c;
      }
      c = b - g * (b - a);
      d = a + g * (b - a);
    }
    // a flat minimum: locating it from function values is good to ~sqrt(eps) relative
    EXPECT_NEAR(0.5 * (a + b), Omega_min, 1e-5 * Omega_min) << "n = " << n;
  }
}

TEST(Modes, ModeShapeRatiosAgreeWithEquations316To318) {
  const TireParams p = preset("bohm");
  for (double Omega : {0.0, 80.0}) {
    ModeOptions opt;
    opt.ring = RingType::extensible;
    for (int n = 0; n <= 4; ++n) {
      for (WheelType wheel : {WheelType::fixed, WheelType::free}) {
        opt.wheel = wheel;
        const ExtensibleStiffness k = extensible_stiffness(p, opt.pressure, n, Omega);
        const double g12 = -2.0 * p.rhoA * Omega;
        for (const auto& f : natural_frequencies(p, opt, n, Omega)) {
          if (f.set == FrequencySet::rigid) continue;
          const NaturalMode mode = natural_mode(p, opt, n, Omega, f);
          const double w = f.omega_rad_s;
          // the null vector solves Eq. (3.11)
          const ModalBlock b = modal_block(p, opt, n, Omega);
          Eigen::VectorXcd x(b.M.rows());
          x(0) = mode.A;
          x(1) = mode.B;
          if (x.size() > 2) x(2) = mode.C;
          EXPECT_LT((b.at(w) * x).norm(), 1e-9 * b.K.norm());
          if (wheel == WheelType::fixed && n >= 1) {
            // Eq. (3.16), first expression, and the second one with the sign of docs/errata.md
            const double D1 = -(-p.rhoA * w * w + k.k11) / (g12 * w + k.k12);
            const double D2 = -(g12 * w + k.k12) / (-p.rhoA * w * w + k.k22);
            EXPECT_NEAR(mode.D, D1, 1e-8 * (1.0 + std::abs(D1)));
            EXPECT_NEAR(mode.D, D2, 1e-8 * (1.0 + std::abs(D2)));
          }
        }
      }
    }
  }
  // Section 3.9: at Omega = 0 the n = 0 modes are the breathing mode (D = 0) and the rotational
  // mode (1/D = 0).
  ModeOptions opt;
  opt.ring = RingType::extensible;
  const auto f0 = natural_frequencies(p, opt, 0, 0.0);
  const auto breathing = natural_mode(p, opt, 0, 0.0, flexible(f0, FrequencySet::high).back());
  const auto rotational = natural_mode(p, opt, 0, 0.0, flexible(f0, FrequencySet::low).back());
  EXPECT_NEAR(breathing.D, 0.0, 1e-12);
  EXPECT_TRUE(std::isinf(rotational.D));
}

TEST(Modes, InextensibleModesSatisfyTheInextensibilityCondition) {
  // Eq. (2.24), w = -dv/dtheta, gives D = -1/n; the sampled shapes satisfy it pointwise.
  const TireParams p = preset("bohm");
  ModeOptions opt;
  for (int n = 1; n <= 4; ++n) {
    for (const auto& f : natural_frequencies(p, opt, n, 100.0)) {
      if (f.set == FrequencySet::rigid) continue;
      const NaturalMode mode = natural_mode(p, opt, n, 100.0, f);
      EXPECT_NEAR(mode.D, -1.0 / n, 1e-12);
      const SampledShape s = sample_mode_shape(mode, 721);
      const double h = s.theta_rad[1] - s.theta_rad[0];
      for (std::size_t i = 1; i + 1 < s.w.size(); ++i) {
        const double dv = (s.v[i + 1] - s.v[i - 1]) / (2 * h);
        EXPECT_NEAR(s.w[i], -dv, 1e-3);  // central difference error ~ n^3 h^2
      }
    }
  }
}

TEST(Modes, FreeWheelTranslatesInTheFirstOrderMode) {
  // Eq. (3.22c): in the flexible n = 1 mode the wheel moves against the ring (E of opposite sign
  // to the ring's radial amplitude), and x*, z* trace a circle as time goes on.
  const TireParams p = preset("bohm");
  ModeOptions opt;
  const auto f = natural_frequencies(p, opt, 1, 0.0);
  const NaturalMode mode = natural_mode(p, opt, 1, 0.0, flexible(f, FrequencySet::low).back());
  EXPECT_LT(mode.E, 0.0);
  const auto s0 = sample_mode_shape(mode, 8, 0.0);
  const auto s1 = sample_mode_shape(mode, 8, 0.25 * 2 * M_PI / mode.frequency.omega_rad_s);
  EXPECT_NEAR(std::hypot(s0.x, s0.z), std::hypot(s1.x, s1.z), 1e-12);
  EXPECT_NEAR(s1.x, 0.0, 1e-12);
}

TEST(Modes, HighOrdersUpTo200KeepFullAccuracy) {
  const TireParams p = preset("bohm");
  ModeOptions opt;
  for (int n : {100, 150, 200}) {
    const InextensibleModal c = inextensible_modal(p, opt.pressure, Frame::rotating, n, 0.0);
    const double exact = std::sqrt(c.k / c.m);  // Eq. (3.29) at Omega = 0
    const auto f = natural_frequencies(p, opt, n, 0.0);
    EXPECT_NEAR(root_of(f, FrequencySet::low, Branch::forward), exact, kSameRootRelTol * exact);
    EXPECT_GT(exact, 5e4);  // n^2 growth: the check covers a wide dynamic range
  }
}

TEST(Modes, FreeZerothOrderHasNoRigidRotationWithoutTheFollowerTerm) {
  // docs/errata.md: the omega^2 factor of Eq. (3.15) needs the follower pressure term.
  const TireParams p = preset("bohm");
  ModeOptions opt;
  opt.ring = RingType::extensible;
  opt.pressure = PressureTerm::omitted;
  const auto f = natural_frequencies(p, opt, 0, 0.0);
  for (const auto& r : f) {
    EXPECT_NE(r.set, FrequencySet::rigid);
    EXPECT_GT(std::abs(r.omega_rad_s), 10.0);
  }
  EXPECT_EQ(f.size(), 6u);
}

TEST(Modes, RejectsNegativeOrder) {
  EXPECT_THROW(natural_frequencies(preset("bohm"), ModeOptions{}, -1, 0.0), InputError);
}

}  // namespace
}  // namespace ringtire
