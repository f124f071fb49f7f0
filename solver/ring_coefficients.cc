#include "solver/ring_coefficients.h"

#include <numbers>

namespace ringtire {

ExtensibleStiffness extensible_stiffness(const TireParams& p, PressureTerm pressure, int n,
                                         double Omega_rad_s) {
  const double nn = static_cast<double>(n);
  const double R2 = p.R * p.R;
  const double R4 = R2 * R2;
  const double s0 = p.prestress_N(Omega_rad_s) / R2;  // sigma0 A / R^2, Eq. (2.9)
  const double pb = pressure == PressureTerm::follower ? p.p0 * p.b / p.R : 0.0;  // p0 b / R
  const double rO2 = p.rhoA * Omega_rad_s * Omega_rad_s;
  ExtensibleStiffness k{};
  // Eq. (3.3): k11 = EI n^4/R^4 + EA/R^2 + sigma0A n^2/R^2 - p0 b/R + kw - rhoA Omega^2
  k.k11 = p.EI / R4 * nn * nn * nn * nn + p.EA / R2 + s0 * nn * nn - pb + p.kw - rO2;
  // Eq. (3.3): k22 = (EI/R^4 + EA/R^2) n^2 + sigma0A/R^2 - p0 b/R + kv - rhoA Omega^2
  k.k22 = (p.EI / R4 + p.EA / R2) * nn * nn + s0 - pb + p.kv - rO2;
  // Eq. (3.3): k12 = EI n^3/R^4 + EA n/R^2 + sigma0A n/R^2 - p0 b n/R
  k.k12 = p.EI / R4 * nn * nn * nn + p.EA / R2 * nn + s0 * nn - pb * nn;
  return k;
}

namespace {

/// The order-independent parts of Sections 4.1/4.2 at one speed.
struct ModalConstants {
  double rhoA, EI_R4, s0, pb, kv, kw, Omega, O2;
};
ModalConstants modal_constants(const TireParams& p, PressureTerm pressure, double Omega_rad_s) {
  const double R2 = p.R * p.R;
  return {p.rhoA,
          p.EI / (R2 * R2),
          p.prestress_N(Omega_rad_s) / R2,  // sigma0 A / R^2, Eq. (2.9)
          pressure == PressureTerm::follower ? p.p0 * p.b / p.R : 0.0,
          p.kv,
          p.kw,
          Omega_rad_s,
          Omega_rad_s * Omega_rad_s};
}

inline InextensibleModal modal_at(const ModalConstants& q, Frame frame, double nn) {
  const double one_m_n2 = 1.0 - nn * nn;
  InextensibleModal c{};
  c.m = q.rhoA * (1.0 + nn * nn);  // m_n = rhoA (1 + n^2)
  // k_n without its speed term, common to Sections 4.1 and 4.2
  const double k_static =
      (q.EI_R4 * nn * nn + q.s0) * one_m_n2 * one_m_n2 - q.pb * one_m_n2 + q.kv + q.kw * nn * nn;
  if (frame == Frame::rotating) {
    c.g = -4.0 * q.rhoA * nn * q.Omega;                // Section 4.1: g_n = -4 rhoA n Omega
    c.k = k_static - q.rhoA * (1.0 + nn * nn) * q.O2;  // Section 4.1: k_n
  } else {
    c.g = 2.0 * nn * q.rhoA * q.Omega * (nn * nn - 1.0);   // Section 4.2: g'_n
    c.k = k_static - q.rhoA * q.O2 * one_m_n2 * one_m_n2;  // Section 4.2: k'_n
  }
  return c;
}

}  // namespace

InextensibleModal inextensible_modal(const TireParams& p, PressureTerm pressure, Frame frame, int n,
                                     double Omega_rad_s) {
  return modal_at(modal_constants(p, pressure, Omega_rad_s), frame, static_cast<double>(n));
}

void inextensible_modal_orders(const TireParams& p, PressureTerm pressure, int n_begin, int n_end,
                               double Omega_rad_s, double* m, double* g, double* k) {
  const ModalConstants q = modal_constants(p, pressure, Omega_rad_s);
  const int count = n_end - n_begin;
#pragma omp simd
  for (int i = 0; i < count; ++i) {
    const InextensibleModal c = modal_at(q, Frame::nonrotating, static_cast<double>(n_begin + i));
    m[i] = c.m;
    g[i] = c.g;
    k[i] = c.k;
  }
}

WheelModal wheel_modal(const TireParams& p, Frame frame, double Omega_rad_s) {
  const double piR = std::numbers::pi * p.R;
  WheelModal w{};
  w.m_r = p.Ir / (2.0 * piR);  // m_r = Ir / (2 pi R)
  w.k_r = p.kv * p.R * p.R;    // k_r = kv R^2
  w.k_0r = -p.kv * p.R;        // k_0r = -kv R
  w.m_a = p.m / piR;           // m_a = m / (pi R)
  w.k_12 = p.kw + p.kv;        // k12 = k23 = kw + kv
  if (frame == Frame::rotating) {
    w.g_a = 2.0 * p.m * Omega_rad_s / piR;                          // Section 4.1: g_a
    w.k_a = p.kw + p.kv - p.m * Omega_rad_s * Omega_rad_s / piR;    // Section 4.1: k_a
  } else {
    w.g_a = 0.0;           // Section 4.2: g'_a = 0
    w.k_a = p.kw + p.kv;   // Section 4.2: k'_a = kw + kv
  }
  return w;
}

}  // namespace ringtire
