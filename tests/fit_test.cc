// Fitting tire parameters to FRFs (fit/fit.cc): synthetic measurements made from known tires with
// seeded complex noise are fitted back; the reported uncertainty is checked against the known
// truth, against the scatter of repeated fits, and against data that cannot identify a parameter.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>
#include <ringtire/fit.h>
#include <ringtire/frf_functions.h>
#include <ringtire/uff58.h>
#include "cli/measured_frf.h"
#include "tests/test_support.h"

namespace ringtire {
namespace {

using ::testing::HasSubstr;

// The truth lies within the reported 2-sigma band (first-order, Gaussian noise).
constexpr double kSigmaBand = 2.0;
// Noise-free data: the fit ends where Ceres' tolerances stop it, far below any noise level.
constexpr double kExactRelTol = 1e-6;
// Repeated fits: the sample standard deviation of K fits scatters by about 1/sqrt(2 (K - 1))
// (16 % for K = 20) around the true one; a factor 1.6 either way is beyond 3 of those.
constexpr double kScatterFactor = 1.6;
constexpr int kRepeats = 20;

/// Small enough models for fast fits; N = 40 with the tail is converged to far below 1 % noise.
FrfOptions fast_model() {
  FrfOptions o;
  o.modes = 40;
  o.tail = true;
  return o;
}

std::vector<double> log_grid(double f0, double f1, int count) {
  std::vector<double> f;
  for (int k = 0; k < count; ++k) {
    f.push_back(f0 * std::pow(f1 / f0, static_cast<double>(k) / (count - 1)));
  }
  return f;
}

/// The model's FRF with complex Gaussian noise relative to |H| per point:
/// H_k (1 + noise (n1 + j n2) / sqrt(2)), n1, n2 standard normal (rms relative noise `noise`).
MeasuredFrf synthetic(const TireParams& truth, const FrfOptions& model, const std::string& fn,
                      const std::vector<double>& f_hz, double noise, unsigned seed,
                      Quantity quantity = Quantity::receptance) {
  const FrfModel m(truth, model);
  FrfWorkspace ws(m);
  const FunctionInfo* fns[] = {find_function(fn)};
  MeasuredFrf out;
  out.function = fn;
  out.f_hz = f_hz;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  for (double f : f_hz) {
    cdouble h[1];
    EXPECT_TRUE(evaluate_named(m, ws, 2.0 * std::numbers::pi * f, fns, quantity, h));
    const cdouble eps = noise / std::sqrt(2.0) * cdouble(normal(rng), normal(rng));
    out.value.push_back(h[0] * (1.0 + eps));
  }
  return out;
}

TireParams scaled(TireParams p, double s_EI, double s_kw, double s_kv, double s_lambda) {
  p.EI *= s_EI;
  p.kw *= s_kw;
  p.kv *= s_kv;
  p.lambda *= s_lambda;
  return p;
}

/// H22 (radial) and H11 (tangential) at the contact point, free wheel, 20-400 Hz: the band of the
/// first in-plane modes of all three tires.
std::vector<MeasuredFrf> two_point_frfs(const TireParams& truth, double noise, unsigned seed) {
  const auto f = log_grid(20.0, 400.0, 120);
  return {synthetic(truth, fast_model(), "H22", f, noise, seed),
          synthetic(truth, fast_model(), "H11", f, noise, seed + 1)};
}

void expect_within_band(const FitResult& r, const TireParams& truth, const std::string& label) {
  ASSERT_TRUE(r.converged) << label << ": " << r.message;
  ASSERT_TRUE(r.covariance_ok) << label;
  for (const auto& p : r.parameters) {
    const double t = get_param(truth, p.key);
    EXPECT_TRUE(p.identifiable) << label << " " << p.key << ": " << p.reason;
    EXPECT_LE(std::abs(p.value - t), kSigmaBand * p.sigma)
        << label << " " << p.key << ": fitted " << p.value << " +- " << p.sigma << ", true " << t
        << " (" << (p.value - t) / p.sigma << " sigma)";
  }
}

struct NoiseCase {
  const char* preset;
  double noise;
  unsigned seed;
};

class FitOfNoisySyntheticFrfs : public ::testing::TestWithParam<NoiseCase> {};

TEST_P(FitOfNoisySyntheticFrfs, RecoversTheTrueParametersWithinTwoReportedSigmas) {
  const auto c = GetParam();
  const TireParams truth = preset(c.preset);
  const auto data = two_point_frfs(truth, c.noise, c.seed);
  const auto r = fit_frf(scaled(truth, 1.4, 0.7, 1.3, 0.6), fast_model(), data, FitOptions{});
  expect_within_band(r, truth, c.preset);
  // The fitted noise level s (weighted residuals per component) is the generated one: each of
  // re, im carries noise/sqrt(2), to the sampling scatter of 480 values (a few %).
  EXPECT_NEAR(std::sqrt(r.residual_variance), c.noise / std::sqrt(2.0), 0.1 * c.noise);
}

// Seeds fixed. At 2 sigma each of the 24 checks fails for about one noise sample in 20; that the
// sigmas are calibrated over many samples is FitUncertainty's check.
INSTANTIATE_TEST_SUITE_P(
    PresetsAndNoise, FitOfNoisySyntheticFrfs,
    ::testing::Values(NoiseCase{"bohm", 0.01, 11}, NoiseCase{"bohm", 0.05, 12},
                      NoiseCase{"pirelli-heavy", 0.01, 21}, NoiseCase{"pirelli-heavy", 0.05, 23},
                      NoiseCase{"pirelli-light", 0.01, 31}, NoiseCase{"pirelli-light", 0.05, 32}),
    [](const auto& info) {
      std::string name = std::string(info.param.preset) + "_" +
                         std::to_string(static_cast<int>(info.param.noise * 100)) + "percent";
      for (char& ch : name) {
        if (ch == '-') ch = '_';
      }
      return name;
    });

TEST(FitOfExactSyntheticFrfs, RecoversTheParametersToTheSolverTolerance) {
  const TireParams truth = preset("pirelli-light");
  const auto r = fit_frf(scaled(truth, 1.2, 0.9, 1.1, 0.8), fast_model(),
                         two_point_frfs(truth, 0.0, 1), FitOptions{});
  ASSERT_TRUE(r.converged) << r.message;
  for (const auto& p : r.parameters) {
    EXPECT_NEAR(p.value / get_param(truth, p.key), 1.0, kExactRelTol) << p.key;
  }
  EXPECT_LT(r.rms_relative_misfit, kExactRelTol);
}

TEST(FitFromAPoorStart, ConvergesWithEachParameterThreeTimesOrAThirdOfTheTruth) {
  const TireParams truth = preset("bohm");
  const auto data = two_point_frfs(truth, 0.01, 41);
  for (const auto& [a, b, c, d] :
       {std::array{3.0, 1 / 3.0, 3.0, 1 / 3.0}, std::array{1 / 3.0, 3.0, 1 / 3.0, 3.0}}) {
    const auto r = fit_frf(scaled(truth, a, b, c, d), fast_model(), data, FitOptions{});
    expect_within_band(r, truth, "start x" + std::to_string(a));
  }
}

TEST(FitUncertainty, MatchesTheScatterOfRepeatedFitsToFreshNoise) {
  // The reported sigma is a prediction of how fits to other noise samples scatter: check it.
  const TireParams truth = preset("pirelli-heavy");
  const auto f = log_grid(20.0, 400.0, 60);
  FitOptions opt;
  std::vector<std::vector<double>> values(4);
  std::vector<double> sigma_mean(4, 0.0);
  for (int k = 0; k < kRepeats; ++k) {
    const std::vector<MeasuredFrf> data = {
        synthetic(truth, fast_model(), "H22", f, 0.03, 1000 + 2 * k),
        synthetic(truth, fast_model(), "H11", f, 0.03, 1001 + 2 * k)};
    const auto r = fit_frf(truth, fast_model(), data, opt);
    ASSERT_TRUE(r.converged && r.covariance_ok);
    for (int i = 0; i < 4; ++i) {
      values[i].push_back(r.parameters[i].value);
      sigma_mean[i] += r.parameters[i].sigma / kRepeats;
    }
  }
  for (int i = 0; i < 4; ++i) {
    double mean = 0.0, var = 0.0;
    for (double v : values[i]) mean += v / kRepeats;
    for (double v : values[i]) var += (v - mean) * (v - mean) / (kRepeats - 1);
    const double scatter = std::sqrt(var);
    EXPECT_GT(sigma_mean[i], scatter / kScatterFactor) << opt.parameters[i];
    EXPECT_LT(sigma_mean[i], scatter * kScatterFactor) << opt.parameters[i];
  }
}

TEST(FitBelowAllResonances, ReportsKvAsNotIdentifiableInsteadOfAConfidentNumber) {
  // 1-5 Hz on the free wheel: far below the first resonance the radial receptance is the rigid
  // tire-wheel mass plus a quasi-static compliance in which EI, kw and kv trade off.
  const TireParams truth = preset("bohm");
  const std::vector<MeasuredFrf> data = {
      synthetic(truth, fast_model(), "H22", log_grid(1.0, 5.0, 100), 0.01, 51)};
  const auto r = fit_frf(truth, fast_model(), data, FitOptions{});
  const auto& kv = r.parameters[2];
  ASSERT_EQ(kv.key, "kv");
  EXPECT_FALSE(kv.identifiable) << "kv = " << kv.value << " +- " << kv.sigma;
  EXPECT_THAT(kv.reason, ::testing::AnyOf(HasSubstr("relative standard deviation"),
                                          HasSubstr("rank-deficient")));
  if (r.covariance_ok) {
    EXPECT_GT(kv.relative_sigma(), FitOptions{}.max_relative_sigma);
  }
  // The same fit over the band of the resonances identifies every parameter.
  const auto good = fit_frf(truth, fast_model(), two_point_frfs(truth, 0.01, 52), FitOptions{});
  EXPECT_TRUE(good.all_identifiable());
}

TEST(FitOfADrumFunction, RecoversTheParametersWithTheLogMagnitudePhaseResidual) {
  // Hb1 = F_z / W of Case II (the tire on a drum, Eq. 7.17), fitted in log magnitude and phase.
  const TireParams truth = preset("pirelli-heavy");
  const std::vector<MeasuredFrf> data = {
      synthetic(truth, fast_model(), "Hb1", log_grid(20.0, 400.0, 150), 0.02, 61)};
  FitOptions opt;
  opt.residual = FitResidual::logmag_phase;
  const auto r = fit_frf(scaled(truth, 1.3, 0.8, 1.2, 1.5), fast_model(), data, opt);
  expect_within_band(r, truth, "Hb1 logmag-phase");
}

TEST(FitWithARobustLoss, KeepsTheTruthWithinTwoSigmasWhereGrossOutliersPullAPlainFitOut) {
  // Six points of H22 (one in 20) three times too large: a plain least-squares fit moves a
  // parameter several of its sigmas away; the Cauchy loss (scale 0.05, five times the noise)
  // all but ignores them.
  const TireParams truth = preset("bohm");
  auto data = two_point_frfs(truth, 0.01, 71);
  for (std::size_t k = 5; k < data[0].value.size(); k += 20) data[0].value[k] *= 3.0;
  FitOptions robust;
  robust.loss = FitLoss::cauchy;
  robust.loss_scale = 0.05;
  const auto r = fit_frf(truth, fast_model(), data, robust);
  expect_within_band(r, truth, "cauchy");
  const auto plain = fit_frf(truth, fast_model(), data, FitOptions{});
  ASSERT_TRUE(plain.converged);
  double worst_z = 0.0;
  for (const auto& p : plain.parameters) {
    worst_z = std::max(worst_z, std::abs(p.value - get_param(truth, p.key)) / p.sigma);
  }
  EXPECT_GT(worst_z, kSigmaBand);
}

// Both Jacobians minimise the same cost; Ceres stops at |cost change|/cost <= 1e-12, which leaves
// the parameters within about 1e-6 (the square root) of the exact minimum.
constexpr double kSameMinimumRelTol = 1e-6;
// The fit's covariance (analytic J) against s^2 (J^T J)^-1 of twice-Richardson central differences:
// their truncation is O(h^6), h = 1e-3 relative, far below this; the rest is rounding.
constexpr double kCovarianceRelTol = 1e-6;

TEST(FitJacobians, AnalyticAndCentralDifferenceIterationsReachTheSameParameters) {
  const TireParams truth = preset("pirelli-light");
  const auto data = two_point_frfs(truth, 0.02, 71);
  const TireParams start = scaled(truth, 1.6, 0.7, 1.4, 0.6);
  FitOptions central;
  central.jacobian = FitJacobian::central;
  FitOptions analytic;
  analytic.jacobian = FitJacobian::analytic;
  const auto a = fit_frf(start, fast_model(), data, analytic);
  const auto c = fit_frf(start, fast_model(), data, central);
  ASSERT_TRUE(a.converged) << a.message;
  ASSERT_TRUE(c.converged) << c.message;
  for (std::size_t i = 0; i < a.parameters.size(); ++i) {
    EXPECT_NEAR(a.parameters[i].value / c.parameters[i].value, 1.0, kSameMinimumRelTol)
        << a.parameters[i].key;
  }
}

TEST(FitCovariance, EqualsTheInverseOfAnIndependentRichardsonDifferenceJacobian) {
  // Complex residual, uniform weights w = 1/rms|H_k| and no log stage: the weights are fixed by
  // the data, so the residuals r_k = w (H(omega_k; p) - H_k) are computed here without the fit.
  const TireParams truth = preset("bohm");
  const auto data = two_point_frfs(truth, 0.02, 81);
  FitOptions o;
  o.weight = FitWeight::uniform;
  o.log_stage = false;
  const auto r = fit_frf(truth, fast_model(), data, o);
  ASSERT_TRUE(r.converged) << r.message;
  ASSERT_TRUE(r.covariance_ok);
  const auto residuals = [&](const std::array<double, 4>& x) {
    TireParams p = r.params;
    p.EI *= std::exp(x[0]);
    p.kw *= std::exp(x[1]);
    p.kv *= std::exp(x[2]);
    p.lambda *= std::exp(x[3]);
    const FrfModel m(p, fast_model());
    FrfWorkspace ws(m);
    std::vector<double> out;
    for (const auto& d : data) {
      double sum2 = 0.0;
      for (const cdouble v : d.value) sum2 += std::norm(v);
      const double w = 1.0 / std::sqrt(sum2 / static_cast<double>(d.value.size()));
      const FunctionInfo* fns[] = {find_function(d.function)};
      for (std::size_t k = 0; k < d.f_hz.size(); ++k) {
        cdouble h[1];
        EXPECT_TRUE(evaluate_named(m, ws, 2.0 * std::numbers::pi * d.f_hz[k], fns,
                                   Quantity::receptance, h));
        out.push_back(w * (h[0] - d.value[k]).real());
        out.push_back(w * (h[0] - d.value[k]).imag());
      }
    }
    return out;
  };
  const std::vector<double> r0 = residuals({0, 0, 0, 0});
  const auto rows = static_cast<Eigen::Index>(r0.size());
  Eigen::MatrixXd J(rows, 4);
  for (int i = 0; i < 4; ++i) {
    // D(h) = (r(x + h e_i) - r(x - h e_i)) / 2h, twice Richardson-extrapolated in h, h/2, h/4
    const auto central = [&](double h) {
      std::array<double, 4> xp{}, xm{};
      xp[static_cast<std::size_t>(i)] = h;
      xm[static_cast<std::size_t>(i)] = -h;
      const auto rp = residuals(xp), rm = residuals(xm);
      Eigen::VectorXd d(rows);
      for (Eigen::Index k = 0; k < rows; ++k) {
        d(k) = (rp[static_cast<std::size_t>(k)] - rm[static_cast<std::size_t>(k)]) / (2.0 * h);
      }
      return d;
    };
    const double h = 1e-3;
    const Eigen::VectorXd d1 = central(h), d2 = central(h / 2), d4 = central(h / 4);
    const Eigen::VectorXd e1 = (4.0 * d2 - d1) / 3.0, e2 = (4.0 * d4 - d2) / 3.0;
    J.col(i) = (16.0 * e2 - e1) / 15.0;
  }
  double sum2 = 0.0;
  for (const double v : r0) sum2 += v * v;
  const double s2 = sum2 / static_cast<double>(r0.size() - 4);  // s^2 = 2 cost / (m - p)
  const Eigen::MatrixXd cov_x = s2 * (J.transpose() * J).inverse();
  const double p[4] = {r.params.EI, r.params.kw, r.params.kv, r.params.lambda};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      const double expected = cov_x(i, j) * p[i] * p[j];  // cov(p) = D cov(x) D, D = diag(p)
      EXPECT_NEAR(r.covariance(i, j) / expected, 1.0, kCovarianceRelTol)
          << r.parameters[static_cast<std::size_t>(i)].key << ", "
          << r.parameters[static_cast<std::size_t>(j)].key;
    }
  }
}

TEST(FitOptions, RejectBadValuesNamingFieldValueAndRange) {
  const auto message = [](FitOptions o) {
    try {
      o.validate();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  FitOptions o;
  o.parameters = {"EI", "R"};
  EXPECT_THAT(message(o), HasSubstr("unknown fit parameter 'R': allowed EI, kw, kv, lambda"));
  o = FitOptions{};
  o.parameters = {"kw", "kw"};
  EXPECT_THAT(message(o), HasSubstr("'kw' is given twice"));
  o = FitOptions{};
  o.loss_scale = -1;
  EXPECT_THAT(message(o), HasSubstr("loss_scale (scale of the robust loss) = -1"));
  EXPECT_THAT(message(o), HasSubstr("allowed (0, 1e6]"));
  o = FitOptions{};
  o.max_iterations = 0;
  EXPECT_THAT(message(o), HasSubstr("max_iterations = 0 is out of range: allowed [1, 10000]"));
  try {
    parse_fit_jacobian("forward", "--jacobian");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("--jacobian: unknown Jacobian 'forward': allowed analytic, central"));
  }
}

TEST(FitInput, RejectsAFrequencyAtOrBelowZeroAndTooFewResiduals) {
  const TireParams truth = preset("bohm");
  MeasuredFrf m = synthetic(truth, fast_model(), "H22", {10.0, 20.0, 30.0}, 0.0, 1);
  m.f_hz[1] = 0.0;
  try {
    fit_frf(truth, fast_model(), std::vector{m}, FitOptions{});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("f_hz = 0 Hz at point 2 is out of range: allowed (0, 1e6] Hz"));
  }
  MeasuredFrf one = synthetic(truth, fast_model(), "H22", {10.0, 20.0}, 0.0, 1);
  try {
    fit_frf(truth, fast_model(), std::vector{one}, FitOptions{});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("4 residuals (2 per point) for 4 parameters"));
  }
}

// ---- the command line ---------------------------------------------------------------------------

std::string write_text(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

TEST(FitCommand, RecoversTheTireFromTheCsvOfRingtireFrfAndWritesItAsAParameterFile) {
  const std::string dir = test::temp_dir("fit_cli");
  const auto frf = test::run_cli(
      "frf --preset pirelli-light --functions H22,H11 --freq 20:400:80 "
      "--modes 40 --format csv -o " +
      dir + "/m.csv");
  ASSERT_EQ(frf.exit_code, 0) << frf.err;
  const auto r = test::run_cli("fit --preset pirelli-light --measured H22=" + dir +
                               "/m.csv --measured H11=" + dir +
                               "/m.csv --modes 40 --start EI=3 --start kw=4e5 --start kv=2e5 "
                               "--start lambda=0.1 --format json --write-params " +
                               dir + "/fitted.toml");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["converged"].get<bool>());
  const TireParams truth = preset("pirelli-light");
  std::ifstream in(dir + "/fitted.toml");
  std::stringstream toml;
  toml << in.rdbuf();
  const TireParams written = parse_params_toml(toml.str(), "fitted.toml", preset("bohm"));
  for (const auto& p : j["parameters"]) {
    const std::string key = p["key"];
    // the CSV holds 12 significant digits: the fit reproduces the truth far below any noise
    EXPECT_NEAR(p["value"].get<double>() / get_param(truth, key), 1.0, kExactRelTol) << key;
    EXPECT_EQ(get_param(written, key), p["value"].get<double>()) << key;
    EXPECT_EQ(p["unit"].get<std::string>(), find_param(key)->unit);
  }
  for (const auto& info : param_table()) {
    const bool fitted = std::string(info.key) == "EI" || std::string(info.key) == "kw" ||
                        std::string(info.key) == "kv" || std::string(info.key) == "lambda";
    if (!fitted) {
      EXPECT_EQ(written.*(info.field), truth.*(info.field)) << info.key;
    }
  }
  EXPECT_EQ(j["correlation"].size(), 4u);
  EXPECT_DOUBLE_EQ(j["correlation"][1][1].get<double>(), 1.0);
}

TEST(FitCommand, WarnsAndPrintsNotIdentifiableForABandBelowAllResonances) {
  const std::string dir = test::temp_dir("fit_cli_low");
  std::ostringstream csv;
  csv << "# H22 of bohm, 1-5 Hz, 1 % noise\nf_hz,re,im\n";
  csv.precision(17);
  for (const auto& [f, h] : [&] {
         const auto m =
             synthetic(preset("bohm"), fast_model(), "H22", log_grid(1.0, 5.0, 100), 0.01, 51);
         std::vector<std::pair<double, cdouble>> rows;
         for (std::size_t k = 0; k < m.f_hz.size(); ++k) rows.emplace_back(m.f_hz[k], m.value[k]);
         return rows;
       }()) {
    csv << f << "," << h.real() << "," << h.imag() << "\n";
  }
  write_text(dir + "/low.csv", csv.str());
  const auto r = test::run_cli("fit --measured H22=" + dir + "/low.csv --modes 40");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("warning: kv is not identifiable from these data"));
  EXPECT_THAT(r.out, HasSubstr("NO"));
  EXPECT_THAT(r.out, HasSubstr("s^2 = 2 cost/(m - p)"));
}

}  // namespace
}  // namespace ringtire

// ---- measured FRFs as Universal File Format dataset 58 ------------------------------------------

namespace ringtire {
namespace {

TEST(FitCommand, RecoversTheTireFromA58bFileChoosingDatasetsByTheirNodesOrByNumber) {
  const std::string dir = test::temp_dir("fit_uff");
  const auto frf = test::run_cli(
      "frf --preset pirelli-light --functions H11,H22 --freq 20:400:80 --modes 40 "
      "--format uff58 --uff-binary -o " +
      dir + "/m.uff");
  ASSERT_EQ(frf.exit_code, 0) << frf.err;
  // H22 by the nodes and directions of its record (dataset 2), H11 by its number
  const auto r = test::run_cli("fit --preset pirelli-light --measured H22=" + dir +
                               "/m.uff --measured H11=" + dir +
                               "/m.uff#1 --modes 40 --start EI=3 --start kw=4e5 --start kv=2e5 "
                               "--start lambda=0.1 --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["converged"].get<bool>());
  const TireParams truth = preset("pirelli-light");
  for (const auto& p : j["parameters"]) {
    const std::string key = p["key"];
    // 58b keeps the values and the uneven abscissa bit for bit: the truth to the solver tolerance
    EXPECT_NEAR(p["value"].get<double>() / get_param(truth, key), 1.0, kExactRelTol) << key;
  }
  EXPECT_THAT(r.out, HasSubstr("m.uff#2"));
  EXPECT_THAT(r.out, HasSubstr("m.uff#1"));
}

/// A measured accelerance as a test rig writes it: even abscissa from 0 Hz (the DC line),
/// acceleration over excitation force, complex single precision.
std::string rig_accelerance_file(uff::Encoding encoding) {
  uff::Record58 r;
  r.id[0] = "Point 1 +Z / Point 1 +Z";
  r.function_type = uff::kFunctionFrf;
  r.response_node = 101;
  r.response_direction = uff::kDirZ;
  r.reference_node = 101;
  r.reference_direction = uff::kDirZ;
  r.ordinate_type = uff::OrdinateType::complex_single;
  r.even = true;
  r.abscissa_min = 0.0;
  r.abscissa_increment = 2.5;
  r.abscissa = {uff::kDataFrequency, 0, 0, 0, "Frequency", "Hz"};
  r.numerator = {uff::kDataAcceleration, 1, 0, 0, "Acceleration", "m/s^2"};
  r.denominator = {uff::kDataExcitationForce, 0, 1, 0, "Force", "N"};
  for (int k = 0; k < 41; ++k) {
    r.x.push_back(2.5 * k);
    r.y.emplace_back(1e-3 * (k + 1), -2e-4 * k);
  }
  std::ostringstream os;
  uff::write_record(os, r, encoding);
  return os.str();
}

TEST(MeasuredUff, ReadsARigAccelerancesFileAsAccelerancesLeavingOutTheDcLine) {
  for (const auto enc : {uff::Encoding::ascii, uff::Encoding::binary}) {
    const std::string bytes = rig_accelerance_file(enc);
    ASSERT_TRUE(cli::looks_like_uff(bytes));
    const MeasuredFrf m =
        cli::parse_measured_frf_uff(bytes, "rig.uff", "H22", Quantity::accelerance, 0);
    ASSERT_EQ(m.f_hz.size(), 40u);  // 41 points, the 0 Hz line left out
    EXPECT_EQ(m.f_hz.front(), 2.5);
    EXPECT_EQ(m.f_hz.back(), 100.0);
    // single precision ordinates: float rounding is the tolerance
    constexpr double kFloatRelTol = 1e-7;
    EXPECT_NEAR(m.value.front().real(), 2e-3, 2e-3 * kFloatRelTol);
    EXPECT_NEAR(m.value.front().imag(), -2e-4, 2e-4 * kFloatRelTol);
    EXPECT_EQ(m.source, "rig.uff#1");
  }
}

TEST(MeasuredUff, RejectsAccelerancesReadAsReceptancesNamingTheRecordAndTheQuantity) {
  const std::string bytes = rig_accelerance_file(uff::Encoding::ascii);
  try {
    cli::parse_measured_frf_uff(bytes, "rig.uff", "H22", Quantity::receptance, 0);
    FAIL() << "accelerances accepted as receptances";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("rig.uff: dataset 1"));
    EXPECT_THAT(e.what(), HasSubstr("record 9 field 1 (ordinate numerator data type) = 12"));
    EXPECT_THAT(e.what(), HasSubstr("--quantity"));
  }
}

TEST(MeasuredUff, RejectsRealOrdinatesOtherFunctionTypesAndAbscissasThatAreNotFrequencies) {
  auto bytes_of = [](auto edit) {
    uff::Record58 r;
    r.function_type = uff::kFunctionFrf;
    r.ordinate_type = uff::OrdinateType::complex_double;
    r.abscissa.data_type = uff::kDataFrequency;
    r.x = {1.0, 2.0, 4.0};
    r.y = {{1.0, 0.5}, {2.0, 0.5}, {3.0, 0.5}};
    edit(r);
    std::ostringstream os;
    uff::write_record(os, r, uff::Encoding::ascii);
    return os.str();
  };
  const std::pair<std::string, std::string> cases[] = {
      {bytes_of([](uff::Record58& r) { r.ordinate_type = uff::OrdinateType::real_double; }),
       "record 7 field 1 (ordinate data type) = 4 is real"},
      {bytes_of([](uff::Record58& r) { r.function_type = 1; }),
       "record 6 field 1 (function type) = 1"},
      {bytes_of([](uff::Record58& r) { r.abscissa.data_type = 17; }),
       "record 8 field 1 (abscissa data type) = 17"},
      {bytes_of([](uff::Record58& r) { r.x[1] = -2.0; }), "point 2: frequency -2 Hz"},
  };
  for (const auto& [bytes, message] : cases) {
    try {
      cli::parse_measured_frf_uff(bytes, "m.uff", "H22", Quantity::receptance, 0);
      ADD_FAILURE() << "accepted: " << message;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr(message));
    }
  }
  // a CSV is not taken for a UFF file, and a UFF file with two datasets of no matching nodes
  // needs a number
  EXPECT_FALSE(cli::looks_like_uff("f_hz,re,im\n1,2,3\n"));
  const std::string two = bytes_of([](uff::Record58&) {}) + bytes_of([](uff::Record58&) {});
  try {
    cli::parse_measured_frf_uff(two, "m.uff", "Hb1", Quantity::receptance, 0);
    ADD_FAILURE() << "two datasets without a choice accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("name one as FILE#K"));
  }
  EXPECT_EQ(cli::parse_measured_frf_uff(two, "m.uff", "Hb1", Quantity::receptance, 2).source,
            "m.uff#2");
}

}  // namespace
}  // namespace ringtire
