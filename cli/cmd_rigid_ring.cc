// `ringtire rigid-ring`: the in-plane MF-Swift rigid-ring parameters of the flexible ring
// (solver/include/ringtire/rigid_ring.h), as the [DIMENSION], [INERTIA], [VERTICAL] and
// [STRUCTURAL] sections of a .tir file or as JSON.
//
//   ringtire rigid-ring --preset pirelli-heavy
//   ringtire rigid-ring --preset pirelli-heavy --load 3500 --speed 59.5 --output heavy.tir
//   ringtire rigid-ring --preset pirelli-light --sidewall-correction on --format json
//   ringtire rigid-ring --damping-model relative --damping 0.08
//   ringtire rigid-ring --preset bohm --speed 61.1 --residual static
#include <charconv>
#include <cmath>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "cli/command.h"
#include "cli/common.h"
#include <ringtire/rigid_ring.h>

namespace ringtire::cli {
namespace {

constexpr double kPi = std::numbers::pi;

/// 10 significant digits; a zero is written 0, never -0 (-G Kv Kw of a standing tire).
std::string fmt(double v) { return output::number_text(v == 0.0 ? 0.0 : v, 10); }

/// One line of the .tir output: section, key, value, unit and what it is.
struct TirEntry {
  const char* section;
  std::string key;
  double value;
  const char* unit;
  std::string comment;
};

std::vector<TirEntry> tir_entries(const RigidRingParams& r) {
  const TireParams& p = r.tire;
  const bool ground = r.dampers_to_ground;
  std::vector<TirEntry> e = {
      {"DIMENSION", "UNLOADED_RADIUS", p.R + p.tau, "m", "free radius R + tau of the tread"},
      {"DIMENSION", "WIDTH", p.b, "m", "ring width b"},
      {"DIMENSION", "RIM_RADIUS", p.Rr, "m", "rim radius Rr of Eq. (8.4)"},
      {"INERTIA", "BELT_MASS", r.belt_mass_kg, "kg", "ring mass 2 pi R rhoA"},
      {"INERTIA", "BELT_IYY", r.belt_Iyy_kg_m2, "kg m^2", "ring inertia 2 pi R^3 rhoA"},
      {"INERTIA", "RINGTIRE_RIM_MASS", r.rim_mass_kg, "kg",
       std::string("wheel mass m") + (r.options.sidewall_correction ? ", Eq. (8.5)" : "")},
      {"INERTIA", "RINGTIRE_RIM_IYY", r.rim_Iyy_kg_m2, "kg m^2",
       std::string("wheel inertia Ir") + (r.options.sidewall_correction ? ", Eq. (8.4)" : "")},
  };
  if (p.mt > 0.0) e.push_back({"INERTIA", "MASS", p.mt, "kg", "tire mass mt"});
  const std::vector<TirEntry> rest = {
      {"VERTICAL", "FNOMIN", r.Fz_nominal_N, "N", "nominal load"},
      {"VERTICAL", "VERTICAL_STIFFNESS", r.vertical_stiffness_N_per_m, "N/m",
       "dFz/dd0 at FNOMIN, Ch. 5 contact (deflection " + fmt(r.d0_nominal_m) + " m)"},
      {"VERTICAL", "RINGTIRE_POINT_VERTICAL_STIFFNESS", r.point_vertical_stiffness_N_per_m, "N/m",
       "point input at the contact point, rim fixed: sidewall and residual in series"},
      {"STRUCTURAL", "LONGITUDINAL_STIFFNESS", r.longitudinal_stiffness_N_per_m, "N/m",
       "point input at the contact point, rim locked: translation, windup, residual in series"},
      {"STRUCTURAL", "FREQ_LONG", r.freq_long_hz, "Hz",
       "= " + fmt(r.omega_long_rad_s) + " rad/s, rim-fixed belt translation (n = 1)"},
      {"STRUCTURAL", "FREQ_WINDUP", r.freq_windup_hz, "Hz",
       "= " + fmt(r.omega_windup_rad_s) + " rad/s, rim-fixed belt rotation (n = 0)"},
      {"STRUCTURAL", "DAMP_LONG", r.damp_long, "-",
       std::string("damping ratio of FREQ_LONG, Eq. (4.9)") + (ground ? ", damper to ground" : "")},
      {"STRUCTURAL", "DAMP_WINDUP", r.damp_windup, "-",
       std::string("damping ratio of FREQ_WINDUP, Eq. (4.9)") +
           (ground ? ", damper to ground" : "")},
      {"STRUCTURAL", "DAMP_RESIDUAL",
       r.residual_damping_vert_N_s_per_m / r.residual_stiffness_vert_N_per_m, "s",
       "vertical residual damping / residual stiffness"},
      {"STRUCTURAL", "RINGTIRE_SIDEWALL_STIFFNESS_LONG", r.k_long_N_per_m, "N/m",
       "belt translation on the rim, pi R (kw + kv)"},
      {"STRUCTURAL", "RINGTIRE_SIDEWALL_STIFFNESS_WINDUP", r.k_windup_N_m_per_rad, "N m/rad",
       "belt rotation on the rim, 2 pi R^3 kv"},
      {"STRUCTURAL", "RINGTIRE_RIM_DAMPING_WINDUP", r.c_rim_N_m_s_per_rad, "N m s/rad",
       ground ? "rim rotation damper to ground, Eq. (4.9a)" : "none (relative damping)"},
      {"STRUCTURAL", "RINGTIRE_RESIDUAL_STIFFNESS_VERT", r.residual_stiffness_vert_N_per_m, "N/m",
       "modes n >= 2 at the contact point, radial"},
      {"STRUCTURAL", "RINGTIRE_RESIDUAL_STIFFNESS_LONG", r.residual_stiffness_long_N_per_m, "N/m",
       "modes n >= 2 at the contact point, tangential"},
      {"STRUCTURAL", "RINGTIRE_RESIDUAL_DAMPING_VERT", r.residual_damping_vert_N_s_per_m, "N s/m",
       "in series with RINGTIRE_RESIDUAL_STIFFNESS_VERT"},
      {"STRUCTURAL", "RINGTIRE_RESIDUAL_DAMPING_LONG", r.residual_damping_long_N_s_per_m, "N s/m",
       "in series with RINGTIRE_RESIDUAL_STIFFNESS_LONG"},
      {"STRUCTURAL", "RINGTIRE_RESIDUAL_GYRO", r.residual_gyro_m_s_per_N, "m s/N",
       "n >= 2 at speed: H(v,w) = +j omega GYRO, H(w,v) = -j omega GYRO at low frequency"},
  };
  e.insert(e.end(), rest.begin(), rest.end());
  if (r.options.residual == ResidualModel::dynamic) {
    const std::vector<TirEntry> mode = {
        {"STRUCTURAL", "RINGTIRE_RESIDUAL_MASS_VERT", r.residual_mass_vert_kg, "kg",
         "residual mode of n >= 2, radial: mass on RINGTIRE_RESIDUAL_STIFFNESS_VERT"},
        {"STRUCTURAL", "RINGTIRE_RESIDUAL_MASS_LONG", r.residual_mass_long_kg, "kg",
         "residual mode of n >= 2, tangential: mass on RINGTIRE_RESIDUAL_STIFFNESS_LONG"},
        {"STRUCTURAL", "RINGTIRE_RESIDUAL_GYRO_COUPLING", r.residual_gyro_coupling_N_s_per_m,
         "N s/m", "-GYRO Kv Kw: force +j omega COUPLING w on v, -j omega COUPLING v on w"},
        {"STRUCTURAL", "RINGTIRE_RESIDUAL_FREQ_VERT", r.residual_omega_vert_rad_s / (2.0 * kPi),
         "Hz", "= " + fmt(r.residual_omega_vert_rad_s) + " rad/s, sqrt(stiffness / mass), radial"},
        {"STRUCTURAL", "RINGTIRE_RESIDUAL_FREQ_LONG", r.residual_omega_long_rad_s / (2.0 * kPi),
         "Hz",
         "= " + fmt(r.residual_omega_long_rad_s) + " rad/s, sqrt(stiffness / mass), tangential"},
        {"STRUCTURAL", "RINGTIRE_RESIDUAL_MATCH_FREQ", r.residual_match_omega_rad_s / (2.0 * kPi),
         "Hz",
         "= " + fmt(r.residual_match_omega_rad_s) +
             " rad/s, where the mode's direct receptances are the orders n >= 2 (0: the "
             "omega^2 moments at 0 Hz)"},
    };
    e.insert(e.end(), mode.begin(), mode.end());
  }
  return e;
}

void write_tir(std::ostream& os, const std::vector<TirEntry>& entries, const nlohmann::json& prov) {
  os << "$---------------------------------------------------------------------ringtire\n"
        "$ In-plane rigid-ring parameters of the flexible ring (Gong 1993), MF-Swift 6.x keys;\n"
        "$ keys RINGTIRE_* have no MF-Swift counterpart. Units in the comments, SI.\n";
  for (const auto& line : provenance_lines(prov)) os << "$ " << line << "\n";
  const char* section = "";
  for (const auto& e : entries) {
    if (std::string(section) != e.section) {
      section = e.section;
      os << "$---------------------------------------------------------------------"
         << "\n[" << section << "]\n";
    }
    std::string key = e.key;
    if (key.size() < 36) key.resize(36, ' ');
    std::string value = fmt(e.value);
    if (value.size() < 18) value.resize(18, ' ');
    os << key << "= " << value << " $[" << e.unit << "] " << e.comment << "\n";
  }
}

int run_rigid_ring(const std::vector<std::string>& args) {
  po::options_description desc("options");
  add_common_options(desc, "tir (the .tir sections), json", "tir");
  add_pressure_term_option(desc);
  // clang-format off
  desc.add_options()
      ("load", po::value<double>()->default_value(kDefaultNominalLoad_N),
       "nominal vertical load FNOMIN [N], (0, 1e7]: VERTICAL_STIFFNESS is dFz/dd0 there")
      ("speed", po::value<double>()->default_value(0.0),
       "rotating speed Omega [rad/s], [0, 1e4] (60 km/h at R = 0.28 m: 59.5 rad/s)")
      ("sidewall-correction", po::value<std::string>()->default_value("off"),
       "on: the wheel carries the tire mass outside the ring, Eqs. (8.4)/(8.5) (needs mt [kg] "
       "> 2 pi R rhoA); off: the wheel as given")
      ("damping-model", po::value<std::string>()->default_value("thesis"),
       "thesis: dampers to ground, Eq. (4.9); relative: dampers in parallel with the sidewall "
       "springs")
      ("damping", po::value<double>(), "damping coefficient lambda [-] (default: the preset's)")
      ("contact-modes", po::value<int>()->default_value(RigidRingOptions{}.contact_modes),
       "ring modes N of the Ch. 5 contact solution [-], 2..500")
      ("residual", po::value<std::string>()->default_value("dynamic"),
       "the orders n >= 2 at the contact point: dynamic (default), one residual mode per "
       "direction (spring, damper, mass [kg], gyroscopic coupling); static, springs and series "
       "dampers only")
      ("match-frequency", po::value<std::string>()->default_value("belt"),
       "where the dynamic residual mode equals the flexible ring's residual of n >= 2: belt "
       "(default), at FREQ_LONG; a frequency in Hz, up to 0.9 x the lowest frequency of the "
       "orders n >= 2; moments, the omega^2 moments at 0 Hz");
  // clang-format on
  po::variables_map vm;
  if (!parse_command_line(
          args, desc, vm, "usage: ringtire rigid-ring [options]",
          "The in-plane rigid-ring (MF-Swift) equivalent of the in-extensible ring: the belt of\n"
          "mass 2 pi R rhoA and inertia 2 pi R^3 rhoA on the sidewall springs pi R (kw + kv)\n"
          "[N/m] and 2 pi R^3 kv [N m/rad] (the orders n = 1, 0), and the residual springs of the\n"
          "orders n >= 2 at the contact point, by default with their mass (--residual dynamic,\n"
          "2 DOF per direction with the belt), matched to n >= 2 at 0 Hz and at FREQ_LONG.\n"
          "VERTICAL_STIFFNESS is dFz/dd0 of the Ch. 5 contact model at FNOMIN;\n"
          "LONGITUDINAL_STIFFNESS the point-input stiffness with the rim locked.\n"
          "Frequencies in Hz, with rad/s in the comment. See docs/exchange.md.\n\n"
          "Examples:\n"
          "  ringtire rigid-ring --preset pirelli-light --sidewall-correction on --format json\n"
          "  ringtire rigid-ring --preset pirelli-heavy --load 3500 --speed 59.5 -o heavy.tir\n"
          "  ringtire rigid-ring --preset bohm --speed 61.1 --residual static\n"
          "  ringtire rigid-ring --preset bohm --match-frequency moments\n"
          "  ringtire rigid-ring --preset pirelli-heavy\n")) {
    return 0;
  }
  CommonOptions common = read_common_options(vm, FormatSet::own);
  const std::string format = vm["format"].as<std::string>();
  if (format != "tir" && format != "json") {
    throw InputError("--format '" + format + "' is not one of: tir, json");
  }
  if (vm.count("damping")) set_param(common.params, "lambda", vm["damping"].as<double>());
  RigidRingOptions opt;
  opt.Fz_nominal_N = vm["load"].as<double>();
  if (!(opt.Fz_nominal_N > 0.0) || !(opt.Fz_nominal_N <= kMaxContactLoad_N)) {
    throw InputError("--load: nominal load FNOMIN = " + fmt(opt.Fz_nominal_N) +
                     " N is out of range: allowed (0, " + fmt(kMaxContactLoad_N) + "] N");
  }
  opt.Omega_rad_s = vm["speed"].as<double>();
  const std::string sc = vm["sidewall-correction"].as<std::string>();
  if (sc != "on" && sc != "off") {
    throw InputError("--sidewall-correction '" + sc + "' is not one of: on, off");
  }
  opt.sidewall_correction = sc == "on";
  if (opt.sidewall_correction) {
    try {
      (void)with_sidewall_correction(common.params);
    } catch (const InputError& e) {
      throw InputError("--sidewall-correction on: " + std::string(e.what()));
    }
  }
  const std::string dm = vm["damping-model"].as<std::string>();
  if (dm != "thesis" && dm != "relative") {
    throw InputError("--damping-model '" + dm + "' is not one of: thesis, relative");
  }
  opt.damping = parse_damping_model(dm);
  opt.pressure = read_pressure_term(vm);
  const std::string res = vm["residual"].as<std::string>();
  if (res != "dynamic" && res != "static") {
    throw InputError("--residual '" + res + "' is not one of: dynamic, static");
  }
  opt.residual = res == "dynamic" ? ResidualModel::dynamic : ResidualModel::static_;
  const std::string match = vm["match-frequency"].as<std::string>();
  if (match == "belt") {
    opt.match = ResidualMatch::belt_frequency;
  } else if (match == "moments") {
    opt.match = ResidualMatch::moments;
  } else {
    opt.match = ResidualMatch::frequency;
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(match.data(), match.data() + match.size(), v);
    if (match.empty() || ec != std::errc() || ptr != match.data() + match.size()) {
      throw InputError("--match-frequency '" + match +
                       "' is not one of: belt, moments, or a frequency in Hz such as 85");
    }
    opt.match_frequency_hz = v;
  }
  if (opt.residual == ResidualModel::static_ && !vm["match-frequency"].defaulted()) {
    throw InputError("--match-frequency '" + match +
                     "' needs --residual dynamic: the static residual has no mode to match");
  }
  opt.contact_modes = vm["contact-modes"].as<int>();
  if (opt.contact_modes < 2 || opt.contact_modes > 500) {
    throw InputError("--contact-modes: number of contact modes N = " +
                     std::to_string(opt.contact_modes) + " is out of range: allowed [2, 500]");
  }
  const RigidRingParams r = rigid_ring_params(common.params, opt);

  const std::vector<std::pair<std::string, std::string>> settings = {
      {"ring", "inextensible"},
      {"Omega_rad_s", fmt(opt.Omega_rad_s)},
      {"Fz_nominal_N", fmt(r.Fz_nominal_N)},
      {"sidewall_correction", sc},
      {"damping_model", to_string(opt.damping)},
      {"pressure_term", to_string(opt.pressure)},
      {"contact_modes", std::to_string(opt.contact_modes)},
      {"residual", to_string(opt.residual)},
      {"residual_match", opt.residual == ResidualModel::dynamic ? to_string(opt.match) : "none"}};
  const nlohmann::json prov = provenance_json(common, settings);
  const std::vector<TirEntry> entries = tir_entries(r);

  OutputFile out(common.output);
  std::ostream& os = out.stream();
  if (format == "json") {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& e : entries) {
      j[e.section][e.key] = {{"value", e.value}, {"unit", e.unit}, {"meaning", e.comment}};
    }
    j["frequencies_rad_s"] = {{"FREQ_LONG", r.omega_long_rad_s},
                              {"FREQ_WINDUP", r.omega_windup_rad_s}};
    j["frequencies_hz"] = {{"FREQ_LONG", r.freq_long_hz}, {"FREQ_WINDUP", r.freq_windup_hz}};
    if (opt.residual == ResidualModel::dynamic) {
      j["frequencies_rad_s"]["RINGTIRE_RESIDUAL_FREQ_VERT"] = r.residual_omega_vert_rad_s;
      j["frequencies_rad_s"]["RINGTIRE_RESIDUAL_FREQ_LONG"] = r.residual_omega_long_rad_s;
      j["frequencies_hz"]["RINGTIRE_RESIDUAL_FREQ_VERT"] = r.residual_omega_vert_rad_s / (2 * kPi);
      j["frequencies_hz"]["RINGTIRE_RESIDUAL_FREQ_LONG"] = r.residual_omega_long_rad_s / (2 * kPi);
    }
    j["provenance"] = prov;
    os << j.dump(2) << "\n";
  } else {
    write_tir(os, entries, prov);
  }
  out.commit();
  return 0;
}

const CommandRegistrar reg{{"rigid-ring",
                            "MF-Swift rigid-ring parameters (.tir sections) of the flexible ring",
                            &run_rigid_ring}};

}  // namespace
}  // namespace ringtire::cli
