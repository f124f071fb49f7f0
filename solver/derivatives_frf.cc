// d T(phi, phi0) / d p (solver/include/ringtire/derivatives.h): forward-mode differentiation
// with dual numbers a + b eps (eps^2 = 0) through the same steps as FrfModel (solver/
// transfer.cc): for the in-extensible ring the coefficients of Sections 4.2/4.3, the receptances
// of Eq. (6.8), the n-series and its tail and the assembly of Eq. (6.11); for the extensible ring
// the per-order matrices of Eqs. (3.3)-(3.5) with their damping, the orders n = -N..N and the
// tail with its remainder fit. A separate implementation: the batched kernels of the fast path
// are not touched, and the value part of the dual result is an independent check of them.
#include <ringtire/derivatives.h>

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

/// A real dual number v + d eps: the tail's coefficients of Eq. (6.8) expanded in s are real, and
/// real arithmetic is several times cheaper than complex over its thousands of orders.
struct RDual {
  double v = 0.0;
  double d = 0.0;
  RDual() = default;
  RDual(double x) : v(x) {}  // NOLINT(google-explicit-constructor): constants
  RDual(double x, double dx) : v(x), d(dx) {}
};
RDual operator+(RDual a, RDual b) { return {a.v + b.v, a.d + b.d}; }
RDual operator-(RDual a, RDual b) { return {a.v - b.v, a.d - b.d}; }
RDual operator-(RDual a) { return {-a.v, -a.d}; }
RDual operator*(RDual a, RDual b) { return {a.v * b.v, a.d * b.v + a.v * b.d}; }
RDual operator/(RDual a, RDual b) { return {a.v / b.v, (a.d * b.v - a.v * b.d) / (b.v * b.v)}; }
RDual& operator+=(RDual& a, RDual b) { return a = a + b; }
RDual sqrt_real(RDual a) {
  const double s = std::sqrt(a.v);
  return {s, s > 0.0 ? a.d / (2.0 * s) : 0.0};
}
double re(const RDual& a) { return a.v; }
Dual to_dual(RDual a) { return {cdouble{a.v}, cdouble{a.d}}; }

/// The parameters as duals, the key's derivative seeded with 1.
template <class D>
struct ParamsT {
  D R, b, rhoA, m, Ir, EI, EA, kw, kv, p0, lambda, Omega;
};
using DualParams = ParamsT<Dual>;
template <class D = Dual>
ParamsT<D> seed(const TireParams& p, double Omega, std::string_view key) {
  auto v = [&](std::string_view k, double x) { return D(x, key == k ? 1.0 : 0.0); };
  return {v("R", p.R),   v("b", p.b),   v("rhoA", p.rhoA),     v("m", p.m),
          v("Ir", p.Ir), v("EI", p.EI), v("EA", p.EA),         v("kw", p.kw),
          v("kv", p.kv), v("p0", p.p0), v("lambda", p.lambda), v(kOmegaKey, Omega)};
}

template <class D>
struct ModalT {
  D m, g, k, c;
};
using DualModal = ModalT<Dual>;

// Eq. (4.9): c'_n = 2 lambda sqrt(m'_n k'_n), k clipped at 0 as FrfModel does
template <class D>
D modal_damper(const D& lambda, const D& m, const D& k) {
  return re(k) > 0.0 ? 2.0 * lambda * sqrt_real(m * k) : D(0.0);
}
// the relative model's eta = 2 lambda sqrt(m / k)
template <class D>
D relative_ratio(const D& lambda, const D& m, const D& k) {
  return re(k) > 0.0 ? 2.0 * lambda * sqrt_real(m / k) : D(0.0);
}

/// Section 4.2 (non-rotating frame), order n, with the damper of Eq. (4.9).
template <class D>
ModalT<D> modal(const ParamsT<D>& q, PressureTerm pressure, int n) {
  const double nn = n;
  const double a = 1.0 - nn * nn;
  const D R2 = q.R * q.R;
  const D s0 = (q.p0 * q.b * q.R + q.rhoA * R2 * q.Omega * q.Omega) / R2;  // Eq. (2.9) / R^2
  const D pb = pressure == PressureTerm::follower ? q.p0 * q.b / q.R : D(0.0);
  ModalT<D> c;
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

/// Small dense matrices of duals.
template <std::size_t R, std::size_t C>
using DMat = std::array<std::array<Dual, C>, R>;
using DMat2 = DMat<2, 2>;
using DMat3 = DMat<3, 3>;
template <std::size_t R, std::size_t K, std::size_t C>
DMat<R, C> operator*(const DMat<R, K>& a, const DMat<K, C>& b) {
  DMat<R, C> out{};
  for (std::size_t i = 0; i < R; ++i) {
    for (std::size_t j = 0; j < C; ++j) {
      Dual acc = 0.0;
      for (std::size_t k = 0; k < K; ++k) acc += a[i][k] * b[k][j];
      out[i][j] = acc;
    }
  }
  return out;
}
template <std::size_t R, std::size_t C>
DMat<R, C> operator+(DMat<R, C> a, const DMat<R, C>& b) {
  for (std::size_t i = 0; i < R; ++i) {
    for (std::size_t j = 0; j < C; ++j) a[i][j] = a[i][j] + b[i][j];
  }
  return a;
}
template <std::size_t R, std::size_t C>
DMat<R, C> operator*(const Dual& s, DMat<R, C> a) {
  for (std::size_t i = 0; i < R; ++i) {
    for (std::size_t j = 0; j < C; ++j) a[i][j] = s * a[i][j];
  }
  return a;
}
template <std::size_t R, std::size_t C>
DMat<R, C> operator-(const DMat<R, C>& a, const DMat<R, C>& b) {
  return a + Dual(-1.0) * b;
}
DMat2 top_left(const DMat3& a) { return {{{a[0][0], a[0][1]}, {a[1][0], a[1][1]}}}; }
DMat2 inverse(const DMat2& a) {
  const Dual idet = 1.0 / (a[0][0] * a[1][1] - a[0][1] * a[1][0]);
  return {{{a[1][1] * idet, -a[0][1] * idet}, {-a[1][0] * idet, a[0][0] * idet}}};
}
DMat3 inverse(const DMat3& a) {
  // the adjugate over the determinant
  DMat3 c{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      c[j][i] = a[i1][j1] * a[i2][j2] - a[i1][j2] * a[i2][j1];  // cofactor, transposed
    }
  }
  const Dual idet = 1.0 / (a[0][0] * c[0][0] + a[0][1] * c[1][0] + a[0][2] * c[2][0]);
  return idet * c;
}

/// One Fourier order n of the extensible ring (detail::FrfCoefficients::ExtOrder in duals).
struct DualExtOrder {
  int n = 0;
  int size = 2;
  DMat3 M{}, G{}, K{}, D{};
  cdouble e_phi{1.0}, e_phi0{1.0};
};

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
  // extensible ring
  Dual Omega;
  std::vector<DualExtOrder> ext;              ///< n = -N .. N
  std::array<DMat2, kTailPowers> ext_tail{};  ///< ring-ring tail, omega^0 .. omega^6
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
  const ParamsT<RDual> qr = seed<RDual>(p, opt.Omega_rad_s, key);
  std::array<RDual, kTailPowers> s11{}, s12{}, s22{};
  for (int n = N + 1; n <= n_end; ++n) {
    const double nn = n;
    const ModalT<RDual> a = modal(qr, opt.pressure, n);
    const double co = psi == 0.0 ? 1.0 : std::cos(nn * psi);
    const double si = psi == 0.0 ? 0.0 : std::sin(nn * psi);
    std::array<RDual, kTailPowers> t11{}, t12{};
    const RDual ik = 1.0 / a.k;
    t11[0] = ik;
    t11[1] = -a.c * ik * ik;
    t11[2] = (a.c * a.c - a.g * a.g) * ik * ik * ik - a.m * ik * ik;
    t12[1] = -a.g * ik * ik;
    t12[2] = 2.0 * a.g * a.c * ik * ik * ik;
    int top = 3;
    if (n <= n_high) {
      const RDual qc[5] = {a.k * a.k, 2.0 * a.k * a.c, a.c * a.c + 2.0 * a.k * a.m + a.g * a.g,
                           2.0 * a.c * a.m, a.m * a.m};
      const RDual dd[3] = {a.k, a.c, a.m};
      RDual inv[kTailPowers];
      inv[0] = 1.0 / qc[0];
      for (int j = 1; j < kTailPowers; ++j) {
        RDual acc = 0.0;
        for (int l = 1; l <= std::min(j, 4); ++l) acc += qc[l] * inv[j - l];
        inv[j] = -acc * inv[0];
      }
      for (int j = 3; j < kTailPowers; ++j) {
        RDual t = 0.0;
        for (int l = 0; l <= 2; ++l) t += dd[l] * inv[j - l];
        t11[static_cast<std::size_t>(j)] = t;
        t12[static_cast<std::size_t>(j)] = -a.g * inv[j - 1];
      }
      top = kTailPowers;
    }
    for (int j = 0; j < top; ++j) {
      const auto u = static_cast<std::size_t>(j);
      // Eq. (6.11a,b,g): S11 += t11 cos - t12 sin, S12 += n (t11 sin + t12 cos), S22 += n^2 (..)
      const RDual w11 = t11[u] * co - t12[u] * si;
      s11[u] += w11;
      s12[u] += nn * (t11[u] * si + t12[u] * co);
      s22[u] += (nn * nn) * w11;
    }
  }
  for (std::size_t u = 0; u < kTailPowers; ++u) {
    d.s11[u] = to_dual(s11[u]);
    d.s12[u] = to_dual(s12[u]);
    d.s22[u] = to_dual(s22[u]);
  }
}

// ---- extensible ring
// -----------------------------------------------------------------------------

/// The rotating-frame matrices of Eqs. (3.3)-(3.5) for order n (any sign) at speed Om, as
/// FrfModel::build_extensible forms them (solver/transfer.cc).
void ext_matrices(const DualParams& q, PressureTerm pressure, int n, const Dual& Om, DMat3& M,
                  DMat3& G, DMat3& K) {
  M = {};
  G = {};
  K = {};
  const double nn = n;
  const Dual R2 = q.R * q.R;
  const Dual R4 = R2 * R2;
  const Dual s0 = (q.p0 * q.b * q.R + q.rhoA * R2 * Om * Om) / R2;  // sigma0 A / R^2, Eq. (2.9)
  const Dual pb = pressure == PressureTerm::follower ? q.p0 * q.b / q.R : Dual(0.0);
  const Dual rO2 = q.rhoA * Om * Om;
  // Eq. (3.3): k11, k22, k12
  const Dual k11 = q.EI / R4 * (nn * nn * nn * nn) + q.EA / R2 + s0 * (nn * nn) - pb + q.kw - rO2;
  const Dual k22 = (q.EI / R4 + q.EA / R2) * (nn * nn) + s0 - pb + q.kv - rO2;
  const Dual k12 = q.EI / R4 * (nn * nn * nn) + q.EA / R2 * nn + s0 * nn - pb * nn;
  const Dual piR = kPi * q.R;
  M[0][0] = M[1][1] = q.rhoA;    // Eq. (3.3): m11 = m22 = rhoA
  G[0][1] = -2.0 * q.rhoA * Om;  // Eq. (3.3): g12 = -2 rhoA Omega
  G[1][0] = 2.0 * q.rhoA * Om;   // g21 = -g12
  K[0][0] = k11;
  K[0][1] = kJ * k12;  // Eq. (3.3): K = [[k11, j k12], [-j k12, k22]]
  K[1][0] = -kJ * k12;
  K[1][1] = k22;
  if (n == 0) {
    M[2][2] = q.Ir / (2.0 * piR);     // Eq. (3.5): m33 = Ir/(2 pi R)
    K[1][2] = K[2][1] = -q.kv * q.R;  // k23 = k32 = -kv R
    K[2][2] = q.kv * q.R * q.R;       // k33 = kv R^2
  } else if (n == 1 || n == -1) {
    M[2][2] = q.m / (4.0 * piR);                                   // Eq. (3.4): m33 = m/(4 pi R)
    G[2][2] = kJ * (-nn * 2.0 * Om * q.m / (4.0 * piR));           // j g33
    K[0][2] = K[2][0] = -0.5 * q.kw;                               // k13 = k31 = -kw/2
    K[1][2] = kJ * (-0.5 * q.kv * nn);                             // j k23, k23 = -kv n/2
    K[2][1] = kJ * (0.5 * q.kv * nn);                              // j k32, k32 = -k23
    K[2][2] = 0.25 * (q.kw + q.kv) - q.m * Om * Om / (4.0 * piR);  // k33
  }
}

DualExtOrder ext_order(const DualParams& q, const FrfOptions& opt, int n) {
  DualExtOrder o;
  o.n = n;
  o.size = (n >= -1 && n <= 1) ? 3 : 2;
  ext_matrices(q, opt.pressure, n, q.Omega, o.M, o.G, o.K);
  const DualModal a = modal(q, opt.pressure, std::abs(n));  // in-extensible reference order |n|
  const Dual piR = kPi * q.R;
  if (opt.damping == DampingModel::relative) {
    // relative: D = eta_|n| K_n(Omega = 0)
    DMat3 M0, G0, K0;
    ext_matrices(q, opt.pressure, n, Dual(0.0), M0, G0, K0);
    o.D = relative_ratio(q.lambda, a.m, a.k) * K0;
  } else if (opt.damping == DampingModel::local) {
    // local: sidewall dashpots c_w = 2 lambda sqrt(rhoA kw), c_v = 2 lambda sqrt(rhoA kv) in the
    // places of kw, kv in Eqs. (3.3)-(3.5), acting on the material rate (so in G)
    const Dual cw = 2.0 * q.lambda * sqrt_real(q.rhoA * q.kw);
    const Dual cv = 2.0 * q.lambda * sqrt_real(q.rhoA * q.kv);
    const double nn = n;
    o.G[0][0] += cw;
    o.G[1][1] += cv;
    if (n == 0) {
      o.G[1][2] += -cv * q.R;
      o.G[2][1] += -cv * q.R;
      o.G[2][2] += cv * q.R * q.R;
    } else if (n == 1 || n == -1) {
      o.G[0][2] += -0.5 * cw;
      o.G[2][0] += -0.5 * cw;
      o.G[1][2] += kJ * (-0.5 * cv * nn);
      o.G[2][1] += kJ * (0.5 * cv * nn);
      o.G[2][2] += 0.25 * (cw + cv);
    }
    const double beta = opt.ring_damping_s;
    if (beta > 0.0) {
      // Kelvin-Voigt: beta times the EI/EA part of Eq. (3.3)
      const Dual ei = q.EI / (q.R * q.R * q.R * q.R), ea = q.EA / (q.R * q.R);
      o.G[0][0] += beta * (ei * (nn * nn * nn * nn) + ea);
      o.G[0][1] += beta * kJ * nn * (ei * (nn * nn) + ea);
      o.G[1][0] += -beta * kJ * nn * (ei * (nn * nn) + ea);
      o.G[1][1] += beta * (ei + ea) * (nn * nn);
    }
  } else {
    // thesis-like: c'_|n| / (1 + n^2) on w and v; the wheel as Eq. (4.9)
    const Dual d = a.c / (1.0 + static_cast<double>(n) * n);
    o.D[0][0] = o.D[1][1] = d;
    if (n == 0) o.D[2][2] = modal_damper(q.lambda, q.Ir / (2.0 * piR), q.kv * q.R * q.R);
    if (n == 1 || n == -1) o.D[2][2] = 0.25 * modal_damper(q.lambda, q.m / piR, q.kw + q.kv);
  }
  o.e_phi = std::polar(1.0, n * opt.phi_rad);
  o.e_phi0 = std::polar(1.0, -n * opt.phi0_rad);
  return o;
}

void build_extensible(const TireParams& p, const FrfOptions& opt, std::string_view key,
                      TransferDerivativeModel::Impl& d) {
  const DualParams q = seed(p, opt.Omega_rad_s, key);
  d.piR = kPi * q.R;
  d.Omega = q.Omega;
  const int N = opt.modes;
  d.ext.clear();
  for (int n = -N; n <= N; ++n) d.ext.push_back(ext_order(q, opt, n));
  for (auto& m : d.ext_tail) m = {};
  if (!opt.tail) return;
  // The residual of |n| > N as FrfModel forms it (solver/transfer.cc): X_n = [A0 + omega A1 +
  // omega^2 A2]^-1 expanded to omega^6, A0 = P_n(n Omega), A1 = -2 n Omega M + j G + j D,
  // A2 = -M, summed to max(kTailOrders, 2 N) (omega^3 .. omega^6 to min(that, 16 N + 64)), and
  // at psi = 0 the remainder beyond by a fit in 1/n and Euler-Maclaurin sums.
  const int n_end = std::max(kTailOrders, 2 * N);
  const int n_high = std::min(n_end, 16 * N + 64);
  const double psi = opt.phi_rad - opt.phi0_rad;
  int fit_orders[3];
  fit_orders[0] = n_end / 4 > N ? n_end / 4 : N + 1;
  fit_orders[1] = n_end / 2 > fit_orders[0] ? n_end / 2 : (fit_orders[0] + n_end) / 2;
  fit_orders[2] = n_end;
  std::array<std::array<DMat2, 3>, 3> fit{};  // [order][power of omega]
  std::array<DMat2, kTailPowers> sums{};
  const Dual two_piR = 2.0 * d.piR;
  for (int an = N + 1; an <= n_end; ++an) {
    for (int n : {an, -an}) {
      // the matrices and damping of the order (|n| >= 2: the 2x2 ring block only)
      const DualExtOrder full = ext_order(q, opt, n);
      const Dual wn = static_cast<double>(n) * q.Omega;
      const DMat2 M = top_left(full.M), G = top_left(full.G), K = top_left(full.K);
      const DMat2 Dm = top_left(full.D);
      const DMat2 A0 = (Dual(-1.0) * wn * wn) * M + (kJ * wn) * G + K;
      const DMat2 A1 = (Dual(-2.0) * wn) * M + Dual(kJ) * G + Dual(kJ) * Dm;
      const DMat2 B0 = inverse(A0);
      const DMat2 C = B0 * A1, Dd = B0 * M;
      const DMat2 B1 = Dual(-1.0) * (C * B0);
      const DMat2 B2 = Dd * B0 - C * B1;
      const cdouble e = psi != 0.0 ? std::polar(1.0, n * psi) : cdouble{1.0};
      auto add = [&](int j, const DMat2& B) {
        auto& t = sums[static_cast<std::size_t>(j)];
        t = t + Dual(e) * B;
      };
      add(0, B0);
      add(1, B1);
      add(2, B2);
      if (an <= n_high) {
        DMat2 prev2 = B1, prev1 = B2;
        for (int j = 3; j < kTailPowers; ++j) {
          const DMat2 Bj = Dd * prev2 - C * prev1;
          add(j, Bj);
          prev2 = prev1;
          prev1 = Bj;
        }
      }
      for (int k = 0; k < 3; ++k) {
        if (an == fit_orders[k]) {
          auto& fk = fit[static_cast<std::size_t>(k)];
          fk[0] = fk[0] + (1.0 / two_piR) * B0;
          fk[1] = fk[1] + (1.0 / two_piR) * B1;
          fk[2] = fk[2] + (1.0 / two_piR) * B2;
        }
      }
    }
  }
  for (int j = 0; j < kTailPowers; ++j) {
    d.ext_tail[static_cast<std::size_t>(j)] = (1.0 / two_piR) * sums[static_cast<std::size_t>(j)];
  }
  if (std::abs(std::sin(0.5 * psi)) > 1e-12) return;
  const double Mx = n_end;
  auto zeta_tail = [Mx](int k) {  // sum_{n > M} n^-k, Euler-Maclaurin
    return std::pow(Mx, 1 - k) / (k - 1) - 0.5 * std::pow(Mx, -k) + k / 12.0 * std::pow(Mx, -k - 1);
  };
  const double z2 = zeta_tail(2), z3 = zeta_tail(3), z4 = zeta_tail(4);
  double x[3];
  for (int k = 0; k < 3; ++k) x[k] = 1.0 / fit_orders[k];
  for (int j = 0; j < 3; ++j) {
    DMat2 rem{};
    for (int e = 0; e < 4; ++e) {
      Dual y[3];
      for (int k = 0; k < 3; ++k) {
        y[k] = fit[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)][e / 2][e % 2] /
               (x[k] * x[k]);
      }
      // y(x) = a2 + a3 x + a4 x^2 through the three points (Newton's divided differences)
      const Dual d01 = (y[1] - y[0]) / (x[1] - x[0]), d12 = (y[2] - y[1]) / (x[2] - x[1]);
      const Dual a4 = (d12 - d01) / (x[2] - x[0]);
      const Dual a3 = d01 - a4 * (x[0] + x[1]);
      const Dual a2 = y[0] - a3 * x[0] - a4 * (x[0] * x[0]);
      rem[e / 2][e % 2] = a2 * z2 + a3 * z3 + a4 * z4;
    }
    auto& t = d.ext_tail[static_cast<std::size_t>(j)];
    t = t + Dual(std::cos(psi)) * rem;
  }
}

using DualMatrix = std::array<std::array<Dual, 5>, 5>;

constexpr int kRow[2] = {1, 0};  // local (w, v) -> global rows (w = 1, v = 0)
constexpr int kCol[2] = {1, 0};  // local (q_w, q_v) -> global columns (p_w = 1, p_v = 0)

/// One order of the extensible ring's n-series added to T at omega w (add_extensible_order of
/// solver/transfer.cc in duals).
void add_ext_order(const DualExtOrder& o, double w, const Dual& O, const Dual& piR, DualMatrix& T) {
  const Dual f_ring = 1.0 / (2.0 * piR);
  const Dual f_u = 1.0 / (4.0 * piR);
  // P_n = -w_n^2 M + j w_n G + K + j omega D, w_n = omega + n Omega (rotating frame)
  const Dual wn = w + static_cast<double>(o.n) * O;
  DMat3 P = (Dual(-1.0) * wn * wn) * o.M + (kJ * wn) * o.G + o.K + Dual(kJ * w) * o.D;
  DMat3 X{};
  if (o.size == 2) {
    const DMat2 X2 = inverse(top_left(P));
    for (int a = 0; a < 2; ++a) {
      for (int b = 0; b < 2; ++b) X[a][b] = X2[a][b];
    }
  } else {
    X = inverse(P);
  }
  const Dual ring = (o.e_phi * o.e_phi0) * f_ring;
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b) T[kRow[a]][kCol[b]] += X[a][b] * ring;
  }
  if (o.n == 0) {
    for (int a = 0; a < 2; ++a) {
      T[kRow[a]][2] += X[a][2] * f_ring;  // ring response to the torque
      T[2][kCol[a]] += X[2][a] * f_ring;  // theta_r response to the ring forces
    }
    T[2][2] += X[2][2] * f_ring;
  } else if (o.n == 1 || o.n == -1) {
    const cdouble jn = kJ * static_cast<double>(o.n);
    // x = (U_1 + U_-1)/2, z = j (U_1 - U_-1)/2; forcing (f_x - j n f_z)/(4 pi R)
    for (int a = 0; a < 2; ++a) {
      T[kRow[a]][3] += X[a][2] * o.e_phi * f_u;
      T[kRow[a]][4] += X[a][2] * (o.e_phi * -jn) * f_u;
      T[3][kCol[a]] += 0.5 * X[2][a] * o.e_phi0 * f_ring;
      T[4][kCol[a]] += (0.5 * jn) * X[2][a] * o.e_phi0 * f_ring;
    }
    T[3][3] += 0.5 * X[2][2] * f_u;
    T[3][4] += (0.5 * -jn) * X[2][2] * f_u;
    T[4][3] += (0.5 * jn) * X[2][2] * f_u;
    T[4][4] += 0.5 * X[2][2] * f_u;
  }
}

DualMatrix transfer_extensible(const TransferDerivativeModel::Impl& d, const FrfOptions& opt,
                               double w) {
  DualMatrix T{};
  for (const auto& o : d.ext) add_ext_order(o, w, d.Omega, d.piR, T);
  if (opt.tail) {
    DMat2 tail = d.ext_tail[kTailPowers - 1];
    for (int j = kTailPowers - 2; j >= 0; --j) {
      tail = d.ext_tail[static_cast<std::size_t>(j)] + Dual(w) * tail;
    }
    for (int a = 0; a < 2; ++a) {
      for (int b = 0; b < 2; ++b) T[kRow[a]][kCol[b]] += tail[a][b];
    }
  }
  return T;
}

/// T of Eqs. (6.10)/(6.11) in duals at omega.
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
  impl_.resize(wrt_.size());
  for (std::size_t k = 0; k < wrt_.size(); ++k) {
    if (options_.ring == RingType::extensible) {
      build_extensible(params, options_, wrt_[k], impl_[k]);
    } else {
      build(params, options_, wrt_[k], impl_[k]);
    }
  }
}

TransferDerivativeModel::~TransferDerivativeModel() = default;
TransferDerivativeModel::TransferDerivativeModel(TransferDerivativeModel&&) noexcept = default;
TransferDerivativeModel& TransferDerivativeModel::operator=(TransferDerivativeModel&&) noexcept =
    default;

TransferDerivative TransferDerivativeModel::evaluate(double omega_rad_s) const {
  TransferDerivative out;
  out.dT.assign(impl_.size(), Matrix5c::Zero());
  for (std::size_t k = 0; k < impl_.size(); ++k) {
    const DualMatrix T = options_.ring == RingType::extensible
                             ? transfer_extensible(impl_[k], options_, omega_rad_s)
                             : transfer(impl_[k], options_, omega_rad_s);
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

cdouble function_derivative(const FunctionInfo& f, const Matrix5c& T, const Matrix5c& dT) {
  switch (f.kind) {
    case FunctionKind::case_fn:
      return case_function_derivatives(T, dT).get(static_cast<CaseFunction>(f.row));
    case FunctionKind::determinant:
      return f.row == 0 ? contact_determinant_derivative(T, dT)
                        : case2_determinant_derivative(T, dT);
    case FunctionKind::free_h:
    case FunctionKind::free_t:
      break;
  }
  return dT(f.row, f.col);
}

}  // namespace ringtire
