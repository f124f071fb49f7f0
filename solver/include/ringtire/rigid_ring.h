#pragma once
// The rigid-ring equivalent of the flexible ring (in-plane), as MF-Swift-type tire models and
// Project Chrono's .tir readers parametrize the belt: a rigid belt (mass, pitch inertia) on the
// sidewall springs of the rim, and a residual spring between the belt and the contact point that
// stands for the deformation of the flexible modes.
//
// From the thesis's own low orders (Gong 1993, Sections 4.1/4.2, in-extensible ring):
//   n = 1, a_1 = belt translation:  m'_1 = 2 rhoA, k'_1 = kv + kw on the scale pi R, so
//          BELT_MASS = 2 pi R rhoA, translational sidewall stiffness pi R (kw + kv)
//   n = 0, a_0 = R theta_b:         m'_0 = rhoA, k'_0 = kv on the scale 2 pi R, so
//          BELT_IYY = 2 pi R^3 rhoA, rotational sidewall stiffness 2 pi R^3 kv
//   (the pressure and speed terms of k'_0, k'_1 cancel in the non-rotating frame, Section 4.2)
//   rim fixed: FREQ_LONG = sqrt(k'_1/m'_1), FREQ_WINDUP = sqrt(k'_0/m'_0) (the fixed-wheel n = 1, 0
//   frequencies of Ch. 3 at Omega = 0); Eq. (4.9) c'_n = 2 lambda sqrt(m'_n k'_n): ratio lambda.
// The orders n >= 2 are reduced to their contact-point receptance H(s) (Eq. 6.13, psi = 0),
// expanded in s = j omega: H = H0 + H1 s + H2 s^2 + O(s^3), H0 = diag(C0v, C0w) the static
// compliance, H1 = [[Dv, G], [-G, Dw]] the damping and gyroscopic rates, H2 the omega^2 terms.
//   static residual:  H ~ H0 + H1 s (springs, series dampers, additive gyroscopic rate);
//   dynamic residual: H ~ (K + B s + M s^2)^-1, the matrix Pade [0/1] in s of the same series:
//     K = H0^-1, B = -K H1 K (the same dampers, the gyroscopic coupling Gamma = -G Kv Kw),
//     M = K (H1 K H1 - H2) K taken for the undamped terms: Mv = Kv^2 (C2v - G^2 Kw),
//     Mw = Kw^2 (C2w - G^2 Kv), C2 = sum of (m'_n + g'_n^2/k'_n)/k'_n^2 (weights 1, n^2);
//   one residual mode per direction (stiffness K, mass M, damper, gyroscopic coupling) driven by
//   the contact force in series with the belt: 2 DOF per direction with the belt. Its statics,
//   damping and gyroscopic rates and its omega^2 terms are those of the flexible ring.
//   matched at omega_m (the default, omega_m = 2 pi FREQ_LONG, at most 0.9 x the lowest
//   frequency of n >= 2): K, B and Gamma as above (the statics, dampers and low-frequency
//   gyroscopic rate), the masses such that the undamped mode's direct receptances equal those of
//   the undamped flexible residual at omega_m, A = H11(j omega_m), D = H22(j omega_m) of
//   Eq. (6.13): with det = Zv Zw - omega_m^2 Gamma^2 the positive root of
//   A D det^2 - det - omega_m^2 Gamma^2 = 0, Mv = (Kv - D det) / omega_m^2 and
//   Mw = (Kw - A det) / omega_m^2,
//   which tend to the moments above as omega_m -> 0. Near the first Case II resonance the mode is
//   then the orders n >= 2 themselves, not their expansion about 0 Hz.
//
// Static stiffnesses at the nominal load FNOMIN: vertical dFz/dd0 of the Ch. 5 contact model
// (Eqs. 5.12-5.16); longitudinal: the point-input static stiffness of the ring at the contact
// point with the rim locked (translation and rotation), since the Ch. 5 tread has radial springs
// only (docs/exchange.md).
//
// Pure computation: no I/O. Misuse throws InputError; every field carries its unit.

#include <ringtire/contact.h>
#include <ringtire/params.h>
#include <ringtire/transfer.h>

namespace ringtire {

/// How the orders n >= 2 enter at the contact point: static, a spring and a series damper per
/// direction; dynamic, one residual mode per direction (spring, damper, mass, gyroscopic coupling).
enum class ResidualModel { static_, dynamic };
const char* to_string(ResidualModel v);  ///< "static", "dynamic"

/// Where the dynamic residual mode takes the flexible ring's residual receptance of n >= 2: at the
/// rim-fixed belt frequency FREQ_LONG (the default), at a given frequency, or by the omega^2
/// moments at omega = 0 (the matrix Pade [0/1]; the limit of a match frequency -> 0).
enum class ResidualMatch { belt_frequency, frequency, moments };
const char* to_string(ResidualMatch v);  ///< "belt", "frequency", "moments"

struct RigidRingOptions {
  double Omega_rad_s = 0.0;  ///< rotating speed [rad/s], [0, 1e4]
  /// The nominal load FNOMIN [N], (0, kMaxContactLoad_N]; 0 = the default kDefaultNominalLoad_N.
  double Fz_nominal_N = 0.0;
  /// Apply the sidewall-mass correction of Eqs. (8.4)/(8.5) to the rim (needs mt > 2 pi R rhoA).
  bool sidewall_correction = false;
  /// thesis: dampers to ground (Eq. 4.9); relative: dampers in parallel with the sidewall springs.
  DampingModel damping = DampingModel::thesis;
  PressureTerm pressure = PressureTerm::follower;
  int contact_modes = 100;  ///< N of the Ch. 5 contact expansion [-], 2..500
  ResidualModel residual = ResidualModel::dynamic;  ///< the residual of the orders n >= 2
  ResidualMatch match = ResidualMatch::belt_frequency;  ///< how the dynamic residual is matched
  /// ResidualMatch::frequency: the match frequency [Hz], (0, 0.9 x the lowest undamped frequency
  /// of the orders n >= 2 at the contact point]
  double match_frequency_hz = 0.0;
  /// Throws InputError naming the option, its value, unit and allowed range.
  void validate(const TireParams& params) const;
};

/// The default nominal load of every preset [N]: a passenger-car tire's (the bohm tire carries
/// it at about 18 mm deflection, docs/contact.md).
inline constexpr double kDefaultNominalLoad_N = 3000.0;
/// The highest match frequency, as a fraction of the lowest undamped frequency of the orders
/// n >= 2: nearer to that pole the residual receptance, and so the mode's mass, grows without
/// bound.
inline constexpr double kMaxMatchFraction = 0.9;
/// The highest order summed in the residual; beyond it the terms of the vertical compliance,
/// n^2 / k'_n ~ R^4 / (EI n^4), add R^4 / (3 EI N^3), about 1e-10 of the sum at the presets.
inline constexpr int kResidualOrders = kTailOrders;

struct RigidRingParams {
  TireParams tire;  ///< the tire the numbers belong to (with the sidewall correction if asked)
  RigidRingOptions options;

  // [INERTIA]
  double belt_mass_kg = 0.0;    ///< BELT_MASS = 2 pi R rhoA [kg]
  double belt_Iyy_kg_m2 = 0.0;  ///< BELT_IYY = 2 pi R^3 rhoA [kg m^2]
  double rim_mass_kg = 0.0;     ///< MASS: the wheel m (Eq. 8.5 if corrected) [kg]
  double rim_Iyy_kg_m2 = 0.0;   ///< IYY: the wheel Ir (Eq. 8.4 if corrected) [kg m^2]

  // the belt on the rim (rim fixed)
  double k_long_N_per_m = 0.0;          ///< translational sidewall stiffness pi R (kw + kv) [N/m]
  double k_windup_N_m_per_rad = 0.0;    ///< rotational sidewall stiffness 2 pi R^3 kv [N m/rad]
  double omega_long_rad_s = 0.0;        ///< sqrt(k_long / belt_mass) [rad/s]
  double omega_windup_rad_s = 0.0;      ///< sqrt(k_windup / belt_Iyy) [rad/s]
  double freq_long_hz = 0.0;            ///< FREQ_LONG [Hz]
  double freq_windup_hz = 0.0;          ///< FREQ_WINDUP [Hz]
  double damp_long = 0.0;               ///< DAMP_LONG, damping ratio of the n = 1 belt mode [-]
  double damp_windup = 0.0;             ///< DAMP_WINDUP, damping ratio of the n = 0 mode [-]
  double c_long_N_s_per_m = 0.0;        ///< belt translation damper 2 zeta sqrt(k m) [N s/m]
  double c_windup_N_m_s_per_rad = 0.0;  ///< belt rotation damper [N m s/rad]
  /// thesis: the rim's own rotational damper to ground, 2 lambda sqrt(Ir k_windup) (Eq. 4.9a);
  /// relative: 0 (the belt dampers act between belt and rim) [N m s/rad]
  double c_rim_N_m_s_per_rad = 0.0;
  bool dampers_to_ground = true;  ///< thesis damping: belt and rim dampers act on ground

  // residual of the orders n >= 2 at the contact point (v tangential, w radial)
  double residual_compliance_long_m_per_N = 0.0;  ///< H11 of n >= 2 at omega = 0 [m/N]
  double residual_compliance_vert_m_per_N = 0.0;  ///< H22 of n >= 2 at omega = 0 [m/N]
  double residual_stiffness_long_N_per_m = 0.0;   ///< 1 / residual_compliance_long [N/m]
  double residual_stiffness_vert_N_per_m = 0.0;   ///< 1 / residual_compliance_vert [N/m]
  /// dampers in series form: H_ii = C_i + j omega D_i  ->  c_i = -D_i / C_i^2 [N s/m]
  double residual_damping_long_N_s_per_m = 0.0;
  double residual_damping_vert_N_s_per_m = 0.0;
  /// dynamic residual: the residual mode masses Mv, Mw (0 for the static residual) [kg]
  double residual_mass_long_kg = 0.0;
  double residual_mass_vert_kg = 0.0;
  /// dynamic residual: Gamma = -G Kv Kw, the mode's force Gamma s w on v and -Gamma s v on w
  /// (0 for the static residual, which adds G s to the receptance instead) [N s/m]
  double residual_gyro_coupling_N_s_per_m = 0.0;
  /// dynamic residual: the frequency where the mode equals the flexible ring's residual
  /// receptance (0 for the moments and the static residual) [rad/s]
  double residual_match_omega_rad_s = 0.0;
  /// the lowest undamped frequency of the orders n >= 2 in the non-rotating frame, min over n of
  /// the smaller root of k'_n - m'_n omega^2 = +-g'_n omega (Eq. 6.8) [rad/s]
  double residual_lowest_omega_rad_s = 0.0;
  /// dynamic residual: sqrt(K / M) of each residual mode (0 for the static residual) [rad/s]
  double residual_omega_long_rad_s = 0.0;
  double residual_omega_vert_rad_s = 0.0;
  /// gyroscopic rate of n >= 2 (0 at Omega = 0): H12 = j omega gyro, H21 = -j omega gyro [m s/N]
  double residual_gyro_m_s_per_N = 0.0;

  // static stiffnesses
  double Fz_nominal_N = 0.0;                      ///< FNOMIN [N]
  double d0_nominal_m = 0.0;                      ///< deflection at FNOMIN, Ch. 5 [m]
  double vertical_stiffness_N_per_m = 0.0;        ///< dFz/dd0 at FNOMIN, Ch. 5 [N/m]
  double longitudinal_stiffness_N_per_m = 0.0;    ///< rim locked, point input at G [N/m]
  double point_vertical_stiffness_N_per_m = 0.0;  ///< rim fixed, point input at G [N/m]
};

/// The rigid-ring parameters of the in-extensible ring (the extensible ring's n = 0, 1 blocks are
/// not rigid-body blocks, so the ring type is no option). InputError for bad options; a failed
/// Ch. 5 contact solution throws Error naming the load or deflection.
RigidRingParams rigid_ring_params(const TireParams& params, const RigidRingOptions& options);

}  // namespace ringtire
