#pragma once
// The batched kernels of the transfer functions: the in-extensible ring's (Eqs. 6.8-6.13,
// 7.15-7.22) and the extensible ring's n-series over |n| >= 2 (Eq. 6.8 with the blocks of
// FrfCoefficients::ExtOrder): a block of frequencies of one model per call, vectorised across the
// frequencies. It is compiled
// once per instruction set (frf_kernel_generic.cc, frf_kernel_avx2.cc, frf_kernel_avx512.cc, all
// from frf_kernel_body.h) and chosen at run time (frf_block.cc); the arguments are plain arrays so
// that no inline function of another library is compiled for a wider instruction set than the
// caller's.
#include <cstddef>

namespace ringtire::kernel {

/// Terms of the tail's expansion in s (ringtire::kTailPowers, checked in frf_block.cc).
inline constexpr int kTailPowers = 7;

/// The frequency-independent coefficients of one model, as FrfModel precomputes them.
struct InextensibleInput {
  // orders n = 2..N (index i = n - 2): n, n^2, m'_n, g'_n, k'_n, c'_n, cos(n psi), sin(n psi)
  const double* n = nullptr;
  const double* n2 = nullptr;
  const double* m = nullptr;
  const double* g = nullptr;
  const double* k = nullptr;
  const double* c = nullptr;
  const double* co = nullptr;
  const double* si = nullptr;
  std::size_t count = 0;
  bool same_point = true;  ///< phi = phi0: cos(n psi) = 1, sin(n psi) = 0
  // n = 0: m'_0, k'_0, c'_0, m'_r, k'_r, c'_r, k'_0r, c'_0r; n = 1: m'_1, k'_1, c'_1, m'_a, k'_a,
  // c'_a, k'_12, c'_12; then the block determinant's p0, p2, p4, q1, q3 (FrfCoefficients)
  double o0[13] = {};
  double o1[13] = {};
  double cos1 = 1.0, sin1 = 0.0;  ///< cos(psi), sin(psi)
  bool tail = false;
  /// Tail sums of S11, S12, S22: [sum][power of s][re, im]
  double tail_s[3][kTailPowers][2] = {};
  double piR = 1.0;
  double sp = 0.0, cp = 0.0, sp0 = 0.0, cp0 = 0.0;  ///< sin, cos of phi and phi0
};

/// Output slots of a block: the 25 elements T(i, j) (slot 5 i + j, zero where Eq. 6.11 has none)
/// and the eight Case I/II/III functions (slot 25 + CaseFunction).
inline constexpr int kTransferSlots = 25;
inline constexpr int kSlots = 33;
/// Frequencies per kernel call (the scratch of one call stays in the first-level cache).
inline constexpr std::size_t kBlock = 64;

/// Evaluates nw <= kBlock frequencies w [rad/s]. out holds kSlots x 2 x kBlock doubles: slot s
/// real parts at out[(2 s) kBlock + k], imaginary parts at out[(2 s + 1) kBlock + k]. The case
/// slots are filled only when `cases`.
using InextensibleBlockFn = void (*)(const InextensibleInput& in, const double* w, std::size_t nw,
                                     bool cases, double* out);

void inextensible_block_generic(const InextensibleInput& in, const double* w, std::size_t nw,
                                bool cases, double* out);
void inextensible_block_avx2(const InextensibleInput& in, const double* w, std::size_t nw,
                             bool cases, double* out);
void inextensible_block_avx512(const InextensibleInput& in, const double* w, std::size_t nw,
                               bool cases, double* out);

/// The extensible ring's orders |n| >= 2, one record of kExtRecord doubles each: n Omega, the ring
/// factor e^{j n phi} e^{-j n phi0} / (2 pi R) (re, im), a pad, then for each element e = ww, wv,
/// vw, vv of the 2x2 block P_n = K + w_n (j G) + w_n^2 (-M) + omega (j D), w_n = omega + n Omega,
/// the coefficients K, j G, -M, j D (re, im each).
inline constexpr int kExtRecord = 36;
/// The elements e = ww, wv, vw, vv of the ring block as (row, column) in the local (w, v) order.
inline constexpr int kExtRow[4] = {0, 0, 1, 1};
inline constexpr int kExtCol[4] = {0, 1, 0, 1};
struct ExtensibleInput {
  const double* orders = nullptr;
  std::size_t count = 0;
  bool tail = false;
  /// The tail in the ring block: [element e][power of omega][re, im]
  double tail_w[4][kTailPowers][2] = {};
};
/// Output slots of an extensible block: sum over the orders of X_n ring factor for e = ww, wv, vw,
/// vv, plus the tail (layout as for kSlots).
inline constexpr int kExtSlots = 4;
using ExtensibleBlockFn = void (*)(const ExtensibleInput& in, const double* w, std::size_t nw,
                                   double* out);
void extensible_block_generic(const ExtensibleInput& in, const double* w, std::size_t nw,
                              double* out);
void extensible_block_avx2(const ExtensibleInput& in, const double* w, std::size_t nw, double* out);
void extensible_block_avx512(const ExtensibleInput& in, const double* w, std::size_t nw,
                             double* out);
/// Floating-point operations of one extensible order at one frequency, counted from
/// frf_kernel_body.h (a fused multiply-add counts as two; the division as one).
inline constexpr double kFlopsPerExtensibleOrder = 108.0;

/// Floating-point operations of one order n >= 2 at one frequency in the loop of the contact
/// point (same_point), counted from frf_kernel_body.h: a fused multiply-add counts as two.
inline constexpr double kFlopsPerModeContact = 37.0;

}  // namespace ringtire::kernel
