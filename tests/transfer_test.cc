// Transfer functions of the free tire-wheel system (Ch. 4, 6): the element formulas against the
// assembly sum, the identities of Section 6.5, the poles against Table 3.2, the truncation and its
// tail correction against long sums, the extensible ring against its in-extensible limit, the two
// damping models against the rigid-body limit.
#include <ringtire/frf_functions.h>
#include <ringtire/transfer.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <functional>
#include <numbers>

#include <ringtire/modes.h>
#include "tests/test_support.h"

namespace ringtire {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

TransferMatrix eval(const TireParams& p, const FrfOptions& o, double w) {
  const FrfModel model(p, o);
  FrfWorkspace ws(model);
  TransferMatrix t;
  evaluate_transfer(model, ws, w, t);
  return t;
}

double rel(const Matrix5c& a, const Matrix5c& b) { return (a - b).norm() / b.norm(); }

// ---- element formulas (6.11) vs the assembly sum (6.10) -----------------------------------------

// Both sides sum the same orders in double precision; only rounding separates them.
constexpr double kTolAssembly = 1e-12;

TEST(TransferMatrix, ElementFormulasEqualTheAssemblySumOfTdTmTf) {
  const TireParams p = preset("bohm");
  for (const auto damping : {DampingModel::thesis, DampingModel::relative}) {
    for (const double Omega : {0.0, 100.0}) {
      FrfOptions o;
      o.modes = 40;
      o.tail = false;
      o.damping = damping;
      o.Omega_rad_s = Omega;
      o.phi_rad = 17.0 * kDeg;
      o.phi0_rad = -123.0 * kDeg;
      for (const double w : {30.0, 640.0, 2500.0}) {
        const auto fast = eval(p, o, w);
        const auto ref = transfer_by_assembly(p, o, w);
        EXPECT_LT(rel(fast.T, ref.T), kTolAssembly)
            << to_string(damping) << " Omega " << Omega << " omega " << w;
      }
    }
  }
}

TEST(TransferMatrix, ContactPointMatrixIsTheGeneralMatrixAtMinus90Degrees) {
  const TireParams p = preset("bohm");
  FrfOptions o;
  o.Omega_rad_s = 100.0;
  const auto h = eval(p, o, 900.0);
  o.phi_rad = o.phi0_rad = -90.0 * kDeg;
  o.tail = false;
  const auto ref = transfer_by_assembly(p, o, 900.0);
  // Eq. (6.12): the zero pattern of H
  for (const auto& [i, j] : std::vector<std::pair<int, int>>{{0, 4},
                                                             {1, 2},
                                                             {1, 3},
                                                             {2, 1},
                                                             {2, 3},
                                                             {2, 4},
                                                             {3, 1},
                                                             {3, 2},
                                                             {3, 4},
                                                             {4, 0},
                                                             {4, 2},
                                                             {4, 3}}) {
    // zero up to cos(-pi/2) = 6e-17 in double precision
    EXPECT_LT(std::abs(h.T(i, j)), 1e-15 * h.T.norm()) << i << "," << j;
    EXPECT_LT(std::abs(ref.T(i, j)), 1e-15 * h.T.norm()) << i << "," << j;
  }
}

// ---- Section 6.5 identities ---------------------------------------------------------------------

// The identities are exact in the model; both sides come from the same sums, so only rounding.
constexpr double kTolIdentity = 1e-14;

TEST(FreeSystem, Section65IdentitiesHoldAtSpeed) {
  const TireParams p = preset("bohm");
  FrfOptions o;
  o.Omega_rad_s = 100.0;
  for (const double w : {20.0, 400.0, 1500.0, 3000.0}) {
    const Matrix5c H = eval(p, o, w).T;
    const double scale = H.norm();
    EXPECT_LT(std::abs(H(0, 1) + H(1, 0)), kTolIdentity * scale) << "H12 = -H21 at " << w;
    EXPECT_LT(std::abs(H(3, 3) - H(4, 4)), kTolIdentity * scale) << "H44 = H55 at " << w;
    EXPECT_LT(std::abs(H(4, 1) + H(3, 0)), kTolIdentity * scale) << "H52 = -H41 at " << w;
    EXPECT_LT(std::abs(H(0, 2) - H(2, 0)), kTolIdentity * scale) << "H13 = H31 at " << w;
    EXPECT_LT(std::abs(H(1, 4) - H(4, 1)), kTolIdentity * scale) << "H25 = H52 at " << w;
    EXPECT_GT(std::abs(H(0, 1)), 1e-6 * std::abs(H(0, 0))) << "H12 != 0 at speed";
  }
}

TEST(FreeSystem, H12VanishesWithoutRotation) {
  const TireParams p = preset("bohm");
  const FrfOptions o;  // Omega = 0
  for (const double w : {20.0, 700.0, 3000.0}) {
    const Matrix5c H = eval(p, o, w).T;
    EXPECT_EQ(std::abs(H(0, 1)), 0.0);
    EXPECT_EQ(std::abs(H(1, 0)), 0.0);
  }
}

TEST(FreeSystem, TIsReciprocalAtRestAndTransposesWithReversedSpeed) {
  const TireParams p = preset("bohm");
  for (const auto ring : {RingType::inextensible, RingType::extensible}) {
    for (const double Omega : {0.0, 80.0}) {
      FrfOptions a, b;
      a.ring = b.ring = ring;
      a.phi_rad = 35.0 * kDeg;
      a.phi0_rad = -70.0 * kDeg;
      b.phi_rad = a.phi0_rad;
      b.phi0_rad = a.phi_rad;
      a.Omega_rad_s = Omega;
      b.Omega_rad_s = -Omega;  // T(phi, phi0; Omega) = T(phi0, phi; -Omega)^T
      for (const double w : {50.0, 800.0, 2200.0}) {
        const Matrix5c Ta = eval(p, a, w).T;
        const Matrix5c Tb = eval(p, b, w).T;
        EXPECT_LT(rel(Ta, Tb.transpose()), kTolIdentity * 10)
            << to_string(ring) << " Omega " << Omega << " w " << w;
      }
    }
  }
}

// ---- poles --------------------------------------------------------------------------------------

// Golden-section search for the maximum of f on [a, b].
double arg_max(const std::function<double(double)>& f, double a, double b) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < 200 && b - a > 1e-9; ++it) {
    if (f1 < f2) {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + g * (b - a);
      f2 = f(x2);
    } else {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - g * (b - a);
      f1 = f(x1);
    }
  }
  return 0.5 * (a + b);
}

// Table 3.2 is printed to 0.01 rad/s; with lambda = 1e-5 the peaks sit within lambda^2 omega of the
// undamped poles and the neighbouring modes shift them far less than that rounding.
constexpr double kTolTable32 = 0.006;
constexpr double kLambdaSmall = 1e-5;

double peak_near(const TireParams& p, const FrfOptions& o, int row, int col, double guess) {
  const FrfModel model(p, o);
  FrfWorkspace ws(model);
  auto mag = [&](double w) {
    TransferMatrix t;
    evaluate_transfer(model, ws, w, t);
    return std::abs(t.T(row, col));
  };
  // coarse scan (the peak half-width is lambda omega ~ 0.01 rad/s), then refine; +-0.3 rad/s
  // keeps the n = 4 forward peak (597.25 rad/s at Omega = 100) apart from the n = 1 (597.83)
  double best = guess, best_v = 0.0;
  for (double w = guess - 0.3; w <= guess + 0.3; w += 0.002) {
    const double v = mag(w);
    if (v > best_v) {
      best_v = v;
      best = w;
    }
  }
  return arg_max(mag, best - 0.004, best + 0.004);
}

TEST(FreeSystemPoles, H33AndH44PeakAtTheFreeWheelFrequenciesOfTable32) {
  const auto ref = test::read_reference_csv("table_3_2_natural_frequencies.csv");
  TireParams p = preset("bohm");
  p.lambda = kLambdaSmall;
  const FrfOptions o;
  double n0 = 0, n1 = 0;
  for (std::size_t r = 0; r < ref.rows.size(); ++r) {
    if (ref.num(r, "Omega") != 0.0) continue;
    if (ref.num(r, "n") == 0) n0 = ref.num(r, "free_forward");
    if (ref.num(r, "n") == 1) n1 = ref.num(r, "free_forward");
  }
  ASSERT_GT(n0, 0.0);
  EXPECT_NEAR(peak_near(p, o, 2, 2, n0), n0, kTolTable32);  // H33: n = 0 free wheel
  EXPECT_NEAR(peak_near(p, o, 3, 3, n1), n1, kTolTable32);  // H44: n = 1 free wheel
}

TEST(FreeSystemPoles, H22PeaksAtTheNonRotatingFrequenciesOfOrdersTwoToFour) {
  // Table 3.2 rows n >= 2 are the model without the pressure follower term (docs/errata.md entry
  // 1); they are rotating-frame frequencies, the non-rotating ones are omega' = omega - n Omega
  // (Eq. 3.24).
  const auto ref = test::read_reference_csv("table_3_2_natural_frequencies.csv");
  TireParams p = preset("bohm");
  p.lambda = kLambdaSmall;
  int checked = 0;
  for (std::size_t r = 0; r < ref.rows.size(); ++r) {
    const double Omega = ref.num(r, "Omega");
    const int n = static_cast<int>(ref.num(r, "n"));
    if (n < 2 || (Omega != 0.0 && Omega != 100.0)) continue;
    FrfOptions o;
    o.pressure = PressureTerm::omitted;
    o.Omega_rad_s = Omega;
    const double fwd = ref.num(r, "free_forward") - n * Omega;
    const double bwd = ref.num(r, "free_backward") + n * Omega;  // |-w_b - n Omega|
    for (const double w : {std::abs(fwd), bwd}) {
      EXPECT_NEAR(peak_near(p, o, 1, 1, w), w, kTolTable32) << "n " << n << " Omega " << Omega;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 12);
}

// The modes code (Ch. 3, an eigen-solver of Eq. 3.11) and these receptances share only the
// coefficients of ring_coefficients.h; with lambda -> 0 the peaks sit at its eigenvalues.
constexpr double kTolModes = 0.005;  // rad/s, a fraction of the peak width at lambda = 1e-5

TEST(FreeSystemPoles, PeaksAgreeWithTheModesSolverInTheNonRotatingDefinition) {
  TireParams p = preset("bohm");
  p.lambda = kLambdaSmall;
  for (const auto ring : {RingType::inextensible, RingType::extensible}) {
    for (const double Omega : {0.0, 100.0}) {
      FrfOptions o;
      o.ring = ring;
      o.Omega_rad_s = Omega;
      ModeOptions mo;
      mo.ring = ring;
      mo.frame = Frame::nonrotating;  // Eq. (3.24)
      for (int n = 0; n <= 4; ++n) {
        // n = 0 enters theta_r (H33), n = 1 the wheel (H44), n >= 2 the treadband (H22)
        const int k = n == 0 ? 2 : (n == 1 ? 3 : 1);
        for (const auto& f : natural_frequencies(p, mo, n, Omega)) {
          if (f.set != FrequencySet::low) continue;
          if (n <= 1 && f.branch == Branch::backward) continue;  // same magnitude at Omega = 0
          if (n <= 1 && Omega != 0.0 && ring == RingType::extensible) continue;
          const double w = std::abs(f.omega_rad_s);
          EXPECT_NEAR(peak_near(p, o, k, k, w), w, kTolModes)
              << to_string(ring) << " n " << n << " Omega " << Omega << " " << to_string(f.branch);
        }
      }
    }
  }
}

TEST(ExtensibleRing, MatricesAreThoseOfTheModesSolver) {
  const TireParams p = preset("bohm");
  FrfOptions o;
  o.ring = RingType::extensible;
  o.Omega_rad_s = 70.0;
  o.modes = 4;
  o.tail = false;
  const FrfModel m(p, o);
  ModeOptions mo;
  mo.ring = RingType::extensible;
  for (const auto& e : m.coefficients().ext_) {
    if (e.n < 0) continue;  // modal_block covers n >= 0
    const auto b = modal_block(p, mo, e.n, o.Omega_rad_s);
    const int s = e.size;
    const double scale = b.K.norm();
    EXPECT_LT((b.M - e.M.topLeftCorner(s, s)).norm(), 1e-15 * scale) << e.n;
    EXPECT_LT((b.C - cdouble(0.0, 1.0) * e.G.topLeftCorner(s, s)).norm(), 1e-15 * scale) << e.n;
    EXPECT_LT((b.K - e.K.topLeftCorner(s, s)).norm(), 1e-15 * scale) << e.n;
  }
}

TEST(ModalMatrices, RotatingFrameFormHasTheNaturalFrequenciesOfTheModesSolver) {
  // Section 4.1 (the form Chapter 5 uses): the undamped P(w) = -w^2 M + j w G + K of Eq. (4.3) is
  // singular at the rotating-frame natural frequencies of the in-extensible ring with a free wheel.
  TireParams p = preset("bohm");
  p.lambda = 0.0;
  const double Omega = 100.0;
  ModeOptions mo;  // in-extensible, free wheel, follower term, rotating frame
  for (int n = 0; n <= 4; ++n) {
    const auto mm =
        modal_matrices(p, PressureTerm::follower, Frame::rotating, DampingModel::thesis, n, Omega);
    for (const auto& f : natural_frequencies(p, mo, n, Omega)) {
      if (f.set != FrequencySet::low) continue;
      const double w = f.omega_rad_s;
      const Eigen::MatrixXcd P = -w * w * mm.M.cast<cdouble>() +
                                 cdouble(0.0, w) * mm.G.cast<cdouble>() + mm.K.cast<cdouble>();
      const double smin = Eigen::JacobiSVD<Eigen::MatrixXcd>(P).singularValues().minCoeff();
      EXPECT_LT(smin, 1e-9 * mm.K.norm()) << "n " << n << " w " << w;
    }
  }
}

// ---- truncation and the tail correction ---------------------------------------------------------

FrfOptions long_sum(FrfOptions o) {
  o.modes = 20000;
  o.tail = false;
  return o;
}

// 1e-7 at 3000 rad/s; measured 2.4e-10, which is the 20000-mode reference's own truncation (the
// s^0..s^2 tail alone gave 5.7e-9).
constexpr double kTolTail3000 = 1e-7;
// At 50 rad/s the 20000-mode reference itself lacks sum_{n > 20000} n^2/k_n ~ 1.5e-11 of H22.
constexpr double kTolTail50 = 1e-10;

TEST(Truncation, TailCorrectedH22WithHundredModesMatchesTwentyThousandModes) {
  const TireParams p = preset("bohm");
  FrfOptions o;
  o.Omega_rad_s = 100.0;
  const FrfOptions r = long_sum(o);
  for (const auto& [w, tol] : {std::pair{3000.0, kTolTail3000}, std::pair{50.0, kTolTail50}}) {
    const cdouble h = eval(p, o, w).T(1, 1);
    const cdouble ref = eval(p, r, w).T(1, 1);
    EXPECT_LT(std::abs(h - ref) / std::abs(ref), tol) << "omega " << w;
  }
}

TEST(Truncation, PlainH22ConvergesAsNToTheMinusThree) {
  // terms n^2 t11_n ~ n^2 / k'_n ~ R^4 / (EI n^4): the remainder falls as N^-3
  const TireParams p = preset("bohm");
  FrfOptions o;
  o.tail = false;
  const cdouble ref = eval(p, long_sum(o), 500.0).T(1, 1);
  auto err = [&](int N) {
    o.modes = N;
    return std::abs(eval(p, o, 500.0).T(1, 1) - ref);
  };
  const double rate = std::log2(err(100) / err(200));
  EXPECT_NEAR(rate, 3.0, 0.15);
}

TEST(Truncation, TailCorrectionConvergesAtLeastAsNToTheMinusThirteen) {
  // After the s^0..s^6 terms the first neglected one is ~ omega^7 n^2 c m^3 / k^5 per order, with
  // k ~ n^4 and c ~ sqrt(m k) ~ n^2: ~ n^-16, a remainder ~ N^-15. Measured at N = 20 and 40,
  // where it is still 80x above the 20000-mode reference's own truncation (2e-10 of H22); the
  // s^0..s^2 tail alone gives a rate of 7.
  const TireParams p = preset("bohm");
  FrfOptions o;
  const double w = 3000.0;
  const cdouble ref = eval(p, long_sum(o), w).T(1, 1);
  auto err = [&](int N) {
    o.modes = N;
    return std::abs(eval(p, o, w).T(1, 1) - ref);
  };
  const double rate = std::log2(err(20) / err(40));
  EXPECT_GT(rate, 13.0);
}

// The default accuracy: 1e-6 of each function's maximum over the default grid.
constexpr double kTolDefault = 1e-6;

TEST(Truncation, DefaultsAreAccurateToOnePpmOfEachFunctionsMaximumOnTheDefaultGrid) {
  const TireParams p = preset("bohm");
  std::vector<double> grid;
  for (int i = 0; i < 1000; ++i) grid.push_back(2.0 * kPi * std::pow(500.0, i / 999.0));
  struct Setting {
    RingType ring;
    double Omega;
  };
  for (const auto& [ring, Omega] :
       {Setting{RingType::inextensible, 0.0}, Setting{RingType::inextensible, 100.0},
        Setting{RingType::extensible, 100.0}}) {
    FrfOptions o;
    o.ring = ring;
    o.Omega_rad_s = Omega;
    std::vector<const FunctionInfo*> fns;
    for (const auto& f : function_table()) {
      if (f.kind != FunctionKind::free_t) fns.push_back(&f);
    }
    // the extensible reference: 4000 orders with its own tail (the plain extensible H11 converges
    // only as 1/N, so a plain sum would be a poor reference)
    FrfOptions r = long_sum(o);
    if (ring == RingType::extensible) {
      r.modes = 4000;
      r.tail = true;
    }
    const FrfModel fast(p, o), ref(p, r);
    FrfWorkspace wf(fast), wr(ref);
    std::vector<double> peak(fns.size()), err(fns.size());
    std::vector<cdouble> a(fns.size()), b(fns.size());
    for (const double w : grid) {
      evaluate_named(fast, wf, w, fns, Quantity::receptance, a);
      evaluate_named(ref, wr, w, fns, Quantity::receptance, b);
      for (std::size_t j = 0; j < fns.size(); ++j) {
        peak[j] = std::max(peak[j], std::abs(b[j]));
        err[j] = std::max(err[j], std::abs(a[j] - b[j]));
      }
    }
    for (std::size_t j = 0; j < fns.size(); ++j) {
      if (peak[j] == 0.0) continue;  // identically zero at Omega = 0 (H12, Ha2, ...)
      EXPECT_LT(err[j], kTolDefault * peak[j])
          << fns[j]->name << " " << to_string(ring) << " Omega " << Omega;
    }
  }
}

// At speed the extensible ring's orders +n and -n together fall only as 1/n^2, so its plain
// series converges as 1/N and a 20000-mode sum is off by ~1e-4 of Hb2. The independent reference
// is that series extrapolated to N = infinity (Richardson for a 1/N error: 2 S(2M) - S(M)),
// checked by extrapolating from two pairs. Measured: the two extrapolations agree to 1.2e-8; N =
// 100 with the tail is within 9e-9 of them (1.4e-4 when the tail stopped at its last explicit
// order).
constexpr double kTolExtrapolated = 1e-7;

TEST(Truncation, ExtensibleTailAtSpeedMatchesTheSeriesExtrapolatedToInfiniteN) {
  const TireParams p = preset("bohm");
  FrfOptions o;
  o.ring = RingType::extensible;
  o.Omega_rad_s = 150.0;
  const auto fns = resolve_functions({"H11", "H22", "Hb1", "Hb2", "Hg2"}, o);
  std::vector<double> grid;  // 1..500 Hz, with the sensitive neighbourhood of 415 Hz
  for (int i = 0; i < 24; ++i) grid.push_back(2.0 * kPi * (1.0 + 499.0 * i / 23.0));
  for (int i = 0; i < 8; ++i) grid.push_back(2.0 * kPi * (413.0 + 0.5 * i));
  auto series = [&](int N, bool tail) {
    FrfOptions q = o;
    q.modes = N;
    q.tail = tail;
    const FrfModel model(p, q);
    FrfWorkspace ws(model);
    std::vector<cdouble> out(grid.size() * fns.size());
    for (std::size_t k = 0; k < grid.size(); ++k) {
      evaluate_named(model, ws, grid[k], fns, Quantity::receptance,
                     std::span<cdouble>(out.data() + k * fns.size(), fns.size()));
    }
    return out;
  };
  const auto s10 = series(10000, false), s20 = series(20000, false), s40 = series(40000, false);
  const auto tail = series(100, true);
  std::vector<double> peak(fns.size()), consistency(fns.size()), err(fns.size()), plain(fns.size());
  for (std::size_t i = 0; i < s40.size(); ++i) {
    const std::size_t j = i % fns.size();
    const cdouble r1 = 2.0 * s20[i] - s10[i], r2 = 2.0 * s40[i] - s20[i];
    peak[j] = std::max(peak[j], std::abs(r2));
    consistency[j] = std::max(consistency[j], std::abs(r2 - r1));
    err[j] = std::max(err[j], std::abs(tail[i] - r2));
    plain[j] = std::max(plain[j], std::abs(s20[i] - r2));
  }
  for (std::size_t j = 0; j < fns.size(); ++j) {
    ASSERT_GT(peak[j], 0.0) << fns[j]->name;
    EXPECT_LT(consistency[j], kTolExtrapolated * peak[j]) << fns[j]->name << ": not 1/N";
    EXPECT_LT(err[j], kTolExtrapolated * peak[j]) << fns[j]->name;
  }
  // the reason for the extrapolation: the plain 20000-mode sum of Hb2 is far off
  EXPECT_GT(plain[3], 1e-5 * peak[3]);
}

TEST(Truncation, ExtensibleTailIsContinuousInNAcrossItsSampledOrders) {
  // The remainder is fitted through orders near n_end/4, n_end/2 and n_end (n_end = max(16384,
  // 2N)); for N past n_end/4 and n_end/2 the samples move. The result must not jump with N.
  const TireParams p = preset("bohm");
  FrfOptions o;
  o.ring = RingType::extensible;
  o.Omega_rad_s = 150.0;
  const auto fns = resolve_functions({"H11", "Hb2"}, o);
  auto at = [&](int N) {
    FrfOptions q = o;
    q.modes = N;
    const FrfModel model(p, q);
    FrfWorkspace ws(model);
    std::vector<cdouble> out(fns.size());
    evaluate_named(model, ws, 2.0 * kPi * 300.0, fns, Quantity::receptance, out);
    return out;
  };
  const auto ref = at(100);
  for (int N : {4000, 4095, 4096, 6000, 8191, 8192, 10000}) {
    const auto v = at(N);
    for (std::size_t j = 0; j < fns.size(); ++j) {
      EXPECT_LT(std::abs(v[j] - ref[j]), kTolExtrapolated * std::abs(ref[j]))
          << fns[j]->name << " N " << N;
    }
  }
}

TEST(Truncation, AdaptiveModesMeetTheRequestedTolerance) {
  const TireParams p = preset("bohm");
  FrfOptions o;
  o.tail = false;
  std::vector<double> grid;
  for (int i = 0; i < 60; ++i) grid.push_back(2.0 * kPi * std::pow(500.0, i / 59.0));
  const int N = choose_modes(p, o, grid, 1e-4);
  EXPECT_GE(N, 64);  // the plain H22 needs hundreds of modes for 1e-4 near 3000 rad/s
  o.modes = N;
  const FrfModel m(p, o), r(p, long_sum(o));
  FrfWorkspace wm(m), wr(r);
  double peak = 0.0, err = 0.0;
  for (const double w : grid) {
    TransferMatrix a, b;
    evaluate_transfer(m, wm, w, a);
    evaluate_transfer(r, wr, w, b);
    peak = std::max(peak, std::abs(b.T(1, 1)));
    err = std::max(err, std::abs(a.T(1, 1) - b.T(1, 1)));
  }
  // the doubling test estimates the error of N/2; the returned N is better by about 8x
  EXPECT_LT(err, 1e-4 * peak);
  EXPECT_THROW(choose_modes(p, o, grid, 0.0), InputError);
}

// The accuracy asked of --tol below, and the N it may take for it with the tail: N = 35-50 meet
// 1e-6 on 1..500 Hz at 0 and 150 rad/s (docs/transfer-functions.md); the plain sum needs ~2000.
constexpr double kTolAdaptive = 1e-6;
constexpr int kModesAdaptiveAtMost = 61;

TEST(Truncation, FunctionsFallIntoTheFamiliesOfTheirDefinition) {
  // H and T elements (Eqs. 6.11-6.13), Case I/II/III (Table 7.1), the determinants (Section 7.5)
  const std::pair<const char*, char> expected[] = {{"H11", 'H'}, {"H52", 'H'}, {"T12", 'H'},
                                                   {"Ha2", 'a'}, {"Hb3", 'b'}, {"Hg1", 'g'},
                                                   {"det", 'd'}, {"det_alpha", 'd'}};
  for (const auto& [name, family] : expected) {
    const FunctionInfo* f = find_function(name);
    ASSERT_NE(f, nullptr) << name;
    EXPECT_EQ(function_family(*f), family) << name;
  }
}

TEST(Truncation, AdaptiveModesWithTheTailMeetOnePpmWithFewModes) {
  const TireParams p = preset("bohm");
  std::vector<double> grid;
  for (int i = 0; i < 60; ++i) grid.push_back(2.0 * kPi * std::pow(500.0, i / 59.0));
  std::vector<const FunctionInfo*> fns;
  for (const auto& f : function_table()) {
    if (f.kind == FunctionKind::free_h || f.kind == FunctionKind::case_fn) fns.push_back(&f);
  }
  const std::size_t nf = fns.size();
  for (const auto& [ring, Omega] :
       {std::pair{RingType::inextensible, 0.0}, std::pair{RingType::inextensible, 150.0},
        std::pair{RingType::extensible, 0.0}}) {
    FrfOptions o;
    o.ring = ring;
    o.Omega_rad_s = Omega;
    const int N = choose_modes(p, o, grid, kTolAdaptive);
    EXPECT_LE(N, kModesAdaptiveAtMost) << "Omega " << Omega;
    o.modes = N;
    // reference: the plain 20000-mode sum (in-extensible); the extensible ring's plain sum
    // converges only as 1/N, so there the series extrapolated to infinite N, 2 S(8000) - S(4000)
    auto values = [&](const FrfOptions& opt) {
      const FrfModel m(p, opt);
      FrfWorkspace ws(m);
      std::vector<cdouble> v(grid.size() * nf);
      for (std::size_t k = 0; k < grid.size(); ++k) {
        evaluate_named(m, ws, grid[k], fns, Quantity::receptance,
                       std::span<cdouble>(v.data() + k * nf, nf));
      }
      return v;
    };
    std::vector<cdouble> ref;
    if (ring == RingType::inextensible) {
      ref = values(long_sum(o));
    } else {
      FrfOptions a = long_sum(o), b = long_sum(o);
      a.modes = 8000;
      b.modes = 4000;
      const auto va = values(a), vb = values(b);
      for (std::size_t i = 0; i < va.size(); ++i) ref.push_back(2.0 * va[i] - vb[i]);
    }
    const auto got = values(o);
    // each function's error relative to its maximum; one below 1e-9 of its family's largest (H,
    // H_alpha, H_beta, H_gamma) is taken as vanishing (by symmetry: H12 at Omega = 0, H_beta2 and
    // H_beta3 of the non-rotating extensible ring) and measured relative to that largest instead
    std::vector<double> peak(nf, 0.0), err(nf, 0.0);
    std::map<char, double> family;
    for (std::size_t j = 0; j < nf; ++j) {
      for (std::size_t k = 0; k < grid.size(); ++k) {
        peak[j] = std::max(peak[j], std::abs(ref[k * nf + j]));
        err[j] = std::max(err[j], std::abs(got[k * nf + j] - ref[k * nf + j]));
      }
      double& f = family[function_family(*fns[j])];
      f = std::max(f, peak[j]);
    }
    for (std::size_t j = 0; j < nf; ++j) {
      const double largest = family[function_family(*fns[j])];
      const double scale = peak[j] < 1e-9 * largest ? largest : peak[j];
      EXPECT_LT(err[j], kTolAdaptive * scale) << fns[j]->name << " Omega " << Omega << " N " << N;
    }
  }
}

TEST(Parallel, ThreadsWithTheirOwnWorkspacesGiveTheSerialBits) {
  // The sweep engine's use: one immutable model, one workspace per thread, one slot per point.
  const TireParams p = preset("bohm");
  FrfOptions o;
  o.Omega_rad_s = 100.0;
  const FrfModel model(p, o);
  const auto fns = resolve_functions({"H11", "H22", "Hb1", "Hg1"}, o);
  const int n_points = 400;
  const std::size_t nf = fns.size();
  std::vector<cdouble> serial(n_points * nf), parallel(serial.size());
  {
    FrfWorkspace ws(model);
    for (int k = 0; k < n_points; ++k) {
      evaluate_named(model, ws, 10.0 + 7.5 * k, fns, Quantity::receptance,
                     std::span<cdouble>(serial.data() + k * nf, nf));
    }
  }
#pragma omp parallel num_threads(2)
  {
    FrfWorkspace ws(model);
#pragma omp for schedule(static)
    for (int k = 0; k < n_points; ++k) {
      evaluate_named(model, ws, 10.0 + 7.5 * k, fns, Quantity::receptance,
                     std::span<cdouble>(parallel.data() + k * nf, nf));
    }
  }
  EXPECT_EQ(serial, parallel);
}

// ---- extensible ring ----------------------------------------------------------------------------

TEST(ExtensibleRing, ConvergesToTheInextensibleRingAsOneOverEA) {
  TireParams p = preset("bohm");
  for (const auto damping : {DampingModel::thesis, DampingModel::relative}) {
    FrfOptions o;
    o.Omega_rad_s = 100.0;
    o.damping = damping;
    o.phi_rad = 10.0 * kDeg;
    o.phi0_rad = -90.0 * kDeg;
    const Matrix5c inext = eval(p, o, 700.0).T;
    o.ring = RingType::extensible;
    auto diff = [&](double EA) {
      p.EA = EA;
      return rel(eval(p, o, 700.0).T, inext);
    };
    const double d7 = diff(6e7), d9 = diff(6e9), d11 = diff(6e11);
    // first order in 1/EA: a factor 100 per two decades
    EXPECT_NEAR(std::log10(d7 / d9), 2.0, 0.05) << to_string(damping);
    EXPECT_LT(d11, 1e-6) << to_string(damping);
  }
}

TEST(ExtensibleRing, KeepsTheIsotropyIdentitiesAtFiniteEA) {
  // H12 = -H21, H44 = H55 and H45 = -H54 follow from the axisymmetry and hold at any EA;
  // H52 = -H41 and H45 = 0 are in-extensible identities (w_1, v_1 are no longer locked to a rigid
  // translation): at EA = 6e5 N H52 + H41 is 1.6e-3 of H41 and vanishes as EA -> inf (test above).
  const TireParams p = preset("bohm");  // EA = 6e5 N
  FrfOptions o;
  o.ring = RingType::extensible;
  o.Omega_rad_s = 100.0;
  for (const double w : {100.0, 1200.0}) {
    const Matrix5c H = eval(p, o, w).T;
    const double scale = H.norm();
    EXPECT_LT(std::abs(H(0, 1) + H(1, 0)), kTolIdentity * scale);
    EXPECT_LT(std::abs(H(3, 3) - H(4, 4)), kTolIdentity * scale);
    EXPECT_LT(std::abs(H(3, 4) + H(4, 3)), kTolIdentity * scale);
    EXPECT_GT(std::abs(H(4, 1) + H(3, 0)), 1e-4 * std::abs(H(3, 0)));
  }
}

// ---- damping models -----------------------------------------------------------------------------

// At 1 rad/s the free wheel's flexible modes (>= 385 rad/s) add ~1e-5 of the rigid-body term.
constexpr double kTolRigidBody = 1e-3;

TEST(DampingModels, RelativeDampingGivesTheRigidBodyReceptanceOfTheFreeWheel) {
  const TireParams p = preset("bohm");
  const double M = p.m + 2.0 * kPi * p.R * p.rhoA;
  const double w = 1.0;
  FrfOptions o;
  o.damping = DampingModel::relative;
  const cdouble h44 = eval(p, o, w).T(3, 3);
  const double rigid = -1.0 / (M * w * w);
  EXPECT_LT(std::abs(h44 - rigid) / std::abs(rigid), kTolRigidBody);
  // the thesis's dampers to ground: damping-dominated, about -7e-5 - 2.4e-3 j m/N (docs/errata.md
  // entry T6)
  o.damping = DampingModel::thesis;
  const cdouble t44 = eval(p, o, w).T(3, 3);
  EXPECT_GT(std::abs(t44 - rigid), 0.9 * std::abs(rigid));
  EXPECT_NEAR(t44.imag(), -2.4e-3, 0.1e-3);
}

TEST(DampingModels, AgreeForTheRingOrdersAboveOne) {
  // n >= 2 damping is identical; only the n = 0, 1 blocks differ, and they do not enter the
  // sum over n >= 2 of H22 except through the n = 1 term.
  const TireParams p = preset("bohm");
  FrfOptions a, b;
  b.damping = DampingModel::relative;
  a.phi_rad = b.phi_rad = 0.0;
  const FrfModel ma(p, a), mb(p, b);
  for (const double w : {100.0, 800.0}) {
    const auto r1a = ma.receptance1(w), r1b = mb.receptance1(w);
    EXPECT_GT(std::abs(r1a.t33 - r1b.t33), 1e-3 * std::abs(r1a.t33));
    for (int n = 2; n < 50; ++n) EXPECT_DOUBLE_EQ(ma.modal(n).c, mb.modal(n).c);
  }
}

// ---- status and quantities ----------------------------------------------------------------------

TEST(Status, AnExactRigidBodyPoleIsReportedNotThrown) {
  const TireParams p = preset("bohm");
  const FrfOptions o;
  TransferMatrix t;
  EXPECT_NO_THROW(t = eval(p, o, 0.0));  // omega = 0: the free wheel's translation is a pole
  EXPECT_FALSE(t.finite);
  EXPECT_TRUE(eval(p, o, 10.0).finite);
}

TEST(Quantities, MobilityAndAccelerationMultiplyMotionsByJOmega) {
  const TireParams p = preset("bohm");
  const FrfOptions o;
  const FrfModel m(p, o);
  FrfWorkspace ws(m);
  const std::vector<const FunctionInfo*> fns{find_function("H22"), find_function("Ha1"),
                                             find_function("Hb1")};
  std::vector<cdouble> r(3), mob(3), acc(3);
  const double w = 321.0;
  evaluate_named(m, ws, w, fns, Quantity::receptance, r);
  evaluate_named(m, ws, w, fns, Quantity::mobility, mob);
  evaluate_named(m, ws, w, fns, Quantity::accelerance, acc);
  const cdouble jw{0.0, w};
  EXPECT_LT(std::abs(mob[0] - jw * r[0]), 1e-15 * std::abs(mob[0]));
  EXPECT_LT(std::abs(acc[0] + w * w * r[0]), 1e-15 * std::abs(acc[0]));
  EXPECT_EQ(mob[1], r[1]);  // Z/W is the same ratio of velocities
  EXPECT_LT(std::abs(mob[2] - r[2] / jw), 1e-15 * std::abs(mob[2]));  // F_z / (j omega W)
  EXPECT_EQ(function_unit(*fns[0], Quantity::mobility), "(m/s)/N");
  EXPECT_EQ(function_unit(*fns[2], Quantity::accelerance), "N/(m/s^2)");
}

TEST(Names, UnknownOrMisplacedNamesAreInputErrors) {
  FrfOptions o;
  EXPECT_THROW(resolve_functions({"H23"}, o), InputError);
  o.phi_rad = 0.0;
  EXPECT_THROW(resolve_functions({"H22"}, o), InputError);
  EXPECT_EQ(resolve_functions({"T22"}, o).front()->row, 1);
  EXPECT_EQ(function_table().size(), 13u + 8u + 25u + 2u);
}

}  // namespace
}  // namespace ringtire
