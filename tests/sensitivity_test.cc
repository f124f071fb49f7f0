// The sensitivity estimators against closed forms: the Sobol' indices of the Ishigami function
// (Ishigami & Homma 1990; indices as in Saltelli et al. 2000, Sensitivity Analysis, Sec. 2.9)
// and of the Sobol' G function (Saltelli & Sobol' 1995), the elementary effects of a linear
// model on a morris design, response surfaces of exactly representable functions, and the
// derivative-based measures (DGSM, Sobol' & Kucherenko 2009) of a linear function and of the
// Ishigami function, derived in closed form below, with their bound of the total index.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include <ringtire/sweep/design.h>
#include <ringtire/sweep/sensitivity.h>
#include <ringtire/sweep/sequences.h>
#include <ringtire/sweep/spec.h>

namespace ringtire::sweeps {
namespace {

using std::numbers::pi;

/// The unit coordinates of a Saltelli design of k factors and N rows: blocks A, B, AB_1..AB_k
/// of a 2k-dimensional scrambled Sobol' sample, as the saltelli design lays them out.
std::vector<double> saltelli_unit(std::size_t N, std::size_t k, std::uint64_t seed) {
  std::vector<double> u;
  for (std::size_t block = 0; block < k + 2; ++block) {
    for (std::size_t row = 0; row < N; ++row) {
      for (std::size_t i = 0; i < k; ++i) {
        const bool from_b = block == 1 || (block >= 2 && block - 2 == i);
        u.push_back(sobol_point(row, static_cast<unsigned>(from_b ? k + i : i), true, seed));
      }
    }
  }
  return u;
}

template <class F>
std::vector<double> evaluate(const std::vector<double>& u, std::size_t k, F f) {
  std::vector<double> y;
  for (std::size_t p = 0; p < u.size() / k; ++p) y.push_back(f(&u[p * k]));
  return y;
}

void expect_within_interval(const SobolIndices& s, const std::vector<double>& S1,
                            const std::vector<double>& ST) {
  for (std::size_t i = 0; i < S1.size(); ++i) {
    EXPECT_LE(s.S1_low[i], S1[i]) << "S1 of x" << i + 1 << " = " << s.S1[i];
    EXPECT_GE(s.S1_high[i], S1[i]) << "S1 of x" << i + 1 << " = " << s.S1[i];
    EXPECT_LE(s.ST_low[i], ST[i]) << "ST of x" << i + 1 << " = " << s.ST[i];
    EXPECT_GE(s.ST_high[i], ST[i]) << "ST of x" << i + 1 << " = " << s.ST[i];
    EXPECT_LT(s.S1_low[i], s.S1_high[i]);
  }
}

TEST(SobolIndicesEstimator, IshigamiIndicesLieInTheirBootstrapIntervalsAtTwoToTheTwelve) {
  constexpr double a = 7.0, b = 0.1;
  // Closed forms: V1 = 1/2 (1 + b pi^4 / 5)^2, V2 = a^2 / 8, V13 = 8 b^2 pi^8 / 225,
  // V = a^2 / 8 + b pi^4 / 5 + b^2 pi^8 / 18 + 1/2.
  const double pi4 = std::pow(pi, 4), pi8 = std::pow(pi, 8);
  const double V1 = 0.5 * std::pow(1.0 + b * pi4 / 5.0, 2), V2 = a * a / 8.0;
  const double V13 = 8.0 * b * b * pi8 / 225.0;
  const double V = a * a / 8.0 + b * pi4 / 5.0 + b * b * pi8 / 18.0 + 0.5;
  const std::vector<double> S1 = {V1 / V, V2 / V, 0.0};
  const std::vector<double> ST = {(V1 + V13) / V, V2 / V, V13 / V};
  // The published values (0.3139, 0.4424, 0; 0.5576, 0.4424, 0.2437) to their 4 digits.
  constexpr double kTolPublished = 5e-5;
  EXPECT_NEAR(S1[0], 0.3139, kTolPublished);
  EXPECT_NEAR(ST[0], 0.5576, kTolPublished);
  EXPECT_NEAR(ST[2], 0.2437, kTolPublished);

  constexpr std::size_t kN = 4096, kK = 3;
  const auto u = saltelli_unit(kN, kK, 2026);
  const auto y = evaluate(u, kK, [&](const double* x) {
    const double x1 = -pi + 2 * pi * x[0], x2 = -pi + 2 * pi * x[1], x3 = -pi + 2 * pi * x[2];
    return std::sin(x1) + a * std::pow(std::sin(x2), 2) + b * std::pow(x3, 4) * std::sin(x1);
  });
  const SobolIndices s = sobol_indices(y, kK, {1000, 0.95, 1});
  EXPECT_EQ(s.rows, kN);
  expect_within_interval(s, S1, ST);
  // The estimates themselves: the QMC error at N = 2^12 is well under 0.02 here.
  constexpr double kTolEstimate = 0.02;
  for (std::size_t i = 0; i < kK; ++i) {
    EXPECT_NEAR(s.S1[i], S1[i], kTolEstimate);
    EXPECT_NEAR(s.ST[i], ST[i], kTolEstimate);
  }
}

TEST(SobolIndicesEstimator, GFunctionIndicesLieInTheirBootstrapIntervals) {
  // g = prod (|4 x_i - 2| + a_i) / (1 + a_i): V_i = 1 / (3 (1 + a_i)^2), V = prod (1 + V_i) - 1,
  // S_i = V_i / V, ST_i = V_i prod_(j != i) (1 + V_j) / V (Saltelli et al. 2010, Sec. 5).
  const std::vector<double> a_coef = {0.0, 1.0, 4.5, 9.0, 99.0, 99.0};
  const std::size_t k = a_coef.size();
  std::vector<double> Vi;
  double prod = 1.0;
  for (double a_i : a_coef) {
    Vi.push_back(1.0 / (3.0 * (1.0 + a_i) * (1.0 + a_i)));
    prod *= 1.0 + Vi.back();
  }
  const double V = prod - 1.0;
  std::vector<double> S1, ST;
  for (std::size_t i = 0; i < k; ++i) {
    S1.push_back(Vi[i] / V);
    ST.push_back(Vi[i] * prod / (1.0 + Vi[i]) / V);
  }
  constexpr std::size_t kN = 4096;
  const auto u = saltelli_unit(kN, k, 7);
  const auto y = evaluate(u, k, [&](const double* x) {
    double g = 1.0;
    for (std::size_t i = 0; i < 6; ++i) g *= (std::abs(4 * x[i] - 2) + a_coef[i]) / (1 + a_coef[i]);
    return g;
  });
  const SobolIndices s = sobol_indices(y, k, {1000, 0.95, 3});
  expect_within_interval(s, S1, ST);
}

TEST(SobolIndicesEstimator, BootstrapIsReproducibleFromItsSeedAndNarrowsWithTheConfidence) {
  constexpr std::size_t kN = 256, kK = 2;
  const auto u = saltelli_unit(kN, kK, 1);
  const auto y = evaluate(u, kK, [](const double* x) { return x[0] + 2 * x[1] * x[1]; });
  const SobolIndices a = sobol_indices(y, kK, {200, 0.95, 5});
  const SobolIndices b = sobol_indices(y, kK, {200, 0.95, 5});
  const SobolIndices c = sobol_indices(y, kK, {200, 0.5, 5});
  for (std::size_t i = 0; i < kK; ++i) {
    EXPECT_EQ(a.S1_low[i], b.S1_low[i]);
    EXPECT_EQ(a.ST_high[i], b.ST_high[i]);
    EXPECT_GT(a.S1_high[i] - a.S1_low[i], c.S1_high[i] - c.S1_low[i]);
  }
}

TEST(SobolIndicesEstimator, RowsWithANonFiniteResponseAreLeftOut) {
  constexpr std::size_t kN = 512, kK = 2;
  const auto u = saltelli_unit(kN, kK, 1);
  auto y = evaluate(u, kK, [](const double* x) { return x[0] + x[1]; });
  const SobolIndices clean = sobol_indices(y, kK, {0, 0.95, 1});
  y[2 * kN + 5] = std::numeric_limits<double>::quiet_NaN();  // AB_1, row 5
  const SobolIndices s = sobol_indices(y, kK, {0, 0.95, 1});
  EXPECT_EQ(s.rows, kN - 1);
  EXPECT_TRUE(std::isfinite(s.S1[0]));
  // Additive: S1 = ST = 1/2 each; one row fewer moves the estimates by O(1/N).
  constexpr double kTolOneRow = 4.0 / kN;
  EXPECT_NEAR(s.S1[0], clean.S1[0], kTolOneRow);
}

TEST(SobolIndicesEstimator, ALayoutThatIsNotNTimesKPlusTwoIsRefused) {
  const std::vector<double> y(11, 1.0);
  EXPECT_THROW(sobol_indices(y, 3), std::invalid_argument);
  EXPECT_THROW(sobol_indices(std::vector<double>(20, 1.0), 3, {10, 1.5, 1}), std::invalid_argument);
}

TEST(MorrisEstimator, LinearModelOnAMorrisDesignHasExactEffectsAndNoSpread) {
  // y = c_kw kw + c_kv kv + c_p0 p0: every effect is c_i (to_i - from_i) per unit range.
  const SweepSpec spec = parse_sweep_spec(
      "[design]\ntype = \"morris\"\ntrajectories = 12\nlevels = 6\nseed = 9\n"
      "[[axis]]\nparam = \"kw\"\nlin = { from = 4e5, to = 1.5e6 }\n"
      "[[axis]]\nparam = \"kv\"\nlin = { from = 5e4, to = 3e5 }\n"
      "[[axis]]\nparam = \"p0\"\nlin = { from = 1e5, to = 3e5 }\n"
      "[[quantity]]\nkind = \"natural_frequencies\"\nn = [2]\n",
      "spec.toml");
  const Design d(spec);
  const double c[3] = {2e-6, -5e-6, 1e-5};
  const double range[3] = {1.5e6 - 4e5, 3e5 - 5e4, 3e5 - 1e5};
  std::vector<double> u(d.size() * 3), y(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    d.unit_values(i, std::span<double>(&u[i * 3], 3));
    const auto p = d.point(i).params;
    y[i] = c[0] * p.kw + c[1] * p.kv + c[2] * p.p0;
  }
  const MorrisIndices m = morris_indices(u, y, 3, 12);
  // Rounding of the points (from + range u) and of the differences: a few ulps of y.
  constexpr double kTolRelative = 1e-9;
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(m.effects[i], 12u);
    EXPECT_NEAR(m.mu_star[i], std::abs(c[i]) * range[i], kTolRelative * std::abs(c[i]) * range[i]);
    EXPECT_NEAR(m.mu[i], c[i] * range[i], kTolRelative * std::abs(c[i]) * range[i]);
    EXPECT_NEAR(m.sigma[i], 0.0, kTolRelative * std::abs(c[i]) * range[i]);
  }
}

TEST(MorrisEstimator, InteractionShowsAsSpreadAndSignChangesAsMuBelowMuStar) {
  // y = (x1 - 1/2) x2: the effect of x1 is x2 (one sign, spread), of x2 is x1 - 1/2 (both signs).
  const SweepSpec spec = parse_sweep_spec(
      "[design]\ntype = \"morris\"\ntrajectories = 40\nlevels = 4\nseed = 2\n"
      "[[axis]]\nparam = \"kw\"\nlin = { from = 0.5e6, to = 1.5e6 }\n"
      "[[axis]]\nparam = \"kv\"\nlin = { from = 1e5, to = 2e5 }\n"
      "[[quantity]]\nkind = \"natural_frequencies\"\nn = [2]\n",
      "spec.toml");
  const Design d(spec);
  std::vector<double> u(d.size() * 2), y(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    d.unit_values(i, std::span<double>(&u[i * 2], 2));
    y[i] = (u[i * 2] - 0.5) * u[i * 2 + 1];
  }
  const MorrisIndices m = morris_indices(u, y, 2, 40);
  EXPECT_GT(m.sigma[0], 0.1);
  EXPECT_LT(std::abs(m.mu[1]), m.mu_star[1]);
  // The effect of x2 is +-1/6 or +-1/2 on the levels {0, 1/3, 2/3, 1} (x1 - 1/2).
  constexpr double kTolLevels = 1e-12;
  EXPECT_GE(m.mu_star[1], 1.0 / 6.0 - kTolLevels);
  EXPECT_LE(m.mu_star[1], 0.5 + kTolLevels);
}

TEST(ResponseSurfaceFit, QuadraticSurfaceReproducesAQuadraticExactly) {
  constexpr std::size_t kN = 64, kK = 2;
  std::vector<double> u, y;
  for (std::size_t i = 0; i < kN; ++i) {
    const double x1 = sobol_point(i, 0, true, 4), x2 = sobol_point(i, 1, true, 4);
    u.push_back(x1);
    u.push_back(x2);
    y.push_back(1.5 - 2 * x1 + 3 * x2 + 0.5 * x1 * x1 - 4 * x1 * x2 + 0.25 * x2 * x2);
  }
  const ResponseSurface s = fit_response_surface(u, y, kK, 2);
  ASSERT_EQ(s.terms, (std::vector<std::string>{"1", "x1", "x2", "x1^2", "x1*x2", "x2^2"}));
  const double expected[] = {1.5, -2, 3, 0.5, -4, 0.25};
  constexpr double kTolLeastSquares = 1e-10;  // QR of a 64 x 6 system of condition ~1e2
  for (std::size_t t = 0; t < 6; ++t) EXPECT_NEAR(s.coefficients[t], expected[t], kTolLeastSquares);
  EXPECT_NEAR(s.r2, 1.0, kTolLeastSquares);
}

TEST(ResponseSurfaceFit, LinearFitOfASquareHasTheRSquaredOfTheClosedForm) {
  // y = x^2, x uniform on [0, 1]: R^2 = cov(x, x^2)^2 / (var x var x^2) = (1/12) / (4/45) = 15/16.
  constexpr std::size_t kN = 4096;
  std::vector<double> u, y;
  for (std::size_t i = 0; i < kN; ++i) {
    u.push_back(sobol_point(i, 0, true, 1));
    y.push_back(u.back() * u.back());
  }
  const ResponseSurface s = fit_response_surface(u, y, 1, 1);
  constexpr double kTolQmc = 1e-3;  // the sample moments of 2^12 scrambled Sobol' points
  EXPECT_NEAR(s.r2, 15.0 / 16.0, kTolQmc);
  EXPECT_NEAR(s.coefficients[1], 1.0, kTolQmc);  // slope cov / var = 1
  EXPECT_NEAR(s.coefficients[0], -1.0 / 6.0, kTolQmc);
  EXPECT_THROW(fit_response_surface(u, y, 1, 3), std::invalid_argument);
}

/// The gradient of `grad` at the points of a k-dimensional scrambled Halton or Sobol' sample,
/// mapped to x = a + (b - a) u.
template <class F, class G>
void qmc_sample(std::size_t n, const std::vector<double>& a, const std::vector<double>& b,
                bool halton, F f, G grad, std::vector<double>& y, std::vector<double>& gradient) {
  const std::size_t k = a.size();
  std::vector<double> x(k), g(k);
  for (std::size_t p = 0; p < n; ++p) {
    for (std::size_t i = 0; i < k; ++i) {
      const auto d = static_cast<unsigned>(i);
      const double u = halton ? halton_point(p, d, true, 7) : sobol_point(p, d, true, 7);
      x[i] = a[i] + (b[i] - a[i]) * u;
    }
    y.push_back(f(x));
    grad(x, g);
    gradient.insert(gradient.end(), g.begin(), g.end());
  }
}

TEST(DgsmEstimator, LinearFunctionHasTheSquaredCoefficientsExactlyAndBoundsItsTotalIndices) {
  // f = sum c_i x_i: df/dx_i = c_i everywhere, so nu_i = c_i^2 on any design and every
  // bootstrap resample; with x_i uniform on [a_i, b_i], D = sum c_i^2 (b_i - a_i)^2 / 12 and
  // S_T,i = c_i^2 (b_i - a_i)^2 / (12 D), so the bound (b_i - a_i)^2 nu_i / (pi^2 D) is 12 / pi^2
  // times S_T,i.
  const std::vector<double> c = {2.0, -0.5, 10.0}, a = {0.0, 1.0, -3.0}, b = {1.0, 5.0, -2.5};
  std::vector<double> y, gradient, range;
  qmc_sample(
      1024, a, b, true,
      [&](const std::vector<double>& x) { return c[0] * x[0] + c[1] * x[1] + c[2] * x[2]; },
      [&](const std::vector<double>&, std::vector<double>& g) { g = c; }, y, gradient);
  for (std::size_t i = 0; i < 3; ++i) range.push_back(b[i] - a[i]);
  const DgsmIndices d = dgsm_indices(gradient, y, range, {200, 0.95, 3});
  double D = 0.0;
  for (std::size_t i = 0; i < 3; ++i) D += c[i] * c[i] * range[i] * range[i] / 12.0;
  // A mean of 1024 equal squares: exact up to the rounding of the sum.
  constexpr double kTolRounding = 1e-13;
  // The sample variance of 1024 Halton points against D: the QMC error of a quadratic.
  constexpr double kTolQmcVariance = 0.01;
  EXPECT_EQ(d.points, 1024u);
  EXPECT_NEAR(d.variance / D, 1.0, kTolQmcVariance);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(d.nu[i] / (c[i] * c[i]), 1.0, kTolRounding) << "x" << i + 1;
    EXPECT_NEAR(d.nu_low[i] / (c[i] * c[i]), 1.0, kTolRounding) << "x" << i + 1;
    EXPECT_NEAR(d.nu_high[i] / (c[i] * c[i]), 1.0, kTolRounding) << "x" << i + 1;
    const double st = c[i] * c[i] * range[i] * range[i] / (12.0 * D);
    EXPECT_GT(d.bound[i], st) << "x" << i + 1;
    EXPECT_NEAR(d.bound[i] / st, 12.0 / (pi * pi), kTolQmcVariance) << "x" << i + 1;
  }
}

TEST(DgsmEstimator, IshigamiMeasuresMatchTheirClosedFormsAndBoundTheTotalIndices) {
  // f = sin x1 + a sin^2 x2 + b x3^4 sin x1 on [-pi, pi]^3 (Ishigami & Homma 1990):
  //   df/dx1 = cos x1 (1 + b x3^4), df/dx2 = a sin 2 x2, df/dx3 = 4 b x3^3 sin x1.
  // With E[cos^2] = E[sin^2] = 1/2 and E[x^m] = pi^m / (m + 1) for even m on [-pi, pi]:
  //   nu1 = 1/2 (1 + 2 b pi^4 / 5 + b^2 pi^8 / 9), nu2 = a^2 / 2, nu3 = 16 b^2 pi^6 / 7 / 2.
  constexpr double A = 7.0, B = 0.1;
  const double pi4 = std::pow(pi, 4), pi6 = std::pow(pi, 6), pi8 = std::pow(pi, 8);
  const std::vector<double> nu = {0.5 * (1.0 + 2.0 * B * pi4 / 5.0 + B * B * pi8 / 9.0),
                                  A * A / 2.0, 8.0 * B * B * pi6 / 7.0};
  // The total indices of the Sobol' test above (Saltelli et al. 2000, Sec. 2.9).
  const double V1 = 0.5 * std::pow(1.0 + B * pi4 / 5.0, 2), V2 = A * A / 8.0;
  const double V13 = 8.0 * B * B * pi8 / 225.0;
  const double V = A * A / 8.0 + B * pi4 / 5.0 + B * B * pi8 / 18.0 + 0.5;
  const std::vector<double> ST = {(V1 + V13) / V, V2 / V, V13 / V};
  std::vector<double> y, gradient;
  const std::vector<double> lo(3, -pi), hi(3, pi);
  qmc_sample(
      4096, lo, hi, false,
      [&](const std::vector<double>& x) {
        return std::sin(x[0]) + A * std::pow(std::sin(x[1]), 2) +
               B * std::pow(x[2], 4) * std::sin(x[0]);
      },
      [&](const std::vector<double>& x, std::vector<double>& g) {
        g = {std::cos(x[0]) * (1.0 + B * std::pow(x[2], 4)), A * std::sin(2.0 * x[1]),
             4.0 * B * std::pow(x[2], 3) * std::sin(x[0])};
      },
      y, gradient);
  const std::vector<double> range(3, 2.0 * pi);
  const DgsmIndices d = dgsm_indices(gradient, y, range, {1000, 0.95, 1});
  // Scrambled Sobol' integration of these smooth integrands at N = 2^12: a relative error of
  // order 1e-3 (the x3^8 term of nu1 is the roughest).
  constexpr double kTolQmc = 5e-3;
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(d.nu[i] / nu[i], 1.0, kTolQmc) << "x" << i + 1;
    EXPECT_LE(d.nu_low[i], nu[i]) << "x" << i + 1;
    EXPECT_GE(d.nu_high[i], nu[i]) << "x" << i + 1;
    EXPECT_LT(d.nu_low[i], d.nu_high[i]) << "x" << i + 1;
    // The bound with the exact D and nu, and the estimate, both above the exact S_T.
    EXPECT_GE(range[i] * range[i] * nu[i] / (pi * pi * V), ST[i]) << "x" << i + 1;
    EXPECT_GE(d.bound_low[i], ST[i]) << "x" << i + 1;
  }
  EXPECT_NEAR(d.variance / V, 1.0, kTolQmc);
}

TEST(DgsmEstimator, PointsWithANonFiniteValueAreLeftOutAndBadSizesAreRefused) {
  const std::vector<double> y = {1.0, 2.0, NAN, 4.0, 3.0};
  const std::vector<double> g = {1.0, 2.0, INFINITY, 1.0, 1.0, 2.0, 3.0, 4.0, 1.0, 1.0};
  const std::vector<double> range = {1.0, 2.0};
  const DgsmIndices d = dgsm_indices(g, y, range, {0, 0.95, 1});
  EXPECT_EQ(d.points, 3u);  // points 0, 3, 4
  EXPECT_DOUBLE_EQ(d.nu[0], (1.0 + 9.0 + 1.0) / 3.0);
  EXPECT_DOUBLE_EQ(d.nu[1], (4.0 + 16.0 + 1.0) / 3.0);
  EXPECT_TRUE(std::isnan(d.nu_low[0]));  // no resamples, no interval
  EXPECT_THROW(dgsm_indices(std::vector<double>(3), y, range), std::invalid_argument);
  EXPECT_THROW(dgsm_indices(g, y, std::vector<double>{1.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(dgsm_indices(g, y, range, {10, 1.5, 1}), std::invalid_argument);
}

TEST(Percentile, InterpolatesBetweenOrderStatistics) {
  std::vector<double> v = {4, 1, 3, 2};
  EXPECT_EQ(percentile(v, 0.0), 1.0);
  EXPECT_EQ(percentile(v, 1.0), 4.0);
  EXPECT_EQ(percentile(v, 0.5), 2.5);  // numpy.percentile(..., 50) of 1, 2, 3, 4
}

}  // namespace
}  // namespace ringtire::sweeps
