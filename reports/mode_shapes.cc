#include "reports/mode_shapes.h"

#include <cmath>
#include <numbers>
#include <optional>

#include "reports/checks.h"

namespace ringtire::report {

std::optional<NaturalFrequency> find_root(const TireParams& p, const ModeOptions& opt, int n,
                                          double Omega_rad_s, FrequencySet set, Branch branch) {
  for (const auto& r : natural_frequencies(p, opt, n, Omega_rad_s)) {
    if (r.set == set && r.branch == branch) return r;
  }
  return std::nullopt;
}

FigureData mode_shape_figure(const TireParams& p, const ModeOptions& opt, double Omega_rad_s,
                             const std::vector<ShapeRequest>& requests, int rows, int cols,
                             int points) {
  constexpr double kScale = 0.15;  // drawing scale of the normalized displacement
  FigureData d;
  d.rows = rows;
  d.cols = cols;
  d.table.columns.push_back("theta_rad");
  std::vector<SampledShape> shapes;
  for (const auto& r : requests) {
    const auto root = find_root(p, opt, r.n, Omega_rad_s, r.set, r.branch);
    if (!root) {
      throw InputError("mode shape: no " + std::string(to_string(r.set)) + " " +
                       to_string(r.branch) + " root for n = " + std::to_string(r.n));
    }
    const NaturalMode mode = natural_mode(p, opt, r.n, Omega_rad_s, *root);
    shapes.push_back(sample_mode_shape(mode, points));
    d.table.columns.push_back("w_" + r.tag);
    d.table.columns.push_back("v_" + r.tag);

    Plot plot;
    plot.title = r.title + ", ω = " + checks::num(std::abs(root->omega_rad_s)) + " rad/s";
    plot.square = true;
    plot.no_axes = true;
    plot.extra = "set xrange [-1.35:1.35]\nset yrange [-1.35:1.35]\nunset key";
    const std::string s = std::to_string(kScale);
    const std::string w = "column('w_" + r.tag + "')";
    const std::string v = "column('v_" + r.tag + "')";
    plot.curves.push_back({"(cos($1)):(sin($1))", "", 8, true, true, false, ""});
    plot.curves.push_back({"((1+" + s + "*" + w + ")*cos($1)-" + s + "*" + v + "*sin($1)):((1+" +
                               s + "*" + w + ")*sin($1)+" + s + "*" + v + "*cos($1))",
                           "", 1, false, false, false, ""});
    d.plots.push_back(plot);
  }
  for (int i = 0; i < points; ++i) {
    std::vector<double> row{shapes.front().theta_rad.at(static_cast<std::size_t>(i))};
    for (const auto& s : shapes) {
      row.push_back(s.w.at(static_cast<std::size_t>(i)));
      row.push_back(s.v.at(static_cast<std::size_t>(i)));
    }
    d.table.add_row(std::move(row));
  }
  return d;
}

}  // namespace ringtire::report
