// Fuzz target: the measured frequencies of `ringtire estimate --measured` (cli/parsers.h), the
// same bytes as the option text ("n:f_hz,...") and as the text of a CSV file. The one accepted
// way to refuse an input is InputError; anything else is a finding, and so is an accepted mode
// outside the documented ranges (order 0..kMaxModeOrder, frequency in (0, 1e5] Hz).
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "cli/parsers.h"
#include <ringtire/modes.h>
#include <ringtire/params.h>

namespace {
void check(const std::vector<ringtire::MeasuredFrequency>& modes) {
  if (modes.empty()) std::abort();
  for (const auto& m : modes) {
    const bool order_ok = m.n >= 0 && m.n <= ringtire::kMaxModeOrder;
    if (!order_ok || !(m.f_hz > 0.0) || !(m.f_hz <= 1e5)) std::abort();
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    check(ringtire::cli::parse_measured_pairs(text));
  } catch (const ringtire::InputError&) {
    // rejected input
  }
  try {
    check(ringtire::cli::parse_measured_csv(std::string_view(text), "fuzz.csv"));
  } catch (const ringtire::InputError&) {
    // rejected input
  }
  return 0;
}
