#pragma once
// Coefficients of the ring model's equations of motion, per circumferential order n.
//   Extensible ring, Fourier form:   Eqs. (3.2)-(3.9)   (rotating frame)
//   In-extensible ring, modal form:  Eqs. (4.3) and (4.8), Sections 4.1 and 4.2
// Every solver (natural frequencies, transfer functions, rolling contact) takes its coefficients
// from here, so a change of the pressure-term switch or a correction of a misprint is made once.

#include <ringtire/params.h>

namespace ringtire {

/// Extensible-ring stiffness of Eq. (3.3) for order n at speed Omega (rotating frame), [N/m^2].
/// K_n = [[k11, j k12], [-j k12, k22]] (k21 = -k12).
struct ExtensibleStiffness {
  double k11;
  double k22;
  double k12;
};
ExtensibleStiffness extensible_stiffness(const TireParams& p, PressureTerm pressure, int n,
                                         double Omega_rad_s);

/// In-extensible modal coefficients of order n, Section 4.1 (rotating) or 4.2 (non-rotating):
///   m_n = rhoA (1 + n^2)                                                       [kg/m]
///   g_n = -4 rhoA n Omega            (rotating),  g'_n = 2 n rhoA Omega (n^2 - 1) [kg/(m s)]
///   k_n = (EI n^2/R^4 + sigma0A/R^2)(1 - n^2)^2 - p0 b/R (1 - n^2) + kv + kw n^2
///         - rhoA (1 + n^2) Omega^2  (rotating),  - rhoA Omega^2 (1 - n^2)^2 (non-rotating) [N/m^2]
/// With PressureTerm::omitted the follower term -p0 b/R (1 - n^2) is left out.
struct InextensibleModal {
  double m;
  double g;
  double k;
};
InextensibleModal inextensible_modal(const TireParams& p, PressureTerm pressure, Frame frame, int n,
                                     double Omega_rad_s);
/// inextensible_modal for the orders n = n_begin .. n_end - 1 (index n - n_begin), in one
/// vectorised loop, non-rotating frame (Section 4.2): the same numbers.
void inextensible_modal_orders(const TireParams& p, PressureTerm pressure, int n_begin, int n_end,
                               double Omega_rad_s, double* m, double* g, double* k);

/// Wheel coefficients of the in-extensible modal equations (Sections 4.1/4.2), in the scaling of
/// the thesis: the n = 0 block (a_0, theta_r) divided by 2 pi R, the n = 1 block (a_1, b_1, x, z)
/// by pi R.
struct WheelModal {
  double m_r;   ///< Ir / (2 pi R)                                   [kg m]
  double k_r;   ///< kv R^2                                          [N]
  double k_0r;  ///< -kv R                                           [N/m]
  double m_a;   ///< m / (pi R)                                      [kg/m]
  double g_a;   ///< 2 m Omega / (pi R) (rotating), 0 (non-rotating)  [kg/(m s)]
  double k_a;   ///< kw + kv - m Omega^2/(pi R) (rotating), kw + kv (non-rotating) [N/m^2]
  double k_12;  ///< k12 = k23 = kw + kv                              [N/m^2]
};
WheelModal wheel_modal(const TireParams& p, Frame frame, double Omega_rad_s);

}  // namespace ringtire
