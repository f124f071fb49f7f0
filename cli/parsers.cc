#include "cli/parsers.h"

#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>

#include <ringtire/modes.h>
#include <ringtire/params.h>
#include <ringtire/sweep/spec.h>

namespace ringtire::cli {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kMaxGridFrequency = 1e6;  // [Hz or rad/s, as given]
constexpr double kMaxGridCount = 1e6;
constexpr double kMaxMeasuredHz = 1e5;
constexpr double kMaxSpeedCount = 1e4;  // speeds of --speeds

std::string text(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

double parse_hz(const std::string& t, const std::string& where) {
  double f = 0.0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), f);
  if (t.empty() || ec != std::errc() || ptr != t.data() + t.size()) {
    throw InputError(where + ": frequency '" + t + "' is not a number of Hz");
  }
  if (!(f > 0.0) || !(f <= kMaxMeasuredHz)) {
    throw InputError(where + ": frequency " + t + " Hz is out of range: allowed (0, 1e5] Hz");
  }
  return f;
}

/// "a:b:c" -> {"a", "b", "c"}.
std::vector<std::string> split_colons(const std::string& spec) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t c = spec.find(':', start);
    parts.push_back(spec.substr(start, c == std::string::npos ? std::string::npos : c - start));
    if (c == std::string::npos) break;
    start = c + 1;
  }
  return parts;
}

}  // namespace

// START:STOP:COUNT[:log|lin] in the given unit -> both units.
FrequencyGrid parse_frequency_grid(const std::string& spec, const std::string& unit) {
  const bool hz = unit == "hz" || unit == "Hz";
  if (!hz && unit != "rad/s") {
    throw InputError("--freq-unit '" + unit + "' is not one of: hz, rad/s");
  }
  const std::vector<std::string> parts = split_colons(spec);
  const std::string form = "expected START:STOP:COUNT[:log|lin], e.g. 1:500:1000:log";
  if (parts.size() < 3 || parts.size() > 4) {
    throw InputError("--freq '" + spec + "': " + form);
  }
  auto number = [&](const std::string& s, const char* what) {
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v)) {
      throw InputError("--freq '" + spec + "': " + what + " '" + s + "' is not a number; " + form);
    }
    return v;
  };
  const double lo = number(parts[0], "START");
  const double hi = number(parts[1], "STOP");
  const double count_d = number(parts[2], "COUNT");
  const std::string spacing = parts.size() == 4 ? parts[3] : "log";
  if (spacing != "log" && spacing != "lin") {
    throw InputError("--freq '" + spec + "': spacing '" + spacing + "' is not one of: log, lin");
  }
  const char* u = hz ? "Hz" : "rad/s";
  if (!(lo > 0.0) || hi < lo || hi > kMaxGridFrequency) {
    throw InputError("--freq '" + spec + "': need 0 < START <= STOP <= 1e6 " + u +
                     " (START = " + text(lo) + " " + u + ", STOP = " + text(hi) + " " + u + ")");
  }
  if (count_d < 1 || count_d > kMaxGridCount || count_d != std::floor(count_d)) {
    throw InputError("--freq '" + spec + "': COUNT = " + text(count_d) +
                     " must be an integer in [1, 1000000]");
  }
  const auto count = static_cast<std::size_t>(count_d);
  if (count == 1 && lo != hi) {
    throw InputError("--freq '" + spec + "': COUNT = 1 gives one frequency, but START = " +
                     text(lo) + " " + u + " and STOP = " + text(hi) + " " + u +
                     " differ: give COUNT >= 2 for a range, or START = STOP for one frequency");
  }
  FrequencyGrid g;
  // the grid of a sweep file's lin/log range: the end points exactly as typed
  for (const double v : sweeps::range_values(
           spacing == "log" ? sweeps::AxisKind::log : sweeps::AxisKind::lin, lo, hi, count)) {
    g.f_hz.push_back(hz ? v : v / kTwoPi);
    g.omega_rad_s.push_back(hz ? kTwoPi * v : v);
  }
  return g;
}

// FROM:TO:COUNT[:lin|log] in m/s.
std::vector<double> parse_speed_range(const std::string& spec, double max_m_s) {
  const std::vector<std::string> parts = split_colons(spec);
  const std::string form = "expected FROM:TO:COUNT[:lin|log] in m/s, e.g. 5:30:6";
  if (parts.size() < 3 || parts.size() > 4) {
    throw InputError("--speeds '" + spec + "': " + form);
  }
  auto number = [&](const std::string& s, const char* what) {
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v)) {
      throw InputError("--speeds '" + spec + "': " + what + " '" + s + "' is not a number; " +
                       form);
    }
    return v;
  };
  const double lo = number(parts[0], "FROM");
  const double hi = number(parts[1], "TO");
  const double count_d = number(parts[2], "COUNT");
  const std::string spacing = parts.size() == 4 ? parts[3] : "lin";
  if (spacing != "log" && spacing != "lin") {
    throw InputError("--speeds '" + spec + "': spacing '" + spacing + "' is not one of: lin, log");
  }
  if (!(lo > 0.0) || hi < lo || hi > max_m_s) {
    throw InputError("--speeds '" + spec + "': need 0 < FROM <= TO <= " + text(max_m_s) +
                     " m/s (FROM = " + text(lo) + " m/s, TO = " + text(hi) + " m/s)");
  }
  if (count_d < 1 || count_d > kMaxSpeedCount || count_d != std::floor(count_d)) {
    throw InputError("--speeds '" + spec + "': COUNT = " + text(count_d) +
                     " must be an integer in [1, 10000]");
  }
  const auto count = static_cast<std::size_t>(count_d);
  if (count == 1 && lo != hi) {
    throw InputError("--speeds '" + spec + "': COUNT = 1 gives one speed, but FROM = " + text(lo) +
                     " m/s and TO = " + text(hi) +
                     " m/s differ: give COUNT >= 2 for a range, or FROM = TO for one speed");
  }
  return sweeps::range_values(spacing == "log" ? sweeps::AxisKind::log : sweeps::AxisKind::lin, lo,
                              hi, count);
}

int parse_order(const std::string& t, const std::string& where) {
  int n = 0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), n);
  if (t.empty() || ec != std::errc() || ptr != t.data() + t.size()) {
    throw InputError(where + ": mode order '" + t + "' is not an integer n >= 0");
  }
  if (n < 0 || n > kMaxModeOrder) {
    throw InputError(where + ": mode order n = " + t + " is out of range: allowed [0, " +
                     std::to_string(kMaxModeOrder) + "]");
  }
  return n;
}

std::vector<MeasuredFrequency> parse_measured_pairs(const std::string& arg) {
  std::vector<MeasuredFrequency> out;
  std::size_t start = 0;
  while (start <= arg.size()) {
    const std::size_t comma = arg.find(',', start);
    const std::string item =
        arg.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto colon = item.find(':');
    if (colon == std::string::npos) {
      throw InputError("--measured: '" + item + "' is not an n:f_hz pair (e.g. 0:69,5:186,6:216)");
    }
    out.push_back({parse_order(trim(item.substr(0, colon)), "--measured"),
                   parse_hz(trim(item.substr(colon + 1)), "--measured")});
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

std::vector<MeasuredFrequency> parse_measured_csv(std::string_view content,
                                                  const std::string& source) {
  std::vector<MeasuredFrequency> out;
  int line_no = 0;
  int n_col = -1;
  int f_col = -1;
  std::size_t pos = 0;
  while (pos < content.size()) {
    const std::size_t eol = content.find('\n', pos);
    const std::string line =
        trim(content.substr(pos, eol == std::string_view::npos ? std::string_view::npos : eol - pos));
    pos = eol == std::string_view::npos ? content.size() : eol + 1;
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::istringstream ls(line);
    std::string c;
    while (std::getline(ls, c, ',')) cells.push_back(trim(c));
    const std::string where = source + ":" + std::to_string(line_no);
    if (n_col < 0) {
      for (int i = 0; i < static_cast<int>(cells.size()); ++i) {
        if (cells[i] == "n") n_col = i;
        if (cells[i] == "f_hz") f_col = i;
      }
      if (n_col < 0 || f_col < 0) {
        throw InputError(where + ": the header must name the columns 'n' and 'f_hz'");
      }
      continue;
    }
    if (static_cast<int>(cells.size()) <= std::max(n_col, f_col)) {
      throw InputError(where + ": expected columns n and f_hz");
    }
    out.push_back({parse_order(cells[n_col], where), parse_hz(cells[f_col], where)});
  }
  if (n_col < 0) throw InputError("--measured file '" + source + "' has no header line n,f_hz");
  if (out.empty()) throw InputError("--measured file '" + source + "' holds no measured mode");
  return out;
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  const auto e = s.find_last_not_of(" \t\r");
  return b == std::string_view::npos ? "" : std::string(s.substr(b, e - b + 1));
}

}  // namespace ringtire::cli
