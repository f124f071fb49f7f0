#pragma once
// Parameter estimation of Section 8.2.3: the stiffnesses EI, kw, kv from three natural
// frequencies of the tire on a fixed wheel, Eq. (8.3). The in-extensible fixed-wheel frequency
// at Omega = 0 satisfies m_n omega_n^2 = k_n, and k_n is linear in (EI, kw, kv), so three orders
// give a 3x3 linear system. k_n is taken from solver/ring_coefficients (Section 4.1 with the
// follower pressure term, which equals the bracket of Eq. 8.3).

#include <array>

#include "solver/params.h"

namespace ringtire::report {

struct StiffnessEstimate {
  double EI_N_m2 = 0.0;
  double kw_N_per_m2 = 0.0;
  double kv_N_per_m2 = 0.0;
  bool ok = false;  ///< false when the three orders do not determine the stiffnesses
};

/// Solves Eq. (8.3) for the orders `n` with measured fixed-wheel frequencies `f_hz`, keeping the
/// geometry, density and pressure of `p`.
StiffnessEstimate estimate_stiffness(const TireParams& p, const std::array<int, 3>& n,
                                     const std::array<double, 3>& f_hz);

/// p with EI, kw, kv replaced by the estimate.
TireParams with_estimate(const TireParams& p, const StiffnessEstimate& e);

}  // namespace ringtire::report
