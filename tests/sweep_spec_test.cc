// Sweep specifications (validation with key and line), designs (factorial order, Latin hypercube
// stratification, coupled axes) and the peak refinement of the derived metrics.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include <ringtire/sweep/design.h>
#include <ringtire/sweep/engine.h>
#include "sweeps/peaks.h"
#include <ringtire/sweep/quantity.h>
#include <ringtire/sweep/spec.h>

namespace ringtire::sweeps {
namespace {

using ::testing::HasSubstr;

constexpr const char* kQuantity = "[[quantity]]\nkind = \"natural_frequencies\"\nn = [2]\n";

/// The message of the InputError that parsing (and building the plan of) `text` throws.
std::string error_of(const std::string& text) {
  try {
    const SweepSpec spec = parse_sweep_spec(text, "spec.toml");
    const Plan plan(spec, Shard{}, "test");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SweepSpec, UnknownTopLevelKeyIsAnErrorWithItsLine) {
  const auto msg = error_of(std::string("[model]\nOmega = 10.0\n\n[desing]\ntype = \"factorial\"\n") +
                            kQuantity);
  EXPECT_THAT(msg, HasSubstr("spec.toml:4:"));
  EXPECT_THAT(msg, HasSubstr("unknown key 'desing'"));
}

TEST(SweepSpec, UnknownKeyInsideAnAxisNamesKeyAndLine) {
  const auto msg = error_of(std::string("[[axis]]\nparam = \"kw\"\nvalue = [1e5]\n") + kQuantity);
  EXPECT_THAT(msg, HasSubstr("spec.toml:3:"));
  EXPECT_THAT(msg, HasSubstr("unknown key 'value'"));
}

TEST(SweepSpec, InvertedRangeIsRejected) {
  const auto msg = error_of(std::string("[[axis]]\nparam = \"EA\"\n"
                                        "log = { from = 1e8, to = 1e4, count = 5 }\n") + kQuantity);
  EXPECT_THAT(msg, HasSubstr("spec.toml:3:"));
  EXPECT_THAT(msg, HasSubstr("inverted"));
}

TEST(SweepSpec, EmptyRangeIsRejected) {
  const auto msg = error_of(std::string("[[axis]]\nparam = \"kw\"\n"
                                        "lin = { from = 1e5, to = 1e5, count = 5 }\n") + kQuantity);
  EXPECT_THAT(msg, HasSubstr("empty"));
  const auto msg2 = error_of(std::string("[[axis]]\nparam = \"kw\"\nvalues = []\n") + kQuantity);
  EXPECT_THAT(msg2, HasSubstr("spec.toml:3:"));
  EXPECT_THAT(msg2, HasSubstr("empty"));
}

TEST(SweepSpec, NonPhysicalAxisValueNamesParameterUnitAndRange) {
  const auto msg = error_of(std::string("\n[[axis]]\nparam = \"kw\"\nvalues = [7e5, -1.0]\n") +
                            kQuantity);
  EXPECT_THAT(msg, HasSubstr("spec.toml:2:"));
  EXPECT_THAT(msg, HasSubstr("'kw'"));
  EXPECT_THAT(msg, HasSubstr("N/m^2"));
}

TEST(SweepSpec, UnknownParameterAndUnknownQuantityKindAreErrors) {
  EXPECT_THAT(error_of(std::string("[[axis]]\nparam = \"kx\"\nvalues = [1.0]\n") + kQuantity),
              HasSubstr("unknown parameter 'kx'"));
  const auto msg = error_of("[model]\n\n[[quantity]]\nkind = \"eigenvalues\"\n");
  EXPECT_THAT(msg, HasSubstr("spec.toml:3:"));
  EXPECT_THAT(msg, HasSubstr("unknown kind"));
  EXPECT_THAT(msg, HasSubstr("natural_frequencies"));
}

TEST(SweepSpec, UnknownQuantityOptionIsAnErrorWithTheQuantityLine) {
  const auto msg = error_of("[[quantity]]\nkind = \"natural_frequencies\"\nbranches = \"both\"\n");
  EXPECT_THAT(msg, HasSubstr("spec.toml:1:"));
  EXPECT_THAT(msg, HasSubstr("unknown key 'branches'"));
}

TEST(SweepSpec, HighSetOfTheInextensibleRingIsRejected) {
  const auto msg = error_of("[[quantity]]\nkind = \"natural_frequencies\"\nset = \"high\"\n");
  EXPECT_THAT(msg, HasSubstr("extensible"));
}

TEST(SweepSpec, FrequencyQuantityWithoutGridIsRejected) {
  EXPECT_THAT(error_of("[[quantity]]\nkind = \"frf\"\nfunction = \"H22\"\n"),
              HasSubstr("frequency grid"));
}

TEST(SweepSpec, CoupledValueOutOfRangeIsFoundBeforeAnyWork) {
  // kv = 2e4 kw leaves the range of kv at the second point.
  const auto msg = error_of(std::string("[[axis]]\nparam = \"kw\"\nvalues = [1e5, 1e6]\n"
                                        "[[axis]]\nparam = \"kv\"\n"
                                        "coupled = { param = \"kw\", factor = 2e4 }\n") +
                            kQuantity);
  EXPECT_THAT(msg, HasSubstr("the design reaches the point (kw = 1000000 N/m^2, kv = 2e+10 N/m^2)"));
  EXPECT_THAT(msg, HasSubstr("'kv'"));
}

TEST(SweepSpec, LatinHypercubeNeedsRangesAndSamples) {
  EXPECT_THAT(error_of(std::string("[design]\ntype = \"latin-hypercube\"\nsamples = 10\n"
                                   "[[axis]]\nparam = \"kw\"\nvalues = [1e5, 1e6]\n") + kQuantity),
              HasSubstr("range"));
  EXPECT_THAT(error_of(std::string("[design]\ntype = \"latin-hypercube\"\n"
                                   "[[axis]]\nparam = \"kw\"\nlin = {from = 1e5, to = 1e6}\n") +
                       kQuantity),
              HasSubstr("samples"));
}

TEST(SweepSpec, FrequencyInHzIsStoredInRadPerSecond) {
  const SweepSpec spec = parse_sweep_spec(
      std::string("[frequency]\nunit = \"Hz\"\nlin = { from = 1, to = 3, count = 3 }\n") + kQuantity,
      "spec.toml");
  ASSERT_EQ(spec.frequencies_rad_s.size(), 3u);
  EXPECT_DOUBLE_EQ(spec.frequencies_rad_s[1], 2.0 * 2.0 * std::numbers::pi);
}

// ---- designs ------------------------------------------------------------------------------------

TEST(SweepDesign, FactorialEnumeratesEveryCombinationWithTheLastAxisFastest) {
  const SweepSpec spec = parse_sweep_spec(std::string("[[axis]]\nparam = \"kw\"\nvalues = [1e5, 2e5]\n"
                                                      "[[axis]]\nparam = \"Omega\"\n"
                                                      "values = [0, 10, 20]\n") + kQuantity,
                                          "spec.toml");
  const Design d(spec);
  ASSERT_EQ(d.size(), 6u);
  EXPECT_EQ(d.point(0).params.kw, 1e5);
  EXPECT_EQ(d.point(1).Omega_rad_s, 10.0);
  EXPECT_EQ(d.point(2).Omega_rad_s, 20.0);
  EXPECT_EQ(d.point(3).params.kw, 2e5);
  EXPECT_EQ(d.point(3).Omega_rad_s, 0.0);
}

TEST(SweepDesign, CoupledAxisFollowsItsTargetAsInFigure32) {
  const SweepSpec spec = parse_sweep_spec(std::string("[[axis]]\nparam = \"kw\"\n"
                                                      "values = [2e5, 5e5, 1e6]\n"
                                                      "[[axis]]\nparam = \"kv\"\n"
                                                      "coupled = { param = \"kw\", factor = 0.6 }\n") +
                                              kQuantity,
                                          "spec.toml");
  const Design d(spec);
  for (std::size_t i = 0; i < d.size(); ++i) {
    EXPECT_EQ(d.point(i).params.kv, 0.6 * d.point(i).params.kw);
  }
}

TEST(SweepDesign, OneAtATimeVariesEachAxisAroundTheBasePoint) {
  const SweepSpec spec = parse_sweep_spec(std::string("[[axis]]\nparam = \"kw\"\nvalues = [1e5, 2e5]\n"
                                                      "[[axis]]\nparam = \"EI\"\nvalues = [1, 2, 3]\n"
                                                      "[design]\ntype = \"one-at-a-time\"\n") +
                                              kQuantity,
                                          "spec.toml");
  const Design d(spec);
  ASSERT_EQ(d.size(), 1u + 2u + 3u);
  const TireParams base = preset("bohm");
  EXPECT_EQ(d.point(0).params.kw, base.kw);
  EXPECT_EQ(d.point(0).params.EI, base.EI);
  EXPECT_EQ(d.point(2).params.kw, 2e5);
  EXPECT_EQ(d.point(2).params.EI, base.EI);
  EXPECT_EQ(d.point(5).params.EI, 3.0);
  EXPECT_EQ(d.point(5).params.kw, base.kw);
}

SweepSpec hypercube(std::uint64_t seed, std::size_t samples) {
  return parse_sweep_spec("[design]\ntype = \"latin-hypercube\"\nsamples = " +
                              std::to_string(samples) + "\nseed = " + std::to_string(seed) +
                              "\n[[axis]]\nparam = \"kw\"\nlin = { from = 2e5, to = 2e6 }\n"
                              "[[axis]]\nparam = \"EA\"\nlog = { from = 1e4, to = 1e8 }\n" +
                              kQuantity,
                          "spec.toml");
}

TEST(SweepDesign, LatinHypercubeHasExactlyOnePointInEveryStratumOfEveryAxis) {
  constexpr std::size_t kSamples = 97;
  const SweepSpec spec = hypercube(42, kSamples);
  const Design d(spec);
  ASSERT_EQ(d.size(), kSamples);
  std::set<std::size_t> kw_strata, ea_strata;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const auto p = d.point(i).params;
    const double u_kw = (p.kw - 2e5) / (2e6 - 2e5);
    const double u_ea = (std::log(p.EA) - std::log(1e4)) / (std::log(1e8) - std::log(1e4));
    ASSERT_GE(u_kw, 0.0);
    ASSERT_LT(u_kw, 1.0);
    ASSERT_GE(u_ea, 0.0);
    ASSERT_LT(u_ea, 1.0);
    kw_strata.insert(static_cast<std::size_t>(u_kw * kSamples));
    ea_strata.insert(static_cast<std::size_t>(u_ea * kSamples));
  }
  EXPECT_EQ(kw_strata.size(), kSamples);  // a permutation of the strata: each exactly once
  EXPECT_EQ(ea_strata.size(), kSamples);
}

TEST(SweepDesign, LatinHypercubeIsReproducibleFromItsSeedAndChangesWithIt) {
  const SweepSpec a = hypercube(7, 20), b = hypercube(7, 20), c = hypercube(8, 20);
  const Design da(a), db(b), dc(c);
  int differ = 0;
  for (std::size_t i = 0; i < da.size(); ++i) {
    EXPECT_EQ(da.point(i).params.kw, db.point(i).params.kw);
    EXPECT_EQ(da.point(i).params.EA, db.point(i).params.EA);
    differ += da.point(i).params.kw != dc.point(i).params.kw;
  }
  EXPECT_GT(differ, 15);
}

TEST(SweepDesign, LatinHypercubePairsTheAxesWithoutCorrelation) {
  // Independent permutations: the rank correlation of two axes is O(1/sqrt(n)).
  constexpr std::size_t kSamples = 2000;
  constexpr double kTolCorrelation = 5.0 / 44.7;  // five standard deviations, 1/sqrt(2000)
  const SweepSpec spec = hypercube(1, kSamples);
  const Design d(spec);
  double sxy = 0, sx = 0, sy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double x = d.point(i).params.kw, y = std::log(d.point(i).params.EA);
    sx += x;
    sy += y;
    sxy += x * y;
    sxx += x * x;
    syy += y * y;
  }
  const double n = kSamples;
  const double r = (sxy - sx * sy / n) / std::sqrt((sxx - sx * sx / n) * (syy - sy * sy / n));
  EXPECT_LT(std::abs(r), kTolCorrelation);
}

// ---- peaks --------------------------------------------------------------------------------------

TEST(SweepPeaks, ParabolicRefinementFindsAResonanceBetweenGridPointsToSecondOrder) {
  // |H| of a single-degree-of-freedom oscillator, peak at w0 sqrt(1 - 2 zeta^2).
  constexpr double kW0 = 100.0, kZeta = 0.02;
  const double w_peak = kW0 * std::sqrt(1.0 - 2.0 * kZeta * kZeta);
  // Worst error over 20 positions of the grid relative to the peak.
  auto worst_error = [&](double dw) {
    double worst = 0.0;
    for (int k = 0; k < 20; ++k) {
      std::vector<double> w, mag;
      for (double x = 50.0 + k / 20.0 * dw; x < 150.0; x += dw) {
        w.push_back(x);
        mag.push_back(1.0 / std::hypot(kW0 * kW0 - x * x, 2.0 * kZeta * kW0 * x));
      }
      const auto e = find_extrema(w, mag, true, 3);
      EXPECT_EQ(e.size(), 1u);
      worst = std::max(worst, std::abs(e.at(0).omega_rad_s - w_peak));
    }
    return worst;
  };
  const double e1 = worst_error(0.4), e2 = worst_error(0.2);
  // Halving the spacing reduces the worst error by at least about 4 (second order).
  constexpr double kMinRate = 1.8;
  EXPECT_GT(std::log2(e1 / e2), kMinRate);
  // The grid alone would be off by up to 0.1 rad/s at 0.2 rad/s spacing.
  constexpr double kTolPeak = 1e-3;  // rad/s
  EXPECT_LT(e2, kTolPeak);
}

TEST(SweepPeaks, MinimaAreAntiresonancesAndCountIsLimited) {
  std::vector<double> w, mag;
  for (int i = 0; i < 1000; ++i) {
    w.push_back(i * 0.01);
    mag.push_back(2.0 + std::cos(w.back() * 2.0 * std::numbers::pi));  // minima at 0.5, 1.5, ...
  }
  const auto e = find_extrema(w, mag, false, 2);
  ASSERT_EQ(e.size(), 2u);
  constexpr double kTolMin = 1e-5;  // parabola vs cosine at spacing 0.01
  EXPECT_NEAR(e[0].omega_rad_s, 0.5, kTolMin);
  EXPECT_NEAR(e[1].omega_rad_s, 1.5, kTolMin);
  EXPECT_NEAR(e[0].magnitude, 1.0, kTolMin);
}

}  // namespace
}  // namespace ringtire::sweeps
