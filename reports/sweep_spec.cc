#include "reports/sweep_spec.h"

#include <cmath>
#include <limits>
#include <optional>

namespace ringtire::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void assign(TireParams& p, double& Omega_rad_s, const std::string& key, double value) {
  if (key == "Omega") {
    Omega_rad_s = value;
  } else {
    set_param(p, key, value);
  }
}

double read(const TireParams& p, double Omega_rad_s, const std::string& key) {
  return key == "Omega" ? Omega_rad_s : get_param(p, key);
}

std::string group_tag(const SweepGroup& g) { return g.label.empty() ? "" : "_" + g.label; }

/// The forward and backward roots of one set, NaN where absent.
std::pair<double, double> pick(const std::vector<NaturalFrequency>& roots, FrequencySet set) {
  double fwd = kNaN;
  double bwd = kNaN;
  for (const auto& r : roots) {
    if (r.set != set) continue;
    if (r.branch == Branch::forward && std::isnan(fwd)) fwd = r.omega_rad_s;
    if (r.branch == Branch::backward && std::isnan(bwd)) bwd = r.omega_rad_s;
  }
  return {fwd, bwd};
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
      const std::string title = g.title.empty() ? q.title : q.title + ", " + g.title;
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
  TireParams p = preset(spec.preset);
  for (const auto& [k, v] : spec.overrides) set_param(p, k, v);
  for (const auto& [k, v] : extra) set_param(p, k, v);
  p.validate();
  return p;
}

DataTable run_sweep(const SweepSpec& spec, const std::vector<Assignment>& extra, int threads) {
  const TireParams base = sweep_base(spec, extra);
  const bool surface = !spec.y_key.empty();
  const std::size_t ny = surface ? spec.y_values.size() : 1;
  const std::size_t nx = spec.x_values.size();

  DataTable t;
  t.columns.push_back(spec.x_column);
  if (surface) t.columns.push_back(spec.y_column);
  for (const auto& c : sweep_columns(spec)) t.columns.push_back(c.name);
  t.rows.assign(nx * ny, std::vector<double>(t.columns.size(), kNaN));
  if (surface) t.block_rows = nx;

  auto point = [&](const SweepGroup& g, std::size_t ix, std::size_t iy, TireParams& p,
                   double& Om) {
    p = base;
    Om = spec.Omega_rad_s;
    for (const auto& [k, v] : g.set) assign(p, Om, k, v);
    assign(p, Om, g.x_key.empty() ? spec.x_key : g.x_key, spec.x_values[ix]);
    if (surface) assign(p, Om, spec.y_key, spec.y_values[iy]);
    for (const auto& cp : spec.couplings) {
      assign(p, Om, cp.target, cp.factor * read(p, Om, cp.source));
    }
  };
  // Validate every point before the parallel region: set_param throws for a value out of range,
  // and an exception must not leave an OpenMP loop.
  for (const auto& g : spec.groups) {
    for (std::size_t iy = 0; iy < ny; ++iy) {
      for (std::size_t ix = 0; ix < nx; ++ix) {
        TireParams p;
        double Om = 0.0;
        point(g, ix, iy, p, Om);
        p.validate();
      }
    }
  }

  const long total = static_cast<long>(nx * ny);
  // Rows are independent and of similar cost; a static schedule keeps the assignment of rows to
  // threads fixed, and each row is written by exactly one thread.
#pragma omp parallel for schedule(static) num_threads(threads > 0 ? threads : 1)
  for (long idx = 0; idx < total; ++idx) {
    const std::size_t iy = static_cast<std::size_t>(idx) / nx;
    const std::size_t ix = static_cast<std::size_t>(idx) % nx;
    auto& row = t.rows[static_cast<std::size_t>(idx)];
    row[0] = spec.x_values[ix];
    std::size_t c = 1;
    if (surface) row[c++] = spec.y_values[iy];
    for (const auto& g : spec.groups) {
      TireParams p;
      double Om = 0.0;
      point(g, ix, iy, p, Om);
      for (const auto& q : spec.quantities) {
        const auto [fwd, bwd] = pick(natural_frequencies(p, q.options, q.n, Om), q.set);
        row[c++] = fwd;
        if (q.backward) row[c++] = bwd;
      }
    }
  }
  return t;
}

}  // namespace ringtire::report
