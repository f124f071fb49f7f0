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
