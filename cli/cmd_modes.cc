// `ringtire modes`: natural frequencies of the ring model (thesis Ch. 3).
//
//   ringtire modes                                   bohm tire, Omega = 0, n = 0..6
//   ringtire modes --speed 0,50,100 --format csv     CSV for scripts
//   ringtire modes --thesis-table 3.2                Table 3.2 beside the printed values
//   ringtire modes --ring extensible --n-max 3       with the high (extensional) set
//   ringtire modes --preset pirelli-light --sidewall-correction --wheel free

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <stdexcept>

#include "cli/command.h"
#include "cli/common.h"
#include "reports/tables.h"
#include "reports/thesis_tables.h"
#include <ringtire/modes.h>
#include <ringtire/sweep.h>
#include <ringtire/sweep/spec.h>

namespace ringtire::cli {
namespace {

struct ModesSettings {
  ModeOptions opt;
  std::vector<double> speeds;
  int n_max = 6;
  bool sidewall = false;
};

std::vector<std::pair<std::string, std::string>> settings_list(const ModesSettings& s) {
  std::string speeds;
  for (double v : s.speeds) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%s%g", speeds.empty() ? "" : ",", v);
    speeds += buf;
  }
  return {{"ring", to_string(s.opt.ring)},
          {"wheel", to_string(s.opt.wheel)},
          {"pressure_term", to_string(s.opt.pressure)},
          {"frame", to_string(s.opt.frame)},
          {"speeds_rad_s", speeds},
          {"n_max", std::to_string(s.n_max)},
          {"sidewall_correction", s.sidewall ? "yes" : "no"}};
}

void write_result(const CommonOptions& common, const ResultTable& table, const std::string& title,
                  const std::vector<std::pair<std::string, std::string>>& settings,
                  const nlohmann::json& units, const std::string& json_key) {
  OutputFile out(common.output);
  const nlohmann::json prov = provenance_json(common, settings);
  switch (common.format) {
    case Format::table:
      output::write_text(out.stream(), table, title);
      break;
    case Format::csv:
      write_csv(out.stream(), table, prov);
      break;
    case Format::uff58:  // refused by read_common_options: this command has no FRF
      throw std::logic_error("--format uff58 reached a command without transfer functions");
    case Format::json: {
      nlohmann::json j = {
          {"provenance", prov}, {"units", units}, {json_key, output::rows_json(table)}};
      out.stream() << j.dump(2) << "\n";
      break;
    }
  }
  out.commit();
}

void write_shapes(const std::string& path, const TireParams& p, const ModesSettings& s,
                  const CommonOptions& common) {
  ResultTable t;
  t.columns = {{"Omega_rad_s"}, {"n"}, {"set"}, {"branch"}, {"omega_rad_s"}, {"theta_rad"},
               {"w"}, {"v"}, {"x"}, {"z"}, {"theta_r"}};
  constexpr int kPoints = 181;
  for (double Omega : s.speeds) {
    for (int n = 0; n <= s.n_max; ++n) {
      for (const auto& f : natural_frequencies(p, s.opt, n, Omega)) {
        const auto shape = sample_mode_shape(natural_mode(p, s.opt, n, Omega, f), kPoints);
        for (int i = 0; i < kPoints; ++i) {
          t.add_row({Omega, static_cast<long long>(n), std::string(to_string(f.set)),
                     std::string(to_string(f.branch)), f.omega_rad_s, shape.theta_rad[i],
                     shape.w[i], shape.v[i], shape.x, shape.z, shape.theta_r});
        }
      }
    }
  }
  OutputFile out(path, "--shapes");
  write_csv(out.stream(), t, provenance_json(common, settings_list(s)));
  out.commit();
}

/// Every root of the orders 0..n_max at each speed, as a sweep over Omega run in memory: the
/// natural frequency, its growth rate and the mode-shape ratios D and E, one dataset each.
sweeps::SweepResult modes_sweep(const CommonOptions& common, const TireParams& p,
                                const ModesSettings& s) {
  sweeps::SweepSpec spec = one_point_spec(common, "ringtire modes");
  spec.base = p;
  spec.model.ring = s.opt.ring;
  spec.model.wheel = s.opt.wheel;
  spec.model.pressure = s.opt.pressure;
  spec.model.frame = s.opt.frame;
  spec.model.Omega_rad_s = s.speeds.front();
  spec.axes.push_back(sweeps::list_axis("Omega", s.speeds));
  std::vector<int> orders;
  for (int n = 0; n <= s.n_max; ++n) orders.push_back(n);
  for (const char* value : {"omega", "growth", "D", "E"}) {
    sweeps::add_quantity(
        spec, "natural_frequencies", value,
        {{"n", orders}, {"set", std::string("all")}, {"value", std::string(value)}});
  }
  sweeps::finish_sweep_spec(spec);
  return sweeps::run_in_memory(spec, 1);
}

int run_table_32(const CommonOptions& common) {
  // The settings of Table 3.2 (docs/errata.md, entry 1): in-extensible ring, rotating-frame
  // definition, the follower pressure term for n = 0, 1 (closed forms 3.30/3.31) and without it
  // for n >= 2.
  const TireParams& p = common.params;
  ResultTable t;
  t.columns = {{"Omega_rad_s", 0},
               {"n"},
               {"fixed_forward_rad_s", 2},
               {"fixed_backward_rad_s", 2},
               {"free_forward_rad_s", 2},
               {"free_backward_rad_s", 2},
               {"thesis_fixed_forward_rad_s", 2},
               {"thesis_fixed_backward_rad_s", 2},
               {"thesis_free_forward_rad_s", 2},
               {"thesis_free_backward_rad_s", 2},
               {"max_abs_deviation_rad_s", 4}};
  double worst = 0.0;
  for (const auto& row : thesis::table_3_2()) {
    std::vector<Cell> cells{row.Omega_rad_s, static_cast<long long>(row.n)};
    // backward roots as magnitudes, as printed (docs/errata.md, entry 2)
    const std::array<double, 4> ours = report::table_3_2_row(p, row.n, row.Omega_rad_s);
    for (double v : ours) cells.emplace_back(v);
    double dev = 0.0;
    for (int i = 0; i < 4; ++i) {
      if (row.printed) {
        cells.emplace_back((*row.printed)[i]);
        dev = std::max(dev, std::abs(ours[i] - (*row.printed)[i]));
      } else {
        cells.emplace_back(std::string(""));
      }
    }
    if (row.printed) {
      cells.emplace_back(dev);
      worst = std::max(worst, dev);
    } else {
      cells.emplace_back(std::string("withheld"));
    }
    t.add_row(std::move(cells));
  }
  const std::vector<std::pair<std::string, std::string>> settings = {
      {"table", "3.2"},
      {"ring", "inextensible"},
      {"frame", "rotating"},
      {"pressure_term", "follower for n <= 1, omitted for n >= 2 (docs/errata.md, entry 1)"}};
  char worst_text[32];
  std::snprintf(worst_text, sizeof worst_text, "%.4f", worst);
  const std::string title =
      "Table 3.2: low-set natural frequencies [rad/s], rotating-frame definition, backward branch "
      "as magnitude\nin-extensible ring, tire " + common.preset_name +
      ", pressure term as the thesis computed it (follower for n <= 1 only, docs/errata.md)\n"
      "max |computed - printed| = " + std::string(worst_text) + " rad/s";
  if (common.format == Format::table) {  // short headers for a terminal
    const char* names[] = {"Omega", "n", "fixed+", "fixed-", "free+", "free-", "thesis:fixed+",
                           "fixed-", "free+", "free-", "max|dev|"};
    for (std::size_t i = 0; i < t.columns.size(); ++i) t.columns[i].name = names[i];
  }
  const nlohmann::json units = {{"Omega", "rad/s"}, {"frequencies", "rad/s"}};
  write_result(common, t, title, settings, units, "table_3_2");
  return 0;
}

int run_modes(const std::vector<std::string>& args) {
  po::options_description desc("ringtire modes options");
  add_common_options(desc);
  add_pressure_term_option(desc);
  desc.add_options()
      ("speed", po::value<std::string>()->default_value("0"),
       "rotating speed Omega [rad/s], comma-separated list (e.g. 0,50,100)")
      ("n-max", po::value<int>()->default_value(6),
       ("highest circumferential order n (0.." + std::to_string(kMaxModeOrder) + ")").c_str())
      ("ring", po::value<std::string>()->default_value("inextensible"),
       "ring model: inextensible (EA -> infinity, Eq. 3.28) or extensible (finite EA, Eq. 3.11)")
      ("wheel", po::value<std::string>()->default_value("free"),
       "wheel: free (x, z, theta_r DOFs) or fixed")
      ("frame", po::value<std::string>()->default_value("rotating"),
       "definition of the natural frequency: rotating (thesis) or nonrotating, "
       "omega' = omega - n Omega (Eq. 3.24)")
      ("sidewall-correction", po::bool_switch(),
       "add the sidewall mass to the wheel, Eqs. (8.4)/(8.5) (needs mt and Rr)")
      ("shapes", po::value<std::string>(),
       "also write the sampled mode shapes w, v (dimensionless) and the wheel motion to this CSV")
      ("thesis-table", po::value<std::string>(),
       "reproduce a thesis table beside its printed values: 3.2");
  po::variables_map vm;
  if (!parse_command_line(
          args, desc, vm, "usage: ringtire modes [options]",
          "Prints every natural frequency omega_ni of orders n = 0..n-max in rad/s and Hz, signed as\n"
          "in the thesis (backward branch negative), with the set (low; high = extensional, only\n"
          "for the extensible ring; rigid = rigid-body roots of a free wheel), the mode-shape ratio\n"
          "D = jB/A (Eqs. 3.16-3.18) and E = C/A (n = 1) or Theta_r/B (n = 0). growth_rad_s is\n"
          "non-zero only for an unstable (complex) root.\n")) {
    return 0;
  }
  CommonOptions common = read_common_options(vm);
  if (vm.count("thesis-table")) {
    const std::string which = vm["thesis-table"].as<std::string>();
    if (which != "3.2") {
      throw InputError("--thesis-table '" + which + "' is not one of: 3.2");
    }
    return run_table_32(common);
  }

  ModesSettings s;
  s.opt.ring = parse_ring_type(vm["ring"].as<std::string>());
  s.opt.wheel = parse_wheel_type(vm["wheel"].as<std::string>());
  s.opt.pressure = read_pressure_term(vm);
  s.opt.frame = parse_frame(vm["frame"].as<std::string>());
  s.n_max = vm["n-max"].as<int>();
  if (s.n_max < 0 || s.n_max > kMaxModeOrder) {
    throw InputError("--n-max " + std::to_string(s.n_max) + " is out of range: allowed 0.." +
                     std::to_string(kMaxModeOrder));
  }
  s.speeds = parse_number_list(vm["speed"].as<std::string>(), "--speed");
  for (double v : s.speeds) check_Omega(v);
  s.sidewall = vm["sidewall-correction"].as<bool>();
  TireParams p = s.sidewall ? with_sidewall_correction(common.params) : common.params;

  const sweeps::SweepResult result = modes_sweep(common, p, s);
  ResultTable t;
  t.columns = {{"Omega_rad_s", 1, "rad/s"},
               {"n"},
               {"set"},
               {"branch"},
               {"omega_rad_s", 2, "rad/s"},
               {"f_hz", 3, "Hz"},
               {"growth_rad_s", 3, "rad/s"},
               {"D", 5, "-"},
               {"E", 5, "- (n=1), rad/m (n=0)"}};
  const sweeps::ResultDataset& omega = result.dataset("omega");
  const sweeps::ResultDataset& growth = result.dataset("growth");
  const sweeps::ResultDataset& D = result.dataset("D");
  const sweeps::ResultDataset& E = result.dataset("E");
  for (std::size_t pt = 0; pt < result.points; ++pt) {
    for (std::size_t e = 0; e < omega.entries; ++e) {
      const sweeps::RootKey& key = omega.roots[e];
      const double w = omega.at(pt, e);
      t.add_row({s.speeds[pt], static_cast<long long>(key.n), std::string(to_string(key.set)),
                 std::string(to_string(key.branch)), w, w / (2.0 * std::numbers::pi),
                 growth.at(pt, e), D.at(pt, e), E.at(pt, e)});
    }
  }
  if (vm.count("shapes")) write_shapes(vm["shapes"].as<std::string>(), p, s, common);

  std::string title = "Natural frequencies, " + std::string(to_string(s.opt.ring)) + " ring, " +
                      to_string(s.opt.wheel) + " wheel, pressure term " +
                      to_string(s.opt.pressure) + ", " + to_string(s.opt.frame) +
                      "-frame definition; tire: " + common.preset_name +
                      (common.params_file.empty() ? "" : " + " + common.params_file) +
                      (s.sidewall ? " (sidewall-corrected wheel)" : "");
  write_result(common, t, title, settings_list(s), output::units_json(t), "frequencies");
  return 0;
}

const CommandRegistrar reg{{"modes", "natural frequencies and modes (Ch. 3), Table 3.2", &run_modes}};

}  // namespace
}  // namespace ringtire::cli
