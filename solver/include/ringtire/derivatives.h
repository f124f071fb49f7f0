#pragma once
// Derivatives of the model's predictions with respect to its parameters (sensitivity analysis).
//
//   natural_frequency_derivatives  d omega / d p of every natural frequency of order n
//     extensible ring, and the free wheel's n = 0, 1 blocks without a closed form: first-order
//       perturbation of the quadratic eigenproblem of Eq. (3.11), P(w) x = 0, y^H P(w) = 0,
//       dw = -y^H dP(w) x / (y^H P'(w) x),  dP = -w^2 dM + w dC + dK,  P' = -2 w M + C
//     in-extensible ring: the closed forms Eqs. (3.29) (n >= 2, and n = 0, 1 of the fixed
//       wheel), (3.30) (n = 1, free wheel) and (3.31) (n = 0, free wheel, follower pressure
//       term) differentiated analytically
//   TransferDerivativeModel        d T(phi, phi0) / d p of the transfer matrix, forward-mode (dual
//     numbers) through the n-series and its tail: the in-extensible ring's Eqs. (6.8)-(6.11), the
//     extensible ring's Fourier orders of Eqs. (3.3)-(3.5) with every damping model
//   case_function_derivatives      d/dp of the Case I/II/III functions of Eqs. (7.15)-(7.22)
//     from H and dH/dp, by the synthesis of Eq. (7.13) differentiated
//
// The parameters are named by their keys in param_table() plus "Omega" (the rotating speed);
// derivatives are per unit of the key's SI unit ([rad/s per N m^2] for EI, ...).

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <ringtire/frf_functions.h>
#include <ringtire/modes.h>
#include <ringtire/params.h>
#include <ringtire/synthesis.h>
#include <ringtire/transfer.h>

namespace ringtire {

/// The key of the rotating speed among the derivative parameters [rad/s].
inline constexpr const char* kOmegaKey = "Omega";

/// The keys natural_frequency_derivatives accepts: the parameters of the matrices of Eq. (3.11),
/// in each of which they are polynomials of degree <= 2 (all but R), and Omega.
std::vector<std::string> mode_derivative_keys();
/// The keys TransferDerivativeModel accepts (the parameters of both rings but R, and Omega).
std::vector<std::string> transfer_derivative_keys();
/// Throws InputError (parameter "wrt") for a key that is not in `allowed`, listing them.
void check_derivative_keys(std::span<const std::string> wrt, std::span<const std::string> allowed,
                           std::string_view what);
/// The unit of the key ("N m^2", "rad/s").
std::string derivative_key_unit(std::string_view key);

/// How a frequency derivative was obtained.
enum class DerivativeMethod { closed_form, perturbation, rigid };
const char* to_string(DerivativeMethod m);

struct FrequencyDerivative {
  NaturalFrequency frequency;  ///< the root, as natural_frequencies() gives it
  /// d omega / d p for each key of wrt, in the frame of ModeOptions::frame [rad/s per unit of p];
  /// the real part of the derivative of a complex (unstable) root.
  std::vector<double> d_omega;
  DerivativeMethod method = DerivativeMethod::perturbation;
};

/// d omega / d p of every root of natural_frequencies(p, opt, n, Omega_rad_s), in its order.
/// The rigid roots have the derivatives of their closed values (0, or Omega for n = 1 in the
/// rotating frame). A root whose perturbation denominator vanishes (a double root) gets NaN.
/// InputError for a key not in mode_derivative_keys().
std::vector<FrequencyDerivative> natural_frequency_derivatives(const TireParams& p,
                                                               const ModeOptions& opt, int n,
                                                               double Omega_rad_s,
                                                               std::span<const std::string> wrt);
/// The same roots by the perturbation formula only (no closed form): the second formulation.
std::vector<FrequencyDerivative> natural_frequency_derivatives_by_perturbation(
    const TireParams& p, const ModeOptions& opt, int n, double Omega_rad_s,
    std::span<const std::string> wrt);

/// T and its derivatives at one frequency.
struct TransferDerivative {
  Matrix5c T = Matrix5c::Zero();  ///< the transfer matrix of Eqs. (6.10)/(6.11) [receptance]
  std::vector<Matrix5c> dT;       ///< dT / dp for each key of wrt [receptance per unit of p]
  bool finite = true;             ///< false when any value is not finite
};

/// The derivative model: the per-order coefficients (in-extensible ring: Sections 4.2/4.3;
/// extensible ring: the matrices of Eqs. 3.3-3.5 with the damping of FrfOptions::damping) with
/// their derivatives, and the tail sums of the orders n > N with theirs, precomputed once.
class TransferDerivativeModel {
 public:
  /// Either ring and damping model; InputError for invalid parameters or options (as FrfModel)
  /// or a key not in transfer_derivative_keys().
  TransferDerivativeModel(const TireParams& params, const FrfOptions& options,
                          std::vector<std::string> wrt);
  ~TransferDerivativeModel();
  TransferDerivativeModel(TransferDerivativeModel&&) noexcept;
  TransferDerivativeModel& operator=(TransferDerivativeModel&&) noexcept;

  [[nodiscard]] const std::vector<std::string>& wrt() const { return wrt_; }
  [[nodiscard]] const FrfOptions& options() const { return options_; }
  /// T and dT/dp at omega [rad/s]; thread-safe (no mutable state).
  [[nodiscard]] TransferDerivative evaluate(double omega_rad_s) const;

  struct Impl;

 private:
  std::vector<std::string> wrt_;
  FrfOptions options_;
  std::vector<Impl> impl_;  ///< one per key of wrt
};

/// The derivative of synthesize(H, kind, value) along dH (the prescribed values held fixed):
/// with f the forces of the synthesis and g = dH f, Eq. (7.13) differentiated is
///   dF_b = -H_bb^-1 g_b,  dU_r = g_r + H_rb dF_b,
/// i.e. the synthesis of the prescribed displacements -g_b plus g_r: synthesize() itself.
SynthesisResult synthesis_derivative(const Matrix5c& H, const Matrix5c& dH,
                                     const std::array<Prescribed, 5>& kind, const Vector5c& value);
/// d/dp of the eight functions of Eqs. (7.15)-(7.22), from H and dH = dH/dp at the contact
/// point: the inputs and outputs of case_functions_generic() through synthesis_derivative().
CaseValues case_function_derivatives(const Matrix5c& H, const Matrix5c& dH);
/// d/dp of contact_determinant(H) = H11 H22 - H12 H21 (Section 7.5), by the product rule.
cdouble contact_determinant_derivative(const Matrix5c& H, const Matrix5c& dH);
/// d/dp of case2_determinant(H) = alpha44 alpha55 - alpha45 alpha54 (Eq. 7.14), with the alpha
/// block H_rr - H_rb H_bb^-1 H_br differentiated (d H_bb^-1 = -H_bb^-1 dH_bb H_bb^-1).
cdouble case2_determinant_derivative(const Matrix5c& H, const Matrix5c& dH);
/// d/dp of the receptance of the named function f (function_table()), from T and dT = dT/dp of
/// TransferDerivativeModel::evaluate: an element of dT, or the case function or determinant
/// derivative above. The motion factors of apply_quantity() do not depend on p, so
/// apply_quantity(f, q, omega, function_derivative(f, T, dT)) is d/dp of the quantity q.
cdouble function_derivative(const FunctionInfo& f, const Matrix5c& T, const Matrix5c& dT);

}  // namespace ringtire
