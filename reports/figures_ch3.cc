// Chapter 3 figures: natural frequencies and modes of the ring model (Figs. 3.1-3.8).
// Parameters: Table 3.1 (preset bohm) unless the caption says otherwise; extensible ring with a
// free wheel (the model of Ch. 3), follower pressure term, rotating-frame frequencies.
#include <cmath>
#include <numbers>

#include "reports/checks.h"
#include "reports/figure.h"
#include "reports/mode_shapes.h"

namespace ringtire::report {
namespace {

using checks::num;

ModeOptions extensible_free() {
  ModeOptions o;
  o.ring = RingType::extensible;
  o.wheel = WheelType::free;
  return o;
}
ModeOptions inextensible_free() {
  ModeOptions o;
  o.ring = RingType::inextensible;
  o.wheel = WheelType::free;
  return o;
}

std::vector<std::pair<std::string, std::string>> settings(const ModeOptions& o, double Omega) {
  return {{"ring", to_string(o.ring)},
          {"wheel", to_string(o.wheel)},
          {"pressure term", to_string(o.pressure)},
          {"frequency definition", std::string(to_string(o.frame)) + " frame"},
          {"Omega", num(Omega) + " rad/s"}};
}

const char* kOmegaLabel = "natural frequency |ω_{ni}| [rad/s]";

std::string set_name(FrequencySet s) { return s == FrequencySet::low ? "low" : "high"; }
std::string fwd(const std::string& label) { return "omega_" + label + "_fwd_rad_s"; }
std::string bwd(const std::string& label) { return "omega_" + label + "_bwd_rad_s"; }

// A low set saturates once it is within this fraction of its value at the largest EA.
constexpr double kTolSaturation = 0.01;
// Monotonicity allows this fraction of the range for the root polishing noise.
constexpr double kTolMonotone = 1e-6;

CheckResult branches_differ(const DataTable& t, const std::string& label) {
  // Coriolis: at Omega > 0 the magnitude of the backward root differs from the forward root.
  // Relative split that counts as "differs": far above the root precision (about 1e-12) and below
  // the smallest physical split of these panels (the high set of n = 5 at 50 rad/s, about 3e-4).
  constexpr double kMinSplit = 1e-5;
  const auto f = checks::abs_column(t, fwd(label));
  const auto b = checks::abs_column(t, bwd(label));
  double min_split = 1e300;
  for (std::size_t i = 0; i < f.size(); ++i) {
    min_split = std::min(min_split, std::abs(f[i] - b[i]) / f[i]);
  }
  return {min_split > kMinSplit, "smallest relative split |ω+| vs |ω−|: " + num(min_split)};
}

/// Smallest EA at which the forward root is within kTolSaturation of its value at the largest EA.
double saturation_x(const std::vector<double>& x, const std::vector<double>& y) {
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (std::abs(y[i]) >= (1.0 - kTolSaturation) * std::abs(y.back())) return x[i];
  }
  return x.back();
}

/// How a natural-frequency figure draws its roots.
enum class Ordinate {
  magnitude,  ///< |ω|, the backward branch dashed (Fig. 3.6)
  with_sign,  ///< ω with its sign: the backward branch below zero (Figs. 3.1, 3.2 low set)
  split_log,  ///< two cells on log axes: ω > 0 above, ω < 0 below (the high set of 3.1, 3.2)
};

const char* kSignedLabel = "natural frequency ω_{ni} [rad/s]";

/// Makes the figure's data come from the sweep engine: the specs of engine_sweeps(s), their
/// results assembled by sweep_table(s), and one curve per column (call after f.plot is set).
void through_engine(FigureSpec& f, const SweepSpec& s, Ordinate ordinate = Ordinate::magnitude) {
  f.engine_sweeps = engine_sweeps(s);
  f.from_sweeps = [s, plot = f.plot, ordinate](const std::vector<sweeps::SweepResult>& results,
                                               const TireParams&) {
    FigureData d;
    d.table = sweep_table(s, results);
    const bool surface = !s.y_key.empty();
    Plot p = plot;
    p.surface = surface;
    Plot fwd_cell = plot, bwd_cell = plot;
    if (ordinate == Ordinate::split_log) {
      fwd_cell.title = "forward branch, ω > 0";
      bwd_cell.title = "backward branch, ω < 0";
      fwd_cell.logy = bwd_cell.logy = true;
      fwd_cell.ylabel = bwd_cell.ylabel = kSignedLabel;
      fwd_cell.xlabel = "";  // the lower cell names the shared abscissa
      // one key for both cells (the colours are the same curves), aligned plot areas
      bwd_cell.extra += "\nunset key";
      fwd_cell.extra += "\nset lmargin 11\nset rmargin 3";
      bwd_cell.extra += "\nset lmargin 11\nset rmargin 3";
      // |ω| on a reversed log axis labelled with its sign, more negative downwards; the range
      // from the data with the report's 5 % headroom (gnuplot's offsets misplace a reversed
      // log range)
      double lo = 1e300, hi = 0.0;
      for (const auto& c : sweep_columns(s)) {
        if (!c.backward) continue;
        for (double v : checks::abs_column(d.table, c.name)) {
          if (std::isfinite(v) && v > 0) lo = std::min(lo, v), hi = std::max(hi, v);
        }
      }
      if (hi > 0) {
        const double pad = std::pow(hi / lo, 0.05);
        bwd_cell.extra += "\nset yrange [" + num(hi * pad) + ":" + num(lo / pad) + "]";
      }
      bwd_cell.extra += "\nset format y '−10^{%T}'";
    }
    const auto columns = sweep_columns(s);
    const bool single_curve = columns.size() == 2;  // one quantity, both branches
    for (const auto& c : columns) {
      Curve curve;
      // Surfaces and signed plots keep the sign (the negative branch on one side, as Figs. 3.1,
      // 3.3); magnitudes show the backward branch dashed, as Fig. 3.6.
      const bool keep_sign = surface || ordinate == Ordinate::with_sign;
      const std::string y =
          keep_sign ? "(column('" + c.name + "'))" : "(abs(column('" + c.name + "')))";
      curve.using_expr = surface ? "1:2:" + y : "1:" + y;
      curve.title = c.title;
      if (ordinate != Ordinate::split_log) curve.title += c.backward ? " (−)" : " (+)";
      curve.style = c.style;
      // reference lines (the in-extensible limit) dashed on both branches, as FIGURES.md draws
      // them; in a magnitude plot of one curve the backward branch gets a colour of its own,
      // so that it shows where it lies on the forward one (the high orders of Fig. 3.4)
      curve.dashed = c.backward || c.reference;
      curve.thin = c.reference;
      if (ordinate == Ordinate::magnitude && c.backward && !c.reference && single_curve) {
        curve.style = c.style % 7 + 1;
      }
      if (ordinate == Ordinate::split_log) {
        (c.backward ? bwd_cell : fwd_cell).curves.push_back(curve);
      } else {
        p.curves.push_back(curve);
      }
    }
    if (ordinate == Ordinate::split_log) {
      d.plots = {fwd_cell, bwd_cell};
      d.rows = 2;
      d.cols = 1;
    } else {
      // (+) and (−) of one curve side by side in the key
      if (ordinate == Ordinate::with_sign) p.ylabel = kSignedLabel;
      if (ordinate == Ordinate::with_sign || surface) p.extra += "\nset key maxcols 2";
      d.plots.push_back(p);
    }
    return d;
  };
}

// ---- Fig. 3.1 -----------------------------------------------------------------------------------

/// Fig. 3.1, high set: the root grows without limit, about as sqrt(EA).
Check high_set_grows_check(const std::string& label) {
  return {"the high set grows without limit, about as sqrt(EA)",
          [label](const DataTable& t, const DataLookup&, const TireParams&) {
            // Over the last decade of EA the log-log slope tends to 1/2.
            constexpr double kTolSlope = 0.05;
            const auto x = t.column("EA_N");
            const auto y = checks::abs_column(t, fwd(label));
            const double slope = checks::loglog_slope(x, y, x.size() - 21, x.size() - 1);
            const bool rising = checks::non_decreasing(y, kTolMonotone);
            return CheckResult{rising && std::abs(slope - 0.5) < kTolSlope,
                               "d log ω / d log EA over 1e7..1e8 N: " + num(slope) +
                                   (rising ? ", monotone" : ", NOT monotone")};
          }};
}

/// Fig. 3.1, low set: the root rises with EA, then saturates at the in-extensible value.
Check low_set_saturates_check(const std::string& label, const std::string& inext) {
  return {"the low set rises with EA, then saturates at the in-extensible value",
          [label, inext](const DataTable& t, const DataLookup&, const TireParams&) {
            // At EA = 1e8 N the extensible low set is within 0.5 % of the in-extensible ring.
            constexpr double kTolLimit = 5e-3;
            const auto y = checks::abs_column(t, fwd(label));
            const auto yb = checks::abs_column(t, bwd(label));
            const auto lim = checks::abs_column(t, fwd(inext));
            const auto limb = checks::abs_column(t, bwd(inext));
            const bool rising =
                checks::non_decreasing(y, kTolMonotone) && checks::non_decreasing(yb, kTolMonotone);
            const double dev = std::abs(y.back() - lim.back()) / lim.back();
            const double devb = std::abs(yb.back() - limb.back()) / limb.back();
            return CheckResult{rising && dev < kTolLimit && devb < kTolLimit,
                               std::string(rising ? "monotone" : "NOT monotone") +
                                   "; at EA = 1e8 N: (+) " + num(y.back()) + " vs limit " +
                                   num(lim.back()) + " rad/s, (−) " + num(yb.back()) + " vs " +
                                   num(limb.back()) + " rad/s"};
          }};
}

/// Fig. 3.1, across the panels `ids` of n = 1..5: the influence of EA on the low set shrinks
/// with n, on the high set it grows.
Check ea_influence_check(const std::vector<std::string>& ids, bool low) {
  return {low ? "the influence of EA on the low set shrinks with n"
              : "the influence of EA on the high set grows with n",
          [ids, low](const DataTable&, const DataLookup& lookup, const TireParams&) {
            // Influence: relative rise of the forward root over EA = 1e4 .. 1e8 N.
            std::vector<double> infl;
            std::string detail = "relative rise over the EA range, n = 1..5:";
            for (int k = 1; k <= 5; ++k) {
              const DataTable* t = lookup(ids[static_cast<std::size_t>(k - 1)]);
              if (t == nullptr) return CheckResult{false, "panel data missing"};
              const std::string lab = "n" + std::to_string(k) + (low ? "_low" : "_high");
              infl.push_back(checks::relative_rise(checks::abs_column(*t, fwd(lab))));
              detail += ' ';
              detail += num(infl.back());
            }
            bool ok = true;
            for (std::size_t i = 1; i < infl.size(); ++i) {
              ok = ok && (low ? infl[i] < infl[i - 1] : infl[i] > infl[i - 1]);
            }
            return CheckResult{ok, detail};
          },
          {ids.begin(), ids.end() - 1}};
}

/// Fig. 3.1b: the lowest high-set frequencies at Omega = 0, against Section 3.4.2's 3500 rad/s.
std::vector<std::string> lowest_high_set_notes(const std::vector<Assignment>& extra) {
  // Section 3.4.2 quotes about 3500 rad/s for the lowest high-set frequency
  // (docs/errata.md, entries 9 and R1).
  SweepSpec base;
  const TireParams p = sweep_base(base, extra);
  std::vector<std::string> notes;
  for (int k = 0; k <= 1; ++k) {
    for (const auto& r : natural_frequencies(p, extensible_free(), k, 0.0)) {
      if (r.set == FrequencySet::high && r.branch == Branch::forward) {
        notes.push_back("Lowest high-set frequencies at Ω = 0, EA = " + num(p.EA) + " N: n = " +
                        std::to_string(k) + ": " + num(r.omega_rad_s) + " rad/s (" + num(r.f_hz()) +
                        " Hz). Section 3.4.2 says about "
                        "3500 rad/s (560 Hz); see the errata section.");
        break;
      }
    }
  }
  return notes;
}

void add_fig_3_1(std::vector<FigureSpec>& out) {
  constexpr double kOmega = 50.0;
  const char letters[] = "abcdefghij";
  for (int n = 1; n <= 5; ++n) {
    for (const FrequencySet set : {FrequencySet::low, FrequencySet::high}) {
      const int panel = 2 * (n - 1) + (set == FrequencySet::high ? 1 : 0);
      FigureSpec f;
      f.id = std::string("3.1") + letters[panel];
      f.caption = "The influence of extensional stiffness on the natural frequencies ω_ni "
                  "(Ω = 50 rad/s)";
      f.panel = "(" + std::string(1, letters[panel]) + ") n = " + std::to_string(n) + ", " +
                set_name(set) + " set";
      f.settings = settings(extensible_free(), kOmega);
      f.swept = {"EA"};
      SweepSpec s;
      s.Omega_rad_s = kOmega;
      s.x_key = "EA";
      s.x_column = "EA_N";
      s.x_values = logspace(1e4, 1e8, 81);
      const std::string label = "n" + std::to_string(n) + "_" + set_name(set);
      s.quantities.push_back({label, "extensible ring", n, set, extensible_free(), true, 1, false});
      if (set == FrequencySet::low) {
        s.quantities.push_back({"n" + std::to_string(n) + "_inext", "in-extensible limit", n,
                                FrequencySet::low, inextensible_free(), true, 8, true});
      }
      f.plot.xlabel = "extensional stiffness EA [N]";
      f.plot.ylabel = kOmegaLabel;
      f.plot.logx = true;
      f.plot.extra = "";

      f.checks.push_back({"the negative branch differs from the positive one (Coriolis)",
                          [label](const DataTable& t, const DataLookup&, const TireParams&) {
                            return branches_differ(t, label);
                          }});
      if (set == FrequencySet::high) {
        f.checks.push_back(high_set_grows_check(label));
      } else {
        const std::string inext = "n" + std::to_string(n) + "_inext";
        f.checks.push_back(low_set_saturates_check(label, inext));
      }
      if (n == 5) {
        // Cross-panel claims, checked on the n = 5 panels with the lower orders as references.
        std::vector<std::string> ids;
        for (int k = 1; k <= 5; ++k) {
          ids.push_back(std::string("3.1") + letters[2 * (k - 1) + (set == FrequencySet::high)]);
        }
        f.checks.push_back(ea_influence_check(ids, set == FrequencySet::low));
      }
      if (n == 1 && set == FrequencySet::high) {
        f.notes = lowest_high_set_notes;
      }
      through_engine(f, s, set == FrequencySet::low ? Ordinate::with_sign : Ordinate::split_log);
      out.push_back(std::move(f));
    }
  }
}

// ---- Figs. 3.2, 3.3 -----------------------------------------------------------------------------

const std::vector<double> kFoundationFamily = {2e5, 5e5, 1e6, 2e6};  // kw [N/m^2]

std::string kw_tag(double kw) { return "kw" + num(kw); }

CheckResult saturation_widens(const DataTable& t, const std::string& label,
                              const std::vector<std::string>& tags) {
  const auto x = t.column("EA_N");
  std::vector<double> sat;
  std::string detail = "EA where the (+) root reaches 99 % of its EA = 1e8 N value:";
  for (const auto& tag : tags) {
    sat.push_back(saturation_x(x, t.column("omega_" + label + "_" + tag + "_fwd_rad_s")));
    detail += ' ';
    detail += num(sat.back());
    detail += " N";
  }
  // The knee lies inside the plotted range for every kw (not already saturated at the first
  // EA), and moves to larger EA as kw grows.
  bool ok = !sat.empty() && sat.front() > x.front() && sat.back() < x.back();
  for (std::size_t i = 1; i < sat.size(); ++i) ok = ok && sat[i] > sat[i - 1];
  return {ok, detail + " (kw ascending; range " + num(x.front()) + " .. " + num(x.back()) + " N)"};
}

// Fig. 3.2a-b: the omega-EA relations for a family of foundation stiffnesses, n = 2.
void add_fig_3_2(std::vector<FigureSpec>& out) {
  for (const FrequencySet set : {FrequencySet::low, FrequencySet::high}) {
    constexpr double kOmega = 50.0;
    FigureSpec f;
    const bool low = set == FrequencySet::low;
    f.id = low ? "3.2a" : "3.2b";
    f.caption = "The influence of foundation stiffness on the ω_ni-EA relations (kv = 0.6 kw, "
                "Ω = 50 rad/s)";
    f.panel = low ? "(a) n = 2, low set" : "(b) n = 2, high set";
    f.settings = settings(extensible_free(), kOmega);
    f.settings.push_back({"kw family", "2e5, 5e5, 1e6, 2e6 N/m^2, kv = 0.6 kw"});
    f.swept = {"EA", "kw", "kv"};
    SweepSpec s;
    s.Omega_rad_s = kOmega;
    s.x_key = "EA";
    s.x_column = "EA_N";
    // from 1e2 N: the knee of the low set lies inside the range for every kw
    s.x_values = logspace(1e2, 1e8, 121);
    s.groups.clear();
    std::vector<std::string> tags;
    for (double kw : kFoundationFamily) {
      s.groups.push_back({kw_tag(kw), "k_w = " + num(kw / 1e6) + " MN/m^2", "", {{"kw", kw}}});
      tags.push_back(kw_tag(kw));
    }
    s.couplings = {{"kv", "kw", 0.6}};
    const std::string label = low ? "n2_low" : "n2_high";
    // the order is in the panel's title: the key names only the kw of each curve
    s.quantities.push_back({label, "", 2, set, extensible_free(), true, 0, false});
    f.plot.xlabel = "extensional stiffness EA [N]";
    f.plot.ylabel = kOmegaLabel;
    f.plot.logx = true;
    f.plot.extra = "";
    if (low) {
      f.checks.push_back({"larger foundation stiffness widens the EA range over which the low "
                          "set depends on EA",
                          [label, tags](const DataTable& t, const DataLookup&, const TireParams&) {
                            return saturation_widens(t, label, tags);
                          }});
    } else {
      f.checks.push_back(
          {"the high set grows without limit for every foundation stiffness",
           [label, tags](const DataTable& t, const DataLookup&, const TireParams&) {
             constexpr double kTolSlope = 0.05;  // log-log slope 1/2 at large EA
             const auto x = t.column("EA_N");
             bool ok = true;
             std::string detail = "d log ω / d log EA over 1e7..1e8 N:";
             for (const auto& tag : tags) {
               const auto y = checks::abs_column(t, "omega_" + label + "_" + tag + "_fwd_rad_s");
               const double slope = checks::loglog_slope(x, y, x.size() - 21, x.size() - 1);
               ok = ok && std::abs(slope - 0.5) < kTolSlope;
               detail += ' ';
               detail += num(slope);
             }
             return CheckResult{ok, detail};
           }});
    }
    through_engine(f, s, low ? Ordinate::with_sign : Ordinate::split_log);
    out.push_back(std::move(f));
  }
}

// Fig. 3.3: the surface omega(EA, kw), n = 3, low set.
void add_fig_3_3(std::vector<FigureSpec>& out) {
  constexpr double kOmega3 = 100.0;
  FigureSpec f;
  f.id = "3.3";
  f.caption = "Three dimensional description of the effect of foundation stiffness on the "
              "ω_ni-EA relations (kv = 0.6 kw, n = 3, Ω = 100 rad/s, low set)";
  f.settings = settings(extensible_free(), kOmega3);
  f.settings.push_back({"kv", "0.6 kw"});
  f.swept = {"EA", "kw", "kv"};
  SweepSpec s;
  s.Omega_rad_s = kOmega3;
  s.x_key = "EA";
  s.x_column = "EA_N";
  s.x_values = logspace(1e2, 1e8, 49);  // the knee inside the range for every kw
  s.y_key = "kw";
  s.y_column = "kw_N_per_m2";
  s.y_values = linspace(2e5, 2e6, 10);
  s.couplings = {{"kv", "kw", 0.6}};
  s.quantities.push_back({"n3_low", "n = 3", 3, FrequencySet::low, extensible_free(), true, 0,
                          false});
  f.plot.xlabel = "EA [N]";
  f.plot.ylabel = "k_w [MN/m^2]";
  f.plot.zlabel = "ω_{3i} [rad/s]";
  f.plot.logx = true;
  f.plot.extra = "set view 60,30";
  f.checks.push_back(
      {"larger foundation stiffness widens the EA range over which the low set depends on EA",
       [](const DataTable& t, const DataLookup&, const TireParams&) {
         const auto x = t.column("EA_N");
         const auto kw = t.column("kw_N_per_m2");
         const auto y = t.column(fwd("n3_low"));
         std::vector<double> sat;
         std::string detail = "EA of 99 % saturation for kw = 2e5 .. 2e6 N/m^2:";
         for (std::size_t b = 0; b < t.rows.size(); b += t.block_rows) {
           std::vector<double> xb(x.begin() + b, x.begin() + b + t.block_rows);
           std::vector<double> yb(y.begin() + b, y.begin() + b + t.block_rows);
           sat.push_back(saturation_x(xb, yb));
           detail += ' ';
           detail += num(sat.back());
         }
         // the knee inside the EA range for every kw, moving to larger EA with kw
         bool ok = !sat.empty() && sat.front() > x.front();
         for (std::size_t i = 1; i < sat.size(); ++i) ok = ok && sat[i] >= sat[i - 1];
         ok = ok && sat.back() > sat.front() && sat.back() < x.back();
         (void)kw;
         return CheckResult{ok, detail};
       }});
  f.checks.push_back({"the negative branch lies on one side (ω < 0), the positive on the other",
                      [](const DataTable& t, const DataLookup&, const TireParams&) {
                        const auto p = t.column(fwd("n3_low"));
                        const auto m = t.column(bwd("n3_low"));
                        bool ok = true;
                        for (std::size_t i = 0; i < p.size(); ++i) ok = ok && p[i] > 0 && m[i] < 0;
                        return CheckResult{ok, ok ? "all (+) roots > 0, all (−) roots < 0"
                                                  : "a root has the wrong sign"};
                      }});
  through_engine(f, s);
  // kw in MN/m^2 on its axis: one tick-label format (gnuplot writes 800000 beside 1x10^6)
  f.from_sweeps = [inner = f.from_sweeps](const std::vector<sweeps::SweepResult>& r,
                                          const TireParams& p) {
    FigureData d = inner(r, p);
    for (auto& c : d.plots.front().curves) c.using_expr.replace(0, 4, "1:($2/1e6):");
    return d;
  };
  out.push_back(std::move(f));
}

// ---- Fig. 3.4 -----------------------------------------------------------------------------------

/// Fig. 3.4e (n = 6, low set), against panel a (n = 2): EI barely matters for low n and
/// changes the low set for high n.
Check ei_low_and_high_order_check() {
  return {"EI barely matters for low n and changes the low set for high n",
          [](const DataTable& t, const DataLookup& lookup, const TireParams&) {
            // Relative change of the (+) root over the plotted EI = 0.01 .. 100 N m^2:
            // "barely" is below 10 % over these four decades, "changes" is more than doubling.
            constexpr double kBarely = 0.10;
            constexpr double kChanges = 1.0;
            const DataTable* t2 = lookup("3.4a");
            if (t2 == nullptr) return CheckResult{false, "panel 3.4a missing"};
            const double c2 = checks::relative_rise(checks::abs_column(*t2, fwd("n2_low")));
            const double c6 = checks::relative_rise(checks::abs_column(t, fwd("n6_low")));
            // relative_rise is (last - first) / last; as a ratio to the first value:
            const double r2 = c2 / (1.0 - c2);
            const double r6 = c6 / (1.0 - c6);
            return CheckResult{r2 < kBarely && r6 > kChanges,
                               "relative change over EI = 0.01..100 N m^2: n = 2: " + num(r2) +
                                   ", n = 6: " + num(r6)};
          },
          {"3.4a"}};
}

/// Fig. 3.4, across the panels `ids` of n = 2..10 of one set: the influence of EI on the low set
/// grows with n; the high set changes less than the low set.
Check ei_influence_check(const std::vector<std::string>& ids, bool low) {
  return {low ? "the influence of EI on the low set grows with n: barely for n = 2, a change "
                "for n >= 6"
              : "for every n the high set changes less with EI than the low set",
          [ids, low](const DataTable&, const DataLookup& lookup, const TireParams&) {
            // Same bounds as the check of panel e: "barely" below 10 % over the four decades,
            // "a change" more than doubling.
            constexpr double kBarely = 0.10;
            constexpr double kChanges = 1.0;
            const auto change = [&](const std::string& id, int order, bool low_set) {
              const DataTable* t = lookup(id);
              if (t == nullptr) return std::nan("");
              const auto y = checks::abs_column(
                  *t, fwd("n" + std::to_string(order) + (low_set ? "_low" : "_high")));
              return (y.back() - y.front()) / y.front();
            };
            std::vector<double> r_low;
            std::vector<double> r_high;
            std::string detail = std::string("relative change over EI = 0.01..100 N m^2, ") +
                                 (low ? "low" : "high") + " set, n = 2, 4, 6, 8, 10:";
            for (int i = 0; i < 5; ++i) {
              const int order = 2 * (i + 1);
              const std::string low_id = std::string("3.4") + "acegi"[i];
              r_low.push_back(change(low_id, order, true));
              if (!low) r_high.push_back(change(ids[static_cast<std::size_t>(i)], order, false));
              detail += ' ';
              detail += num(low ? r_low.back() : r_high.back());
            }
            bool ok = true;
            for (std::size_t i = 0; i < r_low.size(); ++i) {
              if (std::isnan(r_low[i]) || (!low && std::isnan(r_high[i]))) {
                return CheckResult{false, "panel data missing"};
              }
              if (low) {
                ok = ok && (i == 0 || r_low[i] > r_low[i - 1]);
                ok = ok && (i > 0 || r_low[i] < kBarely);
                ok = ok && (i < 2 || r_low[i] > kChanges);
              } else {
                ok = ok && r_high[i] < r_low[i];
              }
            }
            if (!low) {
              detail += "; low set:";
              for (double r : r_low) {
                detail += ' ';
                detail += num(r);
              }
            }
            return CheckResult{ok, detail};
          },
          low ? std::vector<std::string>(ids.begin(), ids.end() - 1)
              : std::vector<std::string>{"3.4a", "3.4b", "3.4c", "3.4d", "3.4e", "3.4f", "3.4g",
                                         "3.4h", "3.4i"}};
}

// A plotted span below this fraction of the frequency is shown on a range of this width.
constexpr double kMinRelativeSpan = 0.10;

void add_fig_3_4(std::vector<FigureSpec>& out) {
  constexpr double kOmega = 50.0;
  const char letters[] = "abcdefghij";
  // a-f as printed (n = 2, 4, 6); g-j (n = 8, 10) stand for the continuation page, whose panels
  // the text does not name (docs/report.md).
  const int orders[] = {2, 4, 6, 8, 10};
  for (int k = 0; k < 5; ++k) {
    const int n = orders[k];
    for (const FrequencySet set : {FrequencySet::low, FrequencySet::high}) {
      const int panel = 2 * k + (set == FrequencySet::high ? 1 : 0);
      FigureSpec f;
      f.id = std::string("3.4") + letters[panel];
      f.caption = "The influence of bending stiffness on the natural frequencies ω_ni "
                  "(Ω = 50 rad/s)";
      f.panel = "(" + std::string(1, letters[panel]) + ") n = " + std::to_string(n) + ", " +
                set_name(set) + " set" + (panel >= 6 ? " (the report's own panel)" : "");
      f.settings.push_back({"ordinate",
                            "|ω|: the backward (−) branch, negative in the "
                            "convention of Figs. 3.1-3.3, dashed above zero"});
      if (panel >= 6) {
        f.notes = [](const std::vector<Assignment>&) {
          return std::vector<std::string>{
              "Panels g-j (n = 8, 10) are the report's own: the thesis prints panels a-f "
              "(n = 2, 4, 6) and a continuation page whose panels its text does not name."};
        };
      }
      f.settings = settings(extensible_free(), kOmega);
      f.swept = {"EI"};
      SweepSpec s;
      s.Omega_rad_s = kOmega;
      s.x_key = "EI";
      s.x_column = "EI_N_m2";
      s.x_values = logspace(0.01, 100, 81);
      const std::string label = "n" + std::to_string(n) + "_" + set_name(set);
      s.quantities.push_back({label, "n = " + std::to_string(n), n, set, extensible_free(), true,
                              1, false});
      f.plot.xlabel = "bending stiffness EI [N m^2]";
      f.plot.ylabel = kOmegaLabel;
      f.plot.logx = true;
      f.plot.extra = "";
      if (set == FrequencySet::low && n == 6) {
        f.checks.push_back(ei_low_and_high_order_check());
      }
      if (n == 10) {
        // Across all panels of the set: the influence of EI over the plotted range, as the ratio
        // (last - first) / first of the (+) root, for n = 2, 4, ..., 10.
        const bool low = set == FrequencySet::low;
        std::vector<std::string> ids;
        for (int i = 0; i < 5; ++i) ids.push_back(std::string("3.4") + letters[2 * i + (low ? 0 : 1)]);
        f.checks.push_back(ei_influence_check(ids, low));
      }
      f.checks.push_back({"the frequencies do not decrease with EI",
                          [label](const DataTable& t, const DataLookup&, const TireParams&) {
                            const auto y = checks::abs_column(t, fwd(label));
                            const bool ok = checks::non_decreasing(y, kTolMonotone);
                            return CheckResult{ok, ok ? "monotone" : "NOT monotone"};
                          }});
      through_engine(f, s);
      // The y range spans at least ±5 % of the frequency, so that a change of a few tenths of a
      // percent (the high set) does not look like a steep rise.
      f.from_sweeps = [inner = f.from_sweeps](const std::vector<sweeps::SweepResult>& r,
                                              const TireParams& p) {
        FigureData d = inner(r, p);
        double lo = 1e300, hi = 0.0;
        for (const auto& c : d.table.columns) {
          if (c.rfind("omega_", 0) != 0) continue;
          for (double v : checks::abs_column(d.table, c)) {
            if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
          }
        }
        const double mid = 0.5 * (lo + hi);
        if (hi > lo && hi - lo < kMinRelativeSpan * mid) {
          Plot& pl = d.plots.front();
          pl.extra += "\nset yrange [" + num(mid * (1 - kMinRelativeSpan / 2)) + ":" +
                      num(mid * (1 + kMinRelativeSpan / 2)) + "]";
          pl.wide_y_range = "at least ±5 % of the frequency";
          d.notes.push_back("The frequencies change by " + num(100 * (hi - lo) / mid) +
                            " % over the plotted EI; the y axis spans ±5 % of their mean so "
                            "that the change reads as small as it is.");
        }
        return d;
      };
      out.push_back(std::move(f));
    }
  }
}

// ---- Fig. 3.5 -----------------------------------------------------------------------------------

// The (kw, kv) grid of Fig. 3.5: 1e5 .. 2e6 N/m^2 in steps of 1e5, and the kv of its slices.
constexpr double kFig35Lo = 1e5, kFig35Hi = 2e6;
constexpr int kFig35Points = 20;
const double kFig35Slices[] = {1e5, 1e6, 2e6};

void add_fig_3_5(std::vector<FigureSpec>& out) {
  constexpr double kOmega = 100.0;
  const char letters[] = "abc";
  for (int n = 2; n <= 4; ++n) {
    FigureSpec f;
    f.id = std::string("3.5") + letters[n - 2];
    f.caption = "The influence of foundation stiffnesses on natural frequencies ω_ni "
                "(Ω = 100 rad/s, low set)";
    f.panel = "(" + std::string(1, letters[n - 2]) + ") n = " + std::to_string(n);
    f.settings = settings(extensible_free(), kOmega);
    f.settings.push_back({"surface",
                          "kw and kv = 1e5 .. 2e6 N/m^2 in steps of 1e5; both "
                          "branches, the backward one below zero"});
    f.settings.push_back(
        {"lower panel (the report's own)", "slices of the surface at kv = 1e5, 1e6, 2e6 N/m^2"});
    f.swept = {"kw", "kv"};
    SweepSpec s;
    s.Omega_rad_s = kOmega;
    s.x_key = "kw";
    s.x_column = "kw_N_per_m2";
    s.x_values = linspace(kFig35Lo, kFig35Hi, kFig35Points);
    s.y_key = "kv";
    s.y_column = "kv_N_per_m2";
    s.y_values = linspace(kFig35Lo, kFig35Hi, kFig35Points);
    const std::string label = "n" + std::to_string(n) + "_low";
    s.quantities.push_back({label, "n = " + std::to_string(n), n, FrequencySet::low,
                            extensible_free(), true, 0, false});
    f.plot.xlabel = "k_w [MN/m^2]";
    f.plot.ylabel = "k_v [MN/m^2]";
    f.plot.zlabel = "ω_{" + std::to_string(n) + "i} [rad/s]";
    f.plot.extra = "set view 60,30";
    f.checks.push_back(
        {"the frequencies rise with kw and with kv; kw matters more than kv",
         [label](const DataTable& t, const DataLookup&, const TireParams&) {
           // the grid is kv-major: block j holds kw = lo .. hi at kv_j
           const std::size_t nx = t.block_rows, ny = t.rows.size() / nx;
           bool rising = true;
           double dw = 0.0, dv = 0.0;
           for (const char* b : {"fwd", "bwd"}) {
             const auto y = checks::abs_column(t, "omega_" + label + "_" + b + "_rad_s");
             for (std::size_t j = 0; j < ny; ++j) {
               for (std::size_t i = 1; i < nx; ++i) {
                 rising = rising && y[j * nx + i] >= y[j * nx + i - 1] * (1 - kTolMonotone);
                 if (j > 0)
                   rising = rising && y[j * nx + i] >= y[(j - 1) * nx + i] * (1 - kTolMonotone);
               }
             }
             if (std::string(b) == "fwd") {
               dw = y[nx - 1] - y[0];         // along kw at the smallest kv
               dv = y[(ny - 1) * nx] - y[0];  // along kv at the smallest kw
             }
           }
           return CheckResult{rising && dw > dv,
                              std::string(rising ? "both branches rise" : "NOT all rising") +
                                  " over the grid; rise of (+) over 1e5..2e6 N/m^2: along kw " +
                                  num(dw) + " rad/s, along kv " + num(dv) + " rad/s"};
         }});
    through_engine(f, s);
    const std::string fwd_col = fwd(label), bwd_col = bwd(label);
    f.from_sweeps = [inner = f.from_sweeps, fwd_col, bwd_col](
                        const std::vector<sweeps::SweepResult>& r, const TireParams& p) {
      FigureData d = inner(r, p);
      Plot& surf = d.plots.front();
      for (auto& c : surf.curves) c.using_expr = "($1/1e6):($2/1e6):" + c.using_expr.substr(4);
      // the report's own lower panel: slices of the surface at three kv
      Plot slices;
      slices.title = "slices at fixed k_v (the report's own panel)";
      slices.xlabel = "k_w [MN/m^2]";
      slices.ylabel = kSignedLabel;
      slices.extra = "set key maxcols 3";
      int style = 1;
      for (double kv : kFig35Slices) {
        const std::string on = "(abs(column('kv_N_per_m2') - " + num(kv) + ") < 1 ? ";
        for (const auto& [col, dashed] : {std::pair{fwd_col, false}, std::pair{bwd_col, true}}) {
          Curve c;
          c.using_expr = "($1/1e6):" + on + "column('" + col + "') : NaN)";
          c.title = "k_v = " + num(kv / 1e6) + " MN/m^2" + (dashed ? " (−)" : " (+)");
          c.style = style;
          c.dashed = dashed;
          slices.curves.push_back(c);
        }
        ++style;
      }
      d.plots.push_back(slices);
      d.rows = 2;
      d.cols = 1;
      d.cell_height = 380;
      return d;
    };
    out.push_back(std::move(f));
  }
}

// ---- Fig. 3.6 -----------------------------------------------------------------------------------

/// Fig. 3.6: the two branches coincide at rest and split with speed.
Check branches_split_check(const std::string& label) {
  return {"the root splits into two branches when rotating",
          [label](const DataTable& t, const DataLookup&, const TireParams&) {
            constexpr double kTolEqual = 1e-9;  // the two roots coincide at Omega = 0
            const auto p = checks::abs_column(t, fwd(label));
            const auto m = checks::abs_column(t, bwd(label));
            const double d0 = std::abs(p[0] - m[0]) / p[0];
            const double d1 = std::abs(p.back() - m.back()) / p.back();
            return CheckResult{d0 < kTolEqual && d1 > 0.01, "relative split at Ω = 0: " + num(d0) +
                                                                ", at 600 rad/s: " + num(d1)};
          }};
}

/// Fig. 3.6a: n = 1, Eq. (3.30).
Check n1_branches_check() {
  return {"for n = 1 the branches are Ω ± const, the constant of Eq. (3.30)",
          [](const DataTable& t, const DataLookup&, const TireParams& p) {
            constexpr double kTolConst = 1e-8;  // root polishing precision, relative
            // Eq. (3.30): omega = Omega +/- sqrt((2 pi R rhoA + m)(kw + kv) / (2 rhoA m))
            const double c = std::sqrt((2.0 * std::numbers::pi * p.R * p.rhoA + p.m) *
                                       (p.kw + p.kv) / (2.0 * p.rhoA * p.m));
            const auto O = t.column("Omega_rad_s");
            const auto f1 = t.column(fwd("n1_low"));
            const auto b1 = t.column(bwd("n1_low"));
            double dev = 0.0;
            for (std::size_t i = 0; i < O.size(); ++i) {
              dev = std::max(dev, std::abs(f1[i] - O[i] - c) / c);
              dev = std::max(dev, std::abs(b1[i] - O[i] + c) / c);
            }
            return CheckResult{dev < kTolConst, "Eq. (3.30) constant " + num(c) +
                                                    " rad/s; max relative deviation " + num(dev)};
          }};
}

/// Fig. 3.6b-f: the backward branch dips to the minimum of Eq. (3.32).
Check backward_minimum_check(const std::string& label, int n) {
  return {
      "one branch rises monotonically, the other dips to the minimum of Eq. (3.32) and "
      "rises",
      [label, n](const DataTable& t, const DataLookup&, const TireParams& p) {
        const double nn = n;
        const double R4 = std::pow(p.R, 4);
        // Eq. (3.32): the speed of the minimum of the backward branch
        const double k = (p.EI / R4 * (1 - nn * nn) - p.p0 * p.b / p.R) * nn * nn * (1 - nn * nn) +
                         p.kv + p.kw * nn * nn;
        const double O2 =
            4 * (1 + nn * nn) /
            (p.rhoA * std::pow(1 - nn * nn, 2) * nn * nn * (std::pow(nn, 4) - 2 * nn * nn - 3)) * k;
        const double Omin = std::sqrt(O2);
        const auto O = t.column("Omega_rad_s");
        const auto up = checks::abs_column(t, fwd(label));
        const auto dn = checks::abs_column(t, bwd(label));
        const std::size_t i = checks::argmin(dn);
        const double step = O[1] - O[0];
        // the grid minimum lies within one and a half grid steps of the exact minimum
        const bool ok = checks::non_decreasing(up, kTolMonotone) && up.back() > up.front() &&
                        i > 0 && i + 1 < dn.size() && std::abs(O[i] - Omin) <= 1.5 * step;
        return CheckResult{
            ok, "minimum of |ω−| at Ω = " + num(O[i]) +
                    " rad/s on the grid, Eq. (3.32): " + num(Omin) + " rad/s; (+) branch " +
                    (checks::non_decreasing(up, kTolMonotone) ? "monotone" : "NOT monotone")};
      }};
}

void add_fig_3_6(std::vector<FigureSpec>& out) {
  const char letters[] = "abcdef";
  for (int n = 1; n <= 6; ++n) {
    FigureSpec f;
    f.id = std::string("3.6") + letters[n - 1];
    f.caption = "The bifurcation effect of natural frequencies (ω_ni) due to rotation (low set)";
    f.panel = "(" + std::string(1, letters[n - 1]) + ") n = " + std::to_string(n);
    f.settings = settings(inextensible_free(), 0.0);
    f.settings.back() = {"Omega", "0 .. 600 rad/s (beyond the suggested 300 rad/s, so that the "
                                  "minimum of Eq. (3.32) for n = 2, at about 500 rad/s, shows)"};
    f.settings.push_back({"ordinate",
                          "|ω|: the backward (−) branch plotted as positive and "
                          "dashed, as the thesis draws it"});
    f.swept = {"Omega"};
    SweepSpec s;
    s.x_key = "Omega";
    s.x_column = "Omega_rad_s";
    s.x_values = linspace(0.0, 600.0, 241);  // beyond the suggested 300: docs/errata.md, R3
    const std::string label = "n" + std::to_string(n) + "_low";
    s.quantities.push_back({label, "n = " + std::to_string(n), n, FrequencySet::low,
                            inextensible_free(), true, 1, false});
    f.plot.xlabel = "rotating speed Ω [rad/s]";
    f.plot.ylabel = kOmegaLabel;
    f.plot.extra = "";
    if (n >= 2) {
      // Table 3.2's rows n >= 2 omit the pressure term; these curves keep the follower term.
      f.notes = [n](const std::vector<Assignment>& extra) {
        SweepSpec base;
        const TireParams p = sweep_base(base, extra);
        ModeOptions o = inextensible_free();
        const auto with = find_root(p, o, n, 0.0, FrequencySet::low, Branch::forward);
        o.pressure = PressureTerm::omitted;
        const auto without = find_root(p, o, n, 0.0, FrequencySet::low, Branch::forward);
        if (!with || !without) return std::vector<std::string>{};
        return std::vector<std::string>{
            "These curves keep the follower pressure term, as every figure of Ch. 3 does: at "
            "Ω = 0 the root is " +
            num(with->omega_rad_s) +
            " rad/s. Table 3.2's rows n ≥ 2 "
            "omit the term, as the printed values need (errata), and give " +
            num(without->omega_rad_s) + " rad/s."};
      };
    }
    f.checks.push_back(branches_split_check(label));
    f.checks.push_back(n == 1 ? n1_branches_check() : backward_minimum_check(label, n));
    through_engine(f, s);
    if (n >= 2) {
      // the dip of the backward branch, in numbers: for high orders it is a few rad/s deep
      f.from_sweeps = [inner = f.from_sweeps, label](const std::vector<sweeps::SweepResult>& r,
                                                     const TireParams& p) {
        FigureData d = inner(r, p);
        const auto O = d.table.column("Omega_rad_s");
        const auto dn = checks::abs_column(d.table, bwd(label));
        const std::size_t k = checks::argmin(dn);
        d.notes.push_back("The backward branch dips from " + num(dn.front()) +
                          " rad/s at rest to " + num(dn[k]) + " rad/s at Ω = " + num(O[k]) +
                          " rad/s (" + num(dn.front() - dn[k]) +
                          " rad/s deep; Eq. 3.32), then rises.");
        return d;
      };
    }
    out.push_back(std::move(f));
  }
}

// ---- Figs. 3.7, 3.8 -----------------------------------------------------------------------------

constexpr double kFig37Omega = 50.0;  // [rad/s]
constexpr int kShapePoints = 181;

void add_fig_3_7(std::vector<FigureSpec>& out) {
  FigureSpec f;
  f.id = "3.7";
  f.caption = "Mode shapes of the ring model";
  f.panel =
      "orders n = 1..4, forward (top) and backward (bottom) modes of the low set, "
      "Ω = 50 rad/s, t = 0";
  f.settings = settings(extensible_free(), kFig37Omega);
  std::vector<ShapeRequest> req;
  for (const Branch b : {Branch::forward, Branch::backward}) {
    for (int n = 1; n <= 4; ++n) {
      req.push_back(
          {n, FrequencySet::low, b,
           "n" + std::to_string(n) + (b == Branch::forward ? "_fwd" : "_bwd"),
           "n = " + std::to_string(n) + (b == Branch::forward ? ", forward" : ", backward")});
    }
  }
  f.engine_sweeps = {
      mode_shape_sweep(f.preset, {}, extensible_free(), kFig37Omega, req, kShapePoints)};
  f.from_sweeps = [req](const std::vector<sweeps::SweepResult>& results, const TireParams&) {
    return mode_shape_data(results.front(), req, 2, 4);
  };
  f.checks.push_back({"shapes of order n = 1..4 have n waves; forward and backward pairs",
                      [](const DataTable& t, const DataLookup&, const TireParams&) {
                        constexpr double kZero = 1e-9;  // normalized amplitude 1
                        bool ok = true;
                        std::string detail = "sign changes of w around the ring:";
                        for (int n = 1; n <= 4; ++n) {
                          for (const char* b : {"_fwd", "_bwd"}) {
                            const int c = checks::periodic_sign_changes(
                                t.column("w_n" + std::to_string(n) + b), kZero);
                            ok = ok && c == 2 * n;
                            detail += ' ';
                            detail += std::to_string(c);
                          }
                        }
                        return CheckResult{ok, detail + " (expected 2n)"};
                      }});
  out.push_back(std::move(f));
}

void add_fig_3_8(std::vector<FigureSpec>& out) {
  FigureSpec f;
  f.id = "3.8";
  f.caption = "The zeroth mode shapes of the ring model";
  f.panel =
      "breathing mode (ω_01, high set) and rotational mode (ω_02, low set), n = 0, "
      "Ω = 0";
  f.settings = settings(extensible_free(), 0.0);
  const std::vector<ShapeRequest> req = {
      {0, FrequencySet::high, Branch::forward, "breathing", "breathing mode"},
      {0, FrequencySet::low, Branch::forward, "rotational", "rotational mode"}};
  f.engine_sweeps = {mode_shape_sweep(f.preset, {}, extensible_free(), 0.0, req, kShapePoints)};
  f.from_sweeps = [req](const std::vector<sweeps::SweepResult>& results, const TireParams& p) {
    FigureData d = mode_shape_data(results.front(), req, 1, 2);
    // Eq. (3.33): the closed forms at Omega = 0, shown for comparison
    const double w01 = std::sqrt((p.EA / (p.R * p.R) - p.p0 * p.b / p.R + p.kw) / p.rhoA);
    const double w02 = std::sqrt((p.Ir + 2 * std::numbers::pi * p.rhoA * std::pow(p.R, 3)) /
                                 (p.Ir * p.rhoA) * p.kv);
    d.notes.push_back("Eq. (3.33a) ω_01 = " + num(w01) + " rad/s, Eq. (3.33b) ω_02 = " + num(w02) +
                      " rad/s.");
    return d;
  };
  f.checks.push_back(
      {"the breathing mode keeps the circle and changes the radius; the rotational mode turns "
       "the ring",
       [](const DataTable& t, const DataLookup&, const TireParams&) {
         constexpr double kTolShape = 1e-9;  // decoupled exactly at Omega = 0
         const auto wb = t.column("w_breathing");
         const auto vb = t.column("v_breathing");
         const auto wr = t.column("w_rotational");
         const auto vr = t.column("v_rotational");
         const bool ok = checks::relative_spread(wb) < kTolShape &&
                         checks::max_abs(vb) < kTolShape * checks::max_abs(wb) &&
                         checks::relative_spread(vr) < kTolShape &&
                         checks::max_abs(wr) < kTolShape * checks::max_abs(vr);
         return CheckResult{ok, "breathing: w spread " + num(checks::relative_spread(wb)) +
                                    ", |v|max " + num(checks::max_abs(vb)) +
                                    "; rotational: v spread " + num(checks::relative_spread(vr)) +
                                    ", |w|max " + num(checks::max_abs(wr))};
       }});
  out.push_back(std::move(f));
}

void add_fig_3_7_3_8(std::vector<FigureSpec>& out) {
  add_fig_3_7(out);
  add_fig_3_8(out);
}

}  // namespace

void add_chapter3_figures(std::vector<FigureSpec>& out) {
  add_fig_3_1(out);
  add_fig_3_2(out);
  add_fig_3_3(out);
  add_fig_3_4(out);
  add_fig_3_5(out);
  add_fig_3_6(out);
  add_fig_3_7_3_8(out);
}

}  // namespace ringtire::report
