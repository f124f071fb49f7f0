#pragma once
// Resonances and antiresonances of a sampled frequency response: the local maxima (minima) of
// |H| over the grid, refined beyond the grid spacing by fitting a parabola through log|H| at the
// extreme sample and its two neighbours (exact for a Gaussian-shaped peak; for a resonance the
// error falls at least as the square of the grid spacing relative to the peak width).

#include <functional>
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

// ---- refined on the function itself ------------------------------------------------------------
// Where |H| can be evaluated at any frequency (the modal model rather than its samples), the grid
// extremum is refined on |H| itself, the half-power points are found, and the band RMS is
// integrated adaptively: none of them is then limited by the grid spacing.

/// |H(omega)| at any frequency [unit of H]; may return a non-finite value (a pole).
using MagnitudeFn = std::function<double(double omega_rad_s)>;

struct RefinedExtremum {
  double omega_rad_s = 0.0;  ///< frequency of the extremum [rad/s]
  double magnitude = 0.0;    ///< |H| there [unit of H]
  /// The half-power frequencies on either side: |H| = peak / sqrt(2) for a resonance,
  /// sqrt(2) min for an antiresonance [rad/s]; NaN where |H| turns back (a neighbouring
  /// extremum) before reaching that level, or the grid ends first.
  double lower_rad_s = 0.0;
  double upper_rad_s = 0.0;
  /// Half-power damping ratio (upper - lower) / (2 omega) [-]; NaN where a side is missing.
  /// For a single-DOF resonance it is the damping ratio to O(zeta^2).
  double damping_ratio = 0.0;
};

/// Relative width in omega to which refine_extremum locates an extremum: near its vertex |H|
/// changes by (dw/w)^2 only, so a finer bracket would be below the rounding of |H| (sqrt of the
/// machine epsilon).
inline constexpr double kExtremumRelTol = 1e-8;

/// The extremum of |H| between the grid neighbours of the grid extremum i (1 <= i < size - 1) by
/// golden-section search on log|H|, and its half-power points by bisection on |H|, each bracketed
/// by the grid (the walk from i outwards stops where |H| turns back).
RefinedExtremum refine_extremum(const MagnitudeFn& f, std::span<const double> omega_rad_s,
                                std::span<const double> magnitude, std::size_t i, bool find_max);

/// The indices of the interior local maxima (minima) of the grid samples, as find_extrema
/// selects them (ascending, at most max_count).
std::vector<std::size_t> extremum_indices(std::span<const double> magnitude, bool find_max,
                                          std::size_t max_count);

/// sqrt( 1/(w2 - w1) integral_w1^w2 |H|^2 dw ): the RMS of |H| over a band [rad/s], by adaptive
/// Simpson quadrature to rel_tol of the integral from `panels` equal panels (so that no peak
/// narrower than the band / panels is stepped over). NaN when |H| is not finite in the band.
double band_rms(const MagnitudeFn& f, double w1_rad_s, double w2_rad_s, double rel_tol, int panels);

}  // namespace ringtire::sweeps
