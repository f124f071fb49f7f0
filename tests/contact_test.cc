// Rolling contact with a flat road (Chapter 5): the concentrated-load response against a direct
// solution of the modal equations, the closed forms of (5.12) against quadrature, symmetries,
// the effect of speed and damping, the load-deflection relation, convergence in N, input checks.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <thread>
#include <vector>

#include <ringtire/contact.h>
#include "solver/ring_coefficients.h"

namespace ringtire {
namespace {

using ::testing::HasSubstr;
constexpr double kPi = std::numbers::pi;

std::string error_of(const auto& fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

ContactOptions options(double Omega_rad_s, int n_modes = 50) {
  ContactOptions o;
  o.Omega_rad_s = Omega_rad_s;
  o.n_modes = n_modes;
  return o;
}

TireParams bohm(double lambda) {
  TireParams p = preset("bohm");
  p.lambda = lambda;
  return p;
}

// Gauss-Legendre rule on [a, b] (Newton on P_n; exact for polynomials of degree 2n - 1).
struct Quadrature {
  std::vector<double> x, w;
};
Quadrature gauss_legendre(int n, double a, double b) {
  Quadrature q;
  for (int k = 0; k < n; ++k) {
    double t = std::cos(kPi * (k + 0.75) / (n + 0.5));
    double dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = t;
      for (int m = 2; m <= n; ++m) {
        const double p2 = ((2.0 * m - 1.0) * t * p1 - (m - 1.0) * p0) / m;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (t * p1 - p0) / (t * t - 1.0);
      const double dt = p1 / dp;
      t -= dt;
      if (std::abs(dt) < 1e-16) break;
    }
    q.x.push_back(0.5 * (a + b) + 0.5 * (b - a) * t);
    q.w.push_back((b - a) / ((1.0 - t * t) * dp * dp));
  }
  return q;
}

// ---- concentrated load, Eqs. (5.3)-(5.9) ----------------------------------------------------

// Independent reference: the steady response of (5.3) to the travelling load (5.5) with mu = 0,
// solved as a real 4x4 system for the cos/sin amplitudes of a_n and b_n in s = n (phi0 - Omega t).
// Returns the amplitude and phase of w at phi = phi0 per unit Q_w: w = W cos(n(phi0 - phi) + P).
std::pair<double, double> direct_mode_response(const TireParams& p, int n, double Omega) {
  const InextensibleModal c = inextensible_modal(p, PressureTerm::follower, Frame::rotating, n,
                                                 Omega);
  const double cn = 2.0 * p.lambda * std::sqrt(c.m * c.k);
  const double w = n * Omega;  // ds/dt = -w
  // a = a1 cos s + a2 sin s, b = b1 cos s + b2 sin s; d/dt cos s = w sin s, d/dt sin s = -w cos s
  // xi = -(n/pi) sin s, eta = (n/pi) cos s  (Eq. 5.5 with Q_v = 0, Q_w = 1)
  Eigen::Matrix4d A;
  Eigen::Vector4d f;
  const double K = c.k - c.m * w * w;
  // rows: a-equation cos, a-equation sin, b-equation cos, b-equation sin
  // m a'' + c a' + g b' + k a = xi ;  m b'' + c b' - g a' + k b = eta
  // unknowns (a1, a2, b1, b2); a' = a1 w sin s - a2 w cos s, a'' = -w^2 a, likewise for b
  A << K, -cn * w, 0.0, -c.g * w,  //
      cn * w, K, c.g * w, 0.0,     //
      0.0, c.g * w, K, -cn * w,    //
      -c.g * w, 0.0, cn * w, K;
  f << 0.0, -n / kPi, n / kPi, 0.0;
  const Eigen::Vector4d x = A.colPivHouseholderQr().solve(f);
  // v = a cos n theta + b sin n theta, w = -dv/dtheta; at the material point theta, evaluate
  // w = n (a sin n theta - b cos n theta) as a function of s and n theta = n phi - n Omega t:
  // with u = n (phi0 - phi) = s - n theta, sample two values of u to get amplitude and phase.
  auto w_of_u = [&](double u) {
    const double s = 0.3;  // any time instant: the steady response is stationary in space
    const double nth = s - u;
    const double a = x(0) * std::cos(s) + x(1) * std::sin(s);
    const double b = x(2) * std::cos(s) + x(3) * std::sin(s);
    return n * (a * std::sin(nth) - b * std::cos(nth));
  };
  const double c0 = w_of_u(0.0);           // W cos P
  const double s0 = -w_of_u(0.5 * kPi);    // W sin P
  return {std::hypot(c0, s0), std::atan2(s0, c0)};
}

TEST(ContactModalResponse, MatchesTheDirectSteadySolutionOfTheModalEquations) {
  // Both are closed-form solutions of the same 2x2 system in double precision.
  constexpr double kTolRel = 1e-11;
  for (double lambda : {0.0, 0.05, 0.15}) {
    for (double Omega : {0.0, 40.0, 150.0}) {
      const TireParams p = bohm(lambda);
      const ModalResponse r = concentrated_load_response(p, options(Omega, 30));
      for (int n = 1; n <= 30; ++n) {
        const auto [W, P] = direct_mode_response(p, n, Omega);
        // Eq. (5.9): w = A'_n cos(n (phi0 - phi) + n gamma_n), A'_n < 0
        EXPECT_NEAR(-r.A_prime_m2_per_N[n], W, kTolRel * W) << "n=" << n;
        const double P_ref = std::remainder(P + kPi, 2.0 * kPi);  // the sign of A'_n
        EXPECT_NEAR(std::remainder(r.phase_rad[n] - P_ref, 2.0 * kPi), 0.0, kTolRel * 10)
            << "n=" << n << " lambda=" << lambda << " Omega=" << Omega;
      }
    }
  }
}

TEST(ContactModalResponse, DenominatorIsTheNonRotatingStiffnessWithoutDamping) {
  // docs/errata (remarks): k_n - m_n (n Omega)^2 - g_n n Omega = k'_n, so at lambda = 0 the
  // amplitudes do not depend on the speed.
  constexpr double kTolRel = 1e-12;
  const TireParams p = bohm(0.0);
  const ModalResponse r = concentrated_load_response(p, options(120.0, 40));
  for (int n = 1; n <= 40; ++n) {
    const double kp = inextensible_modal(p, PressureTerm::follower, Frame::nonrotating, n, 0.0).k;
    EXPECT_NEAR(r.A_prime_m2_per_N[n], -n * n / (kPi * kp), kTolRel * n * n / (kPi * kp));
    EXPECT_DOUBLE_EQ(r.phase_rad[n], 0.0);
  }
}

TEST(ContactModalResponse, AmplitudesDecreaseQuicklyWithTheOrder) {
  // Fig. 5.3: |A_n| ~ n / k_n ~ n^-5 once bending dominates.
  const ModalResponse r = concentrated_load_response(bohm(0.05), options(100.0, 60));
  for (int n = 2; n <= 60; ++n) EXPECT_LT(r.A_abs_m2_per_N(n), r.A_abs_m2_per_N(n - 1));
  const double rate = std::log(r.A_abs_m2_per_N(30) / r.A_abs_m2_per_N(60)) / std::log(2.0);
  EXPECT_GT(rate, 4.5);  // tends to 5 (EI n^6 / R^4 dominates k_n)
}

// ---- the linear system (5.12) -----------------------------------------------------------------

// Reference assembly: (5.2) + (5.10) + (5.13) projected on cos i phi, sin i phi by quadrature.
ContactSystem quadrature_system(const ModalResponse& m, double Rbar, double k2, double phi_f,
                                double phi_r) {
  const int N = m.n_modes();
  const Quadrature q = gauss_legendre(4 * N + 40, phi_f, phi_r);
  ContactSystem s;
  s.matrix = Eigen::MatrixXd::Zero(2 * N, 2 * N);
  s.rhs = Eigen::VectorXd::Zero(2 * N);
  for (std::size_t k = 0; k < q.x.size(); ++k) {
    const double phi = q.x[k];
    for (int i = 1; i <= N; ++i) {
      const double ci = std::cos(i * phi) * q.w[k];
      const double si = std::sin(i * phi) * q.w[k];
      // kappa = w(phi) - w(phi_r) + Rbar (cos phi - cos phi_r); alpha_i / k2 = int kappa cos i phi
      const double g = std::cos(phi) - std::cos(phi_r);
      s.rhs(i - 1) -= Rbar * g * ci;
      s.rhs(N + i - 1) -= Rbar * g * si;
      for (int j = 1; j <= N; ++j) {
        const double pj = m.phase_rad[j];
        const double dc = std::cos(j * phi - pj) - std::cos(j * phi_r - pj);
        const double ds = std::sin(j * phi - pj) - std::sin(j * phi_r - pj);
        const double A = m.A_prime_m2_per_N[j];
        s.matrix(i - 1, j - 1) += A * dc * ci;
        s.matrix(i - 1, N + j - 1) += A * ds * ci;
        s.matrix(N + i - 1, j - 1) += A * dc * si;
        s.matrix(N + i - 1, N + j - 1) += A * ds * si;
      }
    }
  }
  for (int i = 0; i < 2 * N; ++i) s.matrix(i, i) -= 1.0 / k2;
  return s;
}

TEST(ContactSystem, PrintedClosedFormsEqualAssemblyByQuadrature) {
  // Gauss-Legendre with 4N + 40 points integrates the trigonometric integrands (frequencies up
  // to 2N over a patch below pi/2) to rounding; the sums have O(N) terms of size |A'_1|.
  constexpr double kTolRel = 1e-11;
  const TireParams p = bohm(0.1);
  const double Rbar = p.R + p.tau;
  for (double Omega : {0.0, 100.0}) {
    const ModalResponse m = concentrated_load_response(p, options(Omega, 25));
    for (auto [pf, pr] : {std::pair{-0.25, 0.24}, std::pair{-0.6, 0.1}, std::pair{-0.05, 0.7}}) {
      const ContactSystem a = assemble_contact_system(m, Rbar, p.k2, pf, pr);
      const ContactSystem b = quadrature_system(m, Rbar, p.k2, pf, pr);
      const double scale_m = b.matrix.cwiseAbs().maxCoeff();
      const double scale_r = b.rhs.cwiseAbs().maxCoeff();
      EXPECT_LT((a.matrix - b.matrix).cwiseAbs().maxCoeff(), kTolRel * scale_m)
          << "Omega=" << Omega << " phi_f=" << pf << " phi_r=" << pr;
      EXPECT_LT((a.rhs - b.rhs).cwiseAbs().maxCoeff(), kTolRel * scale_r);
    }
  }
}

TEST(ContactSolution, PressureCoefficientsAreTheFourierIntegralsOfThePressure) {
  // Eq. (5.11) closes the loop: alpha_i, beta_i solved from (5.12) equal the integrals of the
  // returned q = k2 kappa; kappa vanishes at both edges (5.13, 5.15).
  constexpr double kTolRel = 1e-9;  // the quadrature of q and the iteration tolerance 1e-10
  const TireParams p = bohm(0.1);
  const ContactSolution s = solve_contact_deflection(p, options(100.0, 30), 0.025);
  ASSERT_EQ(s.status, ContactStatus::converged) << s.message;
  const Quadrature q = gauss_legendre(200, s.phi_f_rad, s.phi_r_rad);
  const double scale = std::abs(s.coefficients.alpha_N_per_m[0]);
  for (int i = 1; i <= 30; ++i) {
    double a = 0.0, b = 0.0;
    for (std::size_t k = 0; k < q.x.size(); ++k) {
      const double qq = contact_pressure_N_per_m(s, q.x[k]);
      a += qq * std::cos(i * q.x[k]) * q.w[k];
      b += qq * std::sin(i * q.x[k]) * q.w[k];
    }
    EXPECT_NEAR(s.coefficients.alpha_N_per_m[i - 1], a, kTolRel * scale) << i;
    EXPECT_NEAR(s.coefficients.beta_N_per_m[i - 1], b, kTolRel * scale) << i;
  }
  const double kTolEdge = 10 * s.options.tolerance * s.Rbar_m * (1.0 - std::cos(s.phi_r_rad));
  EXPECT_NEAR(tread_compression_m(s, s.phi_f_rad), 0.0, kTolEdge);
  EXPECT_NEAR(tread_compression_m(s, s.phi_r_rad), 0.0, kTolEdge);
  EXPECT_NEAR(s.d0_m, 0.025, 0.025 * s.options.tolerance * 10);
  EXPECT_TRUE(s.tread.ok);
}

TEST(ContactSolution, PressureEqualsANystromSolutionOfTheContactIntegralEquation) {
  // A second formulation without Fourier moments or the closed forms: the integral equation
  // q(phi) = k2 [ int (G(phi, phi0) - G(phi_r, phi0)) q(phi0) dphi0 + Rbar (cos phi - cos phi_r) ]
  // (Eqs. 5.2, 5.9, 5.13) with G(phi, phi0) = sum_n A'_n cos n(phi0 - phi + gamma_n), collocated
  // at Gauss-Legendre nodes on the patch. Its kernel is a trigonometric polynomial, so the Nystrom
  // solution converges exponentially to the exact solution of the truncated model.
  constexpr double kTolRel = 1e-9;
  const TireParams p = bohm(0.1);
  const double phi_f = -0.27, phi_r = 0.24;
  const ContactSolution s = solve_contact_angles(p, options(150.0, 30), phi_f, phi_r);
  ASSERT_EQ(s.status, ContactStatus::converged) << s.message;
  const ModalResponse& m = s.modal;
  auto G = [&](double phi, double phi0) {
    double g = 0.0;
    for (int n = 1; n <= m.n_modes(); ++n) {
      g += m.A_prime_m2_per_N[n] * std::cos(n * (phi0 - phi) + m.phase_rad[n]);
    }
    return g;
  };
  const Quadrature q = gauss_legendre(160, phi_f, phi_r);
  const int M = static_cast<int>(q.x.size());
  Eigen::MatrixXd K(M, M);
  Eigen::VectorXd rhs(M);
  for (int k = 0; k < M; ++k) {
    rhs(k) = s.Rbar_m * (std::cos(q.x[k]) - std::cos(phi_r));
    for (int l = 0; l < M; ++l) {
      K(k, l) = (G(q.x[k], q.x[l]) - G(phi_r, q.x[l])) * q.w[l] - (k == l ? 1.0 / p.k2 : 0.0);
    }
  }
  const Eigen::VectorXd qn = -K.partialPivLu().solve(rhs);
  const double scale = qn.cwiseAbs().maxCoeff();
  for (int k = 0; k < M; k += 7) {
    EXPECT_NEAR(contact_pressure_N_per_m(s, q.x[k]), qn(k), kTolRel * scale) << q.x[k];
  }
}

// ---- symmetries and the effect of speed -------------------------------------------------------

void expect_symmetric(const ContactSolution& s) {
  constexpr double kTolAngle = 1e-12;  // the guess (5.19) is exact when gamma_1 = 0
  ASSERT_EQ(s.status, ContactStatus::converged) << s.message;
  EXPECT_NEAR(s.phi_f_rad, -s.phi_r_rad, kTolAngle);
  const double qmax = contact_pressure_N_per_m(s, 0.0);
  for (double t : {0.1, 0.3, 0.5, 0.7, 0.9}) {
    const double phi = t * s.phi_r_rad;
    EXPECT_NEAR(contact_pressure_N_per_m(s, phi), contact_pressure_N_per_m(s, -phi),
                1e-9 * qmax);
  }
  EXPECT_NEAR(s.Fx_N, 0.0, 1e-9 * s.Fz_N);
}

TEST(ContactSolution, IsSymmetricAtZeroSpeed) {
  expect_symmetric(solve_contact_deflection(bohm(0.15), options(0.0), 0.02));
}

TEST(ContactSolution, IsSymmetricAndSpeedIndependentWithoutDamping) {
  const ContactSolution moving = solve_contact_deflection(bohm(0.0), options(150.0), 0.02);
  expect_symmetric(moving);
  const ContactSolution still = solve_contact_deflection(bohm(0.0), options(0.0), 0.02);
  constexpr double kTolRel = 1e-9;  // k_n - m_n (n Omega)^2 - g_n n Omega = k'_n exactly
  EXPECT_NEAR(moving.phi_r_rad, still.phi_r_rad, kTolRel);
  EXPECT_NEAR(moving.Fz_N, still.Fz_N, kTolRel * still.Fz_N);
}

TEST(ContactSolution, SpeedWithDampingRaisesFrontPressureAndShiftsThePatchForward) {
  // Section 5.7.3 and Figs. 5.9/5.10.
  double shift_prev = 0.0;
  for (double Omega : {50.0, 100.0, 200.0}) {
    const ContactSolution s = solve_contact_deflection(bohm(0.1), options(Omega), 0.02);
    ASSERT_EQ(s.status, ContactStatus::converged) << s.message;
    const double shift = s.phi_f_rad + s.phi_r_rad;  // < 0: the patch moved forward
    EXPECT_LT(shift, shift_prev) << "Omega=" << Omega;
    shift_prev = shift;
    for (double t : {0.3, 0.5, 0.7}) {
      EXPECT_GT(contact_pressure_N_per_m(s, s.phi_f_rad * t),
                contact_pressure_N_per_m(s, s.phi_r_rad * t))
          << "Omega=" << Omega << " t=" << t;
    }
    EXPECT_GT(s.Fx_N, 0.0);  // -R beta_1 > 0: more pressure in front
  }
  // more damping, more shift
  const ContactSolution low = solve_contact_deflection(bohm(0.05), options(100.0), 0.02);
  const ContactSolution high = solve_contact_deflection(bohm(0.15), options(100.0), 0.02);
  EXPECT_LT(high.phi_f_rad + high.phi_r_rad, low.phi_f_rad + low.phi_r_rad);
  // the contact length changes little (Fig. 5.10)
  const ContactSolution still = solve_contact_deflection(bohm(0.15), options(0.0), 0.02);
  EXPECT_NEAR(high.phi_r_rad - high.phi_f_rad, still.phi_r_rad - still.phi_f_rad,
              0.02 * (still.phi_r_rad - still.phi_f_rad));
}

// ---- load and deflection ----------------------------------------------------------------------

TEST(ContactSolution, VerticalForceGrowsMonotonicallyAndNonlinearlyWithDeflection) {
  // Fig. 5.11: the secant stiffness Fz / d0 rises with d0 although the model is linear.
  double prev_F = 0.0, prev_k = 0.0;
  for (double d0 : {0.005, 0.01, 0.02, 0.03, 0.04}) {
    const ContactSolution s = solve_contact_deflection(bohm(0.1), options(100.0), d0);
    ASSERT_EQ(s.status, ContactStatus::converged) << s.message;
    EXPECT_GT(s.Fz_N, prev_F);
    EXPECT_GT(s.Fz_N / d0, prev_k);
    prev_F = s.Fz_N;
    prev_k = s.Fz_N / d0;
  }
  const double k_small = solve_contact_deflection(bohm(0.1), options(100.0), 0.005).Fz_N / 0.005;
  EXPECT_GT(prev_k / k_small, 1.3);  // clearly nonlinear over 5..40 mm
}

TEST(ContactSolution, ContactAnglesAreNearlyLinearInDeflection) {
  // Fig. 5.12. Measured against the geometric intersection angle acos(1 - d0/Rbar), which grows
  // as sqrt(d0): over d0 = 10..40 mm the contact angles deviate from their straight-line fit by
  // a few per cent of their range (measured 3.0 % and 3.2 %), clearly less than it does (5.0 %).
  constexpr double kCloserThanGeometry = 0.7;
  constexpr double kMaxDeviation = 0.04;
  const TireParams p = bohm(0.1);
  const double Rbar = p.R + p.tau;
  std::vector<double> d, fr, ff, geo;
  for (double d0 = 0.01; d0 <= 0.0401; d0 += 0.005) {
    const ContactSolution s = solve_contact_deflection(p, options(100.0), d0);
    d.push_back(d0);
    fr.push_back(s.phi_r_rad);
    ff.push_back(-s.phi_f_rad);
    geo.push_back(std::acos(1.0 - d0 / Rbar));
  }
  auto nonlinearity = [&](const std::vector<double>& y) {
    const double n = static_cast<double>(d.size());
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < d.size(); ++i) {
      sx += d[i];
      sy += y[i];
      sxx += d[i] * d[i];
      sxy += d[i] * y[i];
    }
    const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    const double icpt = (sy - slope * sx) / n;
    double dev = 0;
    for (std::size_t i = 0; i < d.size(); ++i) dev = std::max(dev, std::abs(y[i] - icpt - slope * d[i]));
    return dev / (y.back() - y.front());
  };
  EXPECT_LT(nonlinearity(fr), kCloserThanGeometry * nonlinearity(geo));
  EXPECT_LT(nonlinearity(ff), kCloserThanGeometry * nonlinearity(geo));
  EXPECT_LT(nonlinearity(fr), kMaxDeviation);
  EXPECT_LT(nonlinearity(ff), kMaxDeviation);
}

TEST(ContactSolution, GivenLoadAndGivenDeflectionPathsAgree) {
  constexpr double kTolRel = 1e-8;  // both iterations stop at a relative residual of 1e-10
  for (double Omega : {0.0, 100.0}) {
    const ContactSolution a = solve_contact_deflection(bohm(0.1), options(Omega), 0.03);
    ASSERT_EQ(a.status, ContactStatus::converged) << a.message;
    const ContactSolution b = solve_contact_load(bohm(0.1), options(Omega), a.Fz_N);
    ASSERT_EQ(b.status, ContactStatus::converged) << b.message;
    EXPECT_NEAR(b.d0_m, 0.03, kTolRel * 0.03);
    EXPECT_NEAR(b.phi_r_rad, a.phi_r_rad, kTolRel);
    EXPECT_NEAR(b.phi_f_rad, a.phi_f_rad, kTolRel);
    EXPECT_NEAR(b.Fx_N, a.Fx_N, kTolRel * a.Fz_N);
    EXPECT_GT(b.rear.iterations, 1);
  }
}

// ---- convergence in the number of modes (Section 5.6, Figs. 5.5/5.6) --------------------------

TEST(ContactSolution, DisplacementAndPressureConvergeAsAPowerOfTheNumberOfModes) {
  // At fixed contact angles, errors against N = 320. The truncation error falls like N^-4.5..-5
  // (A'_n ~ n^-4 times alpha_n ~ n^-1..-2); the pressure's relative error is several times the
  // displacement's (k2 magnifies the absolute error of w, Section 5.6).
  constexpr double kMinRate = 3.5;
  const TireParams p = bohm(0.05);
  // the angles of the d0 = 15 mm solution (N = 60); the reference is one solve at N = 320
  const ContactSolution at = solve_contact_deflection(p, options(100.0, 60), 0.015);
  ASSERT_EQ(at.status, ContactStatus::converged) << at.message;
  const ContactSolution ref =
      solve_contact_angles(p, options(100.0, 320), at.phi_f_rad, at.phi_r_rad);
  ASSERT_EQ(ref.status, ContactStatus::converged) << ref.message;
  double wmax = 0.0, qmax = 0.0;
  for (int k = 0; k < 720; ++k) {
    wmax = std::max(wmax, std::abs(radial_displacement_m(ref.modal, ref.coefficients,
                                                         -kPi + 2 * kPi * k / 720)));
  }
  for (int k = 0; k <= 200; ++k) {
    qmax = std::max(qmax, contact_pressure_N_per_m(
                              ref, ref.phi_f_rad + (ref.phi_r_rad - ref.phi_f_rad) * k / 200));
  }
  auto errors = [&](int N) {
    const ContactSolution s =
        solve_contact_angles(p, options(100.0, N), ref.phi_f_rad, ref.phi_r_rad);
    double ew = 0.0, eq = 0.0;
    for (int k = 0; k < 720; ++k) {
      const double phi = -kPi + 2 * kPi * k / 720;
      ew = std::max(ew, std::abs(radial_displacement_m(s.modal, s.coefficients, phi) -
                                 radial_displacement_m(ref.modal, ref.coefficients, phi)));
    }
    for (int k = 0; k <= 200; ++k) {
      const double phi = ref.phi_f_rad + (ref.phi_r_rad - ref.phi_f_rad) * k / 200;
      eq = std::max(eq, std::abs(contact_pressure_N_per_m(s, phi) -
                                 contact_pressure_N_per_m(ref, phi)));
    }
    return std::pair{ew / wmax, eq / qmax};
  };
  const auto [w40, q40] = errors(40);
  const auto [w80, q80] = errors(80);
  EXPECT_GT(std::log(w40 / w80) / std::log(2.0), kMinRate);
  EXPECT_GT(std::log(q40 / q80) / std::log(2.0), kMinRate);
  EXPECT_GT(q40, 2.0 * w40);
  EXPECT_LT(w80, 1e-4);
  EXPECT_LT(q80, 1e-3);
}

// ---- iteration reports, failures, threads -----------------------------------------------------

TEST(ContactSolution, NonConvergenceIsAStatusWithAMessage) {
  ContactOptions o = options(100.0);
  o.max_iterations = 2;
  const ContactSolution s = solve_contact_deflection(bohm(0.1), o, 0.02);
  EXPECT_NE(s.status, ContactStatus::converged);
  EXPECT_THAT(s.message, HasSubstr("2 evaluations"));
}

TEST(ContactSolution, ConcurrentCallsGiveIdenticalResults) {
  const ContactSolution serial = solve_contact_deflection(bohm(0.1), options(100.0, 30), 0.02);
  std::vector<ContactSolution> out(4);
  std::vector<std::thread> threads;
  for (auto& slot : out) {
    threads.emplace_back(
        [&slot] { slot = solve_contact_deflection(bohm(0.1), options(100.0, 30), 0.02); });
  }
  for (auto& t : threads) t.join();
  for (const auto& s : out) {
    EXPECT_EQ(s.phi_f_rad, serial.phi_f_rad);
    EXPECT_EQ(s.Fz_N, serial.Fz_N);
  }
}

TEST(ContactSolution, TreadCompressionBeyondTheTreadThicknessIsAWarningNotAFailure) {
  // Eq. (5.14): kappa < tau. With tau = 0.4 mm the 0.54 mm compression at d0 = 20 mm violates it.
  TireParams p = bohm(0.05);
  p.tau = 0.0004;
  const ContactSolution s = solve_contact_deflection(p, options(0.0), 0.02);
  EXPECT_EQ(s.status, ContactStatus::converged);
  EXPECT_FALSE(s.tread.ok);
  EXPECT_GT(s.tread.kappa_max_m, p.tau);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_THAT(s.warnings[0], HasSubstr("(5.14)"));
  EXPECT_THAT(s.warnings[0], HasSubstr("tau = 0.0004 m"));
}

TEST(ContactSolution, ArbitraryAnglesThatViolateTheEdgeConditionPutTheTreadInTension) {
  // Both angles given, (5.15) not enforced: a patch much longer at the front than the solution
  // forces kappa < 0 near the front edge, which (5.14) flags.
  const ContactSolution s = solve_contact_angles(bohm(0.05), options(0.0), -0.45, 0.25);
  EXPECT_FALSE(s.tread.ok);
  EXPECT_LT(s.tread.kappa_min_m, 0.0);
  EXPECT_LT(s.tread.phi_at_min_rad, 0.0);
}

// ---- input checks -----------------------------------------------------------------------------

TEST(ContactInput, DeflectionOutsideZeroToRbarIsRejectedWithUnitAndRange) {
  const TireParams p = bohm(0.05);
  for (double bad : {0.0, -0.01, p.R + p.tau, 0.5, std::nan("")}) {
    const std::string msg = error_of([&] { solve_contact_deflection(p, options(0.0), bad); });
    EXPECT_THAT(msg, HasSubstr("d0"));
    EXPECT_THAT(msg, HasSubstr(" m "));
    EXPECT_THAT(msg, HasSubstr("allowed (0, 0.283) m"));
  }
}

TEST(ContactInput, NonPositiveTreadStiffnessIsRejected) {
  TireParams p = bohm(0.05);
  for (double bad : {0.0, -1e7}) {
    p.k2 = bad;
    const std::string msg = error_of([&] { solve_contact_deflection(p, options(0.0), 0.02); });
    EXPECT_THAT(msg, HasSubstr("'k2'"));
    EXPECT_THAT(msg, HasSubstr("N/m^2"));
  }
}

TEST(ContactInput, BadLoadModesSpeedAndAnglesAreRejected) {
  const TireParams p = bohm(0.05);
  EXPECT_THAT(error_of([&] { solve_contact_load(p, options(0.0), -5.0); }),
              HasSubstr("Fz = -5 N is out of range"));
  EXPECT_THAT(error_of([&] { solve_contact_deflection(p, options(0.0, 1), 0.02); }),
              HasSubstr("number of modes N = 1"));
  EXPECT_THAT(error_of([&] { solve_contact_deflection(p, options(-3.0), 0.02); }),
              HasSubstr("Omega = -3 rad/s"));
  // k_1 = kw + kv - 2 rhoA Omega^2 < 0 above sqrt(8.93e5 / 3.18) = 530 rad/s
  EXPECT_THAT(error_of([&] { solve_contact_deflection(p, options(600.0), 0.02); }),
              HasSubstr("k_1"));
  EXPECT_THAT(error_of([&] { solve_contact_angles(p, options(0.0), 0.1, 0.05); }),
              HasSubstr("phi_f"));
}

// ---- the Fig. 5.8 preset ----------------------------------------------------------------------

TEST(ContactFig58Preset, HasTheCaptionValues) {
  const TireParams p = preset("fig-5-8");
  EXPECT_DOUBLE_EQ(p.R, 0.3);
  EXPECT_DOUBLE_EQ(p.b, 0.14);
  EXPECT_DOUBLE_EQ(p.tau, 0.014);
  EXPECT_DOUBLE_EQ(p.kv, 0.0);
  EXPECT_NO_THROW(p.validate());
}

double central_dip(const TireParams& p, double d0) {
  const ContactSolution s = solve_contact_deflection(p, options(0.0, 60), d0);
  EXPECT_EQ(s.status, ContactStatus::converged) << s.message;
  double qmax = 0.0;
  for (int k = 0; k <= 200; ++k) {
    qmax = std::max(qmax, contact_pressure_N_per_m(s, s.phi_r_rad * k / 200.0));
  }
  return (qmax - contact_pressure_N_per_m(s, 0.0)) / qmax;
}

TEST(ContactFig58Preset, ShowsACentralDipAtLargeDeflectionThatDeepensAsPressureFalls) {
  // Fig. 5.8: concave at d0 = 0.04 m, deeper for lower p0 (kw = 4 p0); convex at 0.02 m.
  double prev = 1.0;
  for (double p0 : {1.5e5, 2e5, 2.5e5}) {
    TireParams p = preset("fig-5-8");
    p.p0 = p0;
    p.kw = 4.0 * p0;
    const double dip = central_dip(p, 0.04);
    EXPECT_GT(dip, 0.02) << "p0=" << p0;
    EXPECT_LT(dip, prev) << "p0=" << p0;
    prev = dip;
    EXPECT_EQ(central_dip(p, 0.02), 0.0) << "p0=" << p0;
  }
}

}  // namespace
}  // namespace ringtire
