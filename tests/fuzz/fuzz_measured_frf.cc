// Fuzz target: the measured-FRF file of `ringtire fit --measured FUNCTION=FILE`
// (cli/measured_frf.h), read for the function H22 as a receptance: a Universal File Format
// dataset 58/58b (sweeps/uff58.cc) when it starts with the delimiter "    -1", else CSV
// (columns f_hz,re,im or f_hz,H22_re,H22_im).
// The one accepted way to refuse an input is InputError; anything else is a finding, and so is
// an accepted file with no point, a frequency outside (0, 1e6] Hz or a value that is not finite.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "cli/measured_frf.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const ringtire::MeasuredFrf m =
        ringtire::cli::looks_like_uff(text)
            ? ringtire::cli::parse_measured_frf_uff(text, "fuzz.uff", "H22",
                                                    ringtire::Quantity::receptance, 0)
            : ringtire::cli::parse_measured_frf_csv(std::string_view(text), "fuzz.csv", "H22");
    if (m.f_hz.empty() || m.f_hz.size() != m.value.size()) std::abort();
    for (std::size_t k = 0; k < m.f_hz.size(); ++k) {
      if (!(m.f_hz[k] > 0.0) || !(m.f_hz[k] <= 1e6)) std::abort();
      if (!std::isfinite(m.value[k].real()) || !std::isfinite(m.value[k].imag())) std::abort();
    }
  } catch (const ringtire::InputError&) {
    // rejected input
  }
  return 0;
}
