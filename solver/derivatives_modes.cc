// d omega / d p of the natural frequencies (solver/include/ringtire/derivatives.h).
#include <ringtire/derivatives.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "solver/ring_coefficients.h"

namespace ringtire {
namespace {

using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool is_omega(std::string_view key) { return key == kOmegaKey; }

/// A copy of the parameters with one key changed (Omega is passed beside them).
TireParams with_value(const TireParams& p, std::string_view key, double value) {
  TireParams q = p;
  q.*(find_param(key)->field) = value;
  return q;
}

/// dP/dp at a fixed w for one key. modal_block() is a polynomial of degree <= 2 in every key of
/// mode_derivative_keys() (M, C linear in rhoA, m, Ir and Omega; K linear in the stiffnesses and
/// masses, quadratic in Omega, Eqs. 3.3-3.5 and 4.3), so the central difference with a step of
/// the key's own size is its exact derivative, up to rounding: the matrices come from the one
/// builder rather than a second, hand-written copy of Eqs. (3.3)-(3.5).
struct BlockDerivative {
  Eigen::MatrixXcd dM, dC, dK;
};
BlockDerivative block_derivative(const TireParams& p, const ModeOptions& opt, int n,
                                 double Omega_rad_s, std::string_view key) {
  const double v = is_omega(key) ? Omega_rad_s : get_param(p, key);
  const double h = v != 0.0 ? std::abs(v) : 1.0;
  ModalBlock plus, minus;
  if (is_omega(key)) {
    plus = modal_block(p, opt, n, Omega_rad_s + h);
    minus = modal_block(p, opt, n, Omega_rad_s - h);
  } else {
    plus = modal_block(with_value(p, key, v + h), opt, n, Omega_rad_s);
    minus = modal_block(with_value(p, key, v - h), opt, n, Omega_rad_s);
  }
  const double s = 0.5 / h;
  return {(plus.M - minus.M) * s, (plus.C - minus.C) * s, (plus.K - minus.K) * s};
}

/// The rotating-frame root of a listed frequency.
cd rotating_root(const NaturalFrequency& f, const ModeOptions& opt, double Omega_rad_s) {
  const double w =
      opt.frame == Frame::nonrotating ? f.omega_rad_s + f.n * Omega_rad_s : f.omega_rad_s;
  return {w, f.growth_rad_s};
}

/// Eq. (3.11) perturbed: dw = -y^H (-w^2 dM + w dC + dK) x / (y^H (-2 w M + C) x), x and y the
/// right and left null vectors of P(w) (the last singular vectors).
std::vector<double> perturbation(const TireParams& p, const ModeOptions& opt, int n,
                                 double Omega_rad_s, cd w, std::span<const std::string> wrt) {
  const ModalBlock b = modal_block(p, opt, n, Omega_rad_s);
  const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(b.at(w), Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Index last = b.M.cols() - 1;
  const Eigen::VectorXcd x = svd.matrixV().col(last);
  const Eigen::VectorXcd y = svd.matrixU().col(last);
  const Eigen::MatrixXcd dP_dw = -2.0 * w * b.M + b.C;
  const cd den = y.dot(dP_dw * x);  // Eigen's dot conjugates the first vector: y^H (..) x
  // A double root (two null vectors) has a vanishing denominator: its derivative is not defined.
  const bool simple = std::abs(den) > 1e-8 * dP_dw.norm();
  std::vector<double> out;
  for (const auto& key : wrt) {
    if (!simple) {
      out.push_back(kNaN);
      continue;
    }
    const BlockDerivative d = block_derivative(p, opt, n, Omega_rad_s, key);
    const cd num = y.dot((-w * w * d.dM + w * d.dC + d.dK) * x);
    out.push_back((-num / den).real());
  }
  return out;
}

/// The derivatives of m_n, g_n, k_n of Section 4.1 (rotating frame) with respect to one key,
/// hand-derived from the coefficients of Eq. (3.28a):
///   m = rhoA (1 + n^2),  g = -4 rhoA n Omega,
///   k = (EI n^2/R^4 + p0 b/R + rhoA Omega^2)(1 - n^2)^2 - f p0 b/R (1 - n^2) + kv + kw n^2
///       - rhoA (1 + n^2) Omega^2     (f = 1 with the follower pressure term, 0 without)
struct ModalDerivative {
  double dm = 0.0, dg = 0.0, dk = 0.0;
};
ModalDerivative inextensible_modal_derivative(const TireParams& p, PressureTerm pressure, int n,
                                              double Omega, std::string_view key) {
  const double nn = n;
  const double n2 = nn * nn;
  const double a = 1.0 - n2;
  const double f = pressure == PressureTerm::follower ? 1.0 : 0.0;
  const double R4 = p.R * p.R * p.R * p.R;
  ModalDerivative d;
  if (key == "rhoA") {
    d.dm = 1.0 + n2;
    d.dg = -4.0 * nn * Omega;
    d.dk = Omega * Omega * (a * a - (1.0 + n2));
  } else if (key == "EI") {
    d.dk = n2 * a * a / R4;
  } else if (key == "p0") {
    d.dk = p.b / p.R * (a * a - f * a);
  } else if (key == "b") {
    d.dk = p.p0 / p.R * (a * a - f * a);
  } else if (key == "kv") {
    d.dk = 1.0;
  } else if (key == "kw") {
    d.dk = n2;
  } else if (is_omega(key)) {
    d.dg = -4.0 * p.rhoA * nn;
    d.dk = 2.0 * p.rhoA * Omega * (a * a - (1.0 + n2));
  }
  return d;
}

/// The closed forms of the in-extensible ring differentiated, or false where none applies.
bool closed_form(const TireParams& p, const ModeOptions& opt, int n, double Omega,
                 const NaturalFrequency& f, std::span<const std::string> wrt,
                 std::vector<double>& out) {
  if (opt.ring != RingType::inextensible || f.growth_rad_s != 0.0) return false;
  const double sign = f.branch == Branch::forward ? 1.0 : -1.0;
  out.clear();
  const bool wheel = opt.wheel == WheelType::free && (n == 0 || n == 1);
  if (!wheel) {
    // Eq. (3.29), the roots of Eq. (3.28a) m w^2 + g w - k = 0:
    //   w = (-g +- sqrt(D)) / (2 m),  D = g^2 + 4 m k
    const InextensibleModal c = inextensible_modal(p, opt.pressure, Frame::rotating, n, Omega);
    const double D = c.g * c.g + 4.0 * c.m * c.k;
    if (!(D > 0.0)) return false;
    const double sq = std::sqrt(D);
    const double w = (-c.g + sign * sq) / (2.0 * c.m);
    for (const auto& key : wrt) {
      const ModalDerivative d = inextensible_modal_derivative(p, opt.pressure, n, Omega, key);
      const double dD = 2.0 * c.g * d.dg + 4.0 * (d.dm * c.k + c.m * d.dk);
      // d/dp of (-g + sign sqrt(D)) / (2 m)
      out.push_back((-d.dg + sign * dD / (2.0 * sq)) / (2.0 * c.m) - w * d.dm / c.m);
    }
    return true;
  }
  if (n == 1) {
    // Eq. (3.30): w = Omega +- sqrt(Q), Q = (2 pi R rhoA + m)(kw + kv) / (2 rhoA m)
    //             = (kw + kv) (pi R / m + 1 / (2 rhoA))
    const double kk = p.kw + p.kv;
    const double Q = kk * (kPi * p.R / p.m + 0.5 / p.rhoA);
    const double sq = std::sqrt(Q);
    for (const auto& key : wrt) {
      double dQ = 0.0;
      if (key == "kw" || key == "kv") dQ = Q / kk;
      if (key == "m") dQ = -kk * kPi * p.R / (p.m * p.m);
      if (key == "rhoA") dQ = -0.5 * kk / (p.rhoA * p.rhoA);
      out.push_back((is_omega(key) ? 1.0 : 0.0) + sign * dQ / (2.0 * sq));
    }
    return true;
  }
  // n = 0, Eq. (3.31): w = +- sqrt(Q), Q = kv (Ir + 2 pi rhoA R^3) / (Ir rhoA)
  //                                      = kv (1 / rhoA + 2 pi R^3 / Ir);
  // it is the root of Eq. (3.28c) with the follower pressure term only (docs/errata.md).
  if (opt.pressure != PressureTerm::follower) return false;
  const double R3 = p.R * p.R * p.R;
  const double Q = p.kv * (1.0 / p.rhoA + 2.0 * kPi * R3 / p.Ir);
  const double sq = std::sqrt(Q);
  for (const auto& key : wrt) {
    double dQ = 0.0;
    if (key == "kv") dQ = Q / p.kv;
    if (key == "rhoA") dQ = -p.kv / (p.rhoA * p.rhoA);
    if (key == "Ir") dQ = -p.kv * 2.0 * kPi * R3 / (p.Ir * p.Ir);
    out.push_back(sign * dQ / (2.0 * sq));
  }
  return true;
}

std::vector<FrequencyDerivative> derivatives(const TireParams& p, const ModeOptions& opt, int n,
                                             double Omega_rad_s, std::span<const std::string> wrt,
                                             bool allow_closed_form) {
  check_derivative_keys(wrt, mode_derivative_keys(), "natural-frequency derivatives");
  std::vector<FrequencyDerivative> out;
  for (const NaturalFrequency& f : natural_frequencies(p, opt, n, Omega_rad_s)) {
    FrequencyDerivative d;
    d.frequency = f;
    if (f.set == FrequencySet::rigid) {
      // 0 for n = 0, Omega for n = 1 (rotating frame): d/dOmega = 1, else 0
      d.method = DerivativeMethod::rigid;
      for (const auto& key : wrt) d.d_omega.push_back(n == 1 && is_omega(key) ? 1.0 : 0.0);
    } else if (allow_closed_form && closed_form(p, opt, n, Omega_rad_s, f, wrt, d.d_omega)) {
      d.method = DerivativeMethod::closed_form;
    } else {
      d.method = DerivativeMethod::perturbation;
      d.d_omega = perturbation(p, opt, n, Omega_rad_s, rotating_root(f, opt, Omega_rad_s), wrt);
    }
    if (opt.frame == Frame::nonrotating) {
      // Eq. (3.24): omega' = omega - n Omega, so d omega'/d Omega = d omega/d Omega - n
      for (std::size_t k = 0; k < wrt.size(); ++k) {
        if (is_omega(wrt[k])) d.d_omega[k] -= n;
      }
    }
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace

std::vector<std::string> mode_derivative_keys() {
  // the parameters of Eqs. (3.3)-(3.5) and (4.3) but R; lambda, k2, tau, mt, Rr do not enter the
  // undamped free vibration
  return {"b", "rhoA", "m", "Ir", "EI", "EA", "kw", "kv", "p0", kOmegaKey};
}

void check_derivative_keys(std::span<const std::string> wrt, std::span<const std::string> allowed,
                           std::string_view what) {
  if (wrt.empty()) {
    throw InputError("wrt", std::string(what) +
                                ": wrt (the parameters to differentiate by) is "
                                "empty; give at least one key");
  }
  for (const auto& key : wrt) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    throw InputError("wrt", std::string(what) + ": wrt key '" + key +
                                "' is not one of the parameters they are taken by: " + list);
  }
}

std::string derivative_key_unit(std::string_view key) {
  if (is_omega(key)) return "rad/s";
  const ParamInfo* info = find_param(key);
  if (info == nullptr) throw InputError("wrt", "unknown parameter key '" + std::string(key) + "'");
  return info->unit;
}

const char* to_string(DerivativeMethod m) {
  switch (m) {
    case DerivativeMethod::closed_form:
      return "closed form";
    case DerivativeMethod::perturbation:
      return "perturbation";
    case DerivativeMethod::rigid:
      return "rigid";
  }
  return "?";
}

std::vector<FrequencyDerivative> natural_frequency_derivatives(const TireParams& p,
                                                               const ModeOptions& opt, int n,
                                                               double Omega_rad_s,
                                                               std::span<const std::string> wrt) {
  return derivatives(p, opt, n, Omega_rad_s, wrt, true);
}

std::vector<FrequencyDerivative> natural_frequency_derivatives_by_perturbation(
    const TireParams& p, const ModeOptions& opt, int n, double Omega_rad_s,
    std::span<const std::string> wrt) {
  return derivatives(p, opt, n, Omega_rad_s, wrt, false);
}

}  // namespace ringtire
