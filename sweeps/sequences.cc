#include <ringtire/sweep/sequences.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/random/detail/sobol_table.hpp>

namespace ringtire::sweeps {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

using SobolTable = boost::random::detail::qrng_tables::sobol;
static_assert(SobolTable::max_dimension == kSobolMaxDimensions);

constexpr unsigned kBits = 32;

/// The direction numbers V_{d,j} = m_{d,j} 2^(32 - j), j = 1..32, of every dimension, built once
/// (thread-safe static) from the primitive polynomials and initial m of the table.
const std::vector<std::array<std::uint32_t, kBits>>& directions() {
  static const std::vector<std::array<std::uint32_t, kBits>> table = [] {
    std::vector<std::array<std::uint32_t, kBits>> v(kSobolMaxDimensions);
    // Dimension 1: m_j = 1 for every j (the van der Corput sequence).
    for (unsigned j = 0; j < kBits; ++j) v[0][j] = std::uint32_t{1} << (kBits - 1 - j);
    for (unsigned d = 1; d < kSobolMaxDimensions; ++d) {
      // Boost stores the polynomial x^s + a_1 x^(s-1) + ... + a_(s-1) x + 1 with its leading and
      // constant terms; Joe & Kuo's a is the s - 1 bits between them.
      const unsigned poly = SobolTable::polynomial(d - 1);
      unsigned s = 0;
      while ((poly >> (s + 1)) != 0) ++s;
      std::array<std::uint64_t, kBits> m{};
      for (unsigned j = 0; j < s && j < kBits; ++j) m[j] = SobolTable::minit(d - 1, j);
      // Joe & Kuo (2008) Eq. (3) / Bratley & Fox (1988):
      // m_j = 2 a_1 m_(j-1) ^ 4 a_2 m_(j-2) ^ ... ^ 2^(s-1) a_(s-1) m_(j-s+1) ^ 2^s m_(j-s) ^
      // m_(j-s).
      for (unsigned j = s; j < kBits; ++j) {
        std::uint64_t mj = m[j - s] ^ (m[j - s] << s);
        for (unsigned i = 1; i < s; ++i) {
          const unsigned a_i = (poly >> (s - i)) & 1U;
          if (a_i) mj ^= m[j - i] << i;
        }
        m[j] = mj;
      }
      for (unsigned j = 0; j < kBits; ++j) {
        v[d][j] = static_cast<std::uint32_t>(m[j] << (kBits - 1 - j));
      }
    }
    return v;
  }();
  return table;
}

std::uint32_t reverse_bits(std::uint32_t x) {
  x = ((x >> 1) & 0x55555555U) | ((x & 0x55555555U) << 1);
  x = ((x >> 2) & 0x33333333U) | ((x & 0x33333333U) << 2);
  x = ((x >> 4) & 0x0F0F0F0FU) | ((x & 0x0F0F0F0FU) << 4);
  x = ((x >> 8) & 0x00FF00FFU) | ((x & 0x00FF00FFU) << 8);
  return (x >> 16) | (x << 16);
}

/// Streams of stream_hash() used here (the designs use small stream numbers).
constexpr std::uint64_t kSobolSeedStream = 0x50b01;
constexpr std::uint64_t kHaltonSeedStream = 0x4a170;

/// [0, 1) from a fraction of 2^64 whose double rounds to 1: the largest double below 1.
double below_one(double u) { return u < 1.0 ? u : std::nextafter(1.0, 0.0); }

}  // namespace

std::uint64_t stream_hash(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  return splitmix64(splitmix64(splitmix64(seed) ^ stream) ^ index);
}

std::uint32_t sobol_u32(std::uint64_t index, unsigned dim) {
  if (dim >= kSobolMaxDimensions) {
    throw std::invalid_argument("sobol_u32: dimension " + std::to_string(dim) +
                                " is beyond the table's " + std::to_string(kSobolMaxDimensions));
  }
  if (index >> kBits) {
    throw std::invalid_argument("sobol_u32: index " + std::to_string(index) + " >= 2^32");
  }
  // Antonov & Saleev (1979): point i is the XOR of the direction numbers of the bits of the
  // Gray code i ^ (i >> 1).
  const auto& v = directions()[dim];
  std::uint64_t g = index ^ (index >> 1);
  std::uint32_t x = 0;
  for (unsigned j = 0; g != 0; ++j, g >>= 1) {
    if (g & 1U) x ^= v[j];
  }
  return x;
}

std::uint32_t owen_scramble_u32(std::uint32_t x, std::uint32_t seed) {
  // Burley (2020) Alg. 2 (nested_uniform_scramble) with the Laine-Karras hash of Alg. 1 (its
  // improved constants): in reversed bit order a change of a bit moves only higher bits, so
  // digit j of the result depends on the digits 1..j of x only.
  x = reverse_bits(x);
  x += seed;
  x ^= x * 0x6c50b47cU;
  x ^= x * 0xb82f1e52U;
  x ^= x * 0xc7afe638U;
  x ^= x * 0x8d22f6e6U;
  return reverse_bits(x);
}

double sobol_point(std::uint64_t index, unsigned dim, bool scramble, std::uint64_t seed) {
  std::uint32_t x = sobol_u32(index, dim);
  if (scramble) {
    x = owen_scramble_u32(x, static_cast<std::uint32_t>(stream_hash(seed, kSobolSeedStream, dim)));
  }
  return static_cast<double>(x) * 0x1.0p-32;  // exact: 32 bits fit a double
}

unsigned nth_prime(unsigned k) {
  if (k >= 1000) throw std::invalid_argument("nth_prime: k = " + std::to_string(k) + " >= 1000");
  unsigned found = 0;
  for (unsigned p = 2;; ++p) {
    bool prime = true;
    for (unsigned q = 2; q * q <= p; ++q) {
      if (p % q == 0) {
        prime = false;
        break;
      }
    }
    if (prime && found++ == k) return p;
  }
}

double halton_point(std::uint64_t index, unsigned dim, bool scramble, std::uint64_t seed) {
  const std::uint64_t b = nth_prime(dim);
  // D digits with b^D <= 2^64 - 1: the radical inverse as the integer sum d_j b^(D-1-j) over
  // b^D, converted to double once (Halton 1960).
  unsigned D = 0;
  std::uint64_t bD = 1;
  while (bD <= UINT64_MAX / b) {
    bD *= b;
    ++D;
  }
  std::uint64_t h = stream_hash(seed, kHaltonSeedStream, dim);
  std::uint64_t i = index;
  std::uint64_t numerator = 0;
  for (unsigned j = 0; j < D; ++j) {
    std::uint64_t d = i % b;
    i /= b;
    if (scramble) {
      // The shift of digit j is a hash of the digits before it (h), so that points that share
      // them share the shift: nested, and a bijection of each elementary interval's sub-intervals.
      const std::uint64_t original = d;
      d = (d + h % b) % b;
      h = splitmix64(h ^ ((original + 1) * 0x9e3779b97f4a7c15ULL));
    }
    numerator = numerator * b + d;  // Horner: d_0 b^(D-1) + d_1 b^(D-2) + ...
  }
  return below_one(static_cast<double>(numerator) / static_cast<double>(bD));
}

}  // namespace ringtire::sweeps
