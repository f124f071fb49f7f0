// Fuzz target: the frequency grid of `ringtire frf --freq` (cli/parsers.h). The first byte picks
// the unit (even: Hz, odd: rad/s), the rest is the START:STOP:COUNT[:log|lin] text. The one
// accepted way to refuse an input is InputError; anything else is a finding, and so is a grid
// that breaks the documented contract (size COUNT, positive finite frequencies, both units).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <numbers>
#include <string>

#include "cli/parsers.h"
#include <ringtire/params.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string unit = (data[0] & 1) == 0 ? "Hz" : "rad/s";
  const std::string spec(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    const ringtire::cli::FrequencyGrid g = ringtire::cli::parse_frequency_grid(spec, unit);
    if (g.f_hz.empty() || g.f_hz.size() != g.omega_rad_s.size() || g.f_hz.size() > 1000000) {
      std::abort();
    }
    for (std::size_t i = 0; i < g.f_hz.size(); ++i) {
      const double f = g.f_hz[i], w = g.omega_rad_s[i];
      if (!(std::isfinite(f) && f > 0.0 && std::isfinite(w) && w > 0.0)) std::abort();
      // the two units describe one frequency: w = 2 pi f to rounding
      if (std::abs(w - 2.0 * std::numbers::pi * f) > 1e-12 * w) std::abort();
    }
  } catch (const ringtire::InputError&) {
    // rejected input
  }
  return 0;
}
