// The body of the batched kernels (frf_kernel.h), included once by each of
// frf_kernel_generic.cc, frf_kernel_avx2.cc and frf_kernel_avx512.cc with
//   RINGTIRE_KERNEL_NAME   the in-extensible entry point's name
//   RINGTIRE_EXT_KERNEL_NAME  the extensible entry point's name
//   RINGTIRE_KERNEL_LANES  frequencies held in registers across the n-series loop
// Everything here but the entry point is local to the including file (anonymous namespace), so
// that each instruction set's copy stays its own. The loops over the block's frequencies that use
// the complex helpers carry no `omp simd`: GCC 12 turns their struct locals into per-lane arrays
// and then cannot vectorize them, while its own vectorizer (-O3) does.
#include <cstring>

#include "solver/frf_kernel.h"

namespace ringtire::kernel {
namespace {

constexpr int kLanes = RINGTIRE_KERNEL_LANES;
static_assert(kBlock % kLanes == 0, "a block is a whole number of tiles");

struct C {
  double r, i;
};
inline C add(C a, C b) { return {a.r + b.r, a.i + b.i}; }
inline C sub(C a, C b) { return {a.r - b.r, a.i - b.i}; }
inline C mul(C a, C b) { return {a.r * b.r - a.i * b.i, a.r * b.i + a.i * b.r}; }
inline C scale(C a, double s) { return {a.r * s, a.i * s}; }
inline C neg(C a) { return {-a.r, -a.i}; }
inline C div(C a, C b) {
  const double d = 1.0 / (b.r * b.r + b.i * b.i);
  return {(a.r * b.r + a.i * b.i) * d, (a.i * b.r - a.r * b.i) * d};
}
/// 1 / b: one division for all the quotients by b.
inline C inv(C b) {
  const double d = 1.0 / (b.r * b.r + b.i * b.i);
  return {b.r * d, -b.i * d};
}
/// j w times a
inline C jw(double w, C a) { return {-w * a.i, w * a.r}; }

/// A block determinant from its polynomial p = (p0, p2, p4, q1, q3) (FrfCoefficients).
inline C determinant(const double* p, double w) {
  const double w2 = w * w;
  return {p[0] - w2 * (p[1] - w2 * p[2]), w * (p[3] - w2 * p[4])};
}

/// The tail polynomial sum_j c_j (j w)^j (Horner).
inline C tail(const double (*c)[2], double w) {
  C v{c[kTailPowers - 1][0], c[kTailPowers - 1][1]};
  for (int j = kTailPowers - 2; j >= 0; --j) v = add(C{c[j][0], c[j][1]}, jw(w, v));
  return v;
}

/// Eq. (6.8), n >= 2, at s = j w: t11 = d/(d^2 + (g s)^2), t12 = -g s/(d^2 + (g s)^2) with
/// d = k - m w^2 + j c w (real and imaginary parts; w2 = w^2).
inline void modal_receptance(double k, double m, double c, double g, double w, double w2,
                             double& t11r, double& t11i, double& t12r, double& t12i) {
  const double dr = k - m * w2;
  const double di = c * w;
  const double gw = g * w;
  const double qr = dr * dr - di * di - gw * gw;
  const double qi = 2.0 * dr * di;
  const double iq = 1.0 / (qr * qr + qi * qi);
  t11r = (dr * qr + di * qi) * iq;
  t11i = (di * qr - dr * qi) * iq;
  t12r = -gw * qi * iq;
  t12i = -gw * qr * iq;
}

/// The n-series of Eq. (6.10)/(6.11) over the orders n = 2..N for kLanes frequencies, added to
/// acc[q kBlock + l], q = S11 re, S11 im, S12 re, S12 im, S22 re, S22 im.
inline void modes_tile(const InextensibleInput& in, const double* w, double* acc) {
  double s11r[kLanes], s11i[kLanes], s12r[kLanes], s12i[kLanes], s22r[kLanes], s22i[kLanes];
  double wl[kLanes], w2[kLanes];
  for (int l = 0; l < kLanes; ++l) {
    s11r[l] = acc[0 * kBlock + l];
    s11i[l] = acc[1 * kBlock + l];
    s12r[l] = acc[2 * kBlock + l];
    s12i[l] = acc[3 * kBlock + l];
    s22r[l] = acc[4 * kBlock + l];
    s22i[l] = acc[5 * kBlock + l];
    wl[l] = w[l];
    w2[l] = w[l] * w[l];
  }
  const std::size_t count = in.count;
  if (in.same_point) {
    for (std::size_t i = 0; i < count; ++i) {
      const double k = in.k[i], m = in.m[i], c = in.c[i], g = in.g[i];
      const double n = in.n[i], n2 = in.n2[i];
#pragma omp simd
      for (int l = 0; l < kLanes; ++l) {
        // weights of Eq. (6.11a,b,g) at psi = 0
        double t11r, t11i, t12r, t12i;
        modal_receptance(k, m, c, g, wl[l], w2[l], t11r, t11i, t12r, t12i);
        s11r[l] += t11r;
        s11i[l] += t11i;
        s22r[l] += n2 * t11r;
        s22i[l] += n2 * t11i;
        s12r[l] += n * t12r;
        s12i[l] += n * t12i;
      }
    }
  } else {
    for (std::size_t i = 0; i < count; ++i) {
      const double k = in.k[i], m = in.m[i], c = in.c[i], g = in.g[i];
      const double n = in.n[i], n2 = in.n2[i], co = in.co[i], si = in.si[i];
#pragma omp simd
      for (int l = 0; l < kLanes; ++l) {
        double t11r, t11i, t12r, t12i;
        modal_receptance(k, m, c, g, wl[l], w2[l], t11r, t11i, t12r, t12i);
        // Eq. (6.11a,b,g) weights cos(n psi), sin(n psi)
        const double ar = t11r * co - t12r * si;
        const double ai = t11i * co - t12i * si;
        s11r[l] += ar;
        s11i[l] += ai;
        s22r[l] += n2 * ar;
        s22i[l] += n2 * ai;
        s12r[l] += n * (t11r * si + t12r * co);
        s12i[l] += n * (t11i * si + t12i * co);
      }
    }
  }
  for (int l = 0; l < kLanes; ++l) {
    acc[0 * kBlock + l] = s11r[l];
    acc[1 * kBlock + l] = s11i[l];
    acc[2 * kBlock + l] = s12r[l];
    acc[3 * kBlock + l] = s12i[l];
    acc[4 * kBlock + l] = s22r[l];
    acc[5 * kBlock + l] = s22i[l];
  }
}

}  // namespace

void RINGTIRE_KERNEL_NAME(const InextensibleInput& in, const double* w_in, std::size_t nw,
                          bool cases, double* out) {
  // The block padded with its last frequency, so that every tile is whole.
  alignas(64) double w[kBlock];
  for (std::size_t k = 0; k < kBlock; ++k) w[k] = w_in[k < nw ? k : nw - 1];
  alignas(64) double acc[6 * kBlock];
  const double* o0 = in.o0;
  const double* o1 = in.o1;
  // n = 0 and n = 1 blocks (Eq. 6.8 with the damping of Eq. 4.9), and the n = 1 ring term
  alignas(64) double r0[6][kBlock], r1[6][kBlock];
  for (std::size_t k = 0; k < kBlock; ++k) {
    const double wk = w[k], wk2 = wk * wk;
    // n = 0: (a_0, theta_r), d0 = k0 - m0 w^2 + j c0 w, dr = kr - mr w^2 + j cr w,
    // e = k0r + j c0r w; t11 = dr/det, t13 = -e/det, t33 = d0/det, det = d0 dr - e^2
    const C d0{o0[1] - o0[0] * wk2, o0[2] * wk};
    const C dr{o0[4] - o0[3] * wk2, o0[5] * wk};
    const C e0{o0[6], o0[7] * wk};
    const C idet0 = inv(determinant(o0 + 8, wk));  // 1 / (d0 dr - e0^2)
    const C t011 = mul(dr, idet0), t013 = neg(mul(e0, idet0)), t033 = mul(d0, idet0);
    // n = 1: (a_1, z) with coupling k12 (docs/errata.md T1); t11 = da/det, t14 = e/det,
    // t33 = d1/det, det = d1 da - e^2
    const C d1{o1[1] - o1[0] * wk2, o1[2] * wk};
    const C da{o1[4] - o1[3] * wk2, o1[5] * wk};
    const C e1{o1[6], o1[7] * wk};
    const C idet1 = inv(determinant(o1 + 8, wk));  // 1 / (d1 da - e1^2)
    const C t111 = mul(da, idet1), t114 = mul(e1, idet1), t133 = mul(d1, idet1);
    r0[0][k] = t011.r, r0[1][k] = t011.i, r0[2][k] = t013.r, r0[3][k] = t013.i;
    r0[4][k] = t033.r, r0[5][k] = t033.i;
    r1[0][k] = t111.r, r1[1][k] = t111.i, r1[2][k] = t114.r, r1[3][k] = t114.i;
    r1[4][k] = t133.r, r1[5][k] = t133.i;
  }
  for (std::size_t t = 0; t < kBlock; t += kLanes) {
    double* a = acc + t;
    for (int l = 0; l < kLanes; ++l) {
      // n = 1 ring terms (t12_1 = 0 since g'_1 = 0)
      const C t1{r1[0][t + l], r1[1][t + l]};
      a[0 * kBlock + l] = t1.r * in.cos1;
      a[1 * kBlock + l] = t1.i * in.cos1;
      a[2 * kBlock + l] = t1.r * in.sin1;
      a[3 * kBlock + l] = t1.i * in.sin1;
      a[4 * kBlock + l] = t1.r * in.cos1;
      a[5 * kBlock + l] = t1.i * in.cos1;
    }
    modes_tile(in, w + t, a);
  }
  std::memset(out, 0, sizeof(double) * 2 * kTransferSlots * kBlock);
  auto put = [out](int slot, std::size_t k, C v) {
    out[(2 * slot) * kBlock + k] = v.r;
    out[(2 * slot + 1) * kBlock + k] = v.i;
  };
  auto get = [out](int slot, std::size_t k) {
    return C{out[(2 * slot) * kBlock + k], out[(2 * slot + 1) * kBlock + k]};
  };
  const double piR = in.piR, ipiR = 1.0 / piR, i2piR = 1.0 / (2.0 * piR);
  if (in.tail) {
    for (int q = 0; q < 3; ++q) {
      const double(*c)[2] = in.tail_s[q];
      double* re = acc + (2 * q) * kBlock;
      double* im = re + kBlock;
      for (std::size_t k = 0; k < kBlock; ++k) {
        const C v = add(C{re[k], im[k]}, tail(c, w[k]));
        re[k] = v.r;
        im[k] = v.i;
      }
    }
  }
  for (std::size_t k = 0; k < kBlock; ++k) {
    const C S11{acc[0 * kBlock + k], acc[1 * kBlock + k]};
    const C S12{acc[2 * kBlock + k], acc[3 * kBlock + k]};
    const C S22{acc[4 * kBlock + k], acc[5 * kBlock + k]};
    const C t011{r0[0][k], r0[1][k]}, t013{r0[2][k], r0[3][k]}, t033{r0[4][k], r0[5][k]};
    const C t114 = scale(C{r1[2][k], r1[3][k]}, ipiR), t133{r1[4][k], r1[5][k]};
    put(0, k, scale(add(scale(t011, 0.5), S11), ipiR));  // Eq. (6.11a), docs/errata.md T2
    put(1, k, scale(neg(S12), ipiR));                    // Eq. (6.11b)
    put(2, k, scale(t013, i2piR));                       // Eq. (6.11c)
    put(3, k, scale(neg(t114), in.sp));                  // Eq. (6.11d)
    put(4, k, scale(t114, in.cp));                       // Eq. (6.11e)
    put(5, k, scale(S12, ipiR));                         // Eq. (6.11f)
    put(6, k, scale(S22, ipiR));                         // Eq. (6.11g)
    put(8, k, scale(t114, in.cp));                       // Eq. (6.11i)
    put(9, k, scale(t114, in.sp));                       // Eq. (6.11j)
    put(10, k, scale(t013, i2piR));                      // Eq. (6.11k)
    put(12, k, scale(t033, i2piR));                      // Eq. (6.11m)
    put(15, k, scale(neg(t114), in.sp0));                // Eq. (6.11p)
    put(16, k, scale(t114, in.cp0));                     // Eq. (6.11q)
    put(18, k, scale(t133, ipiR));                       // Eq. (6.11s)
    put(20, k, scale(t114, in.cp0));                     // Eq. (6.11u)
    put(21, k, scale(t114, in.sp0));                     // Eq. (6.11v)
    put(24, k, scale(t133, ipiR));                       // Eq. (6.11y)
  }
  if (!cases) return;
  for (std::size_t k = 0; k < kBlock; ++k) {
    // H(i, j) with the thesis's 1-based indices: slot 5 (i - 1) + (j - 1)
    const C H11 = get(0, k), H12 = get(1, k), H14 = get(3, k), H21 = get(5, k), H22 = get(6, k);
    const C H25 = get(9, k), H31 = get(10, k), H41 = get(15, k), H44 = get(18, k);
    const C H52 = get(21, k), H55 = get(24, k);
    const C det = sub(mul(H11, H22), mul(H12, H21));
    const C Ha1 = div(mul(H52, H11), det);       // Eq. (7.15)
    const C Ha2 = neg(div(mul(H41, H12), det));  // Eq. (7.16)
    const C a32 = neg(div(mul(H31, H12), det));  // Eq. (7.14)
    const C a34 = neg(div(mul(mul(H31, H22), H14), det));
    const C a35 = div(mul(mul(H31, H12), H25), det);
    const C a44 = sub(H44, div(mul(mul(H41, H22), H14), det));
    const C a45 = div(mul(mul(H41, H12), H25), det);
    const C a54 = div(mul(mul(H52, H21), H14), det);
    const C a55 = sub(H55, div(mul(mul(H52, H11), H25), det));
    const C d2 = sub(mul(a44, a55), mul(a45, a54));
    const C Hb1 = div(sub(mul(a54, Ha2), mul(a44, Ha1)), d2);   // Eq. (7.17)
    const C Hb2 = div(sub(mul(a45, Ha1), mul(a55, Ha2)), d2);   // Eq. (7.18)
    const C Hb3 = add(a32, add(mul(a34, Hb2), mul(a35, Hb1)));  // Eq. (7.19)
    put(25, k, Ha1);
    put(26, k, Ha2);
    put(27, k, Hb1);
    put(28, k, Hb2);
    put(29, k, Hb3);
    put(30, k, a55);  // Eq. (7.20): H_gamma1 = H55 - H52 H11 H25 / det
    put(31, k, a45);  // Eq. (7.21): H_gamma2 = H41 H12 H25 / det
    put(32, k, a44);  // Eq. (7.22): H_gamma3 = H44 - H41 H22 H14 / det
  }
}

namespace {

/// The extensible ring's orders |n| >= 2 for kLanes frequencies, summed and stored to
/// acc[q kBlock + l], q = (re, im) of the elements ww, wv, vw, vv.
inline void extensible_tile(const ExtensibleInput& in, const double* w, double* acc) {
  double a0r[kLanes], a0i[kLanes], a1r[kLanes], a1i[kLanes];
  double a2r[kLanes], a2i[kLanes], a3r[kLanes], a3i[kLanes], wl[kLanes];
  for (int l = 0; l < kLanes; ++l) {
    a0r[l] = a0i[l] = a1r[l] = a1i[l] = a2r[l] = a2i[l] = a3r[l] = a3i[l] = 0.0;
    wl[l] = w[l];
  }
  for (std::size_t i = 0; i < in.count; ++i) {
    const double* r = in.orders + i * kExtRecord;
    const double nO = r[0], fr = r[1], fi = r[2];
    const double* c = r + 4;  // c[8 e + 2 t + (0 re, 1 im)], t = K, jG, -M, jD
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {
      const double om = wl[l], wn = om + nO, wn2 = wn * wn;
      // Eq. (6.8): P_n = K + w_n (j G) + w_n^2 (-M) + omega (j D), element by element
      const double p0r = c[0] + wn * c[2] + wn2 * c[4] + om * c[6];
      const double p0i = c[1] + wn * c[3] + wn2 * c[5] + om * c[7];
      const double p1r = c[8] + wn * c[10] + wn2 * c[12] + om * c[14];
      const double p1i = c[9] + wn * c[11] + wn2 * c[13] + om * c[15];
      const double p2r = c[16] + wn * c[18] + wn2 * c[20] + om * c[22];
      const double p2i = c[17] + wn * c[19] + wn2 * c[21] + om * c[23];
      const double p3r = c[24] + wn * c[26] + wn2 * c[28] + om * c[30];
      const double p3i = c[25] + wn * c[27] + wn2 * c[29] + om * c[31];
      // X_n = P_n^-1 = adj(P_n) / det, times the ring factor f: adj(P) (f / det)
      const double dr = (p0r * p3r - p0i * p3i) - (p1r * p2r - p1i * p2i);
      const double di = (p0r * p3i + p0i * p3r) - (p1r * p2i + p1i * p2r);
      const double id = 1.0 / (dr * dr + di * di);
      const double qr = (fr * dr + fi * di) * id, qi = (fi * dr - fr * di) * id;
      a0r[l] += p3r * qr - p3i * qi;  // X(w, w) = P(v, v) / det
      a0i[l] += p3r * qi + p3i * qr;
      a1r[l] -= p1r * qr - p1i * qi;  // X(w, v) = -P(w, v) / det
      a1i[l] -= p1r * qi + p1i * qr;
      a2r[l] -= p2r * qr - p2i * qi;  // X(v, w) = -P(v, w) / det
      a2i[l] -= p2r * qi + p2i * qr;
      a3r[l] += p0r * qr - p0i * qi;  // X(v, v) = P(w, w) / det
      a3i[l] += p0r * qi + p0i * qr;
    }
  }
  for (int l = 0; l < kLanes; ++l) {
    acc[0 * kBlock + l] = a0r[l];
    acc[1 * kBlock + l] = a0i[l];
    acc[2 * kBlock + l] = a1r[l];
    acc[3 * kBlock + l] = a1i[l];
    acc[4 * kBlock + l] = a2r[l];
    acc[5 * kBlock + l] = a2i[l];
    acc[6 * kBlock + l] = a3r[l];
    acc[7 * kBlock + l] = a3i[l];
  }
}

/// The tail in powers of the real omega: sum_j c_j omega^j (Horner).
inline C tail_real(const double (*c)[2], double w) {
  C v{c[kTailPowers - 1][0], c[kTailPowers - 1][1]};
  for (int j = kTailPowers - 2; j >= 0; --j) v = add(C{c[j][0], c[j][1]}, scale(v, w));
  return v;
}

}  // namespace

void RINGTIRE_EXT_KERNEL_NAME(const ExtensibleInput& in, const double* w_in, std::size_t nw,
                              double* out) {
  alignas(64) double w[kBlock];
  for (std::size_t k = 0; k < kBlock; ++k) w[k] = w_in[k < nw ? k : nw - 1];
  for (std::size_t t = 0; t < kBlock; t += kLanes) extensible_tile(in, w + t, out + t);
  if (!in.tail) return;
  for (int e = 0; e < kExtSlots; ++e) {
    double* re = out + (2 * e) * kBlock;
    double* im = re + kBlock;
    for (std::size_t k = 0; k < kBlock; ++k) {
      const C v = tail_real(in.tail_w[e], w[k]);
      re[k] += v.r;
      im[k] += v.i;
    }
  }
}

}  // namespace ringtire::kernel
