// Chapter 5 figures: rolling contact with a flat road. Every figure takes its data from the sweep
// engine (the quantities contact, contact_profile and contact_amplitudes of
// sweeps/quantity_contact.cc, docs/sweeps.md); the specs built below are written beside each figure
// as fig-ID.sweep.toml. Table 3.1 tire with the tread defaults k2 = 5e7 N/m^2, tau = 0.01 m
// (docs/contact.md explains the choice; the thesis prints none), Fig. 5.8 with the preset
// fig-5-8. Angles are plotted in degrees, negative towards the front of the patch.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "reports/checks.h"
#include "reports/figure.h"

namespace ringtire::report {
namespace {

using checks::num;
constexpr double kDeg = 180.0 / std::numbers::pi;

std::vector<std::pair<std::string, std::string>> contact_settings(
    const std::string& extra, const std::string& preset_name = "bohm") {
  const TireParams p = preset(preset_name);
  return {{"wheel", "centre fixed, rotating at Ω (Section 5.2)"},
          {"tread", "k2 and tau of the preset (" + preset_name + ": k2 = " + num(p.k2) +
                        " N/m^2, tau = " + num(p.tau) + " m)"},
          {"pressure term", "follower"},
          {"conditions", extra}};
}

/// A contact sweep of the figures: base `preset`, follower pressure term, speed Omega unless an
/// axis sets it (the contact quantities hold the wheel centre fixed, Section 5.2).
sweeps::SweepSpec contact_sweep(const std::string& title, const std::string& preset,
                                double Omega_rad_s) {
  ParamSource base;
  base.preset = preset;
  sweeps::SweepSpec s = sweeps::make_sweep_spec("contact figure", base);
  s.title = title;
  s.model.Omega_rad_s = Omega_rad_s;
  return s;
}

/// The dataset of a result, failing the figure (with the dataset and point) where the engine
/// reported a numeric failure.
const sweeps::ResultDataset& checked(const sweeps::SweepResult& r, const std::string& name) {
  const sweeps::ResultDataset& d = r.dataset(name);
  for (std::size_t p = 0; p < d.status.size(); ++p) {
    if (d.status[p] != 0) {
      throw std::runtime_error("sweep dataset " + name + ", point " + std::to_string(p) + ": " +
                               sweeps::to_string(static_cast<sweeps::Status>(d.status[p])));
    }
  }
  return d;
}

Plot profile_plot(const std::string& ylabel) {
  Plot p;
  p.xlabel = "angle φ [deg] (front < 0 < rear)";
  p.ylabel = ylabel;
  // pressure profiles peak near the front edge: the key goes below them, inside the patch
  p.extra = "";
  return p;
}

/// The angle range of a profile [deg]; none: the union of the patches widened by 1 deg.
struct AngleRange {
  double from_deg;
  double to_deg;
};

/// A contact_profile quantity of one deflection on `points` angles.
void add_profile(sweeps::SweepSpec& s, double d0, const std::vector<int>& modes, int points,
                 std::optional<AngleRange> range) {
  std::vector<std::pair<std::string, sweeps::OptionValue>> o = {
      {"d0", d0}, {"modes", modes}, {"points", points}};
  if (range) {
    o.emplace_back("from", range->from_deg);
    o.emplace_back("to", range->to_deg);
  } else {
    o.emplace_back("span", "patch");
    o.emplace_back("margin", 1.0);
  }
  sweeps::add_quantity(s, "contact_profile", "", o);
}

/// Figs. 5.11 and 5.12: d0 = 2.5, 5.0, ..., 40 mm (each the double nearest to the decimal, as
/// the spec file states it) [m].
std::vector<double> deflections_m() {
  std::vector<double> v;
  for (int k = 1; k <= 16; ++k) v.push_back(25.0 * k / 1e4);
  return v;
}

// ---- Figs. 5.5 / 5.6: convergence in N --------------------------------------------------------

const int kOrders[] = {10, 20, 30, 50};
// Reference solution for the convergence checks: at N = 120 the errors are about 1e-5 (w) and
// 1e-4 (q) (docs/contact.md), far below those of N <= 50 that the checks compare.
constexpr int kReferenceN = 120;
constexpr int kConvergencePoints = 361;

sweeps::SweepSpec convergence_sweep(double d0, bool pressure) {
  std::vector<int> modes(std::begin(kOrders), std::end(kOrders));
  modes.push_back(kReferenceN);
  sweeps::SweepSpec s =
      contact_sweep("Fig. " + std::string(pressure ? "5.6" : "5.5") +
                        ": convergence of the contact solution in the number of modes N",
                    "bohm", 100.0);
  // w around the whole ring; q over the widest patch of all N plus a margin of 1 deg
  add_profile(s, d0, modes, kConvergencePoints,
              pressure ? std::nullopt : std::optional(AngleRange{-180.0, 180.0}));
  sweeps::finish_sweep_spec(s);
  return s;
}

FigureData convergence_data(const sweeps::SweepResult& r, bool pressure) {
  const auto& phi = checked(r, "phi");
  const auto& y = checked(r, pressure ? "q" : "w");
  FigureData d;
  d.table.columns = {"phi_deg"};
  for (int N : kOrders) {
    d.table.columns.push_back((pressure ? "q_N" : "w_N") + std::to_string(N) +
                              (pressure ? "_N_per_m" : "_m"));
  }
  d.table.columns.push_back(pressure ? "q_ref_N_per_m" : "w_ref_m");
  const std::size_t orders = std::size(kOrders) + 1;
  for (std::size_t i = 0; i < kConvergencePoints; ++i) {
    std::vector<double> row = {phi.at(0, i)};
    for (std::size_t k = 0; k < orders; ++k) row.push_back(y.at(0, k * kConvergencePoints + i));
    d.table.add_row(std::move(row));
  }
  // w in mm, as the thesis plots it (the data stay in m); a lower panel shows each N's difference
  // from the reference, which the upper one cannot (the curves of N >= 20 coincide there)
  const std::string scale = pressure ? "" : "1e3*";
  Plot plot = profile_plot(pressure ? "contact pressure q [N/m]" : "radial displacement w [mm]");
  plot.xlabel = "";
  Plot diff = profile_plot(pressure ? "|q − q_{ref}| [N/m]" : "|w − w_{ref}| [mm]");
  diff.title = "difference from N = " + std::to_string(kReferenceN) + " (the report's own panel)";
  diff.logy = true;
  plot.extra += "\nset key maxcols 4\nset lmargin 11";
  diff.extra += "\nunset key\nset lmargin 11";
  const std::string ref = d.table.columns.back();
  int style = 1;
  for (int N : kOrders) {
    const std::string c = d.table.columns[static_cast<std::size_t>(style)];
    Curve curve;
    curve.using_expr = "1:(" + scale + "column('" + c + "'))";
    curve.title = "N = " + std::to_string(N);
    curve.style = style;
    plot.curves.push_back(curve);
    curve.using_expr = "1:(" + scale + "abs(column('" + c + "') - column('" + ref + "')))";
    diff.curves.push_back(curve);
    ++style;
  }
  // one abscissa for both cells (where q = 0 the lower one has no logarithm to plot)
  const auto phi_deg = d.table.column("phi_deg");
  const std::string xrange =
      "\nset xrange [" + num(phi_deg.front()) + ":" + num(phi_deg.back()) + "]";
  plot.extra += xrange;
  diff.extra += xrange;
  d.plots = {plot, diff};
  d.rows = 2;
  d.cols = 1;
  d.cell_height = 320;
  d.notes.push_back("Reference for the checks and the lower panel: N = " +
                    std::to_string(kReferenceN) + " (column " + d.table.columns.back() + ").");
  return d;
}

/// max |series(N) - reference| / max |reference| for the orders of kOrders.
std::vector<double> convergence_errors(const DataTable& t, const std::string& prefix,
                                       const std::string& unit, const std::string& ref) {
  const auto r = t.column(ref);
  const double scale = checks::max_abs(r);
  std::vector<double> e;
  for (int N : kOrders) {
    const auto v = t.column(prefix + std::to_string(N) + unit);
    double m = 0.0;
    for (std::size_t i = 0; i < v.size(); ++i) m = std::max(m, std::abs(v[i] - r[i]));
    e.push_back(m / scale);
  }
  return e;
}

std::string list(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : ", ") + num(x);
  return s;
}

// ---- pressure-shape measures ---------------------------------------------------------------------

/// Central dip (q_max - q(0)) / q_max of a pressure column over phi_deg.
double central_dip(const DataTable& t, const std::string& c) {
  const auto phi = t.column("phi_deg");
  const auto q = t.column(c);
  double qmax = 0.0, q0 = 0.0, best = 1e300;
  for (std::size_t i = 0; i < q.size(); ++i) {
    qmax = std::max(qmax, q[i]);
    if (std::abs(phi[i]) < best) {
      best = std::abs(phi[i]);
      q0 = q[i];
    }
  }
  return (qmax - q0) / qmax;
}

/// Pressure centroid sum(phi q) / sum(q) [deg] (negative: towards the front).
double centroid_deg(const DataTable& t, const std::string& c) {
  const auto phi = t.column("phi_deg");
  const auto q = t.column(c);
  double a = 0.0, b = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    a += phi[i] * q[i];
    b += q[i];
  }
  return a / b;
}

/// max |q(phi) - q(-phi)| / max q (the grid is symmetric about 0).
double asymmetry(const DataTable& t, const std::string& c) {
  const auto q = t.column(c);
  double m = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) m = std::max(m, std::abs(q[i] - q[q.size() - 1 - i]));
  return m / checks::max_abs(q);
}

/// Pressure profiles of several sweep points on one grid: the phi_deg column of the first and a q
/// column per (result, point) in order.
constexpr int kPressurePoints = 301;

DataTable pressure_table(const std::vector<sweeps::SweepResult>& results,
                         const std::vector<std::string>& names) {
  DataTable t;
  t.columns = {"phi_deg"};
  for (const auto& n : names) t.columns.push_back(n);
  const auto& phi = checked(results.front(), "phi");
  for (std::size_t i = 0; i < kPressurePoints; ++i) {
    std::vector<double> row = {phi.at(0, i)};
    for (const auto& r : results) {
      const auto& q = checked(r, "q");
      for (std::size_t p = 0; p < r.points; ++p) row.push_back(q.at(p, i));
    }
    if (row.size() != t.columns.size()) throw std::logic_error("pressure_table: column count");
    // The grid is fixed in the spec: a patch wider than it (e.g. under --set) would be cut off.
    if (i == 0 || i + 1 == kPressurePoints) {
      for (std::size_t c = 1; c < row.size(); ++c) {
        if (row[c] != 0.0) {
          throw std::runtime_error(t.columns[c] + ": the contact patch reaches the end of the "
                                   "spec's angle grid, phi = " + num(row[0]) + " deg; widen it");
        }
      }
    }
    t.add_row(std::move(row));
  }
  return t;
}

// Fig. 5.3
void add_fig_5_3(std::vector<FigureSpec>& out) {
  FigureSpec f;
  f.id = "5.3";
  f.chapter = 5;
  f.caption = "Amplitude-mode number relation";
  f.settings = contact_settings("Ω = 100 rad/s, unit concentrated radial load, N = 60");
  sweeps::SweepSpec s =
      contact_sweep("Fig. 5.3: amplitudes |A_n| of the response to a unit concentrated radial load",
                    "bohm", 100.0);
  sweeps::add_quantity(s, "contact_amplitudes", "", {{"modes", 60}});
  sweeps::finish_sweep_spec(s);
  f.engine_sweeps = {s};
  f.from_sweeps = [](const std::vector<sweeps::SweepResult>& r, const TireParams&) {
    const auto& a = checked(r.at(0), "A_abs");
    FigureData d;
    d.table.columns = {"n", "A_abs_m2_per_N"};
    for (std::size_t n = 1; n < a.entries; ++n) d.table.add_row({double(n), a.at(0, n)});
    Plot plot;
    plot.xlabel = "mode number n [-]";
    plot.ylabel = "|A_n| per unit load [m^2/N]";
    plot.logy = true;
    // one order of room on either side: the markers at n = 1 and the last n stay clear of the
    // frame
    plot.extra = "unset key\nset xrange [0:" + std::to_string(a.entries) + "]";
    plot.curves.push_back({"1:(column('A_abs_m2_per_N'))", "|A_n|", 1, false, false, true, ""});
    d.plots.push_back(plot);
    return d;
  };
  f.checks.push_back({"A_n decreases very quickly with n",
                      [](const DataTable& t, const DataLookup&, const TireParams&) {
                        // "very quickly": faster than n^-3 beyond n = 10, and by more than
                        // three decades from n = 1 to n = 30
                        const auto n = t.column("n");
                        const auto a = t.column("A_abs_m2_per_N");
                        const double slope = checks::loglog_slope(n, a, 9, 39);
                        const double drop = a[29] / a[0];
                        return CheckResult{slope < -3.0 && drop < 1e-3,
                                           "d log|A_n| / d log n over n = 10..40: " + num(slope) +
                                               "; |A_30| / |A_1| = " + num(drop)};
                      }});
  out.push_back(std::move(f));
}

// Figs. 5.5, 5.6
void add_fig_5_5_5_6(std::vector<FigureSpec>& out) {
  for (const bool pressure : {false, true}) {
    for (const double d0 : {0.015, 0.03}) {
      const bool a = d0 < 0.02;
      FigureSpec f;
      f.id = std::string(pressure ? "5.6" : "5.5") + (a ? "a" : "b");
      f.chapter = 5;
      f.caption = pressure ? "Convergence of the contact pressure distribution (Ω = 100 rad/s, "
                             "λ = 0.05)"
                           : "Convergence of the radial treadband displacement (Ω = 100 rad/s, "
                             "λ = 0.05)";
      f.panel = std::string(a ? "(a)" : "(b)") + " d0 = " + num(d0) + " m";
      f.settings = contact_settings("Ω = 100 rad/s, λ = 0.05, d0 = " + num(d0) +
                                    " m; N = 10, 20, 30, 50 and the reference N = " +
                                    std::to_string(kReferenceN));
      f.engine_sweeps = {convergence_sweep(d0, pressure)};
      f.from_sweeps = [pressure](const std::vector<sweeps::SweepResult>& r, const TireParams&) {
        return convergence_data(r.at(0), pressure);
      };
      if (!pressure) {
        f.checks.push_back(
            {"the displacement converges fast with N",
             [](const DataTable& t, const DataLookup&, const TireParams&) {
               // "fast": the error falls with every N and is below 1 % at N = 30
               const auto e = convergence_errors(t, "w_N", "_m", "w_ref_m");
               const bool ok = e[0] > e[1] && e[1] > e[2] && e[2] > e[3] && e[2] < 0.01;
               return CheckResult{ok, "max |w_N - w_ref| / max |w_ref| for N = 10, 20, 30, 50: " +
                                          list(e)};
             }});
      } else {
        const std::string wid = std::string("5.5") + (a ? "a" : "b");
        f.checks.push_back(
            {"the pressure converges slower than the displacement; 30 or more modes needed",
             [wid](const DataTable& t, const DataLookup& lookup, const TireParams&) {
               const DataTable* tw = lookup(wid);
               if (tw == nullptr) return CheckResult{false, "Fig. " + wid + " data missing"};
               const auto eq = convergence_errors(t, "q_N", "_N_per_m", "q_ref_N_per_m");
               const auto ew = convergence_errors(*tw, "w_N", "_m", "w_ref_m");
               bool slower = true;
               for (std::size_t i = 0; i < eq.size(); ++i) slower = slower && eq[i] > ew[i];
               // "needed": below N = 30 the pressure is off by more than 5 %, from 30 on less
               constexpr double kGood = 0.05;
               const bool needed = eq[0] > kGood && eq[1] > eq[2] && eq[2] < kGood;
               return CheckResult{slower && needed, "relative error of q for N = 10, 20, 30, 50: " +
                                                        list(eq) + "; of w: " + list(ew)};
             },
             {wid}});
      }
      out.push_back(std::move(f));
    }
  }
}

// Fig. 5.7
void add_fig_5_7(std::vector<FigureSpec>& out) {
  FigureSpec f;
  f.id = "5.7";
  f.chapter = 5;
  f.caption = "Comparison with measured contact pressure (Yamagishi)";
  f.pending =
      "the thesis compares with measurements and tire parameters of "
      "Yamagishi that it does not print, and the report does not invent them";
  f.pending_summary = "parameters not printed";
  out.push_back(std::move(f));
}

// Fig. 5.8
void add_fig_5_8(std::vector<FigureSpec>& out) {
  for (const double d0 : {0.04, 0.02}) {
    const bool a = d0 > 0.03;
    FigureSpec f;
    f.id = std::string("5.8") + (a ? "a" : "b");
    f.chapter = 5;
    f.preset = "fig-5-8";
    f.caption = "Pressure distribution patterns (R = 0.3 m, b = 0.14 m, τ = 0.014 m, kv = 0)";
    f.panel = std::string(a ? "(a)" : "(b)") + " d0 = " + num(d0) + " m";
    f.settings = contact_settings(
        "Ω = 0, d0 = " + num(d0) + " m, N = 80; p0 = 1.5, 2.0, 2.5 bar with kw = 4 p0", f.preset);
    f.swept = {"p0", "kw"};
    // A fixed symmetric grid that covers the widest patch of the three pressures with a margin
    // of about 1 deg (17.95 and 10.24 deg).
    const double half_deg = a ? 20.0 : 12.0;
    sweeps::SweepSpec s = contact_sweep(
        "Fig. 5.8: contact pressure for three inflation pressures, kw = 4 p0", "fig-5-8", 0.0);
    s.axes.push_back(sweeps::list_axis("p0", {1.5e5, 2.0e5, 2.5e5}));
    // docs/contact.md: the sidewall stiffness is mostly pneumatic
    s.axes.push_back(sweeps::coupled_axis("kw", "p0", 4.0));
    add_profile(s, d0, {80}, kPressurePoints, AngleRange{-half_deg, half_deg});
    sweeps::finish_sweep_spec(s);
    f.engine_sweeps = {s};
    f.from_sweeps = [](const std::vector<sweeps::SweepResult>& r, const TireParams&) {
      std::vector<std::string> names;
      const std::size_t p0_axis = r.at(0).axis_index("p0");
      for (std::size_t p = 0; p < r.at(0).points; ++p) {
        names.push_back("q_p0_" + num(r.at(0).axis(p, p0_axis) / 1e5) + "bar_N_per_m");
      }
      FigureData d;
      d.table = pressure_table(r, names);
      Plot plot = profile_plot("contact pressure q [N/m]");
      const char* titles[] = {"p_0 = 1.5 bar", "p_0 = 2.0 bar", "p_0 = 2.5 bar"};
      for (int i = 0; i < 3; ++i) {
        plot.curves.push_back({"1:(column('" + names.at(static_cast<std::size_t>(i)) + "'))",
                               titles[i], i + 1, false, false, false, ""});
      }
      d.plots.push_back(plot);
      return d;
    };
    if (a) {
      f.checks.push_back({"at d0 = 0.04 m the pressure is concave (a central dip), deeper for "
                          "lower pressure",
                          [](const DataTable& t, const DataLookup&, const TireParams&) {
                            const double d15 = central_dip(t, "q_p0_1.5bar_N_per_m");
                            const double d20 = central_dip(t, "q_p0_2bar_N_per_m");
                            const double d25 = central_dip(t, "q_p0_2.5bar_N_per_m");
                            return CheckResult{d25 > 0.005 && d20 > d25 && d15 > d20,
                                               "dip (q_max - q(0)) / q_max for 1.5, 2.0, 2.5 bar: " +
                                                   num(d15) + ", " + num(d20) + ", " + num(d25)};
                          }});
    } else {
      f.checks.push_back({"at d0 = 0.02 m there is no dip",
                          [](const DataTable& t, const DataLookup&, const TireParams&) {
                            constexpr double kNoDip = 1e-3;  // q(0) is the maximum on the grid
                            double worst = 0.0;
                            for (const char* c : {"q_p0_1.5bar_N_per_m", "q_p0_2bar_N_per_m",
                                                  "q_p0_2.5bar_N_per_m"}) {
                              worst = std::max(worst, central_dip(t, c));
                            }
                            return CheckResult{worst < kNoDip, "largest dip " + num(worst)};
                          }});
    }
    out.push_back(std::move(f));
  }
}

// Fig. 5.9

/// The two sweeps of a Fig. 5.9 panel: the profiles at the three speeds for damping lam, and the
/// undamped tire at 200 rad/s. One grid for the three panels, covering the widest patch
/// (λ = 0.15) with ~1 deg margin.
std::vector<sweeps::SweepSpec> fig_5_9_sweeps(double lam, const std::vector<double>& speeds) {
  sweeps::SweepSpec rotating = contact_sweep(
      "Fig. 5.9: contact pressure at three rotating speeds, lambda = " + num(lam), "bohm", 0.0);
  rotating.axes.push_back(sweeps::list_axis("lambda", {lam}));
  rotating.axes.push_back(sweeps::list_axis("Omega", speeds));
  add_profile(rotating, 0.02, {100}, kPressurePoints, AngleRange{-18.0, 18.0});
  sweeps::finish_sweep_spec(rotating);
  sweeps::SweepSpec undamped =
      contact_sweep("Fig. 5.9: the undamped tire at 200 rad/s (the markers)", "bohm", 200.0);
  undamped.axes.push_back(sweeps::list_axis("lambda", {0.0}));
  add_profile(undamped, 0.02, {100}, kPressurePoints, AngleRange{-18.0, 18.0});
  sweeps::finish_sweep_spec(undamped);
  return {rotating, undamped};
}

FigureData fig_5_9_data(const std::vector<sweeps::SweepResult>& r,
                        const std::vector<double>& speeds) {
  std::vector<std::string> names;
  const std::size_t om = r.at(0).axis_index("Omega");
  for (std::size_t p = 0; p < r.at(0).points; ++p) {
    names.push_back("q_Omega" + num(r.at(0).axis(p, om)) + "_N_per_m");
  }
  names.push_back("q_undamped_Omega200_N_per_m");
  FigureData d;
  d.table = pressure_table(r, names);
  Plot plot = profile_plot("contact pressure q [N/m]");
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    plot.curves.push_back({"1:(column('" + names.at(i) + "'))", "Ω = " + num(speeds[i]) + " rad/s",
                           static_cast<int>(i) + 1, false, false, false, ""});
  }
  // markers: without damping the profile at speed lies on the one at rest
  Curve undamped;
  undamped.using_expr = "1:(int($0) % 8 == 0 ? column('q_undamped_Omega200_N_per_m') : NaN)";
  undamped.title = "λ = 0, Ω = 200 rad/s (on the Ω = 0 curve)";
  undamped.thin = true;  // grey: the colour of no speed curve
  undamped.with = "points pt 6 ps 0.8";
  plot.curves.push_back(undamped);
  d.plots.push_back(plot);
  return d;
}

Check speed_shifts_pressure_check() {
  return {
      "symmetric at Ω = 0; with speed the front pressure rises and the rear falls; always "
      "symmetric when λ = 0",
      [](const DataTable& t, const DataLookup&, const TireParams&) {
        constexpr double kTolSym = 1e-6;  // relative to max q (iteration tolerance 1e-10)
        const double a0 = asymmetry(t, "q_Omega0_N_per_m");
        const double au = asymmetry(t, "q_undamped_Omega200_N_per_m");
        const double c0 = centroid_deg(t, "q_Omega0_N_per_m");
        const double c1 = centroid_deg(t, "q_Omega100_N_per_m");
        const double c2 = centroid_deg(t, "q_Omega200_N_per_m");
        const bool ok = a0 < kTolSym && au < kTolSym && c1 < c0 && c2 < c1;
        return CheckResult{ok, "asymmetry at Ω = 0: " + num(a0) + ", λ = 0 at 200 rad/s: " +
                                   num(au) + "; pressure centroid at Ω = 0, 100, 200: " + num(c0) +
                                   ", " + num(c1) + ", " + num(c2) + " deg"};
      }};
}

Check damping_strengthens_speed_check() {
  return {"the effect of speed is stronger with more damping",
          [](const DataTable& t, const DataLookup& lookup, const TireParams&) {
            const DataTable* ta = lookup("5.9a");
            const DataTable* tb = lookup("5.9b");
            if (ta == nullptr || tb == nullptr) return CheckResult{false, "panels missing"};
            const double sa = centroid_deg(*ta, "q_Omega200_N_per_m");
            const double sb = centroid_deg(*tb, "q_Omega200_N_per_m");
            const double sc = centroid_deg(t, "q_Omega200_N_per_m");
            return CheckResult{sc < sb && sb < sa,
                               "pressure centroid at 200 rad/s for λ = 0.05, 0.10, 0.15: " +
                                   num(sa) + ", " + num(sb) + ", " + num(sc) + " deg"};
          },
          {"5.9a", "5.9b"}};
}

void add_fig_5_9(std::vector<FigureSpec>& out) {
  const std::vector<double> speeds = {0.0, 100.0, 200.0};
  const double lambdas[] = {0.05, 0.10, 0.15};
  for (int k = 0; k < 3; ++k) {
    const double lam = lambdas[k];
    FigureSpec f;
    f.id = std::string("5.9") + "abc"[k];
    f.chapter = 5;
    f.caption = "Influence of rotating speed on the contact pressure (d0 = 0.02 m)";
    f.panel = "(" + std::string(1, "abc"[k]) + ") λ = " + num(lam);
    f.settings = contact_settings(
        "d0 = 0.02 m, N = 100, Ω = 0, 100, 200 rad/s; the λ = 0 "
        "series at 200 rad/s as grey markers");
    f.swept = {"lambda"};
    f.engine_sweeps = fig_5_9_sweeps(lam, speeds);
    f.from_sweeps = [speeds](const std::vector<sweeps::SweepResult>& r, const TireParams&) {
      return fig_5_9_data(r, speeds);
    };
    f.checks.push_back(speed_shifts_pressure_check());
    if (k == 2) f.checks.push_back(damping_strengthens_speed_check());
    out.push_back(std::move(f));
  }
}

// Fig. 5.10
void add_fig_5_10(std::vector<FigureSpec>& out) {
  FigureSpec f;
  f.id = "5.10";
  f.chapter = 5;
  f.caption = "Influence of rotating speed on the contact angles (d0 = 0.02 m)";
  f.settings = contact_settings("d0 = 0.02 m, N = 60, λ = 0, 0.05, 0.10, 0.15");
  f.swept = {"Omega", "lambda"};
  sweeps::SweepSpec s = contact_sweep(
      "Fig. 5.10: contact angles vs rotating speed for four damping ratios, d0 = 0.02 m", "bohm",
      0.0);
  s.axes.push_back(sweeps::range_axis("Omega", sweeps::AxisKind::lin, 0.0, 200.0, 11));
  s.axes.push_back(sweeps::list_axis("lambda", {0.0, 0.05, 0.1, 0.15}));
  sweeps::add_quantity(s, "contact", "", {{"d0", std::vector<double>{0.02}}, {"modes", 60}});
  sweeps::finish_sweep_spec(s);
  f.engine_sweeps = {s};
  f.from_sweeps = [](const std::vector<sweeps::SweepResult>& rs, const TireParams&) {
    const sweeps::SweepResult& r = rs.at(0);
    const auto& front = checked(r, "phi_f");
    const auto& rear = checked(r, "phi_r");
    const std::size_t om = r.axis_index("Omega");
    const std::size_t la = r.axis_index("lambda");
    // factorial design, the last axis (lambda) fastest: point = i_Omega * n_lambda + i_lambda
    std::vector<double> lams;
    for (std::size_t p = 0; p < r.points && (p == 0 || r.axis(p, om) == r.axis(0, om)); ++p) {
      lams.push_back(r.axis(p, la));
    }
    FigureData d;
    d.table.columns = {"Omega_rad_s"};
    for (double l : lams) {
      d.table.columns.push_back("phi_f_lambda" + num(l) + "_deg");
      d.table.columns.push_back("phi_r_lambda" + num(l) + "_deg");
    }
    for (std::size_t p0 = 0; p0 < r.points; p0 += lams.size()) {
      std::vector<double> row = {r.axis(p0, om)};
      for (std::size_t k = 0; k < lams.size(); ++k) {
        row.push_back(front.at(p0 + k, 0) * kDeg);
        row.push_back(rear.at(p0 + k, 0) * kDeg);
      }
      d.table.add_row(std::move(row));
    }
    // the rear and the front angle in cells of their own: on one axis from -18 to +16 deg
    // their changes of about 2 deg would be squeezed into two thin bands
    Plot rear_cell, front_cell;
    rear_cell.title = "rear contact angle φ_r";
    rear_cell.ylabel = "φ_r [deg]";
    rear_cell.extra = "set key maxcols 4\nset lmargin 11";
    front_cell.title = "front contact angle φ_f";
    front_cell.xlabel = "rotating speed Ω [rad/s]";
    front_cell.ylabel = "φ_f [deg]";
    front_cell.extra = "unset key\nset lmargin 11";  // one key, in the upper cell
    int style = 1;
    for (double l : lams) {
      Curve c;
      c.style = style++;
      c.title = "λ = " + num(l);
      c.using_expr = "1:(column('phi_r_lambda" + num(l) + "_deg'))";
      rear_cell.curves.push_back(c);
      c.using_expr = "1:(column('phi_f_lambda" + num(l) + "_deg'))";
      front_cell.curves.push_back(c);
    }
    d.plots = {rear_cell, front_cell};
    d.rows = 2;
    d.cols = 1;
    return d;
  };
  f.checks.push_back(
      {"the contact length stays nearly constant; the patch shifts forward with speed, more "
       "with damping",
       [](const DataTable& t, const DataLookup&, const TireParams&) {
         constexpr double kNearlyConstant = 0.03;  // span phi_r - phi_f within 3 %
         double span_dev = 0.0;
         std::vector<double> shift;
         for (const char* l : {"0", "0.05", "0.1", "0.15"}) {
           const auto f = t.column(std::string("phi_f_lambda") + l + "_deg");
           const auto r = t.column(std::string("phi_r_lambda") + l + "_deg");
           const double span0 = r[0] - f[0];
           for (std::size_t i = 0; i < f.size(); ++i) {
             span_dev = std::max(span_dev, std::abs((r[i] - f[i]) - span0) / span0);
           }
           shift.push_back(0.5 * (f.back() + r.back()));  // patch centre at 200 rad/s
         }
         const bool ok = span_dev < kNearlyConstant && std::abs(shift[0]) < 1e-6 &&
                         shift[1] < 0 && shift[2] < shift[1] && shift[3] < shift[2];
         return CheckResult{ok, "largest change of φ_r - φ_f: " + num(100 * span_dev) +
                                    " %; patch centre at 200 rad/s for λ = 0, 0.05, 0.10, "
                                    "0.15: " + list(shift) + " deg"};
       }});
  out.push_back(std::move(f));
}

// Figs. 5.11, 5.12
/// Figs. 5.11/5.12 from the contact sweep over d0: Fz (5.11) or the contact angles (5.12).
FigureData deflection_data(const std::vector<sweeps::SweepResult>& rs, bool angles) {
  const sweeps::SweepResult& r = rs.at(0);
  const std::vector<double> d0 = deflections_m();  // as the spec gives them
  const auto& fz = checked(r, "Fz");
  const auto& front = checked(r, "phi_f");
  const auto& rear = checked(r, "phi_r");
  FigureData d;
  d.table.columns = {"d0_m", "Fz_N", "phi_f_deg", "phi_r_deg"};
  if (fz.entries != d0.size()) throw std::logic_error("Fig. 5.11: one column per d0");
  for (std::size_t j = 0; j < d0.size(); ++j) {
    d.table.add_row({d0[j], fz.at(0, j), front.at(0, j) * kDeg, rear.at(0, j) * kDeg});
  }
  // d0 in mm on the axis (the data stay in m), as tire deflections are read
  Plot plot;
  plot.xlabel = "tire deflection d_0 [mm]";
  plot.extra = "";
  if (angles) {
    plot.ylabel = "contact angle [deg]";
    plot.curves.push_back(
        {"($1*1e3):(column('phi_f_deg'))", "φ_f (front)", 1, true, false, false, ""});
    plot.curves.push_back(
        {"($1*1e3):(column('phi_r_deg'))", "φ_r (rear)", 1, false, false, false, ""});
  } else {
    plot.ylabel = "vertical axle force F_z [N]";
    plot.extra = "unset key";  // one curve: its axis label names it
    plot.curves.push_back({"($1*1e3):(column('Fz_N'))", "F_z", 1, false, false, false, ""});
  }
  d.plots.push_back(plot);
  return d;
}

/// Fig. 5.12: "almost linear": closer to a straight line than the purely geometric angle
/// acos(1 - d0/Rbar) of a rigid circle cut by the road, which goes as sqrt(d0).
Check angles_almost_linear_check() {
  return {"the contact angles are almost linear in the deflection",
          [](const DataTable& t, const DataLookup&, const TireParams& p) {
            const auto x = t.column("d0_m");
            auto chord_dev = [&](const std::vector<double>& y) {
              const double range = y.back() - y.front();
              double worst = 0.0;
              for (std::size_t i = 0; i < y.size(); ++i) {
                const double c = y.front() + range * (x[i] - x.front()) / (x.back() - x.front());
                worst = std::max(worst, std::abs(y[i] - c) / std::abs(range));
              }
              return worst;
            };
            std::vector<double> geo;
            for (double d0 : x) geo.push_back(std::acos(1.0 - d0 / (p.R + p.tau)) * kDeg);
            const double g = chord_dev(geo);
            const double f = chord_dev(t.column("phi_f_deg"));
            const double r = chord_dev(t.column("phi_r_deg"));
            return CheckResult{f < g && r < g,
                               "largest deviation from the chord, % of the range: φ_f " +
                                   num(100 * f) + ", φ_r " + num(100 * r) + "; geometric angle " +
                                   num(100 * g)};
          }};
}

/// Fig. 5.11: nonlinear: the secant stiffness Fz/d0 rises by more than 20 %.
Check fz_nonlinear_check() {
  return {"Fz grows nonlinearly with the deflection, although the model is linear",
          [](const DataTable& t, const DataLookup&, const TireParams&) {
            const auto x = t.column("d0_m");
            const auto fz = t.column("Fz_N");
            const double k0 = fz.front() / x.front();
            const double k1 = fz.back() / x.back();
            const bool mono = checks::non_decreasing(fz, 0.0);
            return CheckResult{mono && k1 > 1.2 * k0, "secant stiffness Fz/d0 from " + num(k0) +
                                                          " to " + num(k1) + " N/m" +
                                                          (mono ? ", monotone" : ", NOT monotone")};
          }};
}

void add_fig_5_11_5_12(std::vector<FigureSpec>& out) {
  for (const bool angles : {false, true}) {
    FigureSpec f;
    f.id = angles ? "5.12" : "5.11";
    f.chapter = 5;
    f.caption = angles ? "Contact angles vs tire deflection (λ = 0.10)"
                       : "Vertical axle force vs tire deflection (λ = 0.10)";
    f.settings = contact_settings("λ = 0.10, Ω = 100 rad/s, N = 60");
    f.swept = {"lambda"};
    sweeps::SweepSpec s =
        contact_sweep("Fig. " + std::string(angles ? "5.12" : "5.11") +
                          ": contact solution vs tire deflection, lambda = 0.1, Omega = 100 rad/s",
                      "bohm", 100.0);
    s.axes.push_back(sweeps::list_axis("lambda", {0.1}));
    sweeps::add_quantity(s, "contact", "", {{"d0", deflections_m()}, {"modes", 60}});
    sweeps::finish_sweep_spec(s);
    f.engine_sweeps = {s};
    f.from_sweeps = [angles](const std::vector<sweeps::SweepResult>& rs, const TireParams&) {
      return deflection_data(rs, angles);
    };
    f.checks.push_back(angles ? angles_almost_linear_check() : fz_nonlinear_check());
    out.push_back(std::move(f));
  }
}

}  // namespace

void add_chapter5_figures(std::vector<FigureSpec>& out) {
  add_fig_5_3(out);
  add_fig_5_5_5_6(out);
  add_fig_5_7(out);
  add_fig_5_8(out);
  add_fig_5_9(out);
  add_fig_5_10(out);
  add_fig_5_11_5_12(out);
}

}  // namespace ringtire::report
