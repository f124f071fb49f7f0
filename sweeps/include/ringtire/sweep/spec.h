#pragma once
// Sweep specifications: which parameter points, which frequency grid, which quantities.
//
// A sweep file is TOML (docs/sweeps.md lists every key):
//
//   [base]        preset = "bohm", params = "tire.toml" (relative to the sweep file), [base.set]
//   [model]       ring, wheel, pressure, frame, Omega [rad/s], modes (number of ring modes N)
//   [design]      type = "factorial" | "latin-hypercube" | "one-at-a-time" | "sobol" | "halton"
//                 | "morris" | "saltelli", samples, seed, scramble, trajectories, levels,
//                 chunk_points
//   [[axis]]      param = KEY and one of values = [...], lin = {from, to, count},
//                 log = {from, to, count}, or coupled = {param = OTHER, factor, offset}
//   [frequency]   unit = "Hz" | "rad/s" and values / lin / log (the grid of every point)
//   [[quantity]]  kind = "natural_frequencies" | "lowest_high_set" | ... (see quantity.h)
//   [analysis]    method, response, bootstrap, confidence, seed (ringtire analyze at the end)
//
// parse_sweep_spec() validates everything (keys, ranges, quantities, every point's parameters)
// before any work starts; each error names the key and the file line.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <ringtire/params.h>

namespace ringtire::sweeps {

/// The speed is swept like a parameter but is not a TireParams field.
inline constexpr const char* kOmegaKey = "Omega";

/// Designs above this many points are refused unless the user raises the limit
/// (`ringtire sweep --max-points`): 1e7 points is an overnight DOE of the costliest quantities.
inline constexpr std::size_t kDefaultMaxDesignPoints = 10000000;
/// The limit can be raised up to this (the hypercube's strata are 32-bit indices).
inline constexpr std::size_t kMaxDesignPoints = 4294967295u;

/// How an axis' values are given.
enum class AxisKind { list, lin, log, coupled };

struct Axis {
  std::string param;            ///< a param_table() key or "Omega"
  AxisKind kind = AxisKind::list;
  std::vector<double> values;   ///< list: the values; lin/log: the grid (count points) [SI unit]
  double from = 0.0;            ///< lin/log: first value [SI unit]
  double to = 0.0;              ///< lin/log: last value [SI unit]
  std::size_t count = 0;        ///< lin/log: number of grid values (factorial, one-at-a-time)
  std::string coupled_to;       ///< coupled: value = factor * coupled_to + offset
  double factor = 1.0;
  double offset = 0.0;
  int line = 0;                 ///< line of the [[axis]] table in the spec file
};

enum class DesignType {
  factorial,
  latin_hypercube,
  one_at_a_time,
  sobol,
  halton,
  morris,
  saltelli
};
const char* to_string(DesignType d);
/// The designs that sample the axes' ranges [from, to] (axes given as lin/log without count).
bool samples_ranges(DesignType d);

/// One requested output, as written in the spec (validated; built into a Quantity by the engine).
struct QuantitySpec {
  std::string kind;                   ///< e.g. "natural_frequencies"
  std::string name;                   ///< dataset name (default: kind, made unique)
  bool named = false;                 ///< the name was given in the file
  std::map<std::string, std::string> options;  ///< the remaining keys, as text
  int line = 0;
};

struct ModelSpec {
  RingType ring = RingType::inextensible;
  WheelType wheel = WheelType::free;
  PressureTerm pressure = PressureTerm::follower;
  Frame frame = Frame::rotating;
  double Omega_rad_s = 0.0;  ///< speed of every point unless Omega is an axis [rad/s]
  int modes = 100;           ///< number of ring modes N in the transfer sums
  /// transfer functions: "thesis" (Eq. 4.9), "relative" or "local" (extensible ring; the one
  /// model of solver = "direct")
  std::string damping = "thesis";
  bool tail = true;          ///< transfer functions: add the residual of the orders n > N
  /// transfer functions: when > 0, N is chosen per point (doubling from 8) until the functions
  /// change by at most this fraction of their maximum over the grid (overrides modes) [-]
  double modes_tolerance = 0.0;
  /// transfer functions, damping = "local": Kelvin-Voigt time constant beta of the ring's
  /// bending and extension (FrfOptions::ring_damping_s) [s]
  double ring_damping_s = 0.0;
};

/// [output]: how an HDF5 output stores the quantities (CSV output ignores it), or the Universal
/// File Format output of the transfer functions.
struct OutputSpec {
  /// "none", or "deflate": each dataset chunk byte-shuffled then deflated (gzip), which h5py and
  /// every HDF5 reader decode without plugins
  std::string compression = "none";
  int compression_level = 4;  ///< deflate level 1 (fastest) .. 9 (smallest)
  /// "float64", or "float32": the quantities' values rounded to single precision (7 digits,
  /// half the bytes); the points, axes and statuses stay exact
  std::string precision = "float64";
  /// empty (the --output name decides: HDF5 or CSV), or "uff58": the finished run's kind = "frf"
  /// quantities as one Universal File Format file (<ringtire/uff58.h>), one dataset 58 per
  /// function and design point; the run itself keeps its checkpoint as for CSV output
  std::string format;
  bool uff_binary = false;  ///< format "uff58": dataset 58b (binary doubles) instead of ASCII 58
};

/// [analysis]: `ringtire sweep` analyses its finished HDF5 file as `ringtire analyze` does.
struct AnalysisSpec {
  bool enabled = false;          ///< the table is present
  std::string method = "auto";   ///< auto | morris | sobol | surface | dgsm
  std::string response;          ///< a quantity name or "NAME[column label]"; empty: every one
  std::size_t bootstrap = 1000;  ///< sobol, dgsm: bootstrap resamples B, 0 .. 100000
  double confidence = 0.95;      ///< sobol, dgsm: level of the intervals, in (0, 1)
  std::uint64_t seed = 1;        ///< sobol, dgsm: seed of the bootstrap
};

struct SweepSpec {
  std::string source_name;     ///< the file path, for messages
  std::string text;            ///< the spec text as read (provenance)
  std::string title;           ///< what the sweep computes, one line (to_toml's first comment)
  std::string preset_name = kDefaultPreset;
  std::string params_file;     ///< as resolved (empty: none)
  TireParams base;             ///< preset + params file + [base.set]
  ModelSpec model;
  DesignType design = DesignType::factorial;
  /// latin-hypercube, sobol, halton: number of points; saltelli: the base sample N (the design
  /// has N (k + 2) points for k free axes)
  std::size_t samples = 0;
  std::uint64_t seed = 1;        ///< latin-hypercube, sobol, halton, morris, saltelli: random seed
  bool scramble = true;          ///< sobol, halton, saltelli: scrambled (false: the plain sequence)
  std::size_t trajectories = 0;  ///< morris: number of trajectories r (r (k + 1) points)
  int levels = 4;                ///< morris: number of levels p of each axis (even)
  std::size_t chunk_points = 0;  ///< points per checkpoint chunk; 0: chosen from the work size
  std::vector<Axis> axes;      ///< free axes first, then coupled axes (in file order)
  std::vector<double> frequencies_rad_s;  ///< the frequency grid (may be empty) [rad/s]
  std::string frequency_unit = "rad/s";   ///< the unit the grid was given in
  std::vector<QuantitySpec> quantities;
  OutputSpec output;
  AnalysisSpec analysis;
  /// Largest design accepted (a run setting, not part of the spec text or its fingerprint):
  /// a larger design is refused before any memory or work is spent on it [points].
  std::size_t max_points = kDefaultMaxDesignPoints;
};

/// Parses and validates a sweep file. A params file named in [base] is read from disk (a relative
/// path is resolved against the folder of source_name). Throws InputError "FILE:LINE: ..." for
/// every problem. The quantities are checked by the engine (build_quantities), the design's
/// size and points by the Design (Design::validate).
SweepSpec parse_sweep_spec(std::string_view text, const std::string& source_name);

/// The spec as TOML that parse_sweep_spec() reads back into the same spec: the same base
/// parameters, model, design, axes, frequency grid and quantities, bit for bit. The base is
/// written as the preset and every parameter's value (a parameter file's values are baked in);
/// the frequency grid and list axes as exact values, lin/log axes as their ranges.
std::string to_toml(const SweepSpec& spec);

/// The unit of a parameter key or "Omega" ("rad/s").
std::string axis_unit(const std::string& param);

// ---- specs built in code ------------------------------------------------------------------------
// A program (a report figure, a front end) builds the same typed SweepSpec that a file parses
// into, with these helpers; to_toml() writes it as a file that `ringtire sweep` reruns.

/// The values of a lin or log range of `count` values from `from` to `to`, the end points
/// exactly as given: the grid of an [[axis]] lin/log and of [frequency] lin/log.
std::vector<double> range_values(AxisKind kind, double from, double to, std::size_t count);

/// A spec of `source_name` (for messages) on the base point of `base` (preset, parameter file
/// text, overrides: build_params); model, design and grid at their defaults, no axes and no
/// quantities. InputError from build_params.
SweepSpec make_sweep_spec(const std::string& source_name, const ParamSource& base);

/// An axis of listed values, a lin or log range of count values, or a coupled axis
/// (param = factor * source + offset).
Axis list_axis(const std::string& param, std::vector<double> values);
Axis range_axis(const std::string& param, AxisKind kind, double from, double to, std::size_t count);
Axis coupled_axis(const std::string& param, const std::string& source, double factor,
                  double offset = 0.0);

/// Sets the frequency grid: `values` given in `unit` ("Hz" or "rad/s").
void set_frequency_grid(SweepSpec& spec, const std::string& unit,
                        const std::vector<double>& values);

/// The value of a quantity option, converted to the text a sweep file's value parses into
/// (integers as integers, doubles so that they read back to the same double, lists joined by ",").
struct OptionValue {
  std::string text;
  OptionValue(int v);                              // NOLINT(google-explicit-constructor)
  OptionValue(double v);                           // NOLINT(google-explicit-constructor)
  OptionValue(bool v);                             // NOLINT(google-explicit-constructor)
  OptionValue(const char* v);                      // NOLINT(google-explicit-constructor)
  OptionValue(const std::string& v);               // NOLINT(google-explicit-constructor)
  OptionValue(const std::vector<int>& v);          // NOLINT(google-explicit-constructor)
  OptionValue(const std::vector<double>& v);       // NOLINT(google-explicit-constructor)
  OptionValue(const std::vector<std::string>& v);  // NOLINT(google-explicit-constructor)
};

/// Appends a [[quantity]] of `kind` named `name` ("" = the kind, numbered when repeated, as in
/// a file) with `options` (the kind's keys, quantity.h); the engine checks them when it builds
/// the plan. std::invalid_argument for a name used twice or not letters, digits and _.
QuantitySpec& add_quantity(SweepSpec& spec, const std::string& kind, const std::string& name,
                           const std::vector<std::pair<std::string, OptionValue>>& options = {});

/// Puts the coupled axes after the free ones (the order the design needs) and records the
/// spec's text (to_toml) as its provenance. Call once the spec is complete.
void finish_sweep_spec(SweepSpec& spec);

}  // namespace ringtire::sweeps
