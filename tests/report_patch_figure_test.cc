// Fig. X.2 (a finite contact patch against the point contact) from the sweep engine: its sweep is
// the one `ringtire sweep` reruns, and its table columns equal the direct solver called by hand
// (point contact, the Bohm patch's Richardson value, a stiff patch of three cells).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <memory>
#include <numbers>
#include <string>

#include "reports/figure.h"
#include <ringtire/direct.h>

namespace ringtire::report {
namespace {

using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;
// The same models through the same functions on the same frequencies: round-off margin only
// (the figure's values are bitwise those of the direct calls on this machine).
constexpr double kTolSame = 1e-12;

const FigureSpec& figure_x2() {
  const FigureSpec* f = find_figure("X.2");
  EXPECT_NE(f, nullptr);
  return *f;
}

TEST(PatchFigure, TakesItsDataFromOneEngineSweepOfThePointContactAndThePatches) {
  const FigureSpec& f = figure_x2();
  ASSERT_EQ(f.engine_sweeps.size(), 1u);
  const sweeps::SweepSpec s = figure_sweep_spec(f, 0, {});
  int point = 0, patches = 0;
  for (const auto& q : s.quantities) {
    point += q.kind == "frf" && q.options.at("solver") == "direct";
    patches += q.kind == "frf_patch";
  }
  EXPECT_EQ(point, 1);
  EXPECT_EQ(patches, 5);  // Bohm on M and 2M, stiff patches of 9, 3, 1 cells
}

TEST(PatchFigure, ColumnsEqualTheDirectSolverCalledByHandAndTheChecksPass) {
  const FigureSpec& f = figure_x2();
  const FigureData d = compute_figure(f, {}, 2);
  const TireParams p = figure_params(f, {});
  const auto& rows = d.table.rows;
  ASSERT_EQ(rows.size(), 37u);
  DirectOptions o;
  o.grid = 360;
  o.damping = relative_damping(p);
  DirectWorkspace point(std::make_shared<const DirectModel>(p, o));
  ContactPatch bohm;  // +-5 deg, Bohm's tread radially and tangentially, tied
  bohm.phi_f_rad = -5.0 * (kPi / 180.0);
  bohm.phi_r_rad = 5.0 * (kPi / 180.0);
  bohm.k2 = bohm.kt = p.k2;
  PatchWorkspace coarse(std::make_shared<const DirectModel>(p, o, bohm));
  DirectOptions fine_o = o;
  fine_o.grid = 720;
  PatchWorkspace fine(std::make_shared<const DirectModel>(p, fine_o, bohm));
  const double h = 2.0 * kPi / 360;
  ContactPatch stiff;  // three cells, k2 R L = 1e10 N/m
  stiff.phi_f_rad = -1.5 * h;
  stiff.phi_r_rad = 1.5 * h;
  stiff.k2 = stiff.kt = 1e10 / (p.R * 3 * h);
  PatchWorkspace stiff3(std::make_shared<const DirectModel>(p, o, stiff));
  const auto near = [](double got, double ref) {
    return std::abs(got - ref) <= kTolSame * std::abs(ref);
  };
  for (std::size_t k : {std::size_t{0}, std::size_t{18}, std::size_t{36}}) {
    const auto& row = rows[k];
    const double w = row[d.table.col("omega_rad_s")];
    const DirectPoint pc = evaluate_point_contact(point, w);
    EXPECT_TRUE(near(row[d.table.col("point_Hb1_abs")], std::abs(pc.Hb1))) << w;
    EXPECT_TRUE(near(row[d.table.col("point_Ha1_abs")], std::abs(pc.Ha1))) << w;
    const cd Fz = (4.0 * evaluate_patch(fine, w).Fz - evaluate_patch(coarse, w).Fz) / 3.0;
    EXPECT_TRUE(near(row[d.table.col("bohm_Fz_re")], Fz.real())) << w;
    const PatchPoint s = evaluate_patch(stiff3, w);
    EXPECT_TRUE(near(row[d.table.col("stiff3_Fz_abs")], std::abs(s.Fz))) << w;
    EXPECT_TRUE(near(row[d.table.col("stiff3_Z_abs")], std::abs(s.Z))) << w;
  }
  const DataLookup none = [](const std::string&) -> const DataTable* { return nullptr; };
  for (const auto& c : f.checks) {
    const CheckResult r = c.run(d.table, none, p);
    EXPECT_TRUE(r.pass) << c.claim << ": " << r.detail;
  }
}

}  // namespace
}  // namespace ringtire::report
