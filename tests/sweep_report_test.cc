// The sensitivity report page of `ringtire analyze --report`: on sweeps of the ring model where
// the foundation stiffness kw dominates the n = 2 natural frequency (kw over 4e5 .. 1.5e6 N/m^2,
// EI and rhoA within +-1 % of the bohm tire), the page lists every figure, each figure passes the
// figure lint, the tornado data put kw first for Sobol' ST, the DGSM bound and Morris mu*, and
// bad arguments are refused before anything is written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "reports/data_table.h"
#include "reports/lint.h"
#include "reports/report.h"
#include "reports/sweep_report.h"
#include "tests/test_support.h"
#include <ringtire/sweep/analysis.h>
#include <ringtire/sweep/output.h>

namespace ringtire::report {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A sweep of the n = 2 forward natural frequency and its derivatives over EI, kw, rhoA (kw's
/// range 100 times wider than the others' relative ranges); returns the file.
std::string dominated_sweep(const std::string& dir, const std::string& design) {
  const std::string spec = dir + "/s.toml";
  std::ofstream(spec) << "[base]\npreset = \"bohm\"\n[design]\n"
                      << design
                      << "\n[[axis]]\nparam = \"EI\"\nlin = { from = 0.99, to = 1.01 }\n"
                         "[[axis]]\nparam = \"kw\"\nlin = { from = 4e5, to = 1.5e6 }\n"
                         "[[axis]]\nparam = \"rhoA\"\nlin = { from = 0.99, to = 1.01 }\n"
                         "[[quantity]]\nkind = \"natural_frequencies\"\nn = [2]\n"
                         "branch = \"forward\"\n"
                         "[[quantity]]\nkind = \"natural_frequency_derivatives\"\n"
                         "name = \"d_natural_frequencies\"\nn = [2]\nbranch = \"forward\"\n"
                         "wrt = [\"EI\", \"kw\", \"rhoA\"]\n";
  const std::string out = dir + "/o.h5";
  const auto r = test::run_cli("sweep " + spec + " -o " + out + " -q");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return out;
}

/// The design index (from 1) of kw in the sweep above.
constexpr double kKwIndex = 2.0;

/// The parameter column of a tornado's data, top row first, and a check that its rows run
/// from the top of the plot down and its sort key does not grow.
std::vector<double> tornado_order(const std::string& csv, const std::string& key) {
  const DataTable t = parse_data_csv(slurp(csv), csv);
  std::vector<double> order = t.column("parameter");
  const auto pos = t.column("position"), v = t.column(key);
  for (std::size_t i = 1; i < t.rows.size(); ++i) {
    EXPECT_LT(pos[i], pos[i - 1]) << csv;
    EXPECT_LE(v[i], v[i - 1]) << csv;
  }
  return order;
}

TEST(SweepReport, PageListsEveryFigureEachPassesTheLintAndTheTornadosPutKwFirst) {
  const std::string dir = test::temp_dir("sweep-report");
  const std::string file = dominated_sweep(dir, "type = \"saltelli\"\nsamples = 64\nseed = 3");
  // Two analyses in the file: the DGSM of the same points, then Sobol' with the report.
  ASSERT_EQ(test::run_cli("analyze " + file + " --method dgsm --bootstrap 100").exit_code, 0);
  sweeps::AnalysisOptions ao;
  ao.method = "sobol";
  ao.response = "natural_frequencies";  // not the derivative datasets
  ao.bootstrap.resamples = 100;
  const sweeps::SweepAnalysis a = sweeps::analyze_sweep_file(file, ao);
  sweeps::write_analysis(file, a, ao, "sweep_report_test");
  SweepReportOptions o;
  o.sweep_file = file;
  o.out_dir = dir + "/report";
  o.command_line = "sweep_report_test";
  const SweepReportResult r = run_sweep_report(o, a);
  // per response: the Sobol' and DGSM tornados, and the scatter plots
  ASSERT_EQ(r.figures.size(), 3u);
  EXPECT_EQ(r.figures[0].id, "tornado-sobol-natural_frequencies-0");
  EXPECT_EQ(r.figures[1].id, "tornado-dgsm-natural_frequencies-0");
  EXPECT_EQ(r.figures[2].id, "scatter-natural_frequencies-0");
  const std::string html = slurp(o.out_dir + "/index.html");
  const auto manifest = nlohmann::json::parse(slurp(o.out_dir + "/report.json"));
  EXPECT_EQ(manifest["kind"], "sweep-report");
  ASSERT_EQ(manifest["figures"].size(), r.figures.size());
  for (const auto& f : r.figures) {
    EXPECT_TRUE(f.problem.empty()) << f.id << ": " << f.problem;
    const std::string stem = figure_stem(f.id);
    for (const std::string ext : {".csv", ".svg", ".png"}) {
      EXPECT_TRUE(fs::exists(o.out_dir + "/" + stem + ext)) << stem << ext;
    }
    EXPECT_THAT(html, HasSubstr("src=\"" + stem + ".svg\""));
    EXPECT_THAT(html, HasSubstr(f.title));
    EXPECT_THAT(f.title, HasSubstr("natural_frequencies[n=2 low forward]"));
    const auto findings = lint_figure(o.out_dir, stem, f.id, f.data);
    for (const auto& x : findings) ADD_FAILURE() << f.id << " " << x.plot << ": " << x.detail;
  }
  EXPECT_EQ(tornado_order(o.out_dir + "/fig-tornado-sobol-natural_frequencies-0.csv", "ST")[0],
            kKwIndex);
  EXPECT_EQ(tornado_order(o.out_dir + "/fig-tornado-dgsm-natural_frequencies-0.csv", "ST_bound")[0],
            kKwIndex);
  // the scatter data are the file's points, the frequency in Hz
  const DataTable scatter =
      parse_data_csv(slurp(o.out_dir + "/fig-scatter-natural_frequencies-0.csv"), "scatter");
  EXPECT_EQ(scatter.rows.size(), 64u * 5u);
  for (const auto& f : fs::directory_iterator(dir)) {
    EXPECT_EQ(f.path().filename().string().find(".partial"), std::string::npos) << f.path();
  }
}

TEST(SweepReportCli, MorrisTornadoOfTheCommandLinePutsKwFirstAndListsItsFigures) {
  const std::string dir = test::temp_dir("sweep-report-morris");
  const std::string file = dominated_sweep(dir, "type = \"morris\"\ntrajectories = 6\nseed = 1");
  const auto r = test::run_cli("analyze " + file +
                               " --response \"natural_frequencies[n=2 low forward]\" --report " +
                               dir + "/page");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("report of 2 figures written to " + dir + "/page/index.html"));
  EXPECT_EQ(tornado_order(dir + "/page/fig-tornado-morris-natural_frequencies-0.csv", "mu_star")[0],
            kKwIndex);
  const auto manifest = nlohmann::json::parse(slurp(dir + "/page/report.json"));
  EXPECT_EQ(manifest["figures"][0]["method"], "morris");
  EXPECT_EQ(manifest["figures"][1]["kind"], "scatter");
}

TEST(SweepReportCli, BadArgumentsAreRefusedBeforeTheFileOrAFolderIsWritten) {
  const std::string dir = test::temp_dir("sweep-report-bad");
  const std::string file = dominated_sweep(dir, "type = \"sobol\"\nsamples = 16");
  auto r = test::run_cli("analyze " + file + " --force");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--force applies to --report only"));
  r = test::run_cli("analyze " + file + " --report " + file);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--report"));
  fs::create_directories(dir + "/mine");
  std::ofstream(dir + "/mine/notes.txt") << "not a report";
  r = test::run_cli("analyze " + file + " --report " + dir + "/mine");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--report"));
  EXPECT_TRUE(fs::exists(dir + "/mine/notes.txt"));
  r = test::run_cli("analyze " + file + " --report \"" + dir + "/it's\"");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("must not contain a quote"));
  // none of the refused runs wrote an analysis into the file
  EXPECT_ANY_THROW(sweeps::read_dataset(file, "analysis/surface/natural_frequencies/0/linear"));
}

}  // namespace
}  // namespace ringtire::report
