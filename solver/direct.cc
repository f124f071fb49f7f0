#include <ringtire/direct.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <Eigen/SparseCore>

#include <ringtire/contact.h>
#include <ringtire/transfer.h>
#include "solver/number_text.h"

namespace ringtire {
namespace {

using cd = std::complex<double>;
using SpR = Eigen::SparseMatrix<double>;
using Trip = Eigen::Triplet<cd>;
constexpr cd kJ{0.0, 1.0};
constexpr double kPi = std::numbers::pi;

/// Periodic central-difference matrix from a stencil c[k], k = -r..r (offset r), scaled by 1/h^d.
SpR circulant(int M, const std::vector<double>& c, double scale) {
  const int r = static_cast<int>(c.size() / 2);
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(M) * c.size());
  for (int i = 0; i < M; ++i) {
    for (int k = -r; k <= r; ++k) {
      const double a = c[static_cast<std::size_t>(k + r)];
      if (a != 0.0) t.emplace_back(i, ((i + k) % M + M) % M, a * scale);
    }
  }
  SpR D(M, M);
  D.setFromTriplets(t.begin(), t.end());
  return D;
}

/// First and second derivative matrices of the given order on the periodic grid of step h, each
/// rescaled by 1 + O(h^order) so that it is exact on the first harmonic: D1 cos = -sin,
/// D2 cos = -cos. The rigid-body translation of ring and wheel (w = x cos phi, v = -x sin phi) is
/// then an exact null vector of the discrete static operator, as of the continuous one, and the
/// n = 0, 1 blocks (which carry all wheel couplings) are reproduced without discretization error.
std::pair<SpR, SpR> derivative_matrices(int M, int order, double h) {
  std::vector<double> c1, c2;
  if (order == 2) {
    c1 = {-0.5, 0.0, 0.5};  // (f_{i+1} - f_{i-1}) / 2h
    c2 = {1.0, -2.0, 1.0};  // (f_{i+1} - 2 f_i + f_{i-1}) / h^2
  } else {
    c1 = {1.0 / 12, -8.0 / 12, 0.0, 8.0 / 12, -1.0 / 12};  // (-f2 + 8 f1 - 8 f-1 + f-2) / 12h
    c2 = {-1.0 / 12, 16.0 / 12, -30.0 / 12, 16.0 / 12, -1.0 / 12};  // (-f2 + 16 f1 - 30 f0 ...) / 12h^2
  }
  // symbols at n = 1: D1 e^{j phi} = j s1 e^{j phi}, D2 e^{j phi} = -s2 e^{j phi}
  double s1 = 0.0, s2 = 0.0;
  const int r = static_cast<int>(c1.size() / 2);
  for (int k = -r; k <= r; ++k) {
    s1 += c1[static_cast<std::size_t>(k + r)] * std::sin(k * h) / h;
    s2 -= c2[static_cast<std::size_t>(k + r)] * std::cos(k * h) / (h * h);
  }
  return {circulant(M, c1, 1.0 / (h * s1)), circulant(M, c2, 1.0 / (h * h * s2))};
}

/// Adds alpha * B (M x M) to the triplets, B's rows/columns mapped to DOFs rmap(i), cmap(j).
template <class RowMap, class ColMap>
void add_block(std::vector<Trip>& t, const SpR& B, cd alpha, RowMap rmap, ColMap cmap) {
  if (alpha == cd{0.0}) return;
  for (int k = 0; k < B.outerSize(); ++k) {
    for (SpR::InnerIterator it(B, k); it; ++it) {
      t.emplace_back(rmap(static_cast<int>(it.row())), cmap(static_cast<int>(it.col())),
                     alpha * it.value());
    }
  }
}

/// The 2x2 block operator [[Bww, Bwv], [Bvw, Bvv]] of ring terms (M x M each).
struct RingBlock {
  SpR ww, wv, vw, vv;
};

void add_ring(std::vector<Trip>& t, const DirectDofs& d, const RingBlock& B, cd alpha) {
  auto W = [&](int i) { return d.w(i); };
  auto V = [&](int i) { return d.v(i); };
  add_block(t, B.ww, alpha, W, W);
  add_block(t, B.wv, alpha, W, V);
  add_block(t, B.vw, alpha, V, W);
  add_block(t, B.vv, alpha, V, V);
}

RingBlock times(const SpR& D, const RingBlock& B) {
  return {SpR(D * B.ww), SpR(D * B.wv), SpR(D * B.vw), SpR(D * B.vv)};
}

Eigen::SparseMatrix<cd> from_triplets(int n, const std::vector<Trip>& t) {
  Eigen::SparseMatrix<cd> A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

}  // namespace

// ---- options ------------------------------------------------------------------------------------

DirectDamping relative_damping(const TireParams& p) {
  // the dashpots of the modal local model, one definition for both solvers
  const LocalDampers l = local_dampers(p);
  DirectDamping d;
  d.c_w = l.c_w;
  d.c_v = l.c_v;
  d.beta = 0.0;
  return d;
}

namespace {
void check_grid(int grid) {
  if (grid < kDirectGridMin || grid > kDirectGridMax) {
    throw InputError("option 'grid' (number of grid points M) = " + std::to_string(grid) +
                     " is out of range: allowed [" + std::to_string(kDirectGridMin) + ", " +
                     std::to_string(kDirectGridMax) + "]");
  }
}
}  // namespace

void DirectOptions::validate() const {
  check_grid(grid);
  if (order != 2 && order != 4) {
    throw InputError("option 'order' (finite-difference order) = " + std::to_string(order) +
                     " is invalid: allowed 2 or 4");
  }
  check_Omega(Omega_rad_s);
  const auto check_damping = [](const char* key, double v, const char* unit) {
    if (!std::isfinite(v) || v < 0.0) {
      throw InputError(std::string("damping '") + key + "' = " + number_text(v) + " " + unit +
                       " is out of range: allowed [0, inf) " + unit);
    }
  };
  check_damping("c_w", damping.c_w, "N s/m^2");
  check_damping("c_v", damping.c_v, "N s/m^2");
  check_damping("beta", damping.beta, "s");
  if (!(singular_rcond >= 0.0 && singular_rcond < 1.0)) {
    throw InputError("option 'singular_rcond' = " + number_text(singular_rcond) +
                     " is out of range: allowed [0, 1)");
  }
}

void ContactPatch::validate() const {
  if (!std::isfinite(phi_f_rad) || !std::isfinite(phi_r_rad) || phi_f_rad > 0.0 ||
      phi_r_rad < 0.0 || phi_r_rad - phi_f_rad <= 0.0 || phi_r_rad - phi_f_rad > kPi) {
    throw InputError("option 'contact-patch' = " + number_text(phi_f_rad * 180.0 / kPi) + "," +
                     number_text(phi_r_rad * 180.0 / kPi) +
                     " deg is invalid: need PHI_F <= 0 <= PHI_R, PHI_F < PHI_R and a patch of at "
                     "most 180 deg");
  }
  if (!(k2 > 0.0) || !std::isfinite(k2)) {
    throw InputError("patch 'k2' (tread stiffness) = " + number_text(k2) +
                     " N/m^2 is out of range: allowed (0, inf) N/m^2");
  }
  if (tangential_tied && (!(kt > 0.0) || !std::isfinite(kt))) {
    throw InputError("patch 'kt' (tangential tread stiffness) = " + number_text(kt) +
                     " N/m^2 is out of range: allowed (0, inf) N/m^2");
  }
}

std::vector<PatchShare> patch_shares(const ContactPatch& patch, int grid, double R_m) {
  check_grid(grid);
  const double h = 2.0 * kPi / grid;
  std::vector<PatchShare> shares;
  for (int i = 0; i < grid; ++i) {
    double psi = i * h;  // angle from the patch centre (point 0)
    if (psi > kPi) psi -= 2.0 * kPi;
    const double lo = std::max(psi - 0.5 * h, patch.phi_f_rad);
    const double hi = std::min(psi + 0.5 * h, patch.phi_r_rad);
    if (hi > lo) shares.push_back({i, psi, R_m * (hi - lo)});
  }
  return shares;
}

namespace {
/// The patch of a converged rolling-contact solution: its edges, the tread k2 = kt = p.k2, tied.
ContactPatch patch_of(const TireParams& p, const ContactSolution& s) {
  ContactPatch patch;
  patch.phi_f_rad = s.phi_f_rad;
  patch.phi_r_rad = s.phi_r_rad;
  patch.k2 = p.k2;
  patch.kt = p.k2;
  patch.tangential_tied = true;
  return patch;
}
}  // namespace

ContactPatch contact_patch_from_deflection(const TireParams& p, double Omega_rad_s, double d0_m) {
  ContactOptions co;
  co.Omega_rad_s = Omega_rad_s;
  const ContactSolution s = solve_contact_deflection(p, co, d0_m);
  if (s.status != ContactStatus::converged) {
    throw InputError("option 'deflection' = " + number_text(d0_m) +
                     " m: the contact solution for the patch did not converge (" + s.message + ")");
  }
  return patch_of(p, s);
}

ContactPatch contact_patch_from_load(const TireParams& p, double Omega_rad_s, double Fz_N) {
  ContactOptions co;
  co.Omega_rad_s = Omega_rad_s;
  validate_contact_input(p, co, true, Fz_N);
  const ContactSolution s = solve_contact_load(p, co, Fz_N);  // Eqs. (5.12)-(5.18)
  if (s.status != ContactStatus::converged) {
    throw InputError("load = " + number_text(Fz_N) +
                     " N: the contact solution for the patch did not converge (" + s.message + ")");
  }
  return patch_of(p, s);
}

// ---- model assembly
// --------------------------------------------------------------------------------

namespace {

/// The sidewall's springs kw, kv and dampers c_w, c_v between ring and wheel, Eqs. (2.15),
/// (2.23): R h B^T (k + c D) B, added to the coefficients of omega^0 (t0) and omega^1 (t1).
template <class Phi>
void add_sidewall(std::vector<Trip>& t0, std::vector<Trip>& t1, const DirectDofs& dofs,
                  const TireParams& p, const DirectDamping& damping, const SpR& D1, double R,
                  double Rh, double Om, Phi phi) {
  // Sidewall: relative deformation B u = (w~_i, v~_i), Eq. (2.15):
  //   w~ = w - x cos phi - z sin phi,  v~ = v + x sin phi - z cos phi - R theta_r;
  // springs kw, kv and dampers c_w, c_v (rate D) in parallel; the foundation's virtual work gives
  // the ring terms of (2.23a,b) and the integrals of (2.23c-e): R h B^T (k + c D) B.
  const int M = dofs.M;
  const int N = dofs.size();
  std::vector<Eigen::Triplet<double>> tb;
  for (int i = 0; i < M; ++i) {
    const double c = std::cos(phi(i)), sn = std::sin(phi(i));
    tb.emplace_back(2 * i, dofs.w(i), 1.0);
    tb.emplace_back(2 * i, dofs.x(), -c);
    tb.emplace_back(2 * i, dofs.z(), -sn);
    tb.emplace_back(2 * i + 1, dofs.v(i), 1.0);
    tb.emplace_back(2 * i + 1, dofs.x(), sn);
    tb.emplace_back(2 * i + 1, dofs.z(), -c);
    tb.emplace_back(2 * i + 1, dofs.theta(), -R);
  }
  SpR B(2 * M, N);
  B.setFromTriplets(tb.begin(), tb.end());
  std::vector<Eigen::Triplet<double>> tk, tc, td;
  for (int i = 0; i < M; ++i) {
    tk.emplace_back(2 * i, 2 * i, p.kw);
    tk.emplace_back(2 * i + 1, 2 * i + 1, p.kv);
    tc.emplace_back(2 * i, 2 * i, damping.c_w);
    tc.emplace_back(2 * i + 1, 2 * i + 1, damping.c_v);
  }
  for (int k = 0; k < D1.outerSize(); ++k) {
    for (SpR::InnerIterator it(D1, k); it; ++it) {
      const int r = static_cast<int>(it.row()), c = static_cast<int>(it.col());
      td.emplace_back(2 * r, 2 * c, it.value());
      td.emplace_back(2 * r + 1, 2 * c + 1, it.value());
    }
  }
  SpR Kd(2 * M, 2 * M), Cd(2 * M, 2 * M), D1b(2 * M, 2 * M);
  Kd.setFromTriplets(tk.begin(), tk.end());
  Cd.setFromTriplets(tc.begin(), tc.end());
  D1b.setFromTriplets(td.begin(), td.end());
  const SpR Bt = B.transpose();
  const SpR S_k = Bt * Kd * B;
  const auto add_full = [](std::vector<Trip>& t, const SpR& S, cd alpha) {
    for (int k = 0; k < S.outerSize(); ++k) {
      for (SpR::InnerIterator it(S, k); it; ++it) {
        t.emplace_back(static_cast<int>(it.row()), static_cast<int>(it.col()), alpha * it.value());
      }
    }
  };
  add_full(t0, S_k, Rh);
  if (damping.c_w > 0.0 || damping.c_v > 0.0) {
    const SpR S_c = Bt * Cd * B;
    const SpR S_cd = Bt * Cd * D1b * B;
    add_full(t1, S_c, kJ * Rh);
    add_full(t0, S_cd, Rh * Om);
  }
}

/// The finite patch: tread springs k2 (and kt) on the nodes' shares of the patch (Eq. 5.2),
/// added to t0; returns the road load per unit road displacement W.
std::vector<cd> add_patch(std::vector<Trip>& t0, const DirectDofs& dofs, const ContactPatch& patch,
                          double R) {
  std::vector<cd> road_load(static_cast<std::size_t>(dofs.size()), cd{0.0});
  for (const PatchShare& s : patch_shares(patch, dofs.M, R)) {
    const double L = s.length_m;
    // radial tread force on the ring: -k2 (w - W cos psi)
    t0.emplace_back(dofs.w(s.node), dofs.w(s.node), patch.k2 * L);
    road_load[static_cast<std::size_t>(dofs.w(s.node))] = patch.k2 * L * std::cos(s.psi_rad);
    if (patch.tangential_tied) {
      // tangential tread force: -kt (v - v_road), v_road = -W sin psi
      t0.emplace_back(dofs.v(s.node), dofs.v(s.node), patch.kt * L);
      road_load[static_cast<std::size_t>(dofs.v(s.node))] = -patch.kt * L * std::sin(s.psi_rad);
    }
  }
  return road_load;
}

/// One CSC pattern (col_ptr, row_idx) for all coefficient matrices, and each one's values on it.
void assemble(int N, std::initializer_list<const std::vector<Trip>*> terms,
              std::vector<int>& col_ptr, std::vector<int>& row_idx,
              std::initializer_list<std::vector<cd>*> values) {
  std::vector<Trip> all;
  for (const auto* t : terms) {
    for (const auto& x : *t) all.emplace_back(x.row(), x.col(), cd{1.0});
  }
  const Eigen::SparseMatrix<cd> pattern = from_triplets(N, all);
  col_ptr.assign(pattern.outerIndexPtr(), pattern.outerIndexPtr() + N + 1);
  row_idx.assign(pattern.innerIndexPtr(), pattern.innerIndexPtr() + pattern.nonZeros());
  const auto scatter = [&](const std::vector<Trip>& t, std::vector<cd>& vals) {
    vals.assign(row_idx.size(), cd{0.0});
    const Eigen::SparseMatrix<cd> A = from_triplets(N, t);
    for (int c = 0; c < N; ++c) {
      for (Eigen::SparseMatrix<cd>::InnerIterator it(A, c); it; ++it) {
        const auto first = row_idx.begin() + col_ptr[static_cast<std::size_t>(c)];
        const auto last = row_idx.begin() + col_ptr[static_cast<std::size_t>(c) + 1];
        const auto pos = std::lower_bound(first, last, static_cast<int>(it.row()));
        vals[static_cast<std::size_t>(pos - row_idx.begin())] += it.value();
      }
    }
  };
  for (std::size_t k = 0; k < terms.size(); ++k) scatter(*terms.begin()[k], *values.begin()[k]);
}

}  // namespace

// ---- model ----------------------------------------------------------------------------------------

double DirectModel::h_rad() const { return 2.0 * kPi / opt_.grid; }
double DirectModel::phi_rad(int i) const { return -0.5 * kPi + i * h_rad(); }

DirectModel::DirectModel(const TireParams& p, const DirectOptions& opt,
                         std::optional<ContactPatch> patch)
    : p_(p), opt_(opt), patch_(std::move(patch)) {
  p_.validate();
  opt_.validate();
  if (patch_) patch_->validate();
  const int M = opt_.grid;
  dofs_.M = M;
  const int N = dofs_.size();
  const double h = h_rad();
  const double R = p_.R;
  const double Rh = R * h;  // weight of a node: ring rows are nodal forces, integrals sum R h
  const double Om = opt_.Omega_rad_s;

  const auto [D1, D2] = derivative_matrices(M, opt_.order, h);
  const SpR D3 = D1 * D2;  // d^3/dphi^3
  const SpR D4 = D2 * D2;  // d^4/dphi^4
  SpR I(M, M);
  I.setIdentity();

  const double a = p_.EI / (R * R * R * R);                 // EI / R^4
  const double e = p_.EA / (R * R);                          // EA / R^2
  const double s = p_.prestress_N(Om) / (R * R);             // sigma0 A / R^2, Eq. (2.9)
  const double pb = opt_.pressure == PressureTerm::follower ? p_.p0 * p_.b / R : 0.0;  // p0 b/R
  const double rA = p_.rhoA;

  // Eq. (2.23a,b), elastic part: EI/R^4 (w'''' - v''') + EA/R^2 (w + v'),
  //                              EI/R^4 (w''' - v'') - EA/R^2 (w' + v'')
  const RingBlock E{SpR(a * D4 + e * I), SpR(-a * D3 + e * D1), SpR(a * D3 - e * D1),
                    SpR(-(a + e) * D2)};
  // Eq. (2.23a,b), prestress and follower pressure: sigma0A/R^2 (v' - w'') - p0 b/R (v' + w),
  //                                                  sigma0A/R^2 (v - w') + p0 b/R (w' - v)
  const RingBlock P{SpR(-s * D2 - pb * I), SpR((s - pb) * D1), SpR(-(s - pb) * D1),
                    SpR((s - pb) * I)};

  std::vector<Trip> t0, t1, t2;  // coefficients of omega^0, omega^1, omega^2
  add_ring(t0, dofs_, E, Rh);
  add_ring(t0, dofs_, P, Rh);
  // Inertia, Eq. (2.23a,b) with the material rate D = j omega + Omega d/dphi:
  //   rhoA (D^2 w - 2 Omega D v - Omega^2 w),  rhoA (D^2 v + 2 Omega D w - Omega^2 v),
  //   D^2 = -omega^2 + 2 j omega Omega d/dphi + Omega^2 d^2/dphi^2
  const RingBlock inert0{SpR(rA * Om * Om * (D2 - I)), SpR(-2.0 * rA * Om * Om * D1),
                         SpR(2.0 * rA * Om * Om * D1), SpR(rA * Om * Om * (D2 - I))};
  add_ring(t0, dofs_, inert0, Rh);
  const RingBlock inert1{SpR(2.0 * rA * Om * D1), SpR(-2.0 * rA * Om * I), SpR(2.0 * rA * Om * I),
                         SpR(2.0 * rA * Om * D1)};
  add_ring(t1, dofs_, inert1, kJ * Rh);
  const RingBlock inert2{SpR(-rA * I), SpR(0.0 * I), SpR(0.0 * I), SpR(-rA * I)};
  add_ring(t2, dofs_, inert2, Rh);
  // Ring damping (Kelvin-Voigt on bending and extension): beta D E
  if (opt_.damping.beta > 0.0) {
    add_ring(t0, dofs_, times(D1, E), Rh * opt_.damping.beta * Om);
    add_ring(t1, dofs_, E, kJ * Rh * opt_.damping.beta);
  }
  // Wheel inertia, Eqs. (2.23c-e) in the non-rotating frame: Ir theta'', m x'', m z''
  t2.emplace_back(dofs_.theta(), dofs_.theta(), -p_.Ir);
  t2.emplace_back(dofs_.x(), dofs_.x(), -p_.m);
  t2.emplace_back(dofs_.z(), dofs_.z(), -p_.m);

  add_sidewall(t0, t1, dofs_, p_, opt_.damping, D1, R, Rh, Om, [&](int i) { return phi_rad(i); });
  road_load.clear();
  if (patch_) road_load = add_patch(t0, dofs_, *patch_, R);
  assemble(N, {&t0, &t1, &t2}, col_ptr, row_idx, {&a0, &a1, &a2});
}

// ---- one constrained system ---------------------------------------------------------------------

namespace {

SparseLu make_reduced_lu(const DirectModel& m, const std::vector<int>& reduced_of,
                         std::vector<int>& full_entry) {
  const int N = m.dofs().size();
  std::vector<int> cp{0}, ri;
  full_entry.clear();
  for (int c = 0; c < N; ++c) {
    if (reduced_of[static_cast<std::size_t>(c)] < 0) continue;
    for (int k = m.col_ptr[static_cast<std::size_t>(c)];
         k < m.col_ptr[static_cast<std::size_t>(c) + 1]; ++k) {
      const int r = reduced_of[static_cast<std::size_t>(m.row_idx[static_cast<std::size_t>(k)])];
      if (r < 0) continue;
      ri.push_back(r);
      full_entry.push_back(k);
    }
    cp.push_back(static_cast<int>(ri.size()));
  }
  const int n = static_cast<int>(cp.size()) - 1;
  return SparseLu(n, std::move(cp), std::move(ri));
}

std::vector<int> reduced_index(const DirectModel& m, const std::vector<int>& fixed) {
  std::vector<int> r(static_cast<std::size_t>(m.dofs().size()), 0);
  for (int f : fixed) r[static_cast<std::size_t>(f)] = -1;
  int k = 0;
  for (auto& x : r) {
    if (x == 0) x = k++;
  }
  return r;
}

}  // namespace

DirectSystem::DirectSystem(std::shared_ptr<const DirectModel> model, std::vector<int> fixed_dofs)
    : model_(std::move(model)),
      fixed_(std::move(fixed_dofs)),
      reduced_of_(reduced_index(*model_, fixed_)),
      lu_(make_reduced_lu(*model_, reduced_of_, full_entry_)) {
  const int N = model_->dofs().size();
  fixed_row_entries_.assign(fixed_.size(), {});
  for (int c = 0; c < N; ++c) {
    for (int k = model_->col_ptr[static_cast<std::size_t>(c)];
         k < model_->col_ptr[static_cast<std::size_t>(c) + 1]; ++k) {
      const int r = model_->row_idx[static_cast<std::size_t>(k)];
      for (std::size_t f = 0; f < fixed_.size(); ++f) {
        if (fixed_[f] == r) fixed_row_entries_[f].emplace_back(k, c);
      }
    }
  }
  const auto n = static_cast<std::size_t>(lu_.size());
  re_.resize(full_entry_.size());
  im_.resize(full_entry_.size());
  b_re_.resize(n);
  b_im_.resize(n);
  x_re_.resize(n);
  x_im_.resize(n);
}

DirectStatus DirectSystem::factorize(double omega_rad_s) {
  const DirectModel& m = *model_;
  omega_ = omega_rad_s;
  const double w2 = omega_rad_s * omega_rad_s;
  a_.resize(m.a0.size());
  for (std::size_t k = 0; k < a_.size(); ++k) a_[k] = m.a0[k] + omega_rad_s * m.a1[k] + w2 * m.a2[k];
  for (std::size_t k = 0; k < full_entry_.size(); ++k) {
    const cd v = a_[static_cast<std::size_t>(full_entry_[k])];
    re_[k] = v.real();
    im_[k] = v.imag();
  }
  DirectStatus st;
  st.factor = lu_.factorize(re_, im_, m.options().singular_rcond);
  st.rcond = lu_.rcond();
  return st;
}

void DirectSystem::solve(const std::vector<cd>& f, const std::vector<cd>& u_fixed,
                         std::vector<cd>& u, std::vector<cd>& reactions) {
  const DirectModel& m = *model_;
  const int N = m.dofs().size();
  u.assign(static_cast<std::size_t>(N), cd{0.0});
  for (std::size_t k = 0; k < fixed_.size(); ++k) u[static_cast<std::size_t>(fixed_[k])] = u_fixed[k];
  // right-hand side of the free rows: f - A_fc u_c
  for (int c = 0; c < N; ++c) {
    const int r = reduced_of_[static_cast<std::size_t>(c)];
    if (r >= 0) {
      b_re_[static_cast<std::size_t>(r)] = f[static_cast<std::size_t>(c)].real();
      b_im_[static_cast<std::size_t>(r)] = f[static_cast<std::size_t>(c)].imag();
    }
  }
  for (std::size_t k = 0; k < fixed_.size(); ++k) {
    const cd uc = u_fixed[k];
    if (uc == cd{0.0}) continue;
    const int c = fixed_[k];
    for (int e = m.col_ptr[static_cast<std::size_t>(c)];
         e < m.col_ptr[static_cast<std::size_t>(c) + 1]; ++e) {
      const int r = reduced_of_[static_cast<std::size_t>(m.row_idx[static_cast<std::size_t>(e)])];
      if (r < 0) continue;
      const cd v = a_[static_cast<std::size_t>(e)] * uc;
      b_re_[static_cast<std::size_t>(r)] -= v.real();
      b_im_[static_cast<std::size_t>(r)] -= v.imag();
    }
  }
  lu_.solve(b_re_.data(), b_im_.data(), x_re_.data(), x_im_.data());
  for (int c = 0; c < N; ++c) {
    const int r = reduced_of_[static_cast<std::size_t>(c)];
    if (r >= 0) {
      u[static_cast<std::size_t>(c)] =
          cd{x_re_[static_cast<std::size_t>(r)], x_im_[static_cast<std::size_t>(r)]};
    }
  }
  // reactions: the external force each fixed row needs, A_c u - f_c
  reactions.assign(fixed_.size(), cd{0.0});
  for (std::size_t k = 0; k < fixed_.size(); ++k) {
    cd s = -f[static_cast<std::size_t>(fixed_[k])];
    for (const auto& [e, c] : fixed_row_entries_[k]) {
      s += a_[static_cast<std::size_t>(e)] * u[static_cast<std::size_t>(c)];
    }
    reactions[k] = s;
  }
}

// ---- point contact ------------------------------------------------------------------------------

namespace {

std::vector<int> contact_dofs(const DirectModel& m) { return {m.dofs().v(0), m.dofs().w(0)}; }
std::vector<int> case2_dofs(const DirectModel& m) {
  return {m.dofs().v(0), m.dofs().w(0), m.dofs().x(), m.dofs().z()};
}

}  // namespace

DirectWorkspace::DirectWorkspace(std::shared_ptr<const DirectModel> model)
    : free_(model, {}), contact_(model, contact_dofs(*model)), case2_(model, case2_dofs(*model)) {}

DirectPoint evaluate_point_contact(DirectWorkspace& ws, double omega_rad_s,
                                   const DirectSelection& sel) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const cd nan{kNaN, kNaN};
  DirectPoint pt;
  pt.omega_rad_s = omega_rad_s;
  for (auto& row : pt.H) row.fill(nan);
  pt.Ha1 = pt.Ha2 = pt.Hb1 = pt.Hb2 = pt.Hb3 = pt.Hg1 = pt.Hg2 = pt.Hg3 = nan;
  const DirectDofs& d = ws.free_system().model().dofs();
  const auto N = static_cast<std::size_t>(d.size());
  const std::array<int, 5> io{d.v(0), d.w(0), d.theta(), d.x(), d.z()};  // Eq. (6.12) order

  if (sel.free) {
    DirectSystem& sys = ws.free_system();
    pt.free_status = sys.factorize(omega_rad_s);
    if (pt.free_status.ok()) {
      for (std::size_t k = 0; k < 5; ++k) {
        ws.f.assign(N, cd{0.0});
        ws.f[static_cast<std::size_t>(io[k])] = 1.0;
        sys.solve(ws.f, {}, ws.u, ws.reactions);
        for (std::size_t i = 0; i < 5; ++i) pt.H[i][k] = ws.u[static_cast<std::size_t>(io[i])];
      }
    }
  }
  if (sel.contact) {
    DirectSystem& sys = ws.contact_system();
    pt.contact_status = sys.factorize(omega_rad_s);
    if (pt.contact_status.ok()) {
      // Case I: V = 0, W = 1 prescribed, no other force (Table 7.1)
      ws.f.assign(N, cd{0.0});
      sys.solve(ws.f, {cd{0.0}, cd{1.0}}, ws.u, ws.reactions);
      pt.Ha1 = ws.u[static_cast<std::size_t>(d.z())];  // Eq. (7.2): Z/W
      pt.Ha2 = ws.u[static_cast<std::size_t>(d.x())];  // Eq. (7.3): X/W
      // Case III: V = W = 0, unit axle force (Eq. 7.8)
      ws.f.assign(N, cd{0.0});
      ws.f[static_cast<std::size_t>(d.z())] = 1.0;
      sys.solve(ws.f, {cd{0.0}, cd{0.0}}, ws.u, ws.reactions);
      pt.Hg1 = ws.u[static_cast<std::size_t>(d.z())];  // Eq. (7.9): Z/Fz
      pt.Hg2 = ws.u[static_cast<std::size_t>(d.x())];  // X/Fz
      ws.f.assign(N, cd{0.0});
      ws.f[static_cast<std::size_t>(d.x())] = 1.0;
      sys.solve(ws.f, {cd{0.0}, cd{0.0}}, ws.u, ws.reactions);
      pt.Hg3 = ws.u[static_cast<std::size_t>(d.x())];  // X/Fx
    }
  }
  if (sel.case2) {
    DirectSystem& sys = ws.case2_system();
    pt.case2_status = sys.factorize(omega_rad_s);
    if (pt.case2_status.ok()) {
      // Case II: V = 0, W = 1, X = Z = 0 (Eq. 7.4); the axle forces are the reactions
      ws.f.assign(N, cd{0.0});
      sys.solve(ws.f, {cd{0.0}, cd{1.0}, cd{0.0}, cd{0.0}}, ws.u, ws.reactions);
      pt.Hb1 = ws.reactions[3];                            // Eq. (7.5): Fz/W
      pt.Hb2 = ws.reactions[2];                            // Eq. (7.6): Fx/W
      pt.Hb3 = ws.u[static_cast<std::size_t>(d.theta())];  // Eq. (7.7): Theta_r/W
    }
  }
  return pt;
}

DirectPoint richardson(const DirectPoint& coarse, const DirectPoint& fine) {
  const auto ex = [](cd c, cd f) { return (4.0 * f - c) / 3.0; };
  const auto worse = [](const DirectStatus& a, const DirectStatus& b) { return a.ok() ? b : a; };
  DirectPoint r = fine;
  r.free_status = worse(coarse.free_status, fine.free_status);
  r.contact_status = worse(coarse.contact_status, fine.contact_status);
  r.case2_status = worse(coarse.case2_status, fine.case2_status);
  for (std::size_t i = 0; i < 5; ++i) {
    for (std::size_t k = 0; k < 5; ++k) r.H[i][k] = ex(coarse.H[i][k], fine.H[i][k]);
  }
  r.Ha1 = ex(coarse.Ha1, fine.Ha1);
  r.Ha2 = ex(coarse.Ha2, fine.Ha2);
  r.Hb1 = ex(coarse.Hb1, fine.Hb1);
  r.Hb2 = ex(coarse.Hb2, fine.Hb2);
  r.Hb3 = ex(coarse.Hb3, fine.Hb3);
  r.Hg1 = ex(coarse.Hg1, fine.Hg1);
  r.Hg2 = ex(coarse.Hg2, fine.Hg2);
  r.Hg3 = ex(coarse.Hg3, fine.Hg3);
  return r;
}

std::vector<std::string> direct_function_names() {
  return {"H11", "H12", "H13", "H14", "H21", "H22", "H25", "H31", "H33", "H41", "H44",
          "H52", "H55", "Ha1", "Ha2", "Hb1", "Hb2", "Hb3", "Hg1", "Hg2", "Hg3"};
}

std::complex<double> direct_function(const DirectPoint& pt, std::string_view name) {
  if (name.size() == 3 && name[0] == 'H' && name[1] >= '1' && name[1] <= '5' && name[2] >= '1' &&
      name[2] <= '5') {
    return pt.H[static_cast<std::size_t>(name[1] - '1')][static_cast<std::size_t>(name[2] - '1')];
  }
  if (name == "Ha1") return pt.Ha1;
  if (name == "Ha2") return pt.Ha2;
  if (name == "Hb1") return pt.Hb1;
  if (name == "Hb2") return pt.Hb2;
  if (name == "Hb3") return pt.Hb3;
  if (name == "Hg1") return pt.Hg1;
  if (name == "Hg2") return pt.Hg2;
  if (name == "Hg3") return pt.Hg3;
  std::string list;
  for (const auto& n : direct_function_names()) list += (list.empty() ? "" : " ") + n;
  throw InputError("unknown function '" + std::string(name) + "' for the direct solver; valid: " +
                   list + " (and any Hik, i, k in 1..5)");
}

// ---- finite patch -------------------------------------------------------------------------------

namespace {
const DirectModel& require_patch(const std::shared_ptr<const DirectModel>& m) {
  if (!m->patch()) throw InputError("the finite-patch solver needs a model with a contact patch");
  return *m;
}
}  // namespace

PatchWorkspace::PatchWorkspace(std::shared_ptr<const DirectModel> model)
    : free_axle_(model, {}),
      fixed_axle_(model, {require_patch(model).dofs().x(), model->dofs().z()}) {}

PatchPoint evaluate_patch(PatchWorkspace& ws, double omega_rad_s) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const cd nan{kNaN, kNaN};
  PatchPoint pt;
  pt.omega_rad_s = omega_rad_s;
  pt.Z = pt.X = pt.Theta_r = pt.Fz = pt.Fx = pt.Theta_fixed = nan;
  const DirectModel& m = ws.free_axle().model();
  const DirectDofs& d = m.dofs();
  pt.free_axle_status = ws.free_axle().factorize(omega_rad_s);
  if (pt.free_axle_status.ok()) {
    ws.free_axle().solve(m.road_load, {}, ws.u, ws.reactions);
    pt.Z = ws.u[static_cast<std::size_t>(d.z())];
    pt.X = ws.u[static_cast<std::size_t>(d.x())];
    pt.Theta_r = ws.u[static_cast<std::size_t>(d.theta())];
  }
  pt.fixed_axle_status = ws.fixed_axle().factorize(omega_rad_s);
  if (pt.fixed_axle_status.ok()) {
    ws.fixed_axle().solve(m.road_load, {cd{0.0}, cd{0.0}}, ws.u, ws.reactions);
    pt.Fx = ws.reactions[0];
    pt.Fz = ws.reactions[1];
    pt.Theta_fixed = ws.u[static_cast<std::size_t>(d.theta())];
  }
  return pt;
}

namespace {

constexpr PatchFnInfo kPatchFns[] = {
    {PatchFn::Z, "Z", "m/m", "free axle: Z / W_road", true, false, &PatchPoint::Z},
    {PatchFn::X, "X", "m/m", "free axle: X / W_road", true, false, &PatchPoint::X},
    {PatchFn::Theta_r, "Theta_r", "rad/m", "free axle: Theta_r / W_road", true, false,
     &PatchPoint::Theta_r},
    {PatchFn::Fz, "Fz", "N/m", "fixed axle: Fz / W_road", false, true, &PatchPoint::Fz},
    {PatchFn::Fx, "Fx", "N/m", "fixed axle: Fx / W_road", false, true, &PatchPoint::Fx},
    {PatchFn::Theta_fixed, "Theta_fixed", "rad/m", "fixed axle: Theta_r / W_road", false, false,
     &PatchPoint::Theta_fixed},
};

}  // namespace

std::span<const PatchFnInfo> patch_functions() { return kPatchFns; }

const PatchFnInfo* find_patch_function(std::string_view name) {
  for (const auto& f : kPatchFns) {
    if (name == f.name) return &f;
  }
  return nullptr;
}

std::complex<double> patch_value(const PatchPoint& p, const PatchFnInfo& f, Quantity quantity) {
  std::complex<double> v = p.*f.value;
  if (f.force && quantity != Quantity::receptance) {
    const std::complex<double> jw{0.0, p.omega_rad_s};
    v /= quantity == Quantity::mobility ? jw : jw * jw;  // force per road velocity/acceleration
  }
  return v;
}

std::string patch_function_unit(const PatchFnInfo& f, Quantity quantity) {
  if (!f.force || quantity == Quantity::receptance) return f.unit;
  return quantity == Quantity::mobility ? "N s/m" : "N s^2/m";
}

}  // namespace ringtire
