#include "solver/direct_report.h"

#include <cmath>
#include <limits>
#include <memory>

#include "solver/synthesis.h"
#include "solver/transfer.h"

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

FrfModel modal_model(const TireParams& p, double Omega, bool relative) {
  FrfOptions fo;
  fo.ring = RingType::extensible;
  fo.Omega_rad_s = Omega;
  fo.modes = 400;
  fo.damping = relative ? DampingModel::relative : DampingModel::thesis;
  return FrfModel(p, fo);
}

}  // namespace

std::vector<ConvergenceRow> direct_convergence_table(const TireParams& p_in, double Omega,
                                                     const std::vector<double>& omegas,
                                                     const std::vector<int>& grids,
                                                     const std::vector<std::string>& names) {
  TireParams p = p_in;
  p.lambda = 0.0;
  const FrfModel modal = modal_model(p, Omega, false);
  FrfWorkspace mws(modal);
  std::vector<std::unique_ptr<DirectWorkspace>> ws;
  for (int M : grids) {
    DirectOptions opt;
    opt.grid = M;
    opt.Omega_rad_s = Omega;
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
