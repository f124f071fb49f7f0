// `ringtire frf`: transfer functions of the free tire-wheel system (Ch. 6) and of the constrained
// Cases I/II/III (Ch. 7) over a frequency grid.
//
//   ringtire frf                                        H11 ... H55 at the contact point, 1-500 Hz
//   ringtire frf --speed 100 --functions H22,Ha1,Hg1 --format csv
//   ringtire frf --points 0,-90 --functions T22,T21 --freq 10:300:200:lin
//   ringtire frf --ring extensible --set EA=6e5 --functions H22 --quantity mobility
#include <cmath>
#include <iostream>
#include <numbers>
#include <sstream>

#include "cli/command.h"
#include "cli/common.h"
#include "solver/transfer.h"

namespace ringtire::cli {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

struct Grid {
  std::vector<double> f_hz, omega_rad_s;
};

std::string text(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

// START:STOP:COUNT[:log|lin] in the given unit -> both units.
Grid parse_grid(const std::string& spec, const std::string& unit) {
  const bool hz = unit == "hz" || unit == "Hz";
  if (!hz && unit != "rad/s") {
    throw InputError("--freq-unit '" + unit + "' is not one of: hz, rad/s");
  }
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t c = spec.find(':', start);
    parts.push_back(spec.substr(start, c == std::string::npos ? std::string::npos : c - start));
    if (c == std::string::npos) break;
    start = c + 1;
  }
  const std::string form = "expected START:STOP:COUNT[:log|lin], e.g. 1:500:1000:log";
  if (parts.size() < 3 || parts.size() > 4) {
    throw InputError("--freq '" + spec + "': " + form);
  }
  auto number = [&](const std::string& s, const char* what) {
    try {
      std::size_t used = 0;
      const double v = std::stod(s, &used);
      if (used != s.size() || !std::isfinite(v)) throw std::invalid_argument(s);
      return v;
    } catch (const std::exception&) {
      throw InputError("--freq '" + spec + "': " + what + " '" + s + "' is not a number; " + form);
    }
  };
  const double lo = number(parts[0], "START");
  const double hi = number(parts[1], "STOP");
  const double count_d = number(parts[2], "COUNT");
  const std::string spacing = parts.size() == 4 ? parts[3] : "log";
  if (spacing != "log" && spacing != "lin") {
    throw InputError("--freq '" + spec + "': spacing '" + spacing + "' is not one of: log, lin");
  }
  const char* u = hz ? "Hz" : "rad/s";
  if (!(lo > 0.0) || hi < lo || hi > 1e6) {
    throw InputError("--freq '" + spec + "': need 0 < START <= STOP <= 1e6 " + u + " (START = " +
                     text(lo) + " " + u + ", STOP = " + text(hi) + " " + u + ")");
  }
  if (count_d < 1 || count_d > 1e6 || count_d != std::floor(count_d)) {
    throw InputError("--freq '" + spec + "': COUNT = " + text(count_d) +
                     " must be an integer in [1, 1000000]");
  }
  const auto count = static_cast<std::size_t>(count_d);
  Grid g;
  for (std::size_t i = 0; i < count; ++i) {
    const double t = count == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(count - 1);
    const double v = spacing == "log" ? lo * std::pow(hi / lo, t) : lo + (hi - lo) * t;
    const double f = hz ? v : v / kTwoPi;
    g.f_hz.push_back(f);
    g.omega_rad_s.push_back(hz ? kTwoPi * v : v);
  }
  return g;
}

std::vector<std::string> split_names(const std::string& list) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : list) {
    if (ch == ',' || ch == ' ') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  if (out.empty()) throw InputError("--functions: the list is empty");
  return out;
}

int run_frf(const std::vector<std::string>& args) {
  po::options_description desc("frf options");
  add_common_options(desc);
  desc.add_options()
      ("speed", po::value<double>()->default_value(0.0), "rotating speed Omega [rad/s]")
      ("damping", po::value<double>(),
       "dimensionless damping coefficient lambda [-] (default: the parameter set's, 0.05)")
      ("damping-model", po::value<std::string>()->default_value("thesis"),
       "thesis (Eq. 4.9, dampers to ground) or relative (dampers in parallel with the sidewall "
       "springs and within the ring)")
      ("freq", po::value<std::string>()->default_value("1:500:1000:log"),
       "frequency grid START:STOP:COUNT[:log|lin] in --freq-unit")
      ("freq-unit", po::value<std::string>()->default_value("hz"), "unit of --freq: hz or rad/s")
      ("modes", po::value<int>(), "highest order N summed explicitly (default 100), n = 0..N")
      ("tol", po::value<double>(),
       "choose N adaptively: relative accuracy REL (of each function's maximum over the grid)")
      ("no-tail", "switch off the residual correction of the orders n > N")
      ("ring", po::value<std::string>()->default_value("inextensible"),
       "inextensible (the thesis's, EA -> inf) or extensible (finite EA)")
      ("pressure-term", po::value<std::string>()->default_value("follower"),
       "the inflation-pressure follower term in k_n: follower or omitted")
      ("functions", po::value<std::string>(),
       "comma-separated names (default: the 13 H functions, or T11,T12,T21,T22 with --points)")
      ("points", po::value<std::string>(),
       "PHI,PHI0 [deg]: response and force points on the treadband; selects T11 ... T55")
      ("quantity", po::value<std::string>()->default_value("receptance"),
       "receptance (displacement), mobility (velocity, x j omega) or accelerance (x -omega^2)");
  std::string details =
      "Functions (receptance units):\n";
  for (const auto& f : function_table()) {
    if (f.kind == FunctionKind::free_t) continue;
    std::string name = f.name;
    name.resize(6, ' ');
    details += "  " + name + f.meaning + "  [" + f.unit + "]\n";
  }
  details += "  T11..T55  T(phi, phi0) of Eq. (6.11): rows v, w, theta_r, x, z; columns p_v, p_w, "
             "T, f_x, f_z\n";
  po::variables_map vm;
  if (!parse_command_line(args, desc, vm, "usage: ringtire frf [options]", details)) return 0;
  CommonOptions common = read_common_options(vm);
  if (vm.count("damping")) {
    set_param(common.params, "lambda", vm["damping"].as<double>());
  }

  FrfOptions opt;
  opt.Omega_rad_s = vm["speed"].as<double>();
  opt.damping = parse_damping_model(vm["damping-model"].as<std::string>());
  opt.ring = parse_ring_type(vm["ring"].as<std::string>());
  opt.pressure = parse_pressure_term(vm["pressure-term"].as<std::string>());
  opt.tail = vm.count("no-tail") == 0;
  if (vm.count("points")) {
    const auto pts = parse_number_list(vm["points"].as<std::string>(), "--points");
    if (pts.size() != 2) {
      throw InputError("--points '" + vm["points"].as<std::string>() +
                       "' needs two angles PHI,PHI0 in degrees");
    }
    opt.phi_rad = pts[0] * std::numbers::pi / 180.0;
    opt.phi0_rad = pts[1] * std::numbers::pi / 180.0;
  }
  const Quantity quantity = parse_quantity(vm["quantity"].as<std::string>());
  const Grid grid = parse_grid(vm["freq"].as<std::string>(), vm["freq-unit"].as<std::string>());

  std::vector<std::string> names;
  if (vm.count("functions")) {
    names = split_names(vm["functions"].as<std::string>());
  } else if (vm.count("points")) {
    names = {"T11", "T12", "T21", "T22"};
  } else {
    for (const auto& f : function_table()) {
      if (f.kind == FunctionKind::free_h) names.emplace_back(f.name);
    }
  }
  // An explicit --points at the contact point still allows the H and case names.
  const auto fns = resolve_functions(names, opt);

  if (vm.count("modes") && vm.count("tol")) {
    throw InputError("--modes and --tol exclude each other: give one");
  }
  std::string truncation;
  if (vm.count("tol")) {
    opt.modes = choose_modes(common.params, opt, grid.omega_rad_s, vm["tol"].as<double>());
    truncation = "adaptive (--tol " + text(vm["tol"].as<double>()) + ")";
  } else {
    if (vm.count("modes")) opt.modes = vm["modes"].as<int>();
    truncation = "fixed";
  }
  const FrfModel model(common.params, opt);
  FrfWorkspace ws(model);

  ResultTable table;
  table.columns.push_back({"f_hz", 4});
  table.columns.push_back({"omega_rad_s", 3});
  for (const auto* f : fns) {
    table.columns.push_back({std::string(f->name) + "_re", -1});
    table.columns.push_back({std::string(f->name) + "_im", -1});
  }
  std::vector<cdouble> values(fns.size());
  std::size_t singular = 0;
  for (std::size_t k = 0; k < grid.omega_rad_s.size(); ++k) {
    const bool ok = evaluate_named(model, ws, grid.omega_rad_s[k], fns, quantity, values);
    if (!ok) ++singular;
    std::vector<Cell> row{grid.f_hz[k], grid.omega_rad_s[k]};
    for (const auto& v : values) {
      row.emplace_back(v.real());
      row.emplace_back(v.imag());
    }
    table.add_row(std::move(row));
  }

  const std::vector<std::pair<std::string, std::string>> settings{
      {"speed_rad_s", text(opt.Omega_rad_s)},
      {"lambda", text(common.params.lambda)},
      {"damping_model", to_string(opt.damping)},
      {"ring", to_string(opt.ring)},
      {"pressure_term", to_string(opt.pressure)},
      {"modes", std::to_string(opt.modes)},
      {"truncation", truncation},
      {"tail", opt.tail ? "on" : "off"},
      {"phi_deg", text(opt.phi_rad * 180.0 / std::numbers::pi)},
      {"phi0_deg", text(opt.phi0_rad * 180.0 / std::numbers::pi)},
      {"quantity", to_string(quantity)},
      {"frame", "nonrotating"}};
  const auto prov = provenance_json(common, settings);

  OutputFile out(common.output);
  std::ostream& os = out.stream();
  if (common.format == Format::csv) {
    write_csv(os, table, prov);
  } else if (common.format == Format::json) {
    nlohmann::json fj = nlohmann::json::array();
    for (const auto* f : fns) {
      fj.push_back({{"name", f->name},
                    {"unit", function_unit(*f, quantity)},
                    {"meaning", f->meaning},
                    {"columns", {std::string(f->name) + "_re", std::string(f->name) + "_im"}}});
    }
    nlohmann::json j{{"provenance", prov},
                     {"units", {{"f_hz", "Hz"}, {"omega_rad_s", "rad/s"}}},
                     {"functions", fj},
                     {"singular_points", singular},
                     {"rows", table_json(table)}};
    os << j.dump(2) << "\n";
  } else {
    std::string title = std::string("Transfer functions (") + to_string(quantity) + "), " +
                        to_string(opt.ring) + " ring, Omega = " + text(opt.Omega_rad_s) +
                        " rad/s, lambda = " + text(common.params.lambda) + " (" +
                        to_string(opt.damping) + " damping), N = " + std::to_string(opt.modes) +
                        (opt.tail ? " + tail" : "") + "\nunits:";
    for (const auto* f : fns) title += std::string(" ") + f->name + " " + function_unit(*f, quantity) + ";";
    write_text_table(os, table, title);
  }
  out.commit();
  if (singular > 0) {
    std::cerr << "ringtire frf: " << singular
              << " frequency point(s) are singular (an undamped pole on the grid); their values "
                 "are not finite\n";
  }
  return 0;
}

const CommandRegistrar reg{{"frf", "transfer functions of the free and constrained tire-wheel system (Ch. 6, 7)", &run_frf}};

}  // namespace
}  // namespace ringtire::cli
