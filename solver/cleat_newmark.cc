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

}  // namespace

NewmarkHistory integrate_cleat_newmark(const DirectModel& model, const RoadProfile& road,
                                       double speed_m_s, double t_arrival_s, double dt_s,
                                       int steps) {
  if (!(dt_s > 0.0) || steps < 1 || !(speed_m_s > 0.0)) {
    throw InputError("integrate_cleat_newmark: dt = " + number_text(dt_s, 6) + " s, steps = " +
                     std::to_string(steps) + ", speed = " + number_text(speed_m_s, 6) +
                     " m/s: allowed dt > 0 s, steps >= 1, speed > 0 m/s");
  }
  const DirectDofs& d = model.dofs();
  const int n = d.size();
  // A(omega) = A0 + omega A1 + omega^2 A2 = K + j omega (G + C) - omega^2 M
  const SpMat K = real_matrix(model, model.a0, false, 1.0);
  const SpMat C = real_matrix(model, model.a1, true, 1.0);
  const SpMat M = real_matrix(model, model.a2, false, -1.0);
  const double dt = dt_s;
  const SpMat Keff = K + (2.0 / dt) * C + (4.0 / (dt * dt)) * M;  // average acceleration

  // Case II: v, w at the contact node and the axle x, z prescribed (Table 7.1)
  const std::vector<int> fixed = {d.v(0), d.w(0), d.x(), d.z()};
  std::vector<int> reduced(n, 0);
  for (int f : fixed) reduced[f] = -1;
  int nf = 0;
  for (int i = 0; i < n; ++i) {
    if (reduced[i] == 0) reduced[i] = nf++;
  }
  std::vector<Eigen::Triplet<double>> tff;
  SpMat Kfp(nf, static_cast<int>(fixed.size()));
  std::vector<Eigen::Triplet<double>> tfp;
  for (int c = 0; c < n; ++c) {
    for (SpMat::InnerIterator it(Keff, c); it; ++it) {
      const int r = static_cast<int>(it.row());
      if (reduced[r] < 0) continue;
      if (reduced[c] >= 0) {
        tff.emplace_back(reduced[r], reduced[c], it.value());
      } else {
        for (std::size_t k = 0; k < fixed.size(); ++k) {
          if (fixed[k] == c) tfp.emplace_back(reduced[r], static_cast<int>(k), it.value());
        }
      }
    }
  }
  SpMat Kff(nf, nf);
  Kff.setFromTriplets(tff.begin(), tff.end());
  Kfp.setFromTriplets(tfp.begin(), tfp.end());
  Eigen::SparseLU<SpMat> lu;
  lu.compute(Kff);
  if (lu.info() != Eigen::Success) throw Error("Newmark: the effective stiffness is singular");

  auto road_w = [&](double t) {  // W = -z: outward (down) at the contact point
    return -road.height_m(road.start_m() + speed_m_s * (t - t_arrival_s));
  };
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n), v = u, a = u, rhs(n), uf(nf), bf(nf);
  Eigen::VectorXd up(static_cast<Eigen::Index>(fixed.size()));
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
    for (int i = 0; i < n; ++i) {
      if (reduced[i] >= 0) bf[reduced[i]] = rhs[i];
    }
    bf -= Kfp * up;
    uf = lu.solve(bf);
    Eigen::VectorXd u_new(n);
    for (int i = 0; i < n; ++i) u_new[i] = reduced[i] >= 0 ? uf[reduced[i]] : 0.0;
    for (std::size_t k = 0; k < fixed.size(); ++k) u_new[fixed[k]] = up[static_cast<int>(k)];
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
  if (!(dt_s > 0.0) || steps < 1 || !(speed_m_s > 0.0)) {
    throw InputError("integrate_quarter_car_newmark: dt = " + number_text(dt_s, 6) +
                     " s, steps = " + std::to_string(steps) +
                     ", speed = " + number_text(speed_m_s, 6) +
                     " m/s: allowed dt > 0 s, steps >= 1, speed > 0 m/s");
  }
  car.validate();
  const DirectDofs& d = model.dofs();
  const int n = d.size() + 1;  // the tire's dofs and the sprung mass
  const int zb = n - 1, z = d.z();
  // the tire's K, G + C, M (as integrate_cleat_newmark) with the suspension between z and z_b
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
  const SpMat K = extend(real_matrix(model, model.a0, false, 1.0), car.stiffness_N_per_m, 0.0);
  const SpMat C = extend(real_matrix(model, model.a1, true, 1.0), car.damping_N_s_per_m, 0.0);
  const SpMat M = extend(real_matrix(model, model.a2, false, -1.0), 0.0, car.sprung_mass_kg);
  const double dt = dt_s;
  const SpMat Keff = K + (2.0 / dt) * C + (4.0 / (dt * dt)) * M;  // average acceleration

  // v, w at the contact node and the axle's x prescribed; z and the body free
  const std::vector<int> fixed = {d.v(0), d.w(0), d.x()};
  std::vector<int> reduced(n, 0);
  for (int f : fixed) reduced[f] = -1;
  int nf = 0;
  for (int i = 0; i < n; ++i) {
    if (reduced[i] == 0) reduced[i] = nf++;
  }
  std::vector<Eigen::Triplet<double>> tff, tfp;
  for (int c = 0; c < n; ++c) {
    for (SpMat::InnerIterator it(Keff, c); it; ++it) {
      const int r = static_cast<int>(it.row());
      if (reduced[r] < 0) continue;
      if (reduced[c] >= 0) {
        tff.emplace_back(reduced[r], reduced[c], it.value());
      } else {
        for (std::size_t k = 0; k < fixed.size(); ++k) {
          if (fixed[k] == c) tfp.emplace_back(reduced[r], static_cast<int>(k), it.value());
        }
      }
    }
  }
  SpMat Kff(nf, nf), Kfp(nf, static_cast<int>(fixed.size()));
  Kff.setFromTriplets(tff.begin(), tff.end());
  Kfp.setFromTriplets(tfp.begin(), tfp.end());
  Eigen::SparseLU<SpMat> lu;
  lu.compute(Kff);
  if (lu.info() != Eigen::Success) throw Error("Newmark: the effective stiffness is singular");

  auto road_w = [&](double t) {  // W = -z: outward (down) at the contact point
    return -road.height_m(road.start_m() + speed_m_s * (t - t_arrival_s));
  };
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n), v = u, a = u, rhs(n), uf(nf), bf(nf);
  Eigen::VectorXd up(static_cast<Eigen::Index>(fixed.size()));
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
    for (int i = 0; i < n; ++i) {
      if (reduced[i] >= 0) bf[reduced[i]] = rhs[i];
    }
    bf -= Kfp * up;
    uf = lu.solve(bf);
    Eigen::VectorXd u_new(n);
    for (int i = 0; i < n; ++i) u_new[i] = reduced[i] >= 0 ? uf[reduced[i]] : 0.0;
    for (std::size_t k = 0; k < fixed.size(); ++k) u_new[fixed[k]] = up[static_cast<int>(k)];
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

}  // namespace ringtire
