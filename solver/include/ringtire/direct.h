#pragma once
// The direct solver: an independent second way to the transfer functions of the tire-wheel
// system, by a finite-difference discretization in space of the EXTENSIBLE ring, Eqs. (2.23),
// solved per frequency as one sparse complex linear system (UMFPACK). It cross-checks the modal
// n-series of Chapters 6 and 7 and extends them to a finite contact patch (Sections 7.6, 9.2).
//
// Model (docs/direct-solver.md has the derivation):
//   * non-rotating frame: a point at space angle phi; the rotating-frame time derivative becomes
//     the material rate D = d/dt + Omega d/dphi, for a harmonic response e^{j omega t}
//     D = j omega + Omega d/dphi;
//   * unknowns w_i, v_i at M equally spaced points phi_i = phi_c + i h, h = 2 pi / M (node 0 is the
//     contact point, phi_c = -90 degrees as in Fig. 6.1), and the wheel theta_r, x, z;
//   * derivatives by periodic central differences of order 2 or 4; d^3 = D1 D2, d^4 = D2 D2;
//   * ring rows multiplied by R h (nodal forces); the integrals of Eqs. (2.23c-e) by the periodic
//     trapezoidal rule, the same weights R h, so the undamped non-rotating matrix is symmetric and
//     the wheel rows/columns make it arrow-shaped;
//   * damping: sidewall dampers c_w, c_v in parallel with kw, kv acting on the relative
//     (sidewall) deformation, and Kelvin-Voigt damping beta of the ring's bending and extension,
//     both with the material rate D (DirectDamping): the spatial form of the modal solver's
//     local damping model (solver/include/ringtire/transfer.h, DampingModel::local).
// Constraints are imposed directly by eliminating fixed DOFs (Table 7.1 cases); a finite contact
// patch adds tread springs k2 (Chapter 5) between the ring and a moving road.

#include <array>
#include <complex>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <ringtire/detail/sparse_lu.h>
#include <ringtire/params.h>
#include <ringtire/transfer.h>

namespace ringtire {

/// Physical (relative) damping of the direct solver: dampers in parallel with the sidewall springs
/// and within the ring, not to ground.
struct DirectDamping {
  double c_w = 0.0;   ///< radial sidewall damping per unit length [N s/m^2]
  double c_v = 0.0;   ///< tangential sidewall damping per unit length [N s/m^2]
  double beta = 0.0;  ///< Kelvin-Voigt time constant of the ring's bending and extension [s]
};

/// The damping of a dimensionless lambda: each sidewall damper is 2 lambda times the critical
/// damping of the ring's n = 1 translation on that spring, c_w = 2 lambda sqrt(rhoA kw),
/// c_v = 2 lambda sqrt(rhoA kv) (local_dampers of solver/include/ringtire/transfer.h); no ring-internal damping
/// (beta = 0). With the same beta it is the spatial form of the modal solver's local damping
/// model (DampingModel::local, FrfOptions::ring_damping_s), which it converges to at order 2
/// (tests/direct_damped_test.cc).
DirectDamping relative_damping(const TireParams& p);

/// The range of the grid M for every front end: below 16 the stencils are meaningless; the top
/// costs minutes per frequency (docs/direct-solver.md, cost table).
inline constexpr int kDirectGridMin = 16;
inline constexpr int kDirectGridMax = 2000000;

struct DirectOptions {
  int grid = 1440;  ///< number M of grid points around the ring [-], kDirectGridMin..Max
  int order = 2;                 ///< order of the central differences: 2 (default) or 4 [-]
  double Omega_rad_s = 0.0;      ///< rotating speed [rad/s]
  PressureTerm pressure = PressureTerm::follower;
  DirectDamping damping;         ///< relative damping (all zero: undamped)
  double singular_rcond = 1e-12; ///< reciprocal condition below which a point is singular [-]
  /// Throws InputError naming the option, its value and the allowed range.
  void validate() const;
};

/// Degrees of freedom of the assembled system, in its index order.
struct DirectDofs {
  int M = 0;
  [[nodiscard]] int w(int i) const { return 2 * i; }      ///< radial displacement at node i
  [[nodiscard]] int v(int i) const { return 2 * i + 1; }  ///< tangential displacement at node i
  [[nodiscard]] int theta() const { return 2 * M; }       ///< wheel rotation theta_r
  [[nodiscard]] int x() const { return 2 * M + 1; }       ///< wheel centre, longitudinal
  [[nodiscard]] int z() const { return 2 * M + 2; }       ///< wheel centre, vertical
  [[nodiscard]] int size() const { return 2 * M + 3; }
};

/// Tread springs over a finite contact arc (beyond the thesis's point contact).
struct ContactPatch {
  /// Edges of the patch from the point below the wheel centre, positive towards increasing phi
  /// (the convention of the contact solver: phi_f < 0 < phi_r) [rad].
  double phi_f_rad = 0.0;
  double phi_r_rad = 0.0;
  double k2 = 5e7;  ///< radial tread stiffness per unit length [N/m^2]
  /// Tangential tread: free (no tangential force) or tied to the road through a tangential
  /// tread stiffness kt per unit length.
  bool tangential_tied = true;
  double kt = 5e7;  ///< tangential tread stiffness per unit length when tied [N/m^2]
  void validate() const;
};

/// The share of the patch that grid point i of M points around the ring carries (point i at the
/// space angle -pi/2 + i 2 pi / M, point 0 below the wheel centre): psi, its angle from the patch
/// centre in (-pi, pi] (positive towards the rear), and the length R (hi - lo) of the patch within
/// its interval [psi - h/2, psi + h/2] [m]. The direct model's tread springs (k2 L radial, kt L
/// tangential) and the modal enveloping route (cleat_patch_contact_modal) use the same shares.
struct PatchShare {
  int node = 0;
  double psi_rad = 0.0;   ///< [rad]
  double length_m = 0.0;  ///< [m]
};
/// The points with a share, in point order; grid M in [kDirectGridMin, kDirectGridMax].
std::vector<PatchShare> patch_shares(const ContactPatch& patch, int grid, double R_m);

/// `--contact-patch auto`: the edges of the rolling-contact solution (Chapter 5, solver/include/ringtire/contact.h)
/// at deflection d0 and speed Omega, with the tread k2 = kt = p.k2, tangential tread tied. Throws
/// InputError naming d0 when the contact iterations do not converge.
ContactPatch contact_patch_from_deflection(const TireParams& p, double Omega_rad_s, double d0_m);
/// The same for a vertical load: the static patch of a vertical load (Ch. 5, solve_contact_load at
/// Omega): the edges of the rolling contact, the tread k2 = kt = p.k2, tied. InputError naming the
/// load when the contact iterations do not converge.
ContactPatch contact_patch_from_load(const TireParams& p, double Omega_rad_s, double Fz_N);

/// The immutable model: parameters, options and the frequency-independent matrices
/// A(omega) = A0 + omega A1 + omega^2 A2 on one CSC pattern over all DOFs (the full, free system),
/// plus the tread springs of an optional patch. Build once per parameter set; share between
/// threads.
class DirectModel {
 public:
  DirectModel(const TireParams& p, const DirectOptions& opt,
              std::optional<ContactPatch> patch = std::nullopt);

  [[nodiscard]] const TireParams& params() const { return p_; }
  [[nodiscard]] const DirectOptions& options() const { return opt_; }
  [[nodiscard]] const DirectDofs& dofs() const { return dofs_; }
  [[nodiscard]] const std::optional<ContactPatch>& patch() const { return patch_; }
  [[nodiscard]] double h_rad() const;             ///< grid step [rad]
  [[nodiscard]] double phi_rad(int i) const;      ///< space angle of node i [rad]

  // Full pattern (CSC) and the three coefficient matrices' values on it.
  std::vector<int> col_ptr, row_idx;
  std::vector<std::complex<double>> a0, a1, a2;
  /// Road load of the patch per unit road displacement W_road: nodal forces [N/m] (empty without
  /// a patch). The road moves along the outward radial of the patch centre (down, as W).
  std::vector<std::complex<double>> road_load;

 private:
  TireParams p_;
  DirectOptions opt_;
  DirectDofs dofs_;
  std::optional<ContactPatch> patch_;
};

/// Status of one frequency point.
struct DirectStatus {
  FactorStatus factor = FactorStatus::ok;
  double rcond = 0.0;  ///< UMFPACK's reciprocal condition estimate [-]
  [[nodiscard]] bool ok() const { return factor == FactorStatus::ok; }
};

/// One linear system of the model with some DOFs fixed (eliminated): the symbolic analysis is done
/// once at construction; factorize(omega) refills the values and factorizes. Per-thread.
class DirectSystem {
 public:
  DirectSystem(std::shared_ptr<const DirectModel> model, std::vector<int> fixed_dofs);

  DirectStatus factorize(double omega_rad_s);
  /// Solves at the last factorized frequency. f: external nodal forces on all DOFs (size of
  /// DirectDofs); u_fixed: prescribed values of the fixed DOFs (in the constructor's order).
  /// Returns u on all DOFs (fixed ones set) and the reactions at the fixed DOFs
  /// (the external forces that keep them at their prescribed values).
  void solve(const std::vector<std::complex<double>>& f,
             const std::vector<std::complex<double>>& u_fixed,
             std::vector<std::complex<double>>& u,
             std::vector<std::complex<double>>& reactions);
  [[nodiscard]] ScaledDeterminant determinant() const { return lu_.determinant(); }
  [[nodiscard]] std::int64_t symbolic_count() const { return lu_.symbolic_count(); }
  [[nodiscard]] std::int64_t numeric_count() const { return lu_.numeric_count(); }
  [[nodiscard]] const DirectModel& model() const { return *model_; }

 private:
  std::shared_ptr<const DirectModel> model_;
  std::vector<int> fixed_;              // fixed DOFs (full indices)
  std::vector<int> reduced_of_;         // full index -> reduced index, -1 if fixed
  std::vector<int> full_entry_;         // reduced CSC entry -> full CSC entry
  std::vector<std::vector<std::pair<int, int>>> fixed_row_entries_;  // (full entry, column)
  SparseLu lu_;
  std::vector<std::complex<double>> a_;  // full values at the current omega
  std::vector<double> re_, im_, b_re_, b_im_, x_re_, x_im_;
  double omega_ = 0.0;
};

// ---- transfer functions of the point-contact configurations -------------------------------------

/// Point-contact transfer functions at the contact point G (phi = phi0 = -90 degrees) and the wheel,
/// in the definitions of Eq. (6.12) and Table 7.1.
struct DirectPoint {
  double omega_rad_s = 0.0;
  DirectStatus free_status;     ///< free system (H)
  DirectStatus contact_status;  ///< V = W fixed at G: Cases I and III (one factorization)
  DirectStatus case2_status;    ///< V = W fixed at G and X = Z = 0: Case II
  /// H[i][k]: displacement i of (V, W, Theta_r, X, Z) per force k of (P_v, P_w, T, F_x, F_z),
  /// Eq. (6.12) [m/N, m/(N m), rad/N, rad/(N m)].
  std::array<std::array<std::complex<double>, 5>, 5> H{};
  std::complex<double> Ha1, Ha2;       ///< Case I: Z/W, X/W, Eqs. (7.15)/(7.16) [-]
  std::complex<double> Hb1, Hb2, Hb3;  ///< Case II: Fz/W, Fx/W [N/m], Theta_r/W [rad/m]
  std::complex<double> Hg1, Hg2, Hg3;  ///< Case III: Z/Fz, X/Fz, X/Fx [m/N]
};

/// Which groups of functions to compute (each group is one system and factorization).
struct DirectSelection {
  bool free = true;     ///< H
  bool contact = true;  ///< Ha1, Ha2, Hg1, Hg2, Hg3
  bool case2 = true;    ///< Hb1, Hb2, Hb3
};

/// Per-thread workspace of the point-contact solver: three systems, each analysed once: the free
/// system, V = W = 0 at G (Case I with W prescribed, Case III with W = 0), and in addition
/// X = Z = 0 (Case II).
class DirectWorkspace {
 public:
  explicit DirectWorkspace(std::shared_ptr<const DirectModel> model);
  DirectSystem& free_system() { return free_; }
  DirectSystem& contact_system() { return contact_; }
  DirectSystem& case2_system() { return case2_; }
  std::vector<std::complex<double>> f, u_fixed, u, reactions;  // scratch

 private:
  DirectSystem free_, contact_, case2_;
};

/// All point-contact functions at one frequency. A singular group leaves its functions NaN and
/// its status set; it never throws for numeric reasons.
DirectPoint evaluate_point_contact(DirectWorkspace& ws, double omega_rad_s,
                                   const DirectSelection& sel = {});

/// Richardson extrapolation h -> 0 of the second-order scheme from grids M (coarse) and 2M (fine):
/// (4 fine - coarse) / 3 for every function; the status is the worse of the two. Typically 10-30
/// times more accurate than the fine grid (docs/direct-solver.md).
DirectPoint richardson(const DirectPoint& coarse, const DirectPoint& fine);

/// Value of a named function of a DirectPoint: H11 H12 H13 H14 H21 H22 H25 H31 H33 H41 H44 H52 H55
/// (any Hik, i, k in 1..5) and Ha1 Ha2 Hb1 Hb2 Hb3 Hg1 Hg2 Hg3. Throws InputError for an unknown
/// name (listing the valid ones).
std::complex<double> direct_function(const DirectPoint& pt, std::string_view name);
/// The names direct_function accepts, in the order of the modal solver's registry.
std::vector<std::string> direct_function_names();

// ---- finite contact patch ---------------------------------------------------------------------

/// Transfer functions of the finite patch per unit road displacement W_road (the road moving along
/// the outward radial of the patch centre, i.e. down, the sign of W in Table 7.1).
struct PatchPoint {
  double omega_rad_s = 0.0;
  DirectStatus free_axle_status, fixed_axle_status;
  std::complex<double> Z, X, Theta_r;        ///< free axle: Z/W, X/W [-], Theta_r/W [rad/m]
  std::complex<double> Fz, Fx, Theta_fixed;  ///< fixed axle (x = z = 0): Fz/W, Fx/W [N/m],
                                             ///< Theta_r/W [rad/m]
};

class PatchWorkspace {
 public:
  /// The model must carry a patch (InputError otherwise).
  explicit PatchWorkspace(std::shared_ptr<const DirectModel> model);
  DirectSystem& free_axle() { return free_axle_; }
  DirectSystem& fixed_axle() { return fixed_axle_; }
  std::vector<std::complex<double>> f, u_fixed, u, reactions;

 private:
  DirectSystem free_axle_, fixed_axle_;
};

/// The finite-patch functions at one frequency; omega = 0 gives the static stiffness (the tread
/// holds the wheel; with a free tangential tread the wheel rotation stays a rigid-body mode and the
/// free-axle system is singular at omega = 0).
PatchPoint evaluate_patch(PatchWorkspace& ws, double omega_rad_s);

/// The functions of PatchPoint, in its order.
enum class PatchFn { Z, X, Theta_r, Fz, Fx, Theta_fixed };
struct PatchFnInfo {
  PatchFn fn;
  const char* name;  ///< "Z", ... (`ringtire frf` spells them patch_Z, ...)
  const char* unit;  ///< per unit road displacement, receptance
  const char* meaning;
  bool free_axle;  ///< from the free-axle system (else the fixed-axle one)
  bool force;      ///< a force per road displacement (else a motion per road motion)
  std::complex<double> PatchPoint::*value;  ///< its member of PatchPoint
};
/// Every finite-patch function, in PatchPoint order (docs/direct-solver.md).
std::span<const PatchFnInfo> patch_functions();
/// The function of that name, or nullptr.
const PatchFnInfo* find_patch_function(std::string_view name);
/// The value of one function at a frequency, for a quantity: a motion per road motion is the same
/// ratio for any derivative; a force per road displacement becomes per road velocity (/ j omega)
/// or per road acceleration (/ -omega^2).
std::complex<double> patch_value(const PatchPoint& p, const PatchFnInfo& f, Quantity quantity);
/// Its unit for a quantity ("N/m" -> "N s/m" for mobility, "N s^2/m" for accelerance).
std::string patch_function_unit(const PatchFnInfo& f, Quantity quantity);

}  // namespace ringtire
