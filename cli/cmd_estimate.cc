// `ringtire estimate`: EI, kw, kv from measured fixed-wheel natural frequencies (thesis Ch. 8).
//
//   ringtire estimate --preset pirelli-heavy --measured "0:69,5:186,6:216"
//   ringtire estimate --preset pirelli-heavy --measured table81.csv --use 0,5,6   (Table 8.4)
//   ringtire estimate --preset pirelli-heavy --measured table81.csv --format json

#include <charconv>
#include <cmath>
#include <iostream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "cli/command.h"
#include "cli/common.h"
#include "cli/parsers.h"
#include <ringtire/estimate.h>

namespace ringtire::cli {
namespace {

/// "0:69,5:186" or a CSV file with columns n,f_hz.
std::vector<MeasuredFrequency> read_measured(const std::string& arg) {
  if (arg.find(':') != std::string::npos) return parse_measured_pairs(arg);
  return parse_measured_csv(read_text_file(arg, "--measured file"), arg);
}

std::string fmt(double v, int digits) { return output::number_text(v, digits); }

int run_estimate(const std::vector<std::string>& args) {
  po::options_description desc("ringtire estimate options");
  add_common_options(desc);
  add_pressure_term_option(desc);
  desc.add_options()
      ("measured", po::value<std::string>()->required(),
       "measured fixed-wheel natural frequencies at Omega = 0: n:f_hz pairs (\"0:69,5:186,6:216\") "
       "or a CSV file with columns n,f_hz [Hz]")
      ("use", po::value<std::string>(),
       "orders used in the fit, e.g. 0,5,6 (default: all measured); the others are compared only")
      ("max-condition", po::value<double>()->default_value(EstimateOptions{}.max_condition),
       "largest accepted condition number of the (column-equilibrated) estimation matrix");
  po::variables_map vm;
  if (!parse_command_line(
          args, desc, vm, "usage: ringtire estimate --measured PAIRS|FILE.csv [options]",
          "Fits EI [N m^2], kw and kv [N/m^2] of Eq. (8.3) to measured natural frequencies of the\n"
          "tire on a fixed wheel; R, b, rhoA and p0 come from the preset/parameter file. Three\n"
          "orders give the thesis's exact solve, more a least-squares fit. Prints, for every\n"
          "measured mode, measured and calculated frequency and the error (as Table 8.4).\n")) {
    return 0;
  }
  const CommonOptions common = read_common_options(vm);
  const auto measured = read_measured(vm["measured"].as<std::string>());
  std::set<int> use;
  if (vm.count("use")) {
    std::istringstream ss(vm["use"].as<std::string>());
    std::string item;
    while (std::getline(ss, item, ',')) use.insert(parse_order(trim(item), "--use"));
    for (int n : use) {
      bool found = false;
      for (const auto& m : measured) found = found || m.n == n;
      if (!found) throw InputError("--use: order n = " + std::to_string(n) + " is not measured");
    }
  }
  std::vector<MeasuredFrequency> fit;
  for (const auto& m : measured) {
    if (use.empty() || use.count(m.n)) fit.push_back(m);
  }
  EstimateOptions opt;
  opt.pressure = read_pressure_term(vm);
  opt.max_condition = vm["max-condition"].as<double>();
  if (!(opt.max_condition >= 1.0)) {
    throw InputError("--max-condition must be >= 1 (got " + fmt(opt.max_condition, 6) + ")");
  }
  const EstimateResult r = estimate_stiffness(common.params, fit, opt);

  TireParams fitted = common.params;
  fitted.EI = r.EI;
  fitted.kw = r.kw;
  fitted.kv = r.kv;
  ResultTable t;
  t.columns = {{"n"}, {"measured_hz", 1}, {"calculated_hz", 2}, {"error_percent", 2}, {"used"}};
  for (const auto& m : measured) {
    const double f = fixed_wheel_frequency_hz(fitted, opt.pressure, m.n);
    const bool used = use.empty() || use.count(m.n);
    t.add_row({static_cast<long long>(m.n), m.f_hz, f, (f / m.f_hz - 1.0) * 100.0,
               std::string(used ? "yes" : "no")});
  }
  const std::vector<std::pair<std::string, std::string>> settings = {
      {"pressure_term", to_string(opt.pressure)}, {"fitted_modes", std::to_string(fit.size())}};
  const std::string fit_line = "EI = " + fmt(r.EI, 6) + " N m^2, kw = " + fmt(r.kw, 6) +
                               " N/m^2, kv = " + fmt(r.kv, 6) + " N/m^2, condition number " +
                               fmt(r.condition_number, 3) + ", rms residual " +
                               fmt(100.0 * r.rms_relative_residual, 3) + " %";
  OutputFile out(common.output);
  nlohmann::json prov = provenance_json(common, settings);
  switch (common.format) {
    case Format::table:
      out.stream() << "Stiffnesses from " << fit.size()
                   << " fixed-wheel natural frequencies, Eq. (8.3), pressure term "
                   << to_string(opt.pressure) << "; tire " << common.preset_name << "\n"
                   << "  EI = " << fmt(r.EI, 4) << " N m^2\n"
                   << "  kw = " << fmt(r.kw, 4) << " N/m^2\n"
                   << "  kv = " << fmt(r.kv, 4) << " N/m^2\n"
                   << "  condition number " << fmt(r.condition_number, 3)
                   << ", rms residual of the fitted modes "
                   << fmt(100.0 * r.rms_relative_residual, 3) << " %\n\n";
      output::write_text(out.stream(), t,
                         "Natural frequencies, fixed wheel, Omega = 0 (as Table 8.4)");
      break;
    case Format::csv:
      prov["settings"]["fit"] = fit_line;
      write_csv(out.stream(), t, prov);
      break;
    case Format::uff58:  // refused by read_common_options: this command has no FRF
      throw std::logic_error("--format uff58 reached a command without transfer functions");
    case Format::json: {
      const nlohmann::json j = {{"EI", r.EI},
                                {"kw", r.kw},
                                {"kv", r.kv},
                                {"units",
                                 {{"EI", "N m^2"},
                                  {"kw", "N/m^2"},
                                  {"kv", "N/m^2"},
                                  {"frequencies", "Hz"},
                                  {"error", "percent"}}},
                                {"condition_number", r.condition_number},
                                {"rms_relative_residual", r.rms_relative_residual},
                                {"residuals", output::rows_json(t)},
                                {"provenance", prov}};
      out.stream() << j.dump(2) << "\n";
      break;
    }
  }
  out.commit();
  return 0;
}

const CommandRegistrar reg{
    {"estimate", "EI, kw, kv from measured natural frequencies (Ch. 8), Tables 8.3/8.4",
     &run_estimate}};

}  // namespace
}  // namespace ringtire::cli
