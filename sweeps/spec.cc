#include <ringtire/sweep/spec.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include <ringtire/params.h>
#include "solver/toml_number.h"
#include "sweeps/files.h"
#include "solver/number_text.h"
#include <ringtire/table.h>

namespace ringtire::sweeps {
namespace {

// Physical bounds of the two quantities that are not TireParams fields.
constexpr double kMaxFrequency_rad_s = 1e7;    // far above any ring mode that the model resolves
constexpr int kMaxModes = 100000;
constexpr std::size_t kMaxListValues = 10000000;  // values = [...] of one axis or grid
constexpr std::size_t kMaxAxisValues = 50000000;  // all axes together
/// The limits behind a refused grid, for the message.
constexpr const char* kLimitsText =
    " (limits: 1e7 values per axis or grid, 5e7 over all axes, and a factorial or one-at-a-time "
    "design of at most 4294967295 points; the axes are counted before any value is built)";

class Reader {
 public:
  explicit Reader(std::string source) : src_(std::move(source)) {}

  std::string where(const toml::node& node) const {
    return src_ + ":" + std::to_string(node.source().begin.line) + ": ";
  }
  [[noreturn]] void fail(const toml::node& node, const std::string& msg) const {
    throw InputError(where(node) + msg);
  }

  /// Every key of `table` must be in `allowed`.
  void check_keys(const toml::table& table, const std::string& context,
                  const std::vector<std::string>& allowed) const {
    for (const auto& [key, node] : table) {
      const std::string k(key.str());
      if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(node, "unknown key '" + k + "' in " + context + "; valid keys: " + list);
      }
    }
  }

  const toml::table* table(const toml::table& parent, const std::string& key,
                           const std::string& context) const {
    const toml::node* node = parent.get(key);
    if (node == nullptr) return nullptr;
    if (!node->is_table()) fail(*node, context + "." + key + " must be a table");
    return node->as_table();
  }

  std::optional<std::string> string(const toml::table& t, const std::string& key,
                                    const std::string& context) const {
    const toml::node* node = t.get(key);
    if (node == nullptr) return std::nullopt;
    if (!node->is_string()) fail(*node, context + "." + key + " must be a string");
    return node->value<std::string>();
  }

  std::optional<double> number(const toml::table& t, const std::string& key,
                               const std::string& context, const std::string& unit) const {
    const toml::node* node = t.get(key);
    if (node == nullptr) return std::nullopt;
    return checked_number(*node, context + "." + key, unit);
  }

  std::optional<long long> integer(const toml::table& t, const std::string& key,
                                   const std::string& context, long long lo, long long hi) const {
    const toml::node* node = t.get(key);
    if (node == nullptr) return std::nullopt;
    if (!node->is_integer()) fail(*node, context + "." + key + " must be an integer");
    const long long v = *node->value<long long>();
    if (v < lo || v > hi) {
      fail(*node, context + "." + key + " = " + std::to_string(v) + " is out of range: allowed [" +
                      std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return v;
  }

  const std::string& source() const { return src_; }

  /// A float or an exactly representable integer; fails naming `what`, the unit and the reason.
  double checked_number(const toml::node& node, const std::string& what,
                        const std::string& unit) const {
    std::string problem;
    const auto v = toml_double(node, problem);
    if (!v) fail(node, what + " must be a finite number in " + unit + ": " + problem);
    return *v;
  }

 private:
  std::string src_;
};

/// A quantity option's number as text that reads back to the same double (integers as integers).
std::string option_number_text(const Reader& r, const toml::node& node, const std::string& what) {
  if (const auto* i = node.as_integer()) {
    r.checked_number(node, what, "its unit");  // fails beyond 2^53
    return std::to_string(i->get());
  }
  const double v = r.checked_number(node, what, "its unit");
  return output::number_text(v, 17);  // as OptionValue(double)
}

/// Range check of one axis value: the parameter's own range, or the bounds of Omega/frequency.
void check_axis_value(const Reader& r, const toml::node& node, const std::string& param,
                      double v, const std::string& what) {
  if (param == kOmegaKey) {
    try {
      check_Omega(v);
    } catch (const InputError& e) {
      r.fail(node, what + ": " + e.what());
    }
    return;
  }
  TireParams scratch;
  try {
    set_param(scratch, param, v);
  } catch (const InputError& e) {
    r.fail(node, what + ": " + e.what());
  }
}

/// A grid given as values = [...], lin = {from, to, count} or log = {...}. `count_required`:
/// false for the latin hypercube (ranges only). Values are converted by `scale` to SI.
struct GridText {
  AxisKind kind = AxisKind::list;
  std::vector<double> values;
  double from = 0.0, to = 0.0;
  std::size_t count = 0;
};

GridText read_grid(const Reader& r, const toml::table& t, const std::string& context,
                   const std::string& unit, bool count_required, bool allow_coupled,
                   const toml::node& anchor, std::size_t max_values = kMaxListValues,
                   const std::string& why = kLimitsText) {
  const char* forms[] = {"values", "lin", "log", "coupled"};
  int given = 0;
  for (const char* f : forms) {
    if (t.get(f) != nullptr && (allow_coupled || std::string(f) != "coupled")) ++given;
  }
  const std::string options = allow_coupled ? "values, lin, log or coupled" : "values, lin or log";
  if (given != 1) {
    r.fail(anchor, context + " needs exactly one of " + options +
                       (given == 0 ? "" : " (several given)"));
  }
  GridText g;
  if (const toml::node* node = t.get("values")) {
    g.kind = AxisKind::list;
    const toml::array* arr = node->as_array();
    if (arr == nullptr) r.fail(*node, context + ".values must be an array of numbers in " + unit);
    if (arr->empty()) r.fail(*node, context + ".values is empty");
    if (arr->size() > max_values) {
      r.fail(*node, context + ".values holds " + std::to_string(arr->size()) +
                        " values, more than the " + std::to_string(max_values) +
                        " this grid may hold" + why);
    }
    for (const auto& el : *arr) {
      g.values.push_back(r.checked_number(el, context + ".values", unit));
    }
    return g;
  }
  for (const char* f : {"lin", "log"}) {
    const toml::node* node = t.get(f);
    if (node == nullptr) continue;
    const std::string ctx = context + "." + f;
    if (!node->is_table()) {
      r.fail(*node, ctx + " must be a table {from = ..., to = ..., count = ...}");
    }
    const toml::table& range = *node->as_table();
    r.check_keys(range, ctx, {"from", "to", "count"});
    g.kind = std::string(f) == "lin" ? AxisKind::lin : AxisKind::log;
    const auto from = r.number(range, "from", ctx, unit);
    const auto to = r.number(range, "to", ctx, unit);
    if (!from || !to) r.fail(*node, ctx + " needs 'from' and 'to' [" + unit + "]");
    g.from = *from;
    g.to = *to;
    if (g.from > g.to) {
      r.fail(*node, ctx + " is inverted: from = " + number_text(g.from) + " > to = " +
                        number_text(g.to) + " " + unit);
    }
    if (g.kind == AxisKind::log && !(g.from > 0.0)) {
      r.fail(*node, ctx + " needs from > 0 for a logarithmic range, got " + number_text(g.from) +
                        " " + unit);
    }
    const auto count = r.integer(range, "count", ctx, 1, static_cast<long long>(kMaxListValues));
    if (count_required && !count) r.fail(*node, ctx + " needs 'count' (number of values)");
    g.count = count ? static_cast<std::size_t>(*count) : 0;
    if (g.from == g.to && (!count_required || g.count > 1)) {
      r.fail(*node, ctx + " is empty: from = to = " + number_text(g.from) + " " + unit);
    }
    if (g.count > max_values) {
      r.fail(*node, ctx + ".count = " + std::to_string(g.count) + " is more than the " +
                        std::to_string(max_values) + " values this grid may hold" + why);
    }
    if (count_required && g.count < 2 && g.from != g.to) {
      r.fail(*node, ctx + ".count must be at least 2 for a range from " + number_text(g.from) +
                        " to " + number_text(g.to));
    }
    g.values = range_values(g.kind, g.from, g.to, g.count);
    return g;
  }
  g.kind = AxisKind::coupled;
  return g;
}

void parse_base(const Reader& r, const toml::table& root, SweepSpec& spec) {
  const toml::table* base = r.table(root, "base", "");
  spec.base = preset(kDefaultPreset);
  if (base == nullptr) return;
  r.check_keys(*base, "[base]", {"preset", "params", "set"});
  // Each entry is checked here, where its line is known; build_params() composes them.
  ParamSource source;
  if (const auto name = r.string(*base, "preset", "base")) {
    try {
      preset(*name);
    } catch (const InputError& e) {
      r.fail(*base->get("preset"), std::string("base.preset: ") + e.what());
    }
    spec.preset_name = source.preset = *name;
  }
  if (const auto file = r.string(*base, "params", "base")) {
    std::filesystem::path path(*file);
    if (path.is_relative()) path = std::filesystem::path(r.source()).parent_path() / path;
    try {
      source.file_text = files::read_regular_file(path.string(), "base.params: the parameter file");
    } catch (const InputError& e) {
      r.fail(*base->get("params"), e.what());
    }
    spec.params_file = source.file_name = path.string();
  }
  if (const toml::table* set = r.table(*base, "set", "base")) {
    for (const auto& [key, node] : *set) {
      const std::string k(key.str());
      const ParamInfo* info = find_param(k);
      if (info == nullptr) {
        r.fail(node, "base.set: unknown parameter '" + k + "'; valid keys: " + param_keys_list());
      }
      const double v = r.checked_number(
          node, "base.set." + k, std::string(info->unit) + " (allowed " + param_range_text(*info) + ")");
      try {
        TireParams scratch;
        set_param(scratch, k, v);
      } catch (const InputError& e) {
        r.fail(node, std::string("base.set: ") + e.what());
      }
      source.overrides.emplace_back(k, v);
    }
  }
  try {
    spec.base = build_params(source);
  } catch (const InputError& e) {
    // An error of the parameter file names its own FILE:LINE; the rest is the [base] table's.
    if (!source.file_name.empty() &&
        std::string_view(e.what()).starts_with(source.file_name + ":")) {
      throw;
    }
    r.fail(*base, std::string("[base]: ") + e.what());
  }
}

void parse_model(const Reader& r, const toml::table& root, SweepSpec& spec) {
  const toml::table* model = r.table(root, "model", "");
  if (model == nullptr) return;
  r.check_keys(*model, "[model]",
               {"ring", "wheel", "pressure", "frame", "Omega", "modes", "damping", "tail",
                "modes_tolerance", "ring_damping"});
  auto parse_enum = [&](const char* key, auto parse, auto& field) {
    if (const auto s = r.string(*model, key, "model")) {
      try {
        field = parse(*s);
      } catch (const InputError& e) {
        r.fail(*model->get(key), std::string("model.") + key + ": " + e.what());
      }
    }
  };
  parse_enum("ring", parse_ring_type, spec.model.ring);
  parse_enum("wheel", parse_wheel_type, spec.model.wheel);
  parse_enum("pressure", parse_pressure_term, spec.model.pressure);
  parse_enum("frame", parse_frame, spec.model.frame);
  if (const auto w = r.number(*model, "Omega", "model", "rad/s (allowed [-1e4, 1e4] rad/s)")) {
    check_axis_value(r, *model->get("Omega"), kOmegaKey, *w, "model.Omega");
    spec.model.Omega_rad_s = *w;
  }
  if (const auto n = r.integer(*model, "modes", "model", 1, kMaxModes)) {
    spec.model.modes = static_cast<int>(*n);
  }
  if (const auto d = r.string(*model, "damping", "model")) {
    if (*d != "thesis" && *d != "relative" && *d != "local") {
      r.fail(*model->get("damping"),
             "model.damping '" + *d + "' is not one of: thesis, relative, local");
    }
    spec.model.damping = *d;
  }
  if (const auto tol = r.number(*model, "modes_tolerance", "model", "- (allowed (0, 0.1])")) {
    if (!(*tol > 0.0) || *tol > 0.1) {
      r.fail(*model->get("modes_tolerance"), "model.modes_tolerance = " + number_text(*tol) +
                                                 " is out of range: allowed (0, 0.1]");
    }
    spec.model.modes_tolerance = *tol;
  }
  if (const auto beta = r.number(*model, "ring_damping", "model", "s (allowed [0, 1] s)")) {
    if (!(*beta >= 0.0) || *beta > 1.0) {
      r.fail(*model->get("ring_damping"),
             "model.ring_damping = " + number_text(*beta) + " s is out of range: allowed [0, 1] s");
    }
    spec.model.ring_damping_s = *beta;
  }
  if (const toml::node* t = model->get("tail")) {
    if (!t->is_boolean()) r.fail(*t, "model.tail must be true or false");
    spec.model.tail = *t->value<bool>();
  }
}

void parse_output(const Reader& r, const toml::table& root, SweepSpec& spec) {
  const toml::table* out = r.table(root, "output", "");
  if (out == nullptr) return;
  r.check_keys(*out, "[output]",
               {"compression", "compression_level", "precision", "format", "uff_binary"});
  if (const auto c = r.string(*out, "compression", "output")) {
    if (*c != "none" && *c != "deflate") {
      r.fail(*out->get("compression"),
             "output.compression '" + *c + "' is not known; use \"none\" or \"deflate\"");
    }
    spec.output.compression = *c;
  }
  if (const auto l = r.integer(*out, "compression_level", "output", 1, 9)) {
    if (spec.output.compression != "deflate") {
      r.fail(*out->get("compression_level"),
             "output.compression_level applies to compression = \"deflate\" only");
    }
    spec.output.compression_level = static_cast<int>(*l);
  }
  if (const auto p = r.string(*out, "precision", "output")) {
    if (*p != "float64" && *p != "float32") {
      r.fail(*out->get("precision"),
             "output.precision '" + *p + "' is not known; use \"float64\" or \"float32\"");
    }
    spec.output.precision = *p;
  }
  if (const auto f = r.string(*out, "format", "output")) {
    if (*f != "uff58") {
      r.fail(*out->get("format"), "output.format '" + *f +
                                      "' is not known; use \"uff58\" (Universal File Format 58) "
                                      "or leave it out (HDF5 or CSV by the --output name)");
    }
    spec.output.format = *f;
  }
  if (const toml::node* b = out->get("uff_binary")) {
    if (!b->is_boolean()) r.fail(*b, "output.uff_binary must be true or false");
    if (spec.output.format != "uff58") {
      r.fail(*b, "output.uff_binary applies to format = \"uff58\" only");
    }
    spec.output.uff_binary = *b->value<bool>();
  }
  if (spec.output.format == "uff58") {
    if (spec.output.compression != "none" || spec.output.precision != "float64") {
      r.fail(*out->get("format"),
             "output.format = \"uff58\" writes complex doubles: compression and precision are "
             "HDF5 settings");
    }
    // UFF 58 holds functions of frequency: only the transfer functions have a record layout.
    for (const QuantitySpec& q : spec.quantities) {
      if (q.kind != "frf") {
        throw InputError(spec.source_name + ":" + std::to_string(q.line) + ": [[quantity]] '" +
                         q.name + "' of kind '" + q.kind +
                         "' has no UFF 58 record (output.format = \"uff58\" writes kind = \"frf\" "
                         "quantities only); use HDF5 or CSV output for it");
      }
    }
    if (spec.frequencies_rad_s.empty()) {
      r.fail(*out->get("format"), "output.format = \"uff58\" needs a [frequency] grid");
    }
  }
}

void parse_design(const Reader& r, const toml::table& root, SweepSpec& spec) {
  const toml::table* design = r.table(root, "design", "");
  if (design == nullptr) return;
  r.check_keys(*design, "[design]",
               {"type", "samples", "seed", "scramble", "trajectories", "levels", "chunk_points"});
  if (const auto t = r.string(*design, "type", "design")) {
    bool known = false;
    for (DesignType d :
         {DesignType::factorial, DesignType::latin_hypercube, DesignType::one_at_a_time,
          DesignType::sobol, DesignType::halton, DesignType::morris, DesignType::saltelli}) {
      if (*t == to_string(d)) {
        spec.design = d;
        known = true;
      }
    }
    if (!known) {
      r.fail(*design->get("type"), "design.type '" + *t +
                                       "' is not one of: factorial, latin-hypercube, "
                                       "one-at-a-time, sobol, halton, morris, saltelli");
    }
  }
  const DesignType d = spec.design;
  const std::string type = to_string(d);
  const bool sampled = d == DesignType::latin_hypercube || d == DesignType::sobol ||
                       d == DesignType::halton || d == DesignType::saltelli;
  const auto samples = r.integer(*design, "samples", "design", 2, 1000000000);
  if (sampled) {
    if (!samples) {
      r.fail(*design, "design.samples (number of points" +
                          std::string(d == DesignType::saltelli ? " N of each base matrix" : "") +
                          ") is required for " + type);
    }
    const auto n = static_cast<std::uint64_t>(*samples);
    if ((d == DesignType::sobol || d == DesignType::saltelli) && (n & (n - 1)) != 0) {
      std::uint64_t lower = 1;
      while (lower * 2 < n) lower *= 2;
      r.fail(
          *design->get("samples"),
          "design.samples = " + std::to_string(n) + " is not a power of two, which " + type +
              " needs: only N = 2^m Sobol' points are balanced (each interval [j/2^m, (j+1)/2^m) "
              "of every axis holds exactly one point); use " +
              std::to_string(lower) + " or " + std::to_string(2 * lower));
    }
    spec.samples = static_cast<std::size_t>(n);
  } else if (samples) {
    r.fail(*design->get("samples"),
           "design.samples applies to latin-hypercube, sobol, halton and saltelli only");
  }
  if (const auto seed = r.integer(*design, "seed", "design", 0, std::numeric_limits<long long>::max())) {
    if (d == DesignType::factorial || d == DesignType::one_at_a_time) {
      r.fail(*design->get("seed"),
             "design.seed applies to the random designs only "
             "(latin-hypercube, sobol, halton, morris, saltelli)");
    }
    spec.seed = static_cast<std::uint64_t>(*seed);
  }
  if (const toml::node* sc = design->get("scramble")) {
    if (!sc->is_boolean()) r.fail(*sc, "design.scramble must be true or false");
    if (d != DesignType::sobol && d != DesignType::halton && d != DesignType::saltelli) {
      r.fail(*sc, "design.scramble applies to sobol, halton and saltelli only");
    }
    spec.scramble = *sc->value<bool>();
  }
  const auto trajectories = r.integer(*design, "trajectories", "design", 1, 100000000);
  const auto levels = r.integer(*design, "levels", "design", 2, 1000);
  if (d == DesignType::morris) {
    if (!trajectories)
      r.fail(*design, "design.trajectories (number r of trajectories) is required for morris");
    spec.trajectories = static_cast<std::size_t>(*trajectories);
    if (levels) {
      if (*levels % 2 != 0) {
        r.fail(*design->get("levels"),
               "design.levels = " + std::to_string(*levels) +
                   " is odd; morris needs an even number of levels p (allowed 2, 4, ..., 1000), "
                   "so that the step p / (2 (p - 1)) joins two levels");
      }
      spec.levels = static_cast<int>(*levels);
    }
  } else if (trajectories || levels) {
    r.fail(*design->get(trajectories ? "trajectories" : "levels"),
           std::string("design.") + (trajectories ? "trajectories" : "levels") +
               " applies to morris only");
  }
  if (const auto c = r.integer(*design, "chunk_points", "design", 1, 100000000)) {
    spec.chunk_points = static_cast<std::size_t>(*c);
  }
}

void parse_analysis(const Reader& r, const toml::table& root, SweepSpec& spec) {
  const toml::table* t = r.table(root, "analysis", "");
  if (t == nullptr) return;
  r.check_keys(*t, "[analysis]", {"method", "response", "bootstrap", "confidence", "seed"});
  AnalysisSpec& a = spec.analysis;
  a.enabled = true;
  if (const auto m = r.string(*t, "method", "analysis")) {
    if (*m != "auto" && *m != "morris" && *m != "sobol" && *m != "surface" && *m != "dgsm") {
      r.fail(*t->get("method"),
             "analysis.method '" + *m + "' is not one of: auto, morris, sobol, surface, dgsm");
    }
    // Checked now, not after an overnight run.
    if (*m == "morris" && spec.design != DesignType::morris) {
      r.fail(*t->get("method"), "analysis.method = \"morris\" needs [design] type = \"morris\"");
    }
    if (*m == "sobol" && spec.design != DesignType::saltelli) {
      r.fail(*t->get("method"), "analysis.method = \"sobol\" needs [design] type = \"saltelli\"");
    }
    if (*m == "dgsm") {
      const DesignType d = spec.design;
      if (d != DesignType::sobol && d != DesignType::halton && d != DesignType::latin_hypercube &&
          d != DesignType::saltelli) {
        r.fail(*t->get("method"),
               "analysis.method = \"dgsm\" needs a random or quasi-random [design] type: "
               "\"sobol\", \"halton\", \"latin-hypercube\" or \"saltelli\"");
      }
      // The derivative quantity of a response is named d_RESPONSE (sweep/analysis.h).
      const bool paired =
          std::any_of(spec.quantities.begin(), spec.quantities.end(), [&](const QuantitySpec& dq) {
            return std::any_of(spec.quantities.begin(), spec.quantities.end(),
                               [&](const QuantitySpec& q) { return dq.name == "d_" + q.name; });
          });
      if (!paired) {
        r.fail(*t->get("method"),
               "analysis.method = \"dgsm\" needs a [[quantity]] of kind "
               "natural_frequency_derivatives named \"d_NAME\" beside the [[quantity]] NAME "
               "that it differentiates");
      }
    }
    a.method = *m;
  }
  if (const auto resp = r.string(*t, "response", "analysis")) {
    const std::string name = resp->substr(0, resp->find('['));
    const bool known = std::any_of(spec.quantities.begin(), spec.quantities.end(),
                                   [&](const QuantitySpec& q) { return q.name == name; });
    if (!known) {
      std::string names;
      for (const auto& q : spec.quantities) names += (names.empty() ? "" : ", ") + q.name;
      r.fail(*t->get("response"), "analysis.response '" + *resp +
                                      "' names no [[quantity]] of this file; valid: " + names);
    }
    a.response = *resp;
  }
  if (const auto b = r.integer(*t, "bootstrap", "analysis", 0, 100000)) {
    a.bootstrap = static_cast<std::size_t>(*b);
  }
  if (const auto c = r.number(*t, "confidence", "analysis", "-")) {
    if (!(*c > 0.0 && *c < 1.0)) {
      r.fail(*t->get("confidence"), "analysis.confidence = " + number_text(*c) +
                                        " is out of range: allowed (0, 1), e.g. 0.95");
    }
    a.confidence = *c;
  }
  if (const auto seed =
          r.integer(*t, "seed", "analysis", 0, std::numeric_limits<long long>::max())) {
    a.seed = static_cast<std::uint64_t>(*seed);
  }
}

/// What the axes read so far hold, so that no axis builds values that the design could never use
/// (8 axes of 1e7 values would otherwise take seconds and gigabytes before the design's size is
/// refused).
struct AxisBudget {
  std::size_t values_built = 0;
  long double design_points = 1.0L;
};

/// The most values the next axis may hold, and why, for the message of read_grid().
std::pair<std::size_t, std::string> axis_room(const AxisBudget& b, DesignType design) {
  long double room =
      static_cast<long double>(std::min(kMaxListValues, kMaxAxisValues - b.values_built));
  long double design_room = room;
  if (design == DesignType::factorial) {
    design_room = static_cast<long double>(kMaxDesignPoints) / b.design_points;
  } else if (design == DesignType::one_at_a_time) {
    design_room = static_cast<long double>(kMaxDesignPoints) - b.design_points;
  }
  std::string why = kLimitsText;
  if (design_room < room) {
    room = design_room;
    std::ostringstream os;
    os << ": with the axes before it the design already has "
       << static_cast<unsigned long long>(b.design_points) << " points, and more than "
       << kMaxDesignPoints
       << " points is beyond what ringtire runs even with --max-points; check the counts";
    why = os.str();
  }
  return {static_cast<std::size_t>(std::max(room, 0.0L)), why};
}

/// The `coupled = {param, factor, offset}` table of axis `a` (param, unit and context given).
void read_coupling(const Reader& r, const toml::table& t, const std::string& ctx,
                   const std::string& unit, Axis& a) {
  const toml::node* cn = t.get("coupled");
  if (!cn->is_table()) r.fail(*cn, ctx + ".coupled must be a table {param, factor, offset}");
  const toml::table& c = *cn->as_table();
  r.check_keys(c, ctx + ".coupled", {"param", "factor", "offset"});
  const auto target = r.string(c, "param", ctx + ".coupled");
  if (!target) r.fail(*cn, ctx + ".coupled needs 'param' (the parameter it follows)");
  if (*target == a.param) r.fail(*cn, ctx + ".coupled cannot follow itself");
  if (*target != kOmegaKey && find_param(*target) == nullptr) {
    r.fail(*cn, ctx + ".coupled.param: unknown parameter '" + *target +
                    "'; valid keys: " + param_keys_list() + ", Omega");
  }
  a.coupled_to = *target;
  a.factor = r.number(c, "factor", ctx + ".coupled", "-").value_or(1.0);
  a.offset = r.number(c, "offset", ctx + ".coupled", unit).value_or(0.0);
}

void parse_axes(const Reader& r, const toml::table& root, SweepSpec& spec) {
  const toml::node* node = root.get("axis");
  if (node == nullptr) return;
  const toml::array* arr = node->as_array();
  if (arr == nullptr || !arr->is_array_of_tables()) {
    r.fail(*node, "'axis' must be an array of tables: [[axis]]");
  }
  std::vector<Axis> free_axes;
  std::vector<Axis> coupled;
  std::vector<const toml::node*> coupled_nodes;
  std::set<std::string> seen;
  AxisBudget budget;
  for (const auto& el : *arr) {
    const toml::table& t = *el.as_table();
    r.check_keys(t, "[[axis]]", {"param", "values", "lin", "log", "coupled"});
    const auto param = r.string(t, "param", "axis");
    if (!param) r.fail(el, "[[axis]] needs 'param' (one of " + param_keys_list() + ", Omega)");
    if (*param != kOmegaKey && find_param(*param) == nullptr) {
      r.fail(*t.get("param"), "axis.param: unknown parameter '" + *param + "'; valid keys: " +
                                  param_keys_list() + ", Omega");
    }
    if (!seen.insert(*param).second) {
      r.fail(*t.get("param"), "axis.param '" + *param + "' is swept twice");
    }
    const std::string unit = axis_unit(*param);
    const std::string ctx = "axis '" + *param + "'";
    const bool lhs = samples_ranges(spec.design);
    const auto [room, why] = axis_room(budget, spec.design);
    GridText g = read_grid(r, t, ctx, unit, !lhs, true, el, room, why);
    if (g.kind != AxisKind::coupled) {
      budget.values_built += g.values.size();
      const auto n = static_cast<long double>(g.values.size());
      budget.design_points = spec.design == DesignType::one_at_a_time ? budget.design_points + n
                                                                      : budget.design_points * n;
    }
    Axis a;
    a.param = *param;
    a.kind = g.kind;
    a.line = static_cast<int>(el.source().begin.line);
    if (g.kind == AxisKind::coupled) {
      read_coupling(r, t, ctx, unit, a);
      coupled.push_back(a);
      coupled_nodes.push_back(&el);
      continue;
    }
    if (lhs && g.kind == AxisKind::list) {
      r.fail(el, ctx + ": a " + std::string(to_string(spec.design)) +
                     " axis needs a range (lin or log), not a list");
    }
    if (lhs && g.count != 0) {
      r.fail(el, ctx + ": 'count' does not apply to " + std::string(to_string(spec.design)) +
                     (spec.design == DesignType::morris
                          ? " (design.levels and design.trajectories set the points)"
                          : " (design.samples sets the points)"));
    }
    a.values = std::move(g.values);
    a.from = g.kind == AxisKind::list ? 0.0 : g.from;
    a.to = g.kind == AxisKind::list ? 0.0 : g.to;
    a.count = a.values.size();
    if (g.kind == AxisKind::list) {
      for (double v : a.values) check_axis_value(r, el, a.param, v, ctx);
    } else {
      check_axis_value(r, el, a.param, a.from, ctx + " (from)");
      check_axis_value(r, el, a.param, a.to, ctx + " (to)");
    }
    free_axes.push_back(std::move(a));
  }
  for (std::size_t i = 0; i < coupled.size(); ++i) {
    for (const auto& other : coupled) {
      if (other.param == coupled[i].coupled_to) {
        r.fail(*coupled_nodes[i], "axis '" + coupled[i].param + "' follows '" +
                                      coupled[i].coupled_to +
                                      "', which is itself coupled; couple both to a free axis");
      }
    }
  }
  spec.axes = std::move(free_axes);
  for (auto& c : coupled) spec.axes.push_back(std::move(c));
}

void parse_frequency(const Reader& r, const toml::table& root, SweepSpec& spec) {
  const toml::table* f = r.table(root, "frequency", "");
  if (f == nullptr) return;
  r.check_keys(*f, "[frequency]", {"unit", "values", "lin", "log"});
  const auto unit = r.string(*f, "unit", "frequency");
  if (!unit) r.fail(*f, "[frequency] needs unit = \"Hz\" or \"rad/s\"");
  if (*unit != "Hz" && *unit != "rad/s") {
    r.fail(*f->get("unit"), "frequency.unit '" + *unit + "' is not one of: Hz, rad/s");
  }
  spec.frequency_unit = *unit;
  const GridText g = read_grid(r, *f, "frequency", *unit, true, false, *f);
  const double scale = *unit == "Hz" ? 2.0 * std::numbers::pi : 1.0;
  for (double v : g.values) {
    if (v < 0.0 || v * scale > kMaxFrequency_rad_s) {
      r.fail(*f, "frequency " + number_text(v) + " " + *unit +
                     " is out of range: allowed [0, 1e7] rad/s");
    }
    spec.frequencies_rad_s.push_back(v * scale);
  }
}

void parse_quantities(const Reader& r, const toml::table& root, SweepSpec& spec) {
  const toml::node* node = root.get("quantity");
  if (node == nullptr) throw InputError(r.source() + ": no [[quantity]] given: nothing to compute");
  const toml::array* arr = node->as_array();
  if (arr == nullptr || !arr->is_array_of_tables() || arr->empty()) {
    r.fail(*node, "'quantity' must be an array of tables: [[quantity]]");
  }
  std::set<std::string> names;
  for (const auto& el : *arr) {
    const toml::table& t = *el.as_table();
    QuantitySpec q;
    q.line = static_cast<int>(el.source().begin.line);
    const auto kind = r.string(t, "kind", "quantity");
    if (!kind) r.fail(el, "[[quantity]] needs 'kind'");
    q.kind = *kind;
    if (const auto name = r.string(t, "name", "quantity")) {
      const bool ok = !name->empty() && std::all_of(name->begin(), name->end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
      });
      if (!ok) r.fail(*t.get("name"), "quantity.name '" + *name + "' must be letters, digits and _");
      if (!names.insert(*name).second) {
        r.fail(*t.get("name"), "quantity.name '" + *name + "' is used twice");
      }
      q.name = *name;
      q.named = true;
    }
    for (const auto& [key, value] : t) {
      const std::string k(key.str());
      if (k == "kind" || k == "name") continue;
      std::string text;
      if (const toml::array* a = value.as_array()) {
        for (const auto& v : *a) {
          if (!(v.is_integer() || v.is_floating_point() || v.is_string())) {
            r.fail(value, "quantity." + k + ": arrays may hold numbers or strings only");
          }
          if (!text.empty()) text += ",";
          text += v.is_string() ? *v.value<std::string>() : option_number_text(r, v, "quantity." + k);
        }
        if (a->empty()) r.fail(value, "quantity." + k + " is empty");
      } else if (value.is_string()) {
        text = *value.value<std::string>();
      } else if (value.is_integer() || value.is_floating_point()) {
        text = option_number_text(r, value, "quantity." + k);
      } else if (value.is_boolean()) {
        text = *value.value<bool>() ? "true" : "false";
      } else {
        r.fail(value, "quantity." + k + " must be a number, string, boolean or array");
      }
      q.options[k] = text;
    }
    spec.quantities.push_back(std::move(q));
  }
  // Default names: the kind, numbered when a kind appears more than once.
  for (std::size_t i = 0; i < spec.quantities.size(); ++i) {
    auto& q = spec.quantities[i];
    if (!q.name.empty()) continue;
    std::string name = q.kind;
    for (int k = 2; names.count(name) != 0; ++k) name = q.kind + "_" + std::to_string(k);
    names.insert(name);
    q.name = name;
  }
}

}  // namespace

namespace {

/// A double as TOML: the shortest of %.15g/%.16g/%.17g that reads back to the same bits, and
/// always with a '.' or an exponent, so that TOML reads a float ("1e+06" is "1e+06").
std::string toml_float(double v) {
  char buf[40];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  std::string t = buf;
  if (t.find_first_of(".eEn") == std::string::npos) t += ".0";  // n: nan, inf have none
  return t;
}

/// A TOML basic string.
std::string toml_string(const std::string& v) {
  std::string t = "\"";
  for (char c : v) {
    if (c == '"' || c == '\\') {
      t += '\\';
      t += c;
    } else if (c == '\n') {
      t += "\\n";
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
      t += buf;
    } else {
      t += c;
    }
  }
  return t + "\"";
}

/// One element of a quantity option's text as the TOML value that reads back to it: a number
/// where the text is a number's canonical text (integers as integers, floats as %.17g: the text
/// option_number_text() makes), a string otherwise.
std::string option_element(const std::string& e) {
  if (!e.empty() && e.find_first_not_of("-0123456789") == std::string::npos) {
    char* end = nullptr;
    const long long i = std::strtoll(e.c_str(), &end, 10);
    constexpr long long kExact = 1LL << 53;  // the parser refuses larger integers
    if (*end == '\0' && std::to_string(i) == e && i <= kExact && i >= -kExact) return e;
  }
  if (!e.empty() && e.find_first_not_of("-+.0123456789e") == std::string::npos) {
    char* end = nullptr;
    const double v = std::strtod(e.c_str(), &end);
    if (*end == '\0' && std::isfinite(v) && e == output::number_text(v, 17)) return toml_float(v);
  }
  return toml_string(e);
}

/// A quantity option's text as TOML: true/false as booleans, a comma-separated list as an array
/// (the parser joins an array's elements with ","), one element as a scalar.
std::string option_toml(const std::string& text) {
  if (text == "true" || text == "false") return text;
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t comma; (comma = text.find(',', start)) != std::string::npos; start = comma + 1) {
    parts.push_back(text.substr(start, comma - start));
  }
  parts.push_back(text.substr(start));
  if (parts.size() == 1) return option_element(text);
  std::string t = "[";
  for (std::size_t i = 0; i < parts.size(); ++i) t += (i ? ", " : "") + option_element(parts[i]);
  return t + "]";
}

std::string toml_list(const std::vector<double>& v) {
  std::string t = "[";
  for (std::size_t i = 0; i < v.size(); ++i) t += (i ? ", " : "") + toml_float(v[i]);
  return t + "]";
}

}  // namespace

std::string to_toml(const SweepSpec& spec) {
  std::ostringstream os;
  if (!spec.title.empty()) os << "# " << spec.title << "\n";
  os << "# " << spec.source_name << ", as read by ringtire (every value exact)\n\n[base]\n";
  os << "preset = " << toml_string(spec.preset_name) << "\n\n[base.set]\n";
  for (const ParamInfo& info : param_table()) {
    os << info.key << " = " << toml_float(spec.base.*info.field) << "  # " << info.unit << "\n";
  }
  const ModelSpec& m = spec.model;
  os << "\n[model]\nring = " << toml_string(to_string(m.ring))
     << "\nwheel = " << toml_string(to_string(m.wheel))
     << "\npressure = " << toml_string(to_string(m.pressure))
     << "\nframe = " << toml_string(to_string(m.frame)) << "\nOmega = " << toml_float(m.Omega_rad_s)
     << "\nmodes = " << m.modes << "\ndamping = " << toml_string(m.damping)
     << "\ntail = " << (m.tail ? "true" : "false") << "\n";
  if (m.modes_tolerance > 0.0) os << "modes_tolerance = " << toml_float(m.modes_tolerance) << "\n";
  if (m.ring_damping_s > 0.0) os << "ring_damping = " << toml_float(m.ring_damping_s) << "\n";
  os << "\n[design]\ntype = " << toml_string(to_string(spec.design)) << "\n";
  const DesignType d = spec.design;
  if (d == DesignType::latin_hypercube || d == DesignType::sobol || d == DesignType::halton ||
      d == DesignType::saltelli) {
    os << "samples = " << spec.samples << "\n";
  }
  if (d == DesignType::morris) {
    os << "trajectories = " << spec.trajectories << "\nlevels = " << spec.levels << "\n";
  }
  if (samples_ranges(d)) os << "seed = " << spec.seed << "\n";
  if (d == DesignType::sobol || d == DesignType::halton || d == DesignType::saltelli) {
    os << "scramble = " << (spec.scramble ? "true" : "false") << "\n";
  }
  if (spec.chunk_points > 0) os << "chunk_points = " << spec.chunk_points << "\n";
  for (const Axis& a : spec.axes) {
    os << "\n[[axis]]\nparam = " << toml_string(a.param) << "\n";
    switch (a.kind) {
      case AxisKind::list:
        os << "values = " << toml_list(a.values) << "\n";
        break;
      case AxisKind::lin:
      case AxisKind::log:
        os << (a.kind == AxisKind::lin ? "lin" : "log") << " = { from = " << toml_float(a.from)
           << ", to = " << toml_float(a.to);
        if (!samples_ranges(spec.design)) os << ", count = " << a.count;
        os << " }\n";
        break;
      case AxisKind::coupled:
        os << "coupled = { param = " << toml_string(a.coupled_to)
           << ", factor = " << toml_float(a.factor) << ", offset = " << toml_float(a.offset)
           << " }\n";
        break;
    }
  }
  if (!spec.frequencies_rad_s.empty()) {
    // In the spec's unit where every w / scale reads back as w (the parser multiplies by
    // scale), else in rad/s, so that the grid always reads back bit for bit.
    std::string unit = spec.frequency_unit;
    const double scale = unit == "Hz" ? 2.0 * std::numbers::pi : 1.0;
    std::vector<double> v;
    for (double w : spec.frequencies_rad_s) v.push_back(w / scale);
    for (std::size_t i = 0; i < v.size() && unit != "rad/s"; ++i) {
      if (v[i] * scale != spec.frequencies_rad_s[i]) unit = "rad/s";
    }
    if (unit == "rad/s") v = spec.frequencies_rad_s;
    os << "\n[frequency]\nunit = " << toml_string(unit) << "\nvalues = " << toml_list(v) << "\n";
  }
  for (const QuantitySpec& q : spec.quantities) {
    os << "\n[[quantity]]\nkind = " << toml_string(q.kind) << "\n";
    if (q.named) os << "name = " << toml_string(q.name) << "\n";
    // The options are kept as text; option_toml() writes the TOML that reads back to it.
    for (const auto& [k, v] : q.options) os << k << " = " << option_toml(v) << "\n";
  }
  const OutputSpec& o = spec.output;
  if (o.compression != "none" || o.precision != "float64" || !o.format.empty()) {
    os << "\n[output]\ncompression = " << toml_string(o.compression) << "\n";
    if (o.compression == "deflate") os << "compression_level = " << o.compression_level << "\n";
    os << "precision = " << toml_string(o.precision) << "\n";
    if (!o.format.empty()) os << "format = " << toml_string(o.format) << "\n";
    if (o.uff_binary) os << "uff_binary = true\n";
  }
  const AnalysisSpec& an = spec.analysis;
  if (an.enabled) {
    os << "\n[analysis]\nmethod = " << toml_string(an.method) << "\n";
    if (!an.response.empty()) os << "response = " << toml_string(an.response) << "\n";
    os << "bootstrap = " << an.bootstrap << "\nconfidence = " << toml_float(an.confidence)
       << "\nseed = " << an.seed << "\n";
  }
  return os.str();
}

const char* to_string(DesignType d) {
  switch (d) {
    case DesignType::factorial: return "factorial";
    case DesignType::latin_hypercube: return "latin-hypercube";
    case DesignType::one_at_a_time: return "one-at-a-time";
    case DesignType::sobol:
      return "sobol";
    case DesignType::halton:
      return "halton";
    case DesignType::morris:
      return "morris";
    case DesignType::saltelli:
      return "saltelli";
  }
  return "?";
}

bool samples_ranges(DesignType d) {
  return d != DesignType::factorial && d != DesignType::one_at_a_time;
}

std::string axis_unit(const std::string& param) {
  if (param == kOmegaKey) return "rad/s";
  const ParamInfo* info = find_param(param);
  return info ? info->unit : "";
}

SweepSpec parse_sweep_spec(std::string_view text, const std::string& source_name) {
  Reader r(source_name);
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    throw InputError(source_name + ":" + std::to_string(e.source().begin.line) +
                     ": TOML syntax error: " + std::string(e.description()));
  }
  r.check_keys(root, "the sweep file",
               {"base", "model", "design", "axis", "frequency", "quantity", "output", "analysis"});
  SweepSpec spec;
  spec.source_name = source_name;
  spec.text = std::string(text);
  parse_base(r, root, spec);
  parse_model(r, root, spec);
  parse_design(r, root, spec);
  parse_axes(r, root, spec);
  parse_frequency(r, root, spec);
  parse_quantities(r, root, spec);
  parse_output(r, root, spec);
  parse_analysis(r, root, spec);
  if (samples_ranges(spec.design)) {
    const bool any_free = std::any_of(spec.axes.begin(), spec.axes.end(),
                                      [](const Axis& a) { return a.kind != AxisKind::coupled; });
    if (!any_free) {
      throw InputError(source_name + ": " + to_string(spec.design) +
                       " needs at least one [[axis]] range");
    }
  }
  return spec;
}

}  // namespace ringtire::sweeps
