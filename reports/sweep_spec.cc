#include "reports/sweep_spec.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ringtire::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string group_tag(const SweepGroup& g) { return g.label.empty() ? "" : "_" + g.label; }

/// One engine spec: a group and the quantities of one pressure term, in the spec's order.
struct EngineSpec {
  std::size_t group = 0;
  PressureTerm pressure = PressureTerm::follower;
  std::vector<std::size_t> quantities;
};

/// The engine specs of a sweep, in the order engine_sweeps() returns them.
std::vector<EngineSpec> engine_specs(const SweepSpec& spec) {
  std::vector<EngineSpec> out;
  for (std::size_t g = 0; g < spec.groups.size(); ++g) {
    const std::size_t first = out.size();
    for (std::size_t q = 0; q < spec.quantities.size(); ++q) {
      const PressureTerm pt = spec.quantities[q].options.pressure;
      std::size_t k = first;
      while (k < out.size() && out[k].pressure != pt) ++k;
      if (k == out.size()) out.push_back({g, pt, {}});
      out[k].quantities.push_back(q);
    }
  }
  return out;
}

}  // namespace

std::vector<double> logspace(double lo, double hi, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) {
    const double t = n > 1 ? static_cast<double>(i) / (n - 1) : 0.0;
    v.push_back(std::exp(std::log(lo) + t * (std::log(hi) - std::log(lo))));
  }
  return v;
}

std::vector<double> linspace(double lo, double hi, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) {
    const double t = n > 1 ? static_cast<double>(i) / (n - 1) : 0.0;
    v.push_back(lo + t * (hi - lo));
  }
  return v;
}

std::vector<SweepColumn> sweep_columns(const SweepSpec& spec) {
  std::vector<SweepColumn> cols;
  int position = 0;
  for (const auto& g : spec.groups) {
    for (const auto& q : spec.quantities) {
      const int style = q.style != 0 ? q.style : ++position;
      const std::string title = g.title.empty()   ? q.title
                                : q.title.empty() ? g.title
                                                  : q.title + ", " + g.title;
      cols.push_back({"omega_" + q.label + group_tag(g) + "_fwd_rad_s", title, false, style,
                      q.set, q.reference});
      if (q.backward) {
        cols.push_back({"omega_" + q.label + group_tag(g) + "_bwd_rad_s", title, true, style,
                        q.set, q.reference});
      }
    }
  }
  return cols;
}

TireParams sweep_base(const SweepSpec& spec, const std::vector<Assignment>& extra) {
  ParamSource source;
  source.preset = spec.preset;
  source.overrides = spec.overrides;
  source.overrides.insert(source.overrides.end(), extra.begin(), extra.end());
  return build_params(source);
}

std::vector<sweeps::SweepSpec> engine_sweeps(const SweepSpec& spec) {
  std::vector<sweeps::SweepSpec> out;
  for (const EngineSpec& e : engine_specs(spec)) {
    const SweepGroup& g = spec.groups[e.group];
    const FrequencyQuantity& q0 = spec.quantities[e.quantities.front()];
    ParamSource base;
    base.preset = spec.preset;
    base.overrides = spec.overrides;
    sweeps::SweepSpec s = sweeps::make_sweep_spec(
        g.label.empty() ? "figure sweep" : "figure sweep, group " + g.label, base);
    s.model.ring = q0.options.ring;
    s.model.wheel = q0.options.wheel;
    s.model.pressure = e.pressure;
    s.model.frame = q0.options.frame;
    s.model.Omega_rad_s = spec.Omega_rad_s;
    // Factorial order is last axis fastest: y (the blocks of a surface) before x; the group's
    // fixed values are one-value axes, so that they, like the axes, win over the report's --set.
    if (!spec.y_key.empty()) s.axes.push_back(sweeps::list_axis(spec.y_key, spec.y_values));
    for (const auto& [k, v] : g.set) s.axes.push_back(sweeps::list_axis(k, {v}));
    s.axes.push_back(sweeps::list_axis(g.x_key.empty() ? spec.x_key : g.x_key, spec.x_values));
    for (const auto& c : spec.couplings) {
      s.axes.push_back(sweeps::coupled_axis(c.target, c.source, c.factor));
    }
    for (const std::size_t qi : e.quantities) {
      const FrequencyQuantity& q = spec.quantities[qi];
      sweeps::add_quantity(s, "natural_frequencies", q.label,
                           {{"n", std::vector<int>{q.n}},
                            {"set", to_string(q.set)},
                            {"branch", q.backward ? "both" : "forward"},
                            {"ring", to_string(q.options.ring)},
                            {"wheel", to_string(q.options.wheel)},
                            {"frame", to_string(q.options.frame)}});
    }
    sweeps::finish_sweep_spec(s);
    out.push_back(std::move(s));
  }
  return out;
}

DataTable sweep_table(const SweepSpec& spec, const std::vector<sweeps::SweepResult>& results) {
  const std::vector<EngineSpec> specs = engine_specs(spec);
  if (results.size() != specs.size()) {
    throw std::out_of_range("sweep_table: " + std::to_string(results.size()) +
                            " results for " + std::to_string(specs.size()) + " specs");
  }
  const bool surface = !spec.y_key.empty();
  const std::size_t rows = spec.x_values.size() * (surface ? spec.y_values.size() : 1);
  DataTable t;
  t.columns.push_back(spec.x_column);
  if (surface) t.columns.push_back(spec.y_column);
  for (const auto& c : sweep_columns(spec)) t.columns.push_back(c.name);
  t.rows.assign(rows, std::vector<double>(t.columns.size(), kNaN));
  if (surface) t.block_rows = spec.x_values.size();

  const sweeps::SweepResult& r0 = results.front();
  const std::string x_key = spec.groups.front().x_key.empty() ? spec.x_key
                                                               : spec.groups.front().x_key;
  if (r0.points != rows) throw std::out_of_range("sweep_table: point count differs from the spec");
  const std::size_t ax = r0.axis_index(x_key);
  for (std::size_t p = 0; p < rows; ++p) {
    t.rows[p][0] = r0.axis(p, ax);
    if (surface) t.rows[p][1] = r0.axis(p, r0.axis_index(spec.y_key));
  }
  // The columns in sweep_columns() order: groups, then quantities, (+) then (-).
  std::size_t c = surface ? 2 : 1;
  for (std::size_t g = 0; g < spec.groups.size(); ++g) {
    for (std::size_t qi = 0; qi < spec.quantities.size(); ++qi) {
      const FrequencyQuantity& q = spec.quantities[qi];
      std::size_t k = 0;
      while (!(specs[k].group == g && specs[k].pressure == q.options.pressure)) ++k;
      const sweeps::ResultDataset& d = results[k].dataset(q.label);
      std::vector<Branch> branches = {Branch::forward};
      if (q.backward) branches.push_back(Branch::backward);
      for (const Branch b : branches) {
        const std::size_t e = d.column(sweeps::RootKey{q.n, q.set, b});
        for (std::size_t p = 0; p < rows; ++p) t.rows[p][c] = d.at(p, e);
        ++c;
      }
    }
  }
  return t;
}

}  // namespace ringtire::report
