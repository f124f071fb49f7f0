#pragma once
// Measured transfer functions for `ringtire fit`. Every measured FRF enters through
// load_measured_frf(), whatever the file format: CSV or Universal File Format dataset 58/58b.
//
// CSV:
//   # comment lines
//   f_hz,re,im                          (or the layout of `ringtire frf --format csv`:
//   10,-1.2e-05,3.4e-07                  f_hz,omega_rad_s,H22_re,H22_im,...; the columns
//   ...                                  NAME_re, NAME_im of the function are read)
//
// f_hz in Hz (> 0), re and im in the unit of the function and quantity (m/N for a receptance
// H22, N/m for Hb1, ...).
//
// UFF 58/58b (sweeps/include/ringtire/uff58.h): a complex dataset of function type 4 (FRF) or 0
// (general), abscissa in Hz; FILE#K takes dataset K of the file (the numbers `ringtire uff-read`
// lists), FILE alone its only dataset 58, or of several the one whose response and reference
// nodes and directions are those ringtire writes for the function (docs/exchange.md). The values
// are taken as SI; where the record states its data types (displacement, velocity, acceleration
// over force, ...) they must be those of the function and --quantity. A 0 Hz point (the DC line
// of a measured spectrum) is left out. The parsers is part of the parsers library (no file access;
// the fuzz harness tests/fuzz/fuzz_measured_frf.cc calls it); load_measured_frf() is in
// cli/common.cc, beside the reader that records every input file of a run.

#include <string>
#include <string_view>

#include <ringtire/fit.h>
#include <ringtire/transfer.h>

namespace ringtire::cli {

/// Parses the text of a measured-FRF CSV file for function `function`; `source` names the file
/// in messages ("FILE:LINE: ..."). InputError for a missing header, a malformed or non-finite
/// number, a frequency outside (0, 1e6] Hz, or no data row.
MeasuredFrf parse_measured_frf_csv(std::string_view text, const std::string& source,
                                   const std::string& function);

/// Whether a file's bytes are a Universal File Format file: the first non-blank line is the
/// dataset delimiter "    -1".
bool looks_like_uff(std::string_view bytes);

/// Parses the bytes of a UFF file for `function` as `quantity`; `dataset` is the dataset number K
/// of FILE#K, 0 for none. InputError naming the source and the dataset for a file without a
/// suitable dataset 58, a real or non-FRF dataset, units of another quantity, a frequency outside
/// [0, 1e6] Hz or a non-finite value.
MeasuredFrf parse_measured_frf_uff(std::string_view bytes, const std::string& source,
                                   const std::string& function, Quantity quantity,
                                   std::size_t dataset);

/// Reads the measured FRF (the one entry of every file format) of `function` from the file at
/// `path` as `quantity`: CSV, or UFF 58 when the file's content is (a path FILE#K that is not
/// itself a file takes dataset K of FILE). InputError naming the file when it cannot be read or
/// parsed.
MeasuredFrf load_measured_frf(const std::string& path, const std::string& function,
                              Quantity quantity);

}  // namespace ringtire::cli
