// d T(phi, phi0) / d p of the in-extensible ring (solver/include/ringtire/sensitivity.h):
// forward-mode differentiation with dual numbers a + b eps (eps^2 = 0) through the same steps as
// FrfModel (solver/transfer.cc): the coefficients of Sections 4.2/4.3, the receptances of Eq.
// (6.8), the n-series and its tail, and the assembly of Eq. (6.11). A separate implementation:
// the batched kernels of the fast path are not touched, and the value part of the dual result is
// an independent check of them.
#include <ringtire/sensitivity.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace ringtire {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr cdouble kJ{0.0, 1.0};

/// A complex dual number v + d eps: d is the derivative of v by the seeded parameter.
struct Dual {
  cdouble v{0.0};
  cdouble d{0.0};
  Dual() = default;
  Dual(double x) : v(x) {}   // NOLINT(google-explicit-constructor): constants
  Dual(cdouble x) : v(x) {}  // NOLINT(google-explicit-constructor)
  Dual(cdouble x, cdouble dx) : v(x), d(dx) {}
};
Dual operator+(Dual a, Dual b) { return {a.v + b.v, a.d + b.d}; }
Dual operator-(Dual a, Dual b) { return {a.v - b.v, a.d - b.d}; }
Dual operator-(Dual a) { return {-a.v, -a.d}; }
Dual operator*(Dual a, Dual b) { return {a.v * b.v, a.d * b.v + a.v * b.d}; }
Dual operator/(Dual a, Dual b) { return {a.v / b.v, (a.d * b.v - a.v * b.d) / (b.v * b.v)}; }
Dual& operator+=(Dual& a, Dual b) { return a = a + b; }
/// sqrt of a real, non-negative dual (the dampers of Eq. 4.9).
Dual sqrt_real(Dual a) {
  const double s = std::sqrt(a.v.real());
  return {s, s > 0.0 ? a.d / (2.0 * s) : cdouble{0.0}};
}
double re(const Dual& a) { return a.v.real(); }

/// The parameters as duals, the key's derivative seeded with 1.
struct DualParams {
  Dual R, b, rhoA, m, Ir, EI, kw, kv, p0, lambda, Omega;
};
DualParams seed(const TireParams& p, double Omega, std::string_view key) {
  auto v = [&](std::string_view k, double x) {
    return Dual(cdouble{x}, cdouble{key == k ? 1.0 : 0.0});
  };
  return {v("R", p.R),   v("b", p.b),           v("rhoA", p.rhoA),  v("m", p.m),
          v("Ir", p.Ir), v("EI", p.EI),         v("kw", p.kw),      v("kv", p.kv),
          v("p0", p.p0), v("lambda", p.lambda), v(kOmegaKey, Omega)};
}

struct DualModal {
  Dual m, g, k, c;
};

// Eq. (4.9): c'_n = 2 lambda sqrt(m'_n k'_n), k clipped at 0 as FrfModel does
Dual modal_damper(const Dual& lambda, const Dual& m, const Dual& k) {
  return re(k) > 0.0 ? 2.0 * lambda * sqrt_real(m * k) : Dual(0.0);
}
// the relative model's eta = 2 lambda sqrt(m / k)
Dual relative_ratio(const Dual& lambda, const Dual& m, const Dual& k) {
  return re(k) > 0.0 ? 2.0 * lambda * sqrt_real(m / k) : Dual(0.0);
}

/// Section 4.2 (non-rotating frame), order n, with the damper of Eq. (4.9).
DualModal modal(const DualParams& q, PressureTerm pressure, int n) {
  const double nn = n;
  const double a = 1.0 - nn * nn;
  const Dual R2 = q.R * q.R;
  const Dual s0 = (q.p0 * q.b * q.R + q.rhoA * R2 * q.Omega * q.Omega) / R2;  // Eq. (2.9) / R^2
  const Dual pb = pressure == PressureTerm::follower ? q.p0 * q.b / q.R : Dual(0.0);
  DualModal c;
  c.m = q.rhoA * (1.0 + nn * nn);                       // m'_n = rhoA (1 + n^2)
  c.g = 2.0 * nn * q.rhoA * q.Omega * (nn * nn - 1.0);  // g'_n = 2 n rhoA Omega (n^2 - 1)
  c.k = (q.EI / (R2 * R2) * (nn * nn) + s0) * (a * a) - pb * a + q.kv + q.kw * (nn * nn) -
        q.rhoA * q.Omega * q.Omega * (a * a);  // k'_n of Section 4.2
  c.c = modal_damper(q.lambda, c.m, c.k);
  return c;
}

/// (p0 - w^2 (p2 - w^2 p4)) + j w (q1 - w^2 q3) of detail::FrfCoefficients::BlockDeterminant.
struct DualDeterminant {
  Dual p0, p2, p4, q1, q3;
  [[nodiscard]] Dual at(double w) const {
    const double w2 = w * w;
    return (p0 - w2 * (p2 - w2 * p4)) + kJ * w * (q1 - w2 * q3);
  }
};
/// The coefficients of (k - m w^2 + j c w)(ke - me w^2 + j ce w) - (ke2 + j ce2 w)^2 with the
/// constant given (formed without cancellation).
DualDeterminant determinant(const Dual& p0, const Dual& m, const Dual& c, const Dual& me,
                            const Dual& ke, const Dual& ce, const Dual& k, const Dual& ke2,
                            const Dual& ce2) {
  return {p0, k * me + m * ke + c * ce - ce2 * ce2, m * me, k * ce + c * ke - 2.0 * ke2 * ce2,
          m * ce + c * me};
}

/// Horner on the tail's coefficients of s^0 .. s^6.
Dual horner(const std::array<Dual, kTailPowers>& c, cdouble s) {
  Dual v = c[kTailPowers - 1];
  for (int j = kTailPowers - 2; j >= 0; --j) v = c[static_cast<std::size_t>(j)] + s * v;
  return v;
}

}  // namespace

/// Everything of one seeded key that does not depend on frequency.
struct TransferDerivativeModel::Impl {
  Dual piR;
  // order 0: (a_0, theta_r); order 1: (a_1, z) and (b_1, x)
  Dual m0, k0, c0, mr, kr, cr, k0r, c0r;
  DualDeterminant det0;
  Dual m1, k1, c1, ma, ka, ca, k12, c12;
  DualDeterminant det1;
  std::vector<DualModal> orders;  ///< n = 2 .. N
  std::array<Dual, kTailPowers> s11{}, s12{}, s22{};
};

namespace {

void build(const TireParams& p, const FrfOptions& opt, std::string_view key,
           TransferDerivativeModel::Impl& d) {
  const DualParams q = seed(p, opt.Omega_rad_s, key);
  const bool rel = opt.damping == DampingModel::relative;
  d.piR = kPi * q.R;
  // Sections 4.2/4.3, the wheel: m'_r = Ir/(2 pi R), k'_r = kv R^2, k'_0r = -kv R, m'_a = m/(pi
  // R), k'_a = k12 = kw + kv (non-rotating frame)
  const Dual m_r = q.Ir / (2.0 * d.piR), k_r = q.kv * q.R * q.R, k_0r = -q.kv * q.R;
  const Dual m_a = q.m / d.piR, k_a = q.kw + q.kv;
  {
    const DualModal a = modal(q, opt.pressure, 0);
    d.m0 = a.m;
    d.k0 = a.k;
    d.c0 = a.c;
    d.mr = m_r;
    d.kr = k_r;
    d.k0r = k_0r;
    if (rel) {
      const Dual eta = relative_ratio(q.lambda, a.m, a.k);  // C_0 = eta_0 K'_0
      d.cr = eta * k_r;
      d.c0r = eta * k_0r;
    } else {
      d.cr = modal_damper(q.lambda, m_r, k_r);  // Eq. (4.9a): c'_r = 2 lambda sqrt(m'_r k'_r)
      d.c0r = 0.0;
    }
    // k'_0 k'_r - k'_0r^2 = k'_r (k'_0 - kv)
    d.det0 = determinant(d.kr * (d.k0 - q.kv), d.m0, d.c0, d.mr, d.kr, d.cr, d.k0, d.k0r, d.c0r);
  }
  {
    const DualModal a = modal(q, opt.pressure, 1);
    d.m1 = a.m;
    d.k1 = a.k;
    d.c1 = a.c;
    d.ma = m_a;
    d.ka = k_a;
    d.k12 = k_a;
    if (rel) {
      const Dual eta = relative_ratio(q.lambda, a.m, a.k);  // C_1 = eta_1 K'_1
      d.ca = eta * k_a;
      d.c12 = eta * d.k12;
    } else {
      d.ca = modal_damper(q.lambda, m_a, k_a);  // Eq. (4.9b): c'_a = 2 lambda sqrt(m'_a k'_a)
      d.c12 = 0.0;
    }
    // k'_1 k'_a - k'_12^2 = k'_a (k'_1 - k'_12) + k'_12 (k'_a - k'_12)
    d.det1 = determinant(d.ka * (d.k1 - d.k12) + d.k12 * (d.ka - d.k12), d.m1, d.c1, d.ma, d.ka,
                         d.ca, d.k1, d.k12, d.c12);
  }
  const int N = opt.modes;
  d.orders.clear();
  for (int n = 2; n <= N; ++n) d.orders.push_back(modal(q, opt.pressure, n));
  d.s11.fill(Dual(0.0));
  d.s12.fill(Dual(0.0));
  d.s22.fill(Dual(0.0));
  if (!opt.tail) return;
  // The residual of the orders n > N as FrfModel forms it (solver/transfer.cc): the expansion of
  // t11_n, t12_n of Eq. (6.8) in s = j omega, s^0 .. s^2 summed to max(kTailOrders, 2 N), s^3 ..
  // s^6 (from 1/q, q = d^2 + g^2 s^2, by recursive division) to min(that, 16 N + 64).
  const double psi = opt.phi_rad - opt.phi0_rad;
  const int n_end = std::max(kTailOrders, 2 * N);
  const int n_high = std::min(n_end, 16 * N + 64);
  for (int n = N + 1; n <= n_end; ++n) {
    const double nn = n;
    const DualModal a = modal(q, opt.pressure, n);
    const double co = psi == 0.0 ? 1.0 : std::cos(nn * psi);
    const double si = psi == 0.0 ? 0.0 : std::sin(nn * psi);
    std::array<Dual, kTailPowers> t11{}, t12{};
    const Dual ik = 1.0 / a.k;
    t11[0] = ik;
    t11[1] = -a.c * ik * ik;
    t11[2] = (a.c * a.c - a.g * a.g) * ik * ik * ik - a.m * ik * ik;
    t12[1] = -a.g * ik * ik;
    t12[2] = 2.0 * a.g * a.c * ik * ik * ik;
    int top = 3;
    if (n <= n_high) {
      const Dual qc[5] = {a.k * a.k, 2.0 * a.k * a.c, a.c * a.c + 2.0 * a.k * a.m + a.g * a.g,
                          2.0 * a.c * a.m, a.m * a.m};
      const Dual dd[3] = {a.k, a.c, a.m};
      Dual inv[kTailPowers];
      inv[0] = 1.0 / qc[0];
      for (int j = 1; j < kTailPowers; ++j) {
        Dual acc = 0.0;
        for (int l = 1; l <= std::min(j, 4); ++l) acc += qc[l] * inv[j - l];
        inv[j] = -acc * inv[0];
      }
      for (int j = 3; j < kTailPowers; ++j) {
        Dual t = 0.0;
        for (int l = 0; l <= 2; ++l) t += dd[l] * inv[j - l];
        t11[static_cast<std::size_t>(j)] = t;
        t12[static_cast<std::size_t>(j)] = -a.g * inv[j - 1];
      }
      top = kTailPowers;
    }
    for (int j = 0; j < top; ++j) {
      const auto u = static_cast<std::size_t>(j);
      // Eq. (6.11a,b,g): S11 += t11 cos - t12 sin, S12 += n (t11 sin + t12 cos), S22 += n^2 (..)
      const Dual w11 = t11[u] * co - t12[u] * si;
      d.s11[u] += w11;
      d.s12[u] += nn * (t11[u] * si + t12[u] * co);
      d.s22[u] += (nn * nn) * w11;
    }
  }
}

/// T of Eqs. (6.10)/(6.11) in duals at omega.
using DualMatrix = std::array<std::array<Dual, 5>, 5>;
DualMatrix transfer(const TransferDerivativeModel::Impl& d, const FrfOptions& opt, double w) {
  const cdouble s{0.0, w};
  // Eq. (6.8), n = 0: (a_0, theta_r)
  const Dual d0 = d.m0 * (s * s) + d.c0 * s + d.k0;
  const Dual dr = d.mr * (s * s) + d.cr * s + d.kr;
  const Dual e0 = d.k0r + d.c0r * s;
  const Dual det0 = d.det0.at(w);
  const Dual r0_t11 = dr / det0, r0_t13 = -e0 / det0, r0_t33 = d0 / det0;
  // Eq. (6.8), n = 1: (a_1, z) and (b_1, x), determinant d1 da - k12^2
  const Dual d1 = d.m1 * (s * s) + d.c1 * s + d.k1;
  const Dual da = d.ma * (s * s) + d.ca * s + d.ka;
  const Dual e1 = d.k12 + d.c12 * s;
  const Dual det1 = d.det1.at(w);
  const Dual r1_t11 = da / det1, r1_t14 = e1 / det1, r1_t33 = d1 / det1;

  const double psi = opt.phi_rad - opt.phi0_rad;
  Dual S11 = r1_t11 * std::cos(psi), S12 = r1_t11 * std::sin(psi), S22 = S11;
  for (std::size_t i = 0; i < d.orders.size(); ++i) {
    const DualModal& a = d.orders[i];
    const double n = static_cast<double>(i) + 2.0;
    // Eq. (6.8), n >= 2: t11 = dn/(dn^2 + (g s)^2), t12 = -g s/(dn^2 + (g s)^2)
    const Dual dn = a.k + a.c * s + a.m * (s * s);
    const Dual q = dn * dn + a.g * a.g * (s * s);
    const Dual t11 = dn / q, t12 = -a.g * s / q;
    const double co = std::cos(n * psi), si = std::sin(n * psi);
    // Eq. (6.11a,b,g) weights
    const Dual w11 = t11 * co - t12 * si;
    S11 += w11;
    S22 += (n * n) * w11;
    S12 += n * (t11 * si + t12 * co);
  }
  if (opt.tail) {
    S11 += horner(d.s11, s);
    S12 += horner(d.s12, s);
    S22 += horner(d.s22, s);
  }
  const double sp = std::sin(opt.phi_rad), cp = std::cos(opt.phi_rad);
  const double sp0 = std::sin(opt.phi0_rad), cp0 = std::cos(opt.phi0_rad);
  const Dual piR = d.piR;
  const Dual t14 = r1_t14 / piR;
  DualMatrix T{};
  T[0][0] = (0.5 * r0_t11 + S11) / piR;  // Eq. (6.11a), sum from n = 1 (docs/errata.md, T2)
  T[0][1] = -S12 / piR;                  // Eq. (6.11b)
  T[0][2] = r0_t13 / (2.0 * piR);        // Eq. (6.11c)
  T[0][3] = -t14 * sp;                   // Eq. (6.11d)
  T[0][4] = t14 * cp;                    // Eq. (6.11e)
  T[1][0] = S12 / piR;                   // Eq. (6.11f)
  T[1][1] = S22 / piR;                   // Eq. (6.11g)
  T[1][3] = t14 * cp;                    // Eq. (6.11i)
  T[1][4] = t14 * sp;                    // Eq. (6.11j)
  T[2][0] = r0_t13 / (2.0 * piR);        // Eq. (6.11k)
  T[2][2] = r0_t33 / (2.0 * piR);        // Eq. (6.11m)
  T[3][0] = -t14 * sp0;                  // Eq. (6.11p)
  T[3][1] = t14 * cp0;                   // Eq. (6.11q)
  T[3][3] = r1_t33 / piR;                // Eq. (6.11s)
  T[4][0] = t14 * cp0;                   // Eq. (6.11u)
  T[4][1] = t14 * sp0;                   // Eq. (6.11v)
  T[4][4] = r1_t33 / piR;                // Eq. (6.11y)
  return T;
}

bool finite(cdouble z) { return std::isfinite(z.real()) && std::isfinite(z.imag()); }

}  // namespace

std::vector<std::string> transfer_derivative_keys() {
  return {"b", "rhoA", "m", "Ir", "EI", "EA", "kw", "kv", "p0", "lambda", kOmegaKey};
}

TransferDerivativeModel::TransferDerivativeModel(const TireParams& params,
                                                 const FrfOptions& options,
                                                 std::vector<std::string> wrt)
    : wrt_(std::move(wrt)), options_(options) {
  params.validate();
  options_.validate();
  check_derivative_keys(wrt_, transfer_derivative_keys(), "transfer-function derivatives");
  if (options_.ring != RingType::inextensible) {
    throw InputError("ring",
                     "transfer-function derivatives are taken for the in-extensible ring "
                     "(ring = inextensible) only");
  }
  if (options_.damping == DampingModel::local) {
    throw InputError("damping_model",
                     "transfer-function derivatives: damping model local applies to the "
                     "extensible ring only; use thesis or relative");
  }
  impl_.resize(wrt_.size());
  for (std::size_t k = 0; k < wrt_.size(); ++k) build(params, options_, wrt_[k], impl_[k]);
}

TransferDerivativeModel::~TransferDerivativeModel() = default;
TransferDerivativeModel::TransferDerivativeModel(TransferDerivativeModel&&) noexcept = default;
TransferDerivativeModel& TransferDerivativeModel::operator=(TransferDerivativeModel&&) noexcept =
    default;

TransferDerivative TransferDerivativeModel::evaluate(double omega_rad_s) const {
  TransferDerivative out;
  out.dT.assign(impl_.size(), Matrix5c::Zero());
  for (std::size_t k = 0; k < impl_.size(); ++k) {
    const DualMatrix T = transfer(impl_[k], options_, omega_rad_s);
    for (int i = 0; i < 5; ++i) {
      for (int j = 0; j < 5; ++j) {
        const Dual& t = T[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
        if (k == 0) out.T(i, j) = t.v;
        out.dT[k](i, j) = t.d;
        out.finite = out.finite && finite(t.v) && finite(t.d);
      }
    }
  }
  return out;
}

SynthesisResult synthesis_derivative(const Matrix5c& H, const Matrix5c& dH,
                                     const std::array<Prescribed, 5>& kind, const Vector5c& value) {
  const SynthesisResult r = synthesize(H, kind, value);
  const Vector5c g = dH * r.f;
  Vector5c prescribed = Vector5c::Zero();
  for (int i = 0; i < 5; ++i) {
    if (kind[static_cast<std::size_t>(i)] == Prescribed::displacement) prescribed[i] = -g[i];
  }
  // Eq. (7.13) differentiated: dF_b = H_bb^-1 (-g_b), dU_r = H_rb dF_b + g_r
  SynthesisResult d = synthesize(H, kind, prescribed);
  for (int i = 0; i < 5; ++i) {
    if (kind[static_cast<std::size_t>(i)] == Prescribed::displacement) {
      d.u[i] = 0.0;  // a prescribed displacement does not change with the parameter
    } else {
      d.u[i] += g[i];
      d.f[i] = 0.0;  // nor does a prescribed force
    }
  }
  d.finite = d.finite && r.finite;
  return d;
}

CaseValues case_function_derivatives(const Matrix5c& H, const Matrix5c& dH) {
  // DOF order of Eq. (6.12): u = (v, w, theta_r, x, z)
  constexpr int kV = 0, kW = 1, kTh = 2, kX = 3, kZ = 4;
  CaseValues c;
  Vector5c in = Vector5c::Zero();
  in[kV] = 0.0;  // V = 0 (Eq. 7.1)
  in[kW] = 1.0;  // unit displacement input W, all free forces zero
  const auto r1 = synthesis_derivative(H, dH, case_kinds(BoundaryCase::I), in);
  c.Ha1 = r1.u[kZ];  // Eq. (7.15)
  c.Ha2 = r1.u[kX];  // Eq. (7.16)
  const auto r2 = synthesis_derivative(H, dH, case_kinds(BoundaryCase::II), in);
  c.Hb1 = r2.f[kZ];   // Eq. (7.17)
  c.Hb2 = r2.f[kX];   // Eq. (7.18)
  c.Hb3 = r2.u[kTh];  // Eq. (7.19)
  Vector5c fz = Vector5c::Zero();
  fz[kZ] = 1.0;
  const auto r3 = synthesis_derivative(H, dH, case_kinds(BoundaryCase::III), fz);
  c.Hg1 = r3.u[kZ];  // Eq. (7.20)
  c.Hg2 = r3.u[kX];  // Eq. (7.21)
  Vector5c fx = Vector5c::Zero();
  fx[kX] = 1.0;
  const auto r4 = synthesis_derivative(H, dH, case_kinds(BoundaryCase::III), fx);
  c.Hg3 = r4.u[kX];  // Eq. (7.22)
  c.finite = r1.finite && r2.finite && r3.finite && r4.finite;
  return c;
}

cdouble contact_determinant_derivative(const Matrix5c& H, const Matrix5c& dH) {
  // d (H11 H22 - H12 H21)
  return dH(0, 0) * H(1, 1) + H(0, 0) * dH(1, 1) - dH(0, 1) * H(1, 0) - H(0, 1) * dH(1, 0);
}

cdouble case2_determinant_derivative(const Matrix5c& H, const Matrix5c& dH) {
  const AlphaMatrix a = alpha_matrix(H);
  if (!a.finite) return {NAN, NAN};
  const Eigen::Matrix2cd inv = a.a.topLeftCorner<2, 2>();  // H_bb^-1 (Eq. 7.13)
  const Eigen::Matrix2cd dinv = -inv * dH.topLeftCorner<2, 2>() * inv;
  const Eigen::Matrix<cdouble, 3, 2> Hrb = H.bottomLeftCorner<3, 2>();
  const Eigen::Matrix<cdouble, 2, 3> Hbr = H.topRightCorner<2, 3>();
  // d (H_rr - H_rb H_bb^-1 H_br)
  const Eigen::Matrix3cd da = dH.bottomRightCorner<3, 3>() -
                              dH.bottomLeftCorner<3, 2>() * inv * Hbr - Hrb * dinv * Hbr -
                              Hrb * inv * dH.topRightCorner<2, 3>();
  // alpha44 .. alpha55 are the rows/columns x, z (3, 4) of alpha, (1, 2) of the block
  return da(1, 1) * a(5, 5) + a(4, 4) * da(2, 2) - da(1, 2) * a(5, 4) - a(4, 5) * da(2, 1);
}

}  // namespace ringtire
