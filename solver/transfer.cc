#include <ringtire/transfer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "solver/frf_extensible.h"
#include "solver/frf_kernel.h"
#include "solver/ring_coefficients.h"
#include "solver/number_text.h"

namespace ringtire {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr cdouble kJ{0.0, 1.0};

bool finite(cdouble z) { return std::isfinite(z.real()) && std::isfinite(z.imag()); }

/// sum_j c_j s^j (Horner).
cdouble horner(const std::array<cdouble, kTailPowers>& c, cdouble s) {
  cdouble v = c[kTailPowers - 1];
  for (int j = kTailPowers - 2; j >= 0; --j) v = c[static_cast<std::size_t>(j)] + s * v;
  return v;
}

// 2 lambda sqrt(m k), with k clipped at 0 (a negative k'_n would mean an unstable order).
double modal_damper(double lambda, double m, double k) {
  return 2.0 * lambda * std::sqrt(m * std::max(k, 0.0));
}
// eta = 2 lambda sqrt(m / k): the ratio of the relative (stiffness-proportional) damper.
double relative_ratio(double lambda, double m, double k) {
  return k > 0.0 ? 2.0 * lambda * std::sqrt(m / k) : 0.0;
}

/// The polynomial coefficients of (k - m w^2 + j c w)(ke - me w^2 + j ce w) - (ke2 + j ce2 w)^2,
/// with the constant p0 given.
detail::FrfCoefficients::BlockDeterminant block_determinant(double p0, double m, double c,
                                                            double me, double ke, double ce,
                                                            double k, double ke2, double ce2) {
  return {p0, k * me + m * ke + c * ce - ce2 * ce2, m * me, k * ce + c * ke - 2.0 * ke2 * ce2,
          m * ce + c * me};
}

cdouble determinant_at(const detail::FrfCoefficients::BlockDeterminant& d, double w) {
  const double w2 = w * w;
  return {d.p0 - w2 * (d.p2 - w2 * d.p4), w * (d.q1 - w2 * d.q3)};
}

}  // namespace

const char* to_string(DampingModel v) {
  switch (v) {
    case DampingModel::thesis:
      return "thesis";
    case DampingModel::relative:
      return "relative";
    case DampingModel::local:
      return "local";
  }
  return "?";
}

LocalDampers local_dampers(const TireParams& p) {
  return {2.0 * p.lambda * std::sqrt(p.rhoA * p.kw), 2.0 * p.lambda * std::sqrt(p.rhoA * p.kv)};
}
const char* to_string(Quantity v) {
  switch (v) {
    case Quantity::receptance:
      return "receptance";
    case Quantity::mobility:
      return "mobility";
    case Quantity::accelerance:
      return "accelerance";
  }
  return "?";
}
DampingModel parse_damping_model(std::string_view s) {
  if (s == "thesis") return DampingModel::thesis;
  if (s == "relative") return DampingModel::relative;
  if (s == "local") return DampingModel::local;
  throw InputError("damping_model",
                   "damping model '" + std::string(s) + "' is not one of: thesis, relative, local");
}
Quantity parse_quantity(std::string_view s) {
  if (s == "receptance") return Quantity::receptance;
  if (s == "mobility") return Quantity::mobility;
  if (s == "accelerance") return Quantity::accelerance;
  throw InputError("quantity", "quantity '" + std::string(s) +
                                   "' is not one of: receptance, mobility, accelerance");
}

void FrfOptions::validate() const {
  check_Omega(Omega_rad_s);
  if (modes < 1 || modes > kMaxModes) {
    throw InputError("modes", "modes (highest order N) = " + std::to_string(modes) +
                                  " is out of range: allowed [1, " + std::to_string(kMaxModes) +
                                  "]");
  }
  if (!std::isfinite(phi_rad) || !std::isfinite(phi0_rad)) {
    throw InputError("points", "points: the angles phi, phi0 must be finite (degrees)");
  }
  if (damping == DampingModel::local && ring != RingType::extensible) {
    throw InputError("damping_model",
                     "damping model local (dashpots local in space) applies to the extensible "
                     "ring only (ring = extensible)");
  }
  if (!std::isfinite(ring_damping_s) || ring_damping_s < 0.0 || ring_damping_s > 1.0) {
    throw InputError("ring_damping", "ring damping beta (Kelvin-Voigt time constant) = " +
                                         number_text(ring_damping_s) +
                                         " s is out of range: allowed [0, 1] s");
  }
  if (ring_damping_s > 0.0 && damping != DampingModel::local) {
    throw InputError("ring_damping", "ring damping beta = " + number_text(ring_damping_s) +
                                         " s applies to damping model local only");
  }
}

// ---- model --------------------------------------------------------------------------------------

FrfModel::FrfModel(const TireParams& params, const FrfOptions& options)
    : params_(params), options_(options) {
  params_.validate();
  options_.validate();
  if (options_.ring == RingType::inextensible) {
    build_inextensible();
  } else {
    build_extensible();
  }
}

ModalDamped FrfModel::modal(int n) const {
  // Section 4.2: m'_n, g'_n, k'_n; Eq. (4.9): c'_n = 2 lambda sqrt(m'_n k'_n)
  const auto c =
      inextensible_modal(params_, options_.pressure, Frame::nonrotating, n, options_.Omega_rad_s);
  // The relative model's eta_n k'_n is the same number for the ring coordinate of every order.
  return {c.m, c.g, c.k, modal_damper(params_.lambda, c.m, c.k)};
}

void FrfModel::build_inextensible() {
  const TireParams& p = params_;
  const double lam = p.lambda;
  const bool rel = options_.damping == DampingModel::relative;
  const auto wm = wheel_modal(p, Frame::nonrotating, options_.Omega_rad_s);
  {
    const auto a = modal(0);
    d_.o0.m0 = a.m;
    d_.o0.k0 = a.k;
    d_.o0.c0 = a.c;
    d_.o0.mr = wm.m_r;
    d_.o0.kr = wm.k_r;
    d_.o0.k0r = wm.k_0r;
    if (rel) {
      // relative: C_0 = eta_0 K'_0 (a damper in parallel with the tangential sidewall spring)
      const double eta = relative_ratio(lam, a.m, a.k);
      d_.o0.cr = eta * wm.k_r;
      d_.o0.c0r = eta * wm.k_0r;
    } else {
      d_.o0.cr = modal_damper(lam, wm.m_r, wm.k_r);  // Eq. (4.9a): c'_r = 2 lambda sqrt(m'_r k'_r)
      d_.o0.c0r = 0.0;
    }
    // k'_0 k'_r - k'_0r^2 = k'_r (k'_0 - kv), since k'_0r^2 = kv k'_r (k'_r = kv R^2, k'_0r = -kv
    // R)
    const auto& o = d_.o0;
    d_.o0.det =
        block_determinant(o.kr * (o.k0 - p.kv), o.m0, o.c0, o.mr, o.kr, o.cr, o.k0, o.k0r, o.c0r);
  }
  {
    const auto a = modal(1);
    d_.o1.m1 = a.m;
    d_.o1.k1 = a.k;
    d_.o1.c1 = a.c;
    d_.o1.ma = wm.m_a;
    d_.o1.ka = wm.k_a;
    d_.o1.k12 = wm.k_12;
    if (rel) {
      // relative: C_1 = eta_1 K'_1 (dampers in parallel with the sidewall springs)
      const double eta = relative_ratio(lam, a.m, a.k);
      d_.o1.ca = eta * wm.k_a;
      d_.o1.c12 = eta * wm.k_12;
    } else {
      d_.o1.ca = modal_damper(lam, wm.m_a, wm.k_a);  // Eq. (4.9b): c'_a = 2 lambda sqrt(m'_a k'_a)
      d_.o1.c12 = 0.0;
    }
    // k'_1 k'_a - k'_12^2 = k'_a (k'_1 - k'_12) + k'_12 (k'_a - k'_12): 0 for the free wheel
    const auto& o = d_.o1;
    d_.o1.det = block_determinant(o.ka * (o.k1 - o.k12) + o.k12 * (o.ka - o.k12), o.m1, o.c1, o.ma,
                                  o.ka, o.ca, o.k1, o.k12, o.c12);
  }
  const int N = options_.modes;
  const double psi = options_.phi_rad - options_.phi0_rad;
  d_.cos1_ = std::cos(psi);
  d_.sin1_ = std::sin(psi);
  const auto count = static_cast<std::size_t>(std::max(N - 1, 0));
  for (auto* v : {&d_.n_, &d_.n2_, &d_.m_, &d_.g_, &d_.k_, &d_.c_, &d_.cos_, &d_.sin_})
    v->resize(count);
  for (int n = 2; n <= N; ++n) {
    const auto i = static_cast<std::size_t>(n - 2);
    const auto a = modal(n);
    d_.n_[i] = n;
    d_.n2_[i] = static_cast<double>(n) * n;
    d_.m_[i] = a.m;
    d_.g_[i] = a.g;
    d_.k_[i] = a.k;
    d_.c_[i] = a.c;
    d_.cos_[i] = std::cos(n * psi);
    d_.sin_[i] = std::sin(n * psi);
  }
  d_.tail_ = {};
  if (!options_.tail) return;
  // Residual of the orders n > N: the low-frequency expansion of each term in s = j omega,
  //   t11_n = 1/k - (c/k^2) s + ((c^2 - g^2)/k^3 - m/k^2) s^2 + O(s^3)
  //   t12_n = -(g/k^2) s + (2 g c/k^3) s^2 + O(s^3)
  // (from t11 = d/(d^2 + g^2 s^2), t12 = -g s/(d^2 + g^2 s^2), d = k + c s + m s^2, Eq. 6.8),
  // summed with the weights of Eq. (6.11) once per model. The explicit tail runs to
  // max(kTailOrders, 2N); beyond, the terms of H22 fall as n^-4 and their sum is below 1e-10 of
  // H22 (docs/transfer-functions.md).
  const int n_end = std::max(kTailOrders, 2 * N);
  // sums of [t11 s^0, s^1, s^2] with the weights of Eq. (6.11), in blocks of orders on the stack
  double a0 = 0, a1 = 0, a2 = 0, f0 = 0, f1 = 0, f2 = 0, e0 = 0, e1 = 0, e2 = 0;
  constexpr int kOrders = 256;
  double mt[kOrders], gt[kOrders], kt[kOrders], co[kOrders], si[kOrders];
  for (int n0 = N + 1; n0 <= n_end; n0 += kOrders) {
    const int count = std::min(kOrders, n_end + 1 - n0);
    inextensible_modal_orders(p, options_.pressure, n0, n0 + count, options_.Omega_rad_s, mt, gt,
                              kt);
    for (int i = 0; i < count; ++i) {
      co[i] = psi == 0.0 ? 1.0 : std::cos((n0 + i) * psi);
      si[i] = psi == 0.0 ? 0.0 : std::sin((n0 + i) * psi);
    }
#pragma omp simd reduction(+ : a0, a1, a2, f0, f1, f2, e0, e1, e2)
    for (int i = 0; i < count; ++i) {
      const double n = static_cast<double>(n0 + i);
      const double m = mt[i], g = gt[i], k = kt[i];
      const double c = modal_damper(lam, m, k);  // Eq. (4.9)
      const double ik = 1.0 / k, ik2 = ik * ik, ik3 = ik2 * ik;
      const double t0 = ik, t1 = -c * ik2, t2 = (c * c - g * g) * ik3 - m * ik2;  // t11
      const double r1 = -g * ik2, r2 = 2.0 * g * c * ik3;                         // t12
      // Eq. (6.11a,b,g): S11 += t11 cos - t12 sin, S12 += n (t11 sin + t12 cos), S22 += n^2 (..)
      a0 += t0 * co[i];
      a1 += t1 * co[i] - r1 * si[i];
      a2 += t2 * co[i] - r2 * si[i];
      f0 += n * (t0 * si[i]);
      f1 += n * (t1 * si[i] + r1 * co[i]);
      f2 += n * (t2 * si[i] + r2 * co[i]);
      e0 += n * n * (t0 * co[i]);
      e1 += n * n * (t1 * co[i] - r1 * si[i]);
      e2 += n * n * (t2 * co[i] - r2 * si[i]);
    }
  }
  d_.tail_.s11 = {a0, a1, a2};
  d_.tail_.s12 = {f0, f1, f2};
  d_.tail_.s22 = {e0, e1, e2};
  // The terms in s^3 .. s^6 of the same expansion, from t11 = d / q, t12 = -g s / q with q = d^2
  // + g^2 s^2 as power series in s (1/q by recursive division). They fall as n^(-4-2j) in S22
  // (each power of s brings c/k ~ 1/n^2), so orders up to 16 N + 64 carry them to ~1e-11 of
  // their sum (the s^3 term's remainder, ~16^-9); with them the first neglected term is (omega /
  // omega_(N+1))^7 instead of ^3.
  const int n_high = std::min(n_end, 16 * N + 64);
  constexpr int kHigh = kTailPowers - 3;
  cdouble h11[kHigh] = {}, h12[kHigh] = {}, h22[kHigh] = {};
  for (int n0 = N + 1; n0 <= n_high; n0 += kOrders) {
    const int count = std::min(kOrders, n_high + 1 - n0);
    inextensible_modal_orders(p, options_.pressure, n0, n0 + count, options_.Omega_rad_s, mt, gt,
                              kt);
    for (int i = 0; i < count; ++i) {
      const double n = static_cast<double>(n0 + i);
      const double m = mt[i], g = gt[i], k = kt[i];
      const double c = modal_damper(lam, m, k);  // Eq. (4.9)
      const double q[5] = {k * k, 2.0 * k * c, c * c + 2.0 * k * m + g * g, 2.0 * c * m, m * m};
      const double dd[3] = {k, c, m};
      double inv[kTailPowers];
      inv[0] = 1.0 / q[0];
      for (int j = 1; j < kTailPowers; ++j) {
        double acc = 0.0;
        for (int l = 1; l <= std::min(j, 4); ++l) acc += q[l] * inv[j - l];
        inv[j] = -acc * inv[0];
      }
      const double co_n = psi == 0.0 ? 1.0 : std::cos(n * psi);
      const double si_n = psi == 0.0 ? 0.0 : std::sin(n * psi);
      for (int j = 3; j < kTailPowers; ++j) {
        double t11 = 0.0;
        for (int l = 0; l <= 2; ++l) t11 += dd[l] * inv[j - l];
        const double t12 = -g * inv[j - 1];
        // Eq. (6.11a,b,g), as above
        const double w11 = t11 * co_n - t12 * si_n;
        h11[j - 3] += w11;
        h12[j - 3] += n * (t11 * si_n + t12 * co_n);
        h22[j - 3] += n * n * w11;
      }
    }
  }
  for (int j = 3; j < kTailPowers; ++j) {
    d_.tail_.s11[static_cast<std::size_t>(j)] = h11[j - 3];
    d_.tail_.s12[static_cast<std::size_t>(j)] = h12[j - 3];
    d_.tail_.s22[static_cast<std::size_t>(j)] = h22[j - 3];
  }
}

Receptance0 FrfModel::receptance0(double w) const {
  // Eq. (6.8), n = 0 with Eq. (4.9a): (a_0, theta_r); b_0 never enters T (docs/errata.md,
  // entry 11)
  const cdouble s{0.0, w};
  const cdouble d0 = d_.o0.m0 * s * s + d_.o0.c0 * s + d_.o0.k0;
  const cdouble dr = d_.o0.mr * s * s + d_.o0.cr * s + d_.o0.kr;
  const cdouble e = d_.o0.k0r + d_.o0.c0r * s;
  const cdouble det = determinant_at(d_.o0.det, w);  // d0 dr - e^2
  return {dr / det, -e / det, d0 / det};
}

Receptance1 FrfModel::receptance1(double w) const {
  // Eq. (6.8), n = 1, non-rotating frame: g'_1 = g'_a = 0, so the 4x4 block splits into (a_1, z)
  // with coupling -k12 and (b_1, x) with +k23; both have the determinant d1 da - k12^2
  // (the printed t_m1 uses k_1 for k12, docs/errata.md entry T1).
  const cdouble s{0.0, w};
  const cdouble d1 = d_.o1.m1 * s * s + d_.o1.c1 * s + d_.o1.k1;
  const cdouble da = d_.o1.ma * s * s + d_.o1.ca * s + d_.o1.ka;
  const cdouble e = d_.o1.k12 + d_.o1.c12 * s;
  const cdouble det = determinant_at(d_.o1.det, w);  // d1 da - e^2
  return {da / det, e / det, d1 / det};
}

void FrfModel::build_extensible() {
  const TireParams& p = params_;
  const double O = options_.Omega_rad_s;
  const double lam = p.lambda;
  const bool rel = options_.damping == DampingModel::relative;
  const bool local = options_.damping == DampingModel::local;
  const LocalDampers ld = local_dampers(p);
  const double beta = options_.ring_damping_s;
  const double piR = kPi * p.R;
  const auto wm = wheel_modal(p, Frame::nonrotating, O);
  const double cr_thesis = modal_damper(lam, wm.m_r, wm.k_r);
  const double ca_thesis = modal_damper(lam, wm.m_a, wm.k_a);

  // Rotating-frame matrices of Eqs. (3.3)-(3.5) for order n (any sign) at speed Om.
  auto matrices = [&](int n, double Om, Eigen::Matrix3cd& M, Eigen::Matrix3cd& G,
                      Eigen::Matrix3cd& K) {
    M.setZero();
    G.setZero();
    K.setZero();
    const auto ks = extensible_stiffness(p, options_.pressure, n, Om);
    M(0, 0) = M(1, 1) = p.rhoA;    // Eq. (3.3): m11 = m22 = rhoA
    G(0, 1) = -2.0 * p.rhoA * Om;  // Eq. (3.3): g12 = -2 rhoA Omega
    G(1, 0) = 2.0 * p.rhoA * Om;   // g21 = -g12
    K(0, 0) = ks.k11;
    K(0, 1) = kJ * ks.k12;  // Eq. (3.3): K = [[k11, j k12], [-j k12, k22]]
    K(1, 0) = -kJ * ks.k12;
    K(1, 1) = ks.k22;
    if (n == 0) {
      M(2, 2) = p.Ir / (2.0 * piR);     // Eq. (3.5): m33 = Ir/(2 pi R)
      K(1, 2) = K(2, 1) = -p.kv * p.R;  // k23 = k32 = -kv R
      K(2, 2) = p.kv * p.R * p.R;       // k33 = kv R^2
    } else if (n == 1 || n == -1) {
      const double nn = n;
      M(2, 2) = p.m / (4.0 * piR);                          // Eq. (3.4): m33 = m/(4 pi R)
      G(2, 2) = kJ * (-nn * 2.0 * Om * p.m / (4.0 * piR));  // j g33, g33 = -2 n Omega m/(4piR)
      K(0, 2) = K(2, 0) = -0.5 * p.kw;                      // k13 = k31 = -kw/2
      K(1, 2) = kJ * (-0.5 * p.kv * nn);                    // j k23, k23 = -kv n/2
      K(2, 1) = kJ * (0.5 * p.kv * nn);                     // j k32, k32 = -k23
      K(2, 2) = 0.25 * (p.kw + p.kv) - p.m * Om * Om / (4.0 * piR);  // k33
    }
  };

  const int N = options_.modes;
  d_.ext_.clear();
  d_.ext_.reserve(static_cast<std::size_t>(2 * N + 1));
  auto make_order = [&](int n, bool phases = true) {
    detail::FrfCoefficients::ExtOrder o;
    o.n = n;
    o.size = (n >= -1 && n <= 1) ? 3 : 2;
    matrices(n, O, o.M, o.G, o.K);
    const auto a = modal(std::abs(n));  // in-extensible reference order |n|
    o.D.setZero();
    if (rel) {
      // relative: D = eta_|n| K_n(Omega = 0); as EA -> inf the EA part acts along the constraint
      // and the limit is the in-extensible eta_n K'_n (docs/transfer-functions.md)
      Eigen::Matrix3cd M0, G0, K0;
      matrices(n, 0.0, M0, G0, K0);
      o.D = relative_ratio(lam, a.m, a.k) * K0;
    } else if (local) {
      // local: the damping force of harmonic n acts on its material rate j (omega + n Omega), the
      // rate of the P_n terms in j w_n G, so C_n goes into G (docs/transfer-functions.md):
      // sidewall dashpots, the kw/kv part of Eqs. (3.3)-(3.5) with kw -> c_w, kv -> c_v
      const double nn = n;
      o.G(0, 0) += ld.c_w;  // Eq. (3.3): k11 contains kw
      o.G(1, 1) += ld.c_v;  // k22 contains kv
      if (n == 0) {
        o.G(1, 2) += -ld.c_v * p.R;  // Eq. (3.5): k23 = k32 = -kv R, k33 = kv R^2
        o.G(2, 1) += -ld.c_v * p.R;
        o.G(2, 2) += ld.c_v * p.R * p.R;
      } else if (n == 1 || n == -1) {
        o.G(0, 2) += -0.5 * ld.c_w;  // Eq. (3.4): k13 = k31 = -kw/2
        o.G(2, 0) += -0.5 * ld.c_w;
        o.G(1, 2) += kJ * (-0.5 * ld.c_v * nn);  // j k23, k23 = -kv n/2
        o.G(2, 1) += kJ * (0.5 * ld.c_v * nn);
        o.G(2, 2) += 0.25 * (ld.c_w + ld.c_v);  // sidewall part of k33
      }
      // Kelvin-Voigt ring damping: beta times the EI/EA part of Eq. (3.3),
      //   [[EI n^4/R^4 + EA/R^2, j n (EI n^2/R^4 + EA/R^2)], [-j n (..), (EI/R^4 + EA/R^2) n^2]]
      if (beta > 0.0) {
        const double ei = p.EI / (p.R * p.R * p.R * p.R), ea = p.EA / (p.R * p.R);
        o.G(0, 0) += beta * (ei * nn * nn * nn * nn + ea);
        o.G(0, 1) += beta * kJ * nn * (ei * nn * nn + ea);
        o.G(1, 0) += -beta * kJ * nn * (ei * nn * nn + ea);
        o.G(1, 1) += beta * (ei + ea) * nn * nn;
      }
    } else {
      // thesis-like: c'_|n| spread as c/(1+n^2) on w and v, so that tangential + d/dtheta of the
      // radial equation gives the in-extensible c'_n; the wheel as Eq. (4.9)
      const double d = a.c / (1.0 + static_cast<double>(n) * n);
      o.D(0, 0) = o.D(1, 1) = d;
      if (n == 0) o.D(2, 2) = cr_thesis;
      if (n == 1 || n == -1) o.D(2, 2) = 0.25 * ca_thesis;  // rows divided by 4 pi R
    }
    if (phases) {
      o.e_phi = std::polar(1.0, n * options_.phi_rad);
      o.e_phi0 = std::polar(1.0, -n * options_.phi0_rad);
    }
    return o;
  };
  for (int n = -N; n <= N; ++n) d_.ext_.push_back(make_order(n));
  // the batched kernel's records of the orders |n| >= 2 (solver/frf_kernel.h)
  d_.ext_kernel_.clear();
  d_.ext_kernel_.reserve(static_cast<std::size_t>(kernel::kExtRecord) * 2 * N);
  const double f_ring = 1.0 / (2.0 * kPi * p.R);
  for (const auto& o : d_.ext_) {
    if (o.n >= -1 && o.n <= 1) continue;
    const cdouble ring = o.e_phi * o.e_phi0 * f_ring;
    double r[kernel::kExtRecord] = {o.n * options_.Omega_rad_s, ring.real(), ring.imag(), 0.0};
    for (int e = 0; e < kernel::kExtSlots; ++e) {
      const int a = kernel::kExtRow[e], b = kernel::kExtCol[e];
      const cdouble t[4] = {o.K(a, b), kJ * o.G(a, b), -o.M(a, b), kJ * o.D(a, b)};
      for (int q = 0; q < 4; ++q) {
        r[4 + 8 * e + 2 * q] = t[q].real();
        r[4 + 8 * e + 2 * q + 1] = t[q].imag();
      }
    }
    d_.ext_kernel_.insert(d_.ext_kernel_.end(), r, r + kernel::kExtRecord);
  }

  for (auto& m : d_.ext_tail_) m.setZero();
  if (!options_.tail) return;
  // Residual of |n| > N: X_n(omega) = [A0 + omega A1 + omega^2 A2]^-1 expanded to omega^6, with
  // A0 = P_n(n Omega) (the static stiffness seen from the non-rotating frame), A1 = -2 n Omega M
  // + j G + j D, A2 = -M.
  const int n_end = std::max(kTailOrders, 2 * N);
  const int n_high = std::min(n_end, 16 * N + 64);  // the orders of the terms in omega^3..^6
  const double psi = options_.phi_rad - options_.phi0_rad;
  // At speed the orders +n and -n together fall only as 1/n^2 (the tangential compliance,
  // R^2/(EA n^2), no longer cancels between them), so the explicit sum leaves a remainder of
  // order 1/n_end: sampled at three orders to fit below.
  // Three distinct orders in (N, n_end], about n_end/4, n_end/2 and n_end.
  int fit_orders[3];
  fit_orders[0] = n_end / 4 > N ? n_end / 4 : N + 1;
  fit_orders[1] = n_end / 2 > fit_orders[0] ? n_end / 2 : (fit_orders[0] + n_end) / 2;
  fit_orders[2] = n_end;
  std::array<std::array<Eigen::Matrix2cd, 3>, 3> fit;  // [order][power of omega]
  for (auto& per_order : fit) {
    for (auto& m : per_order) m.setZero();
  }
  std::array<Eigen::Matrix2cd, kTailPowers> sums;
  for (auto& m : sums) m.setZero();
  for (int an = N + 1; an <= n_end; ++an) {
    for (int n : {an, -an}) {
      const detail::FrfCoefficients::ExtOrder o = make_order(n, false);
      const double wn = n * O;
      const Eigen::Matrix2cd M = o.M.topLeftCorner<2, 2>();
      const Eigen::Matrix2cd A0 =
          -wn * wn * M + kJ * wn * o.G.topLeftCorner<2, 2>() + o.K.topLeftCorner<2, 2>();
      const Eigen::Matrix2cd A1 =
          -2.0 * wn * M + kJ * o.G.topLeftCorner<2, 2>() + kJ * o.D.topLeftCorner<2, 2>();
      // A0^-1 by its adjugate, 1/det as conj(det)/|det|^2 (no complex division)
      const cdouble det = A0(0, 0) * A0(1, 1) - A0(0, 1) * A0(1, 0);
      const cdouble idet = std::conj(det) / std::norm(det);
      Eigen::Matrix2cd B0;
      B0 << A0(1, 1) * idet, -A0(0, 1) * idet, -A0(1, 0) * idet, A0(0, 0) * idet;
      // with C = B0 A1, D = B0 M: B1 = -C B0, B2 = D B0 - C B1 (= B0 M B0 + B0 A1 B0 A1 B0)
      const Eigen::Matrix2cd C = B0 * A1, D = B0 * M;
      const Eigen::Matrix2cd B1 = -C * B0;
      const Eigen::Matrix2cd B2 = D * B0 - C * B1;
      // the weight e^{j n psi} / (2 pi R); at psi = 0 the 1/(2 pi R) is applied after the sum
      const bool phase = psi != 0.0;
      const cdouble e = phase ? std::polar(1.0, n * psi) : cdouble{1.0};
      auto add = [&](int j, const Eigen::Matrix2cd& B) {
        if (phase) {
          sums[static_cast<std::size_t>(j)] += e * B;
        } else {
          sums[static_cast<std::size_t>(j)] += B;
        }
      };
      add(0, B0);
      add(1, B1);
      add(2, B2);
      if (an <= n_high) {
        // omega^3 .. omega^6: B_j = -B0 (A1 B_(j-1) + A2 B_(j-2)) = D B_(j-2) - C B_(j-1), A2 =
        // -M; they fall faster in n than B0..B2, so the orders up to 16 N + 64 carry them
        Eigen::Matrix2cd prev2 = B1, prev1 = B2;
        for (int j = 3; j < kTailPowers; ++j) {
          const Eigen::Matrix2cd Bj = D * prev2 - C * prev1;
          add(j, Bj);
          prev2 = prev1;
          prev1 = Bj;
        }
      }
      for (int k = 0; k < 3; ++k) {
        if (an == fit_orders[k]) {
          auto& f = fit[static_cast<std::size_t>(k)];
          f[0] += B0 / (2.0 * piR);
          f[1] += B1 / (2.0 * piR);
          f[2] += B2 / (2.0 * piR);
        }
      }
    }
  }
  for (int j = 0; j < kTailPowers; ++j) {
    d_.ext_tail_[static_cast<std::size_t>(j)] = sums[static_cast<std::size_t>(j)] / (2.0 * piR);
  }
  // The remainder of the orders |n| > n_end: each entry of the pair sum P(n) = (B(n) + B(-n)) /
  // (2 pi R) is fitted as x^2 (a2 + a3 x + a4 x^2), x = 1/n, through the three sampled orders,
  // and summed with the Euler-Maclaurin tails z_k = sum_{n > M} n^-k. With a phase (psi != 0
  // mod 2 pi) the weights cos(n psi) make the remainder O(P(n_end)) ~ 1/n_end^2 instead: left.
  if (std::abs(std::sin(0.5 * psi)) > 1e-12) return;
  const double M = n_end;
  auto zeta_tail = [M](int k) {  // sum_{n > M} n^-k, Euler-Maclaurin
    return std::pow(M, 1 - k) / (k - 1) - 0.5 * std::pow(M, -k) + k / 12.0 * std::pow(M, -k - 1);
  };
  const double z2 = zeta_tail(2), z3 = zeta_tail(3), z4 = zeta_tail(4);
  double x[3];
  for (int k = 0; k < 3; ++k) x[k] = 1.0 / fit_orders[k];
  for (int j = 0; j < 3; ++j) {
    Eigen::Matrix2cd rem;
    for (int e = 0; e < 4; ++e) {
      cdouble y[3];
      for (int k = 0; k < 3; ++k) {
        y[k] = fit[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)](e / 2, e % 2) /
               (x[k] * x[k]);
      }
      // y(x) = a2 + a3 x + a4 x^2 through the three points (Newton's divided differences)
      const cdouble d01 = (y[1] - y[0]) / (x[1] - x[0]), d12 = (y[2] - y[1]) / (x[2] - x[1]);
      const cdouble a4 = (d12 - d01) / (x[2] - x[0]);
      const cdouble a3 = d01 - a4 * (x[0] + x[1]);
      const cdouble a2 = y[0] - a3 * x[0] - a4 * x[0] * x[0];
      rem(e / 2, e % 2) = a2 * z2 + a3 * z3 + a4 * z4;
    }
    d_.ext_tail_[static_cast<std::size_t>(j)] += std::cos(psi) * rem;
  }
}

FrfWorkspace::FrfWorkspace(const FrfModel&) {}

// ---- evaluation ---------------------------------------------------------------------------------

namespace {

void fill_status(TransferMatrix& out) {
  bool ok = true;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) ok = ok && finite(out.T(i, j));
  }
  out.finite = ok;
}

void evaluate_inextensible(const FrfModel& m, double w, TransferMatrix& out) {
  const detail::FrfCoefficients& d = m.coefficients();
  const TireParams& p = m.params();
  const FrfOptions& opt = m.options();
  const double piR = kPi * p.R;
  const auto r0 = m.receptance0(w);
  const auto r1 = m.receptance1(w);
  // n = 1 ring terms (t12_1 = 0 since g'_1 = 0)
  double s11r = (r1.t11 * d.cos1_).real(), s11i = (r1.t11 * d.cos1_).imag();
  double s12r = (r1.t11 * d.sin1_).real(), s12i = (r1.t11 * d.sin1_).imag();
  double s22r = s11r, s22i = s11i;
  const double w2 = w * w;
  const std::size_t count = d.n_.size();
  const double* nv = d.n_.data();
  const double* mv = d.m_.data();
  const double* gv = d.g_.data();
  const double* kv = d.k_.data();
  const double* cv = d.c_.data();
  const double* co = d.cos_.data();
  const double* si = d.sin_.data();
  const bool same_point = opt.phi_rad == opt.phi0_rad;  // psi = 0: cos n psi = 1, sin n psi = 0
  if (same_point) {
    // The loop of the contact point (H, Eq. 6.13b,f): independent iterations, vectorized.
#pragma omp simd reduction(+ : s11r, s11i, s12r, s12i, s22r, s22i)
    for (std::size_t i = 0; i < count; ++i) {
      const double dr = kv[i] - mv[i] * w2;
      const double di = cv[i] * w;
      const double gw = gv[i] * w;
      const double qr = dr * dr - di * di - gw * gw;
      const double qi = 2.0 * dr * di;
      const double iq = 1.0 / (qr * qr + qi * qi);
      const double t11r = (dr * qr + di * qi) * iq;
      const double t11i = (di * qr - dr * qi) * iq;
      const double n = nv[i];
      s11r += t11r;
      s11i += t11i;
      s22r += n * n * t11r;
      s22i += n * n * t11i;
      s12r += n * (-gw * qi * iq);
      s12i += n * (-gw * qr * iq);
    }
  }
  for (std::size_t i = 0; i < (same_point ? 0 : count); ++i) {
    // Eq. (6.8), n >= 2: t11 = d/(d^2 + (g s)^2), t12 = -g s/(d^2 + (g s)^2), s = j omega
    const double dr = kv[i] - mv[i] * w2;
    const double di = cv[i] * w;
    const double gw = gv[i] * w;
    const double qr = dr * dr - di * di - gw * gw;
    const double qi = 2.0 * dr * di;
    const double iq = 1.0 / (qr * qr + qi * qi);
    const double t11r = (dr * qr + di * qi) * iq;
    const double t11i = (di * qr - dr * qi) * iq;
    const double t12r = -gw * qi * iq;
    const double t12i = -gw * qr * iq;
    const double n = nv[i];
    // Eq. (6.11a,b,g) weights
    const double ar = t11r * co[i] - t12r * si[i];
    const double ai = t11i * co[i] - t12i * si[i];
    s11r += ar;
    s11i += ai;
    s22r += n * n * ar;
    s22i += n * n * ai;
    s12r += n * (t11r * si[i] + t12r * co[i]);
    s12i += n * (t11i * si[i] + t12i * co[i]);
  }
  cdouble S11{s11r, s11i}, S12{s12r, s12i}, S22{s22r, s22i};
  if (opt.tail) {
    const cdouble s{0.0, w};
    S11 += horner(d.tail_.s11, s);
    S12 += horner(d.tail_.s12, s);
    S22 += horner(d.tail_.s22, s);
  }
  const double sp = std::sin(opt.phi_rad), cp = std::cos(opt.phi_rad);
  const double sp0 = std::sin(opt.phi0_rad), cp0 = std::cos(opt.phi0_rad);
  const cdouble t14 = r1.t14 / piR;
  Matrix5c& T = out.T;
  T.setZero();
  T(0, 0) = (0.5 * r0.t11 + S11) / piR;  // Eq. (6.11a), sum from n = 1 (docs/errata.md, T2)
  T(0, 1) = -S12 / piR;                  // Eq. (6.11b)
  T(0, 2) = r0.t13 / (2.0 * piR);        // Eq. (6.11c)
  T(0, 3) = -t14 * sp;                   // Eq. (6.11d)
  T(0, 4) = t14 * cp;                    // Eq. (6.11e)
  T(1, 0) = S12 / piR;                   // Eq. (6.11f)
  T(1, 1) = S22 / piR;                   // Eq. (6.11g)
  T(1, 3) = t14 * cp;                    // Eq. (6.11i)
  T(1, 4) = t14 * sp;                    // Eq. (6.11j)
  T(2, 0) = r0.t13 / (2.0 * piR);        // Eq. (6.11k)
  T(2, 2) = r0.t33 / (2.0 * piR);        // Eq. (6.11m)
  T(3, 0) = -t14 * sp0;                  // Eq. (6.11p)
  T(3, 1) = t14 * cp0;                   // Eq. (6.11q)
  T(3, 3) = r1.t33 / piR;                // Eq. (6.11s)
  T(4, 0) = t14 * cp0;                   // Eq. (6.11u)
  T(4, 1) = t14 * sp0;                   // Eq. (6.11v)
  T(4, 4) = r1.t33 / piR;                // Eq. (6.11y)
}

constexpr int kRow[2] = {1, 0};  // local (w, v) -> global rows (w = 1, v = 0)
constexpr int kCol[2] = {1, 0};  // local (q_w, q_v) -> global columns (p_w = 1, p_v = 0)

/// One order n of the extensible ring's n-series added to T at omega w.
void add_extensible_order(const detail::FrfCoefficients::ExtOrder& o, double w, double O,
                          double piR, Matrix5c& T) {
  const double f_ring = 1.0 / (2.0 * piR);  // q_n = p e^{-j n phi0}/(2 pi R), T/(2 pi R)
  const double f_u = 1.0 / (4.0 * piR);     // u rows divided by 4 pi R: (f_x - j n f_z)/(4 pi R)
  // P_n = -w_n^2 M + j w_n G + K + j omega D at the rotating-frame frequency w_n = omega + n Omega
  const double wn = w + o.n * O;
  const Eigen::Matrix3cd P = -wn * wn * o.M + kJ * wn * o.G + o.K + kJ * w * o.D;
  Eigen::Matrix3cd X;
  if (o.size == 2) {
    const cdouble det = P(0, 0) * P(1, 1) - P(0, 1) * P(1, 0);
    X.setZero();
    X(0, 0) = P(1, 1) / det;
    X(0, 1) = -P(0, 1) / det;
    X(1, 0) = -P(1, 0) / det;
    X(1, 1) = P(0, 0) / det;
  } else {
    X = P.inverse();
  }
  const cdouble ring = o.e_phi * o.e_phi0 * f_ring;
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b) T(kRow[a], kCol[b]) += X(a, b) * ring;
  }
  if (o.n == 0) {
    for (int a = 0; a < 2; ++a) {
      T(kRow[a], 2) += X(a, 2) * f_ring;  // ring response to the torque
      T(2, kCol[a]) += X(2, a) * f_ring;  // theta_r response to the ring forces
    }
    T(2, 2) += X(2, 2) * f_ring;
  } else if (o.n == 1 || o.n == -1) {
    const double nn = o.n;
    const cdouble jn = kJ * nn;
    // x = (U_1 + U_-1)/2, z = j (U_1 - U_-1)/2; forcing (f_x - j n f_z)/(4 pi R)
    for (int a = 0; a < 2; ++a) {
      T(kRow[a], 3) += X(a, 2) * o.e_phi * f_u;
      T(kRow[a], 4) += X(a, 2) * o.e_phi * (-jn) * f_u;
      T(3, kCol[a]) += 0.5 * X(2, a) * o.e_phi0 * f_ring;
      T(4, kCol[a]) += 0.5 * jn * X(2, a) * o.e_phi0 * f_ring;
    }
    T(3, 3) += 0.5 * X(2, 2) * f_u;
    T(3, 4) += 0.5 * (-jn) * X(2, 2) * f_u;
    T(4, 3) += 0.5 * jn * X(2, 2) * f_u;
    T(4, 4) += 0.5 * X(2, 2) * f_u;
  }
}

/// T from the orders n = -1, 0, 1 plus ring[a][b], the rest of the ring block (local w, v).
void add_low_orders(const FrfModel& m, double w, const cdouble (&ring)[2][2], Matrix5c& T) {
  const double O = m.options().Omega_rad_s;
  const double piR = kPi * m.params().R;
  T.setZero();
  for (const auto& o : m.coefficients().ext_) {
    if (o.n >= -1 && o.n <= 1) add_extensible_order(o, w, O, piR, T);
  }
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b) T(kRow[a], kCol[b]) += ring[a][b];
  }
}

void evaluate_extensible(const FrfModel& m, double w, TransferMatrix& out) {
  const detail::FrfCoefficients& d = m.coefficients();
  const double O = m.options().Omega_rad_s;
  const double piR = kPi * m.params().R;
  // The orders |n| >= 2 and the tail, which touch only the ring block, are summed on their own
  // first and then added to the orders n = -1, 0, 1, in the order of the batched kernel
  // (evaluate_named_block), so that the two differ by the rounding of each term only.
  Matrix5c high = Matrix5c::Zero();
  for (const auto& o : d.ext_) {
    if (o.n < -1 || o.n > 1) add_extensible_order(o, w, O, piR, high);
  }
  cdouble ring[2][2];
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b) ring[a][b] = high(kRow[a], kCol[b]);
  }
  if (m.options().tail) {
    Eigen::Matrix2cd tail = d.ext_tail_[kTailPowers - 1];
    for (int j = kTailPowers - 2; j >= 0; --j) {
      tail = d.ext_tail_[static_cast<std::size_t>(j)] + w * tail;
    }
    for (int a = 0; a < 2; ++a) {
      for (int b = 0; b < 2; ++b) ring[a][b] += tail(a, b);
    }
  }
  add_low_orders(m, w, ring, out.T);
}

}  // namespace

void evaluate_transfer(const FrfModel& model, FrfWorkspace&, double omega_rad_s,
                       TransferMatrix& out) {
  if (model.options().ring == RingType::inextensible) {
    evaluate_inextensible(model, omega_rad_s, out);
  } else {
    evaluate_extensible(model, omega_rad_s, out);
  }
  fill_status(out);
}

void detail::extensible_transfer_from_ring_sum(const FrfModel& model, double omega_rad_s,
                                               const cdouble (&ring)[2][2], TransferMatrix& out) {
  add_low_orders(model, omega_rad_s, ring, out.T);
  fill_status(out);
}

// ---- reference assembly -------------------------------------------------------------------------

ModalMatrices modal_matrices(const TireParams& p, PressureTerm pressure, Frame frame,
                             DampingModel damping, int n, double Omega_rad_s) {
  const int size = n == 0 ? 3 : (n == 1 ? 4 : 2);
  ModalMatrices mm;
  mm.M = Eigen::MatrixXd::Zero(size, size);
  mm.G = Eigen::MatrixXd::Zero(size, size);
  mm.K = Eigen::MatrixXd::Zero(size, size);
  auto stiffness = [&](Eigen::MatrixXd& K, const InextensibleModal& c, const WheelModal& w) {
    K(0, 0) = K(1, 1) = c.k;
    if (n == 0) {
      K(0, 2) = K(2, 0) = w.k_0r;  // Eq. (4.3), n = 0
      K(2, 2) = w.k_r;
    } else if (n == 1) {
      K(0, 3) = K(3, 0) = -w.k_12;  // Eq. (4.3), n = 1: k12 = k23 = kw + kv
      K(1, 2) = K(2, 1) = w.k_12;
      K(2, 2) = K(3, 3) = w.k_a;
    }
  };
  const auto c = inextensible_modal(p, pressure, frame, n, Omega_rad_s);
  const auto w = wheel_modal(p, frame, Omega_rad_s);
  mm.M(0, 0) = mm.M(1, 1) = c.m;
  mm.G(0, 1) = c.g;
  mm.G(1, 0) = -c.g;
  if (n == 0) mm.M(2, 2) = w.m_r;
  if (n == 1) {
    mm.M(2, 2) = mm.M(3, 3) = w.m_a;
    mm.G(2, 3) = -w.g_a;
    mm.G(3, 2) = w.g_a;
  }
  stiffness(mm.K, c, w);
  const double lam = p.lambda;
  if (damping == DampingModel::local) {
    throw InputError("damping_model",
                     "damping model local applies to the extensible ring only (the modal "
                     "matrices of Eq. 4.3 are the in-extensible ring's)");
  }
  if (damping == DampingModel::thesis) {
    // Eq. (4.9): c_n on the ring diagonal, c_r, c_a on the wheel's
    const double cn = modal_damper(lam, c.m, c.k);
    mm.G(0, 0) += cn;
    mm.G(1, 1) += cn;
    if (n == 0) mm.G(2, 2) += modal_damper(lam, w.m_r, w.k_r);
    if (n == 1) {
      const double ca = modal_damper(lam, w.m_a, w.k_a);
      mm.G(2, 2) += ca;
      mm.G(3, 3) += ca;
    }
  } else {
    // relative: eta_n times the stiffness at Omega = 0 (the elastic part in either frame)
    const auto c0 = inextensible_modal(p, pressure, frame, n, 0.0);
    const auto w0 = wheel_modal(p, frame, 0.0);
    Eigen::MatrixXd K0 = Eigen::MatrixXd::Zero(size, size);
    stiffness(K0, c0, w0);
    mm.G += relative_ratio(lam, c0.m, c0.k) * K0;
  }
  return mm;
}

TransferMatrix transfer_by_assembly(const TireParams& p, const FrfOptions& opt, double w) {
  const double piR = kPi * p.R;
  const cdouble s{0.0, w};
  TransferMatrix out;
  out.T.setZero();
  for (int n = 0; n <= opt.modes; ++n) {
    const auto mm =
        modal_matrices(p, opt.pressure, Frame::nonrotating, opt.damping, n, opt.Omega_rad_s);
    const auto size = mm.M.rows();
    // Eq. (6.8): T_mn = [M s^2 + G s + K]^-1
    const Eigen::MatrixXcd Tm =
        (mm.M.cast<cdouble>() * (s * s) + mm.G.cast<cdouble>() * s + mm.K.cast<cdouble>())
            .inverse();
    const double nn = n;
    const double c = std::cos(nn * opt.phi_rad), sn = std::sin(nn * opt.phi_rad);
    const double c0 = std::cos(nn * opt.phi0_rad), s0 = std::sin(nn * opt.phi0_rad);
    Eigen::MatrixXcd Td = Eigen::MatrixXcd::Zero(5, size);
    Eigen::MatrixXcd Tf = Eigen::MatrixXcd::Zero(size, 5);
    // Eq. (6.6): rows v, w from a_n, b_n
    Td(0, 0) = c;
    Td(0, 1) = sn;
    Td(1, 0) = nn * sn;
    Td(1, 1) = -nn * c;
    // Eq. (6.4)
    const double scale = n == 0 ? 1.0 / (2.0 * piR) : 1.0 / piR;
    Tf(0, 0) = scale * c0;
    Tf(0, 1) = scale * nn * s0;
    Tf(1, 0) = scale * s0;
    Tf(1, 1) = -scale * nn * c0;
    if (n == 0) {
      Tf(1, 0) = 0.0;  // Eq. (6.4a): second row zero
      Tf(1, 1) = 0.0;
      Td(2, 2) = 1.0;
      Tf(2, 2) = scale;
    } else if (n == 1) {
      Td(3, 2) = 1.0;
      Td(4, 3) = 1.0;
      Tf(2, 3) = scale;
      Tf(3, 4) = scale;
    }
    out.T += Td * Tm * Tf;  // Eq. (6.10)
  }
  fill_status(out);
  return out;
}

}  // namespace ringtire
