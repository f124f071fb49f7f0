#pragma once
// The cleat test of Gong 1993, Section 7.3.2: the tire rolls at the drum (road) speed v over a
// road profile z(x) with its axle fixed (Case II of Table 7.1, V = X = Z = 0); the road input is
// the radial displacement W at the contact point G (point contact), W(t) = -z(v t) (W points
// outwards, i.e. down, at G). The axle forces and the wheel's angular speed follow from the
// Case II functions by the FFT:
//   Eq. (7.17): F_z(omega) = H_beta1(omega) W(omega)
//   Eq. (7.18): F_x(omega) = H_beta2(omega) W(omega)
//   Eq. (7.19): Theta_r(omega) = H_beta3(omega) W(omega), the angular speed j omega Theta_r
// F_z, F_x there are the reactions that hold the axle; the results here are the forces the tire
// exerts on the axle, -F = H_beta z: F_z > 0 is a rise of the wheel load (a road rising by z
// gives H_beta1(0) z > 0, the static stiffness times z).
// with the transfer functions of the rotating tire at Omega = v / R_eff.
//
// Record (docs/cleat.md): the road arrives after a lead of kLeadSamples samples; the record is
// doubled until the response in its last tenth is below settle_tolerance of its peak, so the
// periodic (FFT) response equals the transient one: the record starts and ends at rest and no
// window is needed on a cleat (a sampled profile is tapered to the level road by RoadProfile).
// Each road sample is the profile's mean over its interval v dt (a box filter against aliasing of
// the cleat's edges). The sampling frequency is 2 f_max, f_max from v, the profile's shortest
// feature and the resonances.

#include <string>
#include <vector>

#include <ringtire/direct.h>
#include <ringtire/params.h>
#include <ringtire/road.h>
#include <ringtire/transfer.h>

namespace ringtire {

/// Samples of the level road before the profile arrives [-].
inline constexpr int kLeadSamples = 64;
/// The longest record [samples] (2^24: 16 M samples, ~0.8 GB of spectra).
inline constexpr int kMaxCleatSamples = 1 << 24;
/// The highest frequency the default f_max rule goes to [Hz].
inline constexpr double kMaxCleatFrequency_Hz = 20000.0;

struct CleatOptions {
  double speed_m_s = 10.0;  ///< drum (road) speed v [m/s], (0, 100]
  /// Effective rolling radius R_eff [m], Omega = v / R_eff; 0: the ring radius R.
  double rolling_radius_m = 0.0;
  /// Highest frequency of the record [Hz]; 0: max(f_resonance_hz, road_harmonics v / feature),
  /// up to kMaxCleatFrequency_Hz.
  double f_max_hz = 0.0;
  /// The highest resonance the record must resolve with its harmonics [Hz] (the default f_max
  /// covers it), (0, 20000].
  double f_resonance_hz = 600.0;
  /// Road harmonics v / (shortest feature) that the default f_max covers [-], [1, 100].
  double road_harmonics = 8.0;
  /// The response in the last tenth of the record must be below this fraction of its peak
  /// [-], (0, 0.1].
  double settle_tolerance = 1e-4;
  /// The record stops doubling once it has at least this many samples [samples],
  /// [1024, kMaxCleatSamples]; it is then kept and its settle_residual reported.
  int max_samples = kMaxCleatSamples;
  /// The shortest record after the profile has passed [s], (0, 100].
  double settle_s = 0.25;
  FrfOptions frf;  ///< model of the transfer functions (Omega is set from v)
  /// Throws InputError naming the field, its value, unit and allowed range.
  void validate(const TireParams& p) const;
  /// Omega = v / R_eff [rad/s].
  [[nodiscard]] double Omega_rad_s(const TireParams& p) const;
};

/// The record as chosen (printed by the CLI).
struct CleatGrid {
  int samples = 0;               ///< N, a power of two [-]
  double dt_s = 0.0;             ///< sampling interval 1 / (2 f_max) [s]
  double duration_s = 0.0;       ///< N dt [s]
  double f_max_hz = 0.0;         ///< Nyquist frequency [Hz]
  double df_hz = 0.0;            ///< resolution 1 / (N dt) [Hz]
  double t_arrival_s = 0.0;      ///< the profile's start reaches the contact point [s]
  double t_passed_s = 0.0;       ///< the profile's end has passed the contact point [s]
  double settle_residual = 0.0;  ///< max |response| in the last tenth / peak [-]
  int doublings = 0;             ///< times the record was doubled to end at rest [-]
};

struct CleatResponse {
  CleatGrid grid;
  double Omega_rad_s = 0.0;    ///< wheel speed v / R_eff [rad/s]
  std::vector<double> t_s;     ///< time [s]
  std::vector<double> road_m;  ///< road height under the contact point z(v t) [m]
  std::vector<double> Fz_N;    ///< dynamic vertical force of the tire on the axle, H_beta1 z [N]
  std::vector<double> Fx_N;    ///< dynamic longitudinal force on the axle, H_beta2 z [N]
  std::vector<double> dOmega_rad_s;  ///< change of the wheel's angular speed, j omega H_beta3 W
                                     ///< [rad/s]
  /// One-sided spectra at f_k = k df, k = 0..N/2: |FFT| dt, the amplitude densities [unit s].
  std::vector<double> f_hz;
  std::vector<double> road_spectrum_m_s, Fz_spectrum_N_s, Fx_spectrum_N_s;
  bool finite = true;  ///< false when a transfer function was not finite on the grid
};

/// The Case II response to the profile with point contact (Eqs. 7.17-7.19).
CleatResponse cleat_point_contact(const TireParams& p, const RoadProfile& road,
                                  const CleatOptions& options);

/// The same with the Case II functions of the direct solver (the finite-difference extensible
/// ring, DirectOptions, its Omega set from v): the frequency-domain counterpart of
/// integrate_cleat_newmark on the same discrete model. One sparse factorization per frequency.
CleatResponse cleat_point_contact_direct(const TireParams& p, const RoadProfile& road,
                                         const CleatOptions& options, DirectOptions direct);

/// Enveloping through the finite contact patch of the direct solver (its tread springs on the
/// patch cells, DirectModel with a ContactPatch; Section 9.2): every cell i sees the road height
/// at its own position, x_i = -(R + tau) sin psi_i ahead of the contact point (psi_i the cell's
/// angle from the patch centre, positive towards the rear), so with the fixed axle
///   F(omega) = sum_i H_i(omega) Z(omega) e^{j omega x_i / v},
/// H_i the axle force per unit road displacement under cell i alone. The outputs are as
/// CleatResponse's (dOmega from the fixed-axle Theta_r of the cells). By linearity one
/// factorization and one solve with the delayed loads of all cells per frequency.
CleatResponse cleat_patch_contact(const TireParams& p, const RoadProfile& road,
                                  const CleatOptions& options, DirectOptions direct,
                                  const ContactPatch& patch);

/// Enveloping with the modal ring (Section 9.2's extension of Eq. 6.10): the ring of
/// options.frf (in-extensible or extensible, its damping model, Omega from v) with the tread
/// springs of `patch` on the cells of patch_shares(patch, grid, R). Per frequency, the free
/// system's T(phi_i, phi_j) of Eq. (6.10) between the cells (its ring block depends on
/// phi_i - phi_j only: one n-series per cell offset) is reduced to the fixed axle (x = z = 0, the
/// wheel free to turn: T = 0),
///   R_ij = T_rr(phi_i, phi_j) - T_rw(phi_i) T_ww^-1 T_wr(phi_j)   (2 x 2, v and w),
/// and the tread forces p (stacked per cell: p_v, p_w) of the road displacement W = -Z under the
/// cells follow from
///   (I + K_c R) p = (g_i e^{j omega x_i / v})_i W(omega),
/// K_c = diag(kt L_i, k2 L_i) (kt = 0 for a free tangential tread),
/// g_i = (-kt L_i sin psi_i, k2 L_i cos psi_i) (the direct model's road_load). The axle reactions
/// are -T_ww^-1 sum_j T_wr(phi_j) p_j. Outputs as cleat_patch_contact's; one cell on stiff tread
/// gives the point contact of Eqs. (7.17)-(7.19). The lowest bins are evaluated at
/// 1e-4 sqrt((kw + kv + EI / R^4) / rhoA), where the reduction keeps its digits. grid in
/// [kDirectGridMin, kDirectGridMax], at most 500 cells on the patch (InputError naming grid): one
/// dense solve of 2 x cells unknowns per frequency.
CleatResponse cleat_patch_contact_modal(const TireParams& p, const RoadProfile& road,
                                        const CleatOptions& options, const ContactPatch& patch,
                                        int grid);

/// A cell of the direct model's contact patch: a node that carries a share of the road load
/// (DirectModel::road_load) and its position ahead of the contact point, x = -(R + tau) sin psi,
/// psi the node's angle from the patch centre (positive towards the rear) [m].
struct PatchCell {
  int node = 0;
  double psi_rad = 0.0;    ///< angle from the patch centre, positive towards the rear [rad]
  double x_ahead_m = 0.0;  ///< [m]
};
/// The cells of a model with a patch, in node order (empty without a patch).
std::vector<PatchCell> patch_cells(const DirectModel& model);

/// Validity of the linear model about the static contact (docs/cleat.md). A sample is not valid
/// when the total wheel load, the static load plus the dynamic F_z, is below zero (the tire would
/// lift off the road: loss of contact), or when the tire's deflection changes by more than the
/// static deflection it is linearised about (on the fixed axle the road height under the contact
/// point; on the quarter car the road height less the axle's rise).
struct CleatValidity {
  double static_load_N = 0.0;        ///< static wheel load [N]
  double static_deflection_m = 0.0;  ///< static tire deflection at that load, Ch. 5 [m]
  double min_total_load_N = 0.0;     ///< smallest static load + F_z over the record [N]
  double max_abs_deflection_change_m = 0.0;  ///< largest |deflection change| [m]
  /// 1 where the sample is valid, 0 where not, one per sample of the response [-].
  std::vector<unsigned char> valid;
  /// A run of samples that are not valid, from the first (t1) to the last (t2) of the run.
  struct Interval {
    double t1_s = 0.0, t2_s = 0.0;  ///< [s]
    bool contact_loss = false;      ///< static load + F_z < 0 somewhere in the run
    bool above_deflection = false;  ///< |deflection change| > static deflection in the run
  };
  std::vector<Interval> intervals;
  [[nodiscard]] bool all_valid() const { return intervals.empty(); }
};
/// The flags of a response at a static load [N], (0, kMaxContactLoad_N], and static deflection
/// [m], (0, 1]. Throws InputError naming the field, its value, unit and range.
CleatValidity cleat_validity(const CleatResponse& r, double static_load_N,
                             double static_deflection_m);
/// The same on time histories: t [s], the change of the tire's deflection [m], the dynamic wheel
/// load (the force of the road on the tire, > 0 a rise) [N].
CleatValidity cleat_validity(const std::vector<double>& t_s,
                             const std::vector<double>& deflection_change_m,
                             const std::vector<double>& Fz_N, double static_load_N,
                             double static_deflection_m);

/// Case III on a quarter car (Section 7.3.3, Table 7.1): the axle is free vertically and carries
/// a sprung mass m_b on a spring k_s and damper c_s; the longitudinal link holds it at X = 0 and
/// the wheel turns freely (T = 0). With V = 0 at the contact point and the road input W = -z,
/// Eq. (7.14) (the free-system H of Eq. 6.12 partitioned as in Eq. 7.13) gives
///   X = a42 W + a44 F_x + a45 F_z = 0,   Z = a52 W + a54 F_x + a55 F_z,
/// (a52 = H_alpha1, Eq. 7.15; a55 = H_gamma1, Eq. 7.20; a45 = H_gamma2, Eq. 7.21; a44 = H_gamma3,
/// Eq. 7.22), and the suspension is an added impedance at the wheel centre,
///   F_z = -D_s Z,  D_s = -omega^2 m_b K_s / (K_s - omega^2 m_b),  K_s = k_s + j omega c_s,
///   Z_b = K_s Z / (K_s - omega^2 m_b),
/// with the contact force P_w from the first block row of Eq. (7.13). docs/cleat.md derives it;
/// D_s -> infinity (a huge m_b on a stiff spring) gives Z = 0 and F_z = H_beta1 W (Eq. 7.17).
struct QuarterCar {
  double sprung_mass_kg = 400.0;       ///< m_b [kg], (0, 1e6]
  double stiffness_N_per_m = 20000.0;  ///< k_s [N/m], (0, 1e13]
  double damping_N_s_per_m = 1500.0;   ///< c_s [N s/m], [0, 1e9]
  /// Throws InputError naming the field, its value, unit and allowed range.
  void validate() const;
};

/// The quarter car's responses to the road (time histories and the record, as CleatResponse).
struct QuarterCarResponse {
  CleatGrid grid;
  double Omega_rad_s = 0.0;             ///< wheel speed v / R_eff [rad/s]
  std::vector<double> t_s, road_m;      ///< [s], road height under the contact point [m]
  std::vector<double> Fz_road_N;        ///< dynamic vertical force of the road on the tire, -P_w
                                        ///< (> 0: the wheel load rises) [N]
  std::vector<double> Fz_suspension_N;  ///< dynamic force of the suspension on the body, up [N]
  std::vector<double> Fx_N;             ///< longitudinal force of the tire on the link at X = 0 [N]
  std::vector<double> z_axle_m;         ///< vertical displacement of the axle, up [m]
  std::vector<double> z_body_m;         ///< vertical displacement of the sprung mass, up [m]
  /// One-sided spectra at f_k = k df, k = 0..N/2: |FFT| dt of each history [unit s].
  std::vector<double> f_hz;
  std::vector<double> road_spectrum_m_s, Fz_road_spectrum_N_s, Fz_suspension_spectrum_N_s,
      Fx_spectrum_N_s, z_axle_spectrum_m_s, z_body_spectrum_m_s;
  bool finite = true;
};

/// The quarter car with point contact from the modal free-system H (Eq. 6.12).
QuarterCarResponse quarter_car_point_contact(const TireParams& p, const RoadProfile& road,
                                             const CleatOptions& options, const QuarterCar& car);
/// The same synthesis on the free-system H of the direct solver (finite differences, extensible
/// ring): the frequency-domain counterpart of integrate_quarter_car_newmark.
QuarterCarResponse quarter_car_point_contact_direct(const TireParams& p, const RoadProfile& road,
                                                    const CleatOptions& options,
                                                    DirectOptions direct, const QuarterCar& car);

/// The quarter car with enveloping: the direct model's patch (its tread springs on the cells,
/// DirectModel with a ContactPatch) on the axle that the link holds at X = 0, free vertically under
/// the suspension and free to turn (T = 0). Per frequency, the response to the road under the
/// cells (the nodal loads road_load_i, delayed by x_i / v as in cleat_patch_contact, in one solve)
/// and the response to a unit vertical force at the wheel centre (a second solve) are superposed
/// with the suspension's force F_s = -D_s Z (QuarterCar):
///   Z = Z_road / (1 + Z_F D_s),   Z_road = sum_i Z_i e^{j omega x_i / v} Z(omega),
/// and F_x, the road force likewise. The road force on the tire is the tread's: the cell's spring
/// force along the road's motion, road_load_i . (W_i d_i) - road_load_i . u_i (d_i the road's
/// direction at cell i, (v, w) = (-sin psi_i, cos psi_i)). Outputs as quarter_car_point_contact's
/// (the road under the contact point: the patch centre).
QuarterCarResponse quarter_car_patch_contact(const TireParams& p, const RoadProfile& road,
                                             const CleatOptions& options, DirectOptions direct,
                                             const ContactPatch& patch, const QuarterCar& car);

/// The quarter car with enveloping on the modal ring: cleat_patch_contact_modal's cells, the axle
/// held at X = 0 by the link and on the suspension's impedance (F_z = -D_s Z, QuarterCar), the
/// wheel free to turn (T = 0): its wheel forces f = -S sum_j T_wr(phi_j) p_j with
/// S = [T_xx, T_xz; D_s T_zx, D_s T_zz + 1]^-1 diag(1, D_s) (D_s -> infinity: the fixed axle).
/// The road force on the tire is the tread's, -sum_i d_i . p_i. Outputs as
/// quarter_car_patch_contact's; the grid's range and the floor of the lowest bins as
/// cleat_patch_contact_modal's.
QuarterCarResponse quarter_car_patch_contact_modal(const TireParams& p, const RoadProfile& road,
                                                   const CleatOptions& options,
                                                   const ContactPatch& patch, int grid,
                                                   const QuarterCar& car);

/// The time histories of integrate_cleat_newmark.
struct NewmarkHistory {
  std::vector<double> t_s, road_m, Fz_N, Fx_N;  ///< as CleatResponse (forces on the axle)
};
/// An independent time integration of the cleat test: the direct solver's finite-difference
/// model as M u'' + (G + C) u' + K u = 0 with M = -A2, G + C = A1 / j, K = A0 of its
/// A(omega) = A0 + omega A1 + omega^2 A2, Case II (v, w at the contact node, x, z prescribed:
/// w = -z(v (t - t_arrival) + start), the rest 0), by Newmark's average-acceleration rule
/// (gamma = 1/2, beta = 1/4: unconditionally stable, no numerical damping), from rest. The
/// forces on the axle are minus the reactions at x, z. The road's height is its point value.
NewmarkHistory integrate_cleat_newmark(const DirectModel& model, const RoadProfile& road,
                                       double speed_m_s, double t_arrival_s, double dt_s,
                                       int steps);

/// The energy ledger of a time integration, per step [J]: the work W of the road on the tire from
/// the start, the work D of the damping forces (the symmetric part of G + C on the velocity and
/// the skew part of K on the displacement: the material damping of the rotating ring seen from the
/// space-fixed grid; G's skew part does no work), and the stored energy
/// E = v^T M v / 2 + u^T K_sym u / 2 (the tread springs' energy counted against the level road).
/// Newmark's average-acceleration rule keeps W = D + E step by step, up to the rounding of the
/// solves; at rest after the road has passed, E = 0 and W = D.
struct NewmarkEnergy {
  std::vector<double> input_work_J, dissipated_J, stored_J;
};

/// The time histories of integrate_cleat_newmark_patch.
struct PatchNewmarkHistory {
  NewmarkHistory forces;  ///< road_m: the height under the contact point (the patch centre)
  NewmarkEnergy energy;
};
/// The enveloping counterpart of integrate_cleat_newmark: the model with a patch (its tread
/// springs on the patch cells in K), the axle fixed (x = z = 0, the wheel free to turn), the road
/// moving through the cells: cell i at x_i ahead carries the nodal forces road_load_i W_i(t),
/// W_i(t) = -z(v (t - t_arrival) + start + x_i), the time-domain form of
/// F(omega) = sum_i H_i(omega) Z(omega) e^{j omega x_i / v} (cleat_patch_contact). Newmark's
/// average-acceleration rule from rest; the forces on the axle are minus the reactions at x, z.
PatchNewmarkHistory integrate_cleat_newmark_patch(const DirectModel& model, const RoadProfile& road,
                                                  double speed_m_s, double t_arrival_s, double dt_s,
                                                  int steps);

/// The time histories of integrate_quarter_car_newmark.
struct QuarterCarHistory {
  std::vector<double> t_s, road_m, Fz_road_N, Fz_suspension_N, Fx_N, z_axle_m, z_body_m;
};
/// The quarter car on the model with a patch: integrate_quarter_car_newmark's body and suspension
/// with integrate_cleat_newmark_patch's road moving through the cells; only x prescribed. The road
/// force is the tread's (quarter_car_patch_contact).
QuarterCarHistory integrate_quarter_car_newmark_patch(const DirectModel& model,
                                                      const QuarterCar& car,
                                                      const RoadProfile& road, double speed_m_s,
                                                      double t_arrival_s, double dt_s, int steps);
/// integrate_cleat_newmark's model with the axle free vertically on the quarter car: v, w at the
/// contact node and x prescribed, the sprung mass a further degree of freedom,
///   m_b z_b'' + c_s (z_b' - z') + k_s (z_b - z) = 0,
/// and the suspension's c_s, k_s added on the axle's z; Newmark's average-acceleration rule from
/// rest. The outputs as QuarterCarResponse's (the road force minus the reaction at w).
QuarterCarHistory integrate_quarter_car_newmark(const DirectModel& model, const QuarterCar& car,
                                                const RoadProfile& road, double speed_m_s,
                                                double t_arrival_s, double dt_s, int steps);

/// Random road input (ISO 8608) to the axle forces, point contact, fixed axle: the one-sided
/// temporal PSD of the road G_z(f) = G_d(f / v) / v [m^2/Hz] and
///   S_F(f) = |H_beta(2 pi f)|^2 G_d(f / v) / v,   F_rms^2 = int S_F df
/// on a logarithmic grid from v n_min to v n_max (the road band), trapezoidal rule.
struct RoadForcePsd {
  std::vector<double> f_hz;
  std::vector<double> road_m2_per_hz, Fz_N2_per_hz, Fx_N2_per_hz;
  double road_rms_m = 0.0, Fz_rms_N = 0.0, Fx_rms_N = 0.0;
  bool finite = true;
};
/// The random-road counterpart of CleatValidity: a Gaussian dynamic F_z exceeds
/// kContactLossSigmas times its RMS with a probability of 0.27 %, so an RMS above the static load
/// / kContactLossSigmas means the wheel lifts off the road more often than that [-].
inline constexpr double kContactLossSigmas = 3.0;
/// True when kContactLossSigmas x the RMS dynamic F_z of the PSD route exceeds the static load.
[[nodiscard]] inline bool psd_contact_loss(const RoadForcePsd& psd, double static_load_N) {
  return kContactLossSigmas * psd.Fz_rms_N > static_load_N;
}
/// points_per_decade in [10, 10000].
RoadForcePsd random_road_force_psd(const TireParams& p, const CleatOptions& options,
                                   const IsoRoadSpec& road, int points_per_decade);
/// The same for any road PSD G_d(n) (a user table, RoadPsd): the band n_min .. n_max of `road`,
/// its class not used.
RoadForcePsd random_road_force_psd(const TireParams& p, const CleatOptions& options,
                                   const IsoRoadSpec& road, const RoadPsd& road_psd,
                                   int points_per_decade);
/// The PSD route of the quarter car (Case III, point contact, the modal free-system H): with the
/// channels H_c(omega) per unit road height of quarter_car_point_contact (Eqs. 7.13-7.22),
///   S_c(f) = |H_c(2 pi f)|^2 G_d(f / v) / v,   c_rms^2 = int S_c df
/// on the grid of random_road_force_psd. The tire's deflection change is the road less the axle.
struct QuarterCarPsd {
  std::vector<double> f_hz;                     ///< [Hz]
  std::vector<double> road_m2_per_hz;           ///< G_z [m^2/Hz]
  std::vector<double> Fz_road_N2_per_hz;        ///< road force on the tire [N^2/Hz]
  std::vector<double> Fz_suspension_N2_per_hz;  ///< suspension force on the body [N^2/Hz]
  std::vector<double> Fx_N2_per_hz;             ///< F_x on the link [N^2/Hz]
  std::vector<double> z_axle_m2_per_hz, z_body_m2_per_hz;  ///< displacements, up [m^2/Hz]
  std::vector<double> deflection_change_m2_per_hz;         ///< road less axle [m^2/Hz]
  double road_rms_m = 0.0, Fz_road_rms_N = 0.0, Fz_suspension_rms_N = 0.0, Fx_rms_N = 0.0;
  double z_axle_rms_m = 0.0, z_body_rms_m = 0.0, deflection_change_rms_m = 0.0;
  bool finite = true;
};
/// The band n_min .. n_max of `road` (its class not used), G_d(n) from road_psd;
/// points_per_decade in [10, 10000].
QuarterCarPsd quarter_car_road_psd(const TireParams& p, const CleatOptions& options,
                                   const QuarterCar& car, const IsoRoadSpec& road,
                                   const RoadPsd& road_psd, int points_per_decade);

/// The RMS in the 1/3-octave bands (centres 1000 * 2^(k/3) Hz, edges * 2^(-+1/6)) that the PSD
/// grid reaches; a grid interval counts in the band of its midpoint.
struct BandRms {
  double f_center_hz = 0.0, f_lo_hz = 0.0, f_hi_hz = 0.0;
  double road_rms_m = 0.0, Fz_rms_N = 0.0, Fx_rms_N = 0.0;
};
std::vector<BandRms> third_octave_rms(const RoadForcePsd& psd);

/// The static stiffness of Case II at the contact point, F_z / W at omega -> 0 [N/m], from the
/// modal sums (independent of the synthesis): 1 / k = (1 / pi R) (1 / k_1 + sum_{n>=2} n^2 / k_n),
/// the in-extensible ring's w = -dv/dphi (Eq. 6.13f) with the axle fixed (k_1: the ring's order-1
/// stiffness on its foundation), orders 2..n_max.
double case2_static_stiffness_N_per_m(const TireParams& p, double Omega_rad_s, int n_max);

}  // namespace ringtire
