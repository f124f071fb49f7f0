// The report section "Road input" (figures R.1..R.4, reports/figures_road.cc): it follows
// Chapter 7 and says that it extends the thesis, its figures reproduce the library's cleat and
// random-road functions called by hand, and each of its checks fails on data that break its claim.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "reports/checks.h"
#include "reports/report.h"
#include <ringtire/cleat.h>
#include <ringtire/params.h>
#include "tests/test_support.h"

namespace ringtire::report {
namespace {

// The same functions on the same grid: the figure's values are those of the direct calls.
constexpr double kTolSame = 1e-12;

const FigureSpec& figure(const std::string& id) {
  const FigureSpec* f = find_figure(id);
  EXPECT_NE(f, nullptr) << id;
  return *f;
}

TireParams bohm() {
  ParamSource s;
  s.preset = "bohm";
  return build_params(s);
}

CheckResult run_check(const FigureSpec& f, std::size_t k, const DataTable& t) {
  return f.checks.at(k).run(
      t, [](const std::string&) { return nullptr; }, bohm());
}

void scale_column(DataTable& t, const std::string& c, double factor) {
  const std::size_t j = t.col(c);
  for (auto& row : t.rows) row[j] *= factor;
}

TEST(RoadInputSection, ComesAfterChapter7AndSaysThatItExtendsTheThesis) {
  const std::string out = test::temp_dir("road-section") + "/r";
  const auto r = test::run_cli("report --no-plots --out " + out + " --only 7.1a,R.3,8.2");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  std::ifstream in(out + "/index.html");
  std::stringstream html;
  html << in.rdbuf();
  const std::string page = html.str();
  const auto ch7 = page.find("<section class=\"chapter\" id=\"chapter-7\">");
  const auto road = page.find("<section class=\"chapter\" id=\"chapter-" +
                              std::to_string(kRoadInputChapter) + "\">");
  const auto ch8 = page.find("<section class=\"chapter\" id=\"chapter-8\">");
  ASSERT_NE(road, std::string::npos);
  EXPECT_LT(ch7, road);
  EXPECT_LT(road, ch8);
  EXPECT_NE(page.find("Road input: the cleat test and random roads (Sections 7.3.2, 9.2)"),
            std::string::npos);
  EXPECT_NE(page.find("they do not reproduce figures of it"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(out + "/fig-R.3.csv"));
  EXPECT_FALSE(std::filesystem::exists(out + "/fig-R.3.sweep.toml"));  // no sweep behind it
}

TEST(RoadInputSection, ShowsTheCleatResponsesOfTheLibrary) {
  const FigureSpec& f = figure("R.1");
  const FigureData d = compute_figure(f, {}, 1);
  CleatSpec c;
  c.height_m = 0.01;
  c.length_m = 0.02;
  CleatOptions o;
  o.speed_m_s = 10.0;
  o.road_harmonics = 4.0;
  const CleatResponse r = cleat_point_contact(bohm(), RoadProfile::cleat(c), o);
  // the table's row at the distance 0.1 m is the record's sample at t_arrival + 0.1 m / v
  const auto x = d.table.column("x_m");
  const auto Fz = d.table.column("Fz_10_N");
  std::size_t row = 0;
  while (x[row] < 0.1 - 1e-9) ++row;
  std::size_t i = 0;
  while (10.0 * (r.t_s[i] - r.grid.t_arrival_s) < 0.1 - 1e-9) ++i;
  EXPECT_NEAR(Fz[row], r.Fz_N[i], kTolSame * checks::max_abs(r.Fz_N));
}

TEST(RoadInputSection, ShowsTheRoadForcePsdAndBandsOfTheLibrary) {
  const FigureData psd = compute_figure(figure("R.3"), {}, 1);
  const FigureData bands = compute_figure(figure("R.4"), {}, 1);
  CleatOptions o;
  o.speed_m_s = 20.0;
  IsoRoadSpec s;
  s.road_class = 'C';
  s.n_max_cycles_per_m = 5.0;
  const RoadForcePsd r = random_road_force_psd(bohm(), o, s, 40);
  ASSERT_EQ(psd.table.rows.size(), r.f_hz.size());
  const auto Fz = psd.table.column("Fz_C_psd");
  for (std::size_t i = 0; i < Fz.size(); ++i) {
    EXPECT_NEAR(Fz[i], r.Fz_N2_per_hz[i], kTolSame * r.Fz_N2_per_hz[i]);
  }
  const auto b = third_octave_rms(r);
  ASSERT_EQ(bands.table.rows.size(), b.size());
  EXPECT_NEAR(bands.table.column("Fx_C_N").at(3), b.at(3).Fx_rms_N, kTolSame * b.at(3).Fx_rms_N);
  EXPECT_NEAR(bands.table.column("Fz_C_total_N").at(0), r.Fz_rms_N, kTolSame * r.Fz_rms_N);
}

TEST(RoadInputChecks, FailWhenTheImpulseOrTheRestBeforeTheCleatIsBroken) {
  const FigureSpec& f = figure("R.1");
  const FigureData d = compute_figure(f, {}, 1);
  ASSERT_TRUE(run_check(f, 0, d.table).pass);
  ASSERT_TRUE(run_check(f, 1, d.table).pass);
  DataTable impulse = d.table;
  scale_column(impulse, "Fz_impulse_20_N_s", 1.001);  // 0.1 % off k h L / v
  EXPECT_FALSE(run_check(f, 0, impulse).pass);
  DataTable early = d.table;
  early.rows.at(0).at(early.col("Fx_5_N")) = 1.0;  // 1 N at -50 mm: a force before the road
  EXPECT_FALSE(run_check(f, 1, early).pass);
}

TEST(RoadInputChecks, FailWhenTheEnvelopedPeakOrItsOnsetIsWrong) {
  const FigureSpec& f = figure("R.2");
  // a hand-made record: the point contact responds at the contact point, the patch from its
  // front edge 60 mm ahead; a cleat of 20 mm on a patch of 120 mm
  DataTable t;
  t.columns = {"x_point_m",  "Fz_point_N", "Fx_point_N",        "road_m",        "x_patch_m",
               "Fz_patch_N", "Fx_patch_N", "road_patch_mean_m", "patch_ahead_m", "patch_behind_m"};
  for (int k = 0; k < 200; ++k) {
    const double x = -0.1 + 0.0025 * k;
    const double point = x >= 0.0 ? 1000.0 * std::exp(-10.0 * x) : 0.0;
    const double patch = x >= -0.06 ? 800.0 * std::exp(-10.0 * (x + 0.06)) : 0.0;
    t.add_row({x, point, 0.0, 0.0, x, patch, 0.0, 0.0, 0.06, 0.06});
  }
  EXPECT_TRUE(run_check(f, 0, t).pass) << run_check(f, 0, t).detail;
  EXPECT_TRUE(run_check(f, 1, t).pass) << run_check(f, 1, t).detail;
  DataTable higher = t;
  scale_column(higher, "Fz_patch_N", 1.5);  // 1200 N enveloped against 1000 N point
  EXPECT_FALSE(run_check(f, 0, higher).pass);
  DataTable late = t;  // the patch responding only when the cleat reaches the contact point
  const std::size_t j = late.col("Fz_patch_N");
  for (auto& row : late.rows) row[j] = row[late.col("Fz_point_N")];
  EXPECT_FALSE(run_check(f, 1, late).pass);
}

TEST(RoadInputChecks, FailWhenTheClassesAreNotTwoApartOrABandIsLost) {
  const FigureSpec& psd_f = figure("R.3");
  const FigureSpec& bands_f = figure("R.4");
  const FigureData psd = compute_figure(psd_f, {}, 1);
  const FigureData bands = compute_figure(bands_f, {}, 1);
  for (std::size_t k = 0; k < psd_f.checks.size(); ++k) {
    EXPECT_TRUE(run_check(psd_f, k, psd.table).pass) << run_check(psd_f, k, psd.table).detail;
  }
  for (std::size_t k = 0; k < bands_f.checks.size(); ++k) {
    EXPECT_TRUE(run_check(bands_f, k, bands.table).pass);
  }
  DataTable c_off = psd.table;
  scale_column(c_off, "Fz_C_psd", 1.0001);  // an RMS ratio of 2.0001
  EXPECT_FALSE(run_check(psd_f, 0, c_off).pass);
  DataTable soft = psd.table;
  scale_column(soft, "Fz_B_psd", 0.99);  // a static stiffness 0.5 % low
  EXPECT_FALSE(run_check(psd_f, 1, soft).pass);
  DataTable lost = bands.table;
  lost.rows.erase(lost.rows.begin() + 3);  // a band missing from the sum
  EXPECT_FALSE(run_check(bands_f, 0, lost).pass);
  DataTable ratio = bands.table;
  ratio.rows.at(5).at(ratio.col("Fx_C_N")) *= 1.001;
  EXPECT_FALSE(run_check(bands_f, 1, ratio).pass);
}

}  // namespace
}  // namespace ringtire::report
