// The transfer-function figures (Figs. 6.2, 6.3, 7.1, 7.2) and Fig. 8.2 take their data from the
// sweep engine: their specs, the light-damping companions, the Case II determinant of Fig. 7.2b
// against an independent evaluation, a Case II check that fails on wrong data, and the estimated
// stiffnesses in the spec of Fig. 8.2.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "reports/figure.h"
#include "reports/report.h"
#include "reports/tables.h"
#include "reports/thesis_tables.h"
#include <ringtire/synthesis.h>
#include <ringtire/transfer.h>

namespace ringtire::report {
namespace {

const std::vector<std::string> kFrfFigures = {"6.2a", "6.2b", "6.3a", "6.3b", "7.1a", "7.1b",
                                              "7.1c", "7.2a", "7.2b", "7.2c"};

const FigureSpec& figure(const std::string& id) {
  const FigureSpec* f = find_figure(id);
  EXPECT_NE(f, nullptr) << id;
  return *f;
}

TEST(FrfFigures, AreTwoFrfSweepsOnTheThesisGrid) {
  for (const auto& id : kFrfFigures) {
    const FigureSpec& f = figure(id);
    ASSERT_EQ(f.engine_sweeps.size(), 2u) << id;
    for (std::size_t k = 0; k < 2; ++k) {
      const sweeps::SweepSpec s = figure_sweep_spec(f, k, {});
      ASSERT_EQ(s.quantities.size(), 1u);
      EXPECT_EQ(s.quantities[0].kind, "frf") << id;
      ASSERT_EQ(s.frequencies_rad_s.size(), 500u) << id;
      EXPECT_EQ(s.frequencies_rad_s.front(), 1.0);
      EXPECT_EQ(s.frequencies_rad_s.back(), 3000.0);
      EXPECT_EQ(s.model.Omega_rad_s, id[0] == '6' ? (id[2] == '3' ? 100.0 : 0.0)
                                                  : (id[2] == '2' ? 100.0 : 0.0))
          << id;
    }
  }
}

TEST(FrfFigures, KeepTheLightCompanionLightWhenLambdaIsOverridden) {
  // --set lambda=0.03 changes the plotted series; the companion on which the resonance checks
  // run stays at lambda = 0.002 (an axis of one value, which the override does not reach).
  const FigureSpec& f = figure("7.2b");
  const sweeps::SweepSpec main = figure_sweep_spec(f, 0, {{"lambda", 0.03}});
  const sweeps::SweepSpec light = figure_sweep_spec(f, 1, {{"lambda", 0.03}});
  EXPECT_EQ(main.base.lambda, 0.03);
  EXPECT_TRUE(main.axes.empty());
  ASSERT_EQ(light.axes.size(), 1u);
  EXPECT_EQ(light.axes[0].param, "lambda");
  EXPECT_EQ(light.axes[0].values, std::vector<double>{0.002});
}

// The figure's values and the references are the same double-precision arithmetic on the same
// n-series, combined in another order (a 4x4 LU instead of the 2x2 blocks): rounding only.
constexpr double kTolSameSeries = 1e-9;

TEST(Fig72b, PlotsTheCaseTwoDeterminantOfTheFreeSystem) {
  const FigureData d = compute_figure(figure("7.2b"), {}, 2);
  const DataTable& t = d.table;
  ASSERT_TRUE(t.has("det_alpha_light_abs"));
  ASSERT_TRUE(t.has("Hb1_abs"));
  // Schur complement: alpha44 alpha55 - alpha45 alpha54 = det H(v,w,x,z) / (H11 H22 - H12 H21)
  TireParams light = preset("bohm");
  light.lambda = 0.002;
  FrfOptions o;
  o.Omega_rad_s = 100.0;
  const FrfModel ml(light, o), m(preset("bohm"), o);
  FrfWorkspace wsl(ml), ws(m);
  for (const std::size_t row : {10u, 150u, 333u, 499u}) {
    const double w = t.rows[row][t.col("omega_rad_s")];
    TransferMatrix T;
    evaluate_transfer(ml, wsl, w, T);
    const int idx[4] = {0, 1, 3, 4};
    Eigen::Matrix4cd H4;
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) H4(i, j) = T.T(idx[i], idx[j]);
    }
    const double ref = std::abs(H4.determinant() / (T.T(0, 0) * T.T(1, 1) - T.T(0, 1) * T.T(1, 0)));
    EXPECT_NEAR(t.rows[row][t.col("det_alpha_light_abs")], ref, kTolSameSeries * ref) << w;
    // Hb1 at the thesis's damping against the generic synthesis (Eq. 7.13 solved by LU)
    evaluate_transfer(m, ws, w, T);
    const double hb1 = std::abs(case_functions_generic(T.T).Hb1);
    EXPECT_NEAR(t.rows[row][t.col("Hb1_abs")], hb1, kTolSameSeries * hb1) << w;
  }
  // the determinant is drawn, on the right-hand axis
  bool drawn = false;
  for (const auto& c : d.plots.at(0).curves) {
    drawn = drawn || (c.y2 && c.using_expr.find("det_alpha_light_abs") != std::string::npos);
  }
  EXPECT_TRUE(drawn);
}

const Check& case2_check() {
  for (const auto& c : figure("7.2b").checks) {
    if (c.claim.find("Case II") != std::string::npos) return c;
  }
  ADD_FAILURE() << "Fig. 7.2b has no Case II check";
  return figure("7.2b").checks.at(0);
}

TEST(Fig72b, CaseTwoCheckPassesOnTheDataAndFailsWhenTheZerosMove) {
  const Check& check = case2_check();
  const DataLookup none = [](const std::string&) -> const DataTable* { return nullptr; };
  const TireParams p = preset("bohm");
  DataTable t = compute_figure(figure("7.2b"), {}, 2).table;
  const CheckResult ok = check.run(t, none, p);
  EXPECT_TRUE(ok.pass) << ok.detail;
  // The determinant series moved by 4 grid steps (about 6.6 %, beyond the 3 % of the check):
  // its minima no longer sit at the resonances, and the check must say so.
  const std::size_t c = t.col("det_alpha_light_abs");
  std::vector<double> moved(t.rows.size());
  for (std::size_t r = 0; r < t.rows.size(); ++r) moved[r] = t.rows[std::min(r + 4, t.rows.size() - 1)][c];
  for (std::size_t r = 0; r < t.rows.size(); ++r) t.rows[r][c] = moved[r];
  const CheckResult bad = check.run(t, none, p);
  EXPECT_FALSE(bad.pass) << bad.detail;
}

TEST(FrfFigures, GiveTheSameDataForOneAndTwoThreads) {
  for (const char* id : {"7.2b", "8.2"}) {
    const FigureData a = compute_figure(figure(id), {}, 1);
    const FigureData b = compute_figure(figure(id), {}, 2);
    EXPECT_EQ(to_csv(a.table, {}), to_csv(b.table, {})) << id;
  }
}

// Eq. (8.3) is solved for the three stiffnesses from three frequencies: the model reproduces
// n = 0, 5, 6 of Table 8.1 to the solver's accuracy (Fig. 8.2 prints 12 digits).
constexpr double kTolEstimatedOrders = 1e-6;  // relative

TEST(Fig82, RunsTheEstimatedTireWrittenIntoItsSpec) {
  const FigureSpec& f = figure("8.2");
  ASSERT_EQ(f.engine_sweeps.size(), 1u);
  const sweeps::SweepSpec s = figure_sweep_spec(f, 0, {});
  const TireParams est = pirelli_estimated("pirelli-heavy", {});
  // the spec's text carries the estimate exactly, so `ringtire sweep` on it reruns the figure
  EXPECT_EQ(s.base.EI, est.EI);
  EXPECT_EQ(s.base.kw, est.kw);
  EXPECT_EQ(s.base.kv, est.kv);
  EXPECT_EQ(s.base.m, preset("pirelli-heavy").m);
  const DataTable t = compute_figure(f, {}, 1).table;
  ASSERT_EQ(t.rows.size(), thesis::table_8_1().size());
  for (const auto& row : t.rows) {
    const int n = static_cast<int>(row[t.col("n")]);
    if (n != 0 && n != 5 && n != 6) continue;
    const double measured = row[t.col("measured_hz")];
    EXPECT_NEAR(row[t.col("calculated_hz")], measured, kTolEstimatedOrders * measured) << n;
  }
}

}  // namespace
}  // namespace ringtire::report
