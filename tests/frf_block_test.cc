// The batched kernels (evaluate_named_block, solver/frf_kernel_body.h) against the per-frequency
// evaluation (evaluate_named, solver/transfer.cc): a second implementation of the same equations
// (6.8)-(6.13) and (7.15)-(7.22), in-extensible and extensible ring, on every instruction-set
// path this processor runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <ringtire/frf_functions.h>
#include <ringtire/params.h>

namespace ringtire {
namespace {

/// Largest difference between two implementations of one value, relative to the value (or to the
/// function's largest value, Norm below): the kernel reorders a few products and, on the
/// AVX2/AVX-512 paths, fuses multiply-adds.
constexpr double kTolPath = 1e-13;

std::vector<double> log_grid(double from, double to, std::size_t count) {
  std::vector<double> g(count);
  for (std::size_t k = 0; k < count; ++k) {
    g[k] = from * std::pow(to / from, static_cast<double>(k) / static_cast<double>(count - 1));
  }
  return g;
}

struct Case {
  std::string preset;
  double Omega;
  bool contact;  ///< H and Case names at the contact point, else T names at (30, -60) deg
  bool tail;
  RingType ring = RingType::inextensible;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const auto& name : preset_names()) {
    for (const RingType ring : {RingType::inextensible, RingType::extensible}) {
      for (double Omega : {0.0, 150.0}) {
        out.push_back({name, Omega, true, true, ring});
        out.push_back({name, Omega, false, true, ring});
      }
      out.push_back({name, 80.0, true, false, ring});
    }
  }
  return out;
}

FrfOptions options_of(const Case& c) {
  FrfOptions o;
  o.Omega_rad_s = c.Omega;
  o.tail = c.tail;
  o.ring = c.ring;
  o.modes = 100;
  if (!c.contact) {
    o.phi_rad = 30.0 * std::numbers::pi / 180.0;
    o.phi0_rad = -60.0 * std::numbers::pi / 180.0;
  }
  return o;
}

std::vector<const FunctionInfo*> functions_of(const Case& c) {
  std::vector<const FunctionInfo*> fns;
  for (const auto& f : function_table()) {
    const bool t = f.kind == FunctionKind::free_t;
    if (c.contact ? (f.kind == FunctionKind::free_h || f.kind == FunctionKind::case_fn) : t) {
      fns.push_back(&f);
    }
  }
  return fns;
}

/// Below this frequency the free wheel's rigid-body terms, which grow as omega^-2, cancel in the
/// closed forms (7.15)-(7.22) (H_gamma1 = H55 - H52 H11 H25 / det stays finite as omega -> 0
/// while each term does not): any two implementations then differ by ulps times
/// (kConditionedFrom / omega)^2 [rad/s].
constexpr double kConditionedFrom = 30.0;

/// A function whose largest value over the grid is below this fraction of the largest of its
/// family (H/T elements, H_alpha, H_beta, H_gamma) is taken as vanishing (by symmetry: H12 at
/// Omega = 0, H_beta2 and H_beta3 of the non-rotating extensible ring, whose orders +n and -n
/// cancel): it carries rounding of its family's sums only, so its difference is measured relative
/// to the family's largest value at that frequency.
constexpr double kVanishing = 1e-9;

/// What a difference is relative to: the value itself, or the function's largest value over the
/// grid. The extensible ring's T is a sum over 2N + 1 complex orders that cancel between +n and
/// -n at speed (T12 of pirelli-heavy at 150 rad/s falls to 4e-6 of its largest at 279 rad/s), and
/// the fused multiply-adds of the AVX2/AVX-512 paths round each order differently; there the
/// agreement is stated relative to each function's largest value, the norm of the accuracy
/// contract (docs/transfer-functions.md).
enum class Norm { pointwise, function_peak };

/// Largest |a - b| / (|b| max(1, (kConditionedFrom / omega)^2)) over the values, fns.size()
/// values per frequency of the grid (|b| the family's largest for a vanishing function, or the
/// function's largest over the grid for Norm::function_peak).
double max_relative(const std::vector<cdouble>& a, const std::vector<cdouble>& b,
                    const std::vector<double>& grid, const std::vector<const FunctionInfo*>& fns,
                    Norm norm = Norm::pointwise) {
  const std::size_t nf = fns.size();
  auto family = [&](std::size_t j) { return function_family(*fns[j]); };
  std::vector<double> peak(nf, 0.0);
  for (std::size_t i = 0; i < b.size(); ++i) peak[i % nf] = std::max(peak[i % nf], std::abs(b[i]));
  std::vector<bool> vanishing(nf);
  for (std::size_t j = 0; j < nf; ++j) {
    double largest = 0.0;
    for (std::size_t q = 0; q < nf; ++q) {
      if (family(q) == family(j)) largest = std::max(largest, peak[q]);
    }
    vanishing[j] = peak[j] < kVanishing * largest;
  }
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double d = std::abs(a[i] - b[i]);
    if (d == 0.0) continue;
    const std::size_t k = i / nf, j = i % nf;
    double scale = norm == Norm::pointwise ? std::abs(b[i]) : peak[j];
    if (vanishing[j]) {
      for (std::size_t q = 0; q < nf; ++q) {
        if (family(q) == family(j)) scale = std::max(scale, std::abs(b[k * nf + q]));
      }
    }
    const double r = kConditionedFrom / grid[k];
    worst = std::max(worst, d / scale / std::max(1.0, r * r));
  }
  return worst;
}

TEST(FrfBlock, EveryPathAgreesWithThePerFrequencyEvaluation) {
  // 301 frequencies: four whole kernel blocks of 64 and a part block
  const std::vector<double> grid = log_grid(1.0, 3000.0, 301);
  for (const Case& c : cases()) {
    const FrfModel model(preset(c.preset), options_of(c));
    const auto fns = functions_of(c);
    const std::size_t nf = fns.size();
    for (Quantity q : {Quantity::receptance, Quantity::mobility, Quantity::accelerance}) {
      std::vector<cdouble> ref(grid.size() * nf);
      FrfWorkspace ws(model);
      for (std::size_t k = 0; k < grid.size(); ++k) {
        ASSERT_TRUE(evaluate_named(model, ws, grid[k], fns, q,
                                   std::span<cdouble>(ref.data() + k * nf, nf)));
      }
      for (SimdPath path : supported_simd_paths()) {
        FrfBlockWorkspace bw(model, path);
        std::vector<cdouble> got(grid.size() * nf);
        ASSERT_TRUE(evaluate_named_block(model, bw, grid, fns, q, got));
        const Norm norm = c.ring == RingType::extensible ? Norm::function_peak : Norm::pointwise;
        EXPECT_LE(max_relative(got, ref, grid, fns, norm), kTolPath)
            << c.preset << " " << to_string(c.ring) << " Omega " << c.Omega
            << (c.contact ? " contact" : " T(30, -60)") << (c.tail ? "" : " no tail") << " "
            << to_string(q) << " path " << to_string(path);
      }
    }
  }
}

TEST(FrfBlock, ThePathsAgreeWithEachOther) {
  const std::vector<double> grid = log_grid(0.5, 6000.0, 200);
  for (const RingType ring : {RingType::inextensible, RingType::extensible}) {
    const Case c{"bohm", 150.0, true, true, ring};
    const FrfModel model(preset(c.preset), options_of(c));
    const auto fns = functions_of(c);
    std::vector<cdouble> generic(grid.size() * fns.size());
    FrfBlockWorkspace gw(model, SimdPath::generic);
    ASSERT_TRUE(evaluate_named_block(model, gw, grid, fns, Quantity::receptance, generic));
    for (SimdPath path : supported_simd_paths()) {
      FrfBlockWorkspace bw(model, path);
      std::vector<cdouble> got(generic.size());
      ASSERT_TRUE(evaluate_named_block(model, bw, grid, fns, Quantity::receptance, got));
      const Norm norm = ring == RingType::extensible ? Norm::function_peak : Norm::pointwise;
      EXPECT_LE(max_relative(got, generic, grid, fns, norm), kTolPath)
          << to_string(ring) << " " << to_string(path);
    }
  }
}

TEST(FrfBlock, AResultDoesNotDependOnItsPlaceInTheBlock) {
  // The same frequency alone, first of a block, and last of a part block: bit for bit.
  for (const RingType ring : {RingType::inextensible, RingType::extensible}) {
    const Case c{"bohm", 100.0, true, true, ring};
    const FrfModel model(preset(c.preset), options_of(c));
    const auto fns = functions_of(c);
    const std::size_t nf = fns.size();
    std::vector<double> grid = log_grid(10.0, 2000.0, 70);
    for (SimdPath path : supported_simd_paths()) {
      FrfBlockWorkspace bw(model, path);
      std::vector<cdouble> all(grid.size() * nf), one(nf);
      ASSERT_TRUE(evaluate_named_block(model, bw, grid, fns, Quantity::receptance, all));
      for (std::size_t k : {std::size_t{0}, std::size_t{63}, std::size_t{64}, std::size_t{69}}) {
        ASSERT_TRUE(evaluate_named_block(model, bw, std::span<const double>(&grid[k], 1), fns,
                                         Quantity::receptance, one));
        for (std::size_t i = 0; i < nf; ++i) {
          EXPECT_EQ(one[i], all[k * nf + i])
              << fns[i]->name << " at " << k << " " << to_string(ring) << " " << to_string(path);
        }
      }
    }
  }
}

TEST(FrfBlock, TheDeterminantsTakeThePerFrequencyPath) {
  // in-extensible: bit for bit the per-frequency values; extensible: from the T whose orders
  // |n| >= 2 the kernel sums, within each term's rounding
  const std::vector<double> grid = log_grid(5.0, 3000.0, 90);
  FrfOptions o;
  o.ring = RingType::extensible;
  o.Omega_rad_s = 120.0;
  o.modes = 60;
  for (const auto& opt : {o, FrfOptions{}}) {
    const FrfModel model(preset("bohm"), opt);
    std::vector<const FunctionInfo*> fns = {find_function("H22"), find_function("Hb1"),
                                            find_function("det"), find_function("det_alpha")};
    const std::size_t nf = fns.size();
    FrfWorkspace ws(model);
    FrfBlockWorkspace bw(model);
    std::vector<cdouble> got(grid.size() * nf), ref(grid.size() * nf);
    ASSERT_TRUE(evaluate_named_block(model, bw, grid, fns, Quantity::mobility, got));
    for (std::size_t k = 0; k < grid.size(); ++k) {
      ASSERT_TRUE(evaluate_named(model, ws, grid[k], fns, Quantity::mobility,
                                 std::span<cdouble>(ref.data() + k * nf, nf)));
    }
    if (opt.ring == RingType::inextensible) {
      EXPECT_EQ(got, ref);
    } else {
      EXPECT_LE(max_relative(got, ref, grid, fns, Norm::function_peak), kTolPath);
    }
  }
}

TEST(FrfBlock, ANonFiniteValueIsReported) {
  // omega = 0: the free wheel's rigid-body rotation makes the n = 0 block singular.
  const FrfModel model(preset("bohm"), FrfOptions{});
  const std::vector<const FunctionInfo*> fns = {find_function("H11")};
  FrfWorkspace ws(model);
  cdouble ref;
  const double grid[3] = {10.0, 0.0, 20.0};
  ASSERT_FALSE(evaluate_named(model, ws, 0.0, fns, Quantity::receptance, std::span(&ref, 1)));
  for (SimdPath path : supported_simd_paths()) {
    FrfBlockWorkspace bw(model, path);
    std::vector<cdouble> got(3);
    EXPECT_FALSE(evaluate_named_block(model, bw, grid, fns, Quantity::receptance, got))
        << to_string(path);
    EXPECT_TRUE(std::isfinite(got[0].real()) && std::isfinite(got[2].real()));
  }
}

TEST(FrfBlock, TheEnvironmentPicksAPathAndAnUnknownOneIsAnError) {
  EXPECT_EQ(supported_simd_paths().front(), SimdPath::generic);
  EXPECT_EQ(parse_simd_path("generic"), SimdPath::generic);
  EXPECT_THROW(parse_simd_path("sse9"), InputError);
  try {
    parse_simd_path("avx1024");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("RINGTIRE_SIMD"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("generic, avx2, avx512"), std::string::npos);
  }
}

}  // namespace
}  // namespace ringtire
