// Fuzz target: sweep specifications (sweeps/include/ringtire/sweep/spec.h) and the plan built from them (sweeps/include/ringtire/sweep/engine.h:
// the design counted against its size limit, every quantity built, the design's extreme points
// validated). The one accepted way to refuse an input is InputError; anything else (another
// exception, a sanitizer report, a timeout, running out of memory) is a finding. Seeds:
// corpus/fuzz_sweep_spec/ and sweeps/examples/*.toml.
//
// A plan that is accepted must hold only valid points: Design::validate checks the extreme points
// only, on the grounds that every rule is monotone in each parameter. Up to kSampledPoints points
// spread over the design (the first and the last among them) are checked here as the plan's
// evaluation would see them; an invalid one aborts.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include <ringtire/params.h>
#include <ringtire/sweep/engine.h>
#include <ringtire/sweep/spec.h>

namespace {

constexpr std::size_t kSampledPoints = 64;

void check_points(const ringtire::sweeps::Plan& plan) {
  const auto& design = plan.design();
  const std::size_t n = design.size();
  const std::size_t m = std::min(n, kSampledPoints);
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t i = m == 1 ? 0 : (n - 1) * k / (m - 1);  // n < 2^32: no overflow
    const ringtire::sweeps::PointParams pt = design.point(i);
    try {
      pt.params.validate();
      if (!std::isfinite(pt.Omega_rad_s) || std::abs(pt.Omega_rad_s) > 1e4) {
        throw ringtire::InputError("Omega out of [-1e4, 1e4] rad/s");
      }
      for (const auto& q : plan.quantities()) q->validate(pt);
    } catch (const ringtire::InputError& e) {
      std::fprintf(stderr, "the plan accepted design point %zu of %zu, which is not valid: %s\n",
                   i, n, e.what());
      std::abort();
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const ringtire::sweeps::SweepSpec spec = ringtire::sweeps::parse_sweep_spec(text, "fuzz.toml");
    const ringtire::sweeps::Plan plan(spec, ringtire::sweeps::Shard{}, "fuzz");
    check_points(plan);
  } catch (const ringtire::InputError&) {
    // rejected input
  }
  return 0;
}
