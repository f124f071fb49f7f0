#include "cli/measured_frf.h"
#include "cli/parsers.h"

#include <charconv>
#include <cmath>
#include <vector>

#include <ringtire/frf_functions.h>
#include <ringtire/uff58.h>
#include "solver/number_text.h"

namespace ringtire::cli {
namespace {

constexpr double kMaxMeasuredHz = 1e6;  ///< the largest accepted frequency [Hz]

double parse_cell(const std::string& t, const std::string& column, const std::string& where) {
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(v)) {
    throw InputError("measured",
                     where + ": column " + column + " '" + t + "' is not a finite number");
  }
  return v;
}

const char* data_type_name(int t) {
  switch (t) {
    case uff::kDataDisplacement:
      return "displacement";
    case uff::kDataReactionForce:
      return "reaction force";
    case uff::kDataVelocity:
      return "velocity";
    case uff::kDataAcceleration:
      return "acceleration";
    case uff::kDataExcitationForce:
      return "excitation force";
    case uff::kDataFrequency:
      return "frequency";
    case uff::kDataGeneral:
      return "general";
    default:
      return "other";
  }
}

/// Data types that name the same physical kind of signal (a force is a force, excitation or
/// reaction).
bool same_kind(int a, int b) {
  auto kind = [](int t) { return t == uff::kDataReactionForce ? uff::kDataExcitationForce : t; };
  return kind(a) == kind(b);
}

std::string dataset_where(const std::string& source, const uff::Record58& r) {
  return source + ": dataset " + std::to_string(r.dataset_index) + " (line " +
         std::to_string(r.line) + ")";
}

/// The dataset for `function`: number `dataset` (from 1), the only one, or the one with the
/// nodes and directions of ringtire's own record of the function.
const uff::Record58& choose_dataset(const std::vector<uff::Record58>& records,
                                    const std::string& source, const FunctionInfo& f,
                                    Quantity quantity, std::size_t dataset) {
  if (records.empty()) {
    throw InputError("measured", source + ": the file holds no dataset 58");
  }
  if (dataset > 0) {
    for (const auto& r : records) {
      if (r.dataset_index == dataset) return r;
    }
    throw InputError("measured", source + "#" + std::to_string(dataset) +
                                     ": the file has no dataset 58 number " +
                                     std::to_string(dataset) + " (`ringtire uff-read " + source +
                                     "` lists them)");
  }
  if (records.size() == 1) return records.front();
  uff::Record58 own;
  uff::describe_function(own, f, quantity);
  const uff::Record58* match = nullptr;
  std::size_t matches = 0;
  for (const auto& r : records) {
    if (r.response_node == own.response_node && r.response_direction == own.response_direction &&
        r.reference_node == own.reference_node &&
        r.reference_direction == own.reference_direction) {
      match = &r;
      ++matches;
    }
  }
  if (matches == 1) return *match;
  throw InputError("measured",
                   source + ": " + std::to_string(records.size()) + " datasets 58 and " +
                       std::to_string(matches) + " with the nodes and directions of " + f.name +
                       " (response " + std::to_string(own.response_node) + "/" +
                       std::to_string(own.response_direction) + ", reference " +
                       std::to_string(own.reference_node) + "/" +
                       std::to_string(own.reference_direction) +
                       "): name one as FILE#K (`ringtire uff-read " + source + "` lists them)");
}

}  // namespace

bool looks_like_uff(std::string_view bytes) {
  const std::size_t b = bytes.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return false;
  std::size_t e = bytes.find('\n', b);
  std::string_view line =
      bytes.substr(b, e == std::string_view::npos ? std::string_view::npos : e - b);
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.remove_suffix(1);
  return line == "-1";
}

MeasuredFrf parse_measured_frf_uff(std::string_view bytes, const std::string& source,
                                   const std::string& function, Quantity quantity,
                                   std::size_t dataset) {
  const FunctionInfo* f = find_function(function);
  if (f == nullptr) throw InputError("measured", "unknown function '" + function + "'");
  const std::vector<uff::Record58> records = uff::read_records(bytes, source);
  const uff::Record58& r = choose_dataset(records, source, *f, quantity, dataset);
  const std::string where = dataset_where(source, r);
  if (r.function_type != uff::kFunctionFrf && r.function_type != uff::kFunctionGeneral) {
    throw InputError("measured", where + ": record 6 field 1 (function type) = " +
                                     std::to_string(r.function_type) +
                                     " is not a frequency response function: allowed 4 (FRF) "
                                     "or 0 (general)");
  }
  if (r.ordinate_type != uff::OrdinateType::complex_double &&
      r.ordinate_type != uff::OrdinateType::complex_single) {
    throw InputError("measured", where + ": record 7 field 1 (ordinate data type) = " +
                                     std::to_string(static_cast<int>(r.ordinate_type)) +
                                     " is real: a measured FRF needs magnitude and phase, "
                                     "allowed 5 (complex single) or 6 (complex double)");
  }
  if (r.abscissa.data_type != uff::kDataUnknown && r.abscissa.data_type != uff::kDataFrequency) {
    throw InputError("measured", where + ": record 8 field 1 (abscissa data type) = " +
                                     std::to_string(r.abscissa.data_type) + " (" +
                                     data_type_name(r.abscissa.data_type) +
                                     ") is not a frequency: allowed 18 (frequency, Hz) or 0");
  }
  // The record's own data types, where it states them, must be those of the function as the
  // quantity: a file of accelerances read as receptances would fit nonsense.
  uff::Record58 own;
  uff::describe_function(own, *f, quantity);
  const std::pair<const uff::AxisData*, const uff::AxisData*> axes[] = {
      {&r.numerator, &own.numerator}, {&r.denominator, &own.denominator}};
  const char* const axis_names[] = {"record 9 field 1 (ordinate numerator data type)",
                                    "record 10 field 1 (ordinate denominator data type)"};
  for (int i = 0; i < 2; ++i) {
    const auto [got, want] = axes[i];
    if (got->data_type == uff::kDataUnknown || got->data_type == uff::kDataGeneral ||
        want->data_type == uff::kDataUnknown || want->data_type == uff::kDataGeneral) {
      continue;
    }
    if (!same_kind(got->data_type, want->data_type)) {
      throw InputError(
          "measured", where + ": " + axis_names[i] + " = " + std::to_string(got->data_type) + " (" +
                          data_type_name(got->data_type) + ") but " + f->name + " as " +
                          to_string(quantity) + " [" + function_unit(*f, quantity) + "] has " +
                          std::to_string(want->data_type) + " (" + data_type_name(want->data_type) +
                          "): set --quantity receptance, mobility or accelerance to match");
    }
  }
  MeasuredFrf out;
  out.function = function;
  out.source = source + "#" + std::to_string(r.dataset_index);
  for (std::size_t k = 0; k < r.y.size(); ++k) {
    const double fk = r.x[k];
    if (fk == 0.0) continue;  // the DC line of a measured spectrum carries no FRF
    if (!(fk > 0.0) || fk > kMaxMeasuredHz) {
      throw InputError("measured", where + ": point " + std::to_string(k + 1) + ": frequency " +
                                       number_text(fk) +
                                       " Hz is out of range: allowed [0, 1e6] Hz");
    }
    if (!std::isfinite(r.y[k].real()) || !std::isfinite(r.y[k].imag())) {
      throw InputError("measured", where + ": point " + std::to_string(k + 1) + " at " +
                                       number_text(fk) + " Hz: the value is not finite");
    }
    out.f_hz.push_back(fk);
    out.value.push_back(r.y[k]);
  }
  if (out.f_hz.empty()) {
    throw InputError("measured", where + ": the dataset holds no point above 0 Hz");
  }
  return out;
}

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
