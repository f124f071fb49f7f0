#pragma once
// Natural frequencies and modes of the ring model (thesis Ch. 3).
//
// For each circumferential order n >= 0 the free vibration is a small quadratic eigenproblem,
// Eq. (3.11):  P(w) X = (-w^2 M + w C + K) X = 0,  C = j G,
// with Hermitian C and K and positive diagonal M:
//   extensible ring     X = (w_n, v_n)            n >= 2, and n = 0, 1 with a fixed wheel  (3.3)
//                       X = (w_1, v_1, u_1)       n = 1, free wheel, u_1 = x* - j z*        (3.4)
//                       X = (w_0, v_0, theta_r)   n = 0, free wheel                          (3.5)
//   in-extensible ring  X = (c_n)                 n >= 2, and n = 0, 1 with a fixed wheel  (4.3)
//                       X = (c_1, u_1)            n = 1, free wheel,  c_n = a_n - j b_n
//                       X = (a_0, theta_r)        n = 0, free wheel
// The roots are found from a scaled linearization of P and polished by Newton's method on det P;
// characteristic_polynomial() gives the printed polynomials (3.13)-(3.15) as an independent check.

#include <complex>
#include <vector>

#include <Eigen/Dense>

#include <ringtire/params.h>

namespace ringtire {

struct ModeOptions {
  RingType ring = RingType::inextensible;
  WheelType wheel = WheelType::free;
  PressureTerm pressure = PressureTerm::follower;
  Frame frame = Frame::rotating;
};

/// The highest circumferential order n accepted by every front end.
inline constexpr int kMaxModeOrder = 2000;

/// low: the flexural (in-extensible-like) set; high: the extensional set (extensible ring only);
/// rigid: the rigid-body roots of the free wheel, 0 for n = 0 (with the follower pressure term)
/// and Omega for n = 1 in the rotating definition (0 in the non-rotating one).
enum class FrequencySet { low, high, rigid };
/// forward: the higher root of a pair (positive at Omega = 0); backward: the lower one
/// (negative at Omega = 0, printed as a magnitude in Table 3.2). Rigid roots are listed once, as
/// forward.
enum class Branch { forward, backward };
const char* to_string(FrequencySet s);
const char* to_string(Branch b);

struct NaturalFrequency {
  int n = 0;
  FrequencySet set = FrequencySet::low;
  Branch branch = Branch::forward;
  double omega_rad_s = 0.0;   ///< signed natural frequency in the chosen frame [rad/s]
  double growth_rad_s = 0.0;  ///< |Im w| [rad/s]; non-zero only for an unstable (complex) root
  double f_hz() const;        ///< omega_rad_s / (2 pi) [Hz]
};

/// The matrices of Eq. (3.11) for order n at speed Omega, rotating frame.
struct ModalBlock {
  Eigen::MatrixXcd M;  ///< mass matrix (real, diagonal)
  Eigen::MatrixXcd C;  ///< j G (Hermitian): coefficient of w
  Eigen::MatrixXcd K;  ///< stiffness (Hermitian)
  /// P(w) = -w^2 M + w C + K
  Eigen::MatrixXcd at(std::complex<double> w) const { return -w * w * M + w * C + K; }
};
ModalBlock modal_block(const TireParams& p, const ModeOptions& opt, int n, double Omega_rad_s);

/// All natural frequencies of order n (n >= 0) at speed Omega [rad/s]: rigid roots first, then the
/// flexible roots in ascending order of omega (the frame conversion omega' = omega - n Omega,
/// Eq. 3.24, is applied after the classification, which is done in the rotating frame).
std::vector<NaturalFrequency> natural_frequencies(const TireParams& p, const ModeOptions& opt,
                                                  int n, double Omega_rad_s);

/// The characteristic polynomial of the extensible ring, coefficients of w^0, w^1, ... (rotating
/// frame): Eq. (3.13) for n >= 2 and for n = 0, 1 with a fixed wheel, Eq. (3.14) for n = 1 and
/// Eq. (3.15) for n = 0 with a free wheel.
std::vector<double> characteristic_polynomial(const TireParams& p, PressureTerm pressure,
                                              WheelType wheel, int n, double Omega_rad_s);

/// Roots of a real polynomial (coefficients low to high), scaled companion matrix + Newton polish.
std::vector<std::complex<double>> polynomial_roots(const std::vector<double>& coeffs);

/// A natural mode, Eqs. (3.16)-(3.18) and (3.22). Amplitudes are complex Fourier amplitudes of
/// order n in the rotating frame: w_n = A, v_n = B, u_1 = C (n = 1, free wheel) or theta_r = C
/// (n = 0, free wheel), normalized so that the largest ring amplitude is 1.
struct NaturalMode {
  NaturalFrequency frequency;
  std::complex<double> A, B, C;
  double D = 0.0;  ///< j B / A, Eqs. (3.16)-(3.18a) (infinite for a purely tangential mode)
  double E = 0.0;  ///< C / A for n = 1 (3.17b), Theta_r / B for n = 0 (the F of 3.18b), else 0
};
NaturalMode natural_mode(const TireParams& p, const ModeOptions& opt, int n, double Omega_rad_s,
                         const NaturalFrequency& f);

/// The mode shape sampled around the ring at time t, Eqs. (3.22)/(3.23): w(theta) = 2 Re(A e^{j psi}),
/// v(theta) = 2 Re(B e^{j psi}), psi = n theta + omega t (factor 1 instead of 2 for n = 0); the
/// wheel x* = Re(C e^{j omega t}), z* = -Im(C e^{j omega t}) for n = 1, theta_r = Re(C e^{j omega t})
/// for n = 0. Dimensionless (normalized as NaturalMode).
struct SampledShape {
  std::vector<double> theta_rad;
  std::vector<double> w;
  std::vector<double> v;
  double x = 0.0;
  double z = 0.0;
  double theta_r = 0.0;
};
SampledShape sample_mode_shape(const NaturalMode& mode, int points, double t_s = 0.0);

}  // namespace ringtire
