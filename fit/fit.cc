// Tire parameters from measured FRFs by weighted nonlinear least squares (fit.h), with Ceres
// Solver: Levenberg-Marquardt with bounds, robust losses and the covariance of the solution.
#include <ringtire/fit.h>

#include <ceres/ceres.h>
#include <ceres/dynamic_cost_function.h>
#include <ceres/dynamic_numeric_diff_cost_function.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <set>

#include <ringtire/derivatives.h>

#include "solver/number_text.h"

namespace ringtire {
namespace {

/// The central differences' steps reach max(sqrt(eps), 1e-6 |x|) beyond x, and exp(x) rounds;
/// the bounds of x are pulled in by this much (log space, i.e. relative) so that every evaluated
/// tire stays valid.
constexpr double kBoundMargin = 1e-4;
/// A fitted value within this relative distance of a bound counts as on the bound [-].
constexpr double kAtBoundTolerance = 1e-3;
/// Ceres' default bound on the reciprocal condition number of J^T J for a covariance [-].
constexpr double kMinReciprocalCondition = 1e-14;

std::string allowed_keys() {
  std::string s;
  for (const char* k : kFitParameterKeys) s += (s.empty() ? "" : ", ") + std::string(k);
  return s;
}

/// One measured FRF, prepared: the function, omega, measured values and weights.
struct PreparedFrf {
  const FunctionInfo* fn = nullptr;
  std::vector<double> omega_rad_s;
  std::vector<cdouble> measured;
  std::vector<double> weight;  ///< w_k [1/unit]
};

/// The model's FRF of one measured function for the tire of parameter vector x.
class FrfFunctor {
 public:
  FrfFunctor(const TireParams& base, const FrfOptions& model, std::vector<const ParamInfo*> keys,
             std::vector<double> start, const PreparedFrf& data, Quantity quantity,
             FitResidual residual)
      : base_(base),
        model_(model),
        keys_(std::move(keys)),
        start_(std::move(start)),
        data_(data),
        quantity_(quantity),
        residual_(residual) {}

  /// The tire of x: p_i = p_start,i exp(x_i).
  TireParams tire(double const* const* x) const {
    TireParams p = base_;
    for (std::size_t i = 0; i < keys_.size(); ++i)
      p.*(keys_[i]->field) = start_[i] * std::exp(x[i][0]);
    return p;
  }

  /// H(omega_k; p) into out; false when the tire is invalid or a value is not finite.
  bool model_values(const TireParams& p, std::vector<cdouble>& out) const {
    try {
      const FrfModel model(p, model_);
      FrfBlockWorkspace ws(model);
      out.resize(data_.omega_rad_s.size());
      const FunctionInfo* fns[] = {data_.fn};
      return evaluate_named_block(model, ws, data_.omega_rad_s, fns, quantity_, out);
    } catch (const InputError&) {
      return false;  // a step outside the valid tires: Ceres rejects it
    }
  }

  void set_residual(FitResidual residual) { residual_ = residual; }

  bool operator()(double const* const* x, double* r) const {
    std::vector<cdouble> h;
    if (!model_values(tire(x), h)) return false;
    return residuals(h, r);
  }

  /// The residuals of the model values h into r; false when one is not finite.
  bool residuals(const std::vector<cdouble>& h, double* r) const {
    for (std::size_t k = 0; k < h.size(); ++k) {
      const cdouble hk = data_.measured[k];
      cdouble e;
      if (residual_ == FitResidual::complex) {
        e = data_.weight[k] * (h[k] - hk);  // r_k = w_k (H - H_k)
      } else {
        if (h[k] == cdouble(0.0)) return false;
        e = data_.weight[k] * std::abs(hk) * std::log(h[k] / hk);  // w_k |H_k| ln(H / H_k)
      }
      if (!std::isfinite(e.real()) || !std::isfinite(e.imag())) return false;
      r[2 * k] = e.real();
      r[2 * k + 1] = e.imag();
    }
    return true;
  }

  /// d r / d x_i into jac[i] (the rows of the residuals, NULL blocks skipped) for the tire p of
  /// model values h: dr_k/dx_i = w_k p_i dH/dp_i (complex) or w_k |H_k| p_i (dH/dp_i) / H
  /// (log magnitude and phase), with dH/dp from the forward-mode derivative model.
  bool jacobian(const TireParams& p, const std::vector<cdouble>& h, double** jac) const {
    std::vector<std::string> wrt;
    for (const auto* k : keys_) wrt.emplace_back(k->key);
    try {
      const TransferDerivativeModel dmodel(p, model_, wrt);
      for (std::size_t k = 0; k < h.size(); ++k) {
        const double omega = data_.omega_rad_s[k];
        const TransferDerivative d = dmodel.evaluate(omega);
        if (!d.finite) return false;
        const cdouble scale = residual_ == FitResidual::complex
                                  ? cdouble(data_.weight[k])
                                  : data_.weight[k] * std::abs(data_.measured[k]) / h[k];
        for (std::size_t i = 0; i < keys_.size(); ++i) {
          if (jac[i] == nullptr) continue;
          const cdouble dh = apply_quantity(*data_.fn, quantity_, omega,
                                            function_derivative(*data_.fn, d.T, d.dT[i]));
          const cdouble dr = scale * (p.*(keys_[i]->field)) * dh;  // dp_i/dx_i = p_i
          if (!std::isfinite(dr.real()) || !std::isfinite(dr.imag())) return false;
          jac[i][2 * k] = dr.real();
          jac[i][2 * k + 1] = dr.imag();
        }
      }
    } catch (const InputError&) {
      return false;
    }
    return true;
  }

 private:
  TireParams base_;
  FrfOptions model_;
  std::vector<const ParamInfo*> keys_;
  std::vector<double> start_;
  const PreparedFrf& data_;
  Quantity quantity_;
  FitResidual residual_;
};

/// The residual block of one measured FRF with the analytic Jacobian of FrfFunctor::jacobian.
class AnalyticFrfCost final : public ceres::DynamicCostFunction {
 public:
  explicit AnalyticFrfCost(const FrfFunctor& f) : f_(f) {}
  bool Evaluate(double const* const* x, double* r, double** jac) const override {
    const TireParams p = f_.tire(x);
    std::vector<cdouble> h;
    if (!f_.model_values(p, h) || !f_.residuals(h, r)) return false;
    return jac == nullptr || f_.jacobian(p, h, jac);
  }

 private:
  const FrfFunctor& f_;
};

PreparedFrf prepare(const MeasuredFrf& m, const FrfOptions& model, FitWeight weight) {
  const std::string where =
      "measured FRF " + m.function + (m.source.empty() ? "" : " (" + m.source + ")");
  PreparedFrf out;
  out.fn = resolve_functions({m.function}, model).front();
  if (m.f_hz.empty()) throw InputError("measured", where + " holds no frequency point");
  if (m.f_hz.size() != m.value.size()) {
    throw InputError("measured", where + ": " + std::to_string(m.f_hz.size()) +
                                     " frequencies but " + std::to_string(m.value.size()) +
                                     " values");
  }
  double sum2 = 0.0;
  for (std::size_t k = 0; k < m.f_hz.size(); ++k) {
    const double f = m.f_hz[k];
    if (!std::isfinite(f) || f <= 0.0 || f > 1e6) {
      throw InputError("measured", where + ": frequency f_hz = " + number_text(f) +
                                       " Hz at point " + std::to_string(k + 1) +
                                       " is out of range: allowed (0, 1e6] Hz");
    }
    const cdouble v = m.value[k];
    if (!std::isfinite(v.real()) || !std::isfinite(v.imag())) {
      throw InputError("measured",
                       where + ": the value at f_hz = " + number_text(f) + " Hz is not finite");
    }
    if (weight == FitWeight::relative && v == cdouble(0.0)) {
      throw InputError("measured", where + ": the value at f_hz = " + number_text(f) +
                                       " Hz is 0, which relative weights (1/|H|) cannot weigh; "
                                       "use weight uniform");
    }
    sum2 += std::norm(v);
    out.omega_rad_s.push_back(2.0 * std::numbers::pi * f);
    out.measured.push_back(v);
  }
  const double rms = std::sqrt(sum2 / static_cast<double>(m.value.size()));
  if (!(rms > 0.0)) throw InputError("measured", where + ": every value is 0");
  for (const cdouble v : out.measured) {
    out.weight.push_back(weight == FitWeight::relative ? 1.0 / std::abs(v) : 1.0 / rms);
  }
  return out;
}

}  // namespace

const char* to_string(FitResidual v) {
  return v == FitResidual::complex ? "complex" : "logmag-phase";
}
const char* to_string(FitLoss v) {
  switch (v) {
    case FitLoss::none:
      return "none";
    case FitLoss::huber:
      return "huber";
    case FitLoss::cauchy:
      return "cauchy";
  }
  return "?";
}
const char* to_string(FitWeight v) { return v == FitWeight::relative ? "relative" : "uniform"; }
const char* to_string(FitJacobian v) { return v == FitJacobian::analytic ? "analytic" : "central"; }

FitResidual parse_fit_residual(std::string_view s, const std::string& option) {
  if (s == "complex") return FitResidual::complex;
  if (s == "logmag-phase") return FitResidual::logmag_phase;
  throw InputError(option, option + ": unknown residual '" + std::string(s) +
                               "': allowed complex, logmag-phase");
}
FitLoss parse_fit_loss(std::string_view s, const std::string& option) {
  if (s == "none") return FitLoss::none;
  if (s == "huber") return FitLoss::huber;
  if (s == "cauchy") return FitLoss::cauchy;
  throw InputError(option,
                   option + ": unknown loss '" + std::string(s) + "': allowed none, huber, cauchy");
}
FitJacobian parse_fit_jacobian(std::string_view s, const std::string& option) {
  if (s == "analytic") return FitJacobian::analytic;
  if (s == "central") return FitJacobian::central;
  throw InputError(
      option, option + ": unknown Jacobian '" + std::string(s) + "': allowed analytic, central");
}
FitWeight parse_fit_weight(std::string_view s, const std::string& option) {
  if (s == "relative") return FitWeight::relative;
  if (s == "uniform") return FitWeight::uniform;
  throw InputError(option,
                   option + ": unknown weight '" + std::string(s) + "': allowed relative, uniform");
}

void FitOptions::validate() const {
  if (parameters.empty()) {
    throw InputError("fit", "no parameter to fit: give one or more of " + allowed_keys());
  }
  std::set<std::string> seen;
  for (const auto& key : parameters) {
    if (std::find(std::begin(kFitParameterKeys), std::end(kFitParameterKeys), key) ==
        std::end(kFitParameterKeys)) {
      throw InputError("fit", "unknown fit parameter '" + key + "': allowed " + allowed_keys());
    }
    if (!seen.insert(key).second) {
      throw InputError("fit", "fit parameter '" + key + "' is given twice");
    }
  }
  if (!(loss_scale > 0.0) || !std::isfinite(loss_scale) || loss_scale > 1e6) {
    throw InputError("loss_scale",
                     "loss_scale (scale of the robust loss) = " + number_text(loss_scale) +
                         " (weighted residual, -) is out of range: allowed (0, 1e6]");
  }
  if (max_iterations < 1 || max_iterations > 10000) {
    throw InputError("max_iterations", "max_iterations = " + std::to_string(max_iterations) +
                                           " is out of range: allowed [1, 10000]");
  }
  const auto unit_interval = [](double v, const char* name) {
    if (!(v > 0.0 && v < 1.0)) {
      throw InputError(name, std::string(name) + " = " + number_text(v) +
                                 " (relative, -) is out of range: allowed (0, 1)");
    }
  };
  unit_interval(function_tolerance, "function_tolerance");
  unit_interval(parameter_tolerance, "parameter_tolerance");
  if (!(max_relative_sigma > 0.0 && max_relative_sigma <= 1e3)) {
    throw InputError("max_relative_sigma",
                     "max_relative_sigma (identifiability threshold of "
                     "sigma/value) = " +
                         number_text(max_relative_sigma) +
                         " (-) is out of range: allowed (0, 1000]");
  }
}

bool FitResult::all_identifiable() const {
  return std::all_of(parameters.begin(), parameters.end(),
                     [](const FitParameter& p) { return p.identifiable; });
}

FitResult fit_frf(const TireParams& start, const FrfOptions& model,
                  std::span<const MeasuredFrf> measured, const FitOptions& options) {
  options.validate();
  start.validate();
  model.validate();
  if (measured.empty()) throw InputError("measured", "no measured FRF given");

  const std::size_t np = options.parameters.size();
  std::vector<const ParamInfo*> keys;
  std::vector<double> p_start;
  for (const auto& key : options.parameters) {
    const ParamInfo* info = find_param(key);
    const double v = start.*(info->field);
    // Eq. p = p_start exp(x) needs p_start > 0 (log space).
    if (!(v > 0.0)) {
      throw InputError(key, "start value of " + key + " = " + number_text(v) + " [" + info->unit +
                                "] cannot start a fit in log space (p = p_start exp(x)): must "
                                "be > 0 (range of " +
                                key + ": " + param_range_text(*info) + ")");
    }
    keys.push_back(info);
    p_start.push_back(v);
  }

  std::vector<PreparedFrf> data;
  std::size_t m = 0;
  for (const auto& meas : measured) {
    data.push_back(prepare(meas, model, options.weight));
    m += 2 * data.back().omega_rad_s.size();
  }
  if (m <= np) {
    throw InputError("measured", std::to_string(m) + " residuals (2 per point) for " +
                                     std::to_string(np) + " parameters: need more than " +
                                     std::to_string(np));
  }

  std::vector<double> x(np, 0.0);
  std::vector<double*> blocks;
  for (std::size_t i = 0; i < np; ++i) blocks.push_back(&x[i]);
  std::vector<std::unique_ptr<FrfFunctor>> functors;
  for (const auto& d : data) {
    functors.push_back(std::make_unique<FrfFunctor>(start, model, keys, p_start, d,
                                                    options.quantity, options.residual));
  }
  // One problem per stage, over the same x: one residual block (cost function) per measured FRF.
  const auto make_problem = [&](FitResidual residual, FitJacobian jacobian) {
    auto problem = std::make_unique<ceres::Problem>();
    for (std::size_t j = 0; j < data.size(); ++j) {
      functors[j]->set_residual(residual);
      ceres::DynamicCostFunction* cost = nullptr;
      if (jacobian == FitJacobian::analytic) {
        cost = new AnalyticFrfCost(*functors[j]);
      } else {
        cost = new ceres::DynamicNumericDiffCostFunction<FrfFunctor, ceres::CENTRAL>(
            functors[j].get(), ceres::DO_NOT_TAKE_OWNERSHIP);
      }
      for (std::size_t i = 0; i < np; ++i) cost->AddParameterBlock(1);
      cost->SetNumResiduals(static_cast<int>(2 * data[j].omega_rad_s.size()));
      ceres::LossFunction* loss = nullptr;
      if (options.loss == FitLoss::huber) loss = new ceres::HuberLoss(options.loss_scale);
      if (options.loss == FitLoss::cauchy) loss = new ceres::CauchyLoss(options.loss_scale);
      problem->AddResidualBlock(cost, loss, blocks);
    }
    for (std::size_t i = 0; i < np; ++i) {
      // Bounds of param_table() in log space; a lower bound 0 is the log's own.
      const ParamInfo& info = *keys[i];
      problem->SetParameterUpperBound(blocks[i], 0, std::log(info.hi / p_start[i]) - kBoundMargin);
      if (info.lo > 0.0) {
        problem->SetParameterLowerBound(blocks[i], 0,
                                        std::log(info.lo / p_start[i]) + kBoundMargin);
      }
    }
    return problem;
  };

  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.max_num_iterations = options.max_iterations;
  so.function_tolerance = options.function_tolerance;
  so.parameter_tolerance = options.parameter_tolerance;
  so.gradient_tolerance = 1e-14;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  int iterations = 0;
  std::unique_ptr<ceres::Problem> problem;
  if (options.log_stage && options.residual == FitResidual::complex) {
    // Stage 1 in log magnitude and phase: a resonance that the start tire puts at the wrong
    // frequency costs a bounded misfit there, where the complex residual has local minima.
    problem = make_problem(FitResidual::logmag_phase, options.jacobian);
    ceres::Solve(so, problem.get(), &summary);
    iterations += static_cast<int>(summary.iterations.size()) - 1;
    if (options.weight == FitWeight::relative) {
      // Relative weights from the model at the stage-1 solution, 1/|H(omega_k; p1)|: the
      // measured |H_k| carries the noise, which would correlate with the residual and bias the
      // complex fit by O(noise^2).
      TireParams p1 = start;
      for (std::size_t i = 0; i < np; ++i) p1.*(keys[i]->field) = p_start[i] * std::exp(x[i]);
      for (std::size_t j = 0; j < data.size(); ++j) {
        std::vector<cdouble> h;
        if (!functors[j]->model_values(p1, h)) continue;  // keep the measured weights
        bool usable = true;
        for (const cdouble v : h) usable = usable && std::abs(v) > 0.0;
        if (!usable) continue;
        for (std::size_t k = 0; k < h.size(); ++k) data[j].weight[k] = 1.0 / std::abs(h[k]);
      }
    }
  }
  problem = make_problem(options.residual, options.jacobian);
  ceres::Solve(so, problem.get(), &summary);
  iterations += static_cast<int>(summary.iterations.size()) - 1;

  FitResult r;
  r.converged = summary.termination_type == ceres::CONVERGENCE;
  r.usable = summary.IsSolutionUsable();
  r.message = summary.message;
  r.iterations = iterations;
  r.initial_cost = summary.initial_cost;
  r.final_cost = summary.final_cost;
  r.residuals = static_cast<int>(m);
  // s^2 = 2 cost / (m - p), the unbiased residual variance of nonlinear least squares (Seber &
  // Wild, Nonlinear Regression, 1989, Sec. 2.1): the noise level estimated from the misfit.
  r.residual_variance = 2.0 * summary.final_cost / static_cast<double>(m - np);
  r.params = start;
  for (std::size_t i = 0; i < np; ++i) r.params.*(keys[i]->field) = p_start[i] * std::exp(x[i]);

  // rms relative misfit at the solution
  double misfit2 = 0.0;
  std::size_t points = 0;
  for (std::size_t j = 0; j < data.size(); ++j) {
    std::vector<cdouble> h;
    if (!functors[j]->model_values(r.params, h)) {
      misfit2 = std::numeric_limits<double>::quiet_NaN();
      break;
    }
    for (std::size_t k = 0; k < h.size(); ++k) {
      misfit2 += std::norm(h[k] - data[j].measured[k]) / std::norm(data[j].measured[k]);
    }
    points += h.size();
  }
  r.rms_relative_misfit =
      std::sqrt(misfit2 / static_cast<double>(std::max<std::size_t>(points, 1)));

  // J of the log-space problem at the solution, analytic: the reciprocal condition number of
  // J^T J is compared with 1e-14, below the rounding of central differences (about 1e-10
  // relative in J). Problem::Evaluate gives J with the robust loss's correction, as Ceres'
  // covariance uses it.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.covariance = Eigen::MatrixXd::Constant(np, np, nan);
  r.correlation = Eigen::MatrixXd::Constant(np, np, nan);
  {
    ceres::CRSMatrix jac;
    ceres::Problem::EvaluateOptions eo;
    eo.parameter_blocks = blocks;
    bool have_jacobian = false;
    if (options.jacobian != FitJacobian::analytic) {
      have_jacobian = make_problem(options.residual, FitJacobian::analytic)
                          ->Evaluate(eo, nullptr, nullptr, nullptr, &jac);
    }
    if (!have_jacobian) have_jacobian = problem->Evaluate(eo, nullptr, nullptr, nullptr, &jac);
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(jac.num_rows, jac.num_cols);
    for (int row = 0; row < jac.num_rows; ++row) {
      for (int k = jac.rows[row]; k < jac.rows[row + 1]; ++k) J(row, jac.cols[k]) = jac.values[k];
    }
    // (J^T J)^-1 = V S^-2 V^T from the SVD J = U S V^T, as Ceres' DENSE_SVD covariance forms it;
    // the reciprocal condition number of J^T J is (s_min / s_max)^2.
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinV);
    const Eigen::VectorXd& sv = svd.singularValues();
    const double smax = sv.size() > 0 ? sv.maxCoeff() : 0.0;
    r.reciprocal_condition =
        have_jacobian && smax > 0.0 ? (sv.minCoeff() / smax) * (sv.minCoeff() / smax) : 0.0;
    // A J^T J whose reciprocal condition number is below Ceres' threshold is rank-deficient: no
    // covariance, every parameter flagged, instead of a pseudo-inverse's confident numbers.
    r.covariance_ok = r.reciprocal_condition >= kMinReciprocalCondition;
    if (r.covariance_ok) {
      const Eigen::MatrixXd V = svd.matrixV();
      const Eigen::MatrixXd cov_x =
          V * sv.array().square().inverse().matrix().asDiagonal() * V.transpose();
      for (std::size_t i = 0; i < np; ++i) {
        for (std::size_t j = 0; j < np; ++j) {
          const auto ii = static_cast<Eigen::Index>(i), jj = static_cast<Eigen::Index>(j);
          // cov(p) = s^2 D (J^T J)^-1 D, D = diag(p) = dp/dx (first order; Seber & Wild,
          // Sec. 2.1)
          r.covariance(ii, jj) = r.residual_variance * cov_x(ii, jj) * r.params.*(keys[i]->field) *
                                 r.params.*(keys[j]->field);
        }
      }
      for (Eigen::Index i = 0; i < r.covariance.rows(); ++i) {
        for (Eigen::Index j = 0; j < r.covariance.cols(); ++j) {
          r.correlation(i, j) =
              r.covariance(i, j) / std::sqrt(r.covariance(i, i) * r.covariance(j, j));
        }
      }
    }
  }

  for (std::size_t i = 0; i < np; ++i) {
    FitParameter fp;
    fp.key = keys[i]->key;
    fp.unit = keys[i]->unit;
    fp.start = p_start[i];
    fp.value = r.params.*(keys[i]->field);
    fp.lower = keys[i]->lo;
    fp.upper = keys[i]->hi;
    fp.sigma = r.covariance_ok ? std::sqrt(r.covariance(i, i)) : nan;
    fp.at_bound = fp.value >= fp.upper * (1.0 - kAtBoundTolerance) ||
                  (fp.lower > 0.0 && fp.value <= fp.lower * (1.0 + kAtBoundTolerance));
    if (!r.covariance_ok) {
      fp.identifiable = false;
      fp.reason = "J^T J is rank-deficient (reciprocal condition number " +
                  number_text(r.reciprocal_condition, 3) + " < " +
                  number_text(kMinReciprocalCondition, 3) + "): no covariance";
    } else if (fp.at_bound) {
      fp.identifiable = false;
      fp.reason = "ended on the bound of its range " + param_range_text(*keys[i]);
    } else if (!(fp.relative_sigma() <= options.max_relative_sigma)) {
      fp.identifiable = false;
      fp.reason = "relative standard deviation " + number_text(fp.relative_sigma(), 3) +
                  " exceeds the threshold " + number_text(options.max_relative_sigma, 3);
    }
    r.parameters.push_back(fp);
  }
  return r;
}

}  // namespace ringtire
