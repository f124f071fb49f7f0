#pragma once
// Data for the report section "Independent check" (direct solver vs modal n-series): the
// convergence table, the modal/direct overlay of the Case I/II/III functions and the finite patch
// against the point contact. Pure computation; the report code formats and plots.

#include <complex>
#include <string>
#include <vector>

#include <ringtire/direct.h>

namespace ringtire {

/// One row of the convergence table: the relative error of a function on grid M against the modal
/// extensible-ring sum (undamped, N = 400 orders + tail, generic synthesis), and the order observed
/// from this grid and the previous (coarser) one, log2(e_prev / e) for grids doubling (NaN on the
/// first grid).
struct ConvergenceRow {
  std::string function;   ///< H11 ... Hg3
  double omega_rad_s;     ///< frequency [rad/s]
  int grid;               ///< M [-]
  double rel_error;       ///< |direct - modal| / |modal| [-]
  double observed_order;  ///< [-]
};
/// grids must double (e.g. 360, 720, 1440); order-2 stencils. Undamped (lambda ignored) unless
/// `damped`: then both solvers carry the local dashpots of p.lambda (modal DampingModel::local,
/// direct relative_damping(p)).
std::vector<ConvergenceRow> direct_convergence_table(const TireParams& p, double Omega_rad_s,
                                                     const std::vector<double>& omegas_rad_s,
                                                     const std::vector<int>& grids,
                                                     const std::vector<std::string>& functions,
                                                     bool damped = false);

/// Static vertical force on the fixed axle per unit road displacement of a finite patch (Omega =
/// 0, wheel fixed) by a second formulation, independent of the finite differences: the Fourier
/// flexibility of the extensible ring, Eq. (3.3) summed over |n| <= orders, with the tread forces
/// q_w = -k2 (w - W cos psi), q_v = -kt (v + W sin psi) collocated at gauss_points Gauss-Legendre
/// points of the patch [N/m].
double patch_static_fz_fourier(const TireParams& p, const ContactPatch& patch, int gauss_points,
                               int orders);

/// The overlay: for each frequency the named functions by both solvers.
struct OverlayPoint {
  double omega_rad_s;
  std::vector<std::complex<double>> modal;   ///< same order as the names
  std::vector<std::complex<double>> direct;  ///< Richardson value of grids M/2 and M
  bool direct_ok = true;                     ///< false at a singular point (values NaN)
};
/// Undamped when `undamped`; otherwise the modal solver's local damping model against the direct
/// solver's relative_damping(p): the same dashpots, diagonal in n, so both model the same tire.
std::vector<OverlayPoint> direct_modal_overlay(const TireParams& p, double Omega_rad_s,
                                               const std::vector<double>& omegas_rad_s, int grid,
                                               const std::vector<std::string>& functions,
                                               bool undamped);

/// The finite patch against the point contact: Z/W and X/W (free axle, Case I), Fz/W and Fx/W
/// (fixed axle, Case II), with the direct solver's relative damping.
struct PatchComparisonPoint {
  double omega_rad_s;
  std::complex<double> patch_Z, patch_X, patch_Fz, patch_Fx;  ///< [-], [-], [N/m], [N/m]
  std::complex<double> point_Ha1, point_Ha2, point_Hb1, point_Hb2;
  bool ok = true;
};
std::vector<PatchComparisonPoint> patch_vs_point(const TireParams& p, double Omega_rad_s,
                                                 const std::vector<double>& omegas_rad_s,
                                                 const ContactPatch& patch, int grid);

}  // namespace ringtire
