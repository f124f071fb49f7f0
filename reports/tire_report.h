#pragma once
// `ringtire tire-report`: the figures of the thesis report for a tire of one's own, or two tires
// overlaid (the first solid, the second dashed): natural frequencies vs speed (Fig. 3.6 style,
// fixed and free wheel), the influence of EA, EI and kw/kv around the tire's values (Figs.
// 3.1-3.4 style), mode shapes (Fig. 3.7 style), the free-system and Case I/II/III transfer
// functions at chosen speeds (Figs. 6.x, 7.x style), the contact pressure at a given load or
// deflection (Fig. 5.x style) and a summary table. It uses the thesis report's machinery: the
// figure data (reports/figure.h), gnuplot rendering (reports/render.h), the report folder and
// its replacement (reports/report.h). There are no thesis checks: the thesis has no data for
// another tire.

#include <optional>
#include <string>
#include <vector>

#include "reports/figure.h"
#include "reports/tables.h"
#include <ringtire/params.h>

namespace ringtire::report {

/// A tire of the report and where it comes from.
struct ReportTire {
  std::string name;         ///< short name, in legends and table headers
  std::string description;  ///< one line (the file's `description`, or the preset's source)
  std::string source;       ///< "preset bohm", "file mytire.toml; --set kw=1e6", ...
  TireParams params;
};

struct TireReportOptions {
  std::string out_dir = "tire-report";
  std::vector<ReportTire> tires;  ///< one, or two to compare (the first drawn solid)
  /// Speeds of the transfer functions and the contact pressure: road speeds [km/h] (Omega =
  /// v / (R + tau) per tire, so that both tires roll at one road speed) or rotating speeds
  /// [rad/s] (speeds_km_h = false).
  std::vector<double> speeds = {0.0, 60.0, 120.0};
  bool speeds_km_h = true;
  double load_N = 3000.0;              ///< vertical load of the contact results [N]
  std::optional<double> deflection_m;  ///< instead of the load: the tire deflection d0 [m]
  int threads = 2;
  std::string command_line;  ///< for provenance
  bool plots = true;         ///< false: data and HTML only (no gnuplot)
  bool force = false;        ///< replace out_dir even when ringtire did not write it

  /// InputError naming the option, its value, unit and allowed range.
  void validate() const;
};

/// The report's figure ids, in order: speed, influence, modes, frf, contact.
std::vector<std::string> tire_figure_ids();

/// One figure of the report.
struct TireFigure {
  std::string id;       ///< "speed": files fig-speed.csv / .svg / .png
  std::string title;    ///< heading
  std::string caption;  ///< what it shows, its model settings and ranges
  FigureData data;
  std::string problem;     ///< a plotting problem ("" = none)
  double compute_s = 0.0;  ///< time to compute its data [s]
};

struct TireReportResult {
  std::vector<TireFigure> figures;
  ReportTable summary;  ///< id "summary": table-summary.csv
  double seconds = 0.0;
  int failed_figures = 0;
};

/// Rotating speed of a tire at a report speed [rad/s]: v / (R + tau) for a road speed in km/h
/// (the free tread radius of Ch. 5), else the value itself.
double report_Omega_rad_s(const TireParams& p, double speed, bool km_h);

/// The figures and the summary (no files). InputError for bad options.
TireReportResult compute_tire_report(const TireReportOptions& o);

/// Everything, written to o.out_dir (built under a temporary name and moved into place).
TireReportResult run_tire_report(const TireReportOptions& o);

}  // namespace ringtire::report
