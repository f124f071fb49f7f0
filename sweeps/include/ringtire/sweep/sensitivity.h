#pragma once
// Sensitivity estimators over the responses of a sweep design (pure functions, no I/O):
//
//   Morris (1991) elementary effects of the trajectories of a `morris` design: mu, mu* (the mean
//   of |EE|, Campolongo, Cariboni & Saltelli 2007) and sigma;
//   Sobol' indices of a `saltelli` design: first order S_i by Saltelli et al. (2010), Comput.
//   Phys. Commun. 181:259, Table 2 (b) (with f_B centred on the mean response, Sobol' 2001),
//   total ST_i by Jansen (1999), Table 2 (f), with
//   percentile bootstrap confidence intervals (Efron & Tibshirani 1993; Archer, Saltelli &
//   Sobol' 1997), seeded and the same on every platform;
//   a linear or quadratic response surface fitted by least squares, with R^2;
//   derivative-based global sensitivity measures nu_i = E[(df/dx_i)^2] (Sobol' & Kucherenko
//   2009, Math. Comput. Simul. 79:3009) with the upper bound of the total index they give for a
//   uniform input, S_T,i <= (b_i - a_i)^2 nu_i / (pi^2 D) (ibid.; Lamboni et al. 2013, Math.
//   Comput. Simul. 87:45, with the Poincare constant (b - a)^2 / pi^2 of the uniform law).
// The inputs are unit coordinates u in [0, 1] per factor (Design::unit_values), so that an
// elementary effect or a linear coefficient is the change of the response over a factor's whole
// range. Responses that are not finite (a singular point) are left out: a trajectory step, or a
// row of the Saltelli blocks, that touches one.
//
// docs/sensitivity.md states each estimator.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace ringtire::sweeps {

struct MorrisIndices {
  std::vector<double> mu;            ///< mean elementary effect per factor [response unit]
  std::vector<double> mu_star;       ///< mean |elementary effect| [response unit]
  std::vector<double> sigma;         ///< standard deviation of the effects (n - 1) [response unit]
  std::vector<std::size_t> effects;  ///< finite effects per factor (at most r)
};

/// The elementary effects of r trajectories of k + 1 points each (points t (k + 1) .. t (k + 1)
/// + k, as the morris design lays them out): `unit_x` row-major [r (k + 1), k], `y` the response.
/// An effect is (y_j - y_(j-1)) / (u_j - u_(j-1)) of the one factor that moved (Morris 1991,
/// Eq. (1)), in response units per unit range. std::invalid_argument for a layout that is not
/// of trajectories (a step that moves no factor or several).
MorrisIndices morris_indices(std::span<const double> unit_x, std::span<const double> y,
                             std::size_t k, std::size_t trajectories);

struct BootstrapOptions {
  std::size_t resamples = 1000;  ///< B, 0: no intervals
  double confidence = 0.95;      ///< the interval's level, in (0, 1)
  std::uint64_t seed = 1;        ///< the resampling's random stream
};

struct SobolIndices {
  std::vector<double> S1, ST;           ///< first-order and total indices [-]
  std::vector<double> S1_low, S1_high;  ///< percentile bootstrap interval of S1 (NaN: none)
  std::vector<double> ST_low, ST_high;  ///< the same for ST
  double variance = 0.0;                ///< of the A and B responses [response unit^2]
  std::size_t rows = 0;                 ///< rows of the blocks used (finite in every block)
};

/// The indices of a saltelli design's responses `y`: N (k + 2) values, blocks of N in the order
/// A, B, AB_1 .. AB_k. std::invalid_argument for a size that is not N (k + 2) or bad options;
/// with fewer than 2 finite rows or zero variance the indices are NaN.
SobolIndices sobol_indices(std::span<const double> y, std::size_t k,
                           const BootstrapOptions& bootstrap = {});

struct ResponseSurface {
  int order = 1;                     ///< 1: linear, 2: quadratic
  std::vector<std::string> terms;    ///< "1", "x1", "x1*x2", "x1^2" (factor numbers from 1)
  std::vector<double> coefficients;  ///< per term [response unit]
  double r2 = 0.0;                   ///< coefficient of determination [-]
  double r2_adjusted = 0.0;          ///< R^2 adjusted for the number of terms [-]
  std::size_t points = 0;            ///< finite points fitted
};

/// Least squares (column-pivoting QR) of y over 1, u_i (and u_i u_j, i <= j, for order 2):
/// `unit_x` row-major [n, k]. std::invalid_argument for an order other than 1 or 2, or fewer
/// finite points than terms.
ResponseSurface fit_response_surface(std::span<const double> unit_x, std::span<const double> y,
                                     std::size_t k, int order);

struct DgsmIndices {
  std::vector<double> nu;                     ///< E[(df/dx_i)^2] [(response unit / x unit)^2]
  std::vector<double> nu_low, nu_high;        ///< percentile bootstrap interval of nu (NaN: none)
  std::vector<double> bound;                  ///< (b_i - a_i)^2 nu_i / (pi^2 D) >= S_T,i [-]
  std::vector<double> bound_low, bound_high;  ///< the same for the bound
  double variance = 0.0;                      ///< D of the responses [response unit^2]
  std::size_t points = 0;                     ///< points used (response and gradient finite)
};

/// The DGSM of a random or quasi-random design of n points: `gradient` row-major [n, k] holds
/// df/dx_i at each point, `y` the response, `range` the width b_i - a_i of each factor's
/// uniform law (in the units of x_i). Points with a non-finite response or derivative are left
/// out. std::invalid_argument for sizes that do not match or bad options; with fewer than 2
/// finite points, or zero variance, the bound is NaN.
DgsmIndices dgsm_indices(std::span<const double> gradient, std::span<const double> y,
                         std::span<const double> range, const BootstrapOptions& bootstrap = {});

/// The percentile q in [0, 1] of `values` (sorted in place), linearly interpolated between
/// order statistics (Hyndman & Fan 1996, definition 7).
double percentile(std::vector<double>& values, double q);

}  // namespace ringtire::sweeps
