#pragma once
// Checked reading of a TOML number as a double, for every TOML reader (parameter files, sweep
// specs): a float, or an integer that a double holds exactly. An integer beyond 2^53 (decimal or
// hex, such as 9007199254740993 or 0x7fffffffffffffff) would silently become another number, so
// it is refused with the reason instead.

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <toml++/toml.h>

namespace ringtire {

/// Largest integer magnitude that converts to a double exactly, 2^53.
inline constexpr std::int64_t kMaxExactTomlInteger = std::int64_t{1} << 53;

/// The node's value as a double, or nullopt with `problem` saying why: "not a number", or the
/// inexact integer, or a non-finite float.
inline std::optional<double> toml_double(const toml::node& node, std::string& problem) {
  if (const auto* i = node.as_integer()) {
    const std::int64_t v = i->get();
    if (v > kMaxExactTomlInteger || v < -kMaxExactTomlInteger) {
      problem = "the integer " + std::to_string(v) +
                " cannot be held exactly by a double (|value| > 2^53 = 9007199254740992); "
                "write it as a floating-point number such as 9.0e15";
      return std::nullopt;
    }
    return static_cast<double>(v);
  }
  if (const auto* f = node.as_floating_point()) {
    const double v = f->get();
    if (!std::isfinite(v)) {
      problem = std::string("the value ") + (std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf") +
                " is not finite";
      return std::nullopt;
    }
    return v;
  }
  problem = "not a number";
  return std::nullopt;
}

}  // namespace ringtire
