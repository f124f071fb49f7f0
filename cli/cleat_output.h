#pragma once
// The outputs of `ringtire cleat` besides its summary: the time histories and spectra as named
// series with units (written as CSV by the command, as HDF5 here), and the figure of the time
// histories (gnuplot, through the report's figure machinery: reports/figure.h, render.h).
//
// HDF5 (`--history FILE.h5`, readable with h5py):
//   /                 attributes format = "ringtire-cleat", format_version, ringtire_version,
//                     ringtire_commit, command_line, preset, params_file, title
//   /history/NAME     [samples] every column of the CSV history, same names; attributes unit,
//                     quantity
//   /spectra/NAME     [samples / 2 + 1] f_hz, omega_rad_s and the amplitude densities
//   /grid/NAME        scalars: samples, dt_s, duration_s, f_max_hz, omega_max_rad_s, df_hz,
//                     domega_rad_s, t_arrival_s, t_passed_s, settle_residual, doublings
//   /validity/NAME    scalars static_load_N, static_deflection_m, Fz_total_min_N,
//                     deflection_change_abs_max_m, invalid_samples; [intervals] t1_s, t2_s,
//                     contact_loss, above_deflection (1 / 0)
//   /inputs           attributes case, contact, road and the settings of the CSV's provenance;
//                     scalars speed_m_s, Omega_rad_s, Omega_hz, load_N
//   /parameters/KEY   the tire parameters (scalars, attribute unit)

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/figure.h"
#include <ringtire/cleat.h>

namespace ringtire::cli {

/// One column of the time histories or spectra.
struct CleatSeries {
  std::string name;      ///< the CSV header, e.g. Fz_N
  std::string unit;      ///< "N", "m", "-"
  std::string quantity;  ///< in words
  std::vector<double> values;
};

/// A finished run of `ringtire cleat`: what its outputs show.
struct CleatRun {
  int case_number = 2;       ///< 2: fixed axle, 3: quarter car
  std::string tire;          ///< preset name
  std::string road;          ///< RoadProfile::description()
  std::string contact;       ///< the contact model as the summary names it
  double speed_m_s = 0.0;    ///< road speed v [m/s]
  double Omega_rad_s = 0.0;  ///< wheel speed [rad/s]
  double load_N = 0.0;       ///< static wheel load [N]
  CleatGrid grid;
  CleatValidity validity;
  std::vector<CleatSeries> history;  ///< t_s first, valid last: the CSV's columns in order
  std::vector<CleatSeries> spectra;  ///< f_hz, omega_rad_s, then the amplitude densities
  nlohmann::json provenance;         ///< cli::provenance_json of the run
};

/// The Case II run (fixed axle): history t_s, road_m, Fz_N, Fx_N, dOmega_rad_s, valid; spectra
/// f_hz, omega_rad_s, road_m_s, Fz_N_s, Fx_N_s.
CleatRun case2_run(const CleatResponse& r, const CleatValidity& validity);
/// The quarter car (Case III): history t_s, road_m, Fz_road_N, Fz_suspension_N, Fx_N, z_axle_m,
/// z_body_m, valid; spectra f_hz, omega_rad_s, road_m_s, Fz_road_N_s, Fz_suspension_N_s, Fx_N_s,
/// z_axle_m_s, z_body_m_s.
CleatRun quarter_car_run(const QuarterCarResponse& r, const CleatValidity& validity);

/// Whether a history path names an HDF5 file (.h5, .hdf5); anything else is CSV.
bool is_hdf5_path(const std::string& path);
/// "png" or "svg" from the extension of a --plot path; InputError naming --plot, the path and the
/// extensions allowed otherwise.
std::string plot_kind(const std::string& path);
/// Checks before any work that the history, the spectra (when not empty) and the figure (when
/// not empty) can be written: a known figure extension, an existing writable folder, not a
/// folder (HDF5 and the figure: nor a device or FIFO). InputError naming the option.
void check_cleat_outputs(const std::string& history, const std::string& spectra,
                         const std::string& plot);

/// Writes the run as HDF5 (layout above), atomically.
void write_cleat_hdf5(const std::string& path, const CleatRun& run);

/// The title of the figure: tire, road, contact, v and Omega in rad/s and Hz.
std::string cleat_figure_title(const CleatRun& run);
/// The figure of the time histories, stacked panels on a shared time axis [s] over the part of
/// the record where the response is (the arrival, and until every force has decayed below
/// kPlotDecay of its peak, a tenth more): road height under the contact point [mm]; Case II F_z and
/// F_x on the axle [N] and the angular speed change [rad/s]; the quarter car the road and
/// suspension forces [N] and the axle and body displacements [mm]. The intervals where the model is
/// not valid are shaded in every panel and named in the key.
report::FigureData cleat_figure(const CleatRun& run);
/// A force counts as settled once below this fraction of its peak [-] (the figure's window: the
/// cleat's passage and the ringing after it, at a scale where both read).
inline constexpr double kPlotDecay = 0.05;
/// Writes the figure as `path` (PNG or SVG by plot_kind), atomically: rendered in a temporary
/// folder beside it and renamed into place. runtime_error with gnuplot's message on failure.
void write_cleat_plot(const std::string& path, const CleatRun& run);

}  // namespace ringtire::cli

namespace ringtire::cli {
/// The command's files of a run (cli/cleat_write.cc, in the executable: the CSV writers of
/// cli/common.h): `history` as HDF5 (is_hdf5_path) or CSV, `spectra` as CSV and `plot` when not
/// empty.
void write_cleat_files(const CleatRun& run, const std::string& history, const std::string& spectra,
                       const std::string& plot);
}  // namespace ringtire::cli
