#pragma once
// Parsers of the command-line value syntaxes that are not a single number: the frequency grid of
// `ringtire frf --freq` and the measured frequencies of `ringtire estimate --measured`. They take
// text and throw InputError naming the option; no file access (the fuzz harnesses call them).

#include <string>
#include <string_view>
#include <vector>

#include <ringtire/estimate.h>

namespace ringtire::cli {

/// The text without its leading and trailing blanks, tabs and carriage returns.
std::string trim(std::string_view s);

struct FrequencyGrid {
  std::vector<double> f_hz;         ///< [Hz]
  std::vector<double> omega_rad_s;  ///< the same points [rad/s]
};

/// --freq START:STOP:COUNT[:log|lin] in --freq-unit `unit` (hz or rad/s) -> both units.
/// 0 < START <= STOP <= 1e6; COUNT an integer in [1, 1e6], 1 only when START = STOP.
FrequencyGrid parse_frequency_grid(const std::string& spec, const std::string& unit);

/// --speeds FROM:TO:COUNT[:lin|log] in m/s -> the speeds [m/s], the end points as typed.
/// 0 < FROM <= TO <= max_m_s; COUNT an integer in [1, 10000], 1 only when FROM = TO.
std::vector<double> parse_speed_range(const std::string& spec, double max_m_s);

/// --measured "n:f_hz,n:f_hz,...", e.g. "0:69,5:186,6:216".
std::vector<MeasuredFrequency> parse_measured_pairs(const std::string& text);
/// A --measured CSV file's text: '#' comments, a header naming the columns n and f_hz, one row per
/// mode. `source` names the file in messages (source:LINE).
std::vector<MeasuredFrequency> parse_measured_csv(std::string_view text, const std::string& source);

/// An order n >= 0 (`where` names the option or file:line in the message).
int parse_order(const std::string& text, const std::string& where);

}  // namespace ringtire::cli
