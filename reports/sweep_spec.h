#pragma once
// The data of a natural-frequency figure declared as a sweep: a base tire, an abscissa axis (any
// parameter key of param_table() or "Omega"), optionally a second axis (a surface), groups of
// curves that fix other parameters (families, e.g. several kw), couplings (kv = 0.6 kw, as
// Figs. 3.2/3.3) and the quantities evaluated at every point (natural frequencies of order n,
// low or high set, both branches). The sweep engine evaluates it: engine_sweeps() writes the specs
// of `ringtire sweep` (docs/sweeps.md) that produce the data, sweep_table() assembles their
// results into the figure's columns.

#include <string>
#include <utility>
#include <vector>

#include "reports/data_table.h"
#include <ringtire/sweep/memory.h>
#include <ringtire/sweep/spec.h>
#include <ringtire/modes.h>
#include <ringtire/params.h>

namespace ringtire::report {

/// One parameter set to a value, e.g. {"kw", 2e5}.
using Assignment = std::pair<std::string, double>;

/// target = factor * source, applied after the axes and the group's assignments.
struct Coupling {
  std::string target;
  std::string source;
  double factor = 1.0;
};

/// Natural frequencies of one order and set; both branches become columns
/// omega_<label>[_<group>]_fwd_rad_s and ..._bwd_rad_s (signed, rotating-frame unless options say).
struct FrequencyQuantity {
  std::string label;   ///< column tag, e.g. "n2_low"
  std::string title;   ///< legend text (gnuplot enhanced), e.g. "n = 2"
  int n = 1;
  FrequencySet set = FrequencySet::low;
  ModeOptions options;
  bool backward = true;  ///< also the backward branch
  int style = 0;         ///< line colour index in the report style (0 = by position)
  bool reference = false;  ///< a reference line (e.g. the in-extensible limit): thin, grey
};

struct SweepGroup {
  std::string label;                 ///< column tag ("" for a single group)
  std::string title;                 ///< legend text appended to the quantity's
  std::string x_key;                 ///< parameter the abscissa sets ("" = the spec's x_key)
  std::vector<Assignment> set;       ///< fixed values in this group
};

struct SweepSpec {
  std::string preset = "bohm";
  std::vector<Assignment> overrides;   ///< applied to the preset
  double Omega_rad_s = 0.0;            ///< speed unless an axis is "Omega" [rad/s]
  std::string x_key;                   ///< parameter key or "Omega"
  std::string x_column;                ///< CSV column, unit in the name (EA_N)
  std::vector<double> x_values;
  std::string y_key;                   ///< second axis for a surface ("" = none)
  std::string y_column;
  std::vector<double> y_values;
  std::vector<SweepGroup> groups = {SweepGroup{}};
  std::vector<Coupling> couplings;
  std::vector<FrequencyQuantity> quantities;
};

/// One data column produced by a sweep, with what the plot needs to draw it.
struct SweepColumn {
  std::string name;
  std::string title;
  bool backward = false;
  int style = 0;
  FrequencySet set = FrequencySet::low;
  bool reference = false;
};

/// The data columns of the figure, in order (after the axis columns): per group, per quantity,
/// (+) then (-).
std::vector<SweepColumn> sweep_columns(const SweepSpec& spec);

/// The base parameters of a sweep: the preset, then the spec's overrides, then `extra` (the
/// report's --set, which wins over the figure's base but not over its axes and groups). Throws
/// InputError for an unknown key or an out-of-range value.
TireParams sweep_base(const SweepSpec& spec, const std::vector<Assignment>& extra);

/// The engine specs that produce the data: one per group and pressure term (the quantities of
/// one spec share [model].pressure). Each spec has the preset and overrides as its base, the
/// model's Omega, list axes (surface: y, then x, so that the factorial order, last axis fastest,
/// is the row order y-major), the group's fixed values as one-value axes (so that they, like the
/// axes, win over the report's --set on the base), the couplings as coupled axes, and one
/// natural_frequencies quantity per FrequencyQuantity (name = its label, n, set, branch, ring,
/// wheel, frame).
std::vector<sweeps::SweepSpec> engine_sweeps(const SweepSpec& spec);

/// The figure's table from the results of engine_sweeps(spec), in its order: the axis columns,
/// then sweep_columns(spec). A missing root (the engine's NaN) stays NaN. std::out_of_range when
/// the results are not those of the spec's engine_sweeps().
DataTable sweep_table(const SweepSpec& spec, const std::vector<sweeps::SweepResult>& results);

/// n log-spaced values from lo to hi (inclusive), and n linearly spaced ones.
std::vector<double> logspace(double lo, double hi, int n);
std::vector<double> linspace(double lo, double hi, int n);

}  // namespace ringtire::report
