// The figure lint (reports/lint.h): each of its checks finds the fault it names on a plot made to
// have it, passes the same plot without it, and the whole report passes it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "reports/lint.h"
#include "reports/render.h"
#include "tests/test_support.h"

namespace ringtire::report {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

/// A figure of two lines on x = 0..10: y = 5 and y = x, labelled with units.
class Lint : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::temp_dir("report-lint");
    std::ofstream csv(dir_ + "/fig-t.csv");
    csv << "x,flat,rising\n";
    for (int i = 0; i <= 100; ++i) csv << 0.1 * i << ",5," << 0.1 * i << "\n";
    plot_.xlabel = "distance x [m]";
    plot_.ylabel = "height y [m]";
    Curve flat, rising;
    flat.using_expr = "1:(column('flat'))";
    flat.title = "flat";
    rising.using_expr = "1:(column('rising'))";
    rising.title = "rising";
    rising.style = 2;
    plot_.curves = {flat, rising};
  }
  std::vector<LintFinding> lint(const Plot& p) {
    FigureData d;
    d.plots = {p};
    return lint_figure(dir_, "fig-t", "t", d);
  }
  static std::string checks(const std::vector<LintFinding>& f) {
    std::string s;
    for (const auto& x : f) s += x.check + ": " + x.detail + "\n";
    return s;
  }
  std::string dir_;
  Plot plot_;
};

TEST_F(Lint, PassesAPlotWithItsKeyBelowAndHeadroom) { EXPECT_EQ(checks(lint(plot_)), ""); }

TEST_F(Lint, FindsAKeyOverTheCurves) {
  Plot p = plot_;
  p.extra = "set key inside center center box opaque";
  EXPECT_THAT(checks(lint(p)), HasSubstr("key: the key covers"));
}

TEST_F(Lint, FindsAKeyOffTheCanvas) {
  Plot p = plot_;
  p.extra = "set key at screen 1.02, 0.5 right";
  EXPECT_THAT(checks(lint(p)), HasSubstr("key: the key reaches the edge of the canvas"));
}

TEST_F(Lint, FindsACurveOnTheTopBorder) {
  Plot p = plot_;
  p.curves[0].using_expr = "1:(10)";  // y = 10, the top of y = x
  p.extra = "set yrange [-0.5:10]";
  EXPECT_THAT(checks(lint(p)), HasSubstr("border:"));
  p.extra = "set yrange [-0.5:10.5]";
  EXPECT_EQ(checks(lint(p)), "");
}

TEST_F(Lint, FindsAnAxisSpanMostlyWithoutData) {
  Plot p = plot_;
  p.extra = "set xrange [0:20]";  // data to 10: half the span empty
  EXPECT_THAT(checks(lint(p)), HasSubstr("empty: x axis: 50 %"));
  p.extra = "set xrange [0:12]";  // 17 %: within kMaxEmptyFraction
  EXPECT_EQ(checks(lint(p)), "");
}

TEST_F(Lint, FindsAnAxisLabelWithoutAUnit) {
  Plot p = plot_;
  p.ylabel = "receptance magnitude |H|";
  EXPECT_THAT(checks(lint(p)), HasSubstr("unit: y label 'receptance magnitude |H|'"));
}

TEST(LintTerminals, TheBitmapIsTheVectorPictureAtOneAndAHalfTimesItsSize) {
  FigureData d;
  d.plots.resize(1);
  const CanvasSize c = canvas_size(d);
  const std::string svg = terminal("svg", c);
  const std::string png = terminal("png", c);
  EXPECT_THAT(svg, HasSubstr("size 720,480"));
  EXPECT_THAT(png, HasSubstr("size 1080,720"));
  // one font for both; cairo sizes it in points at 96 dpi: 1.5 x 0.75
  EXPECT_THAT(svg, HasSubstr("font 'Helvetica,11'"));
  EXPECT_THAT(png, HasSubstr("font 'Helvetica,11' fontscale 1.125 linewidth 1.5"));
  // a multiplot of four columns stays within the page's width of 1040 pixels
  d.plots.resize(8);
  d.rows = 2;
  d.cols = 4;
  EXPECT_LE(canvas_size(d).width, 1040);
}

TEST(ReportLint, EveryFigureOfTheReportPassesTheLintAndEveryChapterFitsTheWindow) {
  const std::string dir = test::temp_dir("report-lint-all") + "/report";
  const auto r = test::run_cli("report --lint --threads 2 --out " + dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr(", 0 lint findings,"));
  std::ifstream in(dir + "/report.json");
  std::ostringstream ss;
  ss << in.rdbuf();
  EXPECT_THAT(ss.str(), HasSubstr("\"lint_findings\": 0"));
  // and the page of every chapter, wide and narrow, in headless Chromium
  const std::string cmd = std::string(RINGTIRE_SOURCE_DIR) + "/tests/browser/check_report.sh " +
                          dir + " " + dir + "/screenshot.png > " + dir + "/check.log 2>&1";
  std::ifstream log_in;
  const int rc = std::system(cmd.c_str());
  log_in.open(dir + "/check.log");
  std::ostringstream log;
  log << log_in.rdbuf();
  EXPECT_EQ(rc, 0) << log.str();
  EXPECT_THAT(log.str(), HasSubstr("7 chapters at 1280 and 420 px"));
}

TEST(ReportLint, IsRefusedWithoutPlots) {
  const auto r = test::run_cli("report --lint --no-plots --out " +
                               test::temp_dir("report-lint-no-plots") + "/r");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--lint needs the plots"));
}

}  // namespace
}  // namespace ringtire::report
