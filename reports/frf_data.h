#pragma once
// Transfer-function data for the Chapter 6 and 7 figures: |H| of named functions of
// solver/transfer.h (free system H.., Case functions Ha1 ..Hg3) over a log frequency grid, and
// the resonance / antiresonance positions the checks compare.

#include <string>
#include <vector>

#include "reports/data_table.h"
#include "solver/params.h"

namespace ringtire::report {

/// Columns omega_rad_s, f_hz, then <name>_abs per function (receptance magnitude in the
/// function's unit); NaN at a singular point. With with_det also det_abs = |H11 H22 - H12 H21|
/// (whose zeros are the Case I and III resonances).
DataTable frf_magnitudes(const TireParams& p, double Omega_rad_s,
                         const std::vector<std::string>& functions, double omega_lo_rad_s,
                         double omega_hi_rad_s, int points, bool with_det);

/// Positions of local maxima (resonances) and minima (antiresonances) of a series over x,
/// refined by a parabola in (x, log y) through the three points around each.
std::vector<double> local_maxima(const std::vector<double>& x, const std::vector<double>& y);
std::vector<double> local_minima(const std::vector<double>& x, const std::vector<double>& y);

/// Largest relative distance from each value of `a` to the nearest value of `b`.
double worst_match(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace ringtire::report
