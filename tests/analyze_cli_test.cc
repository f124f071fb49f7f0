// `ringtire analyze` on sweep files of the model: the design read back from the file, the
// Sobol' indices of the natural frequencies against the thesis's statement of which stiffness
// governs which order (Section 3.5, Figs. 3.4/3.5), Morris effects recomputed from the file's
// raw points, the DGSM of the derivative example against the Sobol' indices of the Saltelli
// example, the results written into the file atomically, and bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <ringtire/sweep/output.h>
#include "tests/test_support.h"

namespace ringtire::sweeps {
namespace {

using ::testing::HasSubstr;

/// Sweeps `design` over EI, kw, kv, p0, rhoA (the ranges of the thesis's Figs. 3.2-3.5 about
/// the bohm tire) for the forward natural frequencies of n = 2, 4, 6, 8; returns the file.
std::string model_sweep(const std::string& dir, const std::string& design) {
  const std::string spec = dir + "/s.toml";
  std::ofstream(spec) << "[base]\npreset = \"bohm\"\n[design]\n"
                      << design
                      << "\n[[axis]]\nparam = \"EI\"\nlin = { from = 0.3, to = 3.0 }\n"
                         "[[axis]]\nparam = \"kw\"\nlin = { from = 4e5, to = 1.5e6 }\n"
                         "[[axis]]\nparam = \"kv\"\nlin = { from = 0.5e5, to = 3e5 }\n"
                         "[[axis]]\nparam = \"p0\"\nlin = { from = 1.5e5, to = 2.5e5 }\n"
                         "[[axis]]\nparam = \"rhoA\"\nlin = { from = 0.8, to = 1.2 }\n"
                         "[[quantity]]\nkind = \"natural_frequencies\"\nn = [2, 4, 6, 8]\n"
                         "branch = \"forward\"\n";
  const std::string out = dir + "/o.h5";
  const auto r = test::run_cli("sweep " + spec + " -o " + out + " -q");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return out;
}

/// Factor order of the sweep above.
constexpr std::size_t kEI = 0, kKw = 1;

TEST(AnalyzeCli, TotalIndexOfKwDominatesEIForNTwoAndEIsIndexGrowsWithTheOrder) {
  // Thesis Section 3.5: the low orders are governed by the foundation stiffness kw, the bending
  // stiffness EI (its n^4 term in k_n) takes over as n grows (Figs. 3.4, 3.5).
  const std::string dir = test::temp_dir("analyze-sobol");
  const std::string file = model_sweep(dir, "type = \"saltelli\"\nsamples = 128\nseed = 5");
  const auto r = test::run_cli("analyze " + file + " --bootstrap 200 --output " + dir + "/t.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("saltelli design of 896 points"));
  EXPECT_THAT(r.out, HasSubstr("natural_frequencies[n=2 low forward]"));
  double previous_ei = -1.0;
  for (int c = 0; c < 4; ++c) {
    const std::string g = "analysis/sobol/natural_frequencies/" + std::to_string(c) + "/";
    const auto st = read_dataset(file, g + "ST").values;
    const auto low = read_dataset(file, g + "ST_low").values;
    const auto high = read_dataset(file, g + "ST_high").values;
    ASSERT_EQ(st.size(), 5u);
    if (c == 0) {
      EXPECT_GT(low[kKw], high[kEI]);  // n = 2: kw above EI beyond the intervals
    }
    EXPECT_GT(st[kEI], previous_ei) << "column " << c;
    previous_ei = st[kEI];
  }
  // The file is still the complete sweep, with the analysis beside it.
  EXPECT_EQ(read_string_attribute(file, "/", "format"), "ringtire-sweep");
  EXPECT_EQ(read_number_attribute(file, "/", "complete"), 1.0);
  EXPECT_EQ(read_string_attribute(file, "analysis/sobol/natural_frequencies/0", "column"),
            "n=2 low forward");
  const auto csv = test::parse_csv([&] {
    std::ifstream in(dir + "/t.csv");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }());
  EXPECT_EQ(csv.rows.size(), 4u * 5u);
  // A second analysis replaces the first.
  ASSERT_EQ(test::run_cli("analyze " + file + " --bootstrap 0").exit_code, 0);
  EXPECT_TRUE(
      std::isnan(read_dataset(file, "analysis/sobol/natural_frequencies/0/ST_low").values[0]));
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  }
}

/// In Case II the axle is fixed (Eq. 7.17): the wheel mass cannot move the resonance, so its
/// indices vanish up to the refinement's 1e-8 of omega, which bounds the first-order estimate by
/// about f^2 1e-8 / Var(f) = 90^2 1e-8 / 116 = 7e-7 (measured 6.9e-10; the total index, a mean of
/// squared differences, 6.7e-17).
constexpr double kTolIndexOfAnAbsentParameter = 1e-6;
/// The first Case II resonance is a belt mode on the foundation: the stiffness kw and the ring
/// mass rhoA hold nearly all of its variance (measured 0.58 + 0.40 of the total indices).
constexpr double kFoundationAndMassShare = 0.9;

TEST(AnalyzeCli, CaseTwoResonanceExampleIsGovernedByKwAndRhoAAndNotByTheFixedAxlesMass) {
  const std::string dir = test::temp_dir("analyze-case2");
  const std::string file = dir + "/case2.h5";
  const auto sweep =
      test::run_cli("sweep " + std::string(RINGTIRE_SOURCE_DIR) +
                    "/sweeps/examples/sobol_case2_resonance.toml -o " + file + " -q");
  ASSERT_EQ(sweep.exit_code, 0) << sweep.err;
  const auto r = test::run_cli("analyze " + file + " --response Hb1_resonance_hz");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("saltelli design of 4096 points"));
  const std::string g = "analysis/sobol/Hb1_resonance_hz/0/";
  const auto st = read_dataset(file, g + "ST").values;
  const auto s1 = read_dataset(file, g + "S1").values;
  const auto low = read_dataset(file, g + "ST_low").values;
  const auto high = read_dataset(file, g + "ST_high").values;
  ASSERT_EQ(st.size(), 6u);  // EI, kw, kv, p0, rhoA, m
  constexpr std::size_t kw = 1, rhoA = 4, m = 5;
  EXPECT_LT(std::abs(st[m]), kTolIndexOfAnAbsentParameter);
  EXPECT_LT(std::abs(s1[m]), kTolIndexOfAnAbsentParameter);
  EXPECT_GT(st[kw] + st[rhoA], kFoundationAndMassShare);
  for (std::size_t p : {0u, 2u, 3u}) EXPECT_GT(low[kw], high[p]) << "parameter " << p;
}

TEST(AnalyzeCli, MorrisEffectsAreTheFileResponsesDifferencesOverTheUnitSteps) {
  const std::string dir = test::temp_dir("analyze-morris");
  const std::string file = model_sweep(dir, "type = \"morris\"\ntrajectories = 6\nlevels = 4");
  const auto r = test::run_cli("analyze " + file);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("Sensitivity (morris)"));
  // The effects recomputed here from /points and /quantities: per trajectory and step, the one
  // parameter that moved, (y_j - y_(j-1)) / (du), du its change over its range.
  const char* names[5] = {"EI", "kw", "kv", "p0", "rhoA"};
  const double from[5] = {0.3, 4e5, 0.5e5, 1.5e5, 0.8}, to[5] = {3.0, 1.5e6, 3e5, 2.5e5, 1.2};
  std::vector<std::vector<double>> x;
  for (const char* n : names) x.push_back(read_dataset(file, std::string("points/") + n).values);
  const auto y = read_dataset(file, "quantities/natural_frequencies").values;  // [48, 4]
  double sum_abs[5] = {0, 0, 0, 0, 0};
  for (std::size_t t = 0; t < 6; ++t) {
    for (std::size_t j = 1; j <= 5; ++j) {
      const std::size_t p = t * 6 + j;
      for (std::size_t i = 0; i < 5; ++i) {
        if (x[i][p] == x[i][p - 1]) continue;
        const double du = (x[i][p] - x[i][p - 1]) / (to[i] - from[i]);
        sum_abs[i] += std::abs((y[p * 4] - y[(p - 1) * 4]) / du);  // column 0: n = 2
      }
    }
  }
  const auto mu_star = read_dataset(file, "analysis/morris/natural_frequencies/0/mu_star").values;
  constexpr double kTolRelative = 1e-9;  // the unit step from the stored values, two ways
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_NEAR(mu_star[i], sum_abs[i] / 6.0, kTolRelative * (1.0 + sum_abs[i])) << names[i];
  }
  EXPECT_GT(mu_star[kKw], mu_star[kEI]);
}

TEST(AnalyzeCli, SurfaceOfAQuasiRandomDesignReportsRSquared) {
  const std::string dir = test::temp_dir("analyze-surface");
  const std::string file = model_sweep(dir, "type = \"sobol\"\nsamples = 64");
  const auto r = test::run_cli("analyze " + file + " --response natural_frequencies");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("Sensitivity (surface)"));
  EXPECT_THAT(r.out, HasSubstr("r2_quadratic"));
  const double r2 =
      read_number_attribute(file, "analysis/surface/natural_frequencies/0", "r2_quadratic");
  // omega_2 is smooth in the five parameters: a quadratic explains it to well above 0.99.
  constexpr double kMinR2 = 0.99;
  EXPECT_GT(r2, kMinR2);
}

/// The parameters in the order of decreasing `v`.
std::vector<std::size_t> ranking(const std::vector<double>& v) {
  std::vector<std::size_t> order(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return v[a] > v[b]; });
  return order;
}

TEST(AnalyzeCli, DgsmExampleRanksTheParametersAsTheSobolTotalIndicesAndBoundsThem) {
  // dgsm_sensitivity.toml: 1024 Sobol' points with the derivatives; sobol_sensitivity.toml: the
  // same ranges in a Saltelli design of 7168 points. The DGSM bound (b - a)^2 nu / (pi^2 D) is
  // an upper bound of ST (Sobol' & Kucherenko 2009) and, for these nearly monotone responses,
  // orders the parameters as ST does.
  const std::string dir = test::temp_dir("analyze-dgsm");
  const std::string examples = std::string(RINGTIRE_SOURCE_DIR) + "/sweeps/examples/";
  const std::string dgsm = dir + "/dgsm.h5", sobol = dir + "/sobol.h5";
  auto r = test::run_cli("sweep " + examples + "dgsm_sensitivity.toml -o " + dgsm + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = test::run_cli("sweep " + examples + "sobol_sensitivity.toml -o " + sobol + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = test::run_cli("analyze " + sobol + " --bootstrap 200");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The [analysis] of the example wrote /analysis/dgsm when the sweep finished.
  EXPECT_EQ(read_string_attribute(dgsm, "analysis/dgsm", "method"), "dgsm");
  for (int c = 0; c < 4; ++c) {
    const std::string col = std::to_string(c);
    const auto bound = read_dataset(dgsm, "analysis/dgsm/natural_frequencies/" + col + "/bound");
    const auto high =
        read_dataset(dgsm, "analysis/dgsm/natural_frequencies/" + col + "/bound_high");
    const auto st = read_dataset(sobol, "analysis/sobol/natural_frequencies/" + col + "/ST");
    const auto st_low =
        read_dataset(sobol, "analysis/sobol/natural_frequencies/" + col + "/ST_low");
    ASSERT_EQ(bound.values.size(), 5u);
    for (std::size_t i = 0; i < 5; ++i) {
      // the bound's interval lies above the interval of ST
      EXPECT_GT(high.values[i], st_low.values[i]) << "column " << c << " parameter " << i;
      EXPECT_GE(bound.values[i], st.values[i]) << "column " << c << " parameter " << i;
    }
    EXPECT_EQ(ranking(bound.values), ranking(st.values)) << "column " << c;
  }
  EXPECT_EQ(read_string_attribute(dgsm, "analysis/dgsm/natural_frequencies/0", "column"),
            "n=2 low forward");
  // The table of `ringtire analyze --method dgsm`, as CSV.
  r = test::run_cli("analyze " + dgsm + " --method dgsm --bootstrap 100 --output " + dir +
                    "/t.csv --response \"natural_frequencies[n=8 low forward]\"");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("sobol design of 1024 points"));
  EXPECT_THAT(r.out, HasSubstr("(rad/s)^2/(N m^2)^2"));
  const auto csv = test::parse_csv([&] {
    std::ifstream in(dir + "/t.csv");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }());
  EXPECT_EQ(csv.rows.size(), 5u);
}

TEST(AnalyzeCli, DgsmOfALogAxisIsTakenInTheLogarithmOfItsParameter) {
  // EI on a log axis 0.3 .. 3 N m^2 is uniform in ln EI: the measure is of d omega / d ln EI =
  // EI d omega / d EI over the range ln 10. Recomputed here from the file's points and datasets.
  const std::string dir = test::temp_dir("analyze-dgsm-log");
  std::ofstream(dir + "/s.toml")
      << "[base]\npreset = \"bohm\"\n[design]\ntype = \"halton\"\nsamples = 200\n"
         "[[axis]]\nparam = \"EI\"\nlog = { from = 0.3, to = 3.0 }\n"
         "[[axis]]\nparam = \"kw\"\nlin = { from = 4e5, to = 1.5e6 }\n"
         "[[quantity]]\nkind = \"natural_frequencies\"\nn = [6]\nbranch = \"forward\"\n"
         "[[quantity]]\nkind = \"natural_frequency_derivatives\"\n"
         "name = \"d_natural_frequencies\"\nn = [6]\nbranch = \"forward\"\n"
         "wrt = [\"EI\", \"kw\"]\n";
  const std::string file = dir + "/o.h5";
  ASSERT_EQ(test::run_cli("sweep " + dir + "/s.toml -o " + file + " -q").exit_code, 0);
  const auto r = test::run_cli("analyze " + file + " --method dgsm --bootstrap 0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("(rad/s)^2/(ln EI)^2"));  // per unit of ln EI
  const auto ei = read_dataset(file, "points/EI").values;
  const auto y = read_dataset(file, "quantities/natural_frequencies").values;
  const auto g_ei = read_dataset(file, "quantities/d_natural_frequencies_EI").values;
  const auto g_kw = read_dataset(file, "quantities/d_natural_frequencies_kw").values;
  const double n = static_cast<double>(y.size());
  double mean = 0.0, nu_ei = 0.0, nu_kw = 0.0;
  for (std::size_t p = 0; p < y.size(); ++p) {
    mean += y[p] / n;
    nu_ei += (ei[p] * g_ei[p]) * (ei[p] * g_ei[p]) / n;
    nu_kw += g_kw[p] * g_kw[p] / n;
  }
  double D = 0.0;
  for (double v : y) D += (v - mean) * (v - mean) / (n - 1.0);
  const double pi2 = std::numbers::pi * std::numbers::pi;
  const double bound_ei = std::pow(std::log(10.0), 2) * nu_ei / (pi2 * D);
  const double bound_kw = std::pow(1.1e6, 2) * nu_kw / (pi2 * D);
  const std::string g = "analysis/dgsm/natural_frequencies/0/";
  const auto nu = read_dataset(file, g + "nu").values;
  const auto bound = read_dataset(file, g + "bound").values;
  constexpr double kTolSummation = 1e-12;  // the same sums in another order
  EXPECT_NEAR(nu[0] / nu_ei, 1.0, kTolSummation);
  EXPECT_NEAR(nu[1] / nu_kw, 1.0, kTolSummation);
  EXPECT_NEAR(bound[0] / bound_ei, 1.0, kTolSummation);
  EXPECT_NEAR(bound[1] / bound_kw, 1.0, kTolSummation);
}

TEST(AnalyzeCli, DgsmNeedsAUniformDesignAndTheDerivativeDatasetsOfItsResponse) {
  const std::string dir = test::temp_dir("analyze-dgsm-bad");
  const std::string morris = model_sweep(dir, "type = \"morris\"\ntrajectories = 2");
  auto r = test::run_cli("analyze " + morris + " --method dgsm");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--method dgsm needs a random or quasi-random design"));
  const std::string plain = model_sweep(dir, "type = \"sobol\"\nsamples = 16");
  r = test::run_cli("analyze " + plain + " --method dgsm");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("no response of"));
  EXPECT_THAT(r.err, HasSubstr("named \"d_QUANTITY\""));
  r = test::run_cli("analyze " + plain + " --method dgsm --response natural_frequencies");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("has no derivative datasets d_natural_frequencies_EI, "
                               "d_natural_frequencies_kw"));
  // The spec's [analysis] is checked before the run.
  const std::string base =
      "[[axis]]\nparam = \"kw\"\nlin = { from = 4e5, to = 1e6 }\n[[quantity]]\n"
      "kind = \"natural_frequencies\"\nn = [2]\n[analysis]\nmethod = \"dgsm\"\n";
  std::ofstream(dir + "/s.toml") << "[design]\ntype = \"morris\"\ntrajectories = 3\n" << base;
  r = test::run_cli("sweep " + dir + "/s.toml -o " + dir + "/spec-check.h5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("analysis.method = \"dgsm\" needs a random or quasi-random"));
  std::ofstream(dir + "/s.toml") << "[design]\ntype = \"sobol\"\nsamples = 8\n" << base;
  r = test::run_cli("sweep " + dir + "/s.toml -o " + dir + "/spec-check.h5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("named \"d_NAME\" beside the [[quantity]] NAME"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/spec-check.h5"));
}

TEST(AnalyzeCli, BadOptionsAndFilesAreRefusedNamingWhatIsWrong) {
  const std::string dir = test::temp_dir("analyze-bad");
  const std::string file = model_sweep(dir, "type = \"morris\"\ntrajectories = 2");
  auto r = test::run_cli("analyze " + file + " --method sobol");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--method sobol needs a saltelli design"));
  r = test::run_cli("analyze " + file + " --method anova");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err,
              HasSubstr("--method 'anova' is not one of: auto, morris, sobol, surface, dgsm"));
  r = test::run_cli("analyze " + file + " --confidence 1.5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--confidence = 1.5 is out of range: allowed (0, 1)"));
  r = test::run_cli("analyze " + file + " --bootstrap -3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--bootstrap = -3 resamples is out of range: allowed [0, 100000]"));
  r = test::run_cli("analyze " + file + " --response omega_9");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--response 'omega_9' is not a real quantity"));
  EXPECT_THAT(r.err, HasSubstr("natural_frequencies[n=2 low forward]"));
  std::ofstream(dir + "/x.h5") << "not hdf5";
  r = test::run_cli("analyze " + dir + "/x.h5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("is not an HDF5 file"));
  r = test::run_cli("analyze " + dir + "/missing.h5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("missing.h5"));
  // A failed analysis leaves the file as it was.
  EXPECT_ANY_THROW(read_dataset(file, "analysis/sobol/natural_frequencies/0/ST"));
}

TEST(AnalyzeCli, SweepWithAnAnalysisTableAnalysesItsFileWhenFinished) {
  const std::string dir = test::temp_dir("analyze-in-sweep");
  const std::string file =
      model_sweep(dir,
                  "type = \"morris\"\ntrajectories = 3\n[analysis]\nresponse = "
                  "\"natural_frequencies[n=4 low forward]\"");
  EXPECT_EQ(read_string_attribute(file, "analysis/morris/natural_frequencies/1", "column"),
            "n=4 low forward");
  EXPECT_ANY_THROW(read_dataset(file, "analysis/morris/natural_frequencies/0/mu_star"));
  // The [analysis] table reads back from the spec the run stores.
  const std::string spec = read_string_attribute(file, "/", "spec");
  EXPECT_THAT(spec, HasSubstr("[analysis]"));
}

TEST(AnalyzeCli, ShardsAreRefusedAndTheirMergedFileGivesTheUnshardedIndices) {
  const std::string dir = test::temp_dir("analyze-shards");
  const std::string whole =
      model_sweep(dir, "type = \"morris\"\ntrajectories = 8\nchunk_points = 12");
  const std::string spec = dir + "/s.toml";
  for (int k = 0; k < 2; ++k) {
    const std::string part = dir + "/p" + std::to_string(k) + ".h5";
    ASSERT_EQ(
        test::run_cli("sweep " + spec + " -o " + part + " --shard " + std::to_string(k) + "/2 -q")
            .exit_code,
        0);
  }
  const auto refused = test::run_cli("analyze " + dir + "/p0.h5");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_THAT(refused.err, HasSubstr("is one shard of a sweep: join the shards"));
  ASSERT_EQ(test::run_cli("sweep-merge -o " + dir + "/m.h5 " + dir + "/p1.h5 " + dir + "/p0.h5")
                .exit_code,
            0);
  ASSERT_EQ(test::run_cli("analyze " + whole).exit_code, 0);
  ASSERT_EQ(test::run_cli("analyze " + dir + "/m.h5").exit_code, 0);
  for (const char* d : {"mu_star", "mu", "sigma"}) {
    const std::string name = std::string("analysis/morris/natural_frequencies/2/") + d;
    EXPECT_EQ(read_dataset(whole, name).values, read_dataset(dir + "/m.h5", name).values) << d;
  }
}

TEST(AnalyzeCli, AnalysisTableIsCheckedBeforeTheRun) {
  const std::string dir = test::temp_dir("analyze-spec-bad");
  const std::string base =
      "[design]\ntype = \"morris\"\ntrajectories = 3\n[[axis]]\nparam = \"kw\"\n"
      "lin = { from = 4e5, to = 1e6 }\n[[quantity]]\nkind = \"natural_frequencies\"\nn = [2]\n"
      "[analysis]\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"method = \"sobol\"",
       "s.toml:11: analysis.method = \"sobol\" needs [design] type = "
       "\"saltelli\""},
      {"response = \"omega\"",
       "analysis.response 'omega' names no [[quantity]] of this file; "
       "valid: natural_frequencies"},
      {"confidence = 2.0", "analysis.confidence = 2 is out of range: allowed (0, 1)"},
      {"bootstrap = -1", "analysis.bootstrap = -1 is out of range: allowed [0, 100000]"},
      {"methd = \"auto\"", "unknown key 'methd' in [analysis]"}};
  for (const auto& [line, message] : cases) {
    std::ofstream(dir + "/s.toml") << base << line << "\n";
    const auto r = test::run_cli("sweep " + dir + "/s.toml -o " + dir + "/o.h5");
    EXPECT_EQ(r.exit_code, 2) << line;
    EXPECT_THAT(r.err, HasSubstr(message));
    EXPECT_FALSE(std::filesystem::exists(dir + "/o.h5"));
  }
  std::ofstream(dir + "/s.toml") << base;
  const auto r = test::run_cli("sweep " + dir + "/s.toml -o " + dir + "/o.csv");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("reads the sweep's HDF5 file; name the output .h5"));
}

}  // namespace
}  // namespace ringtire::sweeps
