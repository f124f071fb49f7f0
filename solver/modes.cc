#include <ringtire/modes.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "solver/ring_coefficients.h"

namespace ringtire {
namespace {

using cd = std::complex<double>;
constexpr cd kJ{0.0, 1.0};

bool has_wheel_block(const ModeOptions& opt, int n) {
  return opt.wheel == WheelType::free && (n == 0 || n == 1);
}

/// Rigid-body roots of the free wheel (rotating frame): the translation at w = Omega for n = 1
/// (Eq. 3.26, a double root), the rotation at w = 0 for n = 0 (Eq. 3.15, a double root, which
/// exists only with the follower pressure term: docs/errata.md).
int rigid_root_count(const ModeOptions& opt, int n) {
  if (opt.wheel != WheelType::free) return 0;
  if (n == 1) return 2;
  if (n == 0 && opt.pressure == PressureTerm::follower) return 2;
  return 0;
}

/// Frequency scale of a block, sqrt(max K_ii / M_ii), used to balance the linearization.
double frequency_scale(const ModalBlock& b) {
  double s2 = 0.0;
  for (Eigen::Index i = 0; i < b.M.rows(); ++i) {
    s2 = std::max(s2, std::abs(b.K(i, i)) / std::abs(b.M(i, i)));
  }
  return s2 > 0.0 ? std::sqrt(s2) : 1.0;
}

/// Newton's method on det P(w): dw = -1 / tr(P^{-1} P'(w)), P' = -2 w M + C.
cd polish_root(const ModalBlock& b, cd w, double scale) {
  for (int it = 0; it < 12; ++it) {
    const Eigen::MatrixXcd P = b.at(w);
    const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(P);
    const Eigen::MatrixXcd dP = -2.0 * w * b.M + b.C;
    const cd tr = lu.solve(dP).trace();
    if (!std::isfinite(tr.real()) || !std::isfinite(tr.imag()) || std::abs(tr) == 0.0) break;
    const cd dw = -1.0 / tr;
    if (!(std::abs(dw) < 1e-3 * scale)) break;  // not in the basin of this root: keep the estimate
    w += dw;
    if (std::abs(dw) <= 1e-15 * std::max(std::abs(w), scale)) break;
  }
  return w;
}

}  // namespace

const char* to_string(FrequencySet s) {
  switch (s) {
    case FrequencySet::low: return "low";
    case FrequencySet::high: return "high";
    case FrequencySet::rigid: return "rigid";
  }
  return "?";
}
const char* to_string(Branch b) { return b == Branch::forward ? "forward" : "backward"; }

double NaturalFrequency::f_hz() const { return omega_rad_s / (2.0 * std::numbers::pi); }

ModalBlock modal_block(const TireParams& p, const ModeOptions& opt, int n, double Omega_rad_s) {
  if (n < 0) throw InputError("mode order n = " + std::to_string(n) + " must be >= 0");
  const bool wheel = has_wheel_block(opt, n);
  const Eigen::Index dim = (opt.ring == RingType::extensible ? 2 : 1) + (wheel ? 1 : 0);
  ModalBlock b{Eigen::MatrixXcd::Zero(dim, dim), Eigen::MatrixXcd::Zero(dim, dim),
               Eigen::MatrixXcd::Zero(dim, dim)};
  const double piR = std::numbers::pi * p.R;

  if (opt.ring == RingType::inextensible) {
    // Eq. (4.3) with c_n = a_n - j b_n:  m_n c'' + j g_n c' + k_n c = 0, so P = -m w^2 - g w + k.
    const InextensibleModal c = inextensible_modal(p, opt.pressure, Frame::rotating, n, Omega_rad_s);
    b.M(0, 0) = c.m;
    b.C(0, 0) = -c.g;
    b.K(0, 0) = c.k;
    if (wheel) {
      const WheelModal w = wheel_modal(p, Frame::rotating, Omega_rad_s);
      if (n == 1) {
        // Eq. (4.3), n = 1, with u = x* - j z*:  m_a u'' - j g_a u' + k_a u + j k12 c = 0 and
        // m_1 c'' + j g_1 c' + k_1 c - j k12 u = 0.
        b.M(1, 1) = w.m_a;
        b.C(1, 1) = w.g_a;
        b.K(1, 1) = w.k_a;
        b.K(0, 1) = -kJ * w.k_12;
        b.K(1, 0) = kJ * w.k_12;
      } else {
        // Eq. (4.3), n = 0: (a_0, theta_r) with m_r, k_r, k_0r; b_0 is spurious (docs/errata.md).
        b.M(1, 1) = w.m_r;
        b.K(1, 1) = w.k_r;
        b.K(0, 1) = w.k_0r;
        b.K(1, 0) = w.k_0r;
      }
    }
    return b;
  }

  // Extensible ring, Eqs. (3.3)-(3.9): P = -w^2 M + j w G + K.
  const ExtensibleStiffness k = extensible_stiffness(p, opt.pressure, n, Omega_rad_s);
  const double g12 = -2.0 * p.rhoA * Omega_rad_s;  // Eq. (3.3): g12 = -g21 = -2 rhoA Omega
  b.M(0, 0) = p.rhoA;
  b.M(1, 1) = p.rhoA;
  b.C(0, 1) = kJ * g12;
  b.C(1, 0) = -kJ * g12;
  b.K(0, 0) = k.k11;
  b.K(1, 1) = k.k22;
  b.K(0, 1) = kJ * k.k12;   // j k12
  b.K(1, 0) = -kJ * k.k12;  // j k21 = -j k12
  if (wheel) {
    if (n == 1) {
      // Eq. (3.4): m33 = m/(4 pi R), g33 = -2 n Omega m/(4 pi R) (entry j g33 of G),
      // k13 = k31 = -kw/2, k23 = -k32 = -kv n/2, k33 = (kw + kv)/4 - m Omega^2/(4 pi R).
      const double m33 = p.m / (4.0 * piR);
      const double g33 = -2.0 * Omega_rad_s * m33;
      b.M(2, 2) = m33;
      b.C(2, 2) = kJ * (kJ * g33);
      b.K(0, 2) = -0.5 * p.kw;
      b.K(2, 0) = -0.5 * p.kw;
      b.K(1, 2) = kJ * (-0.5 * p.kv);
      b.K(2, 1) = kJ * (0.5 * p.kv);
      b.K(2, 2) = 0.25 * (p.kw + p.kv) - m33 * Omega_rad_s * Omega_rad_s;
    } else {
      // Eq. (3.5): m33 = Ir/(2 pi R), k23 = k32 = -kv R, k33 = kv R^2.
      b.M(2, 2) = p.Ir / (2.0 * piR);
      b.K(1, 2) = -p.kv * p.R;
      b.K(2, 1) = -p.kv * p.R;
      b.K(2, 2) = p.kv * p.R * p.R;
    }
  }
  return b;
}

std::vector<NaturalFrequency> natural_frequencies(const TireParams& p, const ModeOptions& opt,
                                                  int n, double Omega_rad_s) {
  const ModalBlock b = modal_block(p, opt, n, Omega_rad_s);
  const Eigen::Index d = b.M.rows();
  const double s = frequency_scale(b);

  // Scaled linearization of P(w) = -w^2 M + w C + K with w = s mu:
  //   mu (x; y) = [[0, I], [M^-1 K/s^2, M^-1 C/s]] (x; y),  y = mu x.
  Eigen::MatrixXcd A = Eigen::MatrixXcd::Zero(2 * d, 2 * d);
  const Eigen::MatrixXcd Minv = b.M.diagonal().cwiseInverse().asDiagonal();
  A.topRightCorner(d, d) = Eigen::MatrixXcd::Identity(d, d);
  A.bottomLeftCorner(d, d) = Minv * b.K / (s * s);
  A.bottomRightCorner(d, d) = Minv * b.C / s;
  const Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es(A, /*computeEigenvectors=*/false);
  std::vector<cd> roots;
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) roots.push_back(s * es.eigenvalues()(i));

  std::vector<NaturalFrequency> out;
  const int rigid = rigid_root_count(opt, n);
  if (rigid > 0) {
    const double w_rigid = n == 1 ? Omega_rad_s : 0.0;
    std::sort(roots.begin(), roots.end(), [&](cd a, cd c) {
      return std::abs(a - w_rigid) < std::abs(c - w_rigid);
    });
    roots.erase(roots.begin(), roots.begin() + rigid);
    NaturalFrequency f;
    f.n = n;
    f.set = FrequencySet::rigid;
    f.branch = Branch::forward;
    f.omega_rad_s = w_rigid;
    out.push_back(f);
  }
  for (cd& r : roots) {
    r = polish_root(b, r, s);
    if (std::abs(r.imag()) < 1e-9 * s) r = r.real();
  }
  std::sort(roots.begin(), roots.end(), [](cd a, cd c) { return a.real() < c.real(); });

  const std::size_t count = roots.size();
  for (std::size_t i = 0; i < count; ++i) {
    NaturalFrequency f;
    f.n = n;
    f.omega_rad_s = roots[i].real();
    f.growth_rad_s = std::abs(roots[i].imag());
    f.branch = i < count / 2 ? Branch::backward : Branch::forward;
    // The extensional (high) set is the outermost pair of the extensible ring (Section 3.4.1).
    const bool high = opt.ring == RingType::extensible && (i == 0 || i + 1 == count);
    f.set = high ? FrequencySet::high : FrequencySet::low;
    out.push_back(f);
  }
  if (opt.frame == Frame::nonrotating) {
    for (auto& f : out) f.omega_rad_s -= n * Omega_rad_s;  // Eq. (3.24): omega' = omega - n Omega
  }
  return out;
}

std::vector<double> characteristic_polynomial(const TireParams& p, PressureTerm pressure,
                                              WheelType wheel, int n, double Omega_rad_s) {
  if (n < 0) throw InputError("mode order n = " + std::to_string(n) + " must be >= 0");
  const ExtensibleStiffness k = extensible_stiffness(p, pressure, n, Omega_rad_s);
  const double rA = p.rhoA;
  const double g12 = -2.0 * rA * Omega_rad_s;
  // Eq. (3.13)
  const double a4 = rA * rA;
  const double a2 = -(rA * (k.k11 + k.k22) + std::pow(2.0 * rA * Omega_rad_s, 2));
  const double a1 = 4.0 * rA * Omega_rad_s * k.k12;
  const double a0 = k.k11 * k.k22 - k.k12 * k.k12;
  if (wheel == WheelType::fixed || n >= 2) return {a0, a1, a2, 0.0, a4};

  const double piR = std::numbers::pi * p.R;
  if (n == 1) {
    // Eq. (3.14) with the coefficients of Eq. (3.4).
    const double m33 = p.m / (4.0 * piR);
    const double g33 = -2.0 * Omega_rad_s * m33;
    const double k13 = -0.5 * p.kw;
    const double k23 = -0.5 * p.kv;
    const double k33 = 0.25 * (p.kw + p.kv) - m33 * Omega_rad_s * Omega_rad_s;
    const double b6 = -m33 * a4;
    const double b5 = -g33 * a4;
    const double b4 = k33 * a4 - m33 * a2;
    const double b3 = -g33 * a2 - m33 * a1;
    const double b2 = k33 * a2 - g33 * a1 - m33 * a0 + rA * k23 * k23 + rA * k13 * k13;
    const double b1 = k33 * a1 - g33 * a0 - 2.0 * g12 * k13 * k23;
    const double b0 = k33 * a0 - k.k11 * k23 * k23 - k.k22 * k13 * k13 - 2.0 * k.k12 * k13 * k23;
    return {b0, b1, b2, b3, b4, b5, b6};
  }
  // Eq. (3.15) with the coefficients of Eq. (3.5). The constant term c0 = k33 a0 - k11 k23^2 is
  // zero with the follower pressure term (the printed omega^2 factor) and not without it.
  const double m33 = p.Ir / (2.0 * piR);
  const double k33 = p.kv * p.R * p.R;
  const double k23 = -p.kv * p.R;
  const double c6 = -m33 * a4;
  const double c4 = -m33 * a2 + k33 * a4;
  const double c2 = -m33 * a0 + k33 * a2 + rA * k23 * k23;
  const double c0 = k33 * a0 - k.k11 * k23 * k23;
  return {c0, 0.0, c2, 0.0, c4, 0.0, c6};
}

std::vector<std::complex<double>> polynomial_roots(const std::vector<double>& coeffs) {
  std::size_t deg = coeffs.size();
  while (deg > 0 && coeffs[deg - 1] == 0.0) --deg;
  if (deg <= 1) return {};
  --deg;  // degree
  std::size_t zeros = 0;
  while (zeros < deg && coeffs[zeros] == 0.0) ++zeros;
  std::vector<cd> roots(zeros, cd{0.0, 0.0});
  const std::size_t m = deg - zeros;  // degree of the deflated polynomial
  if (m == 0) return roots;
  const double lead = coeffs[deg];
  // Scale w = s x with s = max_k |c_k / c_deg|^(1/(deg-k)) so that the roots are O(1).
  double s = 0.0;
  for (std::size_t k = zeros; k < deg; ++k) {
    if (coeffs[k] != 0.0) {
      s = std::max(s, std::pow(std::abs(coeffs[k] / lead), 1.0 / static_cast<double>(deg - k)));
    }
  }
  if (s == 0.0) s = 1.0;
  std::vector<double> q(m + 1);  // monic scaled polynomial, q_k x^k
  for (std::size_t k = 0; k <= m; ++k) {
    q[k] = coeffs[k + zeros] / lead * std::pow(s, static_cast<double>(k + zeros) - deg);
  }
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(m, m);
  for (std::size_t i = 1; i < m; ++i) companion(i, i - 1) = 1.0;
  for (std::size_t i = 0; i < m; ++i) companion(i, m - 1) = -q[i];
  const Eigen::EigenSolver<Eigen::MatrixXd> es(companion, false);
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) {
    cd x = es.eigenvalues()(i);
    for (int it = 0; it < 8; ++it) {  // Newton polish on the scaled polynomial (Horner)
      cd f = q[m];
      cd df = 0.0;
      for (std::size_t k = m; k-- > 0;) {
        df = df * x + f;
        f = f * x + q[k];
      }
      if (std::abs(df) == 0.0) break;
      const cd dx = f / df;
      if (!(std::abs(dx) < 1e-3)) break;
      x -= dx;
      if (std::abs(dx) < 1e-16 * std::max(1.0, std::abs(x))) break;
    }
    roots.push_back(s * x);
  }
  return roots;
}

NaturalMode natural_mode(const TireParams& p, const ModeOptions& opt, int n, double Omega_rad_s,
                         const NaturalFrequency& f) {
  const ModalBlock b = modal_block(p, opt, n, Omega_rad_s);
  // The null vector is computed in the rotating frame, where P(w) is defined.
  const double w = opt.frame == Frame::nonrotating ? f.omega_rad_s + n * Omega_rad_s : f.omega_rad_s;
  const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(b.at(w), Eigen::ComputeFullV);
  const Eigen::VectorXcd x = svd.matrixV().col(b.M.cols() - 1);

  NaturalMode mode;
  mode.frequency = f;
  const bool wheel = has_wheel_block(opt, n);
  if (opt.ring == RingType::extensible) {
    mode.A = x(0);
    mode.B = x(1);
    mode.C = wheel ? x(2) : cd{0.0};
  } else if (n == 0) {
    // In-extensible n = 0: w = -dv/dtheta = 0, v = a_0 (Eq. 2.24).
    mode.A = 0.0;
    mode.B = x(0);
    mode.C = wheel ? x(1) : cd{0.0};
  } else {
    // In-extensible: v_n = c_n / 2 and w_n = -j n v_n (Eq. 2.24).
    mode.B = 0.5 * x(0);
    mode.A = -kJ * static_cast<double>(n) * mode.B;
    mode.C = wheel ? x(1) : cd{0.0};
  }
  // Normalize: the larger of |A|, |B| becomes 1/f (f = 2 for n >= 1, 1 for n = 0), with A (or B
  // when A vanishes) real and positive.
  const double fac = n == 0 ? 1.0 : 2.0;
  const cd ref = std::abs(mode.A) >= 1e-12 * std::abs(mode.B) ? mode.A : mode.B;
  const double big = std::max(std::abs(mode.A), std::abs(mode.B));
  const cd norm = std::conj(ref) / std::abs(ref) / (fac * big);
  mode.A *= norm;
  mode.B *= norm;
  mode.C *= norm;
  // Eqs. (3.16)-(3.18a): D = j B / A (real for the undamped modes).
  mode.D = std::abs(mode.A) > 1e-12 * std::abs(mode.B) ? (kJ * mode.B / mode.A).real()
                                                       : std::copysign(INFINITY, (kJ * mode.B).real());
  if (wheel && n == 1) mode.E = (mode.C / mode.A).real();  // Eq. (3.17b): E = C / A
  if (wheel && n == 0 && std::abs(mode.B) > 0.0) mode.E = (mode.C / mode.B).real();  // (3.18b): F
  return mode;
}

SampledShape sample_mode_shape(const NaturalMode& mode, int points, double t_s) {
  if (points < 2) throw InputError("mode-shape sample count " + std::to_string(points) + " < 2");
  SampledShape s;
  const int n = mode.frequency.n;
  const double w = mode.frequency.omega_rad_s;
  const double fac = n == 0 ? 1.0 : 2.0;
  for (int i = 0; i < points; ++i) {
    const double theta = 2.0 * std::numbers::pi * i / (points - 1);
    const cd e = std::exp(kJ * (n * theta + w * t_s));  // Eq. (3.22): psi = n theta + omega t
    s.theta_rad.push_back(theta);
    s.w.push_back(fac * (mode.A * e).real());
    s.v.push_back(fac * (mode.B * e).real());
  }
  const cd et = mode.C * std::exp(kJ * (w * t_s));
  if (n == 1) {
    s.x = et.real();   // Eq. (3.22c): x* = A E cos(omega t)
    s.z = -et.imag();  // Eq. (3.22c): z* = -A E sin(omega t)
  } else if (n == 0) {
    s.theta_r = et.real();
  }
  return s;
}

}  // namespace ringtire
