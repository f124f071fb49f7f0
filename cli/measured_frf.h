#pragma once
// Measured transfer functions for `ringtire fit`. Every measured FRF enters through
// load_measured_frf(), whatever the file format; today that is CSV:
//
//   # comment lines
//   f_hz,re,im                          (or the layout of `ringtire frf --format csv`:
//   10,-1.2e-05,3.4e-07                  f_hz,omega_rad_s,H22_re,H22_im,...; the columns
//   ...                                  NAME_re, NAME_im of the function are read)
//
// f_hz in Hz (> 0), re and im in the unit of the function and quantity (m/N for a receptance
// H22, N/m for Hb1, ...). The parser is part of the parsers library (no file access; the fuzz
// harness tests/fuzz/fuzz_measured_frf.cc calls it); load_measured_frf() is in cli/common.cc,
// beside the reader that records every input file of a run.

#include <string>
#include <string_view>

#include <ringtire/fit.h>

namespace ringtire::cli {

/// Parses the text of a measured-FRF CSV file for function `function`; `source` names the file
/// in messages ("FILE:LINE: ..."). InputError for a missing header, a malformed or non-finite
/// number, a frequency outside (0, 1e6] Hz, or no data row.
MeasuredFrf parse_measured_frf_csv(std::string_view text, const std::string& source,
                                   const std::string& function);

/// Reads the measured FRF (the one entry of every file format) of `function` from the file at
/// `path` (InputError naming the file when it cannot be read or parsed).
MeasuredFrf load_measured_frf(const std::string& path, const std::string& function);

}  // namespace ringtire::cli
