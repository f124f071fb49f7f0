// `ringtire fit`: EI, kw, kv, lambda (any subset) from measured transfer functions by weighted
// nonlinear least squares (Ceres Solver), with the parameters' covariance and identifiability.
//
//   ringtire frf --preset bohm --functions H22 --freq 20:300:150 --modes 40 --format csv -o h22.csv
//   ringtire fit --measured H22=h22.csv --fit EI,kw,kv,lambda --modes 40 --start kw=5e5
//   ringtire fit --preset pirelli-heavy --measured H22=h22.csv --measured H11=h11.csv --fit EI,kw
//   ringtire fit --measured Hb1=drum.csv --residual logmag-phase --loss huber --format json
//   ringtire fit --measured H22=h22.csv --write-params fitted.toml    (the fitted tire as TOML)
#include <algorithm>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <optional>
#include <sstream>

#include "cli/command.h"
#include "cli/common.h"
#include "cli/measured_frf.h"
#include <ringtire/fit.h>
#include <ringtire/frf_functions.h>

namespace ringtire::cli {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

std::string num(double v, int digits = 6) { return output::number_text(v, digits); }

std::vector<std::string> split(const std::string& list, const std::string& option) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t c = list.find(',', start);
    std::string item = list.substr(start, c == std::string::npos ? std::string::npos : c - start);
    item.erase(0, item.find_first_not_of(' '));
    item.erase(item.find_last_not_of(' ') + 1);
    if (item.empty()) {
      throw InputError(option + ": empty name in '" + list + "' (expected e.g. EI,kw,kv,lambda)");
    }
    out.push_back(item);
    if (c == std::string::npos) break;
    start = c + 1;
  }
  return out;
}

/// The library names its options as fields ("fit", "loss_scale"); the user typed flags.
[[noreturn]] void rethrow_with_flag(const InputError& e) {
  static const std::pair<const char*, const char*> kFlags[] = {
      {"fit", "--fit"},
      {"measured", "--measured"},
      {"loss_scale", "--loss-scale"},
      {"max_iterations", "--max-iterations"},
      {"max_relative_sigma", "--max-relative-sigma"},
      {"EI", "--start/--set"},
      {"kw", "--start/--set"},
      {"kv", "--start/--set"},
      {"lambda", "--start/--set"}};
  for (const auto& [key, flag] : kFlags) {
    if (e.parameter() == key) throw InputError(std::string(flag) + ": " + e.what());
  }
  throw InputError(cli_error_text(e));
}

/// --measured FUNCTION=FILE.
MeasuredFrf read_measured(const std::string& arg, Quantity quantity) {
  const std::size_t eq = arg.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == arg.size()) {
    throw InputError("--measured '" + arg +
                     "': expected FUNCTION=FILE, e.g. H22=h22.csv (FUNCTION a name of "
                     "`ringtire frf --help`)");
  }
  const std::string name = arg.substr(0, eq);
  if (find_function(name) == nullptr) {
    throw InputError("--measured '" + arg + "': unknown function '" + name +
                     "' (see `ringtire frf --help` for the names: H11 ... H55, Ha1 ... Hg3, "
                     "T11 ... T55, det, det_alpha)");
  }
  try {
    return load_measured_frf(arg.substr(eq + 1), name, quantity);
  } catch (const InputError& e) {
    throw InputError("--measured: " + std::string(e.what()));
  }
}

/// The shortest text that reads back to the same double.
std::string shortest(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

/// The fitted tire as a parameter file (parse_params_toml reads it back).
std::string params_toml(const TireParams& p, const FitResult& r, const std::string& command) {
  std::ostringstream os;
  os << "# ringtire fit: " << command << "\n";
  os << "# fitted:";
  for (const auto& fp : r.parameters) {
    os << " " << fp.key << " = " << num(fp.value) << " +- " << num(fp.sigma, 3) << " " << fp.unit
       << (fp.identifiable ? "" : " (not identifiable)") << ";";
  }
  os << "\n";
  for (const auto& info : param_table()) {
    std::string key = info.key;
    key.resize(std::max<std::size_t>(key.size(), 7), ' ');
    os << key << "= " << shortest(p.*(info.field)) << "  # [" << info.unit << "] " << info.help
       << "\n";
  }
  return os.str();
}

int run_fit(const std::vector<std::string>& args) {
  po::options_description desc("ringtire fit options");
  add_common_options(desc);
  add_pressure_term_option(desc);
  const FitOptions defaults;
  desc.add_options()(
      "measured", po::value<std::vector<std::string>>()->required(),
      "FUNCTION=FILE (repeatable): a measured FRF of one function of `ringtire frf --help` "
      "(H22, Hb1, ...): a UFF 58/58b file (FILE#K: its dataset K; FILE: its only dataset, or "
      "the one with the function's nodes and directions), or CSV with columns f_hz,re,im [Hz, "
      "unit of the function and --quantity] or the layout of `ringtire frf --format csv` "
      "(f_hz,...,NAME_re,NAME_im)")(
      "fit", po::value<std::string>()->default_value("EI,kw,kv,lambda"),
      "the parameters varied, any of EI [N m^2], kw [N/m^2], kv [N/m^2], lambda [-]; the "
      "others stay at the tire's values")(
      "start", po::value<std::vector<std::string>>(),
      "KEY=VALUE (repeatable): start value of a fitted parameter [its SI unit] (default: the "
      "tire of --preset/--params/--set)")(
      "quantity", po::value<std::string>()->default_value("receptance"),
      "of every measured FRF: receptance, mobility or accelerance")(
      "speed", po::value<double>()->default_value(0.0), "rotating speed Omega [rad/s]")(
      "ring", po::value<std::string>()->default_value("inextensible"),
      "inextensible (the thesis's, EA -> inf) or extensible (finite EA)")(
      "damping-model", po::value<std::string>()->default_value("thesis"),
      "thesis (Eq. 4.9) or relative (see `ringtire frf --help`)")(
      "modes", po::value<int>()->default_value(FrfOptions{}.modes),
      "highest order N summed explicitly, n = 0..N")(
      "no-tail", "switch off the residual correction of the orders n > N")(
      "residual", po::value<std::string>()->default_value(to_string(defaults.residual)),
      "complex: w_k (H - H_k) as (re, im); logmag-phase: w_k |H_k| ln(H / H_k) as (log "
      "magnitude, phase)")(
      "weight", po::value<std::string>()->default_value(to_string(defaults.weight)),
      "relative: w_k = 1/|H_k| (every point counts alike, default); uniform: w_k = 1/rms|H_k| "
      "of the FRF (the resonance peaks dominate)")(
      "loss", po::value<std::string>()->default_value(to_string(defaults.loss)),
      "robust loss of the weighted residuals: none, huber or cauchy")(
      "loss-scale",
      po::value<double>()->default_value(defaults.loss_scale,
                                         output::number_text(defaults.loss_scale, 6)),
      "scale a of --loss huber|cauchy, in weighted residual units [-] (0.1: 10 % relative)")(
      "jacobian", po::value<std::string>()->default_value(to_string(defaults.jacobian)),
      "Jacobian of the iterations: central (differences of the batched kernel, default) or "
      "analytic (dH/dp by forward mode through the n-series, exact, several times slower); "
      "the covariance is from the analytic Jacobian either way")(
      "no-log-stage",
      "--residual complex: skip the first stage in log magnitude and phase (and its model "
      "weights); start the complex residual from the start values with the measured weights")(
      "max-iterations", po::value<int>()->default_value(defaults.max_iterations),
      "Levenberg-Marquardt iterations per stage, [1, 10000]")(
      "max-relative-sigma", po::value<double>()->default_value(defaults.max_relative_sigma),
      "a parameter with sigma/value above this is reported not identifiable [-]")(
      "write-params", po::value<std::string>(),
      "write the fitted tire (all parameters) as a TOML parameter file for --params");
  po::variables_map vm;
  if (!parse_command_line(
          args, desc, vm, "usage: ringtire fit --measured FUNCTION=FILE.csv [options]",
          "Fits tire parameters to measured transfer functions by weighted nonlinear least\n"
          "squares (Ceres Solver, Levenberg-Marquardt, bounds of the parameter ranges). The\n"
          "parameters vary in log space, p = p_start exp(x). The standard deviations are the\n"
          "square roots of the diagonal of s^2 (J^T J)^-1 in log space, s^2 = 2 cost / (m - p)\n"
          "(the residual variance of m residuals and p parameters: the noise level is estimated\n"
          "from the misfit), transformed to first order, sigma_p = p sigma_x. A parameter with\n"
          "sigma/value above --max-relative-sigma, one that ends on a bound, and all parameters\n"
          "of a rank-deficient J^T J are reported not identifiable (with a warning on stderr).\n"
          "With --residual complex the fit first runs in log magnitude and phase from the\n"
          "start (robust to a start far off), then in the complex residual from there.\n"
          "Formats: table (default) or json.\n\n"
          "Example (synthetic 'measurement' from the model itself):\n"
          "  ringtire frf --functions H22 --freq 20:300:150 --modes 40 --format csv -o h22.csv\n"
          "  ringtire fit --measured H22=h22.csv --modes 40 --start EI=2 --start kw=3e5\n")) {
    return 0;
  }
  const CommonOptions common = read_common_options(vm);
  if (common.format == Format::csv) {
    throw InputError("--format 'csv' is not a format of ringtire fit: allowed table, json");
  }

  FitOptions opt;
  opt.parameters = split(vm["fit"].as<std::string>(), "--fit");
  opt.quantity = parse_quantity(vm["quantity"].as<std::string>());
  opt.residual = parse_fit_residual(vm["residual"].as<std::string>(), "--residual");
  opt.weight = parse_fit_weight(vm["weight"].as<std::string>(), "--weight");
  opt.loss = parse_fit_loss(vm["loss"].as<std::string>(), "--loss");
  opt.loss_scale = vm["loss-scale"].as<double>();
  opt.jacobian = parse_fit_jacobian(vm["jacobian"].as<std::string>(), "--jacobian");
  opt.max_iterations = vm["max-iterations"].as<int>();
  opt.log_stage = vm.count("no-log-stage") == 0;
  opt.max_relative_sigma = vm["max-relative-sigma"].as<double>();
  try {
    opt.validate();
  } catch (const InputError& e) {
    rethrow_with_flag(e);
  }

  TireParams start = common.params;
  if (vm.count("start")) {
    for (const auto& s : vm["start"].as<std::vector<std::string>>()) {
      ParamOverride o;
      try {
        o = parse_param_assignment(s);
        if (std::find(opt.parameters.begin(), opt.parameters.end(), o.first) ==
            opt.parameters.end()) {
          throw InputError("'" + o.first + "' is not fitted (--fit " + vm["fit"].as<std::string>() +
                           "): set a fixed value with --set");
        }
        set_param(start, o.first, o.second);
      } catch (const InputError& e) {
        throw InputError("--start '" + s + "': " + e.what());
      }
    }
    try {
      start.validate();
    } catch (const InputError& e) {
      throw InputError(std::string("--start: ") + e.what());
    }
  }

  FrfOptions model;
  model.Omega_rad_s = vm["speed"].as<double>();
  model.ring = parse_ring_type(vm["ring"].as<std::string>());
  model.damping = parse_damping_model(vm["damping-model"].as<std::string>());
  model.pressure = read_pressure_term(vm);
  model.modes = vm["modes"].as<int>();
  model.tail = vm.count("no-tail") == 0;
  model.validate();

  std::vector<MeasuredFrf> measured;
  for (const auto& m : vm["measured"].as<std::vector<std::string>>()) {
    measured.push_back(read_measured(m, opt.quantity));
  }
  // Open the outputs before the fit: a bad path fails now, not after the work.
  OutputFile out(common.output);
  std::optional<OutputFile> params_out;
  if (vm.count("write-params"))
    params_out.emplace(vm["write-params"].as<std::string>(), "--write-params");

  FitResult r;
  try {
    r = fit_frf(start, model, measured, opt);
  } catch (const InputError& e) {
    rethrow_with_flag(e);
  }

  std::vector<std::string> warnings;
  if (!r.converged) {
    warnings.push_back("the fit did not converge (" + r.message +
                       "): the values are the last "
                       "iterate");
  }
  for (const auto& p : r.parameters) {
    if (!p.identifiable) {
      warnings.push_back(p.key + " is not identifiable from these data: " + p.reason);
    }
  }
  for (const auto& w : warnings) std::cerr << "warning: " << w << "\n";

  std::string fitted_keys;
  for (const auto& k : opt.parameters) fitted_keys += (fitted_keys.empty() ? "" : ",") + k;
  const std::vector<std::pair<std::string, std::string>> settings = {
      {"fit", fitted_keys},
      {"quantity", to_string(opt.quantity)},
      {"residual", to_string(opt.residual)},
      {"weight", to_string(opt.weight)},
      {"loss", to_string(opt.loss)},
      {"loss_scale", num(opt.loss_scale)},
      {"log_stage", opt.log_stage ? "yes" : "no"},
      {"jacobian", to_string(opt.jacobian)},
      {"speed_rad_s", num(model.Omega_rad_s, 12)},
      {"ring", to_string(model.ring)},
      {"damping_model", to_string(model.damping)},
      {"pressure_term", to_string(model.pressure)},
      {"modes", std::to_string(model.modes)},
      {"tail", model.tail ? "yes" : "no"}};
  const nlohmann::json prov = provenance_json(common, settings);

  // The text table: values to 6 significant digits, sigmas to 3 (JSON keeps every digit).
  ResultTable t;
  t.columns = {{"parameter"}, {"unit"},      {"start"},
               {"fitted"},    {"sigma"},     {"rel_sigma_percent", 2, "%"},
               {"lo_2sigma"}, {"hi_2sigma"}, {"identifiable"}};
  for (const auto& p : r.parameters) {
    t.add_row({p.key, p.unit, num(p.start), num(p.value), num(p.sigma, 3),
               100.0 * p.relative_sigma(), num(p.value - 2.0 * p.sigma),
               num(p.value + 2.0 * p.sigma), std::string(p.identifiable ? "yes" : "NO")});
  }

  if (common.format == Format::table) {
    std::ostream& os = out.stream();
    os << "Fit of " << fitted_keys << " to " << measured.size() << " measured FRF"
       << (measured.size() == 1 ? "" : "s") << " (" << to_string(opt.quantity) << "), tire "
       << common.preset_name << (common.params_file.empty() ? "" : " + " + common.params_file)
       << ", residual " << to_string(opt.residual) << ", weight " << to_string(opt.weight)
       << ", loss " << to_string(opt.loss) << ", " << to_string(model.ring)
       << " ring, N = " << model.modes << (model.tail ? " + tail" : "")
       << ", Omega = " << num(model.Omega_rad_s) << " rad/s\n";
    for (const auto& m : measured) {
      const auto [lo, hi] = std::minmax_element(m.f_hz.begin(), m.f_hz.end());
      os << "  " << m.function << " [" << function_unit(*find_function(m.function), opt.quantity)
         << "]: " << m.f_hz.size() << " points, " << num(*lo, 4) << " - " << num(*hi, 4) << " Hz ("
         << num(kTwoPi * *lo, 4) << " - " << num(kTwoPi * *hi, 4) << " rad/s), " << m.source
         << "\n";
    }
    os << "Ceres: " << (r.converged ? "converged" : "NOT converged") << " after " << r.iterations
       << " iterations (" << r.message << ")\n"
       << "  cost 1/2 sum r^2 ("
       << (opt.log_stage && opt.residual == FitResidual::complex ? "second stage, complex"
                                                                 : "one stage")
       << "): " << num(r.initial_cost, 4) << " -> " << num(r.final_cost, 4)
       << " [-], m = " << r.residuals
       << " residuals, residual variance s^2 = " << num(r.residual_variance, 4) << " [-]\n"
       << "  rms relative misfit |H - H_k|/|H_k| = " << num(100.0 * r.rms_relative_misfit, 3)
       << " %, reciprocal condition number of J^T J (log space) " << num(r.reciprocal_condition, 3)
       << "\n"
       << "Standard deviations: sqrt(diag(s^2 (J^T J)^-1)) in log space, s^2 = 2 cost/(m - p), "
          "to first order sigma_p = p sigma_x\n\n";
    output::write_text(os, t, "Fitted parameters");
    os << "\nCorrelation matrix [-]" << (r.covariance_ok ? "" : ": none, J^T J is rank-deficient")
       << "\n";
    if (r.covariance_ok) {
      os << "        ";
      for (const auto& p : r.parameters) os << std::setw(9) << p.key;
      os << "\n";
      for (std::size_t i = 0; i < r.parameters.size(); ++i) {
        os << "  " << std::left << std::setw(6) << r.parameters[i].key << std::right;
        for (std::size_t j = 0; j < r.parameters.size(); ++j) {
          std::ostringstream cell;
          cell << std::fixed << std::setprecision(4) << r.correlation(i, j);
          os << std::setw(9) << cell.str();
        }
        os << "\n";
      }
      os << "Covariance [unit_i unit_j]\n";
      for (std::size_t i = 0; i < r.parameters.size(); ++i) {
        os << "  " << std::left << std::setw(6) << r.parameters[i].key << std::right;
        for (std::size_t j = 0; j < r.parameters.size(); ++j) {
          os << std::setw(13) << num(r.covariance(i, j), 4);
        }
        os << "   [" << r.parameters[i].unit << " x (";
        for (std::size_t j = 0; j < r.parameters.size(); ++j) {
          os << (j ? ", " : "") << r.parameters[j].unit;
        }
        os << ")]\n";
      }
    }
    for (const auto& w : warnings) os << "warning: " << w << "\n";
  } else {
    nlohmann::json params = nlohmann::json::array();
    for (const auto& p : r.parameters) {
      params.push_back({{"key", p.key},
                        {"unit", p.unit},
                        {"start", p.start},
                        {"value", p.value},
                        {"sigma", r.covariance_ok ? nlohmann::json(p.sigma) : nlohmann::json()},
                        {"relative_sigma",
                         r.covariance_ok ? nlohmann::json(p.relative_sigma()) : nlohmann::json()},
                        {"lower_bound", p.lower},
                        {"upper_bound", p.upper},
                        {"at_bound", p.at_bound},
                        {"identifiable", p.identifiable},
                        {"reason", p.reason}});
    }
    const auto matrix = [&](const Eigen::MatrixXd& m) {
      if (!r.covariance_ok) return nlohmann::json();
      nlohmann::json rows = nlohmann::json::array();
      for (int i = 0; i < m.rows(); ++i) {
        nlohmann::json row = nlohmann::json::array();
        for (int j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
        rows.push_back(row);
      }
      return rows;
    };
    nlohmann::json keys = nlohmann::json::array(), cov_units = nlohmann::json::array();
    for (const auto& p : r.parameters) {
      keys.push_back(p.key);
      nlohmann::json row = nlohmann::json::array();
      for (const auto& q : r.parameters) row.push_back(p.unit + " x " + q.unit);
      cov_units.push_back(row);
    }
    nlohmann::json meas = nlohmann::json::array();
    for (const auto& m : measured) {
      meas.push_back({{"function", m.function},
                      {"unit", function_unit(*find_function(m.function), opt.quantity)},
                      {"points", m.f_hz.size()},
                      {"f_min_hz", *std::min_element(m.f_hz.begin(), m.f_hz.end())},
                      {"f_max_hz", *std::max_element(m.f_hz.begin(), m.f_hz.end())},
                      {"source", m.source}});
    }
    const nlohmann::json j = {
        {"converged", r.converged},
        {"message", r.message},
        {"iterations", r.iterations},
        {"initial_cost", r.initial_cost},
        {"final_cost", r.final_cost},
        {"residuals", r.residuals},
        {"residual_variance", r.residual_variance},
        {"rms_relative_misfit", r.rms_relative_misfit},
        {"reciprocal_condition", r.reciprocal_condition},
        {"sigma_method",
         "sqrt(diag(s^2 (J^T J)^-1)) in log space, s^2 = 2 cost/(m - p), sigma_p = p sigma_x "
         "(first order)"},
        {"parameters", params},
        {"keys", keys},
        {"covariance_ok", r.covariance_ok},
        {"covariance", matrix(r.covariance)},
        {"covariance_units", cov_units},
        {"correlation", matrix(r.correlation)},
        {"measured", meas},
        {"warnings", warnings},
        {"units",
         {{"cost", "-"},
          {"residual_variance", "-"},
          {"rms_relative_misfit", "-"},
          {"relative_sigma", "-"},
          {"correlation", "-"},
          {"frequencies", "Hz"}}},
        {"provenance", prov}};
    out.stream() << j.dump(2) << "\n";
  }
  if (params_out) {
    params_out->stream() << params_toml(r.params, r, invocation());
    params_out->commit();
  }
  out.commit();
  return 0;
}

const CommandRegistrar reg{
    {"fit", "EI, kw, kv, lambda from measured FRFs (least squares, Ceres), with covariance",
     &run_fit}};

}  // namespace
}  // namespace ringtire::cli
