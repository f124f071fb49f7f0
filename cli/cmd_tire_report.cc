// `ringtire tire-report`: the report of one's own tire (or two side by side) with the figures of
// the thesis report: natural frequencies vs speed, the influence of EA, EI, kw/kv, mode shapes,
// transfer functions of the free system and Cases I/II/III, the contact pressure and a summary.
//
//   ringtire tire-report --params examples/tires/pirelli-heavy.toml --compare-preset bohm
//   ringtire tire-report --preset pirelli-light --set kw=1.0e6 --speeds 0,80 --load 3500
//   ringtire tire-report --params mine.toml --out new   then
//   ringtire report-diff accepted-report new               (a CI gate: exit 1 on a difference)
#include <filesystem>
#include <iostream>

#include "cli/command.h"
#include "cli/common.h"
#include "reports/tire_report.h"
#include <ringtire/table.h>

namespace ringtire::cli {
namespace {

/// A tire from a preset or a parameter file, then the overrides.
report::ReportTire load_tire(const std::string& preset_name, const std::string& file,
                             const std::vector<std::string>& overrides) {
  report::ReportTire tire;
  ParamSource source;
  source.preset = preset_name;
  if (!file.empty()) {
    source.file_text = read_text_file(file, "parameter file");
    source.file_name = file;
    const TireFileInfo info = parse_tire_file_info(source.file_text, file);
    tire.name = info.name.empty() ? std::filesystem::path(file).stem().string() : info.name;
    tire.description = info.description;
    tire.source = "file " + file;
  } else {
    tire.name = preset_name;
    tire.description = preset_description(preset_name);
    tire.source = "preset " + preset_name;
  }
  std::string sets;
  for (const auto& s : overrides) {
    source.overrides.push_back(parse_param_assignment(s));
    sets += " " + s;
  }
  if (!sets.empty()) tire.source += "; --set" + sets;
  tire.params = build_params(source);
  return tire;
}

int run_tire_report(const std::vector<std::string>& args) {
  std::string presets;
  for (const auto& n : preset_names()) presets += (presets.empty() ? "" : ", ") + n;
  report::TireReportOptions o;
  po::options_description desc("options");
  // clang-format off
  desc.add_options()
      ("help,h", "show this help")
      ("preset", po::value<std::string>(), ("the tire: a preset, " + presets).c_str())
      ("params", po::value<std::string>(),
       "the tire: a parameter file (TOML, KEY = VALUE in SI units; examples/tires/*.toml)")
      ("set", po::value<std::vector<std::string>>()->composing(),
       ("override a parameter of the tire (not of --compare), KEY=VALUE in SI units, "
        "repeatable; keys: " + param_keys_list()).c_str())
      ("compare", po::value<std::string>(),
       "a second tire from a parameter file: every figure overlays it (dashed) and the summary "
       "gives its difference from the first in %")
      ("compare-preset", po::value<std::string>(), "a second tire from a preset (as --compare)")
      ("speeds", po::value<std::string>()->default_value("0,60,120"),
       "speeds of the transfer functions and the contact pressure, comma-separated, in "
       "--speed-unit, 1 .. 7 of them, >= 0")
      ("speed-unit", po::value<std::string>()->default_value("km/h"),
       "km/h (road speed: Omega = v / (R + tau) per tire) or rad/s (rotating speed Omega)")
      ("load", po::value<double>(),
       "vertical load Fz of the contact results [N], (0, 1e7]; default 3000 N")
      ("deflection", po::value<double>(),
       "instead of --load: the tire deflection d0 [m], (0, R + tau)")
      ("out", po::value<std::string>(&o.out_dir)->default_value(o.out_dir),
       "report folder: created, or replaced when ringtire wrote it")
      ("force", "replace --out even when it is a file or a folder of other files")
      ("threads", po::value<int>(&o.threads)->default_value(2), "worker threads [1, 256]")
      ("no-plots", "write data, tables and HTML without running gnuplot");
  // clang-format on
  po::variables_map vm;
  if (!parse_command_line(
          args, desc, vm,
          "usage: ringtire tire-report (--preset NAME | --params FILE.toml) [--set KEY=VALUE]... "
          "[--compare FILE.toml | --compare-preset NAME] [--speeds LIST] [--load FZ | "
          "--deflection D0] [--out DIR]",
          "Writes DIR/index.html, DIR/fig-{speed,influence,modes,frf,contact}.{csv,svg,png}, "
          "DIR/table-summary.csv (the first resonances of the free system and Cases I, II, III "
          "with their damping, the vertical stiffness, the rim-fixed belt frequencies in Hz and "
          "rad/s), DIR/tire-1.toml (and tire-2.toml: each tire as a file that loads to it) and "
          "DIR/report.json. A parameter file may name itself with the keys name and "
          "description. Compare two reports with ringtire report-diff OLD_DIR NEW_DIR (exit 1 "
          "on a difference).")) {
    return 0;
  }
  if (vm.count("preset") + vm.count("params") != 1) {
    throw InputError("tire-report needs the tire: give exactly one of --preset NAME (" + presets +
                     ") and --params FILE.toml");
  }
  if (vm.count("compare") && vm.count("compare-preset")) {
    throw InputError("--compare and --compare-preset: give at most one second tire");
  }
  if (vm.count("load") && vm.count("deflection")) {
    throw InputError("--load and --deflection: give one of them");
  }
  const std::vector<std::string> sets =
      vm.count("set") ? vm["set"].as<std::vector<std::string>>() : std::vector<std::string>{};
  o.tires.push_back(vm.count("preset")
                        ? load_tire(vm["preset"].as<std::string>(), "", sets)
                        : load_tire(kDefaultPreset, vm["params"].as<std::string>(), sets));
  if (vm.count("compare")) {
    o.tires.push_back(load_tire(kDefaultPreset, vm["compare"].as<std::string>(), {}));
  }
  if (vm.count("compare-preset")) {
    o.tires.push_back(load_tire(vm["compare-preset"].as<std::string>(), "", {}));
  }
  if (o.tires.size() == 2 && o.tires[0].name == o.tires[1].name) {
    o.tires[0].name += " (1)";
    o.tires[1].name += " (2)";
  }
  const std::string unit = vm["speed-unit"].as<std::string>();
  if (unit != "km/h" && unit != "rad/s") {
    throw InputError("--speed-unit '" + unit + "' is not one of: km/h, rad/s");
  }
  o.speeds_km_h = unit == "km/h";
  o.speeds = parse_number_list(vm["speeds"].as<std::string>(), "--speeds");
  if (vm.count("load")) o.load_N = vm["load"].as<double>();
  if (vm.count("deflection")) o.deflection_m = vm["deflection"].as<double>();
  o.plots = vm.count("no-plots") == 0;
  o.force = vm.count("force") != 0;
  o.command_line = invocation();
  const report::TireReportResult r = report::run_tire_report(o);
  for (const auto& f : r.figures) {
    if (!f.problem.empty()) {
      std::cerr << "ringtire tire-report: figure " << f.id << ": gnuplot: " << f.problem << "\n";
    }
  }
  std::string names;
  for (const auto& t : o.tires) names += (names.empty() ? "" : " vs ") + t.name;
  std::cout << "ringtire tire-report: " << names << ": " << r.figures.size() << " figures, "
            << r.summary.cells.size() << " summary rows, in " << output::fixed_text(r.seconds, 2)
            << " s -> " << o.out_dir << "/index.html\n";
  return r.failed_figures > 0 ? 1 : 0;
}

const CommandRegistrar reg{{"tire-report",
                            "the report's figures and a summary for one's own tire, or two "
                            "tires side by side",
                            &run_tire_report}};

}  // namespace
}  // namespace ringtire::cli
