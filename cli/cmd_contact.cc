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
#include <ringtire/sweep/memory.h>
#include <ringtire/sweep/spec.h>

namespace ringtire::cli {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

std::string fmt(double v) { return output::number_text(v, 6); }

/// One result of the contact solution: the dataset of the sweep engine's contact quantity, the
/// CSV/JSON key with its unit, and the text-table description.
struct Result {
  const char* dataset;
  const char* key;
  const char* text;
  double scale = 1.0;    ///< key value = scale x dataset value (degrees from radians)
  bool integer = false;  ///< an iteration count
};

const std::vector<Result>& results() {
  static const std::vector<Result> r = {
      {"phi_f", "phi_f_rad", "front contact angle [rad]"},
      {"phi_f", "phi_f_deg", "front contact angle [deg]", kDegPerRad},
      {"phi_r", "phi_r_rad", "rear contact angle [rad]"},
      {"phi_r", "phi_r_deg", "rear contact angle [deg]", kDegPerRad},
      {"contact_length", "contact_length_m", "contact length [m]"},
      {"d0", "d0_m", "tire deflection [m]"},
      {"Fz", "Fz_N", "vertical axle force [N]"},
      {"Fx", "Fx_N", "longitudinal force [N]"},
      {"kappa_max", "kappa_max_m", "largest tread compression [m]"},
      {"rear_iterations", "rear_iterations", "secant iterations for phi_r", 1.0, true},
      {"rear_residual", "rear_residual", "final residual of phi_r [m or N]"},
      {"front_iterations", "front_iterations", "false-position iterations for phi_f (last)", 1.0,
       true},
      {"front_iterations_total", "front_iterations_total",
       "false-position iterations for phi_f (all)", 1.0, true},
      {"front_residual", "front_residual_m", "tread compression at the front edge [m]"},
  };
  return r;
}

/// The contact solution of one tire as a one-point spec of the sweep engine: the contact
/// quantity with its diagnostics and, when profile_points > 0, the profile on [-pi, pi).
sweeps::SweepResult contact_sweep(const CommonOptions& common, const ContactOptions& opt,
                                  bool by_deflection, double input, int profile_points) {
  sweeps::SweepSpec spec = one_point_spec(common, "ringtire contact");
  spec.model.pressure = opt.pressure;
  spec.model.Omega_rad_s = opt.Omega_rad_s;
  const char* given = by_deflection ? "d0" : "Fz";
  sweeps::add_quantity(spec, "contact", "",
                       {{given, input}, {"modes", opt.n_modes}, {"diagnostics", true}});
  if (profile_points > 0) {
    sweeps::add_quantity(spec, "contact_profile", "profile",
                         {{given, input},
                          {"modes", std::vector<int>{opt.n_modes}},
                          {"points", profile_points},
                          {"span", std::string("circle")}});
  }
  sweeps::finish_sweep_spec(spec);
  return sweeps::run_in_memory(spec, 1);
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
  if (profile_points < 2 || profile_points > kMaxProfilePoints) {
    throw InputError("--profile-points " + std::to_string(profile_points) +
                     " is out of range: allowed [2, " + std::to_string(kMaxProfilePoints) + "]");
  }

  const double input = by_deflection ? vm["deflection"].as<double>() : vm["load"].as<double>();
  validate_contact_input(common.params, opt, !by_deflection, input);  // the solver's own words
  const sweeps::SweepResult result =
      contact_sweep(common, opt, by_deflection, input, vm.count("profile") ? profile_points : 0);
  // The notes of the point: "failed (STATUS): what and where", or "warning: ...".
  const sweeps::ResultDataset& first = result.dataset("phi_f");
  const bool failed = first.status[0] == static_cast<std::uint8_t>(sweeps::Status::failed);
  std::vector<std::string> warnings;
  for (const auto& note : first.notes[0]) {
    std::cerr << "ringtire contact: " << note << "\n";
    if (!failed) warnings.push_back(note.substr(note.find(": ") + 2));
  }
  if (failed) return 1;
  const bool tread_ok = result.dataset("tread_ok").at(0, 0) == 1.0;

  const std::vector<std::pair<std::string, std::string>> settings = {
      {"given", by_deflection ? "deflection" : "load"},
      {"Omega_rad_s", fmt(opt.Omega_rad_s)},
      {"n_modes", std::to_string(opt.n_modes)},
      {"pressure_term", to_string(opt.pressure)}};
  const nlohmann::json prov = provenance_json(common, settings);

  // The profile first: if it cannot be written, nothing is reported as done.
  if (vm.count("profile")) {
    const sweeps::ResultDataset& q = result.dataset("profile_q");
    const sweeps::ResultDataset& w = result.dataset("profile_w");
    const sweeps::ResultDataset& v = result.dataset("profile_v");
    ResultTable t;
    t.columns = {{"phi_rad"}, {"q_N_per_m"}, {"w_m"}, {"v_m"}};
    for (std::size_t i = 0; i < q.entries; ++i) {
      t.add_row({q.coordinates[i], q.at(0, i), w.at(0, i), v.at(0, i)});
    }
    OutputFile f(vm["profile"].as<std::string>(), "--profile");
    write_csv(f.stream(), t, prov);
    f.commit();
  }

  std::vector<Cell> values;
  for (const auto& r : results()) {
    const double x = r.scale * result.dataset(r.dataset).at(0, 0);
    values.push_back(r.integer ? Cell{static_cast<long long>(x)} : Cell{x});
  }
  OutputFile out(common.output);
  std::ostream& os = out.stream();
  if (common.format == Format::json) {
    nlohmann::json j = nlohmann::json::object();
    for (std::size_t i = 0; i < results().size(); ++i) {
      std::visit([&](const auto& v) { j[results()[i].key] = v; }, values[i]);
    }
    j["status"] = to_string(ContactStatus::converged);
    j["tread_constraint_ok"] = tread_ok;
    j["warnings"] = warnings;
    j["provenance"] = prov;
    os << j.dump(2) << "\n";
  } else if (common.format == Format::csv) {
    ResultTable t;
    for (const auto& r : results()) t.columns.push_back({r.key});
    t.add_row(values);
    write_csv(os, t, prov);
  } else {
    ResultTable t;
    t.columns = {{"quantity"}, {"value"}, {"key"}};
    for (std::size_t i = 0; i < results().size(); ++i) {
      Cell v = values[i];
      if (const auto* d = std::get_if<double>(&v)) v = fmt(*d);
      t.add_row({std::string(results()[i].text), v, std::string(results()[i].key)});
    }
    const std::string title =
        "rolling contact, preset " + common.preset_name + ", Omega = " + fmt(opt.Omega_rad_s) +
        " rad/s (" + fmt(opt.Omega_rad_s / (2.0 * std::numbers::pi)) +
        " Hz), lambda = " + fmt(common.params.lambda) + ", k2 = " + fmt(common.params.k2) +
        " N/m^2, tau = " + fmt(common.params.tau) + " m, N = " + std::to_string(opt.n_modes) +
        (tread_ok ? "" : "  [constraint (5.14) violated, see warnings]");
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
