// report-diff: the committed baseline (tests/baseline) against a fresh report, and the
// comparison rules on small hand-made series.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "reports/diff.h"
#include <ringtire/params.h>
#include "tests/test_support.h"

namespace ringtire::report {
namespace {

namespace fs = std::filesystem;
using test::run_cli;
using test::temp_dir;

const std::string kBaseline = std::string(RINGTIRE_SOURCE_DIR) + "/tests/baseline";

TEST(ReportDiff, PassesForAFreshReportAgainstTheCommittedBaseline) {
  const std::string out = temp_dir("report-diff-same") + "/r";
  const auto r = run_cli("report --no-plots --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto d = run_cli("report-diff " + kBaseline + " " + out + " --html " + out + "/diff");
  EXPECT_EQ(d.exit_code, 0) << d.out << d.err;
  EXPECT_NE(d.out.find(" 0 regressions"), std::string::npos) << d.out;
  EXPECT_TRUE(fs::exists(out + "/diff/index.html"));
}

TEST(ReportDiff, FailsWhenAParameterIsChanged) {
  const std::string out = temp_dir("report-diff-kw") + "/r";
  // the checks of the changed tire may fail (exit 1); the data are written all the same
  (void)run_cli("report --out " + out + " --only 3.1a,3.6b,table-3.2 --set kw=8e5");
  ASSERT_TRUE(fs::exists(out + "/fig-3.1a.csv"));
  const auto d = run_cli("report-diff " + kBaseline + " " + out);
  EXPECT_EQ(d.exit_code, 1) << d.out << d.err;
  EXPECT_NE(d.out.find("REGRESSION"), std::string::npos) << d.out;
  // the figures left out with --only are not counted as missing
  EXPECT_NE(d.out.find("not in this report"), std::string::npos) << d.out;
  // the diff page holds an overlay of each changed figure
  EXPECT_TRUE(fs::exists(out + "/diff/overlay-fig-3.1a.svg"));
  EXPECT_TRUE(fs::exists(out + "/diff/index.html"));
}

TEST(ReportDiff, CountsAFigureMissingFromACompleteReportAsARegression) {
  const std::string base = temp_dir("report-diff-missing-base");
  const std::string fresh = temp_dir("report-diff-missing-new");
  std::ofstream(base + "/fig-1.csv") << "x,y\n1,2\n";
  std::ofstream(base + "/fig-2.csv") << "x,y\n1,2\n";
  std::ofstream(fresh + "/fig-1.csv") << "x,y\n1,2\n";
  const auto r = diff_reports(base, fresh, {});
  EXPECT_EQ(r.regressions, 1);
}

TEST(ReportDiff, ReadsACompressedBaselineLikeThePlainFile) {
  const std::string base = temp_dir("report-diff-gz-base");
  const std::string fresh = temp_dir("report-diff-gz-new");
  std::ofstream(base + "/fig-1.csv") << "x,y\n1,2\n2,5\n";
  std::ofstream(fresh + "/fig-1.csv") << "x,y\n1,2\n2,5\n";
  std::ofstream(fresh + "/fig-2.csv") << "x,y\n1,2\n";
  ASSERT_EQ(std::system(("gzip -9n " + base + "/fig-1.csv").c_str()), 0);
  std::ofstream(base + "/fig-2.csv.gz") << "x,y\n1,2\n";  // not gzip data
  EXPECT_THROW(diff_reports(base, fresh, {}), InputError);  // bad input: exit 2, not 1
  fs::remove(base + "/fig-2.csv.gz");
  std::ofstream(base + "/fig-2.csv") << "x,y\n1,3\n";
  const auto r = diff_reports(base, fresh, {});
  ASSERT_EQ(r.files.size(), 2u);
  EXPECT_EQ(r.files[0].file, "fig-1.csv");
  EXPECT_EQ(r.files[0].status, "same");
  EXPECT_EQ(r.files[1].status, "REGRESSION");  // a plain file beside compressed ones still counts
  std::ofstream(base + "/fig-1.csv") << "x,y\n1,2\n";  // now both fig-1.csv and fig-1.csv.gz
  EXPECT_THROW(diff_reports(base, fresh, {}), InputError);
}

TEST(ReportDiff, RejectsAFolderThatDoesNotExist) {
  const auto d = run_cli("report-diff /nonexistent-baseline " + kBaseline);
  EXPECT_EQ(d.exit_code, 2);
  EXPECT_NE(d.err.find("BASELINE_DIR"), std::string::npos) << d.err;
}

// ---- comparison rules --------------------------------------------------------------------------

const std::string kBase = "# provenance\nomega_rad_s,H_abs,omega_root_rad_s\n"
                          "1,1,100\n2,3,100\n3,10,100\n4,3,100\n5,1,100\n";

TEST(DiffCsv, ComparesErrorColumnsWithAnAbsoluteToleranceAndFindsNoResonancesInThem) {
  // an error column of about 1e-8 whose round-off moves it by 5e-10 (5 % of its value) is the
  // same result; a change of 1e-8 is not
  const std::string base = "omega_rad_s,H_abs,H_rel_err\n1,1,1e-8\n2,3,3e-8\n3,10,1e-8\n4,3,2e-8\n5,1,1e-8\n";
  const std::string noisy = "omega_rad_s,H_abs,H_rel_err\n1,1,1.05e-8\n2,3,2.95e-8\n3,10,1.04e-8\n4,3,2e-8\n5,1,1e-8\n";
  const std::string moved = "omega_rad_s,H_abs,H_rel_err\n1,1,1e-8\n2,3,4e-8\n3,10,1e-8\n4,3,2e-8\n5,1,1e-8\n";
  EXPECT_EQ(diff_csv("f.csv", base, noisy, {}).status, "within tolerance");
  const auto d = diff_csv("f.csv", base, moved, {});
  EXPECT_EQ(d.status, "REGRESSION");
  ASSERT_FALSE(d.problems.empty());
  EXPECT_NE(d.problems[0].find("error-column tolerance"), std::string::npos) << d.problems[0];
  // the same change in a value column is a regression at the default rtol
  std::string value_base = base, value_noisy = noisy;
  for (auto* t : {&value_base, &value_noisy}) t->replace(t->find("H_rel_err"), 9, "G_abs");
  EXPECT_EQ(diff_csv("f.csv", value_base, value_noisy, {}).status, "REGRESSION");
}

TEST(DiffCsv, IgnoresProvenanceLines) {
  const auto d = diff_csv("f.csv", kBase, "# another commit\n" + kBase.substr(kBase.find('\n') + 1), {});
  EXPECT_EQ(d.status, "same");
}

TEST(DiffCsv, AcceptsAChangeWithinTheRelativeTolerance) {
  std::string changed = kBase;
  changed.replace(changed.find("2,3,100"), 7, "2,3.0000001,100");  // 3e-8 relative
  const auto d = diff_csv("f.csv", kBase, changed, {});
  EXPECT_EQ(d.status, "within tolerance");
  EXPECT_FALSE(d.regression);
}

TEST(DiffCsv, FlagsAValueBeyondTheTolerance) {
  std::string changed = kBase;
  changed.replace(changed.find("2,3,100"), 7, "2,3.01,100");
  DiffOptions o;
  o.freq_shift_tol = 1e-2;  // the refined peak position moves with the neighbour value
  o.rtol = 1e-3;
  EXPECT_TRUE(diff_csv("f.csv", kBase, changed, o).regression);
  o.rtol = 1e-2;
  EXPECT_FALSE(diff_csv("f.csv", kBase, changed, o).regression);
}

TEST(DiffCsv, ComparesFrequencyColumnsWithTheFrequencyTolerance) {
  std::string changed = kBase;
  changed.replace(changed.find("3,10,100"), 8, "3,10,100.05");  // 5e-4 relative
  DiffOptions o;
  o.rtol = 1e-2;            // loose for values
  o.freq_shift_tol = 1e-4;  // tight for frequencies
  EXPECT_TRUE(diff_csv("f.csv", kBase, changed, o).regression);
  o.freq_shift_tol = 1e-3;
  EXPECT_FALSE(diff_csv("f.csv", kBase, changed, o).regression);
}

TEST(DiffCsv, FlagsAResonanceThatMoved) {
  // the peak moves from omega = 3 towards 4 although each value stays within 50 %
  const std::string moved = "omega_rad_s,H_abs,omega_root_rad_s\n"
                            "1,1,100\n2,2.5,100\n3,10,100\n4,6,100\n5,1,100\n";
  DiffOptions o;
  o.rtol = 1.0;
  o.freq_shift_tol = 1e-3;
  const auto d = diff_csv("f.csv", kBase, moved, o);
  EXPECT_TRUE(d.regression);
  ASSERT_FALSE(d.problems.empty());
  EXPECT_NE(d.problems.front().find("resonance"), std::string::npos) << d.problems.front();
}

TEST(DiffCsv, FlagsAValueThatAppearsOrDisappears) {
  std::string changed = kBase;
  changed.replace(changed.find("4,3,100"), 7, "4,3,");
  EXPECT_TRUE(diff_csv("f.csv", kBase, changed, {}).regression);
}

TEST(DiffCsv, FlagsChangedColumnsOrRows) {
  EXPECT_TRUE(diff_csv("f.csv", kBase, "omega_rad_s,G_abs,omega_root_rad_s\n1,1,100\n", {}).regression);
  EXPECT_TRUE(diff_csv("f.csv", kBase, "omega_rad_s,H_abs,omega_root_rad_s\n1,1,100\n", {}).regression);
}

}  // namespace
}  // namespace ringtire::report
