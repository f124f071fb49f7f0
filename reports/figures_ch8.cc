// Chapter 8 figures: the Pirelli P4 175/70R13 tire with the stiffnesses estimated from Table 8.1
// (Section 8.2.3). In-extensible ring, fixed wheel, Omega = 0, follower pressure term. Fig. 8.2 is
// a natural_frequencies sweep of the engine, Fig. 8.3 (mode shapes) mode_shape sweeps
// (reports/mode_shapes.h); both carry the estimate in their spec's base.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "reports/checks.h"
#include "reports/figure.h"
#include "reports/mode_shapes.h"
#include "reports/tables.h"
#include "reports/thesis_tables.h"
#include <ringtire/sweep/memory.h>

namespace ringtire::report {
namespace {

using checks::num;

ModeOptions fixed_inextensible() {
  ModeOptions o;
  o.ring = RingType::inextensible;
  o.wheel = WheelType::fixed;
  return o;
}

std::vector<std::pair<std::string, std::string>> ch8_settings() {
  return {{"ring", "in-extensible"},
          {"wheel", "fixed"},
          {"pressure term", "follower"},
          {"Omega", "0 rad/s"},
          {"stiffnesses", "EI, kw, kv estimated from Table 8.1 (n = 0, 5, 6), Eq. (8.3)"}};
}

// prefix + n (appending, which also avoids a false -Wrestrict of GCC 12 on operator+)
std::string with_number(const char* prefix, int n) {
  std::string s(prefix);
  s += std::to_string(n);
  return s;
}

// Fig. 8.2: the fixed-wheel natural frequencies n = 0..6 of Table 8.1's orders, for the Pirelli
// tire with the estimated stiffnesses p.EI, p.kw, p.kv (Section 8.2.3, Eq. 8.3), unrounded.
sweeps::SweepSpec fig_8_2_sweep(const TireParams& p) {
  std::vector<int> orders;
  for (const auto& row : thesis::table_8_1()) orders.push_back(row.n);
  ParamSource base;
  base.preset = "pirelli-heavy";
  base.overrides = {{"EI", p.EI}, {"kw", p.kw}, {"kv", p.kv}};
  sweeps::SweepSpec s = sweeps::make_sweep_spec("Fig. 8.2", base);
  s.title =
      "Fig. 8.2: natural frequencies of the Pirelli P4 175/70R13 tire with a fixed wheel, "
      "in-extensible ring, Omega = 0, with EI, kw, kv estimated from the measured "
      "fixed-wheel frequencies n = 0, 5, 6 of Table 8.1 (Section 8.2.3), unrounded";
  s.model.ring = RingType::inextensible;
  s.model.wheel = WheelType::fixed;
  s.model.pressure = PressureTerm::follower;
  s.model.Omega_rad_s = 0.0;
  sweeps::add_quantity(s, "natural_frequencies", "",
                       {{"n", orders}, {"set", "low"}, {"branch", "forward"}});
  sweeps::finish_sweep_spec(s);
  return s;
}

// ---- Fig. 8.2 -----------------------------------------------------------------------------------

void add_fig_8_2(std::vector<FigureSpec>& out) {
  FigureSpec f;
  f.id = "8.2";
  f.chapter = 8;
  f.preset = "pirelli-heavy";
  f.caption =
      "The comparison of theoretical and experimental natural frequencies of the "
      "Pirelli tire with a fixed wheel";
  f.settings = ch8_settings();
  // The estimate is computed once, here, and written into the spec, so the spec file beside the
  // figure reruns it exactly with `ringtire sweep` (docs/report.md, "Chapter 8").
  f.engine_sweeps = {fig_8_2_sweep(pirelli_estimated("pirelli-heavy", {}))};
  f.from_sweeps = [](const std::vector<sweeps::SweepResult>& r, const TireParams&) {
    const sweeps::ResultDataset& w = r.at(0).dataset("natural_frequencies");
    FigureData d;
    d.table.columns = {"n", "measured_hz", "calculated_hz"};
    for (const auto& row : thesis::table_8_1()) {
      const double omega =
          w.at(0, w.column(sweeps::RootKey{row.n, FrequencySet::low, Branch::forward}));
      d.table.add_row(
          {static_cast<double>(row.n), row.fixed_hz, std::abs(omega) / (2 * std::numbers::pi)});
    }
    Plot plot;
    plot.xlabel = "order n [-]";
    plot.ylabel = "natural frequency f_n [Hz]";
    plot.extra = "set xrange [-0.5:6.5]\nset xtics 1";
    plot.curves.push_back(
        {"1:(column('calculated_hz'))", "calculated (model)", 1, false, false, false, ""});
    plot.curves.push_back(
        {"1:(column('measured_hz'))", "measured (Table 8.1)", 2, false, false, true, ""});
    d.plots.push_back(plot);
    return d;
  };
  f.checks.push_back(
      {"theory and experiment agree within a few percent",
       [](const DataTable& t, const DataLookup&, const TireParams&) {
         // "A few percent": every order within 3 % (Table 8.4's largest error is 2.02 %).
         constexpr double kFewPercent = 3.0;
         const auto m = t.column("measured_hz");
         const auto c = t.column("calculated_hz");
         double worst = 0.0;
         for (std::size_t i = 0; i < m.size(); ++i) {
           worst = std::max(worst, 100.0 * std::abs(c[i] - m[i]) / m[i]);
         }
         return CheckResult{worst < kFewPercent, "largest deviation " + num(worst) + " %"};
       }});
  out.push_back(std::move(f));
}

// ---- Fig. 8.3 -----------------------------------------------------------------------------------

void add_fig_8_3(std::vector<FigureSpec>& out) {
  FigureSpec f;
  f.id = "8.3";
  f.chapter = 8;
  f.preset = "pirelli-heavy";
  f.caption = "The measured mode shapes of the Pirelli tire with a fixed wheel";
  f.panel =
      "the thesis prints no numbers for the measured shapes: shown are the model's mode "
      "shapes of the Pirelli tire, n = 0..6";
  f.settings = ch8_settings();
  std::vector<ShapeRequest> req;
  for (int n = 0; n <= 6; ++n) {
    req.push_back(
        {n, FrequencySet::low, Branch::forward, with_number("n", n), with_number("n = ", n)});
  }
  // The same tire as Fig. 8.2: the estimate, unrounded, in the spec's [base.set].
  const TireParams est = pirelli_estimated("pirelli-heavy", {});
  f.engine_sweeps = {mode_shape_sweep("pirelli-heavy",
                                      {{"EI", est.EI}, {"kw", est.kw}, {"kv", est.kv}},
                                      fixed_inextensible(), 0.0, req, 181)};
  f.from_sweeps = [req](const std::vector<sweeps::SweepResult>& r, const TireParams&) {
    FigureData d = mode_shape_data(r.at(0), req, 2, 4);
    d.notes.push_back(
        "Model mode shapes, not measurements: the thesis shows the measured "
        "shapes only as pictures.");
    return d;
  };
  f.checks.push_back({"the shape of order n = 1..6 has n waves",
                      [](const DataTable& t, const DataLookup&, const TireParams&) {
                        constexpr double kZero = 1e-9;
                        bool ok = true;
                        std::string detail = "sign changes of w:";
                        for (int n = 1; n <= 6; ++n) {
                          const int c =
                              checks::periodic_sign_changes(t.column(with_number("w_n", n)), kZero);
                          ok = ok && c == 2 * n;
                          detail += ' ';
                          detail += std::to_string(c);
                        }
                        return CheckResult{ok, detail + " (expected 2n)"};
                      }});
  out.push_back(std::move(f));
}

}  // namespace

void add_chapter8_figures(std::vector<FigureSpec>& out) {
  add_fig_8_2(out);
  add_fig_8_3(out);
}

}  // namespace ringtire::report
