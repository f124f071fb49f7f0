// `ringtire report`: the files of a report, their naming, provenance and offline HTML, and the
// rejection of bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/test_support.h"

namespace ringtire {
namespace {

namespace fs = std::filesystem;
using test::run_cli;
using test::temp_dir;

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class ReportCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(temp_dir("report-cli") + "/report");
    result_ = new test::RunResult(
        run_cli("report --out " + *dir_ + " --only 3.1a,3.7,6.2a,5.7,table-3.2 --threads 2"));
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete result_;
  }
  static std::string* dir_;
  static test::RunResult* result_;
};
std::string* ReportCli::dir_ = nullptr;
test::RunResult* ReportCli::result_ = nullptr;

TEST_F(ReportCli, SucceedsAndSaysWhereTheReportIs) {
  EXPECT_EQ(result_->exit_code, 0) << result_->out << result_->err;
  EXPECT_NE(result_->out.find("index.html"), std::string::npos);
}

TEST_F(ReportCli, NamesTheFilesByFigureIdAndPanel) {
  for (const char* id : {"3.1a", "3.7", "6.2a"}) {
    for (const char* ext : {".csv", ".svg", ".png"}) {
      const std::string f = *dir_ + "/fig-" + id + ext;
      EXPECT_TRUE(fs::exists(f) && fs::file_size(f) > 0) << f;
    }
  }
  EXPECT_TRUE(fs::exists(*dir_ + "/table-3.2.csv"));
  EXPECT_FALSE(fs::exists(*dir_ + "/fig-5.7.csv")) << "no invented data";
  EXPECT_TRUE(fs::exists(*dir_ + "/report.json"));
  EXPECT_FALSE(fs::exists(*dir_ + ".partial"));
}

TEST_F(ReportCli, WritesRealSvgAndPngFiles) {
  EXPECT_NE(slurp(*dir_ + "/fig-3.1a.svg").find("<svg"), std::string::npos);
  EXPECT_EQ(slurp(*dir_ + "/fig-3.1a.png").substr(1, 3), "PNG");
}

TEST_F(ReportCli, RecordsProvenanceInEveryDataFile) {
  const std::string csv = slurp(*dir_ + "/fig-3.1a.csv");
  EXPECT_EQ(csv.rfind("# ringtire ", 0), 0u);
  EXPECT_NE(csv.find("report --out"), std::string::npos);  // the command
  EXPECT_NE(csv.find("axes: EA"), std::string::npos);
  EXPECT_NE(csv.find("kw=763000 N/m^2"), std::string::npos);
  EXPECT_NE(csv.find("EA_N,omega_n1_low_fwd_rad_s"), std::string::npos);
}

TEST_F(ReportCli, TypesetsSubscriptsAndTheErrataAsTheThesisWritesThem) {
  const std::string html = slurp(*dir_ + "/index.html");
  // captions: ω_ni of the plain-text caption is ω<sub>ni</sub>
  EXPECT_NE(html.find("natural frequencies ω<sub>ni</sub>"), std::string::npos);
  // errata: numbered entries with their Markdown emphasis, no raw ** or backticks
  EXPECT_NE(html.find("<span class=\"erratum-number\">1.</span> <strong>Table 3.2 mixes two "
                      "models.</strong>"),
            std::string::npos);
  EXPECT_NE(html.find("<span class=\"erratum-number\">R1.</span>"), std::string::npos);
  const std::string errata = html.substr(html.find("id=\"errata\""));
  EXPECT_EQ(errata.find("**"), std::string::npos);
  EXPECT_EQ(errata.find('`'), std::string::npos);
  // the index links every figure, the summary names what is not reproducible
  EXPECT_NE(html.find("<a href=\"#fig-3.7\">3.7</a>"), std::string::npos);
  EXPECT_NE(html.find("1 not reproducible (5.7: parameters not printed)"), std::string::npos);
  EXPECT_NE(html.find("loading=\"lazy\""), std::string::npos);
}

TEST_F(ReportCli, ProducesOfflineHtmlWithEveryFigureAndItsData) {
  const std::string html = slurp(*dir_ + "/index.html");
  EXPECT_NE(html.find("<img src=\"fig-3.1a.svg\""), std::string::npos);
  EXPECT_NE(html.find("href=\"fig-3.1a.csv\""), std::string::npos);
  EXPECT_NE(html.find("href=\"report.css\""), std::string::npos);
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_NE(html.find("Not reproducible: the thesis compares"), std::string::npos);  // Fig. 5.7
  EXPECT_NE(html.find("Errata"), std::string::npos);
  EXPECT_NE(html.find("Timing per figure"), std::string::npos);
  EXPECT_TRUE(fs::exists(*dir_ + "/report.css"));
}

TEST(ReportCliInput, RejectsAnUnknownFigureId) {
  const auto r = run_cli("report --out " + temp_dir("report-bad-id") + "/r --only 9.9");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--only"), std::string::npos) << r.err;
}

TEST(ReportCliInput, RejectsAThreadCountOutOfRange) {
  const auto r = run_cli("report --out " + temp_dir("report-bad-threads") + "/r --threads 0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--threads"), std::string::npos) << r.err;
}

TEST(ReportCliInput, RejectsAParameterOutOfRangeNamingIt) {
  const auto r = run_cli("report --out " + temp_dir("report-bad-set") + "/r --set kw=-1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("kw"), std::string::npos) << r.err;
}

TEST(ReportCliBrowser, RendersInHeadlessChromiumWithoutConsoleErrorsOrMissingImages) {
  const std::string dir = temp_dir("report-browser") + "/report";
  ASSERT_EQ(run_cli("report --out " + dir + " --only 3.6b,8.2,table-8.4").exit_code, 0);
  const std::string cmd = std::string(RINGTIRE_SOURCE_DIR) + "/tests/browser/check_report.sh " +
                          dir + " " + dir + "/screenshot.png > " + dir + "/check.log 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << slurp(dir + "/check.log");
  EXPECT_TRUE(fs::exists(dir + "/screenshot.png"));
  // a screenshot of each chapter, wide and narrow
  for (const char* shot : {"chapter-3-1280", "chapter-3-420", "chapter-8-420"}) {
    const std::string f = dir + "/screenshot-" + shot + ".png";
    ASSERT_TRUE(fs::exists(f)) << shot;
    // a picture of the chapter, not an empty window (a blank 420 x 900 PNG is about 3 kB)
    EXPECT_GT(fs::file_size(f), 10000u) << shot;
  }

  // The check fails on text that runs out of its box in a narrow window.
  const std::string bad = temp_dir("report-browser-overflow") + "/report";
  fs::copy(dir, bad, fs::copy_options::recursive);
  std::string html = slurp(bad + "/index.html");
  const std::string anchor = "<section class=\"chapter\" id=\"chapter-3\">";
  html.insert(html.find(anchor) + anchor.size(),
              "<p style=\"white-space: nowrap\">a line of text that does not wrap and so runs "
              "out of its box in a narrow window</p>");
  std::ofstream(bad + "/index.html") << html;
  const std::string bad_cmd = std::string(RINGTIRE_SOURCE_DIR) + "/tests/browser/check_report.sh " +
                              bad + " " + bad + "/screenshot.png > " + bad + "/check.log 2>&1";
  EXPECT_NE(std::system(bad_cmd.c_str()), 0);
  EXPECT_NE(slurp(bad + "/check.log").find("text overflows"), std::string::npos)
      << slurp(bad + "/check.log");
}

}  // namespace
}  // namespace ringtire
