// `ringtire report`: regenerates every data figure of the thesis and its key tables from computed
// data and assembles the HTML report.
//
//   ringtire report                          the full report in report/ (index.html)
//   ringtire report --out /tmp/r --only 3.1,3.6a,table-3.2 --threads 2
//   ringtire report --set kw=8e5             the figures of the default tire with kw changed
//   (another tire's report: ringtire tire-report --params mytire.toml)
#include <iostream>

#include "cli/command.h"
#include "cli/common.h"
#include "reports/report.h"

namespace ringtire::cli {
namespace {

std::vector<std::string> split_ids(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t c = s.find(',', start);
    const std::string item = s.substr(start, c == std::string::npos ? std::string::npos : c - start);
    if (item.empty()) throw InputError("--only '" + s + "': empty id in the list");
    out.push_back(item);
    if (c == std::string::npos) break;
    start = c + 1;
  }
  return out;
}

int run_report(const std::vector<std::string>& args) {
  po::options_description desc("options");
  desc.add_options()("help,h", "show this help")(
      "out", po::value<std::string>()->default_value("report"),
      "report folder: created, or replaced when ringtire wrote it (it holds .ringtire-report)")(
      "force", "replace --out even when it is a file or a folder of other files")(
      "only", po::value<std::string>(),
      "comma-separated figure ids (3.1a; 3.1 = all panels of Fig. 3.1), table ids (table-3.2) "
      "or 'tables'; default: everything")("threads", po::value<int>()->default_value(2),
                                          "worker threads [1, 256]")(
      "set", po::value<std::vector<std::string>>()->composing(),
      ("override a parameter of the default tire (preset bohm, Table 3.1), KEY=VALUE in SI "
       "units, repeatable; it applies to the figures and tables computed with that tire only "
       "(Fig. 5.8 and Chapter 8 keep their thesis tire, whose data their checks compare with); "
       "the report of another tire: ringtire tire-report; keys: " +
       param_keys_list())
          .c_str())("no-plots", "write data, tables and HTML without running gnuplot")(
      "lint",
      "check every plot as a reader would: the key covers no curve and stays on the "
      "canvas, no curve on the top or bottom border, at most 25 % of an axis span "
      "empty, every axis label with a unit; findings go to stderr and report.json, "
      "and make the exit status 1");
  // The options common to the other commands that choose a tire: refused with a pointer to
  // the command that reports on a tire of one's own.
  po::options_description tire_opts("tire (not taken by report)");
  tire_opts.add_options()("preset", po::value<std::string>(), "see ringtire tire-report")(
      "params", po::value<std::string>(), "see ringtire tire-report");
  desc.add(tire_opts);
  po::variables_map vm;
  if (!parse_command_line(args, desc, vm,
                          "usage: ringtire report [--out DIR] [--only IDS] [--threads N] "
                          "[--set KEY=VALUE]...",
                          "Writes DIR/index.html, DIR/fig-<id>.{csv,svg,png}, the sweep "
                          "specs behind each figure DIR/fig-<id>.sweep*.toml (rerun them with "
                          "ringtire sweep), DIR/table-<id>.csv and DIR/report.json. Figures "
                          "mirror the thesis (Chapters 3, 5-8) plus the section Independent "
                          "check (X.1, X.2, table X.1).")) {
    return 0;
  }
  for (const char* opt : {"preset", "params"}) {
    if (vm.count(opt)) {
      throw InputError(std::string("--") + opt + " '" + vm[opt].as<std::string>() +
                       "': ringtire report regenerates the thesis's figures, each with the "
                       "thesis's own tire, and checks them against the thesis; the same figures "
                       "for another tire: ringtire tire-report --" +
                       opt + " " + vm[opt].as<std::string>());
    }
  }
  report::ReportOptions o;
  o.out_dir = vm["out"].as<std::string>();
  if (vm.count("only")) o.only = split_ids(vm["only"].as<std::string>());
  o.threads = vm["threads"].as<int>();
  o.plots = vm.count("no-plots") == 0;
  o.lint = vm.count("lint") != 0;
  if (o.lint && !o.plots) throw InputError("--lint needs the plots: it cannot go with --no-plots");
  o.force = vm.count("force") != 0;
  o.command_line = invocation();
  if (vm.count("set")) {
    for (const auto& s : vm["set"].as<std::vector<std::string>>()) {
      const auto eq = s.find('=');
      if (eq == std::string::npos) {
        throw InputError("--set '" + s + "': expected KEY=VALUE; keys: " + param_keys_list());
      }
      TireParams probe;
      set_param_assignment(probe, s);  // validates key and range
      o.extra.emplace_back(s.substr(0, eq), get_param(probe, s.substr(0, eq)));
    }
  }
  const report::ReportResult r = report::run_report(o);
  int computed = 0, pending = 0;
  std::string pending_ids;  // "5.7: parameters not printed"
  for (const auto& f : r.figures) {
    if (f.status == "computed") ++computed;
    if (f.status == "not reproducible") {
      ++pending;
      pending_ids += (pending_ids.empty() ? "" : ", ") + f.spec->id +
                     (f.spec->pending_summary.empty() ? "" : ": " + f.spec->pending_summary);
    }
    if (f.status == "failed" || !f.message.empty()) {
      if (f.status != "not reproducible") {
        std::cerr << "ringtire report: figure " << f.spec->id << ": " << f.message << "\n";
      }
    }
    for (const auto& l : f.lint) {
      std::cerr << "ringtire report: figure " << f.spec->id << (l.plot.empty() ? "" : ", " + l.plot)
                << ": lint " << l.check << ": " << l.detail << "\n";
    }
    for (const auto& c : f.checks) {
      if (!c.pass) {
        std::cerr << "ringtire report: figure " << f.spec->id << ": check failed: " << c.claim
                  << " (" << c.detail << ")\n";
      }
    }
  }
  std::cout << "ringtire report: " << computed << " figures computed, " << pending
            << " not reproducible" << (pending_ids.empty() ? "" : " (" + pending_ids + ")") << ", "
            << r.tables.size() << " tables, " << r.failed_checks << " failed checks"
            << (o.lint ? ", " + std::to_string(r.lint_findings) + " lint findings" : "") << ", in "
            << r.seconds << " s -> " << o.out_dir << "/index.html\n";
  return (r.failed_figures > 0 || r.failed_checks > 0 || r.lint_findings > 0) ? 1 : 0;
}

const CommandRegistrar reg{{"report", "regenerate the thesis figures and tables as an HTML report",
                            &run_report}};

}  // namespace
}  // namespace ringtire::cli
