// Fuzz target: parameter files (solver/include/ringtire/params.h) on top of the preset "bohm". The one
// accepted way to refuse an input is InputError; anything else is a finding.
#include <cstdint>
#include <string_view>

#include <ringtire/params.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const ringtire::TireParams base = ringtire::preset("bohm");
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const ringtire::TireParams p = ringtire::parse_params_toml(text, "fuzz.toml", base);
    p.validate();  // what the parser returns must be valid
  } catch (const ringtire::InputError&) {
    // rejected input
  }
  return 0;
}
