#include "reports/estimation.h"

#include <Eigen/Dense>
#include <numbers>

#include "solver/ring_coefficients.h"

namespace ringtire::report {

StiffnessEstimate estimate_stiffness(const TireParams& p, const std::array<int, 3>& n,
                                     const std::array<double, 3>& f_hz) {
  Eigen::Matrix3d A;
  Eigen::Vector3d rhs;
  for (int i = 0; i < 3; ++i) {
    auto k_of = [&](double EI, double kw, double kv) {
      TireParams q = p;
      q.EI = EI;
      q.kw = kw;
      q.kv = kv;
      return inextensible_modal(q, PressureTerm::follower, Frame::rotating, n[i], 0.0);
    };
    const auto c0 = k_of(0, 0, 0);
    const double omega = 2.0 * std::numbers::pi * f_hz[i];
    // Eq. (8.3): m_n omega_n^2 = k_n(EI, kw, kv), linear in the three stiffnesses
    A(i, 0) = k_of(1, 0, 0).k - c0.k;
    A(i, 1) = k_of(0, 1, 0).k - c0.k;
    A(i, 2) = k_of(0, 0, 1).k - c0.k;
    rhs(i) = c0.m * omega * omega - c0.k;
  }
  StiffnessEstimate e;
  Eigen::FullPivLU<Eigen::Matrix3d> lu(A);
  if (!lu.isInvertible()) return e;
  const Eigen::Vector3d x = lu.solve(rhs);
  e.EI_N_m2 = x(0);
  e.kw_N_per_m2 = x(1);
  e.kv_N_per_m2 = x(2);
  e.ok = x(0) > 0 && x(1) > 0 && x(2) > 0;
  return e;
}

TireParams with_estimate(const TireParams& p, const StiffnessEstimate& e) {
  TireParams q = p;
  q.EI = e.EI_N_m2;
  q.kw = e.kw_N_per_m2;
  q.kv = e.kv_N_per_m2;
  return q;
}

}  // namespace ringtire::report
