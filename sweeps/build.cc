// Sweep specs built in code: the typed SweepSpec that parse_sweep_spec() reads a file into.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>
#include <stdexcept>

#include <ringtire/sweep/spec.h>
#include <ringtire/table.h>

namespace ringtire::sweeps {

std::vector<double> range_values(AxisKind kind, double from, double to, std::size_t count) {
  std::vector<double> v;
  v.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double s = count == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(count - 1);
    double x = kind == AxisKind::lin
                   ? from + (to - from) * s
                   : std::exp(std::log(from) + (std::log(to) - std::log(from)) * s);
    if (i == 0) x = from;  // the end points exactly as written
    if (i + 1 == count) x = to;
    v.push_back(x);
  }
  return v;
}

SweepSpec make_sweep_spec(const std::string& source_name, const ParamSource& base) {
  SweepSpec spec;
  spec.source_name = source_name;
  spec.preset_name = base.preset.empty() ? kDefaultPreset : base.preset;
  spec.params_file = base.file_text.empty() ? "" : base.file_name;
  spec.base = build_params(base);
  return spec;
}

Axis list_axis(const std::string& param, std::vector<double> values) {
  Axis a;
  a.param = param;
  a.kind = AxisKind::list;
  a.values = std::move(values);
  a.count = a.values.size();
  return a;
}

Axis range_axis(const std::string& param, AxisKind kind, double from, double to,
                std::size_t count) {
  if (kind != AxisKind::lin && kind != AxisKind::log) {
    throw std::invalid_argument("range_axis: kind must be lin or log");
  }
  Axis a;
  a.param = param;
  a.kind = kind;
  a.from = from;
  a.to = to;
  a.count = count;
  a.values = range_values(kind, from, to, count);
  return a;
}

Axis coupled_axis(const std::string& param, const std::string& source, double factor,
                  double offset) {
  Axis a;
  a.param = param;
  a.kind = AxisKind::coupled;
  a.coupled_to = source;
  a.factor = factor;
  a.offset = offset;
  return a;
}

void set_frequency_grid(SweepSpec& spec, const std::string& unit,
                        const std::vector<double>& values) {
  if (unit != "Hz" && unit != "rad/s") {
    throw std::invalid_argument("set_frequency_grid: unit '" + unit + "' is not Hz or rad/s");
  }
  const double scale = unit == "Hz" ? 2.0 * std::numbers::pi : 1.0;  // as the parser converts
  spec.frequency_unit = unit;
  spec.frequencies_rad_s.clear();
  for (double v : values) spec.frequencies_rad_s.push_back(v * scale);
}

namespace {

std::string double_text(double v) {
  return output::number_text(v, 17);  // as a file's float option reads
}

template <class T, class F>
std::string joined(const std::vector<T>& v, F text) {
  std::string s;
  for (const T& x : v) {
    if (!s.empty()) s += ',';
    s += text(x);  // appended: operator+ here trips a false -Wrestrict of GCC 12
  }
  return s;
}

}  // namespace

OptionValue::OptionValue(int v) : text(std::to_string(v)) {}
OptionValue::OptionValue(double v) : text(double_text(v)) {}
OptionValue::OptionValue(bool v) : text(v ? "true" : "false") {}
OptionValue::OptionValue(const char* v) : text(v) {}
OptionValue::OptionValue(const std::string& v) : text(v) {}
OptionValue::OptionValue(const std::vector<int>& v)
    : text(joined(v, [](int x) { return std::to_string(x); })) {}
OptionValue::OptionValue(const std::vector<double>& v) : text(joined(v, double_text)) {}
OptionValue::OptionValue(const std::vector<std::string>& v)
    : text(joined(v, [](const std::string& x) { return x; })) {}

QuantitySpec& add_quantity(SweepSpec& spec, const std::string& kind, const std::string& name,
                           const std::vector<std::pair<std::string, OptionValue>>& options) {
  std::set<std::string> names;
  for (const auto& q : spec.quantities) names.insert(q.name);
  QuantitySpec q;
  q.kind = kind;
  if (!name.empty()) {
    const bool ok = std::all_of(name.begin(), name.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
    });
    if (!ok)
      throw std::invalid_argument("quantity name '" + name + "' must be letters, digits and _");
    if (names.count(name) != 0)
      throw std::invalid_argument("quantity name '" + name + "' is used twice");
    q.name = name;
    q.named = true;
  } else {
    // The kind, numbered when a kind appears more than once (as parse_sweep_spec names them).
    q.name = kind;
    for (int k = 2; names.count(q.name) != 0; ++k) q.name = kind + "_" + std::to_string(k);
  }
  for (const auto& [key, value] : options) q.options[key] = value.text;
  spec.quantities.push_back(std::move(q));
  return spec.quantities.back();
}

void finish_sweep_spec(SweepSpec& spec) {
  std::stable_partition(spec.axes.begin(), spec.axes.end(),
                        [](const Axis& a) { return a.kind != AxisKind::coupled; });
  spec.text = to_toml(spec);
}

}  // namespace ringtire::sweeps
