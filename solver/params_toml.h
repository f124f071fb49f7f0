#pragma once
// Parameter files in TOML: flat `KEY = VALUE` pairs with the keys of param_table(), optionally
// `preset = "NAME"` as the starting point. Parsing only: the caller reads the file.
//
//   # pirelli-light with a softer sidewall
//   preset = "pirelli-light"
//   kw = 1.0e6      # N/m^2
//   lambda = 0.03

#include <string_view>

#include "solver/params.h"

namespace ringtire {

/// Parses TOML text into parameters, starting from `base` (or from the file's own `preset`).
/// `source_name` (a file path) prefixes every error with "FILE:LINE:". Unknown keys, non-numeric
/// values and out-of-range values throw InputError naming key, value, unit and range.
TireParams parse_params_toml(std::string_view text, std::string_view source_name,
                             const TireParams& base);

}  // namespace ringtire
