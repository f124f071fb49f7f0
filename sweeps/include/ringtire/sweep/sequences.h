#pragma once
// Low-discrepancy sequences and the platform-independent random streams of the designs.
//
//   Sobol' (1967) in Gray-code order (Antonov & Saleev 1979), direction numbers of Joe & Kuo
//   (2008), file new-joe-kuo-6.21201, as shipped by Boost (boost/random/detail/sobol_table.hpp);
//   optional nested uniform (Owen 1995) scrambling by the hash-based Laine-Karras permutation of
//   Burley (2020), "Practical Hash-based Owen Scrambling", J. Comput. Graph. Tech. 9(4).
//   Halton (1960) in the first primes, optionally scrambled by a nested random digit shift: digit
//   j of the radical inverse is shifted (mod the base) by a hash of the seed, the dimension and
//   the digits before it, which keeps every elementary interval's point count (Owen 1995's
//   nested scrambling with cyclic digit permutations).
// Every value is computed from its index with integer arithmetic, then converted to double once,
// so that a design is the same bits on every platform.

#include <cstdint>

namespace ringtire::sweeps {

/// SplitMix64 (Steele, Lea & Flood 2014) of (seed, stream, index): the random stream of every
/// design, the same on every platform.
std::uint64_t stream_hash(std::uint64_t seed, std::uint64_t stream, std::uint64_t index);

/// Dimensions of the Sobol' table (Boost's cut of new-joe-kuo-6.21201).
inline constexpr unsigned kSobolMaxDimensions = 3667;

/// The 32-bit Sobol' point `index` (< 2^32, Gray-code order) in dimension `dim`
/// (0-based, < kSobolMaxDimensions): the binary fraction x / 2^32, unscrambled.
std::uint32_t sobol_u32(std::uint64_t index, unsigned dim);

/// Burley (2020) Alg. 2: the nested uniform scramble of the 32-bit binary fraction x (bit 31 is
/// the first binary digit): each digit is flipped by a hash of `seed` and the digits before it.
std::uint32_t owen_scramble_u32(std::uint32_t x, std::uint32_t seed);

/// The Sobol' point in [0, 1): unscrambled, or Owen-scrambled with a per-dimension seed drawn
/// from stream_hash(seed, ...).
double sobol_point(std::uint64_t index, unsigned dim, bool scramble, std::uint64_t seed);

/// The k-th prime (k = 0: 2), the Halton base of dimension k (k < 1000).
unsigned nth_prime(unsigned k);

/// The Halton point in [0, 1): the radical inverse of `index` in base nth_prime(dim), plain or
/// with the nested random digit shift of seed `seed`.
double halton_point(std::uint64_t index, unsigned dim, bool scramble, std::uint64_t seed);

}  // namespace ringtire::sweeps
