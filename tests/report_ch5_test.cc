// The Chapter 5 figures take their data from the sweep engine: every computed figure of the
// chapter declares engine sweeps that parse and build as `ringtire sweep` specs, and the figure
// tables equal solver/include/ringtire/contact.h called directly (a second path to the same numbers).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "reports/figure.h"
#include <ringtire/contact.h>
#include <ringtire/sweep/quantity.h>

namespace ringtire::report {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

const FigureSpec& figure(const std::string& id) {
  const FigureSpec* f = find_figure(id);
  if (f == nullptr) throw std::runtime_error("no figure " + id);
  return *f;
}

TEST(Chapter5Figures, TakeTheirDataFromEngineSweepsThatRingtireSweepAccepts) {
  int computed = 0;
  for (const auto& f : figure_registry()) {
    if (f.chapter != 5 || !f.pending.empty()) continue;
    ++computed;
    ASSERT_FALSE(f.engine_sweeps.empty()) << f.id;
    for (std::size_t k = 0; k < f.engine_sweeps.size(); ++k) {
      const sweeps::SweepSpec s = figure_sweep_spec(f, k, {});
      EXPECT_FALSE(sweeps::build_quantities(s).empty()) << f.id << " sweep " << k;
    }
  }
  EXPECT_EQ(computed, 13);  // 5.3, 5.5a-b, 5.6a-b, 5.8a-b, 5.9a-c, 5.10, 5.11, 5.12
}

TEST(Chapter5Figures, PressureOfFig59EqualsTheContactSolverCalledDirectly) {
  const FigureData d = compute_figure(figure("5.9b"), {}, 2);
  TireParams p = preset("bohm");
  p.lambda = 0.10;  // panel (b)
  ContactOptions o;
  o.n_modes = 100;
  o.Omega_rad_s = 200.0;
  const ContactSolution s = solve_contact_deflection(p, o, 0.02);
  ASSERT_EQ(s.status, ContactStatus::converged);
  const auto phi = d.table.column("phi_deg");
  const auto q = d.table.column("q_Omega200_N_per_m");
  ASSERT_EQ(phi.size(), 301u);
  EXPECT_EQ(phi.front(), -18.0);
  EXPECT_EQ(phi.back(), 18.0);
  for (std::size_t i = 0; i < phi.size(); ++i) {
    EXPECT_EQ(q[i], contact_pressure_N_per_m(s, phi[i] / kDeg)) << "phi = " << phi[i] << " deg";
  }
  // the undamped series comes from the second sweep: symmetric at any speed
  const auto qu = d.table.column("q_undamped_Omega200_N_per_m");
  constexpr double kTolSymmetric = 1e-9;  // relative to max q; iteration tolerance 1e-10
  double qmax = 0.0;
  for (double v : qu) qmax = std::max(qmax, v);
  for (std::size_t i = 0; i < qu.size(); ++i) {
    EXPECT_NEAR(qu[i], qu[qu.size() - 1 - i], kTolSymmetric * qmax);
  }
}

TEST(Chapter5Figures, AnglesOfFig510EqualTheContactSolverCalledDirectly) {
  const FigureData d = compute_figure(figure("5.10"), {}, 2);
  const auto omega = d.table.column("Omega_rad_s");
  ASSERT_EQ(omega.size(), 11u);
  EXPECT_EQ(omega.back(), 200.0);
  TireParams p = preset("bohm");
  p.lambda = 0.15;
  ContactOptions o;
  o.n_modes = 60;
  o.Omega_rad_s = 200.0;
  const ContactSolution s = solve_contact_deflection(p, o, 0.02);
  EXPECT_EQ(d.table.column("phi_f_lambda0.15_deg").back(), s.phi_f_rad * kDeg);
  EXPECT_EQ(d.table.column("phi_r_lambda0.15_deg").back(), s.phi_r_rad * kDeg);
}

TEST(Chapter5Figures, ReportSetOverridesReachTheEngineSweepsButNotTheCaptionsLambda) {
  const sweeps::SweepSpec s = figure_sweep_spec(figure("5.11"), 0, {{"k2", 7e7}, {"lambda", 0.3}});
  EXPECT_EQ(s.base.k2, 7e7);
  // lambda = 0.10 of the caption is a one-value axis: it wins over --set, as the panel values
  // of Fig. 5.9 do
  ASSERT_EQ(s.axes.size(), 1u);
  EXPECT_EQ(s.axes[0].param, "lambda");
  EXPECT_EQ(s.axes[0].values, std::vector<double>{0.1});
  const auto r = sweeps::run_in_memory(s, 1);
  EXPECT_EQ(r.axis(0, r.axis_index("lambda")), 0.1);
}

TEST(Chapter5Figures, APatchWiderThanTheSpecsGridFailsTheFigureInsteadOfCuttingIt) {
  // a tread 100 times softer: the patch at d0 = 20 mm is wider than the grid of +-18 deg
  std::string message;
  try {
    compute_figure(figure("5.9a"), {{"k2", 5e5}}, 2);
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("reaches the end of the spec's angle grid"), std::string::npos) << message;
}

}  // namespace
}  // namespace ringtire::report
