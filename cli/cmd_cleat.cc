// `ringtire cleat`: the cleat test of Section 7.3.2 (Case II, fixed axle, point contact): a cleat
// or a road profile passes the contact point at the drum speed v; the axle forces F_z(t), F_x(t)
// and the wheel's angular speed change by the FFT of the Case II functions (Eqs. 7.17-7.19).
//
//   ringtire cleat --preset bohm --height 0.01 --length 0.02 --speed 10
//   ringtire cleat --shape half-cosine --height 0.02 --length 0.5 --speed 2 --history bump.csv
//   ringtire cleat --profile road.csv --taper 0.1 --speed 20 --spectra road_spectra.csv
//   ringtire cleat --case 3 --sprung-mass 400 --suspension-stiffness 20000 --speed 5
//   ringtire cleat --height 0.01 --length 0.02 --speed 10 --load 300   (marks the loss of contact)
//   ringtire cleat --iso-class C --speeds 5:30:6 --speed-table speeds.csv   (the PSD route per v)
//   ringtire cleat --height 0.01 --length 0.02 --speed 10 --history cleat.h5 --plot cleat.png
#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <optional>

#include "cli/cleat_output.h"
#include "cli/command.h"
#include "cli/common.h"
#include "cli/parsers.h"
#include <ringtire/cleat.h>
#include <ringtire/contact.h>
#include <ringtire/road.h>
#include <ringtire/sweep/road_psd.h>
#include <ringtire/table_json.h>

namespace ringtire::cli {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
/// The intervals not valid that the summary and the warning list one by one (the JSON lists all).
constexpr std::size_t kListedIntervals = 10;

std::string fmt(double v) { return output::number_text(v, 6); }

/// The largest value and its time.
struct Peak {
  double max = 0.0, t_max = 0.0, min = 0.0, t_min = 0.0;
};
/// The static deflection at the wheel load (Ch. 5, Eqs. 5.13-5.18) [m].
double static_deflection_m(const TireParams& p, double Omega_rad_s, double load_N) {
  ContactOptions co;
  co.Omega_rad_s = Omega_rad_s;
  try {
    validate_contact_input(p, co, true, load_N);
  } catch (const InputError& e) {
    throw InputError(std::string("--load: ") + e.what());
  }
  const ContactSolution s = solve_contact_load(p, co, load_N);
  if (s.status != ContactStatus::converged) {
    throw InputError("--load = " + fmt(load_N) +
                     " N: the static contact solution did not converge (" + s.message + ")");
  }
  return s.d0_m;
}

Peak peak_of(const std::vector<double>& t, const std::vector<double>& y) {
  Peak p;
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (y[i] > p.max) p = {y[i], t[i], p.min, p.t_min};
    if (y[i] < p.min) p = {p.max, p.t_max, y[i], t[i]};
  }
  return p;
}

/// The stderr warning of the intervals not valid.
void warn_validity(const CleatValidity& validity, std::size_t listed) {
  if (validity.all_valid()) return;
  std::cerr << "ringtire cleat: warning: the linear model about the static contact of "
            << fmt(validity.static_load_N) << " N (deflection " << fmt(validity.static_deflection_m)
            << " m) does not hold in " << validity.intervals.size() << " interval(s):";
  for (std::size_t k = 0; k < validity.intervals.size() && k < listed; ++k) {
    const CleatValidity::Interval& iv = validity.intervals[k];
    std::cerr << " [" << fmt(iv.t1_s) << ", " << fmt(iv.t2_s) << "] s ("
              << (iv.contact_loss ? "loss of contact" : "")
              << (iv.contact_loss && iv.above_deflection ? ", " : "")
              << (iv.above_deflection ? "deflection change beyond the static deflection" : "")
              << ")";
  }
  if (validity.intervals.size() > listed) std::cerr << " ...";
  std::cerr << "; the history marks them valid = 0\n";
}

/// One line of the summary.
struct Row {
  std::string text;
  std::string key;
  double value;
};

/// The summary in the --format of the command line.
void write_summary(const CommonOptions& common, const std::vector<Row>& rows,
                   const CleatValidity& validity, const std::string& history,
                   const nlohmann::json& prov, const std::string& title) {
  OutputFile out(common.output);
  std::ostream& os = out.stream();
  if (common.format == Format::json) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& row : rows) j[row.key] = row.value;
    nlohmann::json iv = nlohmann::json::array();
    for (const CleatValidity::Interval& x : validity.intervals) {
      iv.push_back({{"t1_s", x.t1_s},
                    {"t2_s", x.t2_s},
                    {"contact_loss", x.contact_loss},
                    {"above_deflection", x.above_deflection}});
    }
    j["invalid_intervals_list"] = iv;
    j["history"] = history;
    j["provenance"] = prov;
    os << j.dump(2) << "\n";
  } else if (common.format == Format::csv) {
    ResultTable t;
    std::vector<Cell> values;
    for (const auto& row : rows) {
      t.columns.push_back({row.key});
      values.push_back(row.value);
    }
    t.add_row(values);
    write_csv(os, t, prov);
  } else {
    ResultTable t;
    t.columns = {{"quantity"}, {"value"}, {"key"}};
    for (const auto& row : rows) t.add_row({row.text, fmt(row.value), row.key});
    output::write_text(os, t, title);
  }
  out.commit();
}

/// The validity rows of the summary.
void add_validity_rows(std::vector<Row>& rows, const CleatValidity& validity) {
  rows.push_back({"static wheel load [N]", "static_load_N", validity.static_load_N});
  rows.push_back(
      {"static deflection at that load [m]", "static_deflection_m", validity.static_deflection_m});
  rows.push_back({"smallest total wheel load [N]", "Fz_total_min_N", validity.min_total_load_N});
  rows.push_back({"largest |deflection change| [m]", "deflection_change_abs_max_m",
                  validity.max_abs_deflection_change_m});
  rows.push_back({"samples not valid", "invalid_samples",
                  static_cast<double>(std::count(validity.valid.begin(), validity.valid.end(),
                                                 static_cast<unsigned char>(0)))});
  rows.push_back(
      {"intervals not valid", "invalid_intervals", static_cast<double>(validity.intervals.size())});
  for (std::size_t k = 0; k < validity.intervals.size() && k < kListedIntervals; ++k) {
    const std::string i = std::to_string(k + 1);
    rows.push_back(
        {"  not valid " + i + " from t1 [s]", "invalid" + i + "_t1_s", validity.intervals[k].t1_s});
    rows.push_back(
        {"  not valid " + i + " to t2 [s]", "invalid" + i + "_t2_s", validity.intervals[k].t2_s});
  }
}

/// --case 3 --psd FILE: the quarter car's PSD route on the random road, its CSV and summary rows.
void add_quarter_car_psd(const po::variables_map& vm, const CommonOptions& common,
                         const CleatOptions& opt, const QuarterCar& car,
                         const std::optional<IsoRoadSpec>& iso,
                         const std::optional<RoadPsd>& road_psd,
                         std::vector<std::pair<std::string, std::string>> settings, double load,
                         std::vector<Row>& rows) {
  if (!iso || !road_psd) {
    throw InputError("--psd needs a random road (--iso-class or --road-psd)");
  }
  const QuarterCarPsd q = quarter_car_road_psd(common.params, opt, car, *iso, *road_psd, 200);
  if (!q.finite) {
    throw InputError(
        "--psd: a transfer function is not finite on the PSD grid (an undamped "
        "resonance on a grid point): give --damping > 0");
  }
  const double three_sigma = kContactLossSigmas * q.Fz_road_rms_N;
  settings.emplace_back("validity", "3 x RMS F_z of the road = " + fmt(three_sigma) + " N " +
                                        (three_sigma > load ? "exceeds" : "is below") +
                                        " the static load " + fmt(load) + " N");
  ResultTable t;
  t.columns = {{"f_hz"},
               {"omega_rad_s"},
               {"road_m2_per_hz"},
               {"Fz_road_N2_per_hz"},
               {"Fz_suspension_N2_per_hz"},
               {"Fx_N2_per_hz"},
               {"z_axle_m2_per_hz"},
               {"z_body_m2_per_hz"},
               {"deflection_change_m2_per_hz"}};
  for (std::size_t k = 0; k < q.f_hz.size(); ++k) {
    t.add_row({q.f_hz[k], kTwoPi * q.f_hz[k], q.road_m2_per_hz[k], q.Fz_road_N2_per_hz[k],
               q.Fz_suspension_N2_per_hz[k], q.Fx_N2_per_hz[k], q.z_axle_m2_per_hz[k],
               q.z_body_m2_per_hz[k], q.deflection_change_m2_per_hz[k]});
  }
  OutputFile f(vm["psd"].as<std::string>(), "--psd");
  write_csv(f.stream(), t, provenance_json(common, settings));
  f.commit();
  rows.push_back({"RMS road height, PSD route [m]", "road_rms_m", q.road_rms_m});
  rows.push_back({"RMS road force on the tire, PSD route [N]", "Fz_road_rms_N", q.Fz_road_rms_N});
  rows.push_back(
      {"RMS suspension force, PSD route [N]", "Fz_suspension_rms_N", q.Fz_suspension_rms_N});
  rows.push_back({"RMS F_x on the link, PSD route [N]", "Fx_rms_N", q.Fx_rms_N});
  rows.push_back({"RMS axle displacement, PSD route [m]", "z_axle_rms_m", q.z_axle_rms_m});
  rows.push_back({"RMS body displacement, PSD route [m]", "z_body_rms_m", q.z_body_rms_m});
  rows.push_back({"RMS deflection change, PSD route [m]", "deflection_change_rms_m",
                  q.deflection_change_rms_m});
  rows.push_back(
      {"3 x RMS road force / static load [-]", "Fz_3sigma_per_load", three_sigma / load});
  if (three_sigma > load) {
    std::cerr << "ringtire cleat: warning: 3 x the RMS road force of the PSD route, "
              << fmt(three_sigma) << " N, exceeds the static load " << fmt(load)
              << " N: the wheel would lose contact (3 sigma), the linear model does not hold\n";
  }
}

/// --case 3: the quarter car (Case III with the suspension at the wheel centre).
int run_quarter_car(const po::variables_map& vm, const CommonOptions& common,
                    const CleatOptions& opt, const RoadProfile& road, bool direct_solver,
                    const DirectOptions& direct, const std::optional<ContactPatch>& patch,
                    const std::optional<IsoRoadSpec>& iso, const std::optional<RoadPsd>& road_psd) {
  QuarterCar car;
  car.sprung_mass_kg = vm["sprung-mass"].as<double>();
  car.stiffness_N_per_m = vm["suspension-stiffness"].as<double>();
  car.damping_N_s_per_m = vm["suspension-damping"].as<double>();
  try {
    car.validate();
  } catch (const InputError& e) {
    const std::string m = e.what();
    const char* option = m.rfind("sprung mass", 0) == 0            ? "--sprung-mass"
                         : m.rfind("suspension stiffness", 0) == 0 ? "--suspension-stiffness"
                                                                   : "--suspension-damping";
    throw InputError(std::string(option) + ": " + m);
  }
  const std::string contact_text =
      (patch ? "patch of " + fmt(vm["load"].as<double>()) + " N, [" + fmt(patch->phi_f_rad) + ", " +
                   fmt(patch->phi_r_rad) + "] rad"
             : std::string("point")) +
      " (Case III quarter car, m_b = " + fmt(car.sprung_mass_kg) +
      " kg, k_s = " + fmt(car.stiffness_N_per_m) + " N/m, c_s = " + fmt(car.damping_N_s_per_m) +
      " N s/m, " +
      (direct_solver ? "direct solver, grid " + std::to_string(direct.grid)
       : patch       ? "modal n-series, grid " + std::to_string(direct.grid)
                     : std::string("modal n-series")) +
      ")";
  QuarterCarResponse r;
  if (patch && direct_solver) {
    r = quarter_car_patch_contact(common.params, road, opt, direct, *patch, car);
  } else if (patch) {
    r = quarter_car_patch_contact_modal(common.params, road, opt, *patch, direct.grid, car);
  } else if (direct_solver) {
    r = quarter_car_point_contact_direct(common.params, road, opt, direct, car);
  } else {
    r = quarter_car_point_contact(common.params, road, opt, car);
  }
  if (!r.finite) {
    std::cerr << "ringtire cleat: a transfer function is not finite on the frequency grid (an "
                 "undamped resonance on a grid point): give --damping > 0 or another --f-max\n";
    return 1;
  }
  const double load = vm["load"].as<double>();
  const double d0 = static_deflection_m(common.params, r.Omega_rad_s, load);
  // the tire's deflection changes by the road height less the axle's rise
  std::vector<double> deflection_change(r.t_s.size());
  for (std::size_t i = 0; i < r.t_s.size(); ++i) deflection_change[i] = r.road_m[i] - r.z_axle_m[i];
  const CleatValidity validity = cleat_validity(r.t_s, deflection_change, r.Fz_road_N, load, d0);
  const CleatGrid& g = r.grid;
  const std::vector<std::pair<std::string, std::string>> settings = {
      {"road", road.description()},
      {"speed_m_s", fmt(opt.speed_m_s)},
      {"Omega_rad_s", fmt(r.Omega_rad_s)},
      {"contact", contact_text},
      {"n_modes", std::to_string(opt.frf.modes)},
      {"samples", std::to_string(g.samples)},
      {"dt_s", fmt(g.dt_s)},
      {"f_max_hz", fmt(g.f_max_hz)},
      {"df_hz", fmt(g.df_hz)}};
  const nlohmann::json prov = provenance_json(common, settings);
  const std::string history = vm["history"].as<std::string>();
  CleatRun run = quarter_car_run(r, validity);
  run.tire = common.preset_name;
  run.road = road.description();
  run.contact = contact_text;
  run.speed_m_s = opt.speed_m_s;
  run.load_N = load;
  run.provenance = prov;
  write_cleat_files(run, history, vm.count("spectra") ? vm["spectra"].as<std::string>() : "",
                    vm.count("plot") ? vm["plot"].as<std::string>() : "");
  const Peak fr = peak_of(r.t_s, r.Fz_road_N);
  const Peak fs = peak_of(r.t_s, r.Fz_suspension_N);
  const Peak fx = peak_of(r.t_s, r.Fx_N);
  const Peak za = peak_of(r.t_s, r.z_axle_m);
  const Peak zb = peak_of(r.t_s, r.z_body_m);
  std::vector<Row> rows = {
      {"largest road force on the tire F_z [N]", "Fz_road_max_N", fr.max},
      {"  at t [s]", "Fz_road_max_t_s", fr.t_max},
      {"smallest road force on the tire F_z [N]", "Fz_road_min_N", fr.min},
      {"  at t [s]", "Fz_road_min_t_s", fr.t_min},
      {"largest suspension force on the body [N]", "Fz_suspension_max_N", fs.max},
      {"smallest suspension force on the body [N]", "Fz_suspension_min_N", fs.min},
      {"largest F_x on the link [N]", "Fx_max_N", fx.max},
      {"smallest F_x on the link [N]", "Fx_min_N", fx.min},
      {"largest axle displacement [m]", "z_axle_max_m", za.max},
      {"smallest axle displacement [m]", "z_axle_min_m", za.min},
      {"largest body displacement [m]", "z_body_max_m", zb.max},
      {"smallest body displacement [m]", "z_body_min_m", zb.min},
      {"wheel speed Omega [rad/s]", "Omega_rad_s", r.Omega_rad_s},
      {"wheel speed Omega [Hz]", "Omega_hz", r.Omega_rad_s / kTwoPi},
      {"highest frequency f_max [Hz]", "f_max_hz", g.f_max_hz},
      {"highest frequency f_max [rad/s]", "omega_max_rad_s", kTwoPi * g.f_max_hz},
      {"resolution df [Hz]", "df_hz", g.df_hz},
      {"resolution d omega [rad/s]", "domega_rad_s", kTwoPi * g.df_hz},
      {"samples N", "samples", static_cast<double>(g.samples)},
      {"sampling interval dt [s]", "dt_s", g.dt_s},
      {"record length [s]", "duration_s", g.duration_s},
      {"road reaches the contact point at t [s]", "t_arrival_s", g.t_arrival_s},
      {"road has passed the contact point at t [s]", "t_passed_s", g.t_passed_s},
      {"response in the last tenth / peak [-]", "settle_residual", g.settle_residual},
  };
  add_validity_rows(rows, validity);
  if (vm.count("psd"))
    add_quarter_car_psd(vm, common, opt, car, iso, road_psd, settings, load, rows);
  if (g.settle_residual > opt.settle_tolerance) {
    std::cerr << "ringtire cleat: warning: the record of " << g.samples
              << " samples does not end at rest (last tenth / peak = " << fmt(g.settle_residual)
              << " > " << fmt(opt.settle_tolerance)
              << "): the response is periodic, wrapped over the record\n";
  }
  warn_validity(validity, kListedIntervals);
  write_summary(common, rows, validity, history, prov,
                "cleat test, " + contact_text + ", preset " + common.preset_name + ", " +
                    road.description() + ", v = " + fmt(opt.speed_m_s) +
                    " m/s; time histories in " + history);
  return 0;
}

/// --road-psd FILE: the user's G_d(n) and a realisation over the file's band.
RoadProfile user_psd_road(const po::variables_map& vm, std::optional<IsoRoadSpec>& iso,
                          std::optional<RoadPsd>& road_psd) {
  if (vm.count("iso-class")) throw InputError("--road-psd and --iso-class exclude each other");
  const std::string path = vm["road-psd"].as<std::string>();
  road_psd = RoadPsd::from_csv_text(read_text_file(path, "--road-psd"), path);
  iso.emplace();
  iso->n_min_cycles_per_m = road_psd->n_first_cycles_per_m();
  iso->n_max_cycles_per_m = road_psd->n_last_cycles_per_m();
  iso->length_m = vm["road-length"].as<double>();
  iso->spacing_m = vm["road-spacing"].as<double>();
  iso->seed = vm["seed"].as<unsigned long long>();
  try {
    iso->validate_band();
  } catch (const InputError& e) {
    throw InputError("--road-psd " + path +
                     " (its band) / --road-length / --road-spacing: " + e.what());
  }
  const double taper =
      vm.count("taper") ? vm["taper"].as<double>() : std::min(1.0, 0.1 * iso->length_m);
  return random_road_profile(*iso, *road_psd, taper);
}

/// --speeds: the PSD route of the random road at each speed (point contact, modal, fixed axle),
/// one row per speed, printed in --format and written to --speed-table.
int run_speed_range(const po::variables_map& vm, const CommonOptions& common,
                    const CleatOptions& opt, const std::optional<IsoRoadSpec>& iso,
                    const std::optional<RoadPsd>& road_psd) {
  if (!iso || !road_psd)
    throw InputError("--speeds needs a random road (--iso-class or --road-psd)");
  if (vm["case"].as<int>() != 2 || vm["contact"].as<std::string>() != "point" ||
      vm["solver"].as<std::string>() != "modal") {
    throw InputError("--speeds is for --case 2 --contact point --solver modal only");
  }
  const std::vector<double> speeds = parse_speed_range(vm["speeds"].as<std::string>(), 100.0);
  const double load = vm["load"].as<double>();
  if (!(load > 0.0) || !(load <= kMaxContactLoad_N)) {
    throw InputError("--load = " + fmt(load) + " N is out of range: allowed (0, " +
                     fmt(kMaxContactLoad_N) + "] N");
  }
  std::vector<sweeps::SpeedPsd> rows;
  try {
    rows = sweeps::road_force_psd_over_speeds(common.params, opt, *iso, *road_psd, speeds, 200);
  } catch (const InputError& e) {
    throw InputError(std::string("--speeds / --rolling-radius: ") + e.what());
  }
  ResultTable t;
  t.columns = {{"v_m_s"},    {"Omega_rad_s"}, {"Omega_hz"},           {"road_rms_m"},
               {"Fz_rms_N"}, {"Fx_rms_N"},    {"Fz_3sigma_per_load"}, {"contact_loss"}};
  int lost = 0;
  bool finite = true;
  for (const sweeps::SpeedPsd& r : rows) {
    const bool loss = psd_contact_loss(r.psd, load);
    lost += loss ? 1 : 0;
    finite = finite && r.psd.finite;
    t.add_row({r.speed_m_s, r.Omega_rad_s, r.Omega_rad_s / kTwoPi, r.psd.road_rms_m, r.psd.Fz_rms_N,
               r.psd.Fx_rms_N, kContactLossSigmas * r.psd.Fz_rms_N / load,
               static_cast<double>(loss)});
  }
  if (!finite) {
    std::cerr << "ringtire cleat: a Case II function is not finite on the PSD grid of a speed (an "
                 "undamped resonance on a grid point): give --damping > 0\n";
    return 1;
  }
  const nlohmann::json prov = provenance_json(
      common, {{"road", road_psd->description() + ", " + fmt(iso->n_min_cycles_per_m) + " .. " +
                            fmt(iso->n_max_cycles_per_m) + " cycles/m"},
               {"speeds_m_s", vm["speeds"].as<std::string>()},
               {"contact", "point (Case II, fixed axle, modal n-series)"},
               {"n_modes", std::to_string(opt.frf.modes)},
               {"points_per_decade", "200"},
               {"static_load_N", fmt(load)}});
  if (vm.count("speed-table")) {
    OutputFile f(vm["speed-table"].as<std::string>(), "--speed-table");
    write_csv(f.stream(), t, prov);
    f.commit();
  }
  OutputFile out(common.output);
  if (common.format == Format::json) {
    out.stream() << nlohmann::json{{"provenance", prov}, {"speeds", output::rows_json(t)}}.dump(2)
                 << "\n";
  } else if (common.format == Format::csv) {
    write_csv(out.stream(), t, prov);
  } else {
    output::write_text(out.stream(), t,
                       "PSD route, point (Case II, fixed axle, modal n-series), preset " +
                           common.preset_name + ", " + road_psd->description() + ", " +
                           std::to_string(rows.size()) + " speeds, static load " + fmt(load) +
                           " N");
  }
  out.commit();
  if (lost > 0) {
    std::cerr << "ringtire cleat: warning: at " << lost << " of " << rows.size()
              << " speeds 3 x the RMS F_z of the PSD route exceeds the static load " << fmt(load)
              << " N (contact_loss = 1): the wheel would lose contact (3 sigma), the linear model "
                 "does not hold there\n";
  }
  return 0;
}

int run_cleat(const std::vector<std::string>& args) {
  po::options_description desc("options");
  add_common_options(desc);
  add_pressure_term_option(desc);
  const CleatSpec dc;
  const CleatOptions doo;
  // clang-format off
  desc.add_options()
      ("shape", po::value<std::string>()->default_value("rectangular"),
       "cleat shape: rectangular, trapezoidal, half-cosine")
      ("height", po::value<double>()->default_value(dc.height_m), "cleat height h [m], (0, 0.5]")
      ("length", po::value<double>()->default_value(dc.length_m),
       "cleat (base) length L [m], (0, 100]")
      ("edge-radius", po::value<double>()->default_value(dc.edge_radius_m),
       "corner radius of the rectangular cleat [m], [0, min(h, L/2)]")
      ("ramp", po::value<double>()->default_value(dc.ramp_m),
       "ramp length of the trapezoidal cleat [m], (0, L/2]")
      ("profile", po::value<std::string>(),
       "road profile file of 'x_m,z_m' lines (z upward) instead of a cleat")
      ("iso-class", po::value<std::string>(),
       "an ISO 8608 road of class A..H (a random realisation) instead of a cleat")
      ("road-psd", po::value<std::string>(),
       "a random road of the spatial displacement PSD in this file instead of a cleat: lines "
       "'n_cycles_per_m,Gd_m3' (one-sided G_d(n), ISO 8608 units; n > 0 increasing, G_d >= 0, "
       "at least 2), log-log in between, 0 outside the file's band, which is the road's band")
      ("road-length", po::value<double>()->default_value(IsoRoadSpec{}.length_m),
       "--iso-class / --road-psd: length of the road [m], (0, 1e5]")
      ("road-spacing", po::value<double>()->default_value(IsoRoadSpec{}.spacing_m),
       "--iso-class / --road-psd: sample spacing [m], below 1 / (2 n_max)")
      ("seed", po::value<unsigned long long>()->default_value(IsoRoadSpec{}.seed),
       "--iso-class / --road-psd: seed of the random phases [-]")
      ("taper", po::value<double>(),
       "cosine taper of the profile file or ISO road at both ends [m], [0, half its length] "
       "(default 0 for a file; for an ISO road 1 m, at most a tenth of its length)")
      ("speed", po::value<double>()->default_value(doo.speed_m_s),
       "drum (road) speed v [m/s], (0, 100]; Omega = v / R_eff")
      ("rolling-radius", po::value<double>()->default_value(0.0),
       "effective rolling radius R_eff [m], (0, 5]; 0: the ring radius R")
      ("f-max", po::value<double>()->default_value(0.0),
       "highest frequency of the record [Hz]; 0: max(--f-resonance, 8 v / shortest feature)")
      ("f-resonance", po::value<double>()->default_value(doo.f_resonance_hz),
       "highest resonance the default f_max covers [Hz]")
      ("max-samples", po::value<int>()->default_value(doo.max_samples),
       "cap of the record [samples], 1024..16777216: the record doubles until it ends at rest or "
       "has at least this many samples; then it is kept and a warning gives its residual (the "
       "road force of a sharp cleat through the patch settles slowly: cap it here, or use a "
       "smooth profile)")
      ("case", po::value<int>()->default_value(2),
       "2: the fixed axle (Case II, Eqs. 7.17-7.19); 3: the quarter car, the axle free "
       "vertically under a sprung mass (Case III, Eqs. 7.13-7.22, the suspension an impedance "
       "at the wheel centre), point contact or the patch")
      ("sprung-mass", po::value<double>()->default_value(QuarterCar{}.sprung_mass_kg),
       "--case 3: sprung (body) mass m_b [kg], (0, 1e6]")
      ("suspension-stiffness", po::value<double>()->default_value(QuarterCar{}.stiffness_N_per_m),
       "--case 3: suspension spring k_s [N/m], (0, 1e13]")
      ("suspension-damping", po::value<double>()->default_value(QuarterCar{}.damping_N_s_per_m),
       "--case 3: suspension damper c_s [N s/m], [0, 1e9]")
      ("contact", po::value<std::string>()->default_value("point"),
       "point (the thesis's point contact, Eqs. 7.17-7.19) or patch (enveloping: tread springs "
       "on the cells of the static patch of --load, one cell per --grid point, each with its own "
       "road height and delay; the cost grows with the cells and f_max)")
      ("solver", po::value<std::string>()->default_value("modal"),
       "modal (n-series, in-extensible ring; with --contact patch the T(phi, phi0) of Eq. 6.10 "
       "between the cells, a dense solve per frequency, at most 500 cells) or direct (finite "
       "differences, extensible ring, relative damping; with --contact patch one sparse "
       "factorization per frequency)")
      ("load", po::value<double>()->default_value(3000.0),
       "static vertical wheel load [N], (0, 1e7]: with its static deflection (Ch. 5) it sets the "
       "validity flags (loss of contact, road above the deflection) and, with --contact patch, "
       "the patch")
      ("grid", po::value<int>()->default_value(360),
       "--solver direct / --contact patch: grid points M around the ring [-], 16..2000000 (the "
       "patch's cells: the points within it)")
      ("modes", po::value<int>()->default_value(doo.frf.modes), "orders n = 0..N of the n-series")
      ("damping", po::value<double>(), "damping coefficient lambda [-] (default: the preset's)")
      ("history", po::value<std::string>()->default_value("cleat.csv"),
       "CSV of the time histories (t_s, road_m, Fz_N, Fx_N, dOmega_rad_s, valid: 1 where the "
       "linear model holds, 0 where not); FILE.h5 / .hdf5: one HDF5 file with the histories, "
       "the spectra, the record's grid, the validity intervals and the inputs")
      ("plot", po::value<std::string>(),
       "figure of the time histories, FILE.png or FILE.svg: road height [mm], the forces [N] "
       "and the angular speed change [rad/s] (--case 3: the forces and displacements) against "
       "time [s], the intervals not valid shaded")
      ("psd", po::value<std::string>(),
       "--iso-class / --road-psd: CSV of the PSD route, S_F(f) = |H_beta|^2 G_d(f/v) / v (f_hz, "
       "omega_rad_s, road_m2_per_hz, Fz_N2_per_hz, Fx_N2_per_hz); with --case 3 the quarter "
       "car's channels (road and suspension force, F_x, axle, body, deflection change); the RMS "
       "are printed")
      ("speeds", po::value<std::string>(),
       "--iso-class: the PSD route at each speed FROM:TO:COUNT[:lin|log] [m/s] instead of the "
       "time route at --speed: a table of v, Omega, the RMS of road, F_z, F_x and the 3-sigma "
       "contact loss per speed")
      ("speed-table", po::value<std::string>(), "--speeds: CSV file of that table")
      ("bands", po::value<std::string>(),
       "--iso-class / --road-psd, --case 2: CSV of the 1/3-octave band RMS of the PSD route")
      ("spectra", po::value<std::string>(),
       "CSV of the amplitude spectra |FFT| dt (f_hz, omega_rad_s, road_m_s, Fz_N_s, Fx_N_s; "
       "--case 3: road_m_s, Fz_road_N_s, Fz_suspension_N_s, Fx_N_s, z_axle_m_s, z_body_m_s)");
  // clang-format on
  po::variables_map vm;
  if (!parse_command_line(
          args, desc, vm, "usage: ringtire cleat [options]",
          "Cleat test (Gong 1993, Section 7.3.2): the tire rolls at the drum speed v over a cleat\n"
          "or a road profile with its axle fixed (Case II of Table 7.1, point contact). The road\n"
          "height z under the contact point G is the input W = -z (W outward at G). F_z, F_x are\n"
          "the forces of the tire on the axle, minus the reactions H_beta1 W, H_beta2 W of\n"
          "Eqs. (7.17)/(7.18) (F_z > 0: the wheel load rises), dOmega the change of the wheel's\n"
          "angular speed j omega H_beta3 W (Eq. 7.19), by the FFT of a record that starts and\n"
          "ends at rest. Dynamic parts only: the static load is not included. Where the\n"
          "total wheel load --load + F_z would be below zero (loss of contact) or the tire's\n"
          "deflection changes by more than its static deflection at --load (the road height on\n"
          "the fixed axle, road less axle on the quarter car), the samples are marked not "
          "valid.\n")) {
    return 0;
  }
  CommonOptions common = read_common_options(vm);
  check_cleat_outputs(vm["history"].as<std::string>(),
                      vm.count("spectra") ? vm["spectra"].as<std::string>() : "",
                      vm.count("plot") ? vm["plot"].as<std::string>() : "");
  if (vm.count("damping")) set_param(common.params, "lambda", vm["damping"].as<double>());
  CleatOptions opt;
  opt.speed_m_s = vm["speed"].as<double>();
  opt.rolling_radius_m = vm["rolling-radius"].as<double>();
  opt.f_max_hz = vm["f-max"].as<double>();
  opt.f_resonance_hz = vm["f-resonance"].as<double>();
  opt.max_samples = vm["max-samples"].as<int>();
  opt.frf.modes = vm["modes"].as<int>();
  opt.frf.pressure = read_pressure_term(vm);
  std::optional<IsoRoadSpec> iso;
  std::optional<RoadPsd> road_psd;
  auto road = [&] {
    if (vm.count("road-psd")) return user_psd_road(vm, iso, road_psd);
    if (vm.count("iso-class")) {
      iso.emplace();
      const std::string cls = vm["iso-class"].as<std::string>();
      iso->road_class = cls.size() == 1 ? cls[0] : '?';
      iso->length_m = vm["road-length"].as<double>();
      iso->spacing_m = vm["road-spacing"].as<double>();
      iso->seed = vm["seed"].as<unsigned long long>();
      iso->validate();
      road_psd = RoadPsd::iso8608(iso->road_class);
      const double taper =
          vm.count("taper") ? vm["taper"].as<double>() : std::min(1.0, 0.1 * iso->length_m);
      return iso8608_profile(*iso, taper);
    }
    const double taper = vm.count("taper") ? vm["taper"].as<double>() : 0.0;
    if (vm.count("profile")) {
      const std::string path = vm["profile"].as<std::string>();
      return RoadProfile::from_csv_text(read_text_file(path, "--profile"), path, taper);
    }
    CleatSpec c;
    c.shape = parse_cleat_shape(vm["shape"].as<std::string>());
    c.height_m = vm["height"].as<double>();
    c.length_m = vm["length"].as<double>();
    c.edge_radius_m = vm["edge-radius"].as<double>();
    c.ramp_m = vm["ramp"].as<double>();
    return RoadProfile::cleat(c);
  }();
  try {
    opt.validate(common.params);
  } catch (const InputError& e) {
    throw InputError(
        std::string("--speed / --rolling-radius / --f-max / --f-resonance / --max-samples: ") +
        e.what());
  }

  const int case_number = vm["case"].as<int>();
  if (case_number != 2 && case_number != 3) {
    throw InputError("--case = " + std::to_string(case_number) +
                     " is not a boundary condition: valid are 2 (fixed axle), 3 (quarter car)");
  }
  const std::string contact = vm["contact"].as<std::string>();
  const std::string solver = vm["solver"].as<std::string>();
  if (contact != "point" && contact != "patch") {
    throw InputError("--contact '" + contact + "' is not a contact model: valid are point, patch");
  }
  if (solver != "modal" && solver != "direct") {
    throw InputError("--solver '" + solver + "' is not a solver: valid are modal, direct");
  }
  DirectOptions direct;
  direct.grid = vm["grid"].as<int>();
  direct.damping = relative_damping(common.params);
  direct.pressure = opt.frf.pressure;
  direct.validate();
  if (vm.count("speeds")) return run_speed_range(vm, common, opt, iso, road_psd);
  if (case_number == 3) {
    if (vm.count("bands")) throw InputError("--bands is for --case 2 only");
    if (vm.count("psd") && (solver != "modal" || contact != "point")) {
      throw InputError("--case 3 --psd takes --solver modal and --contact point only");
    }
    std::optional<ContactPatch> patch;
    if (contact == "patch") {
      patch = contact_patch_from_load(common.params, opt.Omega_rad_s(common.params),
                                      vm["load"].as<double>());
    }
    return run_quarter_car(vm, common, opt, road, solver == "direct", direct, patch, iso, road_psd);
  }
  std::string contact_text = "point (Case II, fixed axle, modal n-series)";
  CleatResponse r;
  if (contact == "patch") {
    const double load = vm["load"].as<double>();
    const ContactPatch patch =
        contact_patch_from_load(common.params, opt.Omega_rad_s(common.params), load);
    contact_text = "patch of " + fmt(load) + " N, [" + fmt(patch.phi_f_rad) + ", " +
                   fmt(patch.phi_r_rad) + "] rad (Case II, fixed axle, " +
                   (solver == "direct" ? "direct solver" : "modal n-series") + ", grid " +
                   std::to_string(direct.grid) + ")";
    r = solver == "direct"
            ? cleat_patch_contact(common.params, road, opt, direct, patch)
            : cleat_patch_contact_modal(common.params, road, opt, patch, direct.grid);
  } else if (solver == "direct") {
    contact_text =
        "point (Case II, fixed axle, direct solver, grid " + std::to_string(direct.grid) + ")";
    r = cleat_point_contact_direct(common.params, road, opt, direct);
  } else {
    r = cleat_point_contact(common.params, road, opt);
  }
  if (!r.finite) {
    std::cerr << "ringtire cleat: a Case II function is not finite on the frequency grid (an "
                 "undamped resonance on a grid point): give --damping > 0 or another --f-max\n";
    return 1;
  }
  const CleatGrid& g = r.grid;
  // validity about the static contact of --load (Ch. 5, Eqs. 5.13-5.18: its deflection)
  const double load = vm["load"].as<double>();
  const double d0 = static_deflection_m(common.params, r.Omega_rad_s, load);
  const CleatValidity validity = cleat_validity(r, load, d0);
  const std::vector<std::pair<std::string, std::string>> settings = {
      {"road", road.description()},
      {"speed_m_s", fmt(opt.speed_m_s)},
      {"Omega_rad_s", fmt(r.Omega_rad_s)},
      {"contact", contact_text},
      {"n_modes", std::to_string(opt.frf.modes)},
      {"samples", std::to_string(g.samples)},
      {"dt_s", fmt(g.dt_s)},
      {"f_max_hz", fmt(g.f_max_hz)},
      {"df_hz", fmt(g.df_hz)}};
  const nlohmann::json prov = provenance_json(common, settings);

  CleatRun run = case2_run(r, validity);
  run.tire = common.preset_name;
  run.road = road.description();
  run.contact = contact_text;
  run.speed_m_s = opt.speed_m_s;
  run.load_N = load;
  run.provenance = prov;
  write_cleat_files(run, vm["history"].as<std::string>(),
                    vm.count("spectra") ? vm["spectra"].as<std::string>() : "",
                    vm.count("plot") ? vm["plot"].as<std::string>() : "");

  // the PSD route of a random road (point contact, modal)
  std::optional<RoadForcePsd> psd;
  if (vm.count("psd") || vm.count("bands")) {
    if (!iso || !road_psd) {
      throw InputError("--psd / --bands need a random road (--iso-class or --road-psd)");
    }
    psd = random_road_force_psd(common.params, opt, *iso, *road_psd, 200);
    std::vector<std::pair<std::string, std::string>> psd_settings = settings;
    psd_settings.emplace_back("validity",
                              psd_contact_loss(*psd, load)
                                  ? "3 x RMS F_z = " + fmt(kContactLossSigmas * psd->Fz_rms_N) +
                                        " N exceeds the static load " + fmt(load) +
                                        " N: loss of contact, the linear model does not hold"
                                  : "3 x RMS F_z = " + fmt(kContactLossSigmas * psd->Fz_rms_N) +
                                        " N is below the static load " + fmt(load) + " N");
    const nlohmann::json psd_prov = provenance_json(common, psd_settings);
    if (vm.count("psd")) {
      ResultTable t;
      t.columns = {
          {"f_hz"}, {"omega_rad_s"}, {"road_m2_per_hz"}, {"Fz_N2_per_hz"}, {"Fx_N2_per_hz"}};
      for (std::size_t k = 0; k < psd->f_hz.size(); ++k) {
        t.add_row({psd->f_hz[k], kTwoPi * psd->f_hz[k], psd->road_m2_per_hz[k],
                   psd->Fz_N2_per_hz[k], psd->Fx_N2_per_hz[k]});
      }
      OutputFile f(vm["psd"].as<std::string>(), "--psd");
      write_csv(f.stream(), t, psd_prov);
      f.commit();
    }
    if (vm.count("bands")) {
      ResultTable t;
      t.columns = {{"f_center_hz"}, {"f_lo_hz"},  {"f_hi_hz"},
                   {"road_rms_m"},  {"Fz_rms_N"}, {"Fx_rms_N"}};
      for (const BandRms& b : third_octave_rms(*psd)) {
        t.add_row({b.f_center_hz, b.f_lo_hz, b.f_hi_hz, b.road_rms_m, b.Fz_rms_N, b.Fx_rms_N});
      }
      OutputFile f(vm["bands"].as<std::string>(), "--bands");
      write_csv(f.stream(), t, psd_prov);
      f.commit();
    }
  }
  const Peak fz = peak_of(r.t_s, r.Fz_N);
  const Peak fx = peak_of(r.t_s, r.Fx_N);
  const Peak om = peak_of(r.t_s, r.dOmega_rad_s);

  std::vector<Row> rows = {
      {"largest F_z [N]", "Fz_max_N", fz.max},
      {"  at t [s]", "Fz_max_t_s", fz.t_max},
      {"smallest F_z [N]", "Fz_min_N", fz.min},
      {"  at t [s]", "Fz_min_t_s", fz.t_min},
      {"largest F_x [N]", "Fx_max_N", fx.max},
      {"  at t [s]", "Fx_max_t_s", fx.t_max},
      {"smallest F_x [N]", "Fx_min_N", fx.min},
      {"  at t [s]", "Fx_min_t_s", fx.t_min},
      {"largest angular speed change [rad/s]", "dOmega_max_rad_s", om.max},
      {"smallest angular speed change [rad/s]", "dOmega_min_rad_s", om.min},
      {"wheel speed Omega [rad/s]", "Omega_rad_s", r.Omega_rad_s},
      {"wheel speed Omega [Hz]", "Omega_hz", r.Omega_rad_s / kTwoPi},
      {"highest frequency f_max [Hz]", "f_max_hz", g.f_max_hz},
      {"highest frequency f_max [rad/s]", "omega_max_rad_s", kTwoPi * g.f_max_hz},
      {"resolution df [Hz]", "df_hz", g.df_hz},
      {"resolution d omega [rad/s]", "domega_rad_s", kTwoPi * g.df_hz},
      {"samples N", "samples", static_cast<double>(g.samples)},
      {"sampling interval dt [s]", "dt_s", g.dt_s},
      {"record length [s]", "duration_s", g.duration_s},
      {"road reaches the contact point at t [s]", "t_arrival_s", g.t_arrival_s},
      {"road has passed the contact point at t [s]", "t_passed_s", g.t_passed_s},
      {"response in the last tenth / peak [-]", "settle_residual", g.settle_residual},
  };
  add_validity_rows(rows, validity);
  if (psd) {
    rows.push_back({"RMS road height, PSD route [m]", "road_rms_m", psd->road_rms_m});
    rows.push_back({"RMS F_z, PSD route [N]", "Fz_rms_N", psd->Fz_rms_N});
    rows.push_back({"RMS F_x, PSD route [N]", "Fx_rms_N", psd->Fx_rms_N});
    rows.push_back({"3 x RMS F_z / static load [-]", "Fz_3sigma_per_load",
                    kContactLossSigmas * psd->Fz_rms_N / load});
    if (psd_contact_loss(*psd, load)) {
      std::cerr << "ringtire cleat: warning: 3 x the RMS F_z of the PSD route, "
                << fmt(kContactLossSigmas * psd->Fz_rms_N) << " N, exceeds the static load "
                << fmt(load)
                << " N: the wheel would lose contact (3 sigma), the linear model does not hold\n";
    }
  }
  warn_validity(validity, kListedIntervals);
  if (g.settle_residual > opt.settle_tolerance) {
    std::cerr << "ringtire cleat: warning: the record of " << g.samples
              << " samples does not end at rest (last tenth / peak = " << fmt(g.settle_residual)
              << " > " << fmt(opt.settle_tolerance)
              << "): the response is periodic, wrapped over the record\n";
  }
  write_summary(common, rows, validity, vm["history"].as<std::string>(), prov,
                "cleat test, " + contact_text + ", preset " + common.preset_name + ", " +
                    road.description() + ", v = " + fmt(opt.speed_m_s) +
                    " m/s; time histories in " + vm["history"].as<std::string>());
  return 0;
}

const CommandRegistrar reg{
    {"cleat", "axle forces of a cleat or road profile on a fixed axle (Case II, Sec. 7.3.2)",
     &run_cleat}};

}  // namespace
}  // namespace ringtire::cli
