// Rolling contact with a flat road, Gong (1993) Chapter 5. See contact.h for the method and
// docs/contact.md for the derivation, the parameter choices and the convergence study.
#include <ringtire/contact.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>

#include "solver/ring_coefficients.h"
#include "solver/number_text.h"

namespace ringtire {
namespace {

constexpr double kPi = std::numbers::pi;
// Beyond a few hundred modes A'_n (~ n^-4) is below rounding relative to A'_1, and the 2N x 2N
// LU of each iterate would take seconds.
constexpr int kMaxModes = 500;
// Grid on the patch for the check of (5.14); q and kappa are smooth there, 400 points resolve
// any sign change of kappa far below the resolution at which it could matter.
constexpr int kTreadCheckPoints = 400;
// Reciprocal condition number below which (5.12) is treated as singular.
constexpr double kMinRcond = 1e-14;

// sin(k phi_r) - sin(k phi_f), cos(k phi_r) - cos(k phi_f) for k = -2N-1 .. 2N+1, and the
// shifted differences by the angle-addition formulas, so the O(N^2) closed forms need no trig.
class EdgeTrig {
 public:
  EdgeTrig(int kmax, double phi_f, double phi_r) : dS_(kmax + 1), dC_(kmax + 1) {
    for (int k = 0; k <= kmax; ++k) {
      dS_[k] = std::sin(k * phi_r) - std::sin(k * phi_f);
      dC_[k] = std::cos(k * phi_r) - std::cos(k * phi_f);
    }
  }
  [[nodiscard]] double dS(int k) const { return k >= 0 ? dS_[k] : -dS_[-k]; }
  [[nodiscard]] double dC(int k) const { return k >= 0 ? dC_[k] : dC_[-k]; }
  // sin(k phi_r + s) - sin(k phi_f + s), with cs = cos s, ss = sin s
  [[nodiscard]] double SS(int k, double cs, double ss) const { return dS(k) * cs + dC(k) * ss; }
  // cos(k phi_r + s) - cos(k phi_f + s)
  [[nodiscard]] double CC(int k, double cs, double ss) const { return dC(k) * cs - dS(k) * ss; }

 private:
  std::vector<double> dS_, dC_;
};

ContactSolution make_solution(const TireParams& p, const ContactOptions& o) {
  ContactSolution s;
  s.params = p;
  s.options = o;
  s.modal = concentrated_load_response(p, o);
  s.Rbar_m = p.R + p.tau;
  return s;
}

// Solves (5.12) at the given angles into s.coefficients and derives d0 (5.13), Fz, Fx (5.16).
bool solve_at(ContactSolution& s, double phi_f, double phi_r) {
  const ContactSystem sys = assemble_contact_system(s.modal, s.Rbar_m, s.params.k2, phi_f, phi_r);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(sys.matrix);
  const Eigen::VectorXd x = lu.solve(sys.rhs);
  const int N = s.modal.n_modes();
  if (!(lu.rcond() > kMinRcond) || !x.allFinite()) {
    s.status = ContactStatus::singular_system;
    s.message = "the contact system (5.12) is singular at phi_f = " + number_text(phi_f, 10) +
                " rad, phi_r = " + number_text(phi_r, 10) + " rad (reciprocal condition " +
                number_text(lu.rcond(), 10) + ")";
    return false;
  }
  s.coefficients.phi_f_rad = phi_f;
  s.coefficients.phi_r_rad = phi_r;
  s.coefficients.alpha_N_per_m.assign(x.data(), x.data() + N);
  s.coefficients.beta_N_per_m.assign(x.data() + N, x.data() + 2 * N);
  s.phi_f_rad = phi_f;
  s.phi_r_rad = phi_r;
  const double w_r = radial_displacement_m(s.modal, s.coefficients, phi_r);
  const double w_f = radial_displacement_m(s.modal, s.coefficients, phi_f);
  s.d0_m = s.Rbar_m * (1.0 - std::cos(phi_r)) - w_r;  // Eq. (5.13)
  s.Fz_N = s.params.R * s.coefficients.alpha_N_per_m[0];  // Eq. (5.16a): Fz = R alpha_1
  // Eq. (5.16b): Fx = -R beta_1 (+ 0.0 turns the -0 of a symmetric patch into 0)
  s.Fx_N = -s.params.R * s.coefficients.beta_N_per_m[0] + 0.0;
  s.contact_length_m = (s.Rbar_m + w_r) * std::sin(phi_r) - (s.Rbar_m + w_f) * std::sin(phi_f);
  return true;
}

// Residual of (5.15): the tread compression at the front edge, kappa(phi_f) =
// w(phi_f) - w(phi_r) + Rbar (cos phi_f - cos phi_r) [m] (zero at phi_r by (5.13)).
double front_residual(const ContactSolution& s) {
  return s.Rbar_m * (std::cos(s.phi_f_rad) - std::cos(s.phi_r_rad)) +
         radial_displacement_m(s.modal, s.coefficients, s.phi_f_rad) -
         radial_displacement_m(s.modal, s.coefficients, s.phi_r_rad);
}

// Finds phi_f for the given phi_r: initial guess (5.19), bracket by expanding steps, then false
// position with the Illinois modification (halving the weight of an end point retained twice,
// which keeps the superlinear rate where plain false position stalls at one end). `slope` carries
// d kappa(phi_f) / d phi_f [m/rad] from one call to the next (0: unknown), so that the bracketing
// step of the next phi_r iterate lands close to the root.
//
// kappa(phi_f) also changes sign across poles, where (5.12) is singular for that pair of angles
// (they appear for short patches when gamma_1 is large against phi_r, i.e. with strong damping at
// high speed), and it vanishes trivially as phi_f -> phi_r (an empty patch). So phi_f is kept
// negative (the patch of a freely rolling tire includes the point below the centre and shifts
// forwards), and a bracket on which the false-position residual grows instead of falling is taken
// as a pole: the search then continues beyond it in the same direction.
class FrontSearch {
 public:
  FrontSearch(ContactSolution& s, double phi_r)
      : s_(s),
        phi_r_(phi_r),
        // The tolerance scales with the geometric deflection at phi_r, Rbar (1 - cos phi_r), the
        // size of w and d0: for given angles the solution is linear in it, so the relative
        // accuracy is the same for a 10 micrometre and a 40 mm deflection.
        tol_m_(s.options.tolerance * s.Rbar_m * (1.0 - std::cos(phi_r))),
        lo_(-0.5 * kPi * (1.0 - 1e-9)),
        hi_(-1e-9 * phi_r) {}

  bool run(double& slope) {
    // Eq. (5.19): phi_f = -(phi_r + gamma_1)
    a_ = std::clamp(-(phi_r_ + s_.modal.gamma_rad(1)), lo_, hi_);
    if (!eval(a_, fa_)) return finish(false, fa_);
    if (std::abs(fa_) <= tol_m_) return finish(true, fa_);
    // kappa(phi_f) > 0: the tread is still compressed at the front edge, the patch must grow
    // (phi_f more negative); kappa < 0: it must shrink.
    dir_ = fa_ > 0.0 ? -1.0 : 1.0;
    // Overshoot the estimated root by 20 % so that the first step usually brackets it.
    double step = slope > 0.0 ? std::min(1.2 * std::abs(fa_) / slope, 0.2 * phi_r_) : 0.02 * phi_r_;
    while (evals_ < s_.options.max_iterations) {
      if (const auto done = bracket(step)) return *done;
      // the end of the bracket in the search direction
      const double far = dir_ > 0.0 ? std::max(a_, b_) : std::min(a_, b_);
      bool pole = false;
      if (const auto done = false_position(slope, pole)) return *done;
      if (!pole) break;
      // Continue from the far end of the pole's bracket, in the same direction.
      a_ = far;
      if (!eval(a_, fa_)) return finish(false, fa_);
      if (a_ == lo_ || a_ == hi_) {
        return fail("only a singular point of (5.12), no root of (5.15), found near phi_f = " +
                        number_text(a_, 10) + " rad",
                    fa_);
      }
      step = 0.02 * phi_r_;
    }
    return fail("false position for phi_f (5.15) did not converge", front_residual(s_));
  }

 private:
  static constexpr double kPoleGrowth = 10.0;  // residual growth over the bracket ends: a pole

  bool eval(double phi_f, double& r) {
    ++evals_;
    if (!solve_at(s_, phi_f, phi_r_)) return false;
    r = front_residual(s_);
    return true;
  }
  bool finish(bool ok, double r) {
    s_.front.iterations = evals_;
    s_.front.residual = r;
    s_.front_iterations_total += evals_;
    return ok;
  }
  bool fail(const std::string& what, double r) {
    s_.status = ContactStatus::front_not_converged;
    s_.message = what + " for phi_r = " + number_text(phi_r_, 10) + " rad after " +
                 std::to_string(evals_) + " evaluations (residual " + number_text(r, 10) +
                 " m, tolerance " + number_text(tol_m_, 10) + " m)";
    return finish(false, r);
  }

  /// Steps from a_ in the search direction, doubling the step, until the residual changes sign
  /// between a_ and b_ (nullopt). The search's result when it ends here: converged, a failed
  /// solve, or no sign change before the end of (-pi/2, 0).
  std::optional<bool> bracket(double step) {
    b_ = a_;
    fb_ = fa_;
    while (evals_ < s_.options.max_iterations) {
      b_ = std::clamp(a_ + dir_ * step, lo_, hi_);
      if (!eval(b_, fb_)) return finish(false, fb_);
      if (std::abs(fb_) <= tol_m_) return finish(true, fb_);
      if ((fa_ > 0.0) != (fb_ > 0.0)) return std::nullopt;
      if (b_ == lo_ || b_ == hi_) break;
      a_ = b_;
      fa_ = fb_;
      step *= 2.0;
    }
    return fail("no front contact angle satisfying (5.15) in (-pi/2, 0) rad (last phi_f = " +
                    number_text(b_, 10) + " rad)",
                fb_);
  }

  /// Illinois false position on the bracket [a_, b_]. The search's result when it converged or
  /// a solve failed; nullopt when the residual grew beyond the bracket ends (a pole of (5.12):
  /// `pole` set) or the evaluations ran out.
  std::optional<bool> false_position(double& slope, bool& pole) {
    const double bound = kPoleGrowth * std::max(std::abs(fa_), std::abs(fb_));
    int side = 0;  // which end was retained last: -1 a, +1 b
    while (evals_ < s_.options.max_iterations) {
      const double c = b_ - fb_ * (b_ - a_) / (fb_ - fa_);
      double fc = 0.0;
      if (!eval(c, fc)) return finish(false, fc);
      if (std::abs(fc) <= tol_m_) {
        if (fb_ != fa_) slope = std::abs((fb_ - fa_) / (b_ - a_));
        return finish(true, fc);
      }
      if (std::abs(fc) > bound || std::abs(b_ - a_) <= 1e-13 * phi_r_) {
        pole = true;
        return std::nullopt;
      }
      if ((fc > 0.0) == (fb_ > 0.0)) {
        b_ = c;
        fb_ = fc;
        if (side == -1) fa_ *= 0.5;
        side = -1;
      } else {
        a_ = c;
        fa_ = fc;
        if (side == 1) fb_ *= 0.5;
        side = 1;
      }
    }
    return std::nullopt;
  }

  ContactSolution& s_;
  const double phi_r_;
  const double tol_m_;
  const double lo_, hi_;  ///< the range of phi_f [rad]
  int evals_ = 0;
  double dir_ = 1.0;
  double a_ = 0.0, fa_ = 0.0, b_ = 0.0, fb_ = 0.0;  ///< bracket ends and residuals
};

bool solve_front(ContactSolution& s, double phi_r, double& slope) {
  return FrontSearch(s, phi_r).run(slope);
}

void check_tread(ContactSolution& s) {
  TreadCheck t;
  t.kappa_min_m = std::numeric_limits<double>::infinity();
  t.kappa_max_m = -std::numeric_limits<double>::infinity();
  // the edges are zero to the tolerance of the front iteration
  const double tol_m = 10.0 * s.options.tolerance * s.Rbar_m * (1.0 - std::cos(s.phi_r_rad));
  for (int k = 0; k <= kTreadCheckPoints; ++k) {
    const double phi = s.phi_f_rad + (s.phi_r_rad - s.phi_f_rad) * k / kTreadCheckPoints;
    const double kappa = tread_compression_m(s, phi);
    if (kappa < t.kappa_min_m) {
      t.kappa_min_m = kappa;
      t.phi_at_min_rad = phi;
    }
    if (kappa > t.kappa_max_m) {
      t.kappa_max_m = kappa;
      t.phi_at_max_rad = phi;
    }
  }
  // Eq. (5.14): 0 <= kappa < tau on [phi_f, phi_r]
  if (t.kappa_min_m < -tol_m) {
    t.ok = false;
    s.warnings.push_back("constraint (5.14) violated: the tread is in tension, kappa = " +
                         number_text(t.kappa_min_m, 10) +
                         " m at phi = " + number_text(t.phi_at_min_rad, 10) + " rad");
  }
  if (t.kappa_max_m >= s.params.tau) {
    t.ok = false;
    s.warnings.push_back(
        "constraint (5.14) violated: the tread compression kappa = " +
        number_text(t.kappa_max_m, 10) + " m at phi = " + number_text(t.phi_at_max_rad, 10) +
        " rad reaches the tread thickness tau = " + number_text(s.params.tau, 10) + " m");
  }
  s.tread = t;
}

// Secant iteration on phi_r for quantity(s) = goal, from two starting angles, safeguarded by a
// bracket: d0 and Fz vanish with the patch (phi_r -> 0) and grow with phi_r, so [0, pi/2) holds
// the root; a secant step that leaves the current bracket is replaced by a bisection (or, while
// no upper end is known, by doubling). Without the safeguard the secant can jump to angles where
// the front iteration meets a singularity of (5.12) instead of its root.
ContactSolution solve_rear(const TireParams& p, const ContactOptions& o, double goal,
                           double phi0, const char* what, const char* unit,
                           double (*quantity)(const ContactSolution&)) {
  ContactSolution s = make_solution(p, o);
  const double tol = o.tolerance * goal;
  const double hi_limit = 0.5 * kPi * (1.0 - 1e-9);
  int evals = 0;
  double slope = 0.0;
  double lo = 0.0, hi = hi_limit;  // quantity(lo) < goal; quantity(hi) > goal once hi_found
  bool hi_found = false;
  auto eval = [&](double phi_r, double& f) {
    ++evals;
    if (!solve_front(s, phi_r, slope)) return false;
    f = quantity(s) - goal;
    if (f < 0.0) {
      lo = std::max(lo, phi_r);
    } else {
      hi = std::min(hi, phi_r);
      hi_found = true;
    }
    return true;
  };
  auto done = [&](double f) {
    s.rear.iterations = evals;
    s.rear.residual = f;
    return s;
  };
  auto not_converged = [&](double f) {
    s.status = ContactStatus::rear_not_converged;
    s.message = std::string("secant iteration for phi_r did not converge to ") + what + " = " +
                number_text(goal, 10) + " " + unit + " in " + std::to_string(evals) +
                " evaluations (residual " + number_text(f, 10) + " " + unit + ", tolerance " +
                number_text(tol, 10) + " " + unit + ", phi_r in [" + number_text(lo, 10) + ", " +
                number_text(hi, 10) + "] rad)";
    return done(f);
  };
  double x0 = std::clamp(phi0, 1e-6, hi_limit);
  double f0 = 0.0;
  if (!eval(x0, f0)) return done(f0);
  if (std::abs(f0) <= tol) {
    check_tread(s);
    return done(f0);
  }
  // Second start: the quantity grows roughly as phi_r^2 (d0 ~ Rbar phi^2 / 2, and Fz nearly
  // proportional to d0), so scale phi0 by sqrt(goal / value), kept within a factor of two.
  const double ratio = std::clamp(goal / (f0 + goal), 0.25, 4.0);
  double x1 = std::clamp(x0 * std::sqrt(ratio), 1e-6, hi_limit);
  if (x1 == x0) x1 = 0.9 * x0;
  double f1 = 0.0;
  if (!eval(x1, f1)) return done(f1);
  while (std::abs(f1) > tol) {
    if (evals >= o.max_iterations || hi - lo <= 1e-15 * hi) return not_converged(f1);
    double x2 = f1 != f0 ? x1 - f1 * (x1 - x0) / (f1 - f0) : lo;  // Eq. (5.13)/(5.16a) secant
    if (!(x2 > lo && x2 < hi)) x2 = hi_found ? 0.5 * (lo + hi) : std::min(2.0 * x1, 0.5 * (x1 + hi));
    x0 = x1;
    f0 = f1;
    x1 = x2;
    // A failed front iteration at a trial phi_r (a singular point of (5.12) near its root) is
    // not the answer: retreat halfway towards the last good angle, a few times at most.
    for (int retreat = 0; !eval(x1, f1); ++retreat) {
      if (retreat == 3 || evals >= o.max_iterations) return done(f1);
      s.status = ContactStatus::converged;
      s.message.clear();
      x1 = 0.5 * (x0 + x1);
    }
  }
  check_tread(s);
  return done(f1);
}

double quantity_d0(const ContactSolution& s) { return s.d0_m; }
double quantity_Fz(const ContactSolution& s) { return s.Fz_N; }

void check_angles(double phi_f, double phi_r) {
  if (!std::isfinite(phi_r) || !(phi_r > 0.0) || !(phi_r < 0.5 * kPi)) {
    throw InputError("rear contact angle phi_r = " + number_text(phi_r, 10) +
                     " rad is out of range: allowed (0, pi/2) rad");
  }
  if (!std::isfinite(phi_f) || !(phi_f > -0.5 * kPi) || !(phi_f < phi_r)) {
    throw InputError("front contact angle phi_f = " + number_text(phi_f, 10) +
                     " rad is out of range: allowed (-pi/2, phi_r) rad with phi_r = " +
                     number_text(phi_r, 10) + " rad");
  }
}

}  // namespace

void ContactOptions::validate(const TireParams& p) const {
  p.validate();
  if (!std::isfinite(Omega_rad_s) || Omega_rad_s < 0.0) {
    throw InputError("rotating speed Omega = " + number_text(Omega_rad_s, 10) +
                     " rad/s is out of range: allowed [0, inf) rad/s");
  }
  if (n_modes < 2 || n_modes > kMaxModes) {
    throw InputError("number of modes N = " + std::to_string(n_modes) +
                     " is out of range: allowed [2, " + std::to_string(kMaxModes) + "]");
  }
  if (max_iterations < 2 || max_iterations > 10000) {
    throw InputError("max_iterations = " + std::to_string(max_iterations) +
                     " is out of range: allowed [2, 10000]");
  }
  if (!(tolerance >= 1e-15) || !(tolerance <= 1e-2)) {
    throw InputError("tolerance = " + number_text(tolerance, 10) +
                     " is out of range: allowed [1e-15, 0.01]");
  }
  if (!(p.k2 > 0.0)) {
    throw InputError("parameter 'k2' (tread stiffness) = " + number_text(p.k2, 10) +
                     " N/m^2 is out of range: allowed (0, 1e12] N/m^2");
  }
  if (!(p.kw + p.kv > 0.0)) {
    throw InputError("parameters 'kw' + 'kv' = 0 N/m^2: a ring with a fixed wheel needs a "
                     "foundation stiffness for the contact problem (k_1 = kw + kv = 0)");
  }
  for (int n = 1; n <= n_modes; ++n) {
    const InextensibleModal c = inextensible_modal(p, pressure, Frame::rotating, n, Omega_rad_s);
    if (!(c.k > 0.0)) {  // docs/errata.md, entry C2
      throw InputError("rotating speed Omega = " + number_text(Omega_rad_s, 10) +
                       " rad/s is too high for this tire: the rotating-frame stiffness k_" +
                       std::to_string(n) + " = " + number_text(c.k, 10) +
                       " N/m^2 is not positive, so the damping c_n = 2 lambda sqrt(m_n k_n) "
                       "(Section 4.3) is undefined");
    }
  }
}

double ModalResponse::A_abs_m2_per_N(int n) const {
  // Eq. (5.7) with mu = 0: A_n = -n/(pi |D_n|) = A'_n / n
  return n == 0 ? 0.0 : std::abs(A_prime_m2_per_N[n]) / n;
}

ModalResponse concentrated_load_response(const TireParams& p, const ContactOptions& options) {
  options.validate(p);
  const int N = options.n_modes;
  ModalResponse r;
  r.A_prime_m2_per_N.assign(N + 1, 0.0);
  r.phase_rad.assign(N + 1, 0.0);
  for (int n = 1; n <= N; ++n) {
    const InextensibleModal c =
        inextensible_modal(p, options.pressure, Frame::rotating, n, options.Omega_rad_s);
    const double w = n * options.Omega_rad_s;  // excitation frequency n Omega of mode n
    const double cn = 2.0 * p.lambda * std::sqrt(c.m * c.k);  // Section 4.3: c_n
    const double re = c.k - c.m * w * w - c.g * w;  // k_n - m_n (n Omega)^2 - g_n (n Omega)
    const double im = cn * w;                       // c_n (n Omega)
    // Eq. (5.9): A'_n = -n^2 / (pi sqrt(re^2 + im^2))
    r.A_prime_m2_per_N[n] = -static_cast<double>(n) * n / (kPi * std::hypot(re, im));
    // Eq. (5.7): n gamma_n = atan(c_n n Omega / (k_n - m_n (n Omega)^2 - g_n n Omega))
    r.phase_rad[n] = std::atan2(im, re);
  }
  return r;
}

ContactSystem assemble_contact_system(const ModalResponse& modal, double Rbar, double k2,
                                      double phi_f, double phi_r) {
  const int N = modal.n_modes();
  const EdgeTrig t(2 * N + 1, phi_f, phi_r);
  const double L2 = 0.5 * (phi_r - phi_f);  // (phi_r - phi_f) / 2
  ContactSystem s;
  s.matrix.resize(2 * N, 2 * N);
  s.rhs.resize(2 * N);
  for (int j = 1; j <= N; ++j) {
    const double Aj = modal.A_prime_m2_per_N[j];
    const double pj = modal.phase_rad[j];  // j gamma_j
    const double cp = std::cos(pj);
    const double sp = std::sin(pj);
    const double cr = std::cos(j * phi_r - pj);  // cos j(phi_r - gamma_j)
    const double sr = std::sin(j * phi_r - pj);  // sin j(phi_r - gamma_j)
    for (int i = 1; i <= N; ++i) {
      const double dSi = t.dS(i) / i;
      const double dCi = t.dC(i) / i;
      const int ip = i + j;
      double a = 0.0, b = 0.0, c = 0.0, d = 0.0;
      if (i != j) {
        const int im = i - j;
        // Eq. (5.12), a_ij (i != j)
        a = -cr * dSi + t.SS(im, cp, sp) / (2.0 * im) + t.SS(ip, cp, -sp) / (2.0 * ip);
        // Eq. (5.12), b_ij (i != j)
        b = -sr * dSi + t.CC(im, cp, sp) / (2.0 * im) - t.CC(ip, cp, -sp) / (2.0 * ip);
        // Eq. (5.12), c_ij (i != j)
        c = cr * dCi - t.CC(im, cp, sp) / (2.0 * im) - t.CC(ip, cp, -sp) / (2.0 * ip);
        // Eq. (5.12), d_ij (i != j)
        d = sr * dCi + t.SS(im, cp, sp) / (2.0 * im) - t.SS(ip, cp, -sp) / (2.0 * ip);
      } else {
        // Eq. (5.12), a_ii, b_ii, c_ii, d_ii (the -1/k2 is added below)
        a = -cr * dSi + cp * L2 + t.SS(ip, cp, -sp) / (2.0 * ip);
        b = -sr * dSi - sp * L2 - t.CC(ip, cp, -sp) / (2.0 * ip);
        c = cr * dCi + sp * L2 - t.CC(ip, cp, -sp) / (2.0 * ip);
        d = sr * dCi + cp * L2 - t.SS(ip, cp, -sp) / (2.0 * ip);
      }
      s.matrix(i - 1, j - 1) = Aj * a;
      s.matrix(i - 1, N + j - 1) = Aj * b;
      s.matrix(N + i - 1, j - 1) = Aj * c;
      s.matrix(N + i - 1, N + j - 1) = Aj * d;
    }
  }
  for (int i = 1; i <= N; ++i) {
    s.matrix(i - 1, i - 1) -= 1.0 / k2;          // Eq. (5.12): a_ii ... - 1/k2
    s.matrix(N + i - 1, N + i - 1) -= 1.0 / k2;  // Eq. (5.12): d_ii ... - 1/k2
    const double cr = std::cos(phi_r);
    if (i != 1) {
      // Eq. (5.12): e_i = -Rbar [-cos phi_r dS_i/i + dS_(i-1)/(2(i-1)) + dS_(i+1)/(2(i+1))]
      s.rhs(i - 1) = -Rbar * (-cr * t.dS(i) / i + t.dS(i - 1) / (2.0 * (i - 1)) +
                              t.dS(i + 1) / (2.0 * (i + 1)));
      // Eq. (5.12): f_i = Rbar [-cos phi_r dC_i/i + dC_(i-1)/(2(i-1)) + dC_(i+1)/(2(i+1))]
      s.rhs(N + i - 1) = Rbar * (-cr * t.dC(i) / i + t.dC(i - 1) / (2.0 * (i - 1)) +
                                 t.dC(i + 1) / (2.0 * (i + 1)));
    } else {
      // Eq. (5.12): e_1 = -Rbar [-cos phi_r dS_1 + (phi_r - phi_f)/2 + dS_2/4]
      s.rhs(0) = -Rbar * (-cr * t.dS(1) + L2 + t.dS(2) / 4.0);
      // Eq. (5.12): f_1 = Rbar [-cos phi_r dC_1 + dC_2/4]
      s.rhs(N) = Rbar * (-cr * t.dC(1) + t.dC(2) / 4.0);
    }
  }
  return s;
}

double radial_displacement_m(const ModalResponse& modal, const ContactCoefficients& c,
                             double phi) {
  const int N = modal.n_modes();
  double w = 0.0;
  for (int n = 1; n <= N; ++n) {
    const double arg = n * phi - modal.phase_rad[n];  // n (phi - gamma_n)
    // Eq. (5.10): w = sum A'_n [alpha_n cos n(phi - gamma_n) + beta_n sin n(phi - gamma_n)]
    w += modal.A_prime_m2_per_N[n] *
         (c.alpha_N_per_m[n - 1] * std::cos(arg) + c.beta_N_per_m[n - 1] * std::sin(arg));
  }
  return w;
}

double tangential_displacement_m(const ModalResponse& modal, const ContactCoefficients& c,
                                 double phi) {
  const int N = modal.n_modes();
  double v = 0.0;
  for (int n = 1; n <= N; ++n) {
    const double arg = n * phi - modal.phase_rad[n];
    // Eq. (5.7) with A_n = A'_n Q_w / n, integrated over the patch like (5.10):
    // v = sum A'_n / n [beta_n cos n(phi - gamma_n) - alpha_n sin n(phi - gamma_n)]
    v += modal.A_prime_m2_per_N[n] / n *
         (c.beta_N_per_m[n - 1] * std::cos(arg) - c.alpha_N_per_m[n - 1] * std::sin(arg));
  }
  return v;
}

const char* to_string(ContactStatus s) {
  switch (s) {
    case ContactStatus::converged: return "converged";
    case ContactStatus::front_not_converged: return "front_not_converged";
    case ContactStatus::rear_not_converged: return "rear_not_converged";
    case ContactStatus::singular_system: return "singular_system";
  }
  return "unknown";
}

ContactSolution solve_contact_angles(const TireParams& p, const ContactOptions& options,
                                     double phi_f, double phi_r) {
  check_angles(phi_f, phi_r);
  ContactSolution s = make_solution(p, options);
  if (solve_at(s, phi_f, phi_r)) check_tread(s);
  return s;
}

ContactSolution solve_contact_rear_angle(const TireParams& p, const ContactOptions& options,
                                         double phi_r) {
  check_angles(-phi_r, phi_r);
  ContactSolution s = make_solution(p, options);
  double slope = 0.0;
  if (solve_front(s, phi_r, slope)) check_tread(s);
  return s;
}

void validate_contact_input(const TireParams& p, const ContactOptions& options, bool by_load,
                            double value) {
  options.validate(p);
  if (by_load) {
    if (!std::isfinite(value) || !(value > 0.0) || value > kMaxContactLoad_N) {
      throw InputError("vertical load Fz = " + number_text(value, 10) +
                       " N is out of range: allowed (0, " + number_text(kMaxContactLoad_N, 10) +
                       "] N");
    }
    return;
  }
  const double Rbar = p.R + p.tau;
  if (!std::isfinite(value) || !(value > 0.0) || !(value < Rbar)) {
    throw InputError("tire deflection d0 = " + number_text(value, 10) +
                     " m is out of range: allowed (0, " + number_text(Rbar, 10) +
                     ") m, i.e. 0 < d0 < Rbar = R + tau = " + number_text(p.R, 10) + " m + " +
                     number_text(p.tau, 10) + " m");
  }
}

ContactSolution solve_contact_deflection(const TireParams& p, const ContactOptions& options,
                                         double d0) {
  validate_contact_input(p, options, /*by_load=*/false, d0);
  const double Rbar = p.R + p.tau;
  // Eq. (5.17): phi_r = atan(sqrt((2 Rbar - d0) d0) / (Rbar - d0))
  const double phi0 = std::atan2(std::sqrt((2.0 * Rbar - d0) * d0), Rbar - d0);
  return solve_rear(p, options, d0, phi0, "d0", "m", &quantity_d0);
}

ContactSolution solve_contact_load(const TireParams& p, const ContactOptions& options,
                                   double Fz) {
  validate_contact_input(p, options, /*by_load=*/true, Fz);
  const double Rbar = p.R + p.tau;
  // Eq. (5.18): phi_r = asin(Fz / (p0 b Rbar)); its argument exceeds 1 for most loads, so it is
  // clamped at 0.95 (also for p0 = 0), and the angle is kept above 0.02 rad, below which the
  // secant's first steps meet the singular short patches; see docs/errata.md, entry C1.
  const double arg = p.p0 > 0.0 ? Fz / (p.p0 * p.b * Rbar) : 1.0;
  const double phi0 = std::max(std::asin(std::min(arg, 0.95)), 0.02);
  return solve_rear(p, options, Fz, phi0, "Fz", "N", &quantity_Fz);
}

double tread_compression_m(const ContactSolution& s, double phi) {
  // Eq. (5.1): kappa = w + d0 - Rbar (1 - cos phi)
  return radial_displacement_m(s.modal, s.coefficients, phi) + s.d0_m -
         s.Rbar_m * (1.0 - std::cos(phi));
}

double contact_pressure_N_per_m(const ContactSolution& s, double phi) {
  if (phi < s.phi_f_rad || phi > s.phi_r_rad) return 0.0;
  return s.params.k2 * tread_compression_m(s, phi);  // Eq. (5.2): q = k2 kappa
}

namespace {
void check_profile_points(int n_points) {
  if (n_points < 2 || n_points > kMaxProfilePoints) {
    throw InputError("profile points = " + std::to_string(n_points) +
                     " is out of range: allowed [2, " + std::to_string(kMaxProfilePoints) + "]");
  }
}

/// q, w, v at n_points >= 2 angles on [phi_first, phi_last], both ends included.
ContactProfile sample_profile(const ContactSolution& s, double phi_first, double phi_last,
                              int n_points) {
  ContactProfile out;
  for (int k = 0; k < n_points; ++k) {
    const double phi = phi_first + (phi_last - phi_first) * k / (n_points - 1);
    out.phi_rad.push_back(phi);
    out.q_N_per_m.push_back(contact_pressure_N_per_m(s, phi));
    out.w_m.push_back(radial_displacement_m(s.modal, s.coefficients, phi));
    out.v_m.push_back(tangential_displacement_m(s.modal, s.coefficients, phi));
  }
  return out;
}
}  // namespace

ContactProfile contact_profile(const ContactSolution& s, double phi_first, double phi_last,
                               int n_points) {
  check_profile_points(n_points);
  return sample_profile(s, phi_first, phi_last, n_points);
}

ContactProfile contact_profile(const ContactSolution& s, int n_points) {
  check_profile_points(n_points);
  // [-pi, pi) : the last point pi is left out (it is -pi again)
  ContactProfile p = sample_profile(s, -kPi, kPi, n_points + 1);
  p.phi_rad.pop_back();
  p.q_N_per_m.pop_back();
  p.w_m.pop_back();
  p.v_m.pop_back();
  return p;
}

}  // namespace ringtire
