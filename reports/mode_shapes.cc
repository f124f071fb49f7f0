#include "reports/mode_shapes.h"

#include <cmath>
#include <cstdlib>

#include "reports/checks.h"
#include <ringtire/sweep/spec.h>

namespace ringtire::report {
namespace {

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

std::string omega_entry(const ShapeRequest& r) {
  // the entry label of sweeps/quantity_modes.cc natural_frequencies
  return "n=" + std::to_string(r.n) + " " + to_string(r.set) + " " + to_string(r.branch);
}

}  // namespace

std::optional<NaturalFrequency> find_root(const TireParams& p, const ModeOptions& opt, int n,
                                          double Omega_rad_s, FrequencySet set, Branch branch) {
  for (const auto& r : natural_frequencies(p, opt, n, Omega_rad_s)) {
    if (r.set == set && r.branch == branch) return r;
  }
  return std::nullopt;
}

std::string mode_shape_toml(const std::string& preset, const std::vector<Assignment>& set,
                            const ModeOptions& opt, double Omega_rad_s,
                            const std::vector<ShapeRequest>& requests, int points) {
  std::string t = "[base]\npreset = " + quoted(preset) + "\n";
  if (!set.empty()) {
    t += "\n[base.set]\n";
    for (const auto& [k, v] : set) t += k + " = " + toml_number(v) + "\n";
  }
  t += "\n[model]\nring = " + quoted(to_string(opt.ring)) + "\nwheel = " +
       quoted(to_string(opt.wheel)) + "\npressure = " + quoted(to_string(opt.pressure)) +
       "\nframe = " + quoted(to_string(opt.frame)) + "\nOmega = " + toml_number(Omega_rad_s) +
       "\n";
  for (const auto& r : requests) {
    const std::string which = "\nn = " + std::to_string(r.n) + "\nset = " +
                              quoted(to_string(r.set)) + "\nbranch = " +
                              quoted(to_string(r.branch)) + "\n";
    t += "\n[[quantity]]\nkind = \"mode_shape\"\nname = " + quoted(r.tag) + which +
         "points = " + std::to_string(points) + "\n";
    t += "\n[[quantity]]\nkind = \"natural_frequencies\"\nname = " + quoted(r.tag + "_omega") +
         which;
  }
  return t;
}

FigureData mode_shape_data(const sweeps::SweepResult& result,
                           const std::vector<ShapeRequest>& requests, int rows, int cols) {
  constexpr double kScale = 0.15;  // drawing scale of the normalized displacement
  FigureData d;
  d.rows = rows;
  d.cols = cols;
  d.table.columns.push_back("theta_rad");
  std::vector<const sweeps::ResultDataset*> w;
  std::vector<const sweeps::ResultDataset*> v;
  for (const auto& r : requests) {
    w.push_back(&result.dataset(r.tag + "_w"));
    v.push_back(&result.dataset(r.tag + "_v"));
    d.table.columns.push_back("w_" + r.tag);
    d.table.columns.push_back("v_" + r.tag);
    const auto& om = result.dataset(r.tag + "_omega");
    const double omega = om.at(0, om.column(omega_entry(r)));

    Plot plot;
    plot.title = r.title + ", ω = " + checks::num(std::abs(omega)) + " rad/s";
    plot.square = true;
    plot.no_axes = true;
    plot.extra = "set xrange [-1.35:1.35]\nset yrange [-1.35:1.35]\nunset key";
    const std::string s = std::to_string(kScale);
    const std::string wc = "column('w_" + r.tag + "')";
    const std::string vc = "column('v_" + r.tag + "')";
    plot.curves.push_back({"(cos($1)):(sin($1))", "", 8, true, true, false, ""});
    plot.curves.push_back({"((1+" + s + "*" + wc + ")*cos($1)-" + s + "*" + vc +
                               "*sin($1)):((1+" + s + "*" + wc + ")*sin($1)+" + s + "*" + vc +
                               "*cos($1))",
                           "", 1, false, false, false, ""});
    d.plots.push_back(plot);
  }
  // The angles are the entry labels "theta_rad=VALUE" of the mode_shape datasets.
  const auto& labels = w.front()->columns;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const std::string& lab = labels[i];
    std::vector<double> row{std::strtod(lab.c_str() + lab.find('=') + 1, nullptr)};
    for (std::size_t k = 0; k < requests.size(); ++k) {
      row.push_back(w[k]->at(0, i));
      row.push_back(v[k]->at(0, i));
    }
    d.table.add_row(std::move(row));
  }
  return d;
}

}  // namespace ringtire::report
