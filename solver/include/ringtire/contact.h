#pragma once
// Rolling contact between the ring tire and a flat road: Gong (1993), Chapter 5.
//
// The wheel rotates at constant speed Omega with its centre fixed (x = z = theta_r = 0). The
// tread rubber is a bed of secondary radial springs k2 of thickness tau on the ring, free radius
// Rbar = R + tau. Angles phi are measured in space from the point below the wheel centre,
// positive towards the rear of the contact patch (the direction in which the tread moves), so
// the patch is [phi_f, phi_r] with phi_f < 0 < phi_r.
//
//   concentrated load Q_w at phi0, mode n excited at n Omega  Eqs. (5.3)-(5.9):
//       w(phi) = sum_n A'_n cos n(phi0 - phi + gamma_n) Q_w
//   distributed contact pressure q on [phi_f, phi_r]            Eqs. (5.10)-(5.11):
//       w(phi) = sum_n A'_n [alpha_n cos n(phi - gamma_n) + beta_n sin n(phi - gamma_n)]
//   tread law q = k2 (w + d0 - Rbar (1 - cos phi)) with d0 from (5.13): the 2N x 2N linear
//   system (5.12) for alpha_i, beta_i, i = 1..N, at given angles;
//   phi_f by false position so that the tread deformation vanishes at both edges (5.15);
//   phi_r by the secant method for a given deflection d0 (5.13) or load Fz = R alpha_1 (5.16a).
//
// All functions are free functions of immutable inputs with no shared state: they may be called
// concurrently from any number of threads. Misuse (out-of-range input) throws InputError; a
// numeric failure (no convergence, singular system) is returned as ContactStatus.

#include <string>
#include <vector>

#include <Eigen/Dense>

#include <ringtire/params.h>

namespace ringtire {

/// Settings of one contact computation (the tire itself, including lambda, k2 and tau, is in
/// TireParams).
struct ContactOptions {
  double Omega_rad_s = 0.0;   ///< rotating speed of the wheel [rad/s], >= 0
  int n_modes = 100;          ///< N: ring modes n = 1..N in the expansion [-], 2..500
  PressureTerm pressure = PressureTerm::follower;  ///< follower term in k_n (Section 4.1)
  int max_iterations = 60;    ///< limit for each of the secant and false-position iterations [-]
  double tolerance = 1e-10;   ///< relative tolerance: |kappa(phi_f)| <= tol Rbar (1 - cos phi_r),
                              ///< |d0 - d0*| <= tol d0*, |Fz - Fz*| <= tol Fz* [-]

  /// Throws InputError naming the option (or the parameter), its value, unit and allowed range;
  /// also when the rotating-frame stiffness k_n of some order n <= N is not positive at this
  /// speed (c_n = 2 lambda sqrt(m_n k_n) is then undefined) or the ring has no stiffness at n = 1.
  void validate(const TireParams& p) const;
};

/// Response of the ring (fixed wheel, rotating frame) to a unit concentrated radial load, per
/// order n = 0..N, tangential load ratio mu = 0 (Section 5.4). Index n; the n = 0 entries are 0.
struct ModalResponse {
  std::vector<double> A_prime_m2_per_N;  ///< A'_n of Eq. (5.9): w per unit Q_w [m^2/N] (< 0)
  std::vector<double> phase_rad;         ///< n gamma_n of Eq. (5.7), in [0, pi) [rad]
  [[nodiscard]] int n_modes() const { return static_cast<int>(A_prime_m2_per_N.size()) - 1; }
  /// gamma_n, the spatial phase lag of order n (n >= 1) [rad].
  [[nodiscard]] double gamma_rad(int n) const { return phase_rad[n] / n; }
  /// |A_n| of Eq. (5.7) per unit Q_w, the amplitude of v of order n (Fig. 5.3) [m^2/N].
  [[nodiscard]] double A_abs_m2_per_N(int n) const;
};

/// The largest vertical load accepted [N] (ten times a truck tire's).
inline constexpr double kMaxContactLoad_N = 1e7;
/// The one check of a contact problem's input, for `ringtire contact` and the sweep quantities
/// alike: options.validate(p), then the given tire deflection 0 < d0 < R + tau [m]
/// (by_load = false) or vertical load 0 < Fz <= kMaxContactLoad_N [N] (by_load = true).
/// InputError naming the value, its unit and the allowed range.
void validate_contact_input(const TireParams& p, const ContactOptions& options, bool by_load,
                            double value);

/// Eqs. (5.7)-(5.9) for n = 0..options.n_modes (validates options against p).
ModalResponse concentrated_load_response(const TireParams& p, const ContactOptions& options);

/// The linear system (5.12), [A B; C D] {alpha; beta} = {E; F}, unknowns alpha_1..alpha_N,
/// beta_1..beta_N. Matrix entries in [m^2/N], right-hand side in [m].
struct ContactSystem {
  Eigen::MatrixXd matrix;
  Eigen::VectorXd rhs;
};
/// Assembles (5.12) by the printed closed forms a_ij .. f_i for contact angles phi_f < phi_r.
ContactSystem assemble_contact_system(const ModalResponse& modal, double Rbar_m,
                                      double k2_N_per_m2, double phi_f_rad, double phi_r_rad);

/// The Fourier coefficients of the contact pressure (5.11) for given angles; they define w, v, q
/// everywhere. alpha[i-1] = alpha_i, beta[i-1] = beta_i [N/m].
struct ContactCoefficients {
  double phi_f_rad = 0.0;
  double phi_r_rad = 0.0;
  std::vector<double> alpha_N_per_m;
  std::vector<double> beta_N_per_m;
};

/// Eq. (5.10): radial displacement of the ring at phi [m].
double radial_displacement_m(const ModalResponse& modal, const ContactCoefficients& c,
                             double phi_rad);
/// Eq. (5.7) integrated over the patch: tangential displacement of the ring at phi [m].
double tangential_displacement_m(const ModalResponse& modal, const ContactCoefficients& c,
                                 double phi_rad);

enum class ContactStatus {
  converged,            ///< all iterations met the tolerance
  front_not_converged,  ///< false position for phi_f (5.15) failed (no bracket or no convergence)
  rear_not_converged,   ///< secant iteration for phi_r (5.13)/(5.16a) failed
  singular_system,      ///< the system (5.12) is singular at some iterate
};
const char* to_string(ContactStatus s);

/// Count and final residual of one iteration.
struct IterationReport {
  int iterations = 0;     ///< evaluations of the residual [-]
  double residual = 0.0;  ///< final residual: [m] for phi_f and d0, [N] for Fz
};

/// The tread constraint (5.14), 0 <= kappa < tau on the patch, checked on a grid.
struct TreadCheck {
  bool ok = true;
  double kappa_min_m = 0.0;     ///< smallest tread compression on the patch [m]
  double phi_at_min_rad = 0.0;
  double kappa_max_m = 0.0;     ///< largest tread compression on the patch [m]
  double phi_at_max_rad = 0.0;
};

struct ContactSolution {
  ContactStatus status = ContactStatus::converged;
  std::string message;            ///< empty when converged; otherwise what failed and where
  TireParams params;              ///< the tire the solution belongs to
  ContactOptions options;
  ModalResponse modal;
  ContactCoefficients coefficients;
  double Rbar_m = 0.0;            ///< R + tau [m]
  double phi_f_rad = 0.0;         ///< front contact angle (< 0) [rad]
  double phi_r_rad = 0.0;         ///< rear contact angle (> 0) [rad]
  double contact_length_m = 0.0;  ///< horizontal distance between the edges of the deformed
                                  ///< tread, (Rbar + w) sin phi at phi_r minus at phi_f [m]
  double d0_m = 0.0;              ///< tire deflection, Eq. (5.13) [m]
  double Fz_N = 0.0;              ///< vertical axle force R alpha_1, Eq. (5.16a) [N]
  double Fx_N = 0.0;              ///< longitudinal force -R beta_1, Eq. (5.16b) [N]
  IterationReport rear;           ///< secant on phi_r (zero iterations when phi_r was given)
  IterationReport front;          ///< false position on phi_f at the final phi_r
  int front_iterations_total = 0; ///< false-position evaluations over all phi_r iterates [-]
  TreadCheck tread;               ///< constraint (5.14)
  std::vector<std::string> warnings;  ///< e.g. constraint (5.14) violated
};

/// Both angles given: solves (5.12) only; (5.15) is not enforced.
ContactSolution solve_contact_angles(const TireParams& p, const ContactOptions& options,
                                     double phi_f_rad, double phi_r_rad);
/// phi_r given (0 < phi_r < pi/2); phi_f from (5.15) by false position, initial guess (5.19).
ContactSolution solve_contact_rear_angle(const TireParams& p, const ContactOptions& options,
                                         double phi_r_rad);
/// Deflection given (0 < d0 < Rbar); phi_r by the secant method from (5.17).
ContactSolution solve_contact_deflection(const TireParams& p, const ContactOptions& options,
                                         double d0_m);
/// Vertical load given (Fz > 0); phi_r by the secant method from (5.18).
ContactSolution solve_contact_load(const TireParams& p, const ContactOptions& options,
                                   double Fz_N);

/// Contact pressure (5.2) at phi: k2 kappa on [phi_f, phi_r], 0 outside [N/m].
double contact_pressure_N_per_m(const ContactSolution& s, double phi_rad);
/// Tread compression kappa = w + d0 - Rbar (1 - cos phi), Eq. (5.1) (meaningful on the patch) [m].
double tread_compression_m(const ContactSolution& s, double phi_rad);

/// q, w, v around the whole ring on n_points equally spaced angles in [-pi, pi).
struct ContactProfile {
  std::vector<double> phi_rad;
  std::vector<double> q_N_per_m;
  std::vector<double> w_m;
  std::vector<double> v_m;
};
/// The most points a profile may have, for every front end.
inline constexpr int kMaxProfilePoints = 1000000;
/// q, w, v at n_points angles on [-pi, pi): phi_k = -pi + 2 pi k / n_points.
ContactProfile contact_profile(const ContactSolution& s, int n_points);
/// The same on [phi_first, phi_last] (n_points >= 2, both ends included), e.g. the patch.
ContactProfile contact_profile(const ContactSolution& s, double phi_first_rad,
                               double phi_last_rad, int n_points);

}  // namespace ringtire
