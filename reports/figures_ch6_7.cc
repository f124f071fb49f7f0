// Chapters 6 and 7 figures: transfer functions of the free tire-wheel system (Figs. 6.2, 6.3) and
// of the boundary-condition Cases I, II, III (Figs. 7.1, 7.2). Table 3.1 tire, in-extensible ring,
// the thesis's damping (Eq. 4.9) with lambda = 0.05, N = 100 orders with the tail correction,
// frequencies 1 .. 3000 rad/s on a log grid. The data of every figure are two `frf` sweeps of the
// engine (the plotted functions, and their light-damping companions for the checks), written
// beside the figure as fig-ID.sweep.toml and fig-ID.sweep-2.toml (docs/report.md).
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numbers>

#include "reports/checks.h"
#include "reports/figure.h"
#include "reports/frf_data.h"
#include <ringtire/sweep/memory.h>

namespace ringtire::report {
namespace {

using checks::num;

constexpr double kLo = 1.0;      // [rad/s]
constexpr double kHi = 3000.0;   // [rad/s]
constexpr int kPoints = 500;     // log grid: about 1.6 % per step
// Resonances "sit at" antiresonances when they agree within two grid steps (the extrema are
// refined by a parabola).
constexpr double kTolMatch = 0.03;
// Resonance positions and counts are read from companion series at this light damping (columns
// <fn>_light_abs): at the thesis's lambda = 0.05 the dampers to ground (Eq. 4.9) wash out most
// higher peaks and shift the low ones by several percent, while the claims of Sections 6.5 and
// 7.5 are about the positions of poles and zeros (docs/errata.md, entry R4).
constexpr double kLightLambda = 0.002;

struct Series {
  std::string fn;
  std::string title;  ///< legend: "|symbol| = |ratio| [unit]" ([-]: dimensionless)
  int style;
  bool thin;
  bool right = false;   ///< on the right-hand axis (a reference of another unit)
  bool dashed = false;  ///< drawn over a curve it coincides with, so that both show
};

/// An axis label from the legends of the series on it: the symbols grouped by unit, e.g.
/// "|H_{β1}|, |H_{β2}| [N/m];  |H_{β3}| [rad/m]".
std::string axis_label(const std::vector<Series>& series) {
  std::vector<std::pair<std::string, std::string>> groups;  // unit, symbols
  for (const auto& s : series) {
    const auto open = s.title.rfind('[');
    const std::string unit = open == std::string::npos
                                 ? "[-]"
                                 : s.title.substr(open, s.title.find(']', open) - open + 1);
    std::string symbol = s.title.substr(0, std::min(s.title.find(" = "), s.title.find(" [")));
    auto g =
        std::find_if(groups.begin(), groups.end(), [&](const auto& x) { return x.first == unit; });
    if (g == groups.end()) {
      groups.push_back({unit, symbol});
    } else {
      g->second += ", " + symbol;
    }
  }
  std::string out;
  for (const auto& [unit, symbols] : groups)
    out += (out.empty() ? "" : ";  ") + symbols + " " + unit;
  return out;
}

std::vector<std::pair<std::string, std::string>> frf_settings(double Omega) {
  return {{"ring", "in-extensible"},
          {"damping", "thesis, Eq. (4.9), λ = 0.05 (dampers to ground)"},
          {"orders", "n = 0..100 plus the tail correction"},
          {"frame", "non-rotating (space-fixed) frequencies"},
          {"resonance checks", "on companion series at λ = 0.002 (columns *_light_abs)"},
          {"Omega", num(Omega) + " rad/s"},
          {"points", "contact point φ = φ0 = -90°"}};
}

// The sweep of a figure's data: the frf quantity of the named functions at the contact point on
// the log grid kLo .. kHi, in-extensible ring, thesis damping, N = 100 with the tail correction
// (the defaults of `ringtire frf`). light: the companion at lambda = kLightLambda, given as a
// one-value axis so that it stays light when the report's --set changes lambda.
sweeps::SweepSpec frf_sweep(const std::string& id, double Omega,
                            const std::vector<std::string>& fns, bool light) {
  ParamSource base;
  base.preset = "bohm";
  sweeps::SweepSpec s = sweeps::make_sweep_spec("transfer-function figure", base);
  s.title = "Fig. " + id +
            (light ? ": the light-damping companion (lambda = " + num(kLightLambda) +
                         ") on which the resonance checks run (docs/errata.md, R4)"
                   : ": the plotted transfer functions, damping of Eq. (4.9) with the preset's "
                     "lambda");
  s.model.ring = RingType::inextensible;
  s.model.Omega_rad_s = Omega;
  s.model.modes = 100;
  s.model.tail = true;
  s.model.damping = "thesis";  // Eq. (4.9)
  if (light) s.axes.push_back(sweeps::list_axis("lambda", {kLightLambda}));
  sweeps::set_frequency_grid(s, "rad/s",
                             sweeps::range_values(sweeps::AxisKind::log, kLo, kHi, kPoints));
  sweeps::add_quantity(s, "frf", "", {{"functions", fns}});
  sweeps::finish_sweep_spec(s);
  return s;
}

// |F| over the grid of the sweep's single point; NaN where the value is not finite (a singular
// frequency).
std::vector<double> magnitudes(const sweeps::SweepResult& r, const std::string& fn) {
  const sweeps::ResultDataset& d = r.dataset(fn);
  std::vector<double> out(d.entries);
  for (std::size_t e = 0; e < d.entries; ++e) {
    const double v = std::abs(std::complex<double>(d.re(0, e), d.im(0, e)));
    out[e] = std::isfinite(v) ? v : std::numeric_limits<double>::quiet_NaN();
  }
  return out;
}

// Columns omega_rad_s, f_hz, <fn>_abs per function of `fns`, then <fn>_light_abs per function
// of `light_fns`.
DataTable frf_table(const sweeps::SweepResult& main, const std::vector<std::string>& fns,
                    const sweeps::SweepResult& light, const std::vector<std::string>& light_fns) {
  DataTable t;
  t.columns = {"omega_rad_s", "f_hz"};
  std::vector<std::vector<double>> cols;
  for (const auto& f : fns) {
    t.columns.push_back(f + "_abs");
    cols.push_back(magnitudes(main, f));
  }
  for (const auto& f : light_fns) {
    t.columns.push_back(f + "_light_abs");
    cols.push_back(magnitudes(light, f));
  }
  const auto& w = main.frequencies_rad_s;
  for (std::size_t i = 0; i < w.size(); ++i) {
    std::vector<double> row = {w[i], w[i] / (2.0 * std::numbers::pi)};
    for (const auto& c : cols) row.push_back(c[i]);
    t.add_row(std::move(row));
  }
  return t;
}

/// One transfer-function figure: `series` plotted, `hidden` computed for the checks only, and
/// `secondary` (plotted on the right-hand axis from the light companion, a determinant of
/// another unit). Companions at light damping: the plotted series, the references H11, H22, Ha1
/// and the determinants.
FigureSpec frf_figure(const std::string& id, int chapter, const std::string& caption,
                      const std::string& panel, double Omega, const std::vector<Series>& series,
                      const std::vector<std::string>& hidden, const std::vector<Series>& secondary) {
  FigureSpec f;
  f.id = id;
  f.chapter = chapter;
  f.caption = caption;
  f.panel = panel;
  f.settings = frf_settings(Omega);
  std::vector<std::string> fns;
  for (const auto& s : series) fns.push_back(s.fn);
  for (const auto& h : hidden) fns.push_back(h);
  std::vector<std::string> light_fns;
  for (const auto& s : series) light_fns.push_back(s.fn);
  for (const auto& h : hidden) {
    if (h == "H11" || h == "H22" || h == "Ha1" || h.starts_with("det")) light_fns.push_back(h);
  }
  f.engine_sweeps = {frf_sweep(id, Omega, fns, false), frf_sweep(id, Omega, light_fns, true)};
  f.from_sweeps = [series, secondary, fns, light_fns](
                      const std::vector<sweeps::SweepResult>& r, const TireParams&) {
    FigureData d;
    d.table = frf_table(r.at(0), fns, r.at(1), light_fns);
    Plot plot;
    plot.xlabel = "frequency ω [rad/s]";
    std::vector<Series> left, right;
    for (const auto& s : series) (s.right ? right : left).push_back(s);
    plot.ylabel = axis_label(left);
    plot.logx = true;
    plot.logy = true;
    plot.extra = "set xrange [1:3000]";
    for (const auto& s : series) {
      Curve c{"1:(column('" + s.fn + "_abs'))", s.title, s.style, s.dashed, s.thin, false, ""};
      c.y2 = s.right;
      plot.curves.push_back(c);
    }
    if (!right.empty()) {
      plot.extra += "\nset y2tics\nset logscale y2\nset format y2 '10^{%T}'\nset y2label '" +
                    axis_label(right) + "'";
    }
    // a left axis of less than two decades gets labels between the decades
    double lo = 1e300, hi = 0.0;
    for (const auto& s : left) {
      for (double v : d.table.column(s.fn + "_abs")) {
        if (std::isfinite(v) && v > 0) lo = std::min(lo, v), hi = std::max(hi, v);
      }
    }
    if (const std::string tics = narrow_log_tics("y", lo, hi); !tics.empty()) {
      plot.extra += "\n" + tics;
    }
    for (const auto& s : secondary) {
      // the axis label is the legend up to its first comma (the quantity and its unit)
      plot.extra += "\nset y2tics\nset logscale y2\nset format y2 '10^{%T}'\nset y2label '" +
                    s.title.substr(0, s.title.find(", ")) + "'";
      Curve c{"1:(column('" + s.fn + "_light_abs'))", s.title, s.style, false, s.thin, false, ""};
      c.y2 = true;
      plot.curves.push_back(c);
    }
    d.plots.push_back(plot);
    return d;
  };
  return f;
}

std::vector<double> col(const DataTable& t, const std::string& c) { return t.column(c); }

CheckResult peak_count(const DataTable& t, const std::string& fn, std::size_t lo, std::size_t hi,
                       const std::string& what) {
  const auto p = local_maxima(col(t, "omega_rad_s"), col(t, fn + "_light_abs"));
  return {p.size() >= lo && p.size() <= hi,
          fn + ": " + std::to_string(p.size()) + " resonances in 1..3000 rad/s (" + what + ")"};
}

CheckResult vanishes(const DataTable& t, const std::string& fn, const std::string& ref) {
  // identically zero up to rounding: below 1e-12 of the function it accompanies
  constexpr double kTolZero = 1e-12;
  const double z = checks::max_abs(col(t, fn + "_abs"));
  const double r = checks::max_abs(col(t, ref + "_abs"));
  return {z <= kTolZero * r, "max |" + fn + "| = " + num(z) + ", max |" + ref + "| = " + num(r)};
}

CheckResult peaks_at_minima(const DataTable& t, const std::string& fn, const std::string& of,
                            const std::string& label) {
  const auto x = col(t, "omega_rad_s");
  const auto res = local_maxima(x, col(t, fn + "_light_abs"));
  const auto anti = local_minima(x, col(t, of));
  const double w = res.empty() ? 1.0 : worst_match(res, anti);
  std::string detail = fn + " resonances [rad/s]:";
  for (std::size_t i = 0; i < res.size() && i < 6; ++i) detail += " " + num(res[i]);
  detail += (res.size() > 6 ? " ..." : "") + std::string("; ") + label + ":";
  for (std::size_t i = 0; i < anti.size() && i < 6; ++i) detail += " " + num(anti[i]);
  detail += (anti.size() > 6 ? " ..." : "") + std::string("; worst relative distance ") + num(w);
  return {!res.empty() && w < kTolMatch, detail};
}

// A Case II resonance stands at least this factor above the valleys on either side; lower local
// maxima of the light companions are humps of the background or pole-zero pairs that nearly
// cancel (a mode that W hardly excites), e.g. |H_β1| at 186.9 rad/s, 1.04 times its valleys.
constexpr double kProminence = 2.0;

// Section 7.5: the Case II resonances are the zeros of d2 = α44 α55 - α45 α54 (Eq. 7.17). d2 has
// poles at the zeros of det = H11 H22 - H12 H21 (every α_ij carries 1/det), and above about
// 700 rad/s each zero of d2 sits within 0.1 % of such a pole (undamped: 777.69 / 778.25,
// 1081.56 / 1081.61 rad/s), far inside one grid step, so |d2| shows no minimum there. The product
// |d2| |det| = |det H(v, w, x, z)| (the Schur complement, Alpha.CaseTwoDeterminantIsTheRatioOf...
// in tests/synthesis_test.cc) has the same zeros without those poles: its minima are compared.
CheckResult case2_resonances_at_zeros(const DataTable& t) {
  const auto x = col(t, "omega_rad_s");
  const auto d2 = col(t, "det_alpha_light_abs");
  const auto det = col(t, "det_light_abs");
  std::vector<double> d4(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) d4[i] = d2[i] * det[i];
  const auto zeros = local_minima(x, d4);
  bool ok = !zeros.empty();
  std::string detail = "zeros (minima of |d2| |det|) [rad/s]:";
  for (std::size_t i = 0; i < zeros.size() && i < 8; ++i) detail += " " + num(zeros[i]);
  detail += zeros.size() > 8 ? " ..." : "";
  for (const char* fn : {"Hb1", "Hb2", "Hb3"}) {
    const auto res = prominent_maxima(x, col(t, std::string(fn) + "_light_abs"), kProminence);
    const double w = res.empty() ? 1.0 : worst_match(res, zeros);
    ok = ok && !res.empty() && w < kTolMatch;
    detail += std::string("; ") + fn + ": " + std::to_string(res.size()) +
              " resonances, worst relative distance " + num(w);
  }
  return {ok, detail};
}

const std::string kCaption62 = "Transfer functions of a free, non-rotating tire-wheel system";
const std::string kCaption63 = "Transfer functions of a free, rotating tire-wheel system";
// Figs. 6.2a / 6.3a: the functions of the contact point
void add_free_contact_figure(std::vector<FigureSpec>& out, double Omega) {
  const std::vector<Series> contact = {{"H11", "|H_{11}| [m/N]", 1, false},
                                       {"H22", "|H_{22}| [m/N]", 2, false}};
  const bool rot = Omega > 0;
  FigureSpec a = frf_figure(
      rot ? "6.3a" : "6.2a", 6, rot ? kCaption63 : kCaption62,
      rot ? "(a) contact point, Ω = 100 rad/s" : "(a) contact point", Omega,
      rot ? std::vector<Series>{contact[0],
                                contact[1],
                                {"H12", "|H_{12}| = |H_{21}| [m/N]", 3, false}}
          : contact,
      rot ? std::vector<std::string>{"H21"} : std::vector<std::string>{"H12", "H21"}, {});
  a.checks.push_back({"the driving-point functions at the contact point have many peaks",
                      [](const DataTable& t, const DataLookup&, const TireParams&) {
                        const auto r11 = peak_count(t, "H11", 3, 1000, "at least 3");
                        const auto r22 = peak_count(t, "H22", 5, 1000, "at least 5");
                        return CheckResult{r11.pass && r22.pass, r11.detail + "; " + r22.detail};
                      }});
  if (!rot) {
    a.checks.push_back(
        {"H12 = 0 at Ω = 0", [](const DataTable& t, const DataLookup&, const TireParams&) {
           return vanishes(t, "H12", "H11");
         }});
  } else {
    a.checks.push_back(
        {"many more resonances than without rotation (Fig. 6.2a)",
         [](const DataTable& t, const DataLookup& lookup, const TireParams&) {
           const DataTable* t0 = lookup("6.2a");
           if (t0 == nullptr) return CheckResult{false, "Fig. 6.2a data missing"};
           const auto x = col(t, "omega_rad_s");
           const auto n1 = local_maxima(x, col(t, "H22_light_abs")).size();
           const auto n0 = local_maxima(col(*t0, "omega_rad_s"), col(*t0, "H22_light_abs")).size();
           return CheckResult{n1 > n0, "H22 resonances: " + std::to_string(n1) + " at 100 rad/s, " +
                                           std::to_string(n0) + " at 0"};
         },
         {"6.2a"}});
    a.checks.push_back(
        {"H12 is nonzero (Coriolis) and H12 = -H21",
         [](const DataTable& t, const DataLookup&, const TireParams&) {
           // magnitudes: |H12| = |H21| to rounding
           constexpr double kTolSym = 1e-10;
           const auto h12 = col(t, "H12_abs");
           const auto h21 = col(t, "H21_abs");
           double dev = 0.0;
           for (std::size_t i = 0; i < h12.size(); ++i) {
             dev = std::max(dev, std::abs(h12[i] - h21[i]) / std::max(h12[i], 1e-300));
           }
           const double m = checks::max_abs(h12);
           const double ref = checks::max_abs(col(t, "H11_abs"));
           return CheckResult{m > 1e-6 * ref && dev < kTolSym,
                              "max |H12| / max |H11| = " + num(m / ref) +
                                  "; largest relative difference |H12| vs |H21|: " + num(dev)};
         }});
  }
  out.push_back(std::move(a));
}

// Figs. 6.2b / 6.3b: the functions of the wheel centre and the cross functions
void add_free_wheel_figure(std::vector<FigureSpec>& out, double Omega) {
  const std::vector<Series> wheel = {{"H13", "|H_{13}| = |H_{31}| [m/(N m)]", 1, false},
                                     {"H14", "|H_{14}| [m/N]", 2, false},
                                     {"H25", "|H_{25}| [m/N]", 3, false, false, true},
                                     {"H33", "|H_{33}| [rad/(N m)]", 4, false},
                                     {"H44", "|H_{44}| = |H_{55}| [m/N]", 5, false}};
  const bool rot = Omega > 0;
  FigureSpec b = frf_figure(
      rot ? "6.3b" : "6.2b", 6, rot ? kCaption63 : kCaption62,
      rot ? "(b) wheel and cross functions, Ω = 100 rad/s" : "(b) wheel and cross functions", Omega,
      wheel, {"H31", "H41", "H52", "H55"}, {});
  // Curves that lie on each other, said under the figure with the numbers of its data.
  b.from_sweeps = [inner = b.from_sweeps](const std::vector<sweeps::SweepResult>& r,
                                          const TireParams& p) {
    FigureData d = inner(r, p);
    const auto w = col(d.table, "omega_rad_s");
    const auto h14 = col(d.table, "H14_abs"), h25 = col(d.table, "H25_abs");
    const auto h44 = col(d.table, "H44_abs");
    double dev = 0.0, joined = 0.0;
    for (std::size_t i = 0; i < w.size(); ++i) {
      dev = std::max(dev, std::abs(h14[i] - h25[i]) / h14[i]);
      if (joined == 0.0 && std::abs(h44[i] - h14[i]) > 0.01 * h14[i]) joined = w[i];
    }
    d.notes.push_back(
        "|H_14| and |H_25| are equal at every plotted frequency (largest relative "
        "difference " +
        num(dev) + "): the dashed |H_25| lies on |H_14|. Below " + num(joined) +
        " rad/s |H_44| lies on them too (within 1 %).");
    return d;
  };
  b.checks.push_back({rot ? "the wheel and cross functions keep one main resonance each"
                          : "the wheel functions and the cross functions have one resonance each",
                      [rot](const DataTable& t, const DataLookup&, const TireParams&) {
                        bool ok = true;
                        std::string detail;
                        for (const char* fn : {"H13", "H14", "H25", "H33", "H44"}) {
                          const auto r =
                              peak_count(t, fn, 1, rot ? 3 : 1, rot ? "1 to 3" : "exactly 1");
                          ok = ok && r.pass;
                          detail += (detail.empty() ? "" : "; ") + r.detail;
                        }
                        return CheckResult{ok, detail};
                      }});
  b.checks.push_back(
      {"H44 = H55 and |H41| = |H52|", [](const DataTable& t, const DataLookup&, const TireParams&) {
         constexpr double kTolSym = 1e-10;
         double dev = 0.0;
         const auto a44 = col(t, "H44_abs"), a55 = col(t, "H55_abs");
         const auto a41 = col(t, "H41_abs"), a52 = col(t, "H52_abs");
         for (std::size_t i = 0; i < a44.size(); ++i) {
           dev = std::max(dev, std::abs(a44[i] - a55[i]) / a44[i]);
           dev = std::max(dev, std::abs(a41[i] - a52[i]) / a41[i]);
         }
         return CheckResult{dev < kTolSym, "largest relative difference " + num(dev)};
       }});
  if (rot) {
    // The wheel functions involve only the orders n = 0 and 1 of the ring, whose natural
    // frequencies in the space-fixed frame do not depend on Ω (n = 1: Ω ± const in the rotating
    // frame, Eq. 3.30): the panel equals Fig. 6.2b, and the check says so with numbers.
    b.checks.push_back(
        {"equal to Fig. 6.2b: the wheel functions (orders n = 0, 1) do not depend on Ω in the "
         "space-fixed frame",
         [](const DataTable& t, const DataLookup& lookup, const TireParams&) {
           constexpr double kTolSame = 1e-9;  // relative, far above rounding of two runs
           const DataTable* t0 = lookup("6.2b");
           if (t0 == nullptr) return CheckResult{false, "Fig. 6.2b data missing"};
           double dev = 0.0;
           for (const char* fn : {"H13_abs", "H14_abs", "H25_abs", "H33_abs", "H44_abs"}) {
             const auto a = col(t, fn), b0 = col(*t0, fn);
             for (std::size_t i = 0; i < a.size() && i < b0.size(); ++i) {
               dev = std::max(dev, std::abs(a[i] - b0[i]) / b0[i]);
             }
           }
           return CheckResult{dev < kTolSame,
                              "largest relative difference from Fig. 6.2b: " + num(dev)};
         },
         {"6.2b"}});
    b.notes = [](const std::vector<Assignment>&) {
      return std::vector<std::string>{
          "This panel equals Fig. 6.2b. The wheel and cross functions involve only the orders "
          "n = 0 and 1 of the ring, and their natural frequencies in the space-fixed frame do "
          "not depend on the speed (for n = 1 they are Ω ± const in the rotating frame, "
          "Eq. 3.30); rotation changes only the functions of the contact point (Fig. 6.3a)."};
    };
  }
  out.push_back(std::move(b));
}

const std::string kCaption71 =
    "Transfer functions of the non-rotating tire-wheel system under various boundary "
    "conditions (Ω = 0)";
const std::string kCaption72 =
    "Transfer functions of the rotating tire-wheel system under various boundary conditions "
    "(Ω = 100 rad/s)";

// The references of the Case figures on the right axis: the free H22 whose antiresonances the
// resonances approach at rest, and the determinant whose zeros they are when rotating (its light
// companion, where the zeros show).
const Series kFreeH22Reference{"H22", "free |H_{22}| [m/N] (reference), right axis", 8, true, true};
const Series kDetReference{"det", "|H_{11}H_{22} − H_{12}H_{21}| [m^2/N^2], λ = 0.002, right axis",
                           8, true};

// Fig. 7.1a / 7.2a: Case I
void add_case_figure_a(std::vector<FigureSpec>& out, double Omega) {
  const bool rot = Omega > 0;
  std::vector<Series> shown{{"Ha1", "|H_{α1}| = |Z/W| [-]", 1, false}};
  if (rot) shown.push_back({"Ha2", "|H_{α2}| = |X/W| [-]", 2, false});
  // the reference of the claim on the right axis: the free H22 at rest, the determinant
  // H11 H22 - H12 H21 whose zeros are the resonances when rotating
  std::vector<Series> secondary;
  if (rot) {
    secondary.push_back(kDetReference);
  } else {
    shown.push_back(kFreeH22Reference);
  }
  const std::vector<std::string> hidden{rot ? "det" : "Ha2"};
  FigureSpec a = frf_figure(rot ? "7.2a" : "7.1a", 7, rot ? kCaption72 : kCaption71,
                            "(a) Case I: H_α1 = Z/W", Omega, shown, hidden, secondary);
  if (!rot) {
    a.checks.push_back(
        {"H_α2 vanishes", [](const DataTable& t, const DataLookup&, const TireParams&) {
           return vanishes(t, "Ha2", "Ha1");
         }});
    a.checks.push_back({"the resonances of H_α1 sit at the antiresonances of the free H22",
                        [](const DataTable& t, const DataLookup&, const TireParams&) {
                          return peaks_at_minima(t, "Ha1", "H22_light_abs", "H22 antiresonances");
                        }});
  } else {
    a.checks.push_back({"the resonances of Case I sit where H11 H22 - H12 H21 = 0",
                        [](const DataTable& t, const DataLookup&, const TireParams&) {
                          return peaks_at_minima(t, "Ha1", "det_light_abs", "minima of |det|");
                        }});
  }
  out.push_back(std::move(a));
}

// Fig. 7.1b / 7.2b: Case II
void add_case_figure_b(std::vector<FigureSpec>& out, double Omega) {
  const bool rot = Omega > 0;
  std::vector<Series> shown{{"Hb1", "|H_{β1}| = |F_z/W| [N/m]", 1, false}};
  std::vector<std::string> hidden{"Hb2", "Hb3", "Ha1"};
  std::vector<Series> secondary;
  if (!rot) shown.push_back(kFreeH22Reference);
  if (rot) {
    shown.push_back({"Hb2", "|H_{β2}| = |F_x/W| [N/m]", 2, false});
    shown.push_back({"Hb3", "|H_{β3}| = |Θ_r/W| [rad/m]", 3, false});
    hidden = {"H22", "det", "det_alpha"};
    secondary.push_back(
        {"det_alpha", "|α_{44}α_{55} − α_{45}α_{54}| [m^2/N^2], λ = 0.002, right axis", 8, true});
  }
  FigureSpec b = frf_figure(rot ? "7.2b" : "7.1b", 7, rot ? kCaption72 : kCaption71,
                            "(b) Case II: H_β1 = F_z/W", Omega, shown, hidden, secondary);
  if (!rot) {
    b.checks.push_back(
        {"H_β2 and H_β3 vanish", [](const DataTable& t, const DataLookup&, const TireParams&) {
           const auto r2 = vanishes(t, "Hb2", "Hb1");
           const auto r3 = vanishes(t, "Hb3", "Hb1");
           return CheckResult{r2.pass && r3.pass, r2.detail + "; " + r3.detail};
         }});
    b.checks.push_back(
        {"H_β1 lacks the lowest peak; its higher peaks approach the H22 antiresonances",
         [](const DataTable& t, const DataLookup&, const TireParams&) {
           const auto x = col(t, "omega_rad_s");
           const auto pb = local_maxima(x, col(t, "Hb1_light_abs"));
           const auto pa = local_maxima(x, col(t, "Ha1_light_abs"));
           const auto anti = local_minima(x, col(t, "H22_light_abs"));
           if (pb.size() < 2 || pa.empty()) return CheckResult{false, "too few peaks"};
           // below the lowest Case I resonance H_beta1 has no peak
           const bool lacks = pb.front() > pa.front() * (1 + kTolMatch);
           // the relative distance of the k-th peak to its nearest H22 antiresonance falls
           const double d_first = worst_match({pb[1]}, anti);
           const double d_last = worst_match({pb.back()}, anti);
           return CheckResult{lacks && d_last < d_first && d_last < kTolMatch,
                              "lowest H_α1 peak " + num(pa.front()) + " rad/s, lowest H_β1 peak " +
                                  num(pb.front()) +
                                  " rad/s; distance of the 2nd / last H_β1 "
                                  "peak to an H22 antiresonance: " +
                                  num(d_first) + " / " + num(d_last)};
         }});
  } else {
    b.checks.push_back({"the resonances of Case II sit where α44 α55 - α45 α54 = 0",
                        [](const DataTable& t, const DataLookup&, const TireParams&) {
                          return case2_resonances_at_zeros(t);
                        }});
  }
  out.push_back(std::move(b));
}

// Fig. 7.1c / 7.2c: Case III
void add_case_figure_c(std::vector<FigureSpec>& out, double Omega) {
  const bool rot = Omega > 0;
  std::vector<Series> shown{{"Hg1", "|H_{γ1}| = |Z/F_z| [m/N]", 1, false}};
  if (rot) shown.push_back({"Hg2", "|H_{γ2}| = |X/F_z| [m/N]", 2, false});
  shown.push_back({"Hg3", "|H_{γ3}| = |X/F_x| [m/N]", 3, false});
  const std::vector<std::string> hidden =
      rot ? std::vector<std::string>{"det"} : std::vector<std::string>{"Hg2"};
  std::vector<Series> secondary;
  if (rot) {
    secondary.push_back(kDetReference);
  } else {
    shown.push_back(kFreeH22Reference);
    shown.push_back({"H11", "free |H_{11}| [m/N] (reference), right axis", 7, true, true, true});
  }
  FigureSpec c =
      frf_figure(rot ? "7.2c" : "7.1c", 7, rot ? kCaption72 : kCaption71,
                 "(c) Case III: H_γ1 = Z/F_z, H_γ3 = X/F_x", Omega, shown, hidden, secondary);
  if (!rot) {
    c.checks.push_back(
        {"H_γ2 vanishes", [](const DataTable& t, const DataLookup&, const TireParams&) {
           return vanishes(t, "Hg2", "Hg1");
         }});
    c.checks.push_back(
        {"the resonances of H_γ1 sit at the antiresonances of the free H22 (all of them: "
         "errata 17)",
         [](const DataTable& t, const DataLookup&, const TireParams&) {
           return peaks_at_minima(t, "Hg1", "H22_light_abs", "H22 antiresonances");
         }});
    c.checks.push_back({"H_γ3 peaks at the antiresonances of H11",
                        [](const DataTable& t, const DataLookup&, const TireParams&) {
                          return peaks_at_minima(t, "Hg3", "H11_light_abs", "H11 antiresonances");
                        }});
  } else {
    c.checks.push_back({"the resonances of Case III sit where H11 H22 - H12 H21 = 0",
                        [](const DataTable& t, const DataLookup&, const TireParams&) {
                          return peaks_at_minima(t, "Hg1", "det_light_abs", "minima of |det|");
                        }});
  }
  out.push_back(std::move(c));
}

}  // namespace

void add_chapter6_7_figures(std::vector<FigureSpec>& out) {
  for (const double Omega : {0.0, 100.0}) {
    add_free_contact_figure(out, Omega);
    add_free_wheel_figure(out, Omega);
  }
  for (const double Omega : {0.0, 100.0}) {
    add_case_figure_a(out, Omega);
    add_case_figure_b(out, Omega);
    add_case_figure_c(out, Omega);
  }
}

}  // namespace ringtire::report
