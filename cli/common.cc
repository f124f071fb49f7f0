#include "cli/common.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

#include "cli/command.h"
#include "cli/measured_frf.h"
#include <ringtire/uff58.h>
#include "ringtire/version.h"
#include <ringtire/params.h>
#include "sweeps/files.h"
#include <ringtire/sweep/engine.h>

namespace ringtire::cli {

void add_common_options(po::options_description& desc, const std::string& formats,
                        const std::string& default_format) {
  std::string presets;
  for (const auto& n : preset_names()) presets += (presets.empty() ? "" : ", ") + n;
  // clang-format off
  desc.add_options()
      ("help,h", "show this help")
      ("preset", po::value<std::string>()->default_value(kDefaultPreset),
       ("tire preset: " + presets).c_str())
      ("params", po::value<std::string>(),
       "parameter file (TOML, KEY = VALUE in SI units), applied after the preset")
      ("set", po::value<std::vector<std::string>>()->composing(),
       ("override one parameter, KEY=VALUE in SI units, repeatable; keys: " + param_keys_list())
           .c_str())
      ("format", po::value<std::string>()->default_value(default_format),
       ("output format: " + formats).c_str())
      ("output,o", po::value<std::string>(), "output file (default: standard output)");
  // clang-format on
}

void add_pressure_term_option(po::options_description& desc) {
  desc.add_options()("pressure-term", po::value<std::string>()->default_value("follower"),
                     "inflation-pressure follower term -p0 b/R (1 - n^2) in k_n: follower or "
                     "omitted (docs/errata.md, entry 1)");
}

PressureTerm read_pressure_term(const po::variables_map& vm) {
  return parse_pressure_term(vm["pressure-term"].as<std::string>());
}

bool parse_command_line(const std::vector<std::string>& args, const po::options_description& desc,
                        po::variables_map& vm, const std::string& usage,
                        const std::string& details,
                        const po::positional_options_description* positional) {
  // Every positional token the command does not take lands in a hidden option and is refused by
  // name, so that a stray word (`ringtire modes junk`) is never silently ignored.
  constexpr const char* kStray = "stray-argument";
  po::options_description all;
  all.add(desc);
  all.add_options()(kStray, po::value<std::vector<std::string>>());
  po::positional_options_description pos;
  const bool unlimited =
      positional != nullptr &&
      positional->max_total_count() == std::numeric_limits<unsigned>::max();
  if (unlimited) {
    pos = *positional;  // takes every positional token itself
  } else {
    for (unsigned i = 0; positional != nullptr && i < positional->max_total_count(); ++i) {
      pos.add(positional->name_for_position(i).c_str(), 1);
    }
    pos.add(kStray, -1);
  }
  po::command_line_parser parser(args);
  parser.options(all);
  parser.positional(pos);
  po::store(parser.run(), vm);
  if (vm.count(kStray)) {
    const auto& stray = vm[kStray].as<std::vector<std::string>>();
    throw InputError("unexpected argument '" + stray.front() + "'" +
                     (positional == nullptr ? " (this command takes options only)" : "") +
                     "; see --help");
  }
  if (vm.count("help")) {
    std::cout << usage << "\n\n" << desc << "\n";
    if (!details.empty()) std::cout << details << "\n";
    std::cout << "Parameters (--set KEY=VALUE, or KEY = VALUE in a --params file):\n";
    for (const auto& info : param_table()) {
      std::string key = info.key;
      key.resize(8, ' ');
      std::cout << "  " << key << info.help << ", " << param_range_text(info) << "\n";
    }
    return false;
  }
  po::notify(vm);
  return true;
}

namespace {
/// Every file this run has read, so that no output is written over one of them.
std::vector<std::pair<std::string, std::string>>& inputs_read() {
  static std::vector<std::pair<std::string, std::string>> inputs;
  return inputs;
}
}  // namespace

std::string read_text_file(const std::string& path, const std::string& what,
                           std::size_t max_bytes) {
  std::string text = files::read_regular_file(path, what, max_bytes);
  inputs_read().emplace_back(what, path);
  return text;
}

MeasuredFrf load_measured_frf(const std::string& path, const std::string& function,
                              Quantity quantity) {
  // FILE#K: dataset K of a UFF file, unless FILE#K is itself the file's name.
  std::string file = path;
  std::size_t dataset = 0;
  const std::size_t hash = path.rfind('#');
  if (hash != std::string::npos && hash + 1 < path.size() &&
      path.find_first_not_of("0123456789", hash + 1) == std::string::npos &&
      !std::filesystem::exists(path)) {
    file = path.substr(0, hash);
    const std::string digits = path.substr(hash + 1);
    const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), dataset);
    if (ec != std::errc() || dataset == 0 || dataset > 1000000000) {
      throw InputError(
          "measured", path + ": dataset number '" + digits + "' is out of range: allowed [1, 1e9]");
    }
  }
  const std::string bytes = read_text_file(file, "--measured file", uff::kMaxFileBytes);
  if (looks_like_uff(bytes)) {
    return parse_measured_frf_uff(bytes, file, function, quantity, dataset);
  }
  if (dataset > 0) {
    throw InputError("measured", path + ": '#" + std::to_string(dataset) +
                                     "' names a dataset, but " + file +
                                     " is not a Universal File Format file");
  }
  return parse_measured_frf_csv(bytes, file, function);
}

std::string cli_error_text(const InputError& e) {
  // parameter key of the library -> the flag that sets it
  static const std::pair<const char*, const char*> kFlags[] = {
      {"Omega", "--speed"},
      {"modes", "--modes"},
      {"points", "--points"},
      {"damping_model", "--damping-model"},
      {"ring_damping", "--ring-damping"},
      {"quantity", "--quantity"},
      {"functions", "--functions"},
      {"tol", "--tol"},
      {"match_frequency", "--match-frequency"},
      {"set", "--set"}};
  for (const auto& [key, flag] : kFlags) {
    if (e.parameter() == key) return std::string(flag) + ": " + e.what();
  }
  return e.what();
}

CommonOptions read_common_options(const po::variables_map& vm, FormatSet formats) {
  const bool uff58_allowed = formats == FormatSet::tables_and_uff58;
  CommonOptions c;
  c.preset_name = vm["preset"].as<std::string>();
  ParamSource source;
  source.preset = c.preset_name;
  if (vm.count("params")) {
    c.params_file = vm["params"].as<std::string>();
    source.file_text = read_text_file(c.params_file, "parameter file");
    source.file_name = c.params_file;
  }
  if (vm.count("set")) {
    c.overrides = vm["set"].as<std::vector<std::string>>();
    for (const auto& s : c.overrides) source.overrides.push_back(parse_param_assignment(s));
  }
  c.params = build_params(source);
  const std::string fmt = vm["format"].as<std::string>();
  if (formats == FormatSet::own) {
    // the command's own formats
  } else if (fmt == "table") {
    c.format = Format::table;
  } else if (fmt == "csv") {
    c.format = Format::csv;
  } else if (fmt == "json") {
    c.format = Format::json;
  } else if (fmt == "uff58" && uff58_allowed) {
    c.format = Format::uff58;
  } else if (fmt == "uff58") {
    throw InputError(
        "--format 'uff58' is not one of: table, csv, json (Universal File Format 58 "
        "is written by ringtire frf and ringtire sweep only)");
  } else if (uff58_allowed) {
    throw InputError("--format '" + fmt + "' is not one of: table, csv, json, uff58");
  } else {
    throw InputError("--format '" + fmt + "' is not one of: table, csv, json");
  }
  if (vm.count("output")) c.output = vm["output"].as<std::string>();
  return c;
}

sweeps::SweepSpec one_point_spec(const CommonOptions& common, const std::string& source_name) {
  sweeps::SweepSpec spec;
  spec.source_name = source_name;
  spec.preset_name = common.preset_name;
  spec.params_file = common.params_file;
  spec.base = common.params;
  return spec;
}

std::vector<double> parse_number_list(const std::string& text, const std::string& option) {
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (item.empty() || ec != std::errc() || ptr != item.data() + item.size() || !std::isfinite(v)) {
      throw InputError(option + ": '" + item + "' in '" + text +
                       "' is not a number (expected a comma-separated list such as 0,50,100)");
    }
    out.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

// ---- results ------------------------------------------------------------------------------------

nlohmann::json provenance_json(const CommonOptions& common,
                               const std::vector<std::pair<std::string, std::string>>& settings) {
  nlohmann::json params = nlohmann::json::object();
  for (const auto& info : param_table()) params[info.key] = common.params.*(info.field);
  nlohmann::json units = nlohmann::json::object();
  for (const auto& info : param_table()) units[info.key] = info.unit;
  nlohmann::json s = nlohmann::json::object();
  for (const auto& [k, v] : settings) s[k] = v;
  return {{"program", "ringtire"},
          {"version", kVersion},
          {"commit", kGitCommit},
          {"command", invocation()},
          {"preset", common.preset_name},
          {"params_file", common.params_file},
          {"parameters", params},
          {"parameter_units", units},
          {"settings", s}};
}

std::vector<std::string> provenance_lines(const nlohmann::json& provenance) {
  std::vector<std::string> lines;
  lines.push_back("ringtire " + provenance.value("version", "") + " (" +
                  provenance.value("commit", "") + "): " + provenance.value("command", ""));
  std::string params = "parameters:";
  for (const auto& info : param_table()) {
    const double v = provenance["parameters"][info.key].get<double>();
    params +=
        std::string(" ") + info.key + "=" + output::number_text(v, 12) + " [" + info.unit + "]";
  }
  lines.push_back(std::move(params));
  if (!provenance["settings"].empty()) {
    std::string settings = "settings:";
    for (const auto& [k, v] : provenance["settings"].items()) {
      settings += " " + k + "=" + v.get<std::string>();
    }
    lines.push_back(std::move(settings));
  }
  return lines;
}

void write_csv(std::ostream& os, const ResultTable& table, const nlohmann::json& provenance) {
  ResultTable t = table;
  t.provenance = provenance_lines(provenance);
  output::write_csv(os, t);
}

// ---- atomic output ------------------------------------------------------------------------------

namespace {
files::OutputTarget checked_output(const std::string& path, const std::string& option) {
  files::OutputTarget t = files::resolve_output(path, option, /*allow_passthrough=*/true);
  if (t.kind == files::OutputKind::regular) files::require_not_an_input(t.path, option, inputs_read());
  return t;
}
}  // namespace

OutputFile::OutputFile(const std::string& path, const std::string& option)
    : file_(checked_output(path, option), option) {}

std::ostream& OutputFile::stream() { return file_.stream(); }

void OutputFile::commit() { file_.commit(); }

// ---- sweeps -------------------------------------------------------------------------------------

std::string human_bytes(double b) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB"};
  int u = 0;
  while (b >= 1000.0 && u < 4) {
    b /= 1000.0;
    ++u;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, u == 0 ? "%.0f %s" : "%.1f %s", b, units[u]);
  return buf;
}

std::string human_seconds(double s) {
  if (!std::isfinite(s)) return "?";
  const long long t = static_cast<long long>(s + 0.5);
  char buf[32];
  if (t >= 3600) {
    std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", t / 3600, (t / 60) % 60, t % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%lld:%02lld", t / 60, t % 60);
  }
  return buf;
}

double measure_seconds_per_point(const sweeps::Plan& plan) {
  sweeps::ChunkEvaluator eval(plan, 1);
  sweeps::ChunkData data;
  const auto t0 = std::chrono::steady_clock::now();
  eval.compute(plan.chunk_begin(), data);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s / static_cast<double>(std::max<std::size_t>(1, data.points));
}

}  // namespace ringtire::cli
