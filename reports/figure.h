#pragma once
// The figure registry: each data figure of the thesis is one declarative entry (id, caption,
// parameters, the sweep that produces its data, the plot, and the checks of what FIGURES.md says
// it must show). Adding a figure means adding an entry to one of the figures_ch*.cc files.
//
// Files are named by thesis figure id and panel: fig-3.1a.csv / .svg / .png.

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "reports/data_table.h"
#include "reports/sweep_spec.h"
#include <ringtire/sweep/memory.h>

namespace ringtire::report {

/// One line of a plot: a gnuplot `using` expression on the figure's CSV, e.g.
/// "1:(abs(column('omega_n1_low_fwd_rad_s')))".
struct Curve {
  std::string using_expr;
  std::string title;      ///< legend (gnuplot enhanced text); "" = no legend entry
  int style = 1;          ///< colour index of the report style, 1..8
  bool dashed = false;    ///< the negative (backward) branch, as Fig. 3.6
  bool thin = false;      ///< reference lines (limits, undeformed ring)
  bool points = false;    ///< markers instead of lines (measurements)
  std::string data;       ///< CSV file to read; "" = the figure's own CSV
  bool y2 = false;        ///< against the right-hand axis (a secondary series of another unit)
  std::string with = "";  ///< a gnuplot style instead of lines/points, e.g. "vectors nohead"
  /// A legend entry only (gnuplot keyentry), e.g. the line style that marks one of two tires;
  /// using_expr and data are not read.
  bool key_only = false;
};

/// One plot (a panel, or one cell of a multiplot).
struct Plot {
  std::string title;
  std::string xlabel;
  std::string ylabel;
  std::string zlabel;       ///< surfaces only
  bool logx = false;
  bool logy = false;
  bool surface = false;     ///< splot of a gridded table
  bool square = false;      ///< equal axis scales (mode shapes)
  bool no_axes = false;     ///< mode shapes: no tics and border
  std::string extra;        ///< further gnuplot commands (ranges, key position)
  std::vector<Curve> curves;
  /// A deliberately wide y range, and why (e.g. so that a small change reads as small): the
  /// figure lint does not count the y span as empty.
  std::string wide_y_range;
};

/// A figure's computed data and its plots.
struct FigureData {
  DataTable table;
  std::vector<Plot> plots;            ///< more than one: a multiplot of layout rows x cols
  int rows = 1;
  int cols = 1;
  int cell_height = 0;                ///< a stacked multiplot's cell height in SVG pixels (0: 300)
  std::vector<std::string> notes;     ///< computed remarks shown under the figure
};

/// The data of every computed figure, by id, for checks that compare panels (e.g. "the
/// influence on the low set shrinks with n" over Figs. 3.1a, c, e, g, i).
using DataLookup = std::function<const DataTable*(const std::string& id)>;

struct CheckResult {
  bool pass = false;
  std::string detail;  ///< the measured numbers behind the verdict
};

/// One "must show" claim of FIGURES.md and its test on the data.
struct Check {
  /// The figure's data, the other figures' data and the parameters the figure was computed with.
  using Fn = std::function<CheckResult(const DataTable&, const DataLookup&, const TireParams&)>;
  Check(std::string claim_text, Fn fn, std::vector<std::string> needed = {})
      : claim(std::move(claim_text)), run(std::move(fn)), needs(std::move(needed)) {}
  std::string claim;
  Fn run;
  std::vector<std::string> needs;  ///< other figure ids whose data the check reads
};

struct FigureSpec {
  std::string id;              ///< thesis id and panel, "3.1a"
  int chapter = 3;
  std::string caption;         ///< the thesis caption
  std::string panel;           ///< the panel's label, "(a) n = 1, low set"
  std::string preset = "bohm";
  std::vector<std::pair<std::string, std::string>> settings;  ///< model settings shown
  std::vector<std::string> swept;  ///< parameter keys that are axes (marked in the table)

  /// Data source, exactly one of: engine sweeps (below), a direct computation (compute) or a
  /// reason why it is not computed.
  /// Engine sweeps: typed specs of the sweep engine (a natural-frequency report::SweepSpec
  /// becomes them through engine_sweeps() and sweep_table(), reports/sweep_spec.h), run with the
  /// report's --set applied to their base and written beside the figure (to_toml) as
  /// fig-ID.sweep.toml (fig-ID.sweep-2.toml, ...) so that `ringtire sweep` reruns them.
  /// from_sweeps turns the results (in spec order) into the figure's table and plots; `base` is
  /// the first spec's base point.
  std::vector<sweeps::SweepSpec> engine_sweeps;
  std::function<FigureData(const std::vector<sweeps::SweepResult>& results, const TireParams& base)>
      from_sweeps;
  /// Direct computation from the solver's library functions, for data that are no sweep (the
  /// time histories and road spectra of the road-input section, figures_road.cc): the figure's
  /// parameters (its preset with --set) in, its table and plots out. No sweep file is written.
  std::function<FigureData(const TireParams& p)> compute;
  std::string pending;          ///< why the figure is not reproducible (shown on its page)
  std::string pending_summary;  ///< the same in a few words, for the report's summary

  Plot plot;                   ///< labels and axes (natural-frequency sweeps: curves are added)
  std::vector<Check> checks;
  /// Computed remarks (e.g. a value the thesis text quotes), from the parameters.
  std::function<std::vector<std::string>(const std::vector<Assignment>& extra)> notes;
};

/// All figures in thesis order (the road-input section after Chapter 7, the independent check
/// last).
const std::vector<FigureSpec>& figure_registry();
/// The entry of an id, or nullptr.
const FigureSpec* find_figure(const std::string& id);

/// The gnuplot command that labels a log axis ("y", "y2") spanning lo .. hi: "" when the span
/// has at least two decades (gnuplot's decade labels read well), else explicit tics at 1, 2, 5
/// times the powers of ten inside it, labelled 2×10^5.
std::string narrow_log_tics(const std::string& axis, double lo, double hi);

/// Adds the units of the columns whose names carry none and whose naming tells it (transfer
/// functions <fn>_abs, relative errors, normalised mode shapes, the order n).
void complete_units(DataTable& t);

/// Computes a figure's data (not for pending figures), its units completed.
FigureData compute_figure(const FigureSpec& f, const std::vector<Assignment>& extra, int threads);

/// Whether the figure's thesis tire is the default tire (preset bohm, Table 3.1): only such a
/// figure takes the report's --set. The others (Fig. 5.8, Ch. 8) keep the tire whose measured or
/// printed data their checks compare with.
bool on_default_tire(const FigureSpec& f);
/// `extra` for a figure on the default tire, else nothing.
std::vector<Assignment> applicable_set(const FigureSpec& f, const std::vector<Assignment>& extra);

/// The parameters a figure is computed with (its preset, overrides and, on the default tire,
/// --set).
TireParams figure_params(const FigureSpec& f, const std::vector<Assignment>& extra);

/// Engine sweep k of a figure as run (source name fig-ID.sweep.toml), with `extra` applied to
/// the base point of a figure on the default tire (applicable_set). InputError for a bad override.
sweeps::SweepSpec figure_sweep_spec(const FigureSpec& f, std::size_t k,
                                    const std::vector<Assignment>& extra);
/// The file name of engine sweep k: "fig-3.1a.sweep.toml", "fig-3.1a.sweep-2.toml", ...
std::string figure_sweep_file(const FigureSpec& f, std::size_t k);

// Registration of the chapters (figures_ch*.cc).
void add_chapter3_figures(std::vector<FigureSpec>& out);
void add_chapter5_figures(std::vector<FigureSpec>& out);
void add_chapter6_7_figures(std::vector<FigureSpec>& out);
void add_chapter8_figures(std::vector<FigureSpec>& out);
/// The section "Independent check" (chapter id 10, figure ids X.1, X.2): figures_check.cc.
void add_independent_check_figures(std::vector<FigureSpec>& out);
/// The chapter id of the section "Road input" (beyond the thesis, shown after Chapter 7).
inline constexpr int kRoadInputChapter = 11;
/// The section "Road input: the cleat test and random roads" (chapter id kRoadInputChapter,
/// figure ids R.1..R.4): figures_road.cc.
void add_road_input_figures(std::vector<FigureSpec>& out);

}  // namespace ringtire::report
