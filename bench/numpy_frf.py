#!/usr/bin/env python3
"""The 15 transfer functions of a speed sweep in plain NumPy: the baseline of `ringtire bench`.

What an engineer would write from the thesis (Gong 1993, Ch. 4, 6, 7) to sweep the in-extensible
ring at the contact point: the modal receptances of Eq. (6.8) with the damping of Eq. (4.9),
summed as Eq. (6.11) for n = 0..N (no tail), the Case I/II/III closed forms (7.15)-(7.22).
Vectorised by broadcasting over (speed, frequency, n) in blocks of speeds, the speed-independent
parts hoisted; the results of the whole sweep kept as one complex128 array per function and,
with --output, saved as one .npz file.

    python3 numpy_frf.py --speeds 500 --frequencies 2000 --modes 100 --output out.npz

The tire is the bohm preset (Table 3.1 of the thesis, ringtire's built-in default).
"""
import argparse
import time

import numpy as np

# Table 3.1 (the bohm preset)
R, b, rhoA, m_wheel, Ir = 0.273, 0.075, 1.59, 10.0, 0.25
EI, kw, kv, p0, lam = 0.706, 7.63e5, 1.30e5, 1.25e5, 0.05

FUNCTIONS = ["H11", "H12", "H22", "H14", "H25", "H33", "H44",
             "Ha1", "Ha2", "Hb1", "Hb2", "Hb3", "Hg1", "Hg2", "Hg3"]


def modal(n, Omega):
    """Section 4.2 (non-rotating frame): m'_n, g'_n, k'_n; n broadcasts against Omega."""
    n2 = n * n
    one_m_n2 = 1.0 - n2
    s0 = p0 * b / R + rhoA * Omega ** 2          # sigma0 A / R^2, Eq. (2.9)
    pb = p0 * b / R                              # follower pressure term
    m = rhoA * (1.0 + n2)
    g = 2.0 * n * rhoA * Omega * (n2 - 1.0)
    k = ((EI / R ** 4 * n2 + s0) * one_m_n2 ** 2 - pb * one_m_n2 + kv + kw * n2
         - rhoA * Omega ** 2 * one_m_n2 ** 2)
    return m, g, k


def sweep(Omegas, omega, N, block):
    piR = np.pi * R
    s = 1j * omega                                # (F,)
    n = np.arange(2, N + 1, dtype=float)          # orders n >= 2
    out = {f: np.empty((Omegas.size, omega.size), complex) for f in FUNCTIONS}
    # speed-independent: the wheel (Section 4.2) and the n = 0, 1 masses
    mr, kr, k0r = Ir / (2 * piR), kv * R * R, -kv * R
    ma, ka, k12 = m_wheel / piR, kw + kv, kw + kv
    cr, ca = 2 * lam * np.sqrt(mr * kr), 2 * lam * np.sqrt(ma * ka)
    for i0 in range(0, Omegas.size, block):
        Om = Omegas[i0:i0 + block, None, None]    # (S, 1, 1)
        m, g, k = modal(n[None, None, :], Om)     # (S, 1, N-1)
        c = 2 * lam * np.sqrt(m * np.maximum(k, 0.0))
        ss = s[None, :, None]
        d = m * ss * ss + c * ss + k              # (S, F, N-1), Eq. (6.8)
        q = d * d + (g * ss) ** 2
        t11 = d / q
        t12 = -g * ss / q
        S11 = t11.sum(axis=2)
        S12 = (n * t12).sum(axis=2)
        S22 = (n * n * t11).sum(axis=2)
        sv = s[None, :]
        Om2 = Omegas[i0:i0 + block, None]
        m0, _, k0 = modal(0.0, Om2)
        c0 = 2 * lam * np.sqrt(m0 * np.maximum(k0, 0.0))
        d0 = m0 * sv * sv + c0 * sv + k0
        dr = mr * sv * sv + cr * sv + kr
        det0 = d0 * dr - k0r * k0r
        r011, r013, r033 = dr / det0, -k0r / det0, d0 / det0
        m1, _, k1 = modal(1.0, Om2)
        c1 = 2 * lam * np.sqrt(m1 * np.maximum(k1, 0.0))
        d1 = m1 * sv * sv + c1 * sv + k1
        da = ma * sv * sv + ca * sv + ka
        det1 = d1 * da - k12 * k12
        r111, r114, r133 = da / det1, k12 / det1, d1 / det1
        S11 = S11 + r111                          # the n = 1 ring term
        S22 = S22 + r111
        # Eq. (6.11) at phi = phi0 = -90 deg (sin = -1, cos = 0)
        H = {}
        H[1, 1] = (0.5 * r011 + S11) / piR
        H[1, 2] = -S12 / piR
        H[2, 1] = S12 / piR
        H[2, 2] = S22 / piR
        t14 = r114 / piR
        H[1, 4] = t14                             # -t14 sin(phi)
        H[2, 5] = -t14                            # t14 sin(phi)
        H[3, 1] = r013 / (2 * piR)
        H[3, 3] = r033 / (2 * piR)
        H[4, 1] = t14                             # -t14 sin(phi0)
        H[5, 2] = -t14                            # t14 sin(phi0)
        H[4, 4] = r133 / piR
        H[5, 5] = r133 / piR
        det = H[1, 1] * H[2, 2] - H[1, 2] * H[2, 1]
        Ha1 = H[5, 2] * H[1, 1] / det                         # Eq. (7.15)
        Ha2 = -H[4, 1] * H[1, 2] / det                        # Eq. (7.16)
        a32 = -H[3, 1] * H[1, 2] / det                        # Eq. (7.14)
        a34 = -H[3, 1] * H[2, 2] * H[1, 4] / det
        a35 = H[3, 1] * H[1, 2] * H[2, 5] / det
        a44 = H[4, 4] - H[4, 1] * H[2, 2] * H[1, 4] / det
        a45 = H[4, 1] * H[1, 2] * H[2, 5] / det
        a54 = H[5, 2] * H[2, 1] * H[1, 4] / det
        a55 = H[5, 5] - H[5, 2] * H[1, 1] * H[2, 5] / det
        d2 = a44 * a55 - a45 * a54
        Hb1 = (a54 * Ha2 - a44 * Ha1) / d2                    # Eq. (7.17)
        Hb2 = (a45 * Ha1 - a55 * Ha2) / d2                    # Eq. (7.18)
        Hb3 = a32 + a34 * Hb2 + a35 * Hb1                     # Eq. (7.19)
        values = {"H11": H[1, 1], "H12": H[1, 2], "H22": H[2, 2], "H14": H[1, 4],
                  "H25": H[2, 5], "H33": H[3, 3], "H44": H[4, 4], "Ha1": Ha1, "Ha2": Ha2,
                  "Hb1": Hb1, "Hb2": Hb2, "Hb3": Hb3, "Hg1": a55, "Hg2": a45, "Hg3": a44}
        for f in FUNCTIONS:
            out[f][i0:i0 + block] = values[f]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--speeds", type=int, default=500, help="speeds 0..200 rad/s")
    ap.add_argument("--frequencies", type=int, default=2000, help="log grid 1..3000 rad/s")
    ap.add_argument("--modes", type=int, default=100, help="N, the highest order summed")
    ap.add_argument("--block", type=int, default=8, help="speeds per broadcast block")
    ap.add_argument("--output", help="save the results (.npz)")
    a = ap.parse_args()
    Omegas = np.linspace(0.0, 200.0, a.speeds)
    omega = np.geomspace(1.0, 3000.0, a.frequencies)
    t0 = time.perf_counter()
    out = sweep(Omegas, omega, a.modes, a.block)
    if a.output:
        np.savez(a.output, omega_rad_s=omega, Omega_rad_s=Omegas, **out)
    print(f"numpy_frf: {a.speeds} x {a.frequencies} points, N = {a.modes}: "
          f"{time.perf_counter() - t0:.3f} s")


if __name__ == "__main__":
    main()
