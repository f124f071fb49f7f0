// The rigid-ring parameters (solver/include/ringtire/rigid_ring.h, `ringtire rigid-ring`):
// closed forms, the natural frequencies of Ch. 3, the synthesis of Ch. 7 as the reference for the
// static stiffnesses, and a rigid-ring FRF written here from the returned numbers against
// ringtire's Case II functions Hb1, Hb2 (Eqs. 7.17/7.18) of the flexible ring.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <ringtire/contact.h>
#include <ringtire/frf_functions.h>
#include <ringtire/modes.h>
#include <ringtire/rigid_ring.h>
#include <ringtire/synthesis.h>
#include "tests/test_support.h"

namespace ringtire {
namespace {

using ::testing::HasSubstr;
constexpr double kPi = std::numbers::pi;

/// Closed forms evaluated in another order of operations: rounding only.
constexpr double kTolClosedForm = 1e-12;
/// The natural frequencies of modes.h are polished roots: 1e-10 relative.
constexpr double kTolRoot = 1e-10;
/// The residual sum stops at n = kResidualOrders; the static Case II stiffness of ringtire sums
/// n <= 100 and the tail expansion to n = 16384 as well, at 0.01 Hz: the same numbers to 1e-6.
constexpr double kTolStatic = 1e-6;
/// dFz/dd0 by a central difference (1e-3 d0) against a forward one (1e-4 d0): their truncation
/// errors differ by about half the relative curvature times 1e-4.
constexpr double kTolVerticalStiffness = 2e-3;
/// The rigid ring against the flexible ring's Case II: magnitude within 5 % ...
constexpr double kTolMagnitude = 0.05;
/// ... from 0.5 Hz up to these frequencies, static residual (measured: Hb1 holds to 33-38 Hz,
/// Hb2 to 23-24.5 Hz at the presets for Omega = 0 and 60 km/h; docs/exchange.md) ...
constexpr double kStaticHb1AgreesUpToHz = 28.0;
constexpr double kStaticHb2AgreesUpToHz = 22.0;
/// ... dynamic residual matched at FREQ_LONG, the default (measured: Hb1 holds to 87.5-93.5 Hz,
/// Hb2 to 95-103 Hz at the presets for Omega = 0 and 60 km/h; the aim is 80 Hz) ...
constexpr double kDynamicHb1AgreesUpToHz = 80.0;
constexpr double kDynamicHb2AgreesUpToHz = 80.0;
/// ... and dynamic residual by the omega^2 moments at 0 Hz (measured: Hb1 to 79.5-85.5 Hz, Hb2
/// to 68.5-73 Hz).
constexpr double kMomentsHb1AgreesUpToHz = 79.0;
constexpr double kMomentsHb2AgreesUpToHz = 68.0;
/// First Case II resonance of the rigid ring against the flexible ring's: static residual
/// (measured +4.2..+6.8 %: it misses the inertia of the orders n >= 2, so the rigid ring is
/// stiffer), dynamic residual matched at FREQ_LONG (measured +0.28..+0.47 %) and by the moments
/// (measured +1.0..+1.9 %).
constexpr double kTolStaticFirstResonance = 0.075;
constexpr double kTolDynamicFirstResonance = 0.01;
constexpr double kTolMomentsFirstResonance = 0.02;

/// The bounds a residual model is held to.
struct Bounds {
  ResidualModel model;
  ResidualMatch match;
  double hb1_up_to_hz, hb2_up_to_hz, tol_first_resonance;
};
constexpr Bounds kStatic{ResidualModel::static_, ResidualMatch::moments, kStaticHb1AgreesUpToHz,
                         kStaticHb2AgreesUpToHz, kTolStaticFirstResonance};
constexpr Bounds kDynamic{ResidualModel::dynamic, ResidualMatch::belt_frequency,
                          kDynamicHb1AgreesUpToHz, kDynamicHb2AgreesUpToHz,
                          kTolDynamicFirstResonance};
constexpr Bounds kMoments{ResidualModel::dynamic, ResidualMatch::moments, kMomentsHb1AgreesUpToHz,
                          kMomentsHb2AgreesUpToHz, kTolMomentsFirstResonance};
/// The scan of the agreement bands ends here [Hz], above every first Case II resonance (86-95 Hz)
constexpr double kScanUpToHz = 110.0;
/// Undamped at rest the matched rigid ring is the flexible ring at 0 Hz and at FREQ_LONG: the
/// residual sums the orders to 16384, the flexible ring to N = 100 and its tail expansion beyond
/// (transfer.h), which differ by about 1e-9 (measured 1.1e-9 and 1.3e-9 at FREQ_LONG).
constexpr double kTolMatchedExactly = 1e-8;
/// The matched mass tends to the moment mass as omega_m^2: the ratio of the differences at
/// omega_m and omega_m / 2 is 4 up to the omega_m^4 term (measured 4.057 from 20 to 10 Hz).
constexpr double kTolSecondOrderRate = 0.1;
/// Above the flexible ring's second Case II resonance (the first of the orders n >= 2, which
/// the rigid ring does not have) the magnitudes differ by more than this factor.
constexpr double kDivergedError = 0.5;

/// N of the Ch. 5 expansion where VERTICAL_STIFFNESS is not what a test checks.
constexpr int kContactModes = 20;

double kmh_to_rad_s(double v_kmh, const TireParams& p) { return v_kmh / 3.6 / p.R; }

/// The rigid-ring model of Case II built from the returned numbers: rim translation fixed, rim
/// rotation free; belt x_b, z_b (mass, sidewall spring and damper), belt rotation theta_b and rim
/// rotation theta_r coupled by the windup spring; the contact point G at the bottom sees the belt
/// through the residual receptance C + j omega (D, gyro). Unknowns (x_b, z_b, theta_b, theta_r,
/// p_v, p_w) with p_v, p_w the forces at G (v along +x, w radially out = -z at G); input V = 0,
/// W = 1. Returns (F_z, F_x), the forces that hold the rim in place.
std::pair<cdouble, cdouble> rigid_case2(const RigidRingParams& r, double w) {
  const cdouble s{0.0, w};
  const double R = r.tire.R;
  const double mb = r.belt_mass_kg, kb = r.k_long_N_per_m, cb = r.c_long_N_s_per_m;
  const double Ib = r.belt_Iyy_kg_m2, kt = r.k_windup_N_m_per_rad, ct = r.c_windup_N_m_s_per_rad;
  const double Ir = r.rim_Iyy_kg_m2, cr = r.c_rim_N_m_s_per_rad;
  const bool ground = r.dampers_to_ground;
  Eigen::Matrix<cdouble, 6, 6> A = Eigen::Matrix<cdouble, 6, 6>::Zero();
  Eigen::Matrix<cdouble, 6, 1> b = Eigen::Matrix<cdouble, 6, 1>::Zero();
  const cdouble translation = kb + s * cb - mb * w * w;
  A(0, 0) = translation;  // x_b: the force p_v at G acts along +x
  A(0, 4) = -1.0;
  A(1, 1) = translation;  // z_b: p_w acts along -z at G
  A(1, 5) = 1.0;
  const cdouble coupling = ground ? cdouble{kt} : kt + s * ct;
  A(2, 2) = kt + s * ct - Ib * w * w;  // theta_b, moment R p_v
  A(2, 3) = -coupling;
  A(2, 4) = -R;
  A(3, 3) = kt + s * (ground ? cr : ct) - Ir * w * w;  // theta_r, free
  A(3, 2) = -coupling;
  // G: v = x_b + R theta_b + (H p)_v = V = 0, w = -z_b + (H p)_w = W = 1, H the residual
  A(4, 0) = 1.0;
  A(4, 2) = R;
  A(5, 1) = -1.0;
  if (r.options.residual == ResidualModel::dynamic) {
    // the residual modes: H = Z^-1, Z = K + B s + M s^2 with the gyroscopic coupling Gamma
    const cdouble gyro = s * r.residual_gyro_coupling_N_s_per_m;
    Eigen::Matrix<cdouble, 2, 2> Z;
    Z << r.residual_stiffness_long_N_per_m + s * r.residual_damping_long_N_s_per_m -
             r.residual_mass_long_kg * w * w,
        gyro, -gyro,
        r.residual_stiffness_vert_N_per_m + s * r.residual_damping_vert_N_s_per_m -
            r.residual_mass_vert_kg * w * w;
    const Eigen::Matrix<cdouble, 2, 2> H = Z.inverse();
    A.block<2, 2>(4, 4) = H;
  } else {
    // G: v = x_b + R theta_b + C_v p_v + j w gyro p_w = V = 0
    //    w = -z_b - j w gyro p_v + C_w p_w = W = 1
    A(4, 4) =
        1.0 / r.residual_stiffness_long_N_per_m -
        s * r.residual_damping_long_N_s_per_m / std::pow(r.residual_stiffness_long_N_per_m, 2);
    A(4, 5) = s * r.residual_gyro_m_s_per_N;
    A(5, 4) = -s * r.residual_gyro_m_s_per_N;
    A(5, 5) =
        1.0 / r.residual_stiffness_vert_N_per_m -
        s * r.residual_damping_vert_N_s_per_m / std::pow(r.residual_stiffness_vert_N_per_m, 2);
  }
  b(5) = 1.0;
  const Eigen::Matrix<cdouble, 6, 1> x = A.partialPivLu().solve(b);
  const cdouble sidewall = ground ? cdouble{kb} : kb + s * cb;
  return {-sidewall * x(1), -sidewall * x(0)};
}

/// ringtire's Case II functions Hb1, Hb2 of the flexible ring (same tire, speed, damping).
struct FlexibleCase2 {
  FlexibleCase2(const TireParams& p, double Omega, DampingModel d)
      : model(p,
              [&] {
                FrfOptions o;
                o.Omega_rad_s = Omega;
                o.damping = d;
                return o;
              }()),
        ws(model),
        fns(resolve_functions({"Hb1", "Hb2"}, model.options())) {}
  std::pair<cdouble, cdouble> at(double w) {
    std::vector<cdouble> v(2);
    EXPECT_TRUE(evaluate_named(model, ws, w, fns, Quantity::receptance, v));
    return {v[0], v[1]};
  }
  FrfModel model;
  FrfWorkspace ws;
  std::vector<const FunctionInfo*> fns;
};

/// Frequency of the largest |f| on [lo, hi] Hz: a 0.05 Hz scan refined by golden sections.
template <class F>
double peak_hz(F f, double lo, double hi) {
  double best = lo, best_v = -1.0;
  for (double x = lo; x <= hi; x += 0.05) {
    const double v = f(2.0 * kPi * x);
    if (v > best_v) best_v = v, best = x;
  }
  double a = best - 0.05, b = best + 0.05;
  for (int i = 0; i < 60; ++i) {
    const double c = b - 0.618033988749895 * (b - a), d = a + 0.618033988749895 * (b - a);
    if (f(2.0 * kPi * c) > f(2.0 * kPi * d)) {
      b = d;
    } else {
      a = c;
    }
  }
  return 0.5 * (a + b);
}

/// Local maxima of |Hb1| of the flexible ring on a 0.25 Hz grid up to hi Hz.
std::vector<double> flexible_peaks_hz(FlexibleCase2& flex, double hi) {
  std::vector<double> peaks;
  double prev2 = 0.0, prev = 0.0;
  for (double x = 0.25; x <= hi; x += 0.25) {
    const double v = std::abs(flex.at(2.0 * kPi * x).first);
    if (prev > prev2 && prev > v) peaks.push_back(x - 0.25);
    prev2 = prev;
    prev = v;
  }
  return peaks;
}

RigidRingParams params_of(const TireParams& p, double Omega, DampingModel d = DampingModel::thesis,
                          bool sidewall = false, ResidualModel residual = ResidualModel::dynamic,
                          ResidualMatch match = ResidualMatch::belt_frequency) {
  RigidRingOptions o;
  o.residual = residual;
  o.match = match;
  o.Omega_rad_s = Omega;
  o.damping = d;
  o.sidewall_correction = sidewall;
  // only VERTICAL_STIFFNESS reads the Ch. 5 expansion, and no test of these numbers uses it: a
  // short one keeps the contact solutions at speed fast
  o.contact_modes = kContactModes;
  return rigid_ring_params(p, o);
}

TEST(RigidRing, BeltInertiaAndSidewallStiffnessAreTheRingsOwnClosedForms) {
  for (const auto& name : {"bohm", "pirelli-heavy", "pirelli-light"}) {
    SCOPED_TRACE(name);
    const TireParams p = preset(name);
    const RigidRingParams r = params_of(p, 0.0);
    const double R = p.R;
    EXPECT_NEAR(r.belt_mass_kg, 2.0 * kPi * R * p.rhoA, kTolClosedForm * r.belt_mass_kg);
    EXPECT_NEAR(r.belt_Iyy_kg_m2, 2.0 * kPi * R * R * R * p.rhoA,
                kTolClosedForm * r.belt_Iyy_kg_m2);
    EXPECT_NEAR(r.k_long_N_per_m, kPi * R * (p.kw + p.kv), kTolClosedForm * r.k_long_N_per_m);
    EXPECT_NEAR(r.k_windup_N_m_per_rad, 2.0 * kPi * R * R * R * p.kv,
                kTolClosedForm * r.k_windup_N_m_per_rad);
    EXPECT_EQ(r.rim_mass_kg, p.m);
    EXPECT_EQ(r.rim_Iyy_kg_m2, p.Ir);
    // Eq. (4.9): the ratio of the rim-fixed modes is lambda
    EXPECT_EQ(r.damp_long, p.lambda);
    EXPECT_NEAR(r.c_long_N_s_per_m, 2.0 * p.lambda * r.belt_mass_kg * r.omega_long_rad_s,
                kTolClosedForm * r.c_long_N_s_per_m);
  }
}

TEST(RigidRing, FrequenciesAreTheFixedWheelNaturalFrequenciesOfOrdersOneAndZero) {
  for (const auto& name : {"bohm", "pirelli-heavy", "pirelli-light"}) {
    SCOPED_TRACE(name);
    const TireParams p = preset(name);
    const RigidRingParams r = params_of(p, 0.0);
    // closed forms: sqrt(k'_1 / m'_1) = sqrt((kw + kv) / (2 rhoA)), sqrt(kv / rhoA)
    EXPECT_NEAR(r.omega_long_rad_s, std::sqrt((p.kw + p.kv) / (2.0 * p.rhoA)),
                kTolClosedForm * r.omega_long_rad_s);
    EXPECT_NEAR(r.omega_windup_rad_s, std::sqrt(p.kv / p.rhoA),
                kTolClosedForm * r.omega_windup_rad_s);
    EXPECT_NEAR(r.freq_long_hz, r.omega_long_rad_s / (2.0 * kPi), kTolClosedForm * r.freq_long_hz);
    // Ch. 3: the roots of the fixed-wheel orders n = 1, 0 at Omega = 0 (in-extensible ring)
    ModeOptions mo;
    mo.wheel = WheelType::fixed;
    for (int n : {0, 1}) {
      double forward = 0.0;
      for (const auto& f : natural_frequencies(p, mo, n, 0.0)) {
        if (f.set == FrequencySet::low && f.branch == Branch::forward) forward = f.omega_rad_s;
      }
      const double expected = n == 1 ? r.omega_long_rad_s : r.omega_windup_rad_s;
      EXPECT_NEAR(forward, expected, kTolRoot * expected) << "n = " << n;
    }
  }
}

TEST(RigidRing, StaticStiffnessesAreTheFlexibleRingsPointStiffnessesAtTheContactPoint) {
  for (const auto& name : {"bohm", "pirelli-heavy", "pirelli-light"}) {
    SCOPED_TRACE(name);
    const TireParams p = preset(name);
    const RigidRingParams r = params_of(p, 0.0);
    const FrfModel m(p, FrfOptions{});
    FrfWorkspace ws(m);
    TransferMatrix t;
    const double w = 2.0 * kPi * 0.01;  // quasi-static: (0.01 Hz / 45 Hz)^2 from the static values
    evaluate_transfer(m, ws, w, t);
    // Case II at omega -> 0: the radial point stiffness, rim fixed
    const CaseValues c = case_functions_generic(t.T);
    EXPECT_NEAR(c.Hb1.real(), r.point_vertical_stiffness_N_per_m,
                kTolStatic * r.point_vertical_stiffness_N_per_m);
    // rim locked (x = z = theta_r = 0), tangential displacement at G, radial force-free
    const SynthesisResult s =
        synthesize(t.T,
                   {Prescribed::displacement, Prescribed::force, Prescribed::displacement,
                    Prescribed::displacement, Prescribed::displacement},
                   (Vector5c() << 1.0, 0.0, 0.0, 0.0, 0.0).finished());
    EXPECT_NEAR(s.f(0).real(), r.longitudinal_stiffness_N_per_m,
                kTolStatic * r.longitudinal_stiffness_N_per_m);
  }
}

TEST(RigidRing, VerticalStiffnessIsTheSlopeOfTheContactLoadAtTheNominalLoad) {
  const TireParams p = preset("pirelli-heavy");
  RigidRingOptions o;
  o.Fz_nominal_N = 3500.0;
  const RigidRingParams r = rigid_ring_params(p, o);
  const ContactOptions co;
  const ContactSolution at = solve_contact_load(p, co, 3500.0);
  ASSERT_EQ(at.status, ContactStatus::converged);
  EXPECT_NEAR(r.d0_nominal_m, at.d0_m, 1e-9);
  const double h = 1e-4 * at.d0_m;
  const ContactSolution up = solve_contact_deflection(p, co, at.d0_m + h);
  const double forward = (up.Fz_N - at.Fz_N) / h;
  EXPECT_NEAR(r.vertical_stiffness_N_per_m, forward, kTolVerticalStiffness * forward);
  // the load grows faster than linearly (Fig. 5.11): the tangent exceeds the secant
  EXPECT_GT(r.vertical_stiffness_N_per_m, at.Fz_N / at.d0_m);
}

/// Largest relative magnitude error of Hb1 (first) and Hb2 (second) on 0.5 Hz steps up to hi,
/// and the first frequency where each exceeds kTolMagnitude (hi + 1 when never).
struct Agreement {
  double hb1_first_exceeds_hz, hb2_first_exceeds_hz;
};
Agreement agreement(const RigidRingParams& r, FlexibleCase2& flex, double hi, bool with_hb2) {
  Agreement a{hi + 1.0, hi + 1.0};
  for (double f = 0.5; f <= hi; f += 0.5) {
    const double w = 2.0 * kPi * f;
    const auto [z1, x1] = flex.at(w);
    const auto [z2, x2] = rigid_case2(r, w);
    if (a.hb1_first_exceeds_hz > hi && std::abs(std::abs(z2) / std::abs(z1) - 1.0) > kTolMagnitude)
      a.hb1_first_exceeds_hz = f;
    if (with_hb2 && a.hb2_first_exceeds_hz > hi &&
        std::abs(std::abs(x2) / std::abs(x1) - 1.0) > kTolMagnitude)
      a.hb2_first_exceeds_hz = f;
  }
  return a;
}

void expect_case_two_agreement(const Bounds& bounds) {
  for (const auto& name : {"bohm", "pirelli-heavy", "pirelli-light"}) {
    const TireParams p = preset(name);
    for (double v_kmh : {0.0, 60.0}) {
      SCOPED_TRACE(std::string(name) + " at " + std::to_string(v_kmh) + " km/h");
      const double Omega = kmh_to_rad_s(v_kmh, p);
      const RigidRingParams r =
          params_of(p, Omega, DampingModel::thesis, false, bounds.model, bounds.match);
      FlexibleCase2 flex(p, Omega, DampingModel::thesis);
      const Agreement a = agreement(r, flex, kScanUpToHz, Omega > 0.0);
      std::cout << to_string(bounds.model) << " residual"
                << (bounds.model == ResidualModel::dynamic
                        ? std::string(" (") + to_string(bounds.match) + ")"
                        : std::string())
                << ", " << name << ", " << v_kmh << " km/h: |Hb1| within 5 % up to "
                << a.hb1_first_exceeds_hz - 0.5 << " Hz";
      if (Omega > 0.0) std::cout << ", |Hb2| up to " << a.hb2_first_exceeds_hz - 0.5 << " Hz";
      EXPECT_GT(a.hb1_first_exceeds_hz, bounds.hb1_up_to_hz);
      if (Omega > 0.0) {
        EXPECT_GT(a.hb2_first_exceeds_hz, bounds.hb2_up_to_hz);
      }
      const double f_flex =
          peak_hz([&](double w) { return std::abs(flex.at(w).first); }, 60.0, 110.0);
      const double f_rigid =
          peak_hz([&](double w) { return std::abs(rigid_case2(r, w).first); }, 60.0, 110.0);
      std::cout << "; first resonance " << f_flex << " Hz flexible, " << f_rigid << " Hz rigid ("
                << 100.0 * (f_rigid / f_flex - 1.0) << " %)\n";
      EXPECT_NEAR(f_rigid, f_flex, bounds.tol_first_resonance * f_flex);
      // both residuals are stiffer than the orders n >= 2: the static one has no inertia, the
      // residual mode lies above the lowest of them (n = 2)
      EXPECT_GT(f_rigid, f_flex);
    }
  }
}

TEST(RigidRingFrf, StaticResidualReproducesCaseTwoHb1AndHb2BelowThirtyHz) {
  expect_case_two_agreement(kStatic);
}

TEST(RigidRingFrf, DynamicResidualReproducesCaseTwoHb1AndHb2ToEightyHzAndTheResonanceToOnePercent) {
  expect_case_two_agreement(kDynamic);
}

TEST(RigidRingFrf, MomentResidualReproducesCaseTwoHb1ToSeventyNineHzAndTheResonanceToTwoPercent) {
  expect_case_two_agreement(kMoments);
}

/// Case II Hb1 of the flexible ring at rest with lambda = 0 (an undamped rim-fixed receptance).
TEST(RigidRingFrf, UndampedAtRestTheMatchedRigidRingIsTheFlexibleRingAtZeroAndAtTheMatch) {
  for (const auto& name : {"bohm", "pirelli-heavy"}) {
    SCOPED_TRACE(name);
    TireParams p = preset(name);
    p.lambda = 0.0;
    const RigidRingParams r = params_of(p, 0.0);
    FlexibleCase2 flex(p, 0.0, DampingModel::thesis);
    const double wm = r.residual_match_omega_rad_s;
    EXPECT_NEAR(wm, r.omega_long_rad_s, kTolClosedForm * wm);  // the default: FREQ_LONG
    for (double w : {2.0 * kPi * 0.01, wm}) {
      const cdouble flexible = flex.at(w).first, rigid = rigid_case2(r, w).first;
      EXPECT_NEAR(std::abs(rigid / flexible - 1.0), 0.0, kTolMatchedExactly) << w << " rad/s";
    }
    // and only there: halfway it is the one-mode approximation of the orders n >= 2
    const double half = 0.5 * wm;
    EXPECT_GT(std::abs(rigid_case2(r, half).first / flex.at(half).first - 1.0),
              100.0 * kTolMatchedExactly);
  }
}

TEST(RigidRing, MatchFrequencyTowardsZeroGivesTheMomentsAtSecondOrder) {
  const TireParams p = preset("pirelli-heavy");
  const double Omega = kmh_to_rad_s(60.0, p);
  const RigidRingParams mo = params_of(p, Omega, DampingModel::thesis, false,
                                       ResidualModel::dynamic, ResidualMatch::moments);
  EXPECT_EQ(mo.residual_match_omega_rad_s, 0.0);
  auto at = [&](double f_hz) {
    RigidRingOptions o;
    o.Omega_rad_s = Omega;
    o.contact_modes = kContactModes;
    o.match = ResidualMatch::frequency;
    o.match_frequency_hz = f_hz;
    return rigid_ring_params(p, o);
  };
  // the matched mass differs from the moment mass by O(omega_m^2): halving omega_m quarters it
  const double e20 = at(20.0).residual_mass_vert_kg - mo.residual_mass_vert_kg;
  const double e10 = at(10.0).residual_mass_vert_kg - mo.residual_mass_vert_kg;
  const double e5 = at(5.0).residual_mass_vert_kg - mo.residual_mass_vert_kg;
  EXPECT_NEAR(e20 / e10, 4.0, kTolSecondOrderRate);
  EXPECT_NEAR(e10 / e5, 4.0, kTolSecondOrderRate);
  EXPECT_LT(std::abs(e10 / e5 - 4.0), std::abs(e20 / e10 - 4.0));  // the omega_m^4 term fades
  const double l10 = at(10.0).residual_mass_long_kg - mo.residual_mass_long_kg;
  const double l5 = at(5.0).residual_mass_long_kg - mo.residual_mass_long_kg;
  EXPECT_NEAR(l10 / l5, 4.0, kTolSecondOrderRate);
  EXPECT_EQ(at(10.0).residual_gyro_coupling_N_s_per_m, mo.residual_gyro_coupling_N_s_per_m);
  EXPECT_NEAR(at(10.0).residual_match_omega_rad_s, 2.0 * kPi * 10.0, 1e-12);
}

TEST(RigidRing, DynamicResidualKeepsTheStaticSpringsDampersAndGyroscopicRate) {
  const TireParams p = preset("pirelli-heavy");
  const double Omega = kmh_to_rad_s(60.0, p);
  const RigidRingParams s = params_of(p, Omega, DampingModel::thesis, false, kStatic.model);
  for (ResidualMatch match : {ResidualMatch::belt_frequency, ResidualMatch::moments}) {
    SCOPED_TRACE(to_string(match));
    const RigidRingParams d =
        params_of(p, Omega, DampingModel::thesis, false, ResidualModel::dynamic, match);
    EXPECT_EQ(s.residual_stiffness_vert_N_per_m, d.residual_stiffness_vert_N_per_m);
    EXPECT_EQ(s.residual_stiffness_long_N_per_m, d.residual_stiffness_long_N_per_m);
    EXPECT_EQ(s.residual_damping_vert_N_s_per_m, d.residual_damping_vert_N_s_per_m);
    EXPECT_EQ(s.residual_gyro_m_s_per_N, d.residual_gyro_m_s_per_N);
    EXPECT_EQ(s.residual_mass_vert_kg, 0.0);
    EXPECT_EQ(s.residual_gyro_coupling_N_s_per_m, 0.0);
    // the residual modes lie above the lowest fixed-wheel frequency of the orders n >= 2 (n = 2)
    ModeOptions mo;
    mo.wheel = WheelType::fixed;
    double lowest = 1e300;
    for (const auto& f : natural_frequencies(p, mo, 2, Omega))
      lowest = std::min(lowest, f.omega_rad_s);
    EXPECT_GT(d.residual_omega_vert_rad_s, lowest);
    EXPECT_GT(d.residual_omega_long_rad_s, lowest);
    // Gamma = -G Kv Kw (rigid_ring.h)
    EXPECT_NEAR(d.residual_gyro_coupling_N_s_per_m,
                -d.residual_gyro_m_s_per_N * d.residual_stiffness_long_N_per_m *
                    d.residual_stiffness_vert_N_per_m,
                kTolClosedForm * std::abs(d.residual_gyro_coupling_N_s_per_m));
  }
}

TEST(RigidRingFrf, RelativeDampingGivesTheSameAgreement) {
  const TireParams p = preset("pirelli-heavy");
  const double Omega = kmh_to_rad_s(60.0, p);
  const RigidRingParams r = params_of(p, Omega, DampingModel::relative);
  EXPECT_FALSE(r.dampers_to_ground);
  EXPECT_EQ(r.c_rim_N_m_s_per_rad, 0.0);
  FlexibleCase2 flex(p, Omega, DampingModel::relative);
  const Agreement a = agreement(r, flex, kScanUpToHz, true);
  EXPECT_GT(a.hb1_first_exceeds_hz, kDynamicHb1AgreesUpToHz);
  EXPECT_GT(a.hb2_first_exceeds_hz, kDynamicHb2AgreesUpToHz);
}

TEST(RigidRingFrf, DivergesAboveTheFirstCaseTwoResonanceOfTheHigherOrders) {
  for (const Bounds& bounds : {kStatic, kDynamic, kMoments}) {
    for (const auto& name : {"bohm", "pirelli-heavy", "pirelli-light"}) {
      SCOPED_TRACE(std::string(name) + ", " + to_string(bounds.model) + " residual, " +
                   to_string(bounds.match));
      const TireParams p = preset(name);
      const RigidRingParams r =
          params_of(p, 0.0, DampingModel::thesis, false, bounds.model, bounds.match);
      FlexibleCase2 flex(p, 0.0, DampingModel::thesis);
      const std::vector<double> peaks = flexible_peaks_hz(flex, 200.0);
      ASSERT_GE(peaks.size(), 2u);
      const double f2 = peaks[1];  // the first resonance the rigid ring does not have
      std::cout << to_string(bounds.model) << " residual ("
                << (bounds.model == ResidualModel::dynamic ? to_string(bounds.match) : "-") << "), "
                << name << ": flexible Case II resonances " << peaks[0] << ", " << f2
                << " Hz; rigid-ring |Hb1| error above " << f2 << " Hz:";
      double below = 0.0, above = 0.0;
      for (double f = 0.5; f <= 2.0 * f2; f += 0.5) {
        const double w = 2.0 * kPi * f;
        const double e =
            std::abs(std::abs(rigid_case2(r, w).first) / std::abs(flex.at(w).first) - 1.0);
        if (f <= bounds.hb1_up_to_hz) below = std::max(below, e);
        if (f > f2) above = std::max(above, e);
      }
      std::cout << " up to " << above << " (below " << bounds.hb1_up_to_hz << " Hz: " << below
                << ")\n";
      EXPECT_LT(below, kTolMagnitude);
      EXPECT_GT(above, kDivergedError);
    }
  }
}

TEST(RigidRing, SidewallCorrectionMovesTheTireMassOutsideTheRingToTheRimOnly) {
  const TireParams p = preset("pirelli-light");
  const double Omega = kmh_to_rad_s(60.0, p);
  const RigidRingParams off = params_of(p, Omega);
  const RigidRingParams on = params_of(p, Omega, DampingModel::thesis, true);
  const double extra = p.mt - 2.0 * kPi * p.R * p.rhoA;
  // Eqs. (8.4)/(8.5)
  EXPECT_NEAR(on.rim_Iyy_kg_m2, p.Ir + extra * p.Rr * p.Rr, kTolClosedForm);
  EXPECT_NEAR(on.rim_mass_kg, p.m + extra, kTolClosedForm);
  EXPECT_NEAR(on.c_rim_N_m_s_per_rad,
              off.c_rim_N_m_s_per_rad * std::sqrt(on.rim_Iyy_kg_m2 / off.rim_Iyy_kg_m2),
              kTolClosedForm * on.c_rim_N_m_s_per_rad);
  // the belt and the residual are the ring's: unchanged
  EXPECT_EQ(on.belt_mass_kg, off.belt_mass_kg);
  EXPECT_EQ(on.belt_Iyy_kg_m2, off.belt_Iyy_kg_m2);
  EXPECT_EQ(on.residual_stiffness_vert_N_per_m, off.residual_stiffness_vert_N_per_m);
  EXPECT_EQ(on.vertical_stiffness_N_per_m, off.vertical_stiffness_N_per_m);
  // and the corrected rigid ring follows the corrected flexible ring, whose Hb2 the heavier rim
  // changes at speed through the free wheel rotation
  FlexibleCase2 flex(with_sidewall_correction(p), Omega, DampingModel::thesis);
  const Agreement a = agreement(on, flex, kScanUpToHz, true);
  EXPECT_GT(a.hb1_first_exceeds_hz, kDynamicHb1AgreesUpToHz);
  EXPECT_GT(a.hb2_first_exceeds_hz, kDynamicHb2AgreesUpToHz);
  const double w = 2.0 * kPi * 20.0;
  EXPECT_GT(std::abs(rigid_case2(on, w).second - rigid_case2(off, w).second),
            1e-3 * std::abs(rigid_case2(off, w).second));
  // a tire without mt cannot be corrected
  EXPECT_THROW(params_of(preset("bohm"), 0.0, DampingModel::thesis, true), InputError);
}

TEST(RigidRing, ResidualGyroscopicRateVanishesAtRestAndChangesSignWithTheSpeed) {
  const TireParams p = preset("bohm");
  EXPECT_EQ(params_of(p, 0.0).residual_gyro_m_s_per_N, 0.0);
  // g'_n = 2 n rhoA Omega (n^2 - 1) is odd in Omega: compare with a flexible H12 / (j omega)
  const double Omega = 50.0;
  const RigidRingParams r = params_of(p, Omega);
  FrfOptions o;
  o.Omega_rad_s = Omega;
  const FrfModel m(p, o);
  FrfWorkspace ws(m);
  TransferMatrix t;
  const double w = 2.0 * kPi * 0.01;
  evaluate_transfer(m, ws, w, t);
  // H12 of the free system is the orders n >= 2 only (n = 0, 1 have g' = 0, Section 4.2)
  EXPECT_NEAR(t.T(0, 1).imag() / w, r.residual_gyro_m_s_per_N,
              kTolStatic * std::abs(r.residual_gyro_m_s_per_N));
}

TEST(RigidRing, RejectsBadOptionsNamingTheOptionValueAndRange) {
  const TireParams p = preset("bohm");
  RigidRingOptions o;
  o.Omega_rad_s = -1.0;
  EXPECT_THROW(rigid_ring_params(p, o), InputError);
  o = {};
  o.Fz_nominal_N = -5.0;
  try {
    rigid_ring_params(p, o);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("FNOMIN = -5 N"));
    EXPECT_THAT(e.what(), HasSubstr("allowed (0,"));
  }
  o = {};
  o.damping = DampingModel::local;
  EXPECT_THROW(rigid_ring_params(p, o), InputError);
  for (double f : {0.0, -10.0, std::nan("")}) {
    o = {};
    o.match = ResidualMatch::frequency;
    o.match_frequency_hz = f;
    try {
      rigid_ring_params(p, o);
      ADD_FAILURE() << "no InputError for " << f << " Hz";
    } catch (const InputError& e) {
      EXPECT_EQ(e.parameter(), "match_frequency");
      EXPECT_THAT(e.what(), HasSubstr(" Hz is out of range: allowed (0, "));
    }
  }
  // above 0.9 x the lowest undamped frequency of n >= 2 (the fixed-wheel n = 2 at rest)
  o = {};
  o.match = ResidualMatch::frequency;
  o.match_frequency_hz = 1000.0;
  o.contact_modes = kContactModes;
  try {
    rigid_ring_params(p, o);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("residual match frequency = 1000 Hz is out of range"));
    EXPECT_THAT(e.what(), HasSubstr("0.9 x the lowest frequency of the orders n >= 2"));
  }
  // that lowest frequency is the fixed-wheel n = 2 frequency at rest (Eq. 3.28, g'_n = 0)
  ModeOptions mo;
  mo.wheel = WheelType::fixed;
  const double n2 = std::abs(natural_frequencies(p, mo, 2, 0.0).front().omega_rad_s);
  EXPECT_NEAR(params_of(p, 0.0).residual_lowest_omega_rad_s, n2, kTolRoot * n2);
}

// ---- the command --------------------------------------------------------------------------------

/// KEY -> value of a .tir text, with the section and the unit comment of each key; fails on a
/// line that is neither a comment, a section header nor `KEY = VALUE $[UNIT] ...`.
struct TirFile {
  std::map<std::string, double> value;
  std::map<std::string, std::string> section, unit;
};
TirFile parse_tir(const std::string& text) {
  TirFile t;
  const std::regex entry(R"(^([A-Z][A-Z0-9_]*)\s*=\s*(\S+)\s*\$\[([^\]]+)\]\s*\S.*$)");
  const std::regex header(R"(^\[([A-Z_]+)\]$)");
  std::istringstream in(text);
  std::string line, current;
  std::smatch m;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '$') continue;
    if (std::regex_match(line, m, header)) {
      current = m[1];
      continue;
    }
    if (!std::regex_match(line, m, entry)) {
      ADD_FAILURE() << "not a .tir line: " << line;
      continue;
    }
    EXPECT_FALSE(current.empty()) << "key outside a section: " << line;
    EXPECT_EQ(t.value.count(m[1]), 0u) << "repeated key " << m[1];
    t.value[m[1]] = std::stod(m[2]);
    t.section[m[1]] = current;
    t.unit[m[1]] = m[3];
  }
  return t;
}

TEST(RigidRingCli, TirSectionsParseWithUnitsAndJsonHasTheSameNumbers) {
  const test::RunResult tir =
      test::run_cli("rigid-ring --preset pirelli-heavy --speed 59.5 --contact-modes 20");
  ASSERT_EQ(tir.exit_code, 0) << tir.err;
  EXPECT_THAT(tir.out, HasSubstr("$ ringtire "));
  EXPECT_THAT(tir.out,
              HasSubstr("rigid-ring --preset pirelli-heavy --speed 59.5 --contact-modes 20"));
  const TirFile t = parse_tir(tir.out);
  const std::map<std::string, std::pair<std::string, std::string>> expected = {
      {"BELT_MASS", {"INERTIA", "kg"}},
      {"BELT_IYY", {"INERTIA", "kg m^2"}},
      {"FNOMIN", {"VERTICAL", "N"}},
      {"VERTICAL_STIFFNESS", {"VERTICAL", "N/m"}},
      {"LONGITUDINAL_STIFFNESS", {"STRUCTURAL", "N/m"}},
      {"FREQ_LONG", {"STRUCTURAL", "Hz"}},
      {"FREQ_WINDUP", {"STRUCTURAL", "Hz"}},
      {"DAMP_LONG", {"STRUCTURAL", "-"}},
      {"DAMP_WINDUP", {"STRUCTURAL", "-"}},
      {"DAMP_RESIDUAL", {"STRUCTURAL", "s"}},
      {"RINGTIRE_RESIDUAL_MASS_VERT", {"STRUCTURAL", "kg"}},
      {"RINGTIRE_RESIDUAL_GYRO_COUPLING", {"STRUCTURAL", "N s/m"}},
      {"RINGTIRE_RESIDUAL_FREQ_VERT", {"STRUCTURAL", "Hz"}},
      {"RINGTIRE_RESIDUAL_MATCH_FREQ", {"STRUCTURAL", "Hz"}},
      {"UNLOADED_RADIUS", {"DIMENSION", "m"}}};
  for (const auto& [key, where] : expected) {
    ASSERT_EQ(t.value.count(key), 1u) << key;
    EXPECT_EQ(t.section.at(key), where.first) << key;
    EXPECT_EQ(t.unit.at(key), where.second) << key;
  }
  const test::RunResult js = test::run_cli(
      "rigid-ring --preset pirelli-heavy --speed 59.5 --contact-modes 20 --format json");
  ASSERT_EQ(js.exit_code, 0) << js.err;
  const auto j = nlohmann::json::parse(js.out);
  std::size_t compared = 0;
  for (const auto& [key, v] : t.value) {
    const auto& e = j.at(t.section.at(key)).at(key);
    // the .tir text carries 10 significant digits
    EXPECT_NEAR(e.at("value").get<double>(), v, 1e-9 * std::abs(v)) << key;
    EXPECT_EQ(e.at("unit").get<std::string>(), t.unit.at(key)) << key;
    ++compared;
  }
  EXPECT_EQ(compared, t.value.size());
  EXPECT_NEAR(j.at("frequencies_rad_s").at("FREQ_LONG").get<double>(),
              2.0 * kPi * t.value.at("FREQ_LONG"), 1e-8 * t.value.at("FREQ_LONG"));
  // the library's numbers
  const TireParams p = preset("pirelli-heavy");
  const RigidRingParams r = params_of(p, 59.5);
  EXPECT_NEAR(t.value.at("BELT_MASS"), r.belt_mass_kg, 1e-9 * r.belt_mass_kg);
  EXPECT_NEAR(t.value.at("VERTICAL_STIFFNESS"), r.vertical_stiffness_N_per_m,
              1e-9 * r.vertical_stiffness_N_per_m);
  EXPECT_NEAR(t.value.at("RINGTIRE_RESIDUAL_GYRO"), r.residual_gyro_m_s_per_N,
              1e-9 * std::abs(r.residual_gyro_m_s_per_N));
  EXPECT_NEAR(t.value.at("RINGTIRE_RESIDUAL_MASS_VERT"), r.residual_mass_vert_kg,
              1e-9 * r.residual_mass_vert_kg);
  EXPECT_NEAR(2.0 * kPi * t.value.at("RINGTIRE_RESIDUAL_FREQ_VERT"), r.residual_omega_vert_rad_s,
              1e-9 * r.residual_omega_vert_rad_s);
  EXPECT_EQ(j.at("provenance").at("settings").at("residual").get<std::string>(), "dynamic");
  // the static residual has no mode to write
  const test::RunResult st = test::run_cli(
      "rigid-ring --preset pirelli-heavy --speed 59.5 --contact-modes 20 --residual static");
  ASSERT_EQ(st.exit_code, 0) << st.err;
  const TirFile ts = parse_tir(st.out);
  EXPECT_EQ(ts.value.count("RINGTIRE_RESIDUAL_MASS_VERT"), 0u);
  EXPECT_EQ(ts.value.at("RINGTIRE_RESIDUAL_STIFFNESS_VERT"),
            t.value.at("RINGTIRE_RESIDUAL_STIFFNESS_VERT"));
  EXPECT_EQ(j.at("provenance").at("settings").at("sidewall_correction").get<std::string>(), "off");
}

TEST(RigidRingCli, SidewallCorrectionSwitchChangesTheRimOnly) {
  const auto off = nlohmann::json::parse(
      test::run_cli("rigid-ring --preset pirelli-light --contact-modes 20 --format json").out);
  const auto on =
      nlohmann::json::parse(test::run_cli("rigid-ring --preset pirelli-light --contact-modes 20 "
                                          "--sidewall-correction on --format json")
                                .out);
  const TireParams p = preset("pirelli-light");
  const double extra = p.mt - 2.0 * kPi * p.R * p.rhoA;
  EXPECT_NEAR(on["INERTIA"]["RINGTIRE_RIM_IYY"]["value"].get<double>(), p.Ir + extra * p.Rr * p.Rr,
              kTolClosedForm);
  EXPECT_EQ(off["INERTIA"]["RINGTIRE_RIM_IYY"]["value"].get<double>(), p.Ir);
  EXPECT_EQ(on["INERTIA"]["BELT_MASS"], off["INERTIA"]["BELT_MASS"]);
  EXPECT_EQ(on["STRUCTURAL"]["FREQ_LONG"], off["STRUCTURAL"]["FREQ_LONG"]);
}

TEST(RigidRingCli, OutputFileIsWrittenWholeAndBadInputsExitNonZero) {
  const std::string dir = test::temp_dir("rigid_ring_cli");
  const std::string path = dir + "/heavy.tir";
  const test::RunResult ok =
      test::run_cli("rigid-ring --preset pirelli-heavy --contact-modes 20 --output " + path);
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(parse_tir(ss.str()).value.count("FREQ_WINDUP"), 1u);
  const test::RunResult bad =
      test::run_cli("rigid-ring --preset pirelli-heavy --load -3 --output " + dir + "/bad.tir");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_THAT(bad.err, HasSubstr("--load"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/bad.tir"));
  const struct {
    const char* args;
    const char* message;
  } cases[] = {
      {"--match-frequency fast",
       "--match-frequency 'fast' is not one of: belt, moments, or a "
       "frequency in Hz"},
      {"--match-frequency 0",
       "--match-frequency: residual match frequency = 0 Hz is out of range: allowed (0, "},
      {"--match-frequency 500", "residual match frequency = 500 Hz is out of range: allowed (0, "},
      {"--residual static --match-frequency 80", "needs --residual dynamic"},
  };
  for (const auto& c : cases) {
    const test::RunResult r = test::run_cli(std::string("rigid-ring --preset bohm ") + c.args +
                                            " --contact-modes 20 --output " + dir + "/m.tir");
    EXPECT_NE(r.exit_code, 0) << c.args;
    EXPECT_THAT(r.err, HasSubstr(c.message)) << c.args;
    EXPECT_FALSE(std::filesystem::exists(dir + "/m.tir")) << c.args;
  }
  // the three matches: FREQ_LONG by default, the given frequency, 0 for the moments
  auto match_hz = [&](const std::string& args) {
    const test::RunResult r =
        test::run_cli("rigid-ring --preset bohm --contact-modes 20 --format json " + args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out)["STRUCTURAL"]["RINGTIRE_RESIDUAL_MATCH_FREQ"]["value"]
        .get<double>();
  };
  const RigidRingParams bohm = params_of(preset("bohm"), 0.0);
  EXPECT_NEAR(match_hz(""), bohm.freq_long_hz, 1e-12 * bohm.freq_long_hz);
  EXPECT_NEAR(match_hz("--match-frequency 75.5"), 75.5, 1e-12);
  EXPECT_EQ(match_hz("--match-frequency moments"), 0.0);
}

}  // namespace
}  // namespace ringtire
