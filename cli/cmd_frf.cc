// `ringtire frf`: transfer functions of the free tire-wheel system (Ch. 6) and of the constrained
// Cases I/II/III (Ch. 7) over a frequency grid.
//
//   ringtire frf                                        H11 ... H55 at the contact point, 1-500 Hz
//   ringtire frf --speed 100 --functions H22,Ha1,Hg1 --format csv
//   ringtire frf --points 0,-90 --functions T22,T21 --freq 10:300:200:lin
//   ringtire frf --ring extensible --set EA=6e5 --functions H22 --quantity mobility
//   ringtire frf --solver direct --grid 720 --functions H22,Hb1 --freq 10:200:20   (cross-check)
//   ringtire frf --solver direct --contact-patch auto --deflection 0.02           (finite patch)
//   ringtire frf --functions Hb1,Hb2 --format uff58 --output hb.uff      (Universal File 58)
//   ringtire frf --freq 10:200:191:lin --format uff58 --uff-binary --output h.uff   (58b)
#include <algorithm>
#include <array>
#include <cmath>
#include <ctime>
#include <iostream>
#include <memory>
#include <numbers>
#include <omp.h>
#include <optional>
#include <sstream>

#include "cli/command.h"
#include "cli/common.h"
#include "cli/parsers.h"
#include <ringtire/frf_functions.h>
#include <ringtire/direct.h>
#include <ringtire/transfer.h>
#include <ringtire/sweep/memory.h>
#include <ringtire/sweep/output.h>
#include <ringtire/sweep/spec.h>
#include <ringtire/uff58.h>
#include "ringtire/version.h"

namespace ringtire::cli {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

using Grid = FrequencyGrid;

std::string text(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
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

/// Name, unit and meaning of one output function, for the headers and the JSON output.
struct FnMeta {
  std::string name, unit, meaning;
};

/// How the functions of a run are written as UFF 58 records (--format uff58).
struct UffChoice {
  bool binary = false;  ///< --uff-binary: dataset 58b
  Quantity quantity = Quantity::receptance;
  bool at_contact_point = true;  ///< T(phi, phi0) at G (phi = phi0 = -90 deg)
};

/// The text cut to the 80 columns of a UFF ID line.
std::string id_line(std::string s) {
  if (s.size() > 80) s.resize(80);
  return s;
}

/// One dataset 58 per function: abscissa f [Hz] (even when the grid is linear), the complex
/// values, nodes/directions/units of describe_function, provenance in ID lines 2-5.
void write_uff58(std::ostream& os, const ResultTable& table, const std::vector<FnMeta>& metas,
                 const nlohmann::json& prov, const UffChoice& uff) {
  std::vector<double> f_hz;
  for (const auto& row : table.rows) f_hz.push_back(std::get<double>(row[0]));
  const bool even = uff::is_even_grid(f_hz);
  // ID lines 4 and 5: the parameter set, word by word (6 significant digits)
  std::vector<std::string> words{"preset", prov.value("preset", "")};
  if (!prov.value("params_file", "").empty()) {
    words.emplace_back("params");
    words.push_back(prov.value("params_file", ""));
  }
  for (const auto& info : param_table()) {
    words.push_back(std::string(info.key) + "=" +
                    output::number_text(prov["parameters"][info.key].get<double>(), 6));
  }
  std::array<std::string, 2> params;
  std::size_t line = 0;
  for (const auto& w : words) {
    if (line == 0 && params[0].size() + 1 + w.size() > 80) line = 1;
    params[line] += (params[line].empty() ? "" : " ") + w;
  }
  // ID line 3: the model settings, the ones that change the values first
  std::string settings;
  for (const char* k : {"solver", "speed_rad_s", "phi_deg", "phi0_deg", "ring", "modes", "grid",
                        "tail", "damping_model", "ring_damping", "pressure_term", "truncation"}) {
    const bool point = std::string_view(k).starts_with("phi");
    if (point && uff.at_contact_point) continue;  // T(phi, phi0) off G: the points' angles [deg]
    if (prov["settings"].contains(k)) {
      settings += (settings.empty() ? "" : " ") + std::string(k) + "=" +
                  prov["settings"][k].get<std::string>();
    }
  }
  const std::string created = sweeps::iso_time_utc(static_cast<std::int64_t>(std::time(nullptr)));
  for (std::size_t i = 0; i < metas.size(); ++i) {
    const FunctionInfo* f = find_function(metas[i].name);
    uff::Record58 r;
    uff::describe_function(r, *f, uff.quantity, uff.at_contact_point);
    r.function_id = static_cast<int>(i + 1);
    r.id = {id_line(metas[i].name + ": " + metas[i].meaning),
            id_line(std::string("ringtire ") + kVersion + " (" + kGitCommit + ") " +
                    to_string(uff.quantity) + " [" + metas[i].unit + "] " + created),
            id_line(settings), id_line(params[0]), id_line(params[1])};
    r.even = even;
    r.abscissa_min = f_hz.front();
    r.abscissa_increment =
        f_hz.size() > 1 ? (f_hz.back() - f_hz.front()) / static_cast<double>(f_hz.size() - 1) : 0.0;
    if (!even) r.x = f_hz;
    for (const auto& row : table.rows) {
      r.y.emplace_back(std::get<double>(row[2 + 2 * i]), std::get<double>(row[3 + 2 * i]));
    }
    uff::write_record(os, r, uff.binary ? uff::Encoding::binary : uff::Encoding::ascii);
  }
}

void write_frf_output(const CommonOptions& common, const ResultTable& table,
                      const std::vector<FnMeta>& metas, const nlohmann::json& prov,
                      std::size_t singular, const std::string& title_head, const UffChoice& uff) {
  OutputFile out(common.output);
  std::ostream& os = out.stream();
  if (common.format == Format::uff58) {
    write_uff58(os, table, metas, prov, uff);
  } else if (common.format == Format::csv) {
    write_csv(os, table, prov);
  } else if (common.format == Format::json) {
    nlohmann::json fj = nlohmann::json::array();
    for (const auto& m : metas) {
      fj.push_back({{"name", m.name},
                    {"unit", m.unit},
                    {"meaning", m.meaning},
                    {"columns", {m.name + "_re", m.name + "_im"}}});
    }
    nlohmann::json j{{"provenance", prov},
                     {"units", {{"f_hz", "Hz"}, {"omega_rad_s", "rad/s"}}},
                     {"functions", fj},
                     {"singular_points", singular},
                     {"rows", output::rows_json(table)}};
    os << j.dump(2) << "\n";
  } else {
    std::string title = title_head + "\nunits:";
    for (const auto& m : metas) title += " " + m.name + " " + m.unit + ";";
    output::write_text(os, table, title);
  }
  out.commit();
  if (singular > 0) {
    std::cerr << "ringtire frf: " << singular
              << " frequency point(s) are singular (an undamped pole on the grid); their values "
                 "are not finite\n";
  }
}

ResultTable frf_table_header(const std::vector<FnMeta>& metas) {
  ResultTable table;
  table.columns.push_back({"f_hz", 4});
  table.columns.push_back({"omega_rad_s", 3});
  for (const auto& m : metas) {
    table.columns.push_back({m.name + "_re", -1});
    table.columns.push_back({m.name + "_im", -1});
  }
  return table;
}

// ---- the direct solver (solver/include/ringtire/direct.h): an independent check of the modal sums -----------------

/// `ringtire frf` spells the finite-patch functions (solver/include/ringtire/direct.h)
/// patch_NAME, the free axle's Theta_r as patch_Theta.
std::string cli_patch_name(const PatchFnInfo& f) {
  return f.fn == PatchFn::Theta_r ? std::string("patch_Theta") : "patch_" + std::string(f.name);
}

const PatchFnInfo* find_cli_patch_function(const std::string& name) {
  for (const auto& f : patch_functions()) {
    if (cli_patch_name(f) == name) return &f;
  }
  return nullptr;
}

std::size_t table_from_sweep(const sweeps::SweepResult& result, const Grid& grid,
                             const std::vector<std::string>& datasets, ResultTable& table);

/// The one-point spec of the direct solver for one tire: the local dashpots of the tire's lambda
/// and the ring's time constant beta, speed, pressure term and frequency grid of the command.
sweeps::SweepSpec direct_spec(const CommonOptions& common, const DirectOptions& dopt,
                              const Grid& grid, const std::string& freq_unit) {
  sweeps::SweepSpec spec = one_point_spec(common, "ringtire frf --solver direct");
  spec.model.ring = RingType::extensible;
  spec.model.pressure = dopt.pressure;
  spec.model.damping = to_string(DampingModel::local);  // lambda = 0 without it: undamped
  spec.model.ring_damping_s = dopt.damping.beta;
  spec.model.Omega_rad_s = dopt.Omega_rad_s;
  spec.frequency_unit = freq_unit == "hz" ? "Hz" : "rad/s";
  spec.frequencies_rad_s = grid.omega_rad_s;
  return spec;
}

/// Runs a direct spec in memory, its frequencies spread over the cores. Each thread holds a
/// factorization of its own, so a large grid (M > 20000, about 1 GB each) runs on one.
sweeps::SweepResult run_direct_spec(sweeps::SweepSpec& spec, int grid_points) {
  constexpr int kLargestGridPerThread = 20000;
  sweeps::finish_sweep_spec(spec);
  return sweeps::run_in_memory(spec,
                               grid_points > kLargestGridPerThread ? 1 : omp_get_max_threads());
}

/// The point-contact functions: a `ringtire sweep` frf quantity with solver = "direct".
sweeps::SweepResult direct_sweep(const CommonOptions& common, const DirectOptions& dopt,
                                 const Grid& grid, const std::string& freq_unit,
                                 const std::vector<const FunctionInfo*>& fns, Quantity quantity) {
  sweeps::SweepSpec spec = direct_spec(common, dopt, grid, freq_unit);
  std::vector<std::string> names;
  for (const auto* f : fns) names.emplace_back(f->name);
  sweeps::add_quantity(spec, "frf", "",
                       {{"solver", std::string("direct")},
                        {"grid", dopt.grid},
                        {"functions", names},
                        {"motion", to_string(quantity)}});
  return run_direct_spec(spec, dopt.grid);
}

/// The finite-patch functions: a frf_patch quantity named "patch" (datasets patch_Z, ...), the
/// patch given by its edges [deg] or by the deflection of the rolling contact [m].
sweeps::SweepResult patch_sweep(const CommonOptions& common, const DirectOptions& dopt,
                                const Grid& grid, const std::string& freq_unit,
                                const std::vector<const PatchFnInfo*>& fns, Quantity quantity,
                                const std::pair<std::string, std::string>& patch, bool tied) {
  sweeps::SweepSpec spec = direct_spec(common, dopt, grid, freq_unit);
  std::vector<std::string> names;
  for (const auto* f : fns) names.emplace_back(f->name);
  sweeps::add_quantity(spec, "frf_patch", "patch",
                       {{"grid", dopt.grid},
                        {patch.first, patch.second},
                        {"tangential_tread", std::string(tied ? "tied" : "free")},
                        {"functions", names},
                        {"motion", to_string(quantity)}});
  return run_direct_spec(spec, dopt.grid);
}

/// --solver direct: the options that do not apply, the ring, the damping model (local by
/// default) and the solver's options of the command.
std::pair<DirectOptions, DampingModel> read_direct_options(const po::variables_map& vm,
                                                           const CommonOptions& common) {
  for (const char* modal_only : {"modes", "tol", "no-tail", "points"}) {
    if (vm.count(modal_only)) {
      throw InputError(std::string("--") + modal_only + " applies to --solver modal only");
    }
  }
  if (!vm["ring"].defaulted() && vm["ring"].as<std::string>() != "extensible") {
    throw InputError("--solver direct discretizes the extensible ring (finite EA): use --ring "
                     "extensible or leave --ring out");
  }
  // The thesis's modal damping (Eq. 4.9) and the relative model (eta_n K'_n per order) are not
  // local in space; the direct solver has the local model (its dashpots in space), which is the
  // default for this solver.
  const DampingModel damping = vm["damping-model"].defaulted()
                                   ? DampingModel::local
                                   : parse_damping_model(vm["damping-model"].as<std::string>());
  if (damping != DampingModel::local && common.params.lambda > 0.0) {
    throw InputError(std::string("--solver direct has no model of the ") +
                     (damping == DampingModel::thesis ? "thesis damping (Eq. 4.9"
                                                      : "relative damping (eta_n K'_n per order") +
                     ", not local in space): use --damping-model local, or --damping 0");
  }
  DirectOptions dopt;
  dopt.grid = vm["grid"].as<int>();
  dopt.Omega_rad_s = vm["speed"].as<double>();
  dopt.pressure = read_pressure_term(vm);
  if (damping == DampingModel::local) {
    dopt.damping = relative_damping(common.params);
    dopt.damping.beta = vm["ring-damping"].as<double>();
  } else if (vm["ring-damping"].as<double>() != 0.0) {
    throw InputError("--ring-damping applies to --damping-model local only");
  }
  dopt.validate();

  return {dopt, damping};
}

/// --contact-patch: the finite patch (edges in degrees, or auto from --deflection) and the
/// frf_patch option that gives it to the engine.
struct PatchChoice {
  std::optional<ContactPatch> patch;           ///< none: point contact
  std::pair<std::string, std::string> option;  ///< the frf_patch key and value
  std::string text = "none (point contact)";
};

PatchChoice read_patch(const po::variables_map& vm, const CommonOptions& common,
                       double Omega_rad_s) {
  PatchChoice c;
  std::optional<ContactPatch>& patch = c.patch;
  if (vm.count("contact-patch")) {
    const std::string spec = vm["contact-patch"].as<std::string>();
    if (spec == "auto") {
      if (!vm.count("deflection")) {
        throw InputError("--contact-patch auto needs --deflection D0 [m] (the tire deflection of "
                         "the rolling-contact solution)");
      }
      patch =
          contact_patch_from_deflection(common.params, Omega_rad_s, vm["deflection"].as<double>());
      c.option = {"deflection", output::number_text(vm["deflection"].as<double>(), 17)};
    } else {
      const auto edges = parse_number_list(spec, "--contact-patch");
      if (edges.size() != 2) {
        throw InputError("--contact-patch '" + spec +
                         "' needs two angles PHI_F,PHI_R in degrees (front < 0 < rear) or auto");
      }
      ContactPatch e;
      e.phi_f_rad = edges[0] * std::numbers::pi / 180.0;
      e.phi_r_rad = edges[1] * std::numbers::pi / 180.0;
      e.k2 = common.params.k2;
      e.kt = common.params.k2;
      patch = e;
      c.option = {"patch",
                  output::number_text(edges[0], 17) + "," + output::number_text(edges[1], 17)};
    }
    const std::string tread = vm["tangential-tread"].as<std::string>();
    if (tread != "tied" && tread != "free") {
      throw InputError("--tangential-tread '" + tread + "' is not one of: tied, free");
    }
    patch->tangential_tied = tread == "tied";
    patch->validate();
    c.text = text(patch->phi_f_rad * 180.0 / std::numbers::pi) + ".." +
             text(patch->phi_r_rad * 180.0 / std::numbers::pi) + " deg, k2 = " + text(patch->k2) +
             " N/m^2, tangential tread " + tread;
  } else if (vm.count("deflection")) {
    throw InputError("--deflection applies to --contact-patch auto only");
  }

  return c;
}

/// --functions of the direct solver: the point-contact functions, or the finite-patch ones
/// (patch_Z ... patch_Theta) when there is a patch; by default all free-system H or all six.
struct DirectFunctions {
  std::vector<FnMeta> metas;
  std::vector<const FunctionInfo*> point_fns;
  std::vector<const PatchFnInfo*> patch_fns;
};

DirectFunctions read_direct_functions(const po::variables_map& vm, bool patch_fns_wanted,
                                      Quantity quantity) {
  std::vector<std::string> names;
  if (vm.count("functions")) {
    names = split_names(vm["functions"].as<std::string>());
  } else if (patch_fns_wanted) {
    for (const auto& f : patch_functions()) names.push_back(cli_patch_name(f));
  } else {
    for (const auto& f : function_table()) {
      if (f.kind == FunctionKind::free_h) names.emplace_back(f.name);
    }
  }
  DirectFunctions d;
  std::vector<FnMeta>& metas = d.metas;
  for (const auto& name : names) {
    if (patch_fns_wanted) {
      const PatchFnInfo* found = find_cli_patch_function(name);
      if (found == nullptr) {
        std::string valid;
        for (const auto& f : patch_functions()) {
          valid += (valid.empty() ? "" : ", ") + cli_patch_name(f);
        }
        throw InputError("function '" + name + "' is not a finite-patch function; valid: " + valid);
      }
      d.patch_fns.push_back(found);
      metas.push_back({name, patch_function_unit(*found, quantity), found->meaning});
    } else {
      const FunctionInfo* f = find_function(name);
      const auto valid = direct_function_names();
      bool ok = false;
      for (const auto& v : valid) ok = ok || v == name;
      if (f == nullptr || !ok) {
        std::string list;
        for (const auto& v : valid) list += (list.empty() ? "" : ", ") + v;
        throw InputError("function '" + name + "' is not available with --solver direct; valid: " +
                         list);
      }
      d.point_fns.push_back(f);
      metas.push_back({f->name, function_unit(*f, quantity), f->meaning});
    }
  }

  return d;
}

int run_direct(const po::variables_map& vm, CommonOptions& common, const Grid& grid,
               const Quantity quantity) {
  const auto [dopt, damping] = read_direct_options(vm, common);
  const PatchChoice pc = read_patch(vm, common, dopt.Omega_rad_s);
  const std::optional<ContactPatch>& patch = pc.patch;
  const std::string& patch_text = pc.text;
  if (patch && common.format == Format::uff58) {
    throw InputError(
        "--format uff58 writes the point-contact functions (nodes G and O); the "
        "finite-patch functions of --contact-patch have no node of their own: use "
        "--format csv or json");
  }
  const DirectFunctions fns = read_direct_functions(vm, patch.has_value(), quantity);
  const std::vector<FnMeta>& metas = fns.metas;
  const std::vector<const FunctionInfo*>& point_fns = fns.point_fns;
  const std::vector<const PatchFnInfo*>& patch_fns = fns.patch_fns;

  ResultTable table = frf_table_header(metas);
  std::size_t singular = 0;
  if (patch) {
    const sweeps::SweepResult result =
        patch_sweep(common, dopt, grid, vm["freq-unit"].as<std::string>(), patch_fns, quantity,
                    pc.option, patch->tangential_tied);
    std::vector<std::string> datasets;
    for (const auto* f : patch_fns) datasets.push_back("patch_" + std::string(f->name));
    singular = table_from_sweep(result, grid, datasets, table);
  } else {
    const sweeps::SweepResult result =
        direct_sweep(common, dopt, grid, vm["freq-unit"].as<std::string>(), point_fns, quantity);
    std::vector<std::string> datasets;
    for (const auto* f : point_fns) datasets.emplace_back(f->name);
    singular = table_from_sweep(result, grid, datasets, table);
  }
  const std::vector<std::pair<std::string, std::string>> settings{
      {"solver", "direct"},
      {"grid", std::to_string(dopt.grid)},
      {"difference_order", std::to_string(dopt.order)},
      {"speed_rad_s", text(dopt.Omega_rad_s)},
      {"lambda", text(common.params.lambda)},
      {"damping_model", to_string(damping)},
      {"ring", "extensible"},
      {"pressure_term", to_string(dopt.pressure)},
      {"contact_patch", patch_text},
      {"quantity", to_string(quantity)},
      {"frame", "nonrotating"}};
  write_frf_output(common, table, metas, provenance_json(common, settings), singular,
                   std::string("Transfer functions (") + to_string(quantity) +
                       "), direct solver (finite differences, M = " + std::to_string(dopt.grid) +
                       "), extensible ring, Omega = " + text(dopt.Omega_rad_s) +
                       " rad/s, lambda = " + text(common.params.lambda) + " (" +
                       to_string(damping) + " damping), contact patch: " + patch_text,
                   UffChoice{vm.count("uff-binary") != 0, quantity, true});
  return 0;
}

/// The modal transfer functions of one tire as a one-point spec of the sweep engine (the same
/// evaluation as a `ringtire sweep` frf quantity): base point, model and grid of the command.
sweeps::SweepResult modal_sweep(const CommonOptions& common, const FrfOptions& opt,
                                const Grid& grid, const std::string& freq_unit,
                                const std::vector<const FunctionInfo*>& fns, Quantity quantity,
                                bool points) {
  sweeps::SweepSpec spec = one_point_spec(common, "ringtire frf");
  spec.model.ring = opt.ring;
  spec.model.pressure = opt.pressure;
  spec.model.damping = to_string(opt.damping);
  spec.model.ring_damping_s = opt.ring_damping_s;
  spec.model.modes = opt.modes;  // --tol: the N that choose_modes picked for this grid
  spec.model.tail = opt.tail;
  spec.model.Omega_rad_s = opt.Omega_rad_s;
  spec.frequency_unit = freq_unit == "hz" ? "Hz" : "rad/s";
  spec.frequencies_rad_s = grid.omega_rad_s;
  std::vector<std::string> names;
  for (const auto* f : fns) names.emplace_back(f->name);
  std::vector<std::pair<std::string, sweeps::OptionValue>> options = {
      {"functions", names}, {"motion", to_string(quantity)}};
  if (points) {
    options.emplace_back("points", std::vector<double>{opt.phi_rad * 180.0 / std::numbers::pi,
                                                       opt.phi0_rad * 180.0 / std::numbers::pi});
  }
  sweeps::add_quantity(spec, "frf", "", options);
  sweeps::finish_sweep_spec(spec);
  return sweeps::run_in_memory(spec, 1);
}

/// The rows f_hz, omega_rad_s (as the grid gives them), then re, im per function, from the
/// one-point result on that grid. Returns the number of singular grid points (a value that is
/// not finite: an undamped pole on the grid).
std::size_t table_from_sweep(const sweeps::SweepResult& result, const Grid& grid,
                             const std::vector<std::string>& datasets, ResultTable& table) {
  std::vector<const sweeps::ResultDataset*> sets;
  for (const auto& name : datasets) sets.push_back(&result.dataset(name));
  std::size_t singular = 0;
  for (std::size_t k = 0; k < grid.omega_rad_s.size(); ++k) {
    std::vector<Cell> row{grid.f_hz[k], grid.omega_rad_s[k]};
    bool finite = true;
    for (const auto* d : sets) {
      const double re = d->re(0, k);
      const double im = d->im(0, k);
      finite = finite && std::isfinite(re) && std::isfinite(im);
      row.emplace_back(re);
      row.emplace_back(im);
    }
    if (!finite) ++singular;
    table.add_row(std::move(row));
  }
  return singular;
}

/// The options of ringtire frf (both solvers).
void add_frf_options(po::options_description& desc) {
  add_common_options(desc);
  add_pressure_term_option(desc);
  desc.add_options()("speed", po::value<double>()->default_value(0.0),
                     "rotating speed Omega [rad/s]")(
      "damping", po::value<double>(),
      "dimensionless damping coefficient lambda [-] (default: the parameter set's, 0.05)")(
      "damping-model", po::value<std::string>()->default_value("thesis"),
      "thesis (Eq. 4.9, dampers to ground), relative (eta_n K'_n per order n: dampers in "
      "parallel with the sidewall springs and within the ring) or local (extensible ring: "
      "dashpots 2 lambda sqrt(rhoA kw), 2 lambda sqrt(rhoA kv) along the sidewall, the exact "
      "counterpart of --solver direct; the direct solver's default)")(
      "ring-damping", po::value<double>()->default_value(0.0),
      "--damping-model local: Kelvin-Voigt time constant beta of the ring's bending and "
      "extension [s]")("freq", po::value<std::string>()->default_value("1:500:1000:log"),
                       "frequency grid START:STOP:COUNT[:log|lin] in --freq-unit")(
      "freq-unit", po::value<std::string>()->default_value("hz"), "unit of --freq: hz or rad/s")(
      "modes", po::value<int>(), "highest order N summed explicitly (default 100), n = 0..N")(
      "tol", po::value<double>(),
      "choose N adaptively: relative accuracy REL (of each function's maximum over the grid)")(
      "no-tail", "switch off the residual correction of the orders n > N")(
      "ring", po::value<std::string>()->default_value("inextensible"),
      "inextensible (the thesis's, EA -> inf) or extensible (finite EA)")(
      "functions", po::value<std::string>(),
      "comma-separated names (default: the 13 H functions, or T11,T12,T21,T22 with --points)")(
      "points", po::value<std::string>(),
      "PHI,PHI0 [deg]: response and force points on the treadband; selects T11 ... T55")(
      "quantity", po::value<std::string>()->default_value("receptance"),
      "receptance (displacement), mobility (velocity, x j omega) or accelerance (x -omega^2)")(
      "solver", po::value<std::string>()->default_value("modal"),
      "modal (the n-series of Ch. 6/7) or direct (finite differences of the extensible ring with "
      "UMFPACK: the independent check)")(
      "grid", po::value<int>()->default_value(DirectOptions{}.grid),
      "--solver direct: number M of grid points around the ring")(
      "contact-patch", po::value<std::string>(),
      "--solver direct: finite contact patch PHI_F,PHI_R [deg] (front < 0 < rear) or auto")(
      "deflection", po::value<double>(),
      "--contact-patch auto: tire deflection d0 [m] of the rolling-contact solution (Ch. 5)")(
      "tangential-tread", po::value<std::string>()->default_value("tied"),
      "--contact-patch: the tread's tangential motion tied to the road or free")(
      "uff-binary",
      "--format uff58: write dataset 58b (binary IEEE doubles, the values bit for bit) instead of "
      "the ASCII dataset 58 (13 significant digits)");
}

/// The help text after the options: the functions with their meaning and units.
std::string frf_help_details() {
  std::string details = "Functions (receptance units):\n";
  for (const auto& f : function_table()) {
    if (f.kind == FunctionKind::free_t) continue;
    std::string name = f.name;
    name.resize(std::max<std::size_t>(6, name.size() + 2), ' ');
    details += "  " + name + f.meaning + "  [" + f.unit + "]\n";
  }
  details +=
      "  T11..T55  T(phi, phi0) of Eq. (6.11): rows v, w, theta_r, x, z; columns p_v, p_w, "
      "T, f_x, f_z\n";
  details +=
      "\n--format uff58 --output FILE.uff writes one Universal File Format dataset 58 per "
      "function (58b with --uff-binary): nodes 1 = contact point G, 2 = wheel centre O, "
      "abscissa in Hz; docs/exchange.md has the node, direction and unit tables.\n";
  return details;
}

/// The modal solver's options of the command (the speed, damping, ring, tail and points).
FrfOptions read_frf_options(const po::variables_map& vm) {
  FrfOptions opt;
  opt.Omega_rad_s = vm["speed"].as<double>();
  opt.damping = parse_damping_model(vm["damping-model"].as<std::string>());
  opt.ring_damping_s = vm["ring-damping"].as<double>();
  opt.ring = parse_ring_type(vm["ring"].as<std::string>());
  opt.pressure = read_pressure_term(vm);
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
  return opt;
}

/// --solver modal: the functions, the truncation N (fixed or --tol) and the one-point spec.
int run_modal(const po::variables_map& vm, const CommonOptions& common, const Grid& grid,
              const Quantity quantity, FrfOptions opt) {
  // Options of the direct solver that have defaults count as given only when typed.
  for (const char* direct_only : {"contact-patch", "deflection", "grid", "tangential-tread"}) {
    if (vm.count(direct_only) && !vm[direct_only].defaulted()) {
      throw InputError(std::string("--") + direct_only +
                       " applies to --solver direct only (the modal solver has no ring grid)");
    }
  }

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
  opt.validate();
  const sweeps::SweepResult result = modal_sweep(
      common, opt, grid, vm["freq-unit"].as<std::string>(), fns, quantity, vm.count("points") != 0);
  std::vector<FnMeta> metas;
  for (const auto* f : fns) metas.push_back({f->name, result.dataset(f->name).unit, f->meaning});
  ResultTable table = frf_table_header(metas);
  std::vector<std::string> datasets;
  for (const auto* f : fns) datasets.emplace_back(f->name);
  const std::size_t singular = table_from_sweep(result, grid, datasets, table);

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
      {"solver", "modal"},
      {"frame", "nonrotating"}};
  write_frf_output(common, table, metas, provenance_json(common, settings), singular,
                   std::string("Transfer functions (") + to_string(quantity) + "), " +
                       to_string(opt.ring) + " ring, Omega = " + text(opt.Omega_rad_s) +
                       " rad/s, lambda = " + text(common.params.lambda) + " (" +
                       to_string(opt.damping) + " damping), N = " + std::to_string(opt.modes) +
                       (opt.tail ? " + tail" : ""),
                   UffChoice{vm.count("uff-binary") != 0, quantity, opt.at_contact_point()});
  return 0;
}

int run_frf(const std::vector<std::string>& args) {
  po::options_description desc("frf options");
  add_frf_options(desc);
  po::variables_map vm;
  if (!parse_command_line(args, desc, vm, "usage: ringtire frf [options]", frf_help_details()))
    return 0;
  CommonOptions common = read_common_options(vm, FormatSet::tables_and_uff58);
  if (common.format == Format::uff58 && (common.output.empty() || common.output == "-")) {
    throw InputError("--format uff58 needs --output FILE.uff (a UFF file, not standard output)");
  }
  if (vm.count("uff-binary") && common.format != Format::uff58) {
    throw InputError("--uff-binary applies to --format uff58 only");
  }
  if (vm.count("damping")) {
    set_param(common.params, "lambda", vm["damping"].as<double>());
  }

  const FrfOptions opt = read_frf_options(vm);
  const Quantity quantity = parse_quantity(vm["quantity"].as<std::string>());
  const Grid grid =
      parse_frequency_grid(vm["freq"].as<std::string>(), vm["freq-unit"].as<std::string>());
  const std::string solver = vm["solver"].as<std::string>();
  if (solver == "direct") return run_direct(vm, common, grid, quantity);
  if (solver != "modal") throw InputError("--solver '" + solver + "' is not one of: modal, direct");
  return run_modal(vm, common, grid, quantity, opt);
}

const CommandRegistrar reg{
    {"frf", "transfer functions of the free and constrained tire-wheel system (Ch. 6, 7)",
     &run_frf}};

}  // namespace
}  // namespace ringtire::cli
