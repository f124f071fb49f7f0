#!/usr/bin/env python3
"""Writes tests/data/design_reference.csv: the unit coordinates of small sobol, halton, morris and
saltelli designs, computed here in Python's exact integers from the published definitions, a
second implementation against which tests/sweep_sequence_design_test.cc checks sweeps/design.cc.

  Sobol': Joe & Kuo (2008), new-joe-kuo-6.21201 rows d = 2..5 (typed below), Gray-code order;
  Owen scrambling: Burley (2020) Alg. 2 with the Laine-Karras hash; seeds: SplitMix64 streams.
  Halton: radical inverse in the first primes, nested random digit shift.
  Morris (1991) trajectories, Saltelli et al. (2010) blocks A, B, AB_i.

Run: python3 scripts/design_reference.py > tests/data/design_reference.csv
"""
M64 = (1 << 64) - 1
M32 = (1 << 32) - 1

def splitmix64(x):
    x = (x + 0x9e3779b97f4a7c15) & M64
    x = ((x ^ (x >> 30)) * 0xbf58476d1ce4e5b9) & M64
    x = ((x ^ (x >> 27)) * 0x94d049bb133111eb) & M64
    return x ^ (x >> 31)

def stream_hash(seed, stream, index):
    return splitmix64(splitmix64(splitmix64(seed) ^ stream) ^ index)

# new-joe-kuo-6.21201: d, s, a, m_1..m_s
JOE_KUO = [(2, 1, 0, [1]), (3, 2, 1, [1, 3]), (4, 3, 1, [1, 3, 1]), (5, 3, 2, [1, 1, 1])]
B = 32

def directions(s, a, m):
    m = list(m)
    for j in range(s, B):
        v = m[j - s] ^ (m[j - s] << s)
        for i in range(1, s):
            if (a >> (s - 1 - i)) & 1:
                v ^= m[j - i] << i
        m.append(v)
    return [m[j] << (B - 1 - j) for j in range(B)]

V = [[1 << (B - 1 - j) for j in range(B)]] + [directions(s, a, m) for _, s, a, m in JOE_KUO]

def sobol_u32(i, d):
    g = i ^ (i >> 1)
    x, j = 0, 0
    while g:
        if g & 1:
            x ^= V[d][j]
        g >>= 1
        j += 1
    return x

def rev32(x):
    return int('{:032b}'.format(x)[::-1], 2)

def owen(x, seed):
    x = rev32(x)
    x = (x + seed) & M32
    for c in (0x6c50b47c, 0xb82f1e52, 0xc7afe638, 0x8d22f6e6):
        x ^= (x * c) & M32
    return rev32(x)

def sobol(i, d, scramble, seed):
    x = sobol_u32(i, d)
    if scramble:
        x = owen(x, stream_hash(seed, 0x50b01, d) & M32)
    return x / 2**32

PRIMES = [2, 3, 5, 7, 11]

def halton(i, d, scramble, seed):
    b = PRIMES[d]
    D, bD = 0, 1
    while bD <= M64 // b:
        bD *= b
        D += 1
    h = stream_hash(seed, 0x4a170, d)
    num = 0
    for _ in range(D):
        dig = i % b
        i //= b
        if scramble:
            orig = dig
            dig = (dig + h % b) % b
            h = splitmix64(h ^ (((orig + 1) * 0x9e3779b97f4a7c15) & M64))
        num = num * b + dig
    u = float(num) / float(bD)  # the nearest doubles, one division: as in C++
    return u

def below(h, n):
    return ((h >> 32) * n) >> 32

def morris(i, k, dims, p, seed):
    t, j = divmod(i, dims + 1)
    order = list(range(dims))
    for m in range(dims, 1, -1):
        r = below(stream_hash(seed, 0x4d6f0003, t * dims + m), m)
        order[m - 1], order[r] = order[r], order[m - 1]
    rank = order.index(k)
    l = below(stream_hash(seed, 0x4d6f0001, t * dims + k), p // 2)
    up = (stream_hash(seed, 0x4d6f0002, t * dims + k) >> 63) != 0
    start, end = (l, l + p // 2) if up else (l + p // 2, l)
    return (end if rank < j else start) / (p - 1)

def saltelli(i, k, dims, n, seed):
    block, row = divmod(i, n)
    from_b = block == 1 or (block >= 2 and block - 2 == k)
    return sobol(row, dims + k if from_b else k, True, seed)

print("design,index,u1,u2,u3")
rows = []
for i in range(8):
    rows.append(("sobol", i, [sobol(i, d, True, 1) for d in range(3)]))
for i in range(9):
    rows.append(("halton", i, [halton(i, d, True, 1) for d in range(3)]))
for i in range(8):  # r = 2 trajectories, k = 3, p = 4
    rows.append(("morris", i, [morris(i, k, 3, 4, 1) for k in range(3)]))
for i in range(16):  # N = 4, k = 2: blocks A, B, AB_1, AB_2
    rows.append(("saltelli", i, [saltelli(i, k, 2, 4, 1) for k in range(2)]))
for name, i, u in rows:
    print(name + "," + str(i) + "," + ",".join(repr(x) for x in u))
