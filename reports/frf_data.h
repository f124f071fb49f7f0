#pragma once
// Peak analysis of the transfer-function data of the Chapter 6 and 7 figures (whose |H| come from
// the `frf` sweep quantity, reports/figures_ch6_7.cc): resonance / antiresonance positions and
// their comparison.

#include <vector>

namespace ringtire::report {

/// Positions of local maxima (resonances) and minima (antiresonances) of a series over x,
/// refined by a parabola in (x, log y) through the three points around each.
std::vector<double> local_maxima(const std::vector<double>& x, const std::vector<double>& y);
std::vector<double> local_minima(const std::vector<double>& x, const std::vector<double>& y);

/// The local maxima of y (as local_maxima) that stand at least `factor` above the higher of the
/// two local minima around them (or the end values): resonances rather than humps of the
/// background or nearly cancelled pole-zero pairs.
std::vector<double> prominent_maxima(const std::vector<double>& x, const std::vector<double>& y,
                                     double factor);

/// Largest relative distance from each value of `a` to the nearest value of `b`.
double worst_match(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace ringtire::report
