#include "cli/measured_frf.h"

#include <charconv>
#include <cmath>
#include <vector>

#include "solver/number_text.h"

namespace ringtire::cli {
namespace {

constexpr double kMaxMeasuredHz = 1e6;  ///< the largest accepted frequency [Hz]

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  const auto e = s.find_last_not_of(" \t\r");
  return b == std::string_view::npos ? "" : std::string(s.substr(b, e - b + 1));
}

double parse_cell(const std::string& t, const std::string& column, const std::string& where) {
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(v)) {
    throw InputError("measured",
                     where + ": column " + column + " '" + t + "' is not a finite number");
  }
  return v;
}

}  // namespace

MeasuredFrf parse_measured_frf_csv(std::string_view content, const std::string& source,
                                   const std::string& function) {
  MeasuredFrf out;
  out.function = function;
  out.source = source;
  int line_no = 0;
  int f_col = -1, re_col = -1, im_col = -1;
  std::string re_name, im_name;
  std::size_t pos = 0;
  while (pos < content.size()) {
    const std::size_t eol = content.find('\n', pos);
    const std::string line = trim(
        content.substr(pos, eol == std::string_view::npos ? std::string_view::npos : eol - pos));
    pos = eol == std::string_view::npos ? content.size() : eol + 1;
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::size_t start = 0;
    while (true) {
      const std::size_t c = line.find(',', start);
      cells.push_back(trim(std::string_view(line).substr(
          start, c == std::string::npos ? std::string::npos : c - start)));
      if (c == std::string::npos) break;
      start = c + 1;
    }
    const std::string where = source + ":" + std::to_string(line_no);
    if (f_col < 0) {
      int plain_re = -1, plain_im = -1, named_re = -1, named_im = -1;
      for (int i = 0; i < static_cast<int>(cells.size()); ++i) {
        if (cells[i] == "f_hz") f_col = i;
        if (cells[i] == "re") plain_re = i;
        if (cells[i] == "im") plain_im = i;
        if (cells[i] == function + "_re") named_re = i;
        if (cells[i] == function + "_im") named_im = i;
      }
      if (plain_re >= 0 && plain_im >= 0) {
        re_col = plain_re, im_col = plain_im, re_name = "re", im_name = "im";
      } else if (named_re >= 0 && named_im >= 0) {
        re_col = named_re, im_col = named_im;
        re_name = function + "_re", im_name = function + "_im";
      }
      if (f_col < 0 || re_col < 0) {
        throw InputError("measured", where +
                                         ": the header must name the columns f_hz,re,im (or "
                                         "f_hz," +
                                         function + "_re," + function + "_im), got '" + line + "'");
      }
      continue;
    }
    const int needed = std::max({f_col, re_col, im_col});
    if (static_cast<int>(cells.size()) <= needed) {
      throw InputError("measured", where + ": " + std::to_string(cells.size()) +
                                       " columns, expected " + std::to_string(needed + 1) +
                                       " (f_hz, " + re_name + ", " + im_name + ")");
    }
    const double f = parse_cell(cells[f_col], "f_hz", where);
    if (!(f > 0.0) || f > kMaxMeasuredHz) {
      throw InputError("measured", where + ": frequency f_hz = " + number_text(f) +
                                       " Hz is out of range: allowed (0, 1e6] Hz");
    }
    out.f_hz.push_back(f);
    out.value.emplace_back(parse_cell(cells[re_col], re_name, where),
                           parse_cell(cells[im_col], im_name, where));
  }
  if (f_col < 0) {
    throw InputError("measured", "measured file '" + source +
                                     "' has no header line f_hz,re,im (it is empty or only "
                                     "comments)");
  }
  if (out.f_hz.empty()) {
    throw InputError("measured", "measured file '" + source + "' holds no data row");
  }
  return out;
}

}  // namespace ringtire::cli
