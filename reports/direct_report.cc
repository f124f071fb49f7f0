#include "reports/direct_report.h"

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>

#include <Eigen/Dense>

#include "solver/ring_coefficients.h"
#include <ringtire/frf_functions.h>
#include <ringtire/synthesis.h>
#include <ringtire/transfer.h>

namespace ringtire {
namespace {

using cd = std::complex<double>;

/// Modal extensible-ring values of the named functions (H.., case functions by the generic
/// synthesis, which keeps the couplings of the rotating extensible ring).
std::vector<cd> modal_values(const FrfModel& model, FrfWorkspace& ws, double w,
                             const std::vector<std::string>& names) {
  TransferMatrix T;
  evaluate_transfer(model, ws, w, T);
  const CaseValues cv = case_functions_generic(T.T);
  std::vector<cd> out;
  out.reserve(names.size());
  for (const auto& n : names) {
    const FunctionInfo* f = find_function(n);
    if (f == nullptr || f->kind == FunctionKind::free_t || f->kind == FunctionKind::determinant) {
      throw InputError("function '" + n + "' is not a point-contact function (H.., Ha1 ... Hg3)");
    }
    out.push_back(f->kind == FunctionKind::free_h ? T.T(f->row, f->col)
                                                  : cv.get(static_cast<CaseFunction>(f->row)));
  }
  return out;
}

FrfModel modal_model(const TireParams& p, double Omega, bool damped) {
  FrfOptions fo;
  fo.ring = RingType::extensible;
  fo.Omega_rad_s = Omega;
  fo.modes = 400;
  // damped: the local model, the modal counterpart of the direct solver's dashpots in space
  fo.damping = damped ? DampingModel::local : DampingModel::thesis;
  return FrfModel(p, fo);
}

/// Gauss-Legendre nodes and weights on [a, b] (Newton on the Legendre recurrence).
void gauss_legendre(int q, double a, double b, std::vector<double>& x, std::vector<double>& w) {
  constexpr double kPi = 3.14159265358979323846;
  x.assign(static_cast<std::size_t>(q), 0.0);
  w.assign(static_cast<std::size_t>(q), 0.0);
  for (int i = 0; i < q; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (q + 0.5));
    double dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= q; ++k) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = q * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-15) break;
    }
    x[static_cast<std::size_t>(i)] = 0.5 * (a + b) + 0.5 * (b - a) * z;
    w[static_cast<std::size_t>(i)] = (b - a) / ((1.0 - z * z) * dp * dp);
  }
}

}  // namespace

double patch_static_fz_fourier(const TireParams& p, const ContactPatch& pt, int Q, int N) {
  pt.validate();
  if (Q < 2 || Q > 256 || N < 2 || N > 200000) {
    throw InputError("patch_static_fz_fourier: gauss_points = " + std::to_string(Q) +
                     " (allowed [2, 256]) or orders = " + std::to_string(N) +
                     " (allowed [2, 200000]) out of range");
  }
  std::vector<double> psi, wq;
  gauss_legendre(Q, pt.phi_f_rad, pt.phi_r_rad, psi, wq);
  const cd j{0.0, 1.0};
  const auto q = static_cast<std::size_t>(Q);
  // G[(a, ka), (b, kb)]: displacement ka (0 = w, 1 = v) at psi_a per unit point force kb at psi_b
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(2 * Q, 2 * Q);
  std::vector<cd> e(q), step(q);
  for (std::size_t a = 0; a < q; ++a) {
    e[a] = std::exp(-j * (N * psi[a]));
    step[a] = std::exp(j * psi[a]);
  }
  for (int n = -N; n <= N; ++n) {
    const ExtensibleStiffness k = extensible_stiffness(p, PressureTerm::follower, n, 0.0);
    Eigen::Matrix2cd K;
    K << k.k11, j * k.k12, -j * k.k12, k.k22;  // Eq. (3.3), w = sum w_n e^{j n phi}
    const Eigen::Matrix2cd F = K.inverse() / (2.0 * std::numbers::pi * p.R);
    for (std::size_t a = 0; a < q; ++a) {
      for (std::size_t b = 0; b < q; ++b) {
        const cd ee = e[a] * std::conj(e[b]);
        for (int ka = 0; ka < 2; ++ka) {
          for (int kb = 0; kb < 2; ++kb) {
            G(2 * static_cast<int>(a) + ka, 2 * static_cast<int>(b) + kb) += (F(ka, kb) * ee).real();
          }
        }
      }
    }
    for (std::size_t a = 0; a < q; ++a) e[a] *= step[a];
  }
  // (I + S G W) q = S r: S the tread stiffnesses, W the point-force weights R w_b
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(2 * Q, 2 * Q);
  Eigen::VectorXd rhs(2 * Q);
  const double ka = pt.k2, kv = pt.tangential_tied ? pt.kt : 0.0;
  for (int a = 0; a < Q; ++a) {
    for (int b = 0; b < 2 * Q; ++b) {
      const double wb = p.R * wq[static_cast<std::size_t>(b / 2)];
      A(2 * a, b) += ka * G(2 * a, b) * wb;
      A(2 * a + 1, b) += kv * G(2 * a + 1, b) * wb;
    }
    rhs(2 * a) = ka * std::cos(psi[static_cast<std::size_t>(a)]);
    rhs(2 * a + 1) = -kv * std::sin(psi[static_cast<std::size_t>(a)]);
  }
  const Eigen::VectorXd sol = A.partialPivLu().solve(rhs);
  // F_z = -(vertical tread force on the ring) = R int (cos psi q_w - sin psi q_v) dpsi
  double fz = 0.0;
  for (int a = 0; a < Q; ++a) {
    const double s = psi[static_cast<std::size_t>(a)];
    fz += p.R * wq[static_cast<std::size_t>(a)] * (std::cos(s) * sol(2 * a) - std::sin(s) * sol(2 * a + 1));
  }
  return fz;
}

std::vector<ConvergenceRow> direct_convergence_table(const TireParams& p_in, double Omega,
                                                     const std::vector<double>& omegas,
                                                     const std::vector<int>& grids,
                                                     const std::vector<std::string>& names,
                                                     bool damped) {
  TireParams p = p_in;
  if (!damped) p.lambda = 0.0;
  const FrfModel modal = modal_model(p, Omega, damped);
  FrfWorkspace mws(modal);
  std::vector<std::unique_ptr<DirectWorkspace>> ws;
  for (int M : grids) {
    DirectOptions opt;
    opt.grid = M;
    opt.Omega_rad_s = Omega;
    if (damped) opt.damping = relative_damping(p);
    ws.push_back(std::make_unique<DirectWorkspace>(std::make_shared<const DirectModel>(p, opt)));
  }
  std::vector<ConvergenceRow> rows;
  for (double w : omegas) {
    const std::vector<cd> ref = modal_values(modal, mws, w, names);
    std::vector<DirectPoint> pts;
    for (auto& s : ws) pts.push_back(evaluate_point_contact(*s, w));
    for (std::size_t i = 0; i < names.size(); ++i) {
      double prev = std::numeric_limits<double>::quiet_NaN();
      for (std::size_t g = 0; g < grids.size(); ++g) {
        const double e = std::abs(direct_function(pts[g], names[i]) - ref[i]) / std::abs(ref[i]);
        rows.push_back({names[i], w, grids[g], e, std::log2(prev / e)});
        prev = e;
      }
    }
  }
  return rows;
}

std::vector<OverlayPoint> direct_modal_overlay(const TireParams& p_in, double Omega,
                                               const std::vector<double>& omegas, int grid,
                                               const std::vector<std::string>& names,
                                               bool undamped) {
  TireParams p = p_in;
  if (undamped) p.lambda = 0.0;
  const FrfModel modal = modal_model(p, Omega, !undamped);
  FrfWorkspace mws(modal);
  DirectOptions opt;
  opt.Omega_rad_s = Omega;
  if (!undamped) opt.damping = relative_damping(p);
  opt.grid = grid / 2;
  DirectWorkspace coarse(std::make_shared<const DirectModel>(p, opt));
  opt.grid = grid;
  DirectWorkspace fine(std::make_shared<const DirectModel>(p, opt));
  std::vector<OverlayPoint> out;
  for (double w : omegas) {
    OverlayPoint op;
    op.omega_rad_s = w;
    op.modal = modal_values(modal, mws, w, names);
    const DirectPoint pt = richardson(evaluate_point_contact(coarse, w), evaluate_point_contact(fine, w));
    op.direct_ok = pt.free_status.ok() && pt.contact_status.ok() && pt.case2_status.ok();
    for (const auto& n : names) op.direct.push_back(direct_function(pt, n));
    out.push_back(std::move(op));
  }
  return out;
}

std::vector<PatchComparisonPoint> patch_vs_point(const TireParams& p, double Omega,
                                                 const std::vector<double>& omegas,
                                                 const ContactPatch& patch, int grid) {
  DirectOptions opt;
  opt.grid = grid;
  opt.Omega_rad_s = Omega;
  opt.damping = relative_damping(p);
  DirectWorkspace point(std::make_shared<const DirectModel>(p, opt));
  PatchWorkspace pw(std::make_shared<const DirectModel>(p, opt, patch));
  std::vector<PatchComparisonPoint> out;
  for (double w : omegas) {
    const DirectPoint pt = evaluate_point_contact(point, w);
    const PatchPoint pp = evaluate_patch(pw, w);
    out.push_back({w, pp.Z, pp.X, pp.Fz, pp.Fx, pt.Ha1, pt.Ha2, pt.Hb1, pt.Hb2,
                   pt.contact_status.ok() && pt.case2_status.ok() &&
                       pp.free_axle_status.ok() && pp.fixed_axle_status.ok()});
  }
  return out;
}

}  // namespace ringtire
