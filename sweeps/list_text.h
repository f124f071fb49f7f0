#pragma once
// The comma-separated lists of the quantity options ("H11,H22", "EI,kw"): the TOML arrays of a
// spec arrive as such text (QuantityOptions::text).

#include <string>
#include <vector>

namespace ringtire::sweeps {

/// "a,b,,c" -> {"a", "b", "", "c"}: every item, empty ones included (the caller names what is
/// wrong with an item).
inline std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t c = text.find(',', start);
    out.push_back(text.substr(start, c == std::string::npos ? std::string::npos : c - start));
    if (c == std::string::npos) break;
    start = c + 1;
  }
  return out;
}

}  // namespace ringtire::sweeps
