#include "cli/cleat_output.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>
#include <unistd.h>

#include "reports/data_table.h"
#include "reports/render.h"
#include "sweeps/files.h"
#include <ringtire/params.h>
#include <ringtire/sweep/output.h>
#include <ringtire/table.h>

namespace ringtire::cli {
namespace {

namespace fs = std::filesystem;
using sweeps::Hdf5Record;
using sweeps::RecordDataset;
using sweeps::RecordGroup;
using sweeps::write_hdf5_record;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
/// The figure shows at most this many samples of its window (every k-th beyond) [-].
constexpr std::size_t kMaxPlotRows = 4000;
/// The figure shades at most this many intervals not valid [-].
constexpr std::size_t kMaxShadedIntervals = 200;
/// The intervals not valid: loss of contact in the report style's red (line style 2), a
/// deflection change beyond the static deflection in its orange (5), both a quarter opaque.
constexpr int kLossStyle = 2, kDeflectionStyle = 5;
constexpr const char* kLossColour = "#c0392b";
constexpr const char* kDeflectionColour = "#d68910";
constexpr const char* kShadeFill = "fillstyle transparent solid 0.25 noborder";

std::string fmt(double v) { return output::number_text(v, 6); }

std::string extension_of(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::vector<double> valid_column(const CleatValidity& validity) {
  return {validity.valid.begin(), validity.valid.end()};
}

std::vector<double> omega_of(const std::vector<double>& f_hz) {
  std::vector<double> w(f_hz.size());
  for (std::size_t k = 0; k < f_hz.size(); ++k) w[k] = kTwoPi * f_hz[k];
  return w;
}

const CleatSeries* find_series(const std::vector<CleatSeries>& s, const std::string& name) {
  for (const CleatSeries& c : s) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

RecordDataset scalar(const std::string& name, double value, const std::string& unit,
                     const std::string& quantity) {
  return {name, unit, quantity, {value}, true};
}

RecordGroup series_group(const std::string& name, const std::vector<CleatSeries>& series) {
  RecordGroup g{name, {}, {}};
  for (const CleatSeries& c : series) g.datasets.push_back({c.name, c.unit, c.quantity, c.values});
  return g;
}

}  // namespace

CleatRun case2_run(const CleatResponse& r, const CleatValidity& validity) {
  CleatRun run;
  run.case_number = 2;
  run.Omega_rad_s = r.Omega_rad_s;
  run.grid = r.grid;
  run.validity = validity;
  run.history = {
      {"t_s", "s", "time", r.t_s},
      {"road_m", "m", "road height under the contact point", r.road_m},
      {"Fz_N", "N", "dynamic vertical force of the tire on the axle (> 0: the load rises)", r.Fz_N},
      {"Fx_N", "N", "dynamic longitudinal force of the tire on the axle", r.Fx_N},
      {"dOmega_rad_s", "rad/s", "change of the wheel's angular speed", r.dOmega_rad_s},
      {"valid", "-", "1 where the linear model holds, 0 where not", valid_column(validity)}};
  run.spectra = {
      {"f_hz", "Hz", "frequency", r.f_hz},
      {"omega_rad_s", "rad/s", "angular frequency", omega_of(r.f_hz)},
      {"road_m_s", "m s", "amplitude density |FFT| dt of the road height", r.road_spectrum_m_s},
      {"Fz_N_s", "N s", "amplitude density of F_z", r.Fz_spectrum_N_s},
      {"Fx_N_s", "N s", "amplitude density of F_x", r.Fx_spectrum_N_s}};
  return run;
}

CleatRun quarter_car_run(const QuarterCarResponse& r, const CleatValidity& validity) {
  CleatRun run;
  run.case_number = 3;
  run.Omega_rad_s = r.Omega_rad_s;
  run.grid = r.grid;
  run.validity = validity;
  run.history = {
      {"t_s", "s", "time", r.t_s},
      {"road_m", "m", "road height under the contact point", r.road_m},
      {"Fz_road_N", "N", "dynamic vertical force of the road on the tire (> 0: the load rises)",
       r.Fz_road_N},
      {"Fz_suspension_N", "N", "dynamic force of the suspension on the body, up",
       r.Fz_suspension_N},
      {"Fx_N", "N", "longitudinal force of the tire on the link", r.Fx_N},
      {"z_axle_m", "m", "vertical displacement of the axle, up", r.z_axle_m},
      {"z_body_m", "m", "vertical displacement of the body, up", r.z_body_m},
      {"valid", "-", "1 where the linear model holds, 0 where not", valid_column(validity)}};
  run.spectra = {
      {"f_hz", "Hz", "frequency", r.f_hz},
      {"omega_rad_s", "rad/s", "angular frequency", omega_of(r.f_hz)},
      {"road_m_s", "m s", "amplitude density |FFT| dt of the road height", r.road_spectrum_m_s},
      {"Fz_road_N_s", "N s", "amplitude density of the road force", r.Fz_road_spectrum_N_s},
      {"Fz_suspension_N_s", "N s", "amplitude density of the suspension force",
       r.Fz_suspension_spectrum_N_s},
      {"Fx_N_s", "N s", "amplitude density of F_x on the link", r.Fx_spectrum_N_s},
      {"z_axle_m_s", "m s", "amplitude density of the axle displacement", r.z_axle_spectrum_m_s},
      {"z_body_m_s", "m s", "amplitude density of the body displacement", r.z_body_spectrum_m_s}};
  return run;
}

bool is_hdf5_path(const std::string& path) {
  const std::string ext = extension_of(path);
  return ext == ".h5" || ext == ".hdf5";
}

std::string plot_kind(const std::string& path) {
  const std::string ext = extension_of(path);
  if (ext == ".png" || ext == ".svg") return ext.substr(1);
  throw InputError("--plot '" + path + "': the extension '" + ext +
                   "' is not a figure format: valid are .png, .svg");
}

void check_cleat_outputs(const std::string& history, const std::string& spectra,
                         const std::string& plot) {
  // a CSV may go to a device or FIFO (/dev/null), HDF5 and figures only to regular files
  const auto check = [](const std::string& path, const char* option, bool passthrough) {
    const files::OutputTarget t = files::resolve_output(path, option, passthrough);
    if (t.kind == files::OutputKind::regular) files::check_writable_location(t.path, option);
  };
  check(history, "--history", !is_hdf5_path(history));
  if (!spectra.empty()) check(spectra, "--spectra", true);
  if (!plot.empty()) {
    plot_kind(plot);
    check(plot, "--plot", false);
  }
}

void write_cleat_hdf5(const std::string& path, const CleatRun& run) {
  const nlohmann::json& prov = run.provenance;
  Hdf5Record rec;
  rec.attributes = {{"format", "ringtire-cleat"},
                    {"format_version", "1"},
                    {"ringtire_version", prov.value("version", "")},
                    {"ringtire_commit", prov.value("commit", "")},
                    {"command_line", prov.value("command", "")},
                    {"preset", prov.value("preset", "")},
                    {"params_file", prov.value("params_file", "")},
                    {"title", cleat_figure_title(run)}};
  rec.groups.push_back(series_group("history", run.history));
  if (!run.spectra.empty()) rec.groups.push_back(series_group("spectra", run.spectra));
  const CleatGrid& g = run.grid;
  rec.groups.push_back(
      {"grid",
       {},
       {scalar("samples", g.samples, "-", "samples N of the record (a power of two)"),
        scalar("dt_s", g.dt_s, "s", "sampling interval 1 / (2 f_max)"),
        scalar("duration_s", g.duration_s, "s", "record length N dt"),
        scalar("f_max_hz", g.f_max_hz, "Hz", "highest frequency (Nyquist)"),
        scalar("omega_max_rad_s", kTwoPi * g.f_max_hz, "rad/s", "highest angular frequency"),
        scalar("df_hz", g.df_hz, "Hz", "resolution 1 / (N dt)"),
        scalar("domega_rad_s", kTwoPi * g.df_hz, "rad/s", "angular resolution"),
        scalar("t_arrival_s", g.t_arrival_s, "s", "the road reaches the contact point"),
        scalar("t_passed_s", g.t_passed_s, "s", "the road has passed the contact point"),
        scalar("settle_residual", g.settle_residual, "-",
               "largest |response| in the last tenth of the record / its peak"),
        scalar("doublings", g.doublings, "-", "times the record was doubled to end at rest")}});
  const CleatValidity& v = run.validity;
  RecordGroup val{
      "validity",
      {},
      {scalar("static_load_N", v.static_load_N, "N", "static wheel load"),
       scalar("static_deflection_m", v.static_deflection_m, "m",
              "static deflection at that load (Ch. 5)"),
       scalar("Fz_total_min_N", v.min_total_load_N, "N", "smallest total wheel load"),
       scalar("deflection_change_abs_max_m", v.max_abs_deflection_change_m, "m",
              "largest |deflection change|"),
       scalar("invalid_samples", static_cast<double>(std::count(v.valid.begin(), v.valid.end(), 0)),
              "-", "samples where the linear model does not hold")}};
  std::vector<double> t1, t2, loss, above;
  for (const CleatValidity::Interval& iv : v.intervals) {
    t1.push_back(iv.t1_s);
    t2.push_back(iv.t2_s);
    loss.push_back(iv.contact_loss ? 1.0 : 0.0);
    above.push_back(iv.above_deflection ? 1.0 : 0.0);
  }
  val.datasets.push_back({"t1_s", "s", "first sample of each interval not valid", t1});
  val.datasets.push_back({"t2_s", "s", "last sample of each interval not valid", t2});
  val.datasets.push_back({"contact_loss", "-", "1: the total wheel load is below zero", loss});
  val.datasets.push_back(
      {"above_deflection", "-", "1: the deflection change exceeds the static deflection", above});
  rec.groups.push_back(std::move(val));
  RecordGroup in{"inputs",
                 {{"case", run.case_number == 3 ? "3 (quarter car)" : "2 (fixed axle)"},
                  {"contact", run.contact},
                  {"road", run.road}},
                 {scalar("speed_m_s", run.speed_m_s, "m/s", "road speed v"),
                  scalar("Omega_rad_s", run.Omega_rad_s, "rad/s", "wheel speed v / R_eff"),
                  scalar("Omega_hz", run.Omega_rad_s / kTwoPi, "Hz", "wheel speed"),
                  scalar("load_N", run.load_N, "N", "static wheel load")}};
  if (prov.contains("settings")) {
    for (const auto& [k, value] : prov["settings"].items()) {
      in.attributes.emplace_back("setting_" + k, value.get<std::string>());
    }
  }
  rec.groups.push_back(std::move(in));
  RecordGroup par{"parameters", {}, {}};
  if (prov.contains("parameters")) {
    for (const auto& [k, value] : prov["parameters"].items()) {
      const std::string unit = prov["parameter_units"].value(k, "");
      par.datasets.push_back(scalar(k, value.get<double>(), unit, "tire parameter " + k));
    }
  }
  rec.groups.push_back(std::move(par));
  write_hdf5_record(path, rec);
}

std::string cleat_figure_title(const CleatRun& run) {
  std::string contact = "point contact, fixed axle";
  if (run.case_number == 3) {
    contact = "quarter car";
  } else if (run.contact.rfind("patch", 0) == 0) {
    contact = "enveloping, " + run.contact.substr(0, run.contact.find(','));
  }
  return run.tire + ": " + run.road + ", " + contact + ", v = " + fmt(run.speed_m_s) +
         " m/s, Ω = " + output::number_text(run.Omega_rad_s, 4) + " rad/s (" +
         output::number_text(run.Omega_rad_s / kTwoPi, 3) + " Hz)";
}

report::FigureData cleat_figure(const CleatRun& run) {
  const std::vector<double>& t = find_series(run.history, "t_s")->values;
  const bool qc = run.case_number == 3;
  // the window: from the start to where every channel has decayed (at least the passage)
  // the forces set it: the wheel's angular speed rings on much longer at small amplitude
  std::vector<std::string> channels = {"Fz_N", "Fx_N"};
  if (qc) channels = {"Fz_road_N", "Fz_suspension_N"};
  double t_end = run.grid.t_passed_s;
  for (const std::string& name : channels) {
    const std::vector<double>& y = find_series(run.history, name)->values;
    double peak = 0.0;
    for (double v : y) peak = std::max(peak, std::abs(v));
    for (std::size_t i = y.size(); i-- > 0;) {
      if (std::abs(y[i]) > kPlotDecay * peak) {
        t_end = std::max(t_end, t[i]);
        break;
      }
    }
  }
  // a margin of a tenth of the window after the last sample above kPlotDecay
  t_end = std::min(t.back(), 1.1 * t_end);
  std::size_t rows = 0;
  while (rows < t.size() && t[rows] <= t_end) ++rows;
  const std::size_t stride = std::max<std::size_t>(1, (rows + kMaxPlotRows - 1) / kMaxPlotRows);

  report::FigureData d;
  struct Col {
    std::string name, source;
    double scale;
  };
  std::vector<Col> cols = {{"t_s", "t_s", 1.0}, {"road_mm", "road_m", 1e3}};
  if (qc) {
    cols.push_back({"Fz_road_N", "Fz_road_N", 1.0});
    cols.push_back({"Fz_suspension_N", "Fz_suspension_N", 1.0});
    cols.push_back({"z_axle_mm", "z_axle_m", 1e3});
    cols.push_back({"z_body_mm", "z_body_m", 1e3});
  } else {
    cols.push_back({"Fz_N", "Fz_N", 1.0});
    cols.push_back({"Fx_N", "Fx_N", 1.0});
    cols.push_back({"dOmega_rad_s", "dOmega_rad_s", 1.0});
  }
  for (const Col& c : cols) d.table.columns.push_back(c.name);
  d.table.units = {{"road_mm", "mm"}};
  if (qc) {
    d.table.units.emplace_back("z_axle_mm", "mm");
    d.table.units.emplace_back("z_body_mm", "mm");
  }
  for (std::size_t i = 0; i < rows; i += stride) {
    std::vector<double> row;
    for (const Col& c : cols)
      row.push_back(c.scale * find_series(run.history, c.source)->values[i]);
    d.table.add_row(std::move(row));
  }

  // the intervals not valid, shaded behind the curves of every panel
  std::string shading;
  bool any_loss = false, any_deflection = false;
  const double half_dt = 0.5 * run.grid.dt_s;
  for (std::size_t k = 0; k < run.validity.intervals.size() && k < kMaxShadedIntervals; ++k) {
    const CleatValidity::Interval& iv = run.validity.intervals[k];
    if (iv.t1_s > t_end) break;
    any_loss = any_loss || iv.contact_loss;
    any_deflection = any_deflection || (iv.above_deflection && !iv.contact_loss);
    shading += "set object rect from first " + fmt(iv.t1_s - half_dt) + ", graph 0 to first " +
               fmt(std::min(iv.t2_s + half_dt, t_end)) + ", graph 1 behind fillcolor rgb '" +
               (iv.contact_loss ? kLossColour : kDeflectionColour) + "' " + kShadeFill + "\n";
  }
  // every panel on the same left and right margins, so that the time axes line up
  const std::string margins = "set lmargin 11\nset rmargin 3\n";
  auto panel = [&](const std::string& ylabel) {
    report::Plot p;
    p.ylabel = ylabel;
    p.extra = margins + shading + "set xrange [0:" + fmt(t_end) + "]\nset format x ''\n";
    return p;
  };
  auto curve = [](const std::string& column, const std::string& title, int style) {
    report::Curve c;
    c.using_expr = "'t_s':'" + column + "'";
    c.title = title;
    c.style = style;
    return c;
  };
  report::Plot road = panel("road height [mm]");
  road.title = cleat_figure_title(run);
  road.curves = {curve("road_mm", "", 8)};
  road.curves[0].thin = false;
  d.plots.push_back(road);
  if (qc) {
    report::Plot forces = panel("force [N]");
    forces.curves = {curve("Fz_road_N", "road on the tire F_z", 1),
                     curve("Fz_suspension_N", "suspension on the body", 2)};
    d.plots.push_back(forces);
    report::Plot disp = panel("displacement [mm]");
    disp.curves = {curve("z_axle_mm", "axle", 3), curve("z_body_mm", "body", 4)};
    d.plots.push_back(disp);
  } else {
    report::Plot fz = panel("F_z on the axle [N]");
    fz.curves = {curve("Fz_N", "", 1)};
    d.plots.push_back(fz);
    report::Plot fx = panel("F_x on the axle [N]");
    fx.curves = {curve("Fx_N", "", 2)};
    d.plots.push_back(fx);
    report::Plot om = panel("angular speed ΔΩ [rad/s]");
    om.curves = {curve("dOmega_rad_s", "", 3)};
    d.plots.push_back(om);
  }
  // the shared time axis is labelled on the lowest panel, which names the shading in its key
  report::Plot& last = d.plots.back();
  last.xlabel = "time t [s]";
  last.extra += "set format x '%g'\n";
  // the key's sample fills with the line style's colour, as the shading does
  auto key_entry = [](int style, const std::string& title) {
    report::Curve c;
    c.key_only = true;
    c.style = style;
    c.with = std::string("boxes ") + kShadeFill;
    c.title = title;
    return c;
  };
  if (any_loss) last.curves.push_back(key_entry(kLossStyle, "not valid: loss of contact"));
  if (any_deflection) {
    last.curves.push_back(
        key_entry(kDeflectionStyle, "not valid: deflection change > static deflection"));
  }
  d.rows = static_cast<int>(d.plots.size());
  d.cols = 1;
  d.cell_height = 230;
  return d;
}

void write_cleat_plot(const std::string& path, const CleatRun& run) {
  const std::string kind = plot_kind(path);
  const files::OutputTarget target = files::resolve_output(path, "--plot", false);
  const report::FigureData d = cleat_figure(run);
  // rendered in a folder of its own beside the output, on the same file system as the rename
  const fs::path out(target.path);
  const fs::path dir = out.parent_path() / ("." + out.filename().string() + ".plot." +
                                            std::to_string(static_cast<long long>(::getpid())));
  fs::create_directories(dir);
  struct Cleanup {
    fs::path dir;
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  } cleanup{dir};
  const std::vector<std::string> prov = {"ringtire " + run.provenance.value("version", "") + " (" +
                                         run.provenance.value("commit", "") +
                                         "): " + run.provenance.value("command", "")};
  files::write_file_atomically((dir / "cleat.csv").string(), report::to_csv(d.table, prov),
                               "--plot");
  const std::string problems =
      report::render_figure(dir.string(), "cleat", "cleat", cleat_figure_title(run), d);
  const fs::path rendered = dir / ("cleat." + kind);
  if (!problems.empty() || !fs::exists(rendered)) {
    throw std::runtime_error("--plot '" + path + "': gnuplot failed: " + problems);
  }
  files::commit_temp(rendered.string(), target.path);
}

}  // namespace ringtire::cli
