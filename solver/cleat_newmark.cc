// The cleat test in the time domain: Newmark's average-acceleration rule on the direct solver's
// finite-difference model (solver/include/ringtire/cleat.h, integrate_cleat_newmark).
#include <cmath>
#include <complex>
#include <vector>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <ringtire/cleat.h>
#include "solver/number_text.h"

namespace ringtire {
namespace {

using SpMat = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// The real matrix of a coefficient array on the model's CSC pattern, times factor; throws
/// Error when the part that must vanish (imaginary for A0, A2; real for A1) does not, relative to
/// the largest entry (the time-domain operator would not be real).
SpMat real_matrix(const DirectModel& m, const std::vector<std::complex<double>>& a, bool imag,
                  double factor) {
  const int n = m.dofs().size();
  std::vector<Eigen::Triplet<double>> t;
  double largest = 0.0, stray = 0.0;
  for (int c = 0; c < n; ++c) {
    for (int k = m.col_ptr[c]; k < m.col_ptr[c + 1]; ++k) {
      const double keep = imag ? a[k].imag() : a[k].real();
      const double drop = imag ? a[k].real() : a[k].imag();
      largest = std::max(largest, std::abs(keep));
      stray = std::max(stray, std::abs(drop));
      if (keep != 0.0) t.emplace_back(m.row_idx[k], c, factor * keep);
    }
  }
  constexpr double kStrayTol = 1e-12;  // rounding of the assembly
  if (stray > kStrayTol * largest) {
    throw Error("the direct model's A(omega) is not a real time-domain operator: stray part " +
                number_text(stray / largest, 3) + " of its largest entry");
  }
  SpMat s(n, n);
  s.setFromTriplets(t.begin(), t.end());
  return s;
}

/// Keff of the average-acceleration rule split into its free and prescribed dofs: the free block
/// factorized once, and u_{n+1} on all dofs from the right-hand side and the prescribed values.
class Partition {
 public:
  Partition(const SpMat& keff, std::vector<int> fixed) : fixed_(std::move(fixed)) {
    const int n = static_cast<int>(keff.rows());
    reduced_.assign(static_cast<std::size_t>(n), 0);
    for (int f : fixed_) reduced_[f] = -1;
    for (int i = 0; i < n; ++i) {
      if (reduced_[i] == 0) reduced_[i] = nf_++;
    }
    std::vector<Eigen::Triplet<double>> tff, tfp;
    for (int c = 0; c < n; ++c) {
      for (SpMat::InnerIterator it(keff, c); it; ++it) {
        const int r = static_cast<int>(it.row());
        if (reduced_[r] < 0) continue;
        if (reduced_[c] >= 0) {
          tff.emplace_back(reduced_[r], reduced_[c], it.value());
        } else {
          for (std::size_t k = 0; k < fixed_.size(); ++k) {
            if (fixed_[k] == c) tfp.emplace_back(reduced_[r], static_cast<int>(k), it.value());
          }
        }
      }
    }
    SpMat kff(nf_, nf_);
    kff.setFromTriplets(tff.begin(), tff.end());
    kfp_.resize(nf_, static_cast<int>(fixed_.size()));
    kfp_.setFromTriplets(tfp.begin(), tfp.end());
    lu_.compute(kff);
    if (lu_.info() != Eigen::Success) throw Error("Newmark: the effective stiffness is singular");
    bf_.resize(nf_);
  }
  /// u on all dofs: Keff u = rhs on the free dofs, u = up (in the constructor's order) on the
  /// prescribed ones.
  void solve(const Eigen::VectorXd& rhs, const Eigen::VectorXd& up, Eigen::VectorXd& u) {
    const auto n = static_cast<int>(reduced_.size());
    for (int i = 0; i < n; ++i) {
      if (reduced_[i] >= 0) bf_[reduced_[i]] = rhs[i];
    }
    if (!fixed_.empty()) bf_ -= kfp_ * up;
    const Eigen::VectorXd uf = lu_.solve(bf_);
    u.resize(n);
    for (int i = 0; i < n; ++i) u[i] = reduced_[i] >= 0 ? uf[reduced_[i]] : 0.0;
    for (std::size_t k = 0; k < fixed_.size(); ++k) u[fixed_[k]] = up[static_cast<int>(k)];
  }

 private:
  std::vector<int> fixed_, reduced_;
  int nf_ = 0;
  SpMat kfp_;
  Eigen::SparseLU<SpMat> lu_;
  Eigen::VectorXd bf_;
};

/// The tire's K, G + C, M (real_matrix) with the sprung mass as one more dof (the last) and the
/// suspension's spring and damper between it and the axle's z.
struct QuarterCarMatrices {
  SpMat K, C, M;
  QuarterCarMatrices(const DirectModel& model, const QuarterCar& car) {
    const int n = model.dofs().size() + 1, z = model.dofs().z(), zb = n - 1;
    auto extend = [&](const SpMat& a, double on_spring, double body_mass) {
      std::vector<Eigen::Triplet<double>> t;
      for (int c = 0; c < a.outerSize(); ++c) {
        for (SpMat::InnerIterator it(a, c); it; ++it) {
          t.emplace_back(static_cast<int>(it.row()), c, it.value());
        }
      }
      t.emplace_back(z, z, on_spring);
      t.emplace_back(z, zb, -on_spring);
      t.emplace_back(zb, z, -on_spring);
      t.emplace_back(zb, zb, on_spring + body_mass);
      SpMat s(n, n);
      s.setFromTriplets(t.begin(), t.end());  // duplicates are summed
      return s;
    };
    K = extend(real_matrix(model, model.a0, false, 1.0), car.stiffness_N_per_m, 0.0);
    C = extend(real_matrix(model, model.a1, true, 1.0), car.damping_N_s_per_m, 0.0);
    M = extend(real_matrix(model, model.a2, false, -1.0), 0.0, car.sprung_mass_kg);
  }
};

/// The road moving through the patch cells: cell i at x_i ahead carries the nodal forces
/// road_load_i W_i(t), W_i = -z(v (t - t_arrival) + start + x_i).
class CellLoads {
 public:
  CellLoads(const DirectModel& model, const RoadProfile& road, double speed_m_s, double t_arrival_s)
      : model_(model),
        road_(road),
        cells_(patch_cells(model)),
        v_(speed_m_s),
        t_arrival_(t_arrival_s) {
    if (cells_.empty()) throw InputError("Newmark on the patch: the direct model has no patch");
  }
  /// The nodal forces at t on the tire's dofs of f, f of `size` entries (the rest 0).
  void forces(double t, int size, Eigen::VectorXd& f) const {
    f.setZero(size);
    const DirectDofs& d = model_.dofs();
    for (const PatchCell& c : cells_) {
      const double W = cell_W(t, c);
      for (const int dof : {d.w(c.node), d.v(c.node)}) {
        f[dof] += model_.road_load[static_cast<std::size_t>(dof)].real() * W;
      }
    }
  }
  /// The tread's force of the road on the tire at t, up, for the displacements u
  /// (quarter_car_patch_contact): sum_i road_load_i . u_i - road_load_i . (W_i d_i).
  [[nodiscard]] double tread_up(double t, const Eigen::VectorXd& u) const {
    const DirectDofs& d = model_.dofs();
    double f = 0.0;
    for (const PatchCell& c : cells_) {
      const double kw = model_.road_load[static_cast<std::size_t>(d.w(c.node))].real();
      const double kv = model_.road_load[static_cast<std::size_t>(d.v(c.node))].real();
      f += kw * u[d.w(c.node)] + kv * u[d.v(c.node)] -
           (kw * std::cos(c.psi_rad) - kv * std::sin(c.psi_rad)) * cell_W(t, c);
    }
    return f;
  }
  /// InputError naming `what` when a cell sees the road off the level at t = 0: the
  /// integration starts from rest on the level road.
  void require_level_start(const char* what) const {
    for (const PatchCell& c : cells_) {
      if (cell_W(0.0, c) != 0.0) {
        throw InputError(std::string(what) +
                         ": the road under the patch is not level at t = 0 (t_arrival " +
                         number_text(t_arrival_, 6) + " s is too early for the patch)");
      }
    }
  }
  /// The road's height under the contact point (the patch centre) at t [m].
  [[nodiscard]] double height_m(double t) const {
    return road_.height_m(road_.start_m() + v_ * (t - t_arrival_));
  }

 private:
  [[nodiscard]] double cell_W(double t, const PatchCell& c) const {
    return -road_.height_m(road_.start_m() + v_ * (t - t_arrival_) + c.x_ahead_m);
  }
  const DirectModel& model_;
  const RoadProfile& road_;
  std::vector<PatchCell> cells_;
  double v_, t_arrival_;
};

void check_steps(const char* what, double dt_s, int steps, double speed_m_s) {
  if (!(dt_s > 0.0) || steps < 1 || !(speed_m_s > 0.0)) {
    throw InputError(std::string(what) + ": dt = " + number_text(dt_s, 6) + " s, steps = " +
                     std::to_string(steps) + ", speed = " + number_text(speed_m_s, 6) +
                     " m/s: allowed dt > 0 s, steps >= 1, speed > 0 m/s");
  }
}

}  // namespace

NewmarkHistory integrate_cleat_newmark(const DirectModel& model, const RoadProfile& road,
                                       double speed_m_s, double t_arrival_s, double dt_s,
                                       int steps) {
  check_steps("integrate_cleat_newmark", dt_s, steps, speed_m_s);
  const DirectDofs& d = model.dofs();
  const int n = d.size();
  // A(omega) = A0 + omega A1 + omega^2 A2 = K + j omega (G + C) - omega^2 M
  const SpMat K = real_matrix(model, model.a0, false, 1.0);
  const SpMat C = real_matrix(model, model.a1, true, 1.0);
  const SpMat M = real_matrix(model, model.a2, false, -1.0);
  const double dt = dt_s;
  const SpMat Keff = K + (2.0 / dt) * C + (4.0 / (dt * dt)) * M;  // average acceleration

  // Case II: v, w at the contact node and the axle x, z prescribed (Table 7.1)
  Partition part(Keff, {d.v(0), d.w(0), d.x(), d.z()});

  auto road_w = [&](double t) {  // W = -z: outward (down) at the contact point
    return -road.height_m(road.start_m() + speed_m_s * (t - t_arrival_s));
  };
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n), v = u, a = u, rhs(n), u_new(n), up(4);
  NewmarkHistory h;
  h.t_s.reserve(steps + 1);
  auto record = [&](double t, const Eigen::VectorXd& r) {
    h.t_s.push_back(t);
    h.road_m.push_back(-u[d.w(0)]);
    h.Fz_N.push_back(-r[d.z()]);  // the force on the axle: minus the reaction
    h.Fx_N.push_back(-r[d.x()]);
  };
  record(0.0, Eigen::VectorXd::Zero(n));
  for (int s = 1; s <= steps; ++s) {
    const double t = s * dt;
    rhs = M * ((4.0 / (dt * dt)) * u + (4.0 / dt) * v + a) + C * ((2.0 / dt) * u + v);
    up << 0.0, road_w(t), 0.0, 0.0;
    part.solve(rhs, up, u_new);
    const Eigen::VectorXd a_new = (4.0 / (dt * dt)) * (u_new - u - dt * v) - a;
    v += 0.5 * dt * (a + a_new);
    a = a_new;
    u = u_new;
    // reactions: the external forces at the prescribed DOFs, (M a + C v + K u) there
    record(t, M * a + C * v + K * u);
  }
  return h;
}

QuarterCarHistory integrate_quarter_car_newmark(const DirectModel& model, const QuarterCar& car,
                                                const RoadProfile& road, double speed_m_s,
                                                double t_arrival_s, double dt_s, int steps) {
  check_steps("integrate_quarter_car_newmark", dt_s, steps, speed_m_s);
  car.validate();
  const DirectDofs& d = model.dofs();
  const int n = d.size() + 1;  // the tire's dofs and the sprung mass
  const int zb = n - 1, z = d.z();
  // the tire's K, G + C, M (as integrate_cleat_newmark) with the suspension between z and z_b
  const QuarterCarMatrices qm(model, car);
  const SpMat &K = qm.K, &C = qm.C, &M = qm.M;
  const double dt = dt_s;
  const SpMat Keff = K + (2.0 / dt) * C + (4.0 / (dt * dt)) * M;  // average acceleration

  // v, w at the contact node and the axle's x prescribed; z and the body free
  Partition part(Keff, {d.v(0), d.w(0), d.x()});

  auto road_w = [&](double t) {  // W = -z: outward (down) at the contact point
    return -road.height_m(road.start_m() + speed_m_s * (t - t_arrival_s));
  };
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n), v = u, a = u, rhs(n), u_new(n), up(3);
  QuarterCarHistory h;
  auto record = [&](double t, const Eigen::VectorXd& r) {
    h.t_s.push_back(t);
    h.road_m.push_back(-u[d.w(0)]);
    h.Fz_road_N.push_back(-r[d.w(0)]);  // the road on the tire: minus the outward P_w
    h.Fz_suspension_N.push_back(car.stiffness_N_per_m * (u[z] - u[zb]) +
                                car.damping_N_s_per_m * (v[z] - v[zb]));  // on the body
    h.Fx_N.push_back(-r[d.x()]);
    h.z_axle_m.push_back(u[z]);
    h.z_body_m.push_back(u[zb]);
  };
  record(0.0, Eigen::VectorXd::Zero(n));
  for (int s = 1; s <= steps; ++s) {
    const double t = s * dt;
    rhs = M * ((4.0 / (dt * dt)) * u + (4.0 / dt) * v + a) + C * ((2.0 / dt) * u + v);
    up << 0.0, road_w(t), 0.0;
    part.solve(rhs, up, u_new);
    const Eigen::VectorXd a_new = (4.0 / (dt * dt)) * (u_new - u - dt * v) - a;
    v += 0.5 * dt * (a + a_new);
    a = a_new;
    u = u_new;
    // reactions at the prescribed dofs; the road's velocity and acceleration at w by central
    // differences of the profile (O(dt^2)): Newmark's own acceleration of a prescribed dof
    // oscillates about it (the average-acceleration rule has no numerical damping)
    Eigen::VectorXd vr = v, ar = a;
    vr[d.w(0)] = (road_w(t + dt) - road_w(t - dt)) / (2.0 * dt);
    ar[d.w(0)] = (road_w(t + dt) - 2.0 * road_w(t) + road_w(t - dt)) / (dt * dt);
    record(t, M * ar + C * vr + K * u);
  }
  return h;
}

PatchNewmarkHistory integrate_cleat_newmark_patch(const DirectModel& model, const RoadProfile& road,
                                                  double speed_m_s, double t_arrival_s, double dt_s,
                                                  int steps) {
  check_steps("integrate_cleat_newmark_patch", dt_s, steps, speed_m_s);
  const CellLoads loads(model, road, speed_m_s, t_arrival_s);
  const DirectDofs& d = model.dofs();
  const int n = d.size();
  // A(omega) = A0 + omega A1 + omega^2 A2 = K + j omega (G + C) - omega^2 M, the tread in K
  const SpMat K = real_matrix(model, model.a0, false, 1.0);
  const SpMat C = real_matrix(model, model.a1, true, 1.0);
  const SpMat M = real_matrix(model, model.a2, false, -1.0);
  const SpMat Ksym = 0.5 * (K + SpMat(K.transpose()));
  const SpMat Kskew = 0.5 * (K - SpMat(K.transpose()));
  const double dt = dt_s;
  const SpMat Keff = K + (2.0 / dt) * C + (4.0 / (dt * dt)) * M;  // average acceleration
  // Case II on the patch: the axle fixed, the wheel free to turn (PatchWorkspace::fixed_axle)
  Partition part(Keff, {d.x(), d.z()});
  const Eigen::VectorXd up = Eigen::VectorXd::Zero(2);

  auto road_force = [&](double t, Eigen::VectorXd& f) { loads.forces(t, n, f); };
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n), v = u, a = u, f = u, f_new(n), rhs(n), u_new(n);
  PatchNewmarkHistory h;
  h.forces.t_s.reserve(static_cast<std::size_t>(steps) + 1);
  double work = 0.0, damped = 0.0;
  auto record = [&](double t) {
    const Eigen::VectorXd r = M * a + C * v + K * u - f;  // the reactions at x, z
    h.forces.t_s.push_back(t);
    h.forces.road_m.push_back(loads.height_m(t));
    h.forces.Fz_N.push_back(-r[d.z()]);  // the force on the axle: minus the reaction
    h.forces.Fx_N.push_back(-r[d.x()]);
    h.energy.input_work_J.push_back(work);
    h.energy.dissipated_J.push_back(damped);
    h.energy.stored_J.push_back(0.5 * v.dot(M * v) + 0.5 * u.dot(Ksym * u));
  };
  loads.require_level_start("integrate_cleat_newmark_patch");
  record(0.0);
  for (int s = 1; s <= steps; ++s) {
    const double t = s * dt;
    road_force(t, f_new);
    rhs = f_new + M * ((4.0 / (dt * dt)) * u + (4.0 / dt) * v + a) + C * ((2.0 / dt) * u + v);
    part.solve(rhs, up, u_new);
    const Eigen::VectorXd a_new = (4.0 / (dt * dt)) * (u_new - u - dt * v) - a;
    const Eigen::VectorXd v_new = v + 0.5 * dt * (a + a_new);
    // the step's work: du^T f_mean of the road, dt v_mean^T C v_mean + du^T K_skew u_mean damped
    const Eigen::VectorXd du = u_new - u, v_mean = 0.5 * (v + v_new), u_mean = 0.5 * (u + u_new);
    work += 0.5 * du.dot(f + f_new);
    damped += dt * v_mean.dot(C * v_mean) + du.dot(Kskew * u_mean);
    u = u_new;
    v = v_new;
    a = a_new;
    f = f_new;
    record(t);
  }
  return h;
}

QuarterCarHistory integrate_quarter_car_newmark_patch(const DirectModel& model,
                                                      const QuarterCar& car,
                                                      const RoadProfile& road, double speed_m_s,
                                                      double t_arrival_s, double dt_s, int steps) {
  check_steps("integrate_quarter_car_newmark_patch", dt_s, steps, speed_m_s);
  car.validate();
  const CellLoads loads(model, road, speed_m_s, t_arrival_s);
  const DirectDofs& d = model.dofs();
  const int n = d.size() + 1;  // the tire's dofs and the sprung mass
  const int zb = n - 1, z = d.z();
  const QuarterCarMatrices qm(model, car);
  const SpMat &K = qm.K, &C = qm.C, &M = qm.M;
  const double dt = dt_s;
  const SpMat Keff = K + (2.0 / dt) * C + (4.0 / (dt * dt)) * M;  // average acceleration
  Partition part(Keff, {d.x()});  // the link; z, the wheel's rotation and the body free
  const Eigen::VectorXd up = Eigen::VectorXd::Zero(1);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n), v = u, a = u, f = u, rhs(n), u_new(n);
  QuarterCarHistory h;
  auto record = [&](double t) {
    const Eigen::VectorXd r = M * a + C * v + K * u - f;  // the reaction at x
    h.t_s.push_back(t);
    h.road_m.push_back(loads.height_m(t));
    h.Fz_road_N.push_back(loads.tread_up(t, u));
    h.Fz_suspension_N.push_back(car.stiffness_N_per_m * (u[z] - u[zb]) +
                                car.damping_N_s_per_m * (v[z] - v[zb]));  // on the body
    h.Fx_N.push_back(-r[d.x()]);
    h.z_axle_m.push_back(u[z]);
    h.z_body_m.push_back(u[zb]);
  };
  loads.require_level_start("integrate_quarter_car_newmark_patch");
  record(0.0);
  for (int s = 1; s <= steps; ++s) {
    const double t = s * dt;
    loads.forces(t, n, f);
    rhs = f + M * ((4.0 / (dt * dt)) * u + (4.0 / dt) * v + a) + C * ((2.0 / dt) * u + v);
    part.solve(rhs, up, u_new);
    const Eigen::VectorXd a_new = (4.0 / (dt * dt)) * (u_new - u - dt * v) - a;
    v += 0.5 * dt * (a + a_new);
    a = a_new;
    u = u_new;
    record(t);
  }
  return h;
}

}  // namespace ringtire
