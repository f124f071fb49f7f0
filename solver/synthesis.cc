#include <ringtire/synthesis.h>

#include <cmath>
#include <limits>

namespace ringtire {
namespace {
bool all_finite(const Vector5c& v) {
  for (int i = 0; i < 5; ++i) {
    if (!std::isfinite(v[i].real()) || !std::isfinite(v[i].imag())) return false;
  }
  return true;
}
bool finite(cdouble z) { return std::isfinite(z.real()) && std::isfinite(z.imag()); }
// DOF indices of Eq. (6.12)
constexpr int kV = 0, kW = 1, kTh = 2, kX = 3, kZ = 4;
}  // namespace

SynthesisResult synthesize(const Matrix5c& H, const std::array<Prescribed, 5>& kind,
                           const Vector5c& value) {
  std::array<int, 5> b{}, r{};
  int nb = 0, nr = 0;
  for (int i = 0; i < 5; ++i) {
    if (kind[static_cast<std::size_t>(i)] == Prescribed::displacement) {
      b[static_cast<std::size_t>(nb++)] = i;
    } else {
      r[static_cast<std::size_t>(nr++)] = i;
    }
  }
  // Fixed-capacity partitions (no allocation): Eq. (7.10)
  Eigen::Matrix<cdouble, Eigen::Dynamic, Eigen::Dynamic, 0, 5, 5> Hbb(nb, nb), Hbr(nb, nr),
      Hrb(nr, nb), Hrr(nr, nr);
  Eigen::Matrix<cdouble, Eigen::Dynamic, 1, 0, 5, 1> Ub(nb), Fr(nr);
  for (int i = 0; i < nb; ++i) {
    const auto bi = b[static_cast<std::size_t>(i)];
    Ub[i] = value[bi];
    for (int j = 0; j < nb; ++j) Hbb(i, j) = H(bi, b[static_cast<std::size_t>(j)]);
    for (int j = 0; j < nr; ++j) Hbr(i, j) = H(bi, r[static_cast<std::size_t>(j)]);
  }
  for (int i = 0; i < nr; ++i) {
    const auto ri = r[static_cast<std::size_t>(i)];
    Fr[i] = value[ri];
    for (int j = 0; j < nb; ++j) Hrb(i, j) = H(ri, b[static_cast<std::size_t>(j)]);
    for (int j = 0; j < nr; ++j) Hrr(i, j) = H(ri, r[static_cast<std::size_t>(j)]);
  }
  SynthesisResult out;
  Eigen::Matrix<cdouble, Eigen::Dynamic, 1, 0, 5, 1> Fb(nb), Ur(nr);
  if (nb > 0) {
    // Eq. (7.13): F_b = H_bb^-1 (U_b - H_br F_r)
    Eigen::FullPivLU<Eigen::Matrix<cdouble, Eigen::Dynamic, Eigen::Dynamic, 0, 5, 5>> lu(Hbb);
    if (!lu.isInvertible()) out.finite = false;
    Fb = lu.solve(Ub - Hbr * Fr);
  }
  // Eq. (7.13): U_r = H_rb F_b + H_rr F_r
  Ur = Hrb * Fb + Hrr * Fr;
  for (int i = 0; i < nb; ++i) {
    out.u[b[static_cast<std::size_t>(i)]] = Ub[i];
    out.f[b[static_cast<std::size_t>(i)]] = Fb[i];
  }
  for (int i = 0; i < nr; ++i) {
    out.u[r[static_cast<std::size_t>(i)]] = Ur[i];
    out.f[r[static_cast<std::size_t>(i)]] = Fr[i];
  }
  out.finite = out.finite && all_finite(out.u) && all_finite(out.f);
  return out;
}

std::array<Prescribed, 5> case_kinds(BoundaryCase c) {
  constexpr auto D = Prescribed::displacement;
  constexpr auto F = Prescribed::force;
  switch (c) {
    case BoundaryCase::I:
      return {D, D, F, F, F};  // v = 0, w input
    case BoundaryCase::II:
      return {D, D, F, D, D};  // v = 0, w input, x = z = 0
    case BoundaryCase::III:
      return {D, D, F, F, F};  // v = w = 0, f_x or f_z input
  }
  return {F, F, F, F, F};
}

cdouble CaseValues::get(CaseFunction f) const {
  switch (f) {
    case CaseFunction::Ha1:
      return Ha1;
    case CaseFunction::Ha2:
      return Ha2;
    case CaseFunction::Hb1:
      return Hb1;
    case CaseFunction::Hb2:
      return Hb2;
    case CaseFunction::Hb3:
      return Hb3;
    case CaseFunction::Hg1:
      return Hg1;
    case CaseFunction::Hg2:
      return Hg2;
    case CaseFunction::Hg3:
      return Hg3;
  }
  return {};
}

CaseValues case_functions_closed_form(const Matrix5c& Hm) {
  auto H = [&](int i, int j) { return Hm(i - 1, j - 1); };  // 1-based as printed
  const cdouble det = H(1, 1) * H(2, 2) - H(1, 2) * H(2, 1);
  CaseValues c;
  // Eq. (7.15): H_alpha1 = H52 H11 / (H11 H22 - H12 H21)
  c.Ha1 = H(5, 2) * H(1, 1) / det;
  // Eq. (7.16): H_alpha2 = -H41 H12 / (H11 H22 - H12 H21)
  c.Ha2 = -H(4, 1) * H(1, 2) / det;
  // alpha_ij of Eq. (7.14): the lower blocks of Eq. (7.13) written out
  const cdouble a32 = -H(3, 1) * H(1, 2) / det;
  const cdouble a42 = c.Ha2;
  const cdouble a52 = c.Ha1;
  const cdouble a34 = -H(3, 1) * H(2, 2) * H(1, 4) / det;
  const cdouble a35 = H(3, 1) * H(1, 2) * H(2, 5) / det;
  const cdouble a44 = H(4, 4) - H(4, 1) * H(2, 2) * H(1, 4) / det;
  const cdouble a45 = H(4, 1) * H(1, 2) * H(2, 5) / det;
  const cdouble a54 = H(5, 2) * H(2, 1) * H(1, 4) / det;
  const cdouble a55 = H(5, 5) - H(5, 2) * H(1, 1) * H(2, 5) / det;
  const cdouble d2 = a44 * a55 - a45 * a54;
  // Eq. (7.17): H_beta1 = (a54 a42 - a44 a52) / (a44 a55 - a45 a54)
  c.Hb1 = (a54 * a42 - a44 * a52) / d2;
  // Eq. (7.18): H_beta2 = (a45 a52 - a55 a42) / (a44 a55 - a45 a54)
  c.Hb2 = (a45 * a52 - a55 * a42) / d2;
  // Eq. (7.19): H_beta3 = a32 + a34 H_beta2 + a35 H_beta1
  c.Hb3 = a32 + a34 * c.Hb2 + a35 * c.Hb1;
  // Eq. (7.20): H_gamma1 = H55 - H52 H11 H25 / (H11 H22 - H12 H21)
  c.Hg1 = H(5, 5) - H(5, 2) * H(1, 1) * H(2, 5) / det;
  // Eq. (7.21): H_gamma2 = H41 H12 H25 / (H11 H22 - H12 H21)
  c.Hg2 = H(4, 1) * H(1, 2) * H(2, 5) / det;
  // Eq. (7.22): H_gamma3 = H44 - H41 H22 H14 / (H11 H22 - H12 H21)
  c.Hg3 = H(4, 4) - H(4, 1) * H(2, 2) * H(1, 4) / det;
  c.finite = finite(c.Ha1) && finite(c.Ha2) && finite(c.Hb1) && finite(c.Hb2) && finite(c.Hb3) &&
             finite(c.Hg1) && finite(c.Hg2) && finite(c.Hg3);
  return c;
}

CaseValues case_functions_generic(const Matrix5c& H) {
  CaseValues c;
  Vector5c in = Vector5c::Zero();
  in[kV] = 0.0;  // V = 0 (Eq. 7.1)
  in[kW] = 1.0;  // unit displacement input W, all free forces zero
  const auto r1 = synthesize(H, case_kinds(BoundaryCase::I), in);
  c.Ha1 = r1.u[kZ];
  c.Ha2 = r1.u[kX];
  const auto r2 = synthesize(H, case_kinds(BoundaryCase::II), in);
  c.Hb1 = r2.f[kZ];
  c.Hb2 = r2.f[kX];
  c.Hb3 = r2.u[kTh];
  Vector5c fz = Vector5c::Zero();
  fz[kZ] = 1.0;
  const auto r3 = synthesize(H, case_kinds(BoundaryCase::III), fz);
  c.Hg1 = r3.u[kZ];
  c.Hg2 = r3.u[kX];
  Vector5c fx = Vector5c::Zero();
  fx[kX] = 1.0;
  const auto r4 = synthesize(H, case_kinds(BoundaryCase::III), fx);
  c.Hg3 = r4.u[kX];
  c.finite = r1.finite && r2.finite && r3.finite && r4.finite;
  return c;
}

AlphaMatrix alpha_matrix(const Matrix5c& H) {
  // Eq. (7.10) with b = (v, w), r = (theta_r, x, z): the DOF order of Eq. (6.12) already puts
  // the boundary DOFs first.
  const Eigen::Matrix<cdouble, 2, 2> Hbb = H.topLeftCorner<2, 2>();
  const Eigen::Matrix<cdouble, 2, 3> Hbr = H.topRightCorner<2, 3>();
  const Eigen::Matrix<cdouble, 3, 2> Hrb = H.bottomLeftCorner<3, 2>();
  const Eigen::Matrix<cdouble, 3, 3> Hrr = H.bottomRightCorner<3, 3>();
  const cdouble det = contact_determinant(H);
  // H_bb^-1 by its adjugate (a 2x2 block)
  Eigen::Matrix<cdouble, 2, 2> inv;
  inv << Hbb(1, 1) / det, -Hbb(0, 1) / det, -Hbb(1, 0) / det, Hbb(0, 0) / det;
  AlphaMatrix out;
  // Eq. (7.13): [H_bb^-1, -H_bb^-1 H_br; H_rb H_bb^-1, H_rr - H_rb H_bb^-1 H_br]
  out.a.topLeftCorner<2, 2>() = inv;
  out.a.topRightCorner<2, 3>() = -inv * Hbr;
  out.a.bottomLeftCorner<3, 2>() = Hrb * inv;
  out.a.bottomRightCorner<3, 3>() = Hrr - Hrb * inv * Hbr;
  out.finite = det != cdouble{0.0};
  for (int i = 0; i < 5 && out.finite; ++i) {
    for (int j = 0; j < 5; ++j) out.finite = out.finite && finite(out.a(i, j));
  }
  return out;
}

cdouble contact_determinant(const Matrix5c& H) {
  // Section 7.5: H11 H22 - H12 H21
  return H(0, 0) * H(1, 1) - H(0, 1) * H(1, 0);
}

cdouble case2_determinant(const Matrix5c& H) {
  const AlphaMatrix al = alpha_matrix(H);
  if (!al.finite) return {std::numeric_limits<double>::quiet_NaN(), 0.0};
  // Eqs. (7.17)/(7.18), denominator: alpha44 alpha55 - alpha45 alpha54
  return al(4, 4) * al(5, 5) - al(4, 5) * al(5, 4);
}

}  // namespace ringtire
