#pragma once
// Transfer functions of the free tire-wheel system (Gong 1993, Ch. 4 and 6), in-extensible ring
// (the thesis's) and extensible ring (finite EA, from the Fourier form of Eqs. 2.23/3.2).
//
//   Eq. (4.8)/(4.9): M'_n u'' + G'_n u' + K'_n u = f'_n, non-rotating frame, damping in G'_n
//   Eq. (6.8):       T_mn = [M_n s^2 + G_n s + K_n]^-1, s = j omega
//   Eq. (6.10):      T(phi, phi0) = sum_n T_dn T_mn T_fn   (5x5, truncated n-series)
//   Eq. (6.12):      H = T(-90 deg, -90 deg), the contact point G and the wheel centre O
//
// Displacements u = (v, w, theta_r, x, z) [m, m, rad, m, m], forces f = (p_v, p_w, T, f_x, f_z)
// [N, N, N m, N, N]; T[i][j] = u_i / f_j (receptance).
//
// Design (model / workspace / algorithm): FrfModel is immutable and holds everything that does not
// depend on frequency (per-order coefficients, the tail moment sums); evaluate_transfer() (and
// evaluate_named() of frf_functions.h) are free functions that are thread-safe (each thread its own FrfWorkspace) and
// allocate nothing per frequency. A non-finite result (an undamped pole exactly on a grid point) is
// reported as a status, never thrown.

#include <Eigen/Dense>
#include <array>
#include <complex>
#include <numbers>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <ringtire/params.h>

namespace ringtire {

using cdouble = std::complex<double>;
using Matrix5c = Eigen::Matrix<cdouble, 5, 5>;
using Vector5c = Eigen::Matrix<cdouble, 5, 1>;

/// Damping of the modal equations.
///   thesis:   Eq. (4.9), dampers c'_n = 2 lambda sqrt(m'_n k'_n), c'_r, c'_a on the diagonal of
///             G'_n, i.e. acting on the absolute coordinates (dampers to ground).
///   relative: dampers in parallel with the sidewall springs and within the ring: per order n the
///             damping matrix is eta_n K'_n (the elastic stiffness at Omega = 0), with
///             eta_n = 2 lambda sqrt(m'_n / k'_n). For n >= 2 this equals the thesis's c'_n; for
///             n = 0, 1 it leaves the rigid-body motions undamped (docs/transfer-functions.md).
///   local:    (extensible ring only) dashpots local in space: c_w = 2 lambda sqrt(rhoA kw),
///             c_v = 2 lambda sqrt(rhoA kv) [N s/m^2] in parallel with the sidewall springs kw, kv
///             along the whole circumference, and optionally a Kelvin-Voigt time constant beta
///             [s] of the ring's bending and extension, all acting on the material rate of the
///             deformation. Uniform local dashpots are diagonal in the order n: per order the
///             damping force is j (omega + n Omega) C_n u_n, C_n = the sidewall part of K_n with
///             kw, kv replaced by c_w, c_v plus beta times the EI/EA part of K_n. The exact modal
///             counterpart of the direct solver's DirectDamping (docs/transfer-functions.md).
enum class DampingModel { thesis, relative, local };
/// The response motion as displacement (receptance), velocity (mobility, x j omega) or
/// acceleration (accelerance, x -omega^2).
enum class Quantity { receptance, mobility, accelerance };
const char* to_string(DampingModel v);
const char* to_string(Quantity v);
DampingModel parse_damping_model(std::string_view s);
Quantity parse_quantity(std::string_view s);

/// The sidewall dashpots of the local damping model for the parameter set's lambda:
/// 2 lambda times the critical damping of the ring's n = 1 translation on each spring.
struct LocalDampers {
  double c_w = 0.0;  ///< radial: 2 lambda sqrt(rhoA kw) [N s/m^2]
  double c_v = 0.0;  ///< tangential: 2 lambda sqrt(rhoA kv) [N s/m^2]
};
LocalDampers local_dampers(const TireParams& params);

/// The contact point G of Figure 6.1, phi = phi0 = -90 degrees [rad].
inline constexpr double kContactPointRad = -0.5 * std::numbers::pi;

struct FrfOptions {
  RingType ring = RingType::inextensible;
  PressureTerm pressure = PressureTerm::follower;
  DampingModel damping = DampingModel::thesis;
  /// Kelvin-Voigt time constant beta of the ring's bending and extension, local damping model
  /// only (the direct solver's DirectDamping::beta) [s], >= 0.
  double ring_damping_s = 0.0;
  double Omega_rad_s = 0.0;            ///< rotating speed [rad/s]
  int modes = 100;                     ///< N: the orders n = 0..N (|n| <= N) are summed explicitly
  bool tail = true;                    ///< add the residual of the orders n > N
  double phi_rad = kContactPointRad;   ///< response point on the treadband [rad]
  double phi0_rad = kContactPointRad;  ///< force point on the treadband [rad]
  /// Throws InputError naming the option, its value, unit and allowed range.
  void validate() const;
  [[nodiscard]] bool at_contact_point() const {
    return phi_rad == kContactPointRad && phi0_rad == kContactPointRad;
  }
};

/// Largest allowed N (the explicit sum), and the order up to which the tail sums are taken
/// explicitly before the power-law remainder.
inline constexpr int kMaxModes = 200000;
inline constexpr int kTailOrders = 16384;
/// Terms of the tail's expansion in s = j omega: s^0 .. s^6.
inline constexpr int kTailPowers = 7;

/// The non-rotating generalized receptances of order 0 and 1 (Eq. 6.8 with damping, Eq. 4.9) and
/// of one order n >= 2; the n = 1 block derived from M, G, K (docs/errata.md, entry T1: the
/// coupling is k12 = kw + kv).
struct Receptance0 {
  cdouble t11, t13, t33;  ///< a_0/xi_0, a_0/(T/2piR), theta_r/(T/2piR)
};
struct Receptance1 {
  cdouble t11, t14, t33;  ///< a_1/xi_1, a_1/(f_z/piR) (= z/xi_1), x/(f_x/piR) = z/(f_z/piR)
};
struct ReceptanceN {
  cdouble t11, t12;  ///< a_n/xi_n, a_n/eta_n
};

/// Per-order coefficients of the non-rotating modal equations with damping (Sections 4.2, 4.3).
struct ModalDamped {
  double m, g, k, c;  ///< m'_n [kg/m], g'_n [kg/(m s)], k'_n [N/m^2], c'_n [kg/(m s)]
};

namespace detail {
/// What FrfModel precomputes: per-order coefficients and tail sums, in-extensible ring (the
/// thesis's n-series, Eqs. 6.8-6.10) and extensible ring (the Fourier orders n = -N..N). Filled
/// by the FrfModel constructor, read by evaluate_transfer(); not part of the stable interface.
struct FrfCoefficients {
  /// The determinant of an order-0 or order-1 block, d de - e^2 with d = k - m w^2 + j c w,
  /// de = ke - me w^2 + j ce w, e = ke2 + j ce2 w, as the polynomial
  /// (p0 - w^2 (p2 - w^2 p4)) + j w (q1 - w^2 q3) whose constant p0 = k ke - ke2^2 is formed
  /// once: for the free wheel it is the rigid-body stiffness (0 for n = 1), and forming it per
  /// frequency would lose (omega_rigid / omega)^2 ulps at low frequency.
  struct BlockDeterminant {
    double p0, p2, p4, q1, q3;
  };
  struct Order0 {
    double m0, k0, c0, mr, kr, cr, k0r, c0r;
    BlockDeterminant det;
  };
  struct Order1 {
    double m1, k1, c1, ma, ka, ca, k12, c12;
    BlockDeterminant det;
  };
  struct Tail {
    std::array<cdouble, kTailPowers> s11, s12, s22;
  };  ///< coefficients of s^0 .. s^6
  Order0 o0{};
  Order1 o1{};
  // n = 2..N, structure of arrays (index i = n - 2)
  std::vector<double> n_, n2_, m_, g_, k_, c_, cos_, sin_;
  double cos1_ = 1.0, sin1_ = 0.0;  ///< cos(psi), sin(psi), psi = phi - phi0
  Tail tail_{};

  // extensible ring
  struct ExtOrder {
    int n = 0;
    int size = 2;                 ///< 2 (w, v), 3 (w, v, theta_r) n = 0, 3 (w, v, u) |n| = 1
    Eigen::Matrix3cd M, G, K, D;  ///< P = -w_n^2 M + j w_n G + K + j omega D, w_n = omega + n Omega
    cdouble e_phi, e_phi0;        ///< e^{j n phi}, e^{-j n phi0}
  };
  std::vector<ExtOrder> ext_;                   ///< n = -N..N
  /// the orders |n| >= 2 as the batched kernel reads them (solver/frf_kernel.h, kExtRecord)
  std::vector<double> ext_kernel_;
  /// ring-ring tail, coefficients of omega^0 .. omega^6
  std::array<Eigen::Matrix2cd, kTailPowers> ext_tail_{};
};
}  // namespace detail

/// The immutable model: parameters, options and all frequency-independent precomputation.
class FrfModel {
 public:
  /// Validates params and options (InputError) and precomputes the coefficients and tail sums.
  FrfModel(const TireParams& params, const FrfOptions& options);

  [[nodiscard]] const TireParams& params() const { return params_; }
  [[nodiscard]] const FrfOptions& options() const { return options_; }

  // ---- in-extensible ring -----------------------------------------------------------------------
  /// Receptances of order 0, 1 at s = j omega (non-rotating frame, with damping).
  [[nodiscard]] Receptance0 receptance0(double omega_rad_s) const;
  [[nodiscard]] Receptance1 receptance1(double omega_rad_s) const;
  /// Coefficients of order n (any n >= 0), computed from ring_coefficients.h.
  [[nodiscard]] ModalDamped modal(int n) const;

  /// The precomputed coefficients that the evaluation functions read (internal).
  [[nodiscard]] const detail::FrfCoefficients& coefficients() const { return d_; }

 private:
  void build_inextensible();
  void build_extensible();
  TireParams params_;
  FrfOptions options_;
  detail::FrfCoefficients d_;
};

/// Result of one frequency: the 5x5 transfer matrix and its status.
struct TransferMatrix {
  Matrix5c T = Matrix5c::Zero();
  bool finite = true;  ///< false when any element is not finite (singular point)
};

/// Per-thread scratch. Construct once per thread and model; reuse for every frequency.
struct FrfWorkspace {
  explicit FrfWorkspace(const FrfModel& model);
  TransferMatrix free;  ///< the free-system matrix of the last evaluation
};

/// T(phi, phi0) of Eqs. (6.10)/(6.11) at the model's points (H of Eq. 6.13 at the contact point).
void evaluate_transfer(const FrfModel& model, FrfWorkspace& ws, double omega_rad_s,
                       TransferMatrix& out);

/// T by the literal assembly sum T_dn T_mn T_fn of Eq. (6.10) with dense inverses, n = 0..N, no
/// tail (in-extensible ring). The slow reference for the tests and the benchmark baseline.
TransferMatrix transfer_by_assembly(const TireParams& params, const FrfOptions& options,
                                    double omega_rad_s);

/// The modal matrices of Eq. (4.3) (rotating frame) or (4.8) with the damping of Eq. (4.9) or the
/// relative model (non-rotating frame) for order n: size 3 (n = 0), 4 (n = 1), 2 (n >= 2).
struct ModalMatrices {
  Eigen::MatrixXd M, G, K;
};
ModalMatrices modal_matrices(const TireParams& params, PressureTerm pressure, Frame frame,
                             DampingModel damping, int n, double Omega_rad_s);

}  // namespace ringtire
