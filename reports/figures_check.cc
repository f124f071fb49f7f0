// The report section "Independent check" (beyond the thesis): the modal n-series against the
// direct finite-difference solver of solver/include/ringtire/direct.h (docs/direct-solver.md).
//   X.1  overlay of the Case I/II/III functions by both solvers, from two engine sweeps (a modal
//        one and a direct one, `ringtire sweep` specs written beside the figure)
//   X.2  a finite contact patch against the point contact (direct solver), from one engine sweep
//        (the frf quantity with solver = "direct" and the frf_patch quantity)
//   table X.1  convergence of the direct solver with the grid: error and observed order
// Both solvers carry the same damping: the local dashpots of lambda (modal DampingModel::local,
// direct relative_damping), the exact counterparts of each other.
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "reports/checks.h"
#include "reports/figure.h"
#include "reports/frf_data.h"
#include "reports/tables.h"
#include <ringtire/direct.h>
#include "reports/direct_report.h"

namespace ringtire::report {
namespace {

using checks::num;
using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

// ---- X.1: modal vs direct overlay ---------------------------------------------------------------

constexpr double kOverlayOmega = 100.0;  // [rad/s]
// Grids of the direct sweep: M = 360 and 720, and their Richardson value (4 fine - coarse) / 3.
constexpr int kCoarseGrid = 360;
constexpr int kFineGrid = 720;
// Away from resonances (more than 10 % in frequency from every extremum of the modal |H|) the
// Richardson value of M = 360/720 is within 5e-4 of the modal sum up to 600 rad/s (measured: at
// most 1.6e-4) and within 1e-2 above (measured: 4.5e-3 at 860 rad/s): its error is O(h^4 n^4) for
// the dominant order n, which grows with frequency (n ~ 10 near 900 rad/s); at resonances the
// discrete poles are shifted by O(h^2) relative to the damping width.
constexpr double kTolOverlay = 5e-4;
constexpr double kTolOverlayHigh = 1e-2;
constexpr double kOverlayBand = 600.0;  // [rad/s]
constexpr double kResonanceMargin = 0.10;
// The extrapolation gains at least this factor over M = 720 alone in the median over the
// frequencies away from resonances (measured: 70 to 100).
constexpr double kRichardsonGain = 10.0;

const char* const kOverlayFunctions[] = {"Ha1", "Hb1", "Hg1"};

// A sweep of the independent-check figures: the extensible ring with local damping on the
// Bohm tire, at speed Omega, on a log grid.
sweeps::SweepSpec check_sweep(const std::string& title, double Omega_rad_s, double lo, double hi,
                              std::size_t count) {
  ParamSource base;
  base.preset = "bohm";
  sweeps::SweepSpec s = sweeps::make_sweep_spec("independent check", base);
  s.title = title;
  s.model.ring = RingType::extensible;
  s.model.damping = "local";
  s.model.Omega_rad_s = Omega_rad_s;
  sweeps::set_frequency_grid(s, "rad/s",
                             sweeps::range_values(sweeps::AxisKind::log, lo, hi, count));
  return s;
}

sweeps::SweepSpec overlay_spec(bool direct) {
  sweeps::SweepSpec s =
      check_sweep("Independent check, Fig. X.1: the Case I/II/III functions by the " +
                      std::string(direct ? "direct finite-difference solver (M = 360 and 720)"
                                         : "modal n-series (N = 400 + tail)"),
                  100.0, 10.0, 1000.0, 61);
  s.model.modes = 400;
  const std::vector<std::string> fns(std::begin(kOverlayFunctions), std::end(kOverlayFunctions));
  if (!direct) {
    sweeps::add_quantity(s, "frf", "", {{"functions", fns}});
  } else {
    for (const auto& [name, grid] :
         {std::pair{"coarse", kCoarseGrid}, std::pair{"fine", kFineGrid}}) {
      sweeps::add_quantity(s, "frf", name,
                           {{"solver", "direct"}, {"grid", grid}, {"functions", fns}});
    }
  }
  sweeps::finish_sweep_spec(s);
  return s;
}

cd value(const sweeps::ResultDataset& d, std::size_t k) {
  if (d.status.at(0) != 0) return {NAN, NAN};
  return {d.re(0, k), d.im(0, k)};
}

FigureData overlay_data(const std::vector<sweeps::SweepResult>& r, const TireParams&) {
  const sweeps::SweepResult& modal = r.at(0);
  const sweeps::SweepResult& direct = r.at(1);
  FigureData d;
  d.table.columns = {"omega_rad_s", "f_hz"};
  for (const char* fn : kOverlayFunctions) {
    for (const char* c : {"_modal_abs", "_direct_abs", "_direct_M720_abs", "_rel_err",
                          "_M720_rel_err"}) {
      d.table.columns.push_back(std::string(fn) + c);
    }
  }
  for (std::size_t k = 0; k < modal.frequencies_rad_s.size(); ++k) {
    const double w = modal.frequencies_rad_s[k];
    std::vector<double> row{w, w / (2.0 * kPi)};
    for (const char* fn : kOverlayFunctions) {
      const cd m = value(modal.dataset(fn), k);
      const cd c = value(direct.dataset(std::string("coarse_") + fn), k);
      const cd f = value(direct.dataset(std::string("fine_") + fn), k);
      const cd x = (4.0 * f - c) / 3.0;  // Richardson, second-order scheme
      row.insert(row.end(), {std::abs(m), std::abs(x), std::abs(f), std::abs(x - m) / std::abs(m),
                             std::abs(f - m) / std::abs(m)});
    }
    d.table.add_row(row);
  }
  // one cell per function, each on its own axis and unit; the direct values as open markers
  // on every 6th frequency, so that the modal line shows through
  const char* symbol[] = {"|H_{α1}| = |Z/W| [-]", "|H_{β1}| = |F_z/W| [N/m]",
                          "|H_{γ1}| = |Z/F_z| [m/N]"};
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string fn = kOverlayFunctions[i];
    Plot p;
    p.title = std::string("Case ") + (i == 0 ? "I" : i == 1 ? "II" : "III");
    p.xlabel = i == 2 ? "frequency ω [rad/s]" : "";
    p.ylabel = symbol[i];
    p.logx = true;
    p.logy = true;
    // one key, in the first cell: the line is the modal n-series, the circles the direct solver
    p.extra = std::string("set xrange [10:1000]\nset lmargin 11\nset mytics 10\n") +
              (i == 0 ? "set key maxcols 2" : "unset key");
    Curve modal_line;
    modal_line.using_expr = "1:(column('" + fn + "_modal_abs'))";
    modal_line.title = "modal n-series";
    modal_line.style = static_cast<int>(i) + 1;
    Curve direct_points;
    direct_points.using_expr = "1:(int($0) % 6 == 0 ? column('" + fn + "_direct_abs') : NaN)";
    direct_points.title = "direct solver";
    direct_points.style = static_cast<int>(i) + 1;
    direct_points.with = "points pt 6 ps 0.9";
    p.curves = {modal_line, direct_points};
    const auto m = d.table.column(fn + "_modal_abs");
    const auto [lo, hi] = std::minmax_element(m.begin(), m.end());
    if (const std::string tics = narrow_log_tics("y", *lo, *hi); !tics.empty()) {
      p.extra += "\n" + tics;
    }
    d.plots.push_back(p);
  }
  d.rows = 3;
  d.cols = 1;
  d.cell_height = 250;
  d.notes.push_back("Direct: Richardson value (4 H(M=720) − H(M=360)) / 3 of the second-order "
                    "scheme; modal: N = 400 orders plus the tail; both with the local dashpots of "
                    "λ = 0.05.");
  return d;
}

/// The values of column `err` on the rows with lo <= omega <= hi that are more than
/// kResonanceMargin away from every local extremum of column `mag` (NaN as +inf).
std::vector<double> away_from_resonances(const DataTable& t, const std::string& mag,
                                         const std::string& err, double lo, double hi) {
  const auto x = t.column("omega_rad_s");
  const auto y = t.column(mag);
  auto ext = local_maxima(x, y);
  const auto mins = local_minima(x, y);
  ext.insert(ext.end(), mins.begin(), mins.end());
  const auto e = t.column(err);
  std::vector<double> out;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i] < lo || x[i] > hi) continue;
    bool near = false;
    for (double r : ext) near = near || std::abs(x[i] - r) <= kResonanceMargin * r;
    if (!near) out.push_back(std::isnan(e[i]) ? INFINITY : e[i]);
  }
  return out;
}

double largest(const std::vector<double>& v) {
  return v.empty() ? INFINITY : *std::max_element(v.begin(), v.end());
}

FigureSpec overlay_figure() {
  FigureSpec f;
  f.id = "X.1";
  f.chapter = 10;
  f.caption = "Modal n-series against the direct finite-difference solver: Case I, II, III "
              "functions of the rotating tire (beyond the thesis)";
  f.panel = "Ω = 100 rad/s, |H_α1| = |Z/W|, |H_β1| = |F_z/W|, |H_γ1| = |Z/F_z|";
  f.settings = {{"ring", "extensible (EA of Table 3.1)"},
                {"damping", "local: dashpots 2λ√(ρA kw), 2λ√(ρA kv) along the sidewall, λ = 0.05"},
                {"modal", "N = 400 orders plus the tail, Cases by the generic synthesis (7.13)"},
                {"direct", "M = 360 and 720, order 2, Richardson extrapolation; constraints of "
                           "Table 7.1 imposed directly"},
                {"Omega", num(kOverlayOmega) + " rad/s"},
                {"data", "two sweeps of the sweep engine (solver = modal, solver = direct)"}};
  f.engine_sweeps = {overlay_spec(false), overlay_spec(true)};
  f.from_sweeps = overlay_data;
  for (const char* fn_c : kOverlayFunctions) {
    const std::string fn = fn_c;
    f.checks.emplace_back(
        "the direct solver agrees with the modal sum for " + fn + " away from resonances: within " +
            num(kTolOverlay) + " up to " + num(kOverlayBand) + " rad/s, " + num(kTolOverlayHigh) +
            " above",
        [fn](const DataTable& t, const DataLookup&, const TireParams&) -> CheckResult {
          const auto lo = away_from_resonances(t, fn + "_modal_abs", fn + "_rel_err", 0.0,
                                               kOverlayBand);
          const auto hi = away_from_resonances(t, fn + "_modal_abs", fn + "_rel_err",
                                               kOverlayBand, INFINITY);
          return {lo.size() > 10 && !hi.empty() && largest(lo) < kTolOverlay &&
                      largest(hi) < kTolOverlayHigh,
                  "largest relative difference " + num(largest(lo)) + " over " +
                      std::to_string(lo.size()) + " frequencies below, " + num(largest(hi)) +
                      " over " + std::to_string(hi.size()) + " above"};
        });
  }
  f.checks.emplace_back(
      "refining the grid approaches the modal sum: away from resonances the Richardson value is "
      "closer than M = 720 alone at every frequency, and " + num(kRichardsonGain) +
          " times closer in the median",
      [](const DataTable& t, const DataLookup&, const TireParams&) -> CheckResult {
        bool pass = true;
        std::string detail = "median gain";
        for (const char* fn_c : kOverlayFunctions) {
          const std::string fn = fn_c;
          const auto x = away_from_resonances(t, fn + "_modal_abs", fn + "_rel_err", 0.0, INFINITY);
          const auto f =
              away_from_resonances(t, fn + "_modal_abs", fn + "_M720_rel_err", 0.0, INFINITY);
          std::vector<double> gain;
          for (std::size_t i = 0; i < x.size(); ++i) {
            gain.push_back(x[i] > 0.0 ? f[i] / x[i] : INFINITY);
            pass = pass && x[i] < f[i];
          }
          std::sort(gain.begin(), gain.end());
          const double median = gain.empty() ? 0.0 : gain[gain.size() / 2];
          pass = pass && median >= kRichardsonGain;
          detail += " " + fn + " " + num(median);
        }
        return {pass, detail};
      });
  return f;
}

// ---- X.2: finite patch against the point contact ----------------------------------------------

constexpr int kPatchGrid = 360;  // h = 1 degree
constexpr double kPatchHalfWidthDeg = 5.0;
// The shrinking patches: total tread stiffness k2 R L = 1e10 N/m radially and tangentially, 5e4
// times the ring's local radial stiffness, over 9, 3 and 1 grid cells.
constexpr double kStiffTotal = 1e10;  // [N/m]
const int kStiffCells[] = {9, 3, 1};
// One cell: a penalty form of the point constraint V = 0, W prescribed; tests/direct_patch_test.cc
// asserts 2e-3 at M = 720 for Cases I and II.
constexpr double kTolOneCell = 2e-3;
// Static Fz/W of the Bohm patch at 1 rad/s (Richardson value of M = 360 and 720, the curve plotted)
// against the Gauss-Fourier static solve: the remaining grid error O(h^4) plus
// (omega/omega_1)^2 ~ 4e-6; M = 360 alone is 7.5e-3 off.
constexpr double kTolStatic = 5e-4;
constexpr double kPatchLo = 1.0, kPatchHi = 1000.0;  // [rad/s]
constexpr int kPatchPoints = 37;

ContactPatch bohm_patch(const TireParams& p) {
  ContactPatch c;
  c.phi_f_rad = -kPatchHalfWidthDeg * kDeg;
  c.phi_r_rad = kPatchHalfWidthDeg * kDeg;
  c.k2 = p.k2;
  c.kt = p.k2;
  c.tangential_tied = true;
  return c;
}

// The sweep of Fig. X.2: the point contact (frf, solver = "direct") and the patches (frf_patch)
// on one frequency grid; the Bohm patch on M and 2M for its Richardson value.
sweeps::SweepSpec patch_spec() {
  sweeps::SweepSpec s = check_sweep(
      "Independent check, Fig. X.2: a finite contact patch of tread springs against the point "
      "contact, direct finite-difference solver (M = " +
          std::to_string(kPatchGrid) +
          ", the Bohm patch also M = " + std::to_string(2 * kPatchGrid) + ")",
      0.0, kPatchLo, kPatchHi, kPatchPoints);
  const std::vector<std::string> point_fns = {"Hb1", "Ha1"};
  const std::vector<std::string> patch_fns = {"Fz", "Z"};
  sweeps::add_quantity(s, "frf", "point",
                       {{"solver", "direct"}, {"grid", kPatchGrid}, {"functions", point_fns}});
  const std::vector<double> patch = {-kPatchHalfWidthDeg, kPatchHalfWidthDeg};
  for (const auto& [name, M] :
       {std::pair{"bohm", kPatchGrid}, std::pair{"bohm_fine", 2 * kPatchGrid}}) {
    sweeps::add_quantity(
        s, "frf_patch", name,
        {{"patch", patch}, {"tangential_tread", "tied"}, {"grid", M}, {"functions", patch_fns}});
  }
  for (int cells : kStiffCells) {
    sweeps::add_quantity(s, "frf_patch", "stiff" + std::to_string(cells),
                         {{"patch_cells", cells},
                          {"total_tread_stiffness", kStiffTotal},
                          {"tangential_tread", "tied"},
                          {"grid", kPatchGrid},
                          {"functions", patch_fns}});
  }
  sweeps::finish_sweep_spec(s);
  return s;
}

FigureData patch_data(const std::vector<sweeps::SweepResult>& r, const TireParams& p) {
  const sweeps::SweepResult& s = r.at(0);
  FigureData d;
  d.table.columns = {"omega_rad_s", "f_hz", "point_Hb1_abs", "point_Ha1_abs", "bohm_Fz_re",
                     "bohm_Fz_abs", "bohm_Z_abs"};
  for (int cells : kStiffCells) {
    const std::string c = "stiff" + std::to_string(cells);
    for (const char* suffix : {"_Fz_abs", "_Z_abs", "_Fz_rel_diff", "_Z_rel_diff"}) {
      d.table.columns.push_back(c + suffix);
    }
  }
  for (std::size_t k = 0; k < s.frequencies_rad_s.size(); ++k) {
    const double w = s.frequencies_rad_s[k];
    const cd Hb1 = value(s.dataset("point_Hb1"), k);
    const cd Ha1 = value(s.dataset("point_Ha1"), k);
    std::vector<double> row{w, w / (2.0 * kPi), std::abs(Hb1), std::abs(Ha1)};
    // Bohm patch: Richardson value of M = 360 and 720 (second-order scheme)
    const cd bFz =
        (4.0 * value(s.dataset("bohm_fine_Fz"), k) - value(s.dataset("bohm_Fz"), k)) / 3.0;
    const cd bZ = (4.0 * value(s.dataset("bohm_fine_Z"), k) - value(s.dataset("bohm_Z"), k)) / 3.0;
    row.insert(row.end(), {bFz.real(), std::abs(bFz), std::abs(bZ)});
    for (int cells : kStiffCells) {
      const std::string c = "stiff" + std::to_string(cells);
      const cd Fz = value(s.dataset(c + "_Fz"), k);
      const cd Z = value(s.dataset(c + "_Z"), k);
      // the road moves along W (down, as W of Table 7.1): Z/W -> Ha1, Fz/W -> Hb1
      row.insert(row.end(), {std::abs(Fz), std::abs(Z), std::abs(Fz - Hb1) / std::abs(Hb1),
                             std::abs(Z - Ha1) / std::abs(Ha1)});
    }
    d.table.add_row(row);
  }
  Plot a;
  a.title = "fixed axle";
  a.xlabel = "frequency ω [rad/s]";
  a.ylabel = "|F_z/W| [N/m]";
  a.logx = true;
  a.logy = true;
  a.extra = "set xrange [1:1000]";
  a.curves = {
      {"1:(column('point_Hb1_abs'))", "point contact |H_{β1}|", 1, false, false, false, ""},
      {"1:(column('bohm_Fz_abs'))", "patch ±5°, Bohm tread k_2", 2, false, false, false, ""},
      {"1:(column('stiff9_Fz_abs'))", "stiff patch, 9 cells", 3, true, false, false, ""},
      {"1:(column('stiff1_Fz_abs'))", "stiff patch, 1 cell", 4, false, false, true, ""}};
  Plot b = a;
  b.title = "free axle";
  b.ylabel = "|Z/W| [-]";
  b.extra = "set xrange [1:1000]";
  b.curves = {{"1:(column('point_Ha1_abs'))", "point contact |H_{α1}|", 1, false, false, false, ""},
              {"1:(column('bohm_Z_abs'))", "patch ±5°, Bohm tread k_2", 2, false, false, false, ""},
              {"1:(column('stiff9_Z_abs'))", "stiff patch, 9 cells", 3, true, false, false, ""},
              {"1:(column('stiff1_Z_abs'))", "stiff patch, 1 cell", 4, false, false, true, ""}};
  d.plots = {a, b};
  d.rows = 1;
  d.cols = 2;
  const double pf = std::abs(d.table.rows.front()[d.table.col("point_Hb1_abs")]);
  const double bf = std::abs(d.table.rows.front()[d.table.col("bohm_Fz_abs")]);
  d.notes.push_back("At 1 rad/s the ±5° patch with Bohm's tread (k_2 R L = " +
                    num(p.k2 * p.R * 10.0 * kDeg) + " N/m in series with the ring) is " +
                    num(100.0 * (bf - pf) / pf) + " % stiffer in Fz/W than the point contact.");
  return d;
}

FigureSpec patch_figure() {
  FigureSpec f;
  f.id = "X.2";
  f.chapter = 10;
  f.caption = "A finite contact patch of tread springs against the point contact (Cases I and "
              "II), direct solver (beyond the thesis, Sections 7.6 and 9.2)";
  f.panel = "Ω = 0, road displacement W under the patch";
  f.settings = {{"ring", "extensible, direct solver M = 360 (order 2)"},
                {"damping", "local dashpots of λ = 0.05"},
                {"patch", "±5° with the tread k_2 of Table 3.1 (radial and tangential, tied); "
                          "Richardson value of M = 360 and 720"},
                {"stiff patches", "k_2 R L = 1e10 N/m over 9, 3, 1 grid cells"},
                {"data", "one sweep of the sweep engine (frf with solver = direct, frf_patch)"}};
  f.engine_sweeps = {patch_spec()};
  f.from_sweeps = patch_data;
  f.checks.emplace_back(
      "a stiff patch tends to the point contact as it shrinks (9 → 3 → 1 cells)",
      [](const DataTable& t, const DataLookup&, const TireParams&) -> CheckResult {
        std::vector<double> worst;
        std::string detail = "largest relative difference to Hb1 / Ha1:";
        for (int cells : kStiffCells) {
          const std::string s = "stiff" + std::to_string(cells);
          double m = 0.0;
          for (const char* c : {"_Fz_rel_diff", "_Z_rel_diff"}) {
            for (double v : t.column(s + c)) m = std::max(m, std::isnan(v) ? INFINITY : v);
          }
          worst.push_back(m);
          detail += " " + std::to_string(cells) + " cells " + num(m);
        }
        return {worst[0] > worst[1] && worst[1] > worst[2] && worst[2] < kTolOneCell, detail};
      });
  f.checks.emplace_back(
      "the static Fz/W of the patch equals an independent static solve (Gauss-Fourier)",
      [](const DataTable& t, const DataLookup&, const TireParams& p) -> CheckResult {
        const double direct = t.rows.front()[t.col("bohm_Fz_re")];
        const double ref = patch_static_fz_fourier(p, bohm_patch(p), 24, 4000);
        const double rel = std::abs(direct - ref) / std::abs(ref);
        return {rel < kTolStatic, "direct at " + num(t.rows.front()[0]) + " rad/s " + num(direct) +
                                      " N/m, static solve " + num(ref) + " N/m, relative " +
                                      num(rel)};
      });
  return f;
}

}  // namespace

void add_independent_check_figures(std::vector<FigureSpec>& out) {
  out.push_back(overlay_figure());
  out.push_back(patch_figure());
}

// ---- table X.1: convergence of the direct solver -------------------------------------------------

ReportTable independent_check_table(const std::vector<Assignment>& extra) {
  ParamSource source;  // the default tire, preset bohm
  source.overrides = extra;
  const TireParams p = build_params(source);
  const std::vector<int> grids{180, 360, 720};
  const std::vector<double> omegas{150.0, 420.0};
  const std::vector<std::string> fns{"H11", "H12", "H22", "Ha1", "Ha2", "Hb1", "Hb2", "Hb3",
                                     "Hg1", "Hg3"};
  const auto rows = direct_convergence_table(p, kOverlayOmega, omegas, grids, fns, true);
  ReportTable t;
  t.id = "X.1";
  t.title = "Convergence of the direct solver to the modal n-series with the grid: relative error "
            "and observed order (beyond the thesis)";
  t.settings = {{"tire", "Table 3.1 (bohm), extensible ring, Ω = 100 rad/s"},
                {"damping", "local dashpots of λ = " + num(p.lambda) + " in both solvers"},
                {"modal", "N = 400 orders plus the tail (reference)"},
                {"direct", "second-order central differences on M points"}};
  t.header = {"function", "ω [rad/s]"};
  for (int M : grids) t.header.push_back("error M=" + std::to_string(M));
  for (std::size_t g = 1; g < grids.size(); ++g) {
    t.header.push_back("order " + std::to_string(grids[g - 1]) + "→" + std::to_string(grids[g]));
  }
  t.data.columns = {"function_index", "omega_rad_s", "grid", "rel_error", "observed_order"};
  t.data.units = {{"function_index",
                   "- (0 = H11, 1 = H12, 2 = H22, 3 = Ha1, 4 = Ha2, 5 = Hb1, 6 = Hb2, "
                   "7 = Hb3, 8 = Hg1, 9 = Hg3)"},
                  {"grid", "- (points M around the ring)"},
                  {"rel_error", "- (relative)"},
                  {"observed_order", "- (log2 of the error ratio per grid doubling)"}};
  const auto fmt = [](const char* f, double v) {
    char b[32];
    std::snprintf(b, sizeof b, f, v);
    return std::string(b);
  };
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < rows.size(); i += grids.size()) {
    std::vector<std::string> cells{rows[i].function, fmt("%.0f", rows[i].omega_rad_s)};
    for (std::size_t g = 0; g < grids.size(); ++g) cells.push_back(fmt("%.2e", rows[i + g].rel_error));
    for (std::size_t g = 1; g < grids.size(); ++g) {
      cells.push_back(fmt("%.2f", rows[i + g].observed_order));
      lo = std::min(lo, rows[i + g].observed_order);
      hi = std::max(hi, rows[i + g].observed_order);
    }
    t.cells.push_back(cells);
    const auto idx = static_cast<double>(
        std::find(fns.begin(), fns.end(), rows[i].function) - fns.begin());
    for (std::size_t g = 0; g < grids.size(); ++g) {
      const auto& r = rows[i + g];
      t.data.add_row({idx, r.omega_rad_s, static_cast<double>(r.grid), r.rel_error,
                      r.observed_order});
    }
  }
  t.notes = {"Observed order log2(e(M/2)/e(M)) between " + fmt("%.2f", lo) + " and " +
                 fmt("%.2f", hi) + ": the scheme's second order. function_index in the CSV "
                 "counts from 0 in the order of the rows.",
             "The functions of the orders n ≤ 1 only (H13, H33, H14, H44, H25, H52) are exact on "
             "every grid (the stencils are exact on the first harmonic) and left out."};
  return t;
}

}  // namespace ringtire::report
