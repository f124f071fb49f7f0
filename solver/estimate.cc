#include <ringtire/estimate.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <sstream>
#include <utility>
#include "solver/number_text.h"

namespace ringtire {
namespace {

/// Pressure contribution to k_n at Omega = 0 with sigma0 A = p0 b R (Eq. 2.9) [N/m^2].
double pressure_part(const TireParams& p, PressureTerm pressure, double n2) {
  const double pb = p.p0 * p.b / p.R;
  if (pressure == PressureTerm::follower) return -pb * n2 * (1.0 - n2);  // Eq. (8.3)
  return pb * (1.0 - n2) * (1.0 - n2);  // prestress only (docs/errata.md, entry 1)
}

}  // namespace

double fixed_wheel_frequency_hz(const TireParams& p, PressureTerm pressure, int n) {
  if (n < 0) throw InputError("mode order n = " + std::to_string(n) + " must be >= 0");
  const double n2 = double(n) * n;
  // Eq. (8.3): omega_n^2 = [EI/R^4 n^2 (1-n^2)^2 + P_n + kv + kw n^2] / (rhoA (1 + n^2))
  const double k = p.EI / std::pow(p.R, 4) * n2 * (1.0 - n2) * (1.0 - n2) +
                   pressure_part(p, pressure, n2) + p.kv + p.kw * n2;
  return std::sqrt(k / (p.rhoA * (1.0 + n2))) / (2.0 * std::numbers::pi);
}

namespace {

/// The measured orders: each n >= 0 once, frequencies positive, at least 3 distinct orders.
void check_measured(std::span<const MeasuredFrequency> measured) {
  std::set<int> orders;
  for (const auto& m : measured) {
    if (m.n < 0) {
      throw InputError("measured mode order n = " + std::to_string(m.n) + " must be >= 0");
    }
    if (!std::isfinite(m.f_hz) || m.f_hz <= 0.0) {
      throw InputError("measured frequency of mode n = " + std::to_string(m.n) + " is " +
                       number_text(m.f_hz, 6) + " Hz; it must be a positive number of Hz");
    }
    if (!orders.insert(m.n).second) {
      throw InputError("mode n = " + std::to_string(m.n) +
                       " is given twice; each order may appear once");
    }
  }
  if (orders.size() < 3) {
    throw InputError("estimating EI, kw and kv needs the frequencies of at least 3 distinct "
                     "orders n; got " + std::to_string(orders.size()));
  }
}

/// A fit is a tire only with EI > 0, kw, kv >= 0, each inside its parameter range.
void check_fit(const EstimateResult& r) {
  if (!(r.EI > 0.0) || !(r.kw >= 0.0) || !(r.kv >= 0.0)) {
    throw InputError(
        "the measured frequencies give non-physical stiffnesses (EI = " + number_text(r.EI, 6) +
        " N m^2, kw = " + number_text(r.kw, 6) + " N/m^2, kv = " + number_text(r.kv, 6) +
        " N/m^2); check the orders n and the units (Hz)");
  }
  // A fit outside the parameters' own ranges is no tire either (e.g. EI = 1.5e17 N m^2 from
  // frequencies that the ring model cannot produce): refuse it with the range.
  for (const auto& [key, value] : {std::pair{"EI", r.EI}, {"kw", r.kw}, {"kv", r.kv}}) {
    const ParamInfo& info = *find_param(key);
    if (value > info.hi) {
      throw InputError("the measured frequencies give " + std::string(key) + " = " +
                       number_text(value, 6) + " " + info.unit +
                       ", outside the parameter's range " + param_range_text(info) +
                       ": they do not fit the ring model; check the orders n and the units (Hz)");
    }
  }
}

}  // namespace

EstimateResult estimate_stiffness(const TireParams& p, std::span<const MeasuredFrequency> measured,
                                  const EstimateOptions& opt) {
  check_measured(measured);

  const Eigen::Index rows = static_cast<Eigen::Index>(measured.size());
  Eigen::MatrixXd A(rows, 3);
  Eigen::VectorXd y(rows);
  const double R4 = std::pow(p.R, 4);
  for (Eigen::Index i = 0; i < rows; ++i) {
    const auto& m = measured[static_cast<std::size_t>(i)];
    const double n2 = double(m.n) * m.n;
    const double w = 2.0 * std::numbers::pi * m.f_hz;
    // Eq. (8.3) squared: rhoA (1+n^2) w^2 - P_n = EI n^2 (n^2-1)^2/R^4 + kw n^2 + kv
    A(i, 0) = n2 * (n2 - 1.0) * (n2 - 1.0) / R4;
    A(i, 1) = n2;
    A(i, 2) = 1.0;
    y(i) = p.rhoA * (1.0 + n2) * w * w - pressure_part(p, opt.pressure, n2);
  }
  // Column equilibration makes the condition number a property of the chosen orders only.
  const Eigen::Vector3d scale = A.colwise().norm().transpose();
  if ((scale.array() == 0.0).any()) {
    throw InputError("the measured orders do not determine EI (orders 0 and 1 alone carry no "
                     "bending); add an order n >= 2");
  }
  const Eigen::MatrixXd As = A * scale.cwiseInverse().asDiagonal();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(As, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const auto& sv = svd.singularValues();
  const double cond = sv(0) / sv(2);
  if (!(cond <= opt.max_condition)) {
    throw InputError("the measured orders give an ill-conditioned estimation (condition number " +
                     number_text(cond, 6) + " > " + number_text(opt.max_condition, 6) +
                     "); use orders further apart, e.g. 0, a middle and a high one");
  }
  const Eigen::Vector3d x = svd.solve(y).cwiseQuotient(scale);

  EstimateResult r;
  r.EI = x(0);
  r.kw = x(1);
  r.kv = x(2);
  r.condition_number = cond;
  check_fit(r);
  TireParams fitted = p;
  fitted.EI = r.EI;
  fitted.kw = r.kw;
  fitted.kv = r.kv;
  double sum = 0.0;
  for (const auto& m : measured) {
    const double rel = fixed_wheel_frequency_hz(fitted, opt.pressure, m.n) / m.f_hz - 1.0;
    sum += rel * rel;
  }
  r.rms_relative_residual = std::sqrt(sum / static_cast<double>(measured.size()));
  return r;
}

}  // namespace ringtire
