// `ringtire analyze OUT.h5`: the sensitivity indices of a finished sweep's responses, from the
// design recorded in the file (sweeps/include/ringtire/sweep/analysis.h, docs/sensitivity.md).
//
//   ringtire analyze doe.h5                              every real response, the design's method
//   ringtire analyze doe.h5 --response natural_frequencies --bootstrap 2000 --confidence 0.9
//   ringtire analyze doe.h5 --method surface --output table.csv
//   ringtire analyze qmc.h5 --method dgsm --response natural_frequencies
//   ringtire analyze doe.h5 --report sensitivity-report
#include <iostream>
#include <limits>
#include <numbers>

#include "cli/analyze.h"
#include "cli/command.h"
#include "cli/common.h"
#include "reports/sweep_report.h"
#include "ringtire/version.h"
#include <ringtire/sweep/analysis.h>

namespace ringtire::cli {
namespace {

using namespace ringtire::sweeps;

constexpr long long kMaxBootstrap = 100000;

std::string response_name(const ResponseAnalysis& r) { return r.quantity + "[" + r.label + "]"; }

/// A change of a response in rad/s, in Hz; NaN for a response of another unit.
double in_hz(double v, const std::string& unit) {
  return unit == "rad/s" ? v / (2.0 * std::numbers::pi) : std::numeric_limits<double>::quiet_NaN();
}

ResultTable result_table(const SweepAnalysis& a) {
  ResultTable t;
  if (a.method == "sobol") {
    t.columns = {{"response"},   {"unit"},           {"parameter"},
                 {"S1", 4, "-"}, {"S1_low", 4, "-"}, {"S1_high", 4, "-"},
                 {"ST", 4, "-"}, {"ST_low", 4, "-"}, {"ST_high", 4, "-"}};
  } else if (a.method == "dgsm") {
    // nu spans many decades between parameters of different units: general format
    t.columns = {{"response"},
                 {"unit"},
                 {"parameter"},
                 {"nu_unit"},
                 {"nu"},
                 {"nu_low"},
                 {"nu_high"},
                 {"ST_bound", 4, "-"},
                 {"ST_bound_low", 4, "-"},
                 {"ST_bound_high", 4, "-"}};
  } else if (a.method == "morris") {
    t.columns = {{"response"},        {"unit"},
                 {"parameter"},       {"mu_star_per_range", 4},
                 {"mu_per_range", 4}, {"sigma_per_range", 4},
                 {"effects"},         {"mu_star_per_range_hz", 4, "Hz"}};
  } else {
    t.columns = {{"response"},
                 {"unit"},
                 {"parameter"},
                 {"linear_coefficient_per_range", 4},
                 {"linear_coefficient_per_range_hz", 4, "Hz"},
                 {"r2_linear", 4, "-"},
                 {"r2_quadratic", 4, "-"}};
  }
  for (const ResponseAnalysis& r : a.responses) {
    for (std::size_t i = 0; i < a.parameters.size(); ++i) {
      const std::string name = response_name(r);
      if (a.method == "sobol") {
        const SobolIndices& s = r.sobol;
        t.add_row({name, r.unit, a.parameters[i], s.S1[i], s.S1_low[i], s.S1_high[i], s.ST[i],
                   s.ST_low[i], s.ST_high[i]});
      } else if (a.method == "dgsm") {
        const DgsmIndices& d = r.dgsm;
        // nu is per unit of the parameter, or of its logarithm on a log axis
        const std::string nu_unit = a.spacing[i] == "log"
                                        ? "(" + r.unit + ")^2/(ln " + a.parameters[i] + ")^2"
                                        : "(" + r.unit + ")^2/(" + a.units[i] + ")^2";
        t.add_row({name, r.unit, a.parameters[i], nu_unit, d.nu[i], d.nu_low[i], d.nu_high[i],
                   d.bound[i], d.bound_low[i], d.bound_high[i]});
      } else if (a.method == "morris") {
        const MorrisIndices& m = r.morris;
        t.add_row({name, r.unit, a.parameters[i], m.mu_star[i], m.mu[i], m.sigma[i],
                   static_cast<long long>(m.effects[i]), in_hz(m.mu_star[i], r.unit)});
      } else {
        t.add_row({name, r.unit, a.parameters[i], r.linear.coefficients[1 + i],
                   in_hz(r.linear.coefficients[1 + i], r.unit), r.linear.r2,
                   r.has_quadratic ? r.quadratic.r2 : std::numeric_limits<double>::quiet_NaN()});
      }
    }
  }
  return t;
}

}  // namespace

sweeps::SweepAnalysis analyze_and_print(const std::string& path, const sweeps::AnalysisOptions& opt,
                                        OutputFile* csv_out, const std::string& program) {
  const SweepAnalysis a = analyze_sweep_file(path, opt);
  ResultTable t = result_table(a);
  std::string title = "Sensitivity (" + a.method +
                      "), responses: " + std::to_string(a.responses.size()) +
                      ", parameters: " + std::to_string(a.parameters.size()) + ", " + a.design +
                      " design of " + std::to_string(a.points) + " points";
  if (a.method == "sobol" || a.method == "dgsm") {
    title += "; " + output::number_text(100.0 * opt.bootstrap.confidence, 6) +
             " % percentile intervals of " + std::to_string(opt.bootstrap.resamples) +
             " bootstrap resamples";
    if (a.method == "dgsm") {
      title += "; nu = E[(df/dp)^2], ST_bound = (b - a)^2 nu / (pi^2 D) >= ST";
    }
  } else {
    title += "; per range: the change of the response over the parameter's whole range";
  }
  std::cout << "Parameter ranges:";
  for (std::size_t i = 0; i < a.parameters.size(); ++i) {
    std::cout << (i ? "," : "") << " " << a.parameters[i] << " "
              << output::number_text(a.from[i], 6) << " .. " << output::number_text(a.to[i], 6)
              << " " << a.units[i];
  }
  std::cout << "\n\n";
  output::write_text(std::cout, t, title);
  write_analysis(path, a, opt, invocation());
  std::cerr << program << ": /analysis/" << a.method << " written into " << path << "\n";
  if (csv_out) {
    t.provenance = {"ringtire " + std::string(kVersion) + " (" + kGitCommit + "): " + invocation(),
                    "sweep file: " + path + ", " + a.design + " design, method " + a.method};
    output::write_csv(csv_out->stream(), t);
    csv_out->commit();
  }
  return a;
}

namespace {

int run_analyze(const std::vector<std::string>& args) {
  po::options_description desc("Options");
  // clang-format off
  desc.add_options()
      ("help,h", "show this help")
      ("file", po::value<std::string>(), "the finished sweep file (HDF5)")
      ("response", po::value<std::string>()->default_value(""),
       "a quantity name (all its columns) or NAME[column label]; default: every real quantity")
      ("method", po::value<std::string>()->default_value("auto"),
       "auto (morris design: morris, saltelli design: sobol, others: surface), morris, sobol, "
       "surface, dgsm (sobol, halton, latin-hypercube or saltelli design with the derivative "
       "datasets d_QUANTITY_P)")
      ("bootstrap", po::value<long long>()->default_value(1000),
       "sobol, dgsm: number B of bootstrap resamples of the confidence intervals, 0 .. 100000")
      ("confidence", po::value<double>()->default_value(0.95, "0.95"),
       "sobol, dgsm: level of the percentile intervals, in (0, 1)")
      ("seed", po::value<long long>()->default_value(1), "sobol, dgsm: seed of the bootstrap, >= 0")
      ("output,o", po::value<std::string>()->default_value(""),
       "also write the table as CSV to this file")
      ("report", po::value<std::string>()->default_value(""),
       "also write the sensitivity report page (index.html, figures, data) into this folder: "
       "per response a tornado plot of every analysis stored in the file and the response "
       "against each parameter")
      ("force", "--report: replace the folder even when ringtire did not write it")
      ("no-plots", "--report: data and HTML only, no gnuplot figures");
  // clang-format on
  po::positional_options_description pos;
  pos.add("file", 1);
  po::variables_map vm;
  if (!parse_command_line(
          args, desc, vm,
          "usage: ringtire analyze OUT.h5 [--response NAME]\n"
          "                        [--method auto|morris|sobol|surface|dgsm] [--report DIR]\n"
          "                        [--bootstrap B] [--confidence 0.95] [--output table.csv]",
          "Morris: mu*, mu and sigma of the elementary effects, per unit range of each "
          "parameter (the response's change over the whole range). Sobol': first-order S1 "
          "(Saltelli et al. 2010) and total ST (Jansen 1999) indices with percentile bootstrap "
          "intervals. Surface: least-squares linear and quadratic fits in unit coordinates, "
          "with R^2. DGSM: nu = E[(df/dp)^2] from the derivative datasets d_QUANTITY_P (Sobol' & "
          "Kucherenko 2009) and the upper bound (b - a)^2 nu / (pi^2 D) of ST. The results are "
          "also written into the file as /analysis/METHOD.",
          &pos)) {
    return 0;
  }
  if (!vm.count("file")) throw InputError("no sweep file given (ringtire analyze OUT.h5)");
  const std::string path = vm["file"].as<std::string>();
  AnalysisOptions opt;
  opt.response = vm["response"].as<std::string>();
  opt.method = vm["method"].as<std::string>();
  const long long B = vm["bootstrap"].as<long long>();
  if (B < 0 || B > kMaxBootstrap) {
    throw InputError("--bootstrap = " + std::to_string(B) +
                     " resamples is out of range: allowed [0, " + std::to_string(kMaxBootstrap) +
                     "]");
  }
  opt.bootstrap.resamples = static_cast<std::size_t>(B);
  opt.bootstrap.confidence = vm["confidence"].as<double>();
  if (!(opt.bootstrap.confidence > 0.0 && opt.bootstrap.confidence < 1.0)) {
    throw InputError("--confidence = " + output::number_text(opt.bootstrap.confidence, 6) +
                     " is out of range: allowed (0, 1), e.g. 0.95");
  }
  const long long seed = vm["seed"].as<long long>();
  if (seed < 0) {
    throw InputError("--seed = " + std::to_string(seed) + " is out of range: allowed >= 0");
  }
  opt.bootstrap.seed = static_cast<std::uint64_t>(seed);
  const std::string csv = vm["output"].as<std::string>();
  std::optional<OutputFile> csv_out;
  if (!csv.empty()) {
    files::require_not_an_input(csv, "--output", {{"sweep file", path}});
    csv_out.emplace(csv);
  }

  report::SweepReportOptions ro;
  ro.out_dir = vm["report"].as<std::string>();
  if (!ro.out_dir.empty()) {
    // checked before the analysis is written into the file
    ro.sweep_file = path;
    ro.command_line = invocation();
    ro.force = vm.count("force") > 0;
    ro.plots = vm.count("no-plots") == 0;
    files::require_not_an_input(ro.out_dir, "--report", {{"sweep file", path}});
    ro.check_folder();
  } else if (vm.count("force") || vm.count("no-plots")) {
    throw InputError(std::string(vm.count("force") ? "--force" : "--no-plots") +
                     " applies to --report only");
  }

  const SweepAnalysis a =
      analyze_and_print(path, opt, csv_out ? &*csv_out : nullptr, "ringtire analyze");
  if (!ro.out_dir.empty()) {
    const report::SweepReportResult r = report::run_sweep_report(ro, a);
    int failed = 0;
    for (const auto& f : r.figures) {
      if (!f.problem.empty()) {
        std::cerr << "ringtire analyze: figure " << f.id << ": " << f.problem << "\n";
        ++failed;
      }
    }
    std::cerr << "ringtire analyze: report of " << r.figures.size() << " figures written to "
              << ro.out_dir << "/index.html\n";
    if (failed > 0) return 1;
  }
  return 0;
}

const CommandRegistrar reg{{"analyze",
                            "sensitivity indices (Morris, Sobol', response surface, DGSM) "
                            "of a finished sweep file",
                            &run_analyze}};

}  // namespace
}  // namespace ringtire::cli
