#include "reports/figure.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <ringtire/frf_functions.h>

namespace ringtire::report {

const std::vector<FigureSpec>& figure_registry() {
  static const std::vector<FigureSpec> all = [] {
    std::vector<FigureSpec> v;
    add_chapter3_figures(v);
    add_chapter5_figures(v);
    add_chapter6_7_figures(v);
    add_road_input_figures(v);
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

bool on_default_tire(const FigureSpec& f) {
  if (f.preset != kDefaultPreset) return false;
  for (const auto& s : f.engine_sweeps) {
    if (s.preset_name != kDefaultPreset || !s.params_file.empty()) return false;
  }
  return true;
}

std::vector<Assignment> applicable_set(const FigureSpec& f, const std::vector<Assignment>& extra) {
  return on_default_tire(f) ? extra : std::vector<Assignment>{};
}

sweeps::SweepSpec figure_sweep_spec(const FigureSpec& f, std::size_t k,
                                    const std::vector<Assignment>& extra) {
  sweeps::SweepSpec s = f.engine_sweeps.at(k);
  s.source_name = figure_sweep_file(f, k);
  for (const auto& [key, v] : applicable_set(f, extra)) set_param(s.base, key, v);
  s.base.validate();
  sweeps::finish_sweep_spec(s);
  return s;
}

TireParams figure_params(const FigureSpec& f, const std::vector<Assignment>& extra) {
  if (!f.engine_sweeps.empty()) return figure_sweep_spec(f, 0, extra).base;
  ParamSource source;
  source.preset = f.preset;
  source.overrides = applicable_set(f, extra);
  return build_params(source);
}

namespace {

/// The unit of a column whose name carries none, from the report's naming: transfer-function
/// magnitudes <fn>_abs (and _light_abs, _modal_abs, _direct_abs, prefixed ones such as
/// point_Hb1_abs), the axle-force and -motion ratios Fz, Z of a road input W, relative errors,
/// normalised mode shapes w_*, v_* and the order n. "" when none applies.
std::string column_unit(const std::string& c) {
  if (c.ends_with("_rel_err") || c.ends_with("_rel_diff") || c == "rel_error") {
    return "- (relative)";
  }
  if ((c.rfind("w_", 0) == 0 || c.rfind("v_", 0) == 0)) {
    return "- (normalised: the larger peak of w and v is 1)";
  }
  if (c == "n") return "- (order)";
  if (!(c.ends_with("_abs") || c.ends_with("_re") || c.ends_with("_im"))) return "";
  // the tokens of the name, e.g. point Hb1 abs, Ha1 direct M720 abs, det alpha light abs
  std::vector<std::string> tokens;
  std::string cur;
  for (char ch : c + "_") {
    if (ch == '_') {
      if (!cur.empty()) tokens.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::string& t = tokens[i];
    if (t == "det" && i + 1 < tokens.size() && tokens[i + 1] == "alpha") {
      return find_function("det_alpha")->unit;
    }
    if (const FunctionInfo* fn = find_function(t)) return fn->unit;
    if (t == "Fz") return "N/m";  // F_z / W
    if (t == "Z") return "m/m";   // Z / W
  }
  return "";
}

}  // namespace

std::string narrow_log_tics(const std::string& axis, double lo, double hi) {
  if (!(lo > 0) || !(hi > lo) || hi / lo >= 100.0) return "";
  std::string tics;
  for (int e = static_cast<int>(std::floor(std::log10(lo))); e <= std::ceil(std::log10(hi)); ++e) {
    for (int m : {1, 2, 5}) {
      const double v = m * std::pow(10.0, e);
      if (v < lo / 1.02 || v > hi * 1.02) continue;
      const std::string label =
          (m == 1 ? "" : std::to_string(m) + "×") + "10^{" + std::to_string(e) + "}";
      char value[32];
      std::snprintf(value, sizeof value, "%.17g", v);
      tics += (tics.empty() ? "" : ", ") + std::string("'") + label + "' " + value;
    }
  }
  return tics.empty() ? "" : "set " + axis + "tics (" + tics + ")";
}

void complete_units(DataTable& t) {
  for (const auto& c : t.columns) {
    if (has_unit(t, c)) continue;
    const std::string u = column_unit(c);
    if (!u.empty()) t.units.emplace_back(c, u);
  }
}

FigureData compute_figure(const FigureSpec& f, const std::vector<Assignment>& extra, int threads) {
  if (f.compute) {
    FigureData d = f.compute(figure_params(f, extra));
    complete_units(d.table);
    return d;
  }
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
  FigureData d = f.from_sweeps(results, base);
  complete_units(d.table);
  return d;
}

}  // namespace ringtire::report
