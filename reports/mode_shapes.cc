#include "reports/mode_shapes.h"

#include <cmath>
#include <cstdlib>

#include "reports/checks.h"
#include <ringtire/sweep/spec.h>

namespace ringtire::report {
std::optional<NaturalFrequency> find_root(const TireParams& p, const ModeOptions& opt, int n,
                                          double Omega_rad_s, FrequencySet set, Branch branch) {
  for (const auto& r : natural_frequencies(p, opt, n, Omega_rad_s)) {
    if (r.set == set && r.branch == branch) return r;
  }
  return std::nullopt;
}

sweeps::SweepSpec mode_shape_sweep(const std::string& preset, const std::vector<Assignment>& set,
                                   const ModeOptions& opt, double Omega_rad_s,
                                   const std::vector<ShapeRequest>& requests, int points) {
  ParamSource base;
  base.preset = preset;
  base.overrides = set;
  sweeps::SweepSpec s = sweeps::make_sweep_spec("mode-shape figure", base);
  s.model.ring = opt.ring;
  s.model.wheel = opt.wheel;
  s.model.pressure = opt.pressure;
  s.model.frame = opt.frame;
  s.model.Omega_rad_s = Omega_rad_s;
  for (const auto& r : requests) {
    const std::vector<std::pair<std::string, sweeps::OptionValue>> which = {
        {"n", r.n}, {"set", to_string(r.set)}, {"branch", to_string(r.branch)}};
    auto shape = which;
    shape.emplace_back("points", points);
    sweeps::add_quantity(s, "mode_shape", r.tag, shape);
    sweeps::add_quantity(s, "natural_frequencies", r.tag + "_omega", which);
  }
  sweeps::finish_sweep_spec(s);
  return s;
}

FigureData mode_shape_data(const sweeps::SweepResult& result,
                           const std::vector<ShapeRequest>& requests, int rows, int cols) {
  constexpr double kScale = 0.15;  // drawing scale of the normalized displacement
  constexpr int kMarkerStep = 10;  // every 10th of the samples carries an arrow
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
    const double omega = om.at(0, om.column(sweeps::RootKey{r.n, r.set, r.branch}));

    Plot plot;
    // Eq. (3.22a): w ~ cos(nθ + ωt) travels at dθ/dt = -ω/n, clockwise in the drawing for ω > 0
    const std::string travel = r.n == 0 || !std::isfinite(omega) ? ""
                               : omega > 0                       ? ", travels ↻"
                                                                 : ", travels ↺";
    plot.title = r.title + ", ω = " + checks::num(std::abs(omega)) + " rad/s" + travel;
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
    // The motion of material points: an arrow from the undeformed to the displaced position of
    // every kMarkerStep-th sample, so that tangential motion (the rotational mode) shows too.
    Curve arrows;
    const std::string every = "(int($0) % " + std::to_string(kMarkerStep) + " == 0 ? ";
    arrows.using_expr = every + "cos($1) : NaN):(sin($1)):(" + s + "*(" + wc + "*cos($1)-" + vc +
                        "*sin($1))):(" + s + "*(" + wc + "*sin($1)+" + vc + "*cos($1)))";
    arrows.style = 2;
    arrows.with = "vectors head size 0.04,25 filled";
    plot.curves.push_back(arrows);
    d.plots.push_back(plot);
  }
  bool waves = false;
  for (const auto& r : requests) waves = waves || r.n >= 1;
  d.notes.push_back(
      "Solid: the ring at t = 0, displaced by " + checks::num(kScale) +
      " of its normalised amplitude; dotted: the undeformed ring; arrows: the motion of material "
      "points (radial w and tangential v, Eq. 3.22)." +
      std::string(waves ? " A mode of order n ≥ 1 is a wave that travels at −ω/n relative to the "
                          "ring (Eq. 3.22a): clockwise (↻) in the drawing for ω > 0, "
                          "anticlockwise (↺) for ω < 0."
                        : ""));
  // The angles are the entries' coordinates of the mode_shape datasets.
  const auto& theta = w.front()->coordinates;
  for (std::size_t i = 0; i < theta.size(); ++i) {
    std::vector<double> row{theta[i]};
    for (std::size_t k = 0; k < requests.size(); ++k) {
      row.push_back(w[k]->at(0, i));
      row.push_back(v[k]->at(0, i));
    }
    d.table.add_row(std::move(row));
  }
  return d;
}

}  // namespace ringtire::report
