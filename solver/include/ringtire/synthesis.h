#pragma once
// Receptance (modal) synthesis of the constrained tire-wheel system, Gong 1993 Ch. 7:
//   Eq. (7.10):  partition U = H F into boundary DOFs b (prescribed displacement) and remainder
//                DOFs r (prescribed force)
//   Eq. (7.13):  F_b = H_bb^-1 (U_b - H_br F_r),  U_r = H_rb F_b + H_rr F_r
//   Table 7.1:   Case I (V = 0, input W), Case II (V = 0, X = Z = 0, input W),
//                Case III (V = W = 0, inputs F_x, F_z)
//   Eq. (7.14):  the alpha_ij, Eq. (7.13) written as one 5x5 matrix for b = (v, w)
//   Eqs. (7.15)-(7.22): the closed forms H_alpha1 ... H_gamma3.
//   Section 7.5: the resonances of Cases I, III sit at the zeros of H11 H22 - H12 H21, those of
//                Case II at the zeros of alpha44 alpha55 - alpha45 alpha54.
// DOF order as in Eq. (6.12): u = (v, w, theta_r, x, z), f = (p_v, p_w, T, f_x, f_z).

#include <array>

#include <ringtire/transfer.h>

namespace ringtire {

/// The eight functions of the constrained cases, Eqs. (7.15)-(7.22).
enum class CaseFunction { Ha1, Ha2, Hb1, Hb2, Hb3, Hg1, Hg2, Hg3 };

/// What is prescribed at a DOF: its displacement (a boundary DOF: constraint or displacement
/// input) or its force (a remainder DOF: free, or a force input).
enum class Prescribed { displacement, force };

struct SynthesisResult {
  Vector5c u = Vector5c::Zero();  ///< all displacements (prescribed ones copied)
  Vector5c f = Vector5c::Zero();  ///< all forces (prescribed ones copied)
  bool finite = true;             ///< false when H_bb is singular or a value is not finite
};

/// The general synthesis of Eqs. (7.10)-(7.14): for each DOF i either u_i or f_i is given in
/// `value`; returns the complete response. H is the free-system matrix.
SynthesisResult synthesize(const Matrix5c& H, const std::array<Prescribed, 5>& kind,
                           const Vector5c& value);

/// The three configurations of Table 7.1.
enum class BoundaryCase { I, II, III };
/// The prescribed kinds of a case (the constraints of Table 7.1; everything else force-free).
std::array<Prescribed, 5> case_kinds(BoundaryCase c);

/// The eight functions of Eqs. (7.15)-(7.22).
struct CaseValues {
  cdouble Ha1, Ha2, Hb1, Hb2, Hb3, Hg1, Hg2, Hg3;
  bool finite = true;
  [[nodiscard]] cdouble get(CaseFunction f) const;
};
/// The closed forms of Eqs. (7.15)-(7.22), with the alpha_ij of Eq. (7.14) for Case II.
CaseValues case_functions_closed_form(const Matrix5c& H);
/// The same functions from synthesize() (one unit input per function).
CaseValues case_functions_generic(const Matrix5c& H);

/// The alpha_ij of Eq. (7.14): Eq. (7.13) with the boundary DOFs b = (v, w) of Cases I and II,
///   (P_v, P_w, Theta_r, X, Z) = alpha (V, W, T, F_x, F_z),
/// computed from the blocks of the full H (no zero pattern assumed, so it also holds for the
/// rotating extensible ring, docs/errata.md D1). Units per element: alpha_11..alpha_22 N/m,
/// alpha_ij of a force input and a motion output m/N, rad/(N m), ..., as the ratios they are.
struct AlphaMatrix {
  Matrix5c a = Matrix5c::Zero();  ///< a(i - 1, j - 1) = alpha_ij
  bool finite = true;             ///< false when H_bb is singular or an element is not finite
  /// alpha_ij with the thesis's 1-based indices.
  [[nodiscard]] cdouble operator()(int i, int j) const { return a(i - 1, j - 1); }
};
AlphaMatrix alpha_matrix(const Matrix5c& H);

/// H11 H22 - H12 H21 = det H_bb of Eq. (7.13) [(m/N)^2]: its zeros are the resonances of Cases I
/// and III (Section 7.5).
cdouble contact_determinant(const Matrix5c& H);
/// alpha44 alpha55 - alpha45 alpha54 of Eq. (7.14) [(m/N)^2], the denominator of Eqs. (7.17) and
/// (7.18): its zeros are the resonances of Case II (Section 7.5). NaN when H_bb is singular.
cdouble case2_determinant(const Matrix5c& H);

}  // namespace ringtire
