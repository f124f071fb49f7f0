#pragma once
// Tire parameters from measured transfer functions: weighted nonlinear least squares with Ceres
// Solver (bounds, robust losses, covariance). No I/O: the caller reads the measured FRFs.
//
// The model of every measured FRF is one named function of function_table() (frf_functions.h),
// evaluated with evaluate_named_block() over the measured frequencies for the tire of the current
// parameter vector (one FrfModel per evaluation). The fitted parameters are varied in log space,
// p = p_start exp(x), which keeps them positive and makes the steps relative; the bounds of
// param_table() become bounds on x.
//
//   residual complex (default):   r_k = w_k (H(omega_k; p) - H_k)                  (re, im)
//   residual logmag-phase:        r_k = w_k |H_k| ln(H(omega_k; p) / H_k)           (ln|.|, phase)
//   weight relative (default):    w_k = 1 / |H_k|,  uniform: w_k = 1 / rms_k |H_k| of that FRF
//
// (the second form is the first to first order in the misfit). With the complex residual the fit
// runs in two stages (FitOptions::log_stage): log magnitude and phase from the start, then the
// complex residual from that solution with the relative weights taken from its model,
// 1/|H(omega_k; p1)|: measured weights would correlate with the noise and bias the fit. Ceres
// minimizes cost = 1/2 sum rho(r^2). The covariance of x is Ceres' (J^T J)^-1 scaled by the
// residual variance s^2 = 2 cost / (m - p) (m residuals, p fitted parameters), i.e. the noise level
// is estimated from the misfit; it is transformed to the parameters to first order, cov(p_i, p_j) =
// p_i p_j cov(x_i, x_j).
//
// The Jacobian of the residuals: analytic from dH/dp of TransferDerivativeModel (derivatives.h,
// forward mode through the n-series) with dp/dx = p,
//   complex:        dr_k/dx_i = w_k p_i dH/dp_i
//   logmag-phase:   dr_k/dx_i = w_k |H_k| p_i (dH/dp_i) / H
// or central differences of the residuals. The Levenberg-Marquardt iterations use central
// differences by default (FitOptions::jacobian): 2 p + 1 evaluations of the batched kernel
// (frf_functions.h) cost less than one forward-mode pass, which is not batched. The covariance
// and the condition number of J^T J always come from the analytic Jacobian at the solution, free
// of the differences' rounding (about 1e-10 relative in J, above the rank threshold 1e-14).
//
// Identifiability: a parameter whose relative standard deviation sigma_p / p exceeds
// FitOptions::max_relative_sigma, a parameter that ends on a bound, and every parameter of a
// rank-deficient J^T J (Ceres' covariance fails) are flagged not identifiable.

#include <Eigen/Dense>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <ringtire/frf_functions.h>
#include <ringtire/params.h>
#include <ringtire/transfer.h>

namespace ringtire {

/// One measured transfer function: a function of function_table() at the contact point (or at
/// the model's points for a T element), values in the unit of function_unit(f, quantity).
struct MeasuredFrf {
  std::string function;        ///< name in function_table(): H22, Hb1, ...
  std::vector<double> f_hz;    ///< frequencies [Hz], each > 0
  std::vector<cdouble> value;  ///< measured values [function_unit(f, quantity)]
  std::string source;          ///< where it came from (a file name), for messages
};

/// The parameters a fit may vary.
inline constexpr const char* kFitParameterKeys[] = {"EI", "kw", "kv", "lambda"};

enum class FitResidual { complex, logmag_phase };
enum class FitLoss { none, huber, cauchy };
enum class FitWeight { relative, uniform };
enum class FitJacobian { analytic, central };
const char* to_string(FitResidual v);
const char* to_string(FitLoss v);
const char* to_string(FitWeight v);
const char* to_string(FitJacobian v);
/// InputError naming `option` and the allowed names.
FitResidual parse_fit_residual(std::string_view s, const std::string& option = "residual");
FitLoss parse_fit_loss(std::string_view s, const std::string& option = "loss");
FitWeight parse_fit_weight(std::string_view s, const std::string& option = "weight");
FitJacobian parse_fit_jacobian(std::string_view s, const std::string& option = "jacobian");

struct FitOptions {
  /// Keys of kFitParameterKeys to vary, each once; the others stay at the start tire's values.
  std::vector<std::string> parameters = {"EI", "kw", "kv", "lambda"};
  Quantity quantity = Quantity::receptance;  ///< of every measured FRF
  FitResidual residual = FitResidual::complex;
  FitWeight weight = FitWeight::relative;
  FitLoss loss = FitLoss::none;
  /// The Jacobian of the iterations: central differences (faster) or analytic (dH/dp, forward
  /// mode). The covariance is from the analytic Jacobian either way.
  FitJacobian jacobian = FitJacobian::central;
  /// Scale a of the robust loss (Huber, Cauchy), in units of the weighted residual [-], > 0.
  double loss_scale = 0.1;
  /// With the complex residual: first fit in log magnitude and phase from the start (fewer local
  /// minima far from the solution), then the complex residual from there, with relative
  /// weights 1/|H| of the first stage's model instead of the noisy measured |H_k|.
  bool log_stage = true;
  int max_iterations = 100;  ///< Levenberg-Marquardt iterations per stage, [1, 10000]
  /// Relative change of the cost below which Ceres stops [-], (0, 1).
  double function_tolerance = 1e-12;
  /// Relative step of x below which Ceres stops [-], (0, 1).
  double parameter_tolerance = 1e-10;
  /// A parameter with sigma_p / p above this is reported as not identifiable [-], (0, 1e3].
  double max_relative_sigma = 0.5;
  /// Throws InputError naming the field, its value, unit and allowed range.
  void validate() const;
};

/// One fitted parameter.
struct FitParameter {
  std::string key;        ///< EI, kw, kv, lambda
  std::string unit;       ///< N m^2, N/m^2, -
  double start = 0.0;     ///< start value [unit]
  double value = 0.0;     ///< fitted value [unit]
  double sigma = 0.0;     ///< standard deviation, first order from the log-space covariance [unit];
                          ///< NaN when the covariance is rank-deficient
  double lower = 0.0;     ///< bound of the fit [unit] (param_table())
  double upper = 0.0;     ///< bound of the fit [unit]
  bool at_bound = false;  ///< ended within 1e-6 (relative) of a bound
  bool identifiable = true;  ///< false: see `reason`
  std::string reason;        ///< why not identifiable, empty otherwise
  [[nodiscard]] double relative_sigma() const { return sigma / value; }
};

struct FitResult {
  bool converged = false;        ///< Ceres reported CONVERGENCE (not only a usable solution)
  bool usable = false;           ///< Ceres' IsSolutionUsable()
  std::string message;           ///< Ceres' termination message (of the last stage)
  int iterations = 0;            ///< LM iterations taken (both stages)
  double initial_cost = 0;       ///< 1/2 sum rho(r^2) at the start of the last stage [-]
  double final_cost = 0;         ///< at the solution [-]
  int residuals = 0;             ///< m: number of scalar residuals (2 per frequency point)
  double residual_variance = 0;  ///< s^2 = 2 cost / (m - p) [-]
  /// rms of the relative misfit |H(p) - H_k| / |H_k| over all points at the solution [-]
  double rms_relative_misfit = 0;
  TireParams params;                     ///< the start tire with the fitted values
  std::vector<FitParameter> parameters;  ///< in the order of FitOptions::parameters
  bool covariance_ok = false;            ///< false: J^T J rank-deficient (Ceres' covariance failed)
  Eigen::MatrixXd covariance;            ///< cov(p_i, p_j) [unit_i unit_j]; NaN when !covariance_ok
  Eigen::MatrixXd correlation;           ///< cov_ij / (sigma_i sigma_j) [-]
  double reciprocal_condition = 0;       ///< smallest / largest eigenvalue of J^T J (log space) [-]
  [[nodiscard]] bool all_identifiable() const;
};

/// Fits the parameters of options.parameters, starting from `start`, to the measured FRFs with
/// the model settings `model` (ring, speed, modes, tail, points). Throws InputError for bad input
/// (an unknown function or parameter, a start value outside its range or <= 0, empty data, a
/// frequency <= 0, a zero measured value with relative weights, fewer residuals than
/// parameters); a fit that does not converge is a result with converged = false.
FitResult fit_frf(const TireParams& start, const FrfOptions& model,
                  std::span<const MeasuredFrf> measured, const FitOptions& options);

}  // namespace ringtire
