// `ringtire contact`: rolling contact with a flat road (thesis Chapter 5) for a given tire
// deflection or vertical load.
//
//   ringtire contact --deflection 0.02
//   ringtire contact --preset fig-5-8 --deflection 0.04 --profile q.csv
//   ringtire contact --load 3000 --speed 100 --damping 0.1 --format json
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>

#include "cli/command.h"
#include "cli/common.h"
#include <ringtire/contact.h>

namespace ringtire::cli {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

std::string fmt(double v) { return output::number_text(v, 6); }

struct Quantity {
  std::string key;   ///< CSV/JSON name with its unit
  Cell value;
  std::string text;  ///< description for the text table
};

std::vector<Quantity> quantities(const ContactSolution& s) {
  auto ll = [](int v) { return Cell{static_cast<long long>(v)}; };
  return {
      {"phi_f_rad", s.phi_f_rad, "front contact angle [rad]"},
      {"phi_f_deg", s.phi_f_rad * kDegPerRad, "front contact angle [deg]"},
      {"phi_r_rad", s.phi_r_rad, "rear contact angle [rad]"},
      {"phi_r_deg", s.phi_r_rad * kDegPerRad, "rear contact angle [deg]"},
      {"contact_length_m", s.contact_length_m, "contact length [m]"},
      {"d0_m", s.d0_m, "tire deflection [m]"},
      {"Fz_N", s.Fz_N, "vertical axle force [N]"},
      {"Fx_N", s.Fx_N, "longitudinal force [N]"},
      {"kappa_max_m", s.tread.kappa_max_m, "largest tread compression [m]"},
      {"rear_iterations", ll(s.rear.iterations), "secant iterations for phi_r"},
      {"rear_residual", s.rear.residual, "final residual of phi_r [m or N]"},
      {"front_iterations", ll(s.front.iterations), "false-position iterations for phi_f (last)"},
      {"front_iterations_total", ll(s.front_iterations_total),
       "false-position iterations for phi_f (all)"},
      {"front_residual_m", s.front.residual, "tread compression at the front edge [m]"},
  };
}

int run_contact(const std::vector<std::string>& args) {
  po::options_description desc("options");
  add_common_options(desc);
  add_pressure_term_option(desc);
  desc.add_options()
      ("deflection", po::value<double>(), "tire deflection d0 [m], 0 < d0 < R + tau")
      ("load", po::value<double>(), "vertical axle load Fz [N], > 0 (instead of --deflection)")
      ("speed", po::value<double>()->default_value(0.0), "rotating speed Omega [rad/s], >= 0")
      ("damping", po::value<double>(), "damping coefficient lambda [-] (default: the preset's)")
      ("modes", po::value<int>()->default_value(ContactOptions{}.n_modes),
       "number of ring modes N [-], 2..500")
      ("profile", po::value<std::string>(),
       "write q, w, v around the ring to this CSV file (phi_rad,q_N_per_m,w_m,v_m)")
      ("profile-points", po::value<int>()->default_value(1440),
       "points of the profile on [-pi, pi) [-]");
  po::variables_map vm;
  if (!parse_command_line(
          args, desc, vm,
          "usage: ringtire contact [options] (--deflection D0 | --load FZ)",
          "Rolling contact with a flat road (Gong 1993, Ch. 5): the ring with tread springs k2 of\n"
          "thickness tau; contact pressure and deformation by modal expansion, contact angles by\n"
          "the iterations of Section 5.5. Angles from the point below the wheel centre, positive\n"
          "towards the rear (phi_f < 0 < phi_r).\n")) {
    return 0;
  }
  CommonOptions common = read_common_options(vm);
  if (vm.count("damping")) set_param(common.params, "lambda", vm["damping"].as<double>());
  const bool by_deflection = vm.count("deflection") > 0;
  if (by_deflection == (vm.count("load") > 0)) {
    throw InputError("give exactly one of --deflection D0 [m] and --load FZ [N]");
  }
  ContactOptions opt;
  opt.Omega_rad_s = vm["speed"].as<double>();
  opt.n_modes = vm["modes"].as<int>();
  opt.pressure = read_pressure_term(vm);
  const int profile_points = vm["profile-points"].as<int>();
  if (profile_points < 2 || profile_points > 1000000) {
    throw InputError("--profile-points " + std::to_string(profile_points) +
                     " is out of range: allowed [2, 1000000]");
  }

  const ContactSolution s =
      by_deflection ? solve_contact_deflection(common.params, opt, vm["deflection"].as<double>())
                    : solve_contact_load(common.params, opt, vm["load"].as<double>());
  if (s.status != ContactStatus::converged) {
    std::cerr << "ringtire contact: failed (" << to_string(s.status) << "): " << s.message << "\n";
    return 1;
  }
  for (const auto& w : s.warnings) std::cerr << "ringtire contact: warning: " << w << "\n";

  const std::vector<std::pair<std::string, std::string>> settings = {
      {"given", by_deflection ? "deflection" : "load"},
      {"Omega_rad_s", fmt(opt.Omega_rad_s)},
      {"n_modes", std::to_string(opt.n_modes)},
      {"pressure_term", to_string(opt.pressure)}};
  const nlohmann::json prov = provenance_json(common, settings);

  // The profile first: if it cannot be written, nothing is reported as done.
  if (vm.count("profile")) {
    const ContactProfile pr = contact_profile(s, profile_points);
    ResultTable t;
    t.columns = {{"phi_rad"}, {"q_N_per_m"}, {"w_m"}, {"v_m"}};
    for (std::size_t i = 0; i < pr.phi_rad.size(); ++i) {
      t.add_row({pr.phi_rad[i], pr.q_N_per_m[i], pr.w_m[i], pr.v_m[i]});
    }
    OutputFile f(vm["profile"].as<std::string>(), "--profile");
    write_csv(f.stream(), t, prov);
    f.commit();
  }

  const auto q = quantities(s);
  OutputFile out(common.output);
  std::ostream& os = out.stream();
  if (common.format == Format::json) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& x : q) std::visit([&](const auto& v) { j[x.key] = v; }, x.value);
    j["status"] = to_string(s.status);
    j["tread_constraint_ok"] = s.tread.ok;
    j["warnings"] = s.warnings;
    j["provenance"] = prov;
    os << j.dump(2) << "\n";
  } else if (common.format == Format::csv) {
    ResultTable t;
    std::vector<Cell> row;
    for (const auto& x : q) {
      t.columns.push_back({x.key});
      row.push_back(x.value);
    }
    t.add_row(std::move(row));
    write_csv(os, t, prov);
  } else {
    ResultTable t;
    t.columns = {{"quantity"}, {"value"}, {"key"}};
    for (const auto& x : q) {
      Cell v = x.value;
      if (const auto* d = std::get_if<double>(&v)) v = fmt(*d);
      t.add_row({x.text, v, x.key});
    }
    const std::string title =
        "rolling contact, preset " + common.preset_name + ", Omega = " + fmt(opt.Omega_rad_s) +
        " rad/s (" + fmt(opt.Omega_rad_s / (2.0 * std::numbers::pi)) + " Hz), lambda = " +
        fmt(common.params.lambda) + ", k2 = " + fmt(common.params.k2) + " N/m^2, tau = " +
        fmt(common.params.tau) + " m, N = " + std::to_string(opt.n_modes) +
        (s.tread.ok ? "" : "  [constraint (5.14) violated, see warnings]");
    output::write_text(os, t, title);
  }
  out.commit();
  return 0;
}

const CommandRegistrar reg{
    {"contact", "rolling contact with a flat road for a given deflection or load (Ch. 5)",
     &run_contact}};

}  // namespace
}  // namespace ringtire::cli
