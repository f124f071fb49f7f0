#pragma once
// Resonances and antiresonances of a sampled frequency response: the local maxima (minima) of
// |H| over the grid, refined beyond the grid spacing by fitting a parabola through log|H| at the
// extreme sample and its two neighbours (exact for a Gaussian-shaped peak; for a resonance the
// error falls at least as the square of the grid spacing relative to the peak width).

#include <span>
#include <vector>

namespace ringtire::sweeps {

struct Extremum {
  double omega_rad_s;  ///< refined frequency of the extremum [rad/s]
  double magnitude;    ///< refined |H| there [unit of H]
};

/// The interior local maxima (find_max) or minima of magnitude over the ascending grid omega,
/// in ascending order of frequency, at most max_count of them. Plateaus (equal neighbours) and
/// non-finite samples are skipped.
std::vector<Extremum> find_extrema(std::span<const double> omega_rad_s,
                                   std::span<const double> magnitude, bool find_max,
                                   std::size_t max_count);

}  // namespace ringtire::sweeps
