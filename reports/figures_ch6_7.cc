// Chapters 6 and 7 figures: transfer functions of the free tire-wheel system (Figs. 6.2, 6.3) and
// of the boundary-condition Cases I, II, III (Figs. 7.1, 7.2). Table 3.1 tire, in-extensible ring,
// the thesis's damping (Eq. 4.9) with lambda = 0.05, N = 100 orders with the tail correction,
// frequencies 1 .. 3000 rad/s on a log grid.
#include <cmath>

#include "reports/checks.h"
#include "reports/figure.h"
#include "reports/frf_data.h"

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
  std::string title;
  int style;
  bool thin;
};

std::vector<std::pair<std::string, std::string>> frf_settings(double Omega) {
  return {{"ring", "in-extensible"},
          {"damping", "thesis, Eq. (4.9), λ = 0.05 (dampers to ground)"},
          {"orders", "n = 0..100 plus the tail correction"},
          {"frame", "non-rotating (space-fixed) frequencies"},
          {"resonance checks", "on companion series at λ = 0.002 (columns *_light_abs)"},
          {"Omega", num(Omega) + " rad/s"},
          {"points", "contact point φ = φ0 = -90°"}};
}

FigureSpec frf_figure(const std::string& id, int chapter, const std::string& caption,
                      const std::string& panel, double Omega, const std::vector<Series>& series,
                      std::vector<std::string> hidden, bool with_det) {
  FigureSpec f;
  f.id = id;
  f.chapter = chapter;
  f.caption = caption;
  f.panel = panel;
  f.settings = frf_settings(Omega);
  f.custom = [Omega, series, hidden, with_det](const std::vector<Assignment>& extra) {
    SweepSpec base;
    const TireParams p = sweep_base(base, extra);
    std::vector<std::string> fns;
    for (const auto& s : series) fns.push_back(s.fn);
    for (const auto& h : hidden) fns.push_back(h);
    FigureData d;
    d.table = frf_magnitudes(p, Omega, fns, kLo, kHi, kPoints, with_det);
    TireParams light = p;
    light.lambda = kLightLambda;
    // light-damping companions of the plotted series and of the references of the checks only
    std::vector<std::string> light_fns;
    for (const auto& s : series) light_fns.push_back(s.fn);
    for (const auto& h : hidden) {
      if (h == "H11" || h == "H22" || h == "Ha1") light_fns.push_back(h);
    }
    const DataTable t2 = frf_magnitudes(light, Omega, light_fns, kLo, kHi, kPoints, with_det);
    for (std::size_t c = 2; c < t2.columns.size(); ++c) {
      std::string name = t2.columns[c];
      name.insert(name.size() - 4, "_light");  // H22_abs -> H22_light_abs
      d.table.columns.push_back(name);
      for (std::size_t r = 0; r < t2.rows.size(); ++r) d.table.rows[r].push_back(t2.rows[r][c]);
    }
    Plot plot;
    plot.xlabel = "frequency ω [rad/s]";
    plot.ylabel = "receptance magnitude |H|";
    plot.logx = true;
    plot.logy = true;
    plot.extra = "set key outside right top width 2\nset xrange [1:3000]";
    for (const auto& s : series) {
      plot.curves.push_back({"1:(column('" + s.fn + "_abs'))", s.title, s.style, false, s.thin,
                             false, ""});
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

}  // namespace

void add_chapter6_7_figures(std::vector<FigureSpec>& out) {
  const std::string c62 = "Transfer functions of a free, non-rotating tire-wheel system";
  const std::string c63 = "Transfer functions of a free, rotating tire-wheel system";
  const std::vector<Series> contact = {{"H11", "|H_{11}| [m/N]", 1, false},
                                       {"H22", "|H_{22}| [m/N]", 2, false}};
  const std::vector<Series> wheel = {{"H13", "|H_{13}| = |H_{31}| [m/(N m)]", 1, false},
                                     {"H14", "|H_{14}| [m/N]", 2, false},
                                     {"H25", "|H_{25}| [m/N]", 3, false},
                                     {"H33", "|H_{33}| [rad/(N m)]", 4, false},
                                     {"H44", "|H_{44}| = |H_{55}| [m/N]", 5, false}};
  for (const double Omega : {0.0, 100.0}) {
    const bool rot = Omega > 0;
    FigureSpec a = frf_figure(rot ? "6.3a" : "6.2a", 6, rot ? c63 : c62,
                              rot ? "(a) contact point, Ω = 100 rad/s" : "(a) contact point",
                              Omega,
                              rot ? std::vector<Series>{contact[0], contact[1],
                                                        {"H12", "|H_{12}| = |H_{21}| [m/N]", 3,
                                                         false}}
                                  : contact,
                              rot ? std::vector<std::string>{"H21"}
                                  : std::vector<std::string>{"H12", "H21"},
                              false);
    a.checks.push_back({"the driving-point functions at the contact point have many peaks",
                        [](const DataTable& t, const DataLookup&, const TireParams&) {
                          const auto r11 = peak_count(t, "H11", 3, 1000, "at least 3");
                          const auto r22 = peak_count(t, "H22", 5, 1000, "at least 5");
                          return CheckResult{r11.pass && r22.pass, r11.detail + "; " + r22.detail};
                        }});
    if (!rot) {
      a.checks.push_back({"H12 = 0 at Ω = 0",
                          [](const DataTable& t, const DataLookup&, const TireParams&) {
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
             const auto n0 =
                 local_maxima(col(*t0, "omega_rad_s"), col(*t0, "H22_light_abs")).size();
             return CheckResult{n1 > n0, "H22 resonances: " + std::to_string(n1) +
                                             " at 100 rad/s, " + std::to_string(n0) + " at 0"};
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

    FigureSpec b = frf_figure(rot ? "6.3b" : "6.2b", 6, rot ? c63 : c62,
                              rot ? "(b) wheel and cross functions, Ω = 100 rad/s"
                                  : "(b) wheel and cross functions",
                              Omega, wheel, {"H31", "H41", "H52", "H55"}, false);
    b.checks.push_back(
        {rot ? "the wheel and cross functions keep one main resonance each"
             : "the wheel functions and the cross functions have one resonance each",
         [rot](const DataTable& t, const DataLookup&, const TireParams&) {
           bool ok = true;
           std::string detail;
           for (const char* fn : {"H13", "H14", "H25", "H33", "H44"}) {
             const auto r = peak_count(t, fn, 1, rot ? 3 : 1, rot ? "1 to 3" : "exactly 1");
             ok = ok && r.pass;
             detail += (detail.empty() ? "" : "; ") + r.detail;
           }
           return CheckResult{ok, detail};
         }});
    b.checks.push_back({"H44 = H55 and |H41| = |H52|",
                        [](const DataTable& t, const DataLookup&, const TireParams&) {
                          constexpr double kTolSym = 1e-10;
                          double dev = 0.0;
                          const auto a44 = col(t, "H44_abs"), a55 = col(t, "H55_abs");
                          const auto a41 = col(t, "H41_abs"), a52 = col(t, "H52_abs");
                          for (std::size_t i = 0; i < a44.size(); ++i) {
                            dev = std::max(dev, std::abs(a44[i] - a55[i]) / a44[i]);
                            dev = std::max(dev, std::abs(a41[i] - a52[i]) / a41[i]);
                          }
                          return CheckResult{dev < kTolSym, "largest relative difference " +
                                                                num(dev)};
                        }});
    out.push_back(std::move(b));
  }

  // ---- Chapter 7 ---------------------------------------------------------------------------------
  const std::string c71 = "Transfer functions of the non-rotating tire-wheel system under "
                          "various boundary conditions (Ω = 0)";
  const std::string c72 = "Transfer functions of the rotating tire-wheel system under various "
                          "boundary conditions (Ω = 100 rad/s)";
  for (const double Omega : {0.0, 100.0}) {
    const bool rot = Omega > 0;
    const std::string pre = rot ? "7.2" : "7.1";
    const std::string cap = rot ? c72 : c71;
    const std::string ref_title = "free |H_{22}| (reference)";
    // Case I
    FigureSpec a = frf_figure(
        pre + "a", 7, cap, "(a) Case I: H_α1 = Z/W", Omega,
        rot ? std::vector<Series>{{"Ha1", "|H_{α1}| = |Z/W|", 1, false},
                                  {"Ha2", "|H_{α2}| = |X/W|", 2, false},
                                  {"H22", ref_title, 8, true}}
            : std::vector<Series>{{"Ha1", "|H_{α1}| = |Z/W|", 1, false}, {"H22", ref_title, 8, true}},
        rot ? std::vector<std::string>{} : std::vector<std::string>{"Ha2"}, rot);
    // Case II
    FigureSpec b = frf_figure(
        pre + "b", 7, cap, "(b) Case II: H_β1 = F_z/W", Omega,
        rot ? std::vector<Series>{{"Hb1", "|H_{β1}| = |F_z/W| [N/m]", 1, false},
                                  {"Hb2", "|H_{β2}| = |F_x/W| [N/m]", 2, false},
                                  {"Hb3", "|H_{β3}| = |Θ_r/W| [rad/m]", 3, false}}
            : std::vector<Series>{{"Hb1", "|H_{β1}| = |F_z/W| [N/m]", 1, false}},
        rot ? std::vector<std::string>{"H22"} : std::vector<std::string>{"Hb2", "Hb3", "H22", "Ha1"},
        false);
    // Fig. 7.2b's claim (resonances where alpha44 alpha55 - alpha45 alpha54 = 0) needs the
    // alpha_ij of Eq. (7.14), which solver/synthesis.h does not expose; it is not checked here.
    // Case III
    FigureSpec c = frf_figure(
        pre + "c", 7, cap, "(c) Case III: H_γ1 = Z/F_z, H_γ3 = X/F_x", Omega,
        rot ? std::vector<Series>{{"Hg1", "|H_{γ1}| = |Z/F_z| [m/N]", 1, false},
                                  {"Hg2", "|H_{γ2}| = |X/F_z| [m/N]", 2, false},
                                  {"Hg3", "|H_{γ3}| = |X/F_x| [m/N]", 3, false}}
            : std::vector<Series>{{"Hg1", "|H_{γ1}| = |Z/F_z| [m/N]", 1, false},
                                  {"Hg3", "|H_{γ3}| = |X/F_x| [m/N]", 3, false}},
        rot ? std::vector<std::string>{} : std::vector<std::string>{"Hg2", "H22", "H11"}, rot);
    if (!rot) {
      a.checks.push_back({"H_α2 vanishes", [](const DataTable& t, const DataLookup&,
                                              const TireParams&) { return vanishes(t, "Ha2", "Ha1"); }});
      a.checks.push_back({"the resonances of H_α1 sit at the antiresonances of the free H22",
                          [](const DataTable& t, const DataLookup&, const TireParams&) {
                            return peaks_at_minima(t, "Ha1", "H22_light_abs", "H22 antiresonances");
                          }});
      b.checks.push_back({"H_β2 and H_β3 vanish",
                          [](const DataTable& t, const DataLookup&, const TireParams&) {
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
                                    num(pb.front()) + " rad/s; distance of the 2nd / last H_β1 "
                                    "peak to an H22 antiresonance: " + num(d_first) + " / " +
                                    num(d_last)};
           }});
      c.checks.push_back({"H_γ2 vanishes", [](const DataTable& t, const DataLookup&,
                                              const TireParams&) { return vanishes(t, "Hg2", "Hg1"); }});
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
      a.checks.push_back({"the resonances of Case I sit where H11 H22 - H12 H21 = 0",
                          [](const DataTable& t, const DataLookup&, const TireParams&) {
                            return peaks_at_minima(t, "Ha1", "det_light_abs", "minima of |det|");
                          }});
      c.checks.push_back({"the resonances of Case III sit where H11 H22 - H12 H21 = 0",
                          [](const DataTable& t, const DataLookup&, const TireParams&) {
                            return peaks_at_minima(t, "Hg1", "det_light_abs", "minima of |det|");
                          }});
    }
    out.push_back(std::move(a));
    out.push_back(std::move(b));
    out.push_back(std::move(c));
  }
}

}  // namespace ringtire::report
