#include "reports/figure.h"

#include <cmath>

namespace ringtire::report {

const std::vector<FigureSpec>& figure_registry() {
  static const std::vector<FigureSpec> all = [] {
    std::vector<FigureSpec> v;
    add_chapter3_figures(v);
    add_chapter5_figures(v);
    add_chapter6_7_figures(v);
    add_chapter8_figures(v);
    return v;
  }();
  return all;
}

const FigureSpec* find_figure(const std::string& id) {
  for (const auto& f : figure_registry()) {
    if (f.id == id) return &f;
  }
  return nullptr;
}

TireParams figure_params(const FigureSpec& f, const std::vector<Assignment>& extra) {
  if (f.sweep) return sweep_base(*f.sweep, extra);
  TireParams p = preset(f.preset);
  for (const auto& [k, v] : extra) set_param(p, k, v);
  p.validate();
  return p;
}

FigureData compute_figure(const FigureSpec& f, const std::vector<Assignment>& extra, int threads) {
  if (f.custom) return f.custom(extra);
  FigureData d;
  d.table = run_sweep(*f.sweep, extra, threads);
  Plot p = f.plot;
  const bool surface = !f.sweep->y_key.empty();
  p.surface = surface;
  for (const auto& c : sweep_columns(*f.sweep)) {
    Curve curve;
    // Surfaces keep the sign (the negative branch on one side, as Fig. 3.3); curves show the
    // backward branch as a magnitude, dashed, as Fig. 3.6.
    const std::string y = surface ? "(column('" + c.name + "'))"
                                  : "(abs(column('" + c.name + "')))";
    curve.using_expr = surface ? "1:2:" + y : "1:" + y;
    curve.title = c.title + (c.backward ? " (−)" : " (+)");
    curve.style = c.style;
    curve.dashed = c.backward;
    curve.thin = c.reference;
    p.curves.push_back(curve);
  }
  d.plots.push_back(p);
  return d;
}

}  // namespace ringtire::report
