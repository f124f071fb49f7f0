#include "reports/figure.h"

#include <stdexcept>

namespace ringtire::report {

const std::vector<FigureSpec>& figure_registry() {
  static const std::vector<FigureSpec> all = [] {
    std::vector<FigureSpec> v;
    add_chapter3_figures(v);
    add_chapter5_figures(v);
    add_chapter6_7_figures(v);
    add_chapter8_figures(v);
    add_independent_check_figures(v);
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

std::string figure_sweep_file(const FigureSpec& f, std::size_t k) {
  std::string name = "fig-" + f.id + ".sweep";
  if (k > 0) {
    name += '-';
    name += std::to_string(k + 1);
  }
  name += ".toml";
  return name;
}

sweeps::SweepSpec figure_sweep_spec(const FigureSpec& f, std::size_t k,
                                    const std::vector<Assignment>& extra) {
  sweeps::SweepSpec s = f.engine_sweeps.at(k);
  s.source_name = figure_sweep_file(f, k);
  for (const auto& [key, v] : extra) set_param(s.base, key, v);
  s.base.validate();
  sweeps::finish_sweep_spec(s);
  return s;
}

TireParams figure_params(const FigureSpec& f, const std::vector<Assignment>& extra) {
  if (!f.engine_sweeps.empty()) return figure_sweep_spec(f, 0, extra).base;
  ParamSource source;
  source.preset = f.preset;
  source.overrides = extra;
  return build_params(source);
}

FigureData compute_figure(const FigureSpec& f, const std::vector<Assignment>& extra, int threads) {
  if (f.engine_sweeps.empty() || !f.from_sweeps) {
    throw std::logic_error("figure " + f.id + " declares no engine sweeps");
  }
  std::vector<sweeps::SweepResult> results;
  TireParams base;
  for (std::size_t k = 0; k < f.engine_sweeps.size(); ++k) {
    const sweeps::SweepSpec spec = figure_sweep_spec(f, k, extra);
    if (k == 0) base = spec.base;
    results.push_back(sweeps::run_in_memory(spec, threads));
  }
  return f.from_sweeps(results, base);
}

}  // namespace ringtire::report
