// `ringtire report-diff`: compares a fresh report's data with a baseline and fails on a numeric
// regression (exit 1), for CI.
//
//   ringtire report --out new && ringtire report-diff tests/baseline new
//   ringtire report-diff old new --rtol 1e-4 --freq-shift-tol 1e-3 --html diff-page
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "cli/command.h"
#include "cli/common.h"
#include "reports/diff.h"

namespace ringtire::cli {
namespace {

int run_report_diff(const std::vector<std::string>& args) {
  po::options_description desc("options");
  report::DiffOptions d;
  desc.add_options()
      ("help,h", "show this help")
      ("baseline", po::value<std::string>()->required(), "baseline folder (CSV data files)")
      ("new", po::value<std::string>()->required(), "folder of the new report")
      ("rtol", po::value<double>(&d.rtol)->default_value(d.rtol), "relative tolerance of values [-]")
      ("atol", po::value<double>(&d.atol)->default_value(d.atol),
       "absolute tolerance of values [the column's unit]")
      ("freq-shift-tol", po::value<double>(&d.freq_shift_tol)->default_value(d.freq_shift_tol),
       "relative tolerance of frequencies (columns in rad/s or Hz) and resonance positions [-]")
      ("error-atol", po::value<double>(&d.error_atol)->default_value(d.error_atol),
       "absolute tolerance of error columns (names ending in _rel_err, _rel_diff, rel_error: "
       "relative errors between two computations, whose round-off is absolute) [-]")
      ("html", po::value<std::string>(), "folder of the HTML diff page (default: NEW_DIR/diff)");
  po::positional_options_description pos;
  pos.add("baseline", 1).add("new", 1);
  po::variables_map vm;
  if (!parse_command_line(args, desc, vm,
                          "usage: ringtire report-diff BASELINE_DIR NEW_DIR [--rtol R] [--atol A] "
                          "[--freq-shift-tol F] [--html DIR]",
                          "Exit status: 0 no regression, 1 a regression, 2 bad input.", &pos)) {
    return 0;
  }
  const std::string base = vm["baseline"].as<std::string>();
  const std::string fresh = vm["new"].as<std::string>();
  const std::string html = vm.count("html") ? vm["html"].as<std::string>() : fresh + "/diff";
  if (std::filesystem::is_directory(base) && std::filesystem::is_directory(fresh)) {
    // The page's folder is made before the comparison, so that a bad --html is bad input
    // (exit 2), never mistaken for a regression (exit 1).
    std::error_code ec;
    std::filesystem::create_directories(html, ec);
    if (ec || !std::filesystem::is_directory(html)) {
      throw InputError("--html '" + html + "' cannot be used as a folder: " +
                       (ec ? ec.message() : std::string("it exists and is not a folder")));
    }
  }
  const report::DiffResult r = report::diff_reports(base, fresh, d);
  std::size_t w = 4;
  for (const auto& f : r.files) w = std::max(w, f.file.size());
  std::cout << std::left << std::setw(static_cast<int>(w) + 2) << "file" << std::setw(20)
            << "status" << std::setw(14) << "max rel dev" << "detail\n";
  int same = 0, within = 0;
  for (const auto& f : r.files) {
    same += f.status == "same";
    within += f.status == "within tolerance";
    std::string detail;
    for (std::size_t i = 0; i < f.problems.size() && i < 2; ++i) {
      detail += (detail.empty() ? "" : "; ") + f.problems[i];
    }
    if (f.problems.size() > 2) detail += "; ...";
    if (detail.empty() && !f.worst_column.empty()) detail = "worst: " + f.worst_column;
    char rel[32] = "";
    if (f.max_rel > 0) std::snprintf(rel, sizeof rel, "%.3g", f.max_rel);
    std::cout << std::left << std::setw(static_cast<int>(w) + 2) << f.file << std::setw(20)
              << f.status << std::setw(14) << rel << detail << "\n";
  }
  const std::string problems = report::write_diff_html(r, base, fresh, html, d, invocation());
  if (!problems.empty()) std::cerr << "ringtire report-diff: plotting: " << problems;
  std::cout << "report-diff: " << r.files.size() << " files, " << same << " identical, " << within
            << " within tolerance, " << r.regressions << " regressions; page: " << html
            << "/index.html\n";
  return r.regressions > 0 ? 1 : 0;
}

const CommandRegistrar reg{{"report-diff",
                            "compare a report's data with a baseline; exit 1 on a regression",
                            &run_report_diff}};

}  // namespace
}  // namespace ringtire::cli
