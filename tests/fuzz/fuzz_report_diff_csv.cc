// Fuzz target: the comparison of two report CSV files (reports/diff.h). The input is cut into the
// baseline and the new text at its first NUL byte (the seeds are written that way), or into
// halves when it holds none. diff_csv reports malformed CSV as a regression and throws nothing;
// InputError is accepted as a refusal all the same, anything else is a finding, and so is a
// verdict outside the documented ones.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "reports/diff.h"
#include <ringtire/params.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = input.find('\0');
  const std::size_t cut = nul == std::string::npos ? size / 2 : nul;
  const std::string baseline = input.substr(0, cut);
  const std::string fresh = input.substr(nul == std::string::npos ? cut : cut + 1);
  try {
    const ringtire::report::FileDiff d =
        ringtire::report::diff_csv("fig.csv", baseline, fresh, ringtire::report::DiffOptions{});
    const bool known = d.status == "same" || d.status == "within tolerance" ||
                       d.status == "REGRESSION";
    if (!known || d.regression != (d.status == "REGRESSION")) std::abort();
  } catch (const ringtire::InputError&) {
    // rejected input
  }
  return 0;
}
