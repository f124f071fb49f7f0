#include <ringtire/rigid_ring.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "solver/number_text.h"
#include "solver/ring_coefficients.h"

namespace ringtire {
namespace {

constexpr double kPi = std::numbers::pi;

/// Relative step of the central difference dFz/dd0: the contact solutions are converged to 1e-10
/// (ContactOptions::tolerance), so a step of 1e-3 d0 leaves ~1e-7 of rounding and a truncation
/// of (1e-3)^2 times the relative curvature of Fz(d0).
constexpr double kDeflectionStep = 1e-3;

ContactSolution solved(ContactSolution s, const char* what, double value, const char* unit) {
  if (s.status != ContactStatus::converged) {
    throw Error(std::string("rigid-ring static stiffness: the Ch. 5 contact solution at ") + what +
                " = " + number_text(value, 10) + " " + unit + " failed (" + to_string(s.status) +
                "): " + s.message);
  }
  return s;
}

}  // namespace

const char* to_string(ResidualModel v) {
  return v == ResidualModel::dynamic ? "dynamic" : "static";
}

const char* to_string(ResidualMatch v) {
  switch (v) {
    case ResidualMatch::belt_frequency:
      return "belt";
    case ResidualMatch::frequency:
      return "frequency";
    case ResidualMatch::moments:
      return "moments";
  }
  return "?";
}

void RigidRingOptions::validate(const TireParams& params) const {
  if (!std::isfinite(Omega_rad_s) || Omega_rad_s < 0.0 || Omega_rad_s > kMaxAbsOmega_rad_s) {
    throw InputError("Omega", "Omega (rotating speed) = " + number_text(Omega_rad_s) +
                                  " rad/s is out of range: allowed [0, " +
                                  number_text(kMaxAbsOmega_rad_s) + "] rad/s");
  }
  const double Fz = Fz_nominal_N;
  if (!std::isfinite(Fz) || Fz < 0.0 || Fz > kMaxContactLoad_N) {
    throw InputError("load", "nominal load FNOMIN = " + number_text(Fz) +
                                 " N is out of range: allowed (0, " +
                                 number_text(kMaxContactLoad_N) + "] N (0: the default " +
                                 number_text(kDefaultNominalLoad_N) + " N)");
  }
  if (damping == DampingModel::local) {
    throw InputError("damping_model",
                     "damping model local applies to the extensible ring only; the rigid ring "
                     "takes thesis or relative");
  }
  if (match == ResidualMatch::frequency &&
      (!std::isfinite(match_frequency_hz) || !(match_frequency_hz > 0.0))) {
    throw InputError("match_frequency",
                     "residual match frequency = " + number_text(match_frequency_hz) +
                         " Hz is out of range: allowed (0, 0.9 x the lowest "
                         "frequency of the orders n >= 2] Hz");
  }
  if (sidewall_correction) (void)with_sidewall_correction(params);  // throws for mt too small
  ContactOptions c;
  c.Omega_rad_s = Omega_rad_s;
  c.n_modes = contact_modes;
  c.pressure = pressure;
  c.validate(params);
}

RigidRingParams rigid_ring_params(const TireParams& params, const RigidRingOptions& options) {
  params.validate();
  options.validate(params);
  RigidRingParams r;
  r.options = options;
  r.tire = options.sidewall_correction ? with_sidewall_correction(params) : params;
  const TireParams& p = r.tire;
  const double R = p.R, piR = kPi * R, lam = p.lambda;
  const double O = options.Omega_rad_s;

  // Section 4.2 (non-rotating frame), n = 1: m'_1 = 2 rhoA, k'_1 = kv + kw; the scale pi R
  const auto o1 = inextensible_modal(p, options.pressure, Frame::nonrotating, 1, O);
  r.belt_mass_kg = piR * o1.m;    // = 2 pi R rhoA
  r.k_long_N_per_m = piR * o1.k;  // = pi R (kw + kv)
  // Section 4.2, n = 0: m'_0 = rhoA, k'_0 = kv on a_0 = R theta_b; the scale 2 pi R, times R^2
  const auto o0 = inextensible_modal(p, options.pressure, Frame::nonrotating, 0, O);
  r.belt_Iyy_kg_m2 = 2.0 * piR * R * R * o0.m;        // = 2 pi R^3 rhoA
  r.k_windup_N_m_per_rad = 2.0 * piR * R * R * o0.k;  // = 2 pi R^3 kv
  r.rim_mass_kg = p.m;
  r.rim_Iyy_kg_m2 = p.Ir;
  r.omega_long_rad_s = std::sqrt(r.k_long_N_per_m / r.belt_mass_kg);
  r.omega_windup_rad_s = std::sqrt(r.k_windup_N_m_per_rad / r.belt_Iyy_kg_m2);
  r.freq_long_hz = r.omega_long_rad_s / (2.0 * kPi);
  r.freq_windup_hz = r.omega_windup_rad_s / (2.0 * kPi);
  // Eq. (4.9): c'_n = 2 lambda sqrt(m'_n k'_n), so the ratio of the rim-fixed modes is lambda; the
  // relative model's eta_n k'_n is the same damper (transfer.h, DampingModel)
  r.damp_long = lam;
  r.damp_windup = lam;
  r.c_long_N_s_per_m = 2.0 * lam * std::sqrt(r.k_long_N_per_m * r.belt_mass_kg);
  r.c_windup_N_m_s_per_rad = 2.0 * lam * std::sqrt(r.k_windup_N_m_per_rad * r.belt_Iyy_kg_m2);
  r.dampers_to_ground = options.damping == DampingModel::thesis;
  // Eq. (4.9a): c'_r = 2 lambda sqrt(m'_r k'_r), m'_r = Ir/(2 pi R), k'_r = kv R^2, scale 2 pi R
  r.c_rim_N_m_s_per_rad =
      r.dampers_to_ground ? 2.0 * lam * std::sqrt(p.Ir * r.k_windup_N_m_per_rad) : 0.0;

  // The orders n >= 2 at the contact point, Eq. (6.13) with psi = 0, each term of Eq. (6.8)
  // expanded in s: t11_n = 1/k - (c/k^2) s + ((c^2 - g^2)/k^3 - m/k^2) s^2 + O(s^3),
  // t12_n = -(g/k^2) s + O(s^2), k = k'_n, c = c'_n, g = g'_n, m = m'_n (non-rotating frame,
  // Section 4.2, Eq. 4.9); the residual mode takes the undamped omega^2 term (m + g^2/k)/k^2
  double c11 = 0.0, c22 = 0.0, d11 = 0.0, d22 = 0.0, g12 = 0.0, e11 = 0.0, e22 = 0.0;
  std::vector<double> m(kResidualOrders - 1), g(kResidualOrders - 1), k(kResidualOrders - 1);
  inextensible_modal_orders(p, options.pressure, 2, kResidualOrders + 1, O, m.data(), g.data(),
                            k.data());
  // summed from the highest order down, so that the small terms are not lost
  for (int n = kResidualOrders; n >= 2; --n) {
    const auto i = static_cast<std::size_t>(n - 2);
    if (!(k[i] > 0.0)) {
      throw InputError("Omega", "Omega (rotating speed) = " + number_text(O) +
                                    " rad/s: the ring's order n = " + std::to_string(n) +
                                    " has no stiffness left (k'_n <= 0); lower the speed");
    }
    const double nn = n, ik = 1.0 / k[i];
    const double c = 2.0 * lam * std::sqrt(m[i] * k[i]);  // Eq. (4.9)
    c11 += ik;                                            // Eq. (6.13a): H11 = S11/(pi R)
    c22 += nn * nn * ik;                                  // Eq. (6.13f): H22 = S22/(pi R)
    d11 += -c * ik * ik;
    d22 += -nn * nn * c * ik * ik;
    g12 += nn * g[i] * ik * ik;  // Eq. (6.13b): H12 = -S12/(pi R), S12 = sum n t12_n
    const double e = (m[i] + g[i] * g[i] * ik) * ik * ik;  // -(s^2 term of t11) for c = 0
    e11 += e;
    e22 += nn * nn * e;
  }
  r.residual_compliance_long_m_per_N = c11 / piR;
  r.residual_compliance_vert_m_per_N = c22 / piR;
  r.residual_stiffness_long_N_per_m = piR / c11;
  r.residual_stiffness_vert_N_per_m = piR / c22;
  r.residual_damping_long_N_s_per_m = -(d11 / piR) / std::pow(c11 / piR, 2);
  r.residual_damping_vert_N_s_per_m = -(d22 / piR) / std::pow(c22 / piR, 2);
  r.residual_gyro_m_s_per_N = g12 / piR;
  // the lowest undamped frequency of n >= 2: Eq. (6.8)'s d^2 + g^2 s^2 = 0 at s = j omega, so
  // k - m omega^2 = +-g omega; the smaller positive root of each order
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < m.size(); ++i) {
    const double ag = std::abs(g[i]);
    lowest = std::min(lowest, (-ag + std::sqrt(ag * ag + 4.0 * m[i] * k[i])) / (2.0 * m[i]));
  }
  r.residual_lowest_omega_rad_s = lowest;
  if (options.residual == ResidualModel::dynamic) {
    const double Kv = r.residual_stiffness_long_N_per_m, Kw = r.residual_stiffness_vert_N_per_m;
    const double G = r.residual_gyro_m_s_per_N;
    const double wmax = kMaxMatchFraction * lowest;
    double wm = 0.0;
    if (options.match == ResidualMatch::belt_frequency) {
      wm = std::min(r.omega_long_rad_s, wmax);
    } else if (options.match == ResidualMatch::frequency) {
      wm = 2.0 * kPi * options.match_frequency_hz;
      if (wm > wmax) {
        throw InputError("match_frequency",
                         "residual match frequency = " + number_text(options.match_frequency_hz) +
                             " Hz is out of range: allowed (0, " + number_text(wmax / (2.0 * kPi)) +
                             "] Hz, 0.9 x the lowest frequency of the orders n >= 2 (" +
                             number_text(lowest / (2.0 * kPi)) +
                             " Hz at Omega = " + number_text(O) + " rad/s)");
      }
    }
    r.residual_match_omega_rad_s = wm;
    if (wm > 0.0) {
      // the undamped direct residual receptances at omega_m, Eq. (6.13) with psi = 0 and
      // Eq. (6.8): H11 = A, H22 = D from t11_n = d/(d^2 - g^2 w^2), d = k - m w^2
      double a = 0.0, dd = 0.0;
      for (int n = kResidualOrders; n >= 2; --n) {
        const auto i = static_cast<std::size_t>(n - 2);
        const double nn = n, d = k[i] - m[i] * wm * wm;
        const double iq = 1.0 / (d * d - g[i] * g[i] * wm * wm);
        a += d * iq;             // Eq. (6.13a)
        dd += nn * nn * d * iq;  // Eq. (6.13f)
      }
      a /= piR, dd /= piR;
      // Gamma keeps the low-frequency rate H12 = G s; the masses put the undamped mode's direct
      // receptances on A, D: with Z = [[Zv, j w Gamma], [-j w Gamma, Zw]], H = Z^-1 has
      // H11 = Zw/det, H22 = Zv/det, det = Zv Zw - w^2 Gamma^2, so Zw = A det, Zv = D det and
      // A D det^2 - det - w^2 Gamma^2 = 0 (the root that is 1/(A D) at Gamma = 0)
      const double gam = -G * Kv * Kw;
      const double ad = a * dd;
      const double det = (1.0 + std::sqrt(1.0 + 4.0 * ad * wm * wm * gam * gam)) / (2.0 * ad);
      r.residual_mass_long_kg = (Kv - dd * det) / (wm * wm);
      r.residual_mass_vert_kg = (Kw - a * det) / (wm * wm);
      r.residual_gyro_coupling_N_s_per_m = gam;
    } else {
      // the matrix Pade [0/1] of the residual receptance (rigid_ring.h): M = K (H1 K H1 - H2) K
      // for the undamped terms, Gamma = -G Kv Kw
      r.residual_mass_long_kg = Kv * Kv * (e11 / piR - G * G * Kw);
      r.residual_mass_vert_kg = Kw * Kw * (e22 / piR - G * G * Kv);
      r.residual_gyro_coupling_N_s_per_m = -G * Kv * Kw;
    }
    if (!(r.residual_mass_long_kg > 0.0) || !(r.residual_mass_vert_kg > 0.0)) {
      throw InputError("Omega", "Omega (rotating speed) = " + number_text(O) +
                                    " rad/s: the dynamic residual of the orders n >= 2 has no "
                                    "positive mass at this speed; lower the speed or take the "
                                    "static residual");
    }
    r.residual_omega_long_rad_s = std::sqrt(Kv / r.residual_mass_long_kg);
    r.residual_omega_vert_rad_s = std::sqrt(Kw / r.residual_mass_vert_kg);
  }

  // point-input static stiffnesses at G: the belt springs in series with the residual
  r.point_vertical_stiffness_N_per_m =
      1.0 / (1.0 / r.k_long_N_per_m + r.residual_compliance_vert_m_per_N);
  // rim locked: v_G = x_b + R theta_b, the windup spring seen at G is k_windup / R^2
  r.longitudinal_stiffness_N_per_m =
      1.0 / (1.0 / r.k_long_N_per_m + R * R / r.k_windup_N_m_per_rad +
             r.residual_compliance_long_m_per_N);

  // Ch. 5: the deflection at FNOMIN (Eq. 5.16a) and dFz/dd0 there by a central difference
  ContactOptions co;
  co.Omega_rad_s = O;
  co.n_modes = options.contact_modes;
  co.pressure = options.pressure;
  r.Fz_nominal_N = options.Fz_nominal_N > 0.0 ? options.Fz_nominal_N : kDefaultNominalLoad_N;
  const ContactSolution at =
      solved(solve_contact_load(p, co, r.Fz_nominal_N), "Fz", r.Fz_nominal_N, "N");
  r.d0_nominal_m = at.d0_m;
  const double h = kDeflectionStep * at.d0_m;
  const double up =
      solved(solve_contact_deflection(p, co, at.d0_m + h), "d0", at.d0_m + h, "m").Fz_N;
  const double dn =
      solved(solve_contact_deflection(p, co, at.d0_m - h), "d0", at.d0_m - h, "m").Fz_N;
  r.vertical_stiffness_N_per_m = (up - dn) / (2.0 * h);
  return r;
}

}  // namespace ringtire
