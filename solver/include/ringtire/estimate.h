#pragma once
// Estimation of the stiffnesses EI, kw, kv from measured natural frequencies of a tire on a fixed
// wheel at Omega = 0 (thesis Ch. 8). Eq. (8.3), squared, is linear in the unknowns:
//   rhoA (1 + n^2) omega_n^2 - P_n = EI n^2 (n^2 - 1)^2 / R^4 + kw n^2 + kv,
// with the pressure contribution P_n = -p0 b/R n^2 (1 - n^2) (follower term, Eq. 8.3) or
// p0 b/R (1 - n^2)^2 (follower term omitted). Three distinct orders give the thesis's 3x3 solve;
// more give a least-squares fit.

#include <span>
#include <vector>

#include <ringtire/params.h>

namespace ringtire {

struct MeasuredFrequency {
  int n = 0;          ///< circumferential order
  double f_hz = 0.0;  ///< measured natural frequency [Hz]
};

struct EstimateOptions {
  PressureTerm pressure = PressureTerm::follower;
  /// Largest accepted condition number of the column-equilibrated design matrix. A relative error
  /// e in the measured omega^2 may become up to (condition number) x e in the estimates; the
  /// thesis's choice n = 0, 5, 6 has 8.8, three adjacent orders around n = 50 have 3e3.
  double max_condition = 1e3;
};

struct EstimateResult {
  double EI = 0.0;  ///< bending stiffness [N m^2]
  double kw = 0.0;  ///< radial foundation stiffness [N/m^2]
  double kv = 0.0;  ///< tangential foundation stiffness [N/m^2]
  /// 2-norm condition number of the design matrix with unit-norm columns [-].
  double condition_number = 0.0;
  /// Root-mean-square relative frequency residual over the fitted modes [-] (0 for 3 modes).
  double rms_relative_residual = 0.0;
};

/// Fits EI, kw, kv (all other parameters from p). Throws InputError for fewer than 3 modes, a
/// duplicate or negative n, a non-positive or non-finite frequency, an ill-conditioned set, or a
/// fit with a negative stiffness.
EstimateResult estimate_stiffness(const TireParams& p, std::span<const MeasuredFrequency> measured,
                                  const EstimateOptions& opt = {});

/// The fixed-wheel, non-rotating natural frequency of order n, Eq. (8.3) [Hz].
double fixed_wheel_frequency_hz(const TireParams& p, PressureTerm pressure, int n);

}  // namespace ringtire
