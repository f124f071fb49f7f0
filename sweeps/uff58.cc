#include <ringtire/uff58.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <tuple>
#include <utility>

#include <ringtire/params.h>
#include "sweeps/files.h"

namespace ringtire::uff {

const char* to_string(OrdinateType t) {
  switch (t) {
    case OrdinateType::real_single:
      return "real single";
    case OrdinateType::real_double:
      return "real double";
    case OrdinateType::complex_single:
      return "complex single";
    case OrdinateType::complex_double:
      return "complex double";
  }
  return "?";
}

namespace {

bool is_complex(OrdinateType t) {
  return t == OrdinateType::complex_single || t == OrdinateType::complex_double;
}
bool is_double(OrdinateType t) {
  return t == OrdinateType::real_double || t == OrdinateType::complex_double;
}
/// Values per point in record 12: the abscissa (uneven), then re (and im).
std::size_t values_per_point(OrdinateType t, bool even) {
  return (even ? 0 : 1) + (is_complex(t) ? 2 : 1);
}

/// The field widths of one line of record 12 (the description's table of the eight cases).
std::vector<int> data_line_widths(OrdinateType t, bool even) {
  if (!is_double(t)) return std::vector<int>(6, 13);            // 6E13.5
  if (even) return std::vector<int>(4, 20);                     // 4E20.12
  if (t == OrdinateType::real_double) return {13, 20, 13, 20};  // 2(E13.5,E20.12)
  return {13, 20, 20};                                          // E13.5,2E20.12
}

// ---- writing ------------------------------------------------------------------------------------

/// Fortran Ew.d (one digit before the point, as 1PE): right-justified in w columns.
void put_e(std::string& out, double v, int w, int d) {
  char buf[48];
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific, d);
  std::size_t n = static_cast<std::size_t>(res.ptr - buf);
  for (std::size_t i = 0; i < n; ++i) {
    if (buf[i] == 'e') buf[i] = 'E';
  }
  if (n < static_cast<std::size_t>(w)) out.append(static_cast<std::size_t>(w) - n, ' ');
  out.append(buf, n);
}

void put_i(std::string& out, long long v, int w, const char* field) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  const std::size_t n = static_cast<std::size_t>(res.ptr - buf);
  if (n > static_cast<std::size_t>(w)) {
    throw std::invalid_argument(std::string("UFF 58: ") + field + " = " + std::string(buf, n) +
                                " does not fit its " + std::to_string(w) + " columns");
  }
  out.append(static_cast<std::size_t>(w) - n, ' ');
  out.append(buf, n);
}

void put_a(std::string& out, const std::string& s, std::size_t w, const char* field) {
  if (s.size() > w || s.find_first_of("\r\n") != std::string::npos) {
    throw std::invalid_argument(std::string("UFF 58: ") + field + " '" + s +
                                "' is longer than its " + std::to_string(w) +
                                " columns or holds a line break");
  }
  out += s;
  out.append(w - s.size(), ' ');
}

void put_axis(std::string& out, const AxisData& a, const char* which) {
  put_i(out, a.data_type, 10, which);
  put_i(out, a.length_exp, 5, which);
  put_i(out, a.force_exp, 5, which);
  put_i(out, a.temperature_exp, 5, which);
  out += ' ';
  put_a(out, a.label, 20, which);
  out += ' ';
  put_a(out, a.units, 20, which);
  out += '\n';
}

}  // namespace

void write_record(std::ostream& os, const Record58& r, Encoding encoding, ByteOrder byte_order) {
  const std::size_t n = r.y.size();
  if (n == 0) throw std::invalid_argument("UFF 58: a record needs at least one point");
  if (!r.even && r.x.size() != n) {
    throw std::invalid_argument("UFF 58: an uneven abscissa needs one value per point (" +
                                std::to_string(r.x.size()) + " for " + std::to_string(n) +
                                " points)");
  }
  const OrdinateType t = r.ordinate_type;
  const bool cplx = is_complex(t), dbl = is_double(t);
  const std::size_t per_point = values_per_point(t, r.even);
  const std::size_t value_bytes = dbl ? 8 : 4;
  std::string out;
  out.reserve(1024 + n * per_point * (encoding == Encoding::binary ? value_bytes : 21));
  out += "    -1\n";
  if (encoding == Encoding::binary) {
    // 58b header: I6,1A1,I6,I6,I12,I12,I6,I6,I12,I12
    out += "    58b";
    put_i(out, static_cast<int>(byte_order), 6, "byte ordering");
    put_i(out, 2, 6, "floating-point format");  // 2: IEEE 754
    put_i(out, 11, 12, "number of ASCII lines");
    put_i(out, static_cast<long long>(n * per_point * value_bytes), 12, "number of bytes");
    out += "     0     0           0           0\n";
  } else {
    out += "    58\n";
  }
  for (std::size_t k = 0; k < 5; ++k) {
    const std::string& s = r.id[k];
    if (s.size() > 80 || s.find_first_of("\r\n") != std::string::npos) {
      throw std::invalid_argument("UFF 58: ID line " + std::to_string(k + 1) +
                                  " is longer than 80 characters or holds a line break");
    }
    out += s;
    out += '\n';
  }
  // record 6: 2(I5,I10),2(1X,10A1,I10,I4)
  put_i(out, r.function_type, 5, "function type");
  put_i(out, r.function_id, 10, "function identification number");
  put_i(out, r.version, 5, "version number");
  put_i(out, r.load_case, 10, "load case");
  out += ' ';
  put_a(out, r.response_entity, 10, "response entity name");
  put_i(out, r.response_node, 10, "response node");
  put_i(out, r.response_direction, 4, "response direction");
  out += ' ';
  put_a(out, r.reference_entity, 10, "reference entity name");
  put_i(out, r.reference_node, 10, "reference node");
  put_i(out, r.reference_direction, 4, "reference direction");
  out += '\n';
  // record 7: 3I10,3E13.5
  put_i(out, static_cast<int>(t), 10, "ordinate data type");
  put_i(out, static_cast<long long>(n), 10, "number of points");
  put_i(out, r.even ? 1 : 0, 10, "abscissa spacing");
  put_e(out, r.even ? r.abscissa_min : 0.0, 13, 5);
  put_e(out, r.even ? r.abscissa_increment : 0.0, 13, 5);
  put_e(out, r.z_axis_value, 13, 5);
  out += '\n';
  put_axis(out, r.abscissa, "record 8");
  put_axis(out, r.numerator, "record 9");
  put_axis(out, r.denominator, "record 10");
  put_axis(out, r.z_axis, "record 11");
  // record 12
  if (encoding == Encoding::binary) {
    const bool swap =
        (byte_order == ByteOrder::big) == (std::endian::native == std::endian::little);
    std::size_t at = out.size();
    out.resize(at + n * per_point * value_bytes);
    auto put = [&](double v) {
      char b[8];
      if (dbl) {
        std::memcpy(b, &v, 8);
      } else {
        const float f = static_cast<float>(v);
        std::memcpy(b, &f, 4);
      }
      if (swap) std::reverse(b, b + value_bytes);
      std::memcpy(out.data() + at, b, value_bytes);
      at += value_bytes;
    };
    for (std::size_t k = 0; k < n; ++k) {
      if (!r.even) put(r.x[k]);
      put(r.y[k].real());
      if (cplx) put(r.y[k].imag());
    }
    // the delimiter follows the last byte directly: no line end inside or after the binary data
  } else {
    const std::vector<int> widths = data_line_widths(t, r.even);
    std::size_t col = 0;
    auto put = [&](double v) {
      const int w = widths[col];
      if (dbl && w == 20) {
        put_e(out, v, 20, 12);
      } else {
        put_e(out, dbl ? v : static_cast<double>(static_cast<float>(v)), 13, 5);
      }
      if (++col == widths.size()) {
        out += '\n';
        col = 0;
      }
    };
    for (std::size_t k = 0; k < n; ++k) {
      if (!r.even) put(r.x[k]);
      put(r.y[k].real());
      if (cplx) put(r.y[k].imag());
    }
    if (col != 0) out += '\n';
  }
  out += "    -1\n";
  os.write(out.data(), static_cast<std::streamsize>(out.size()));
}

// ---- reading ------------------------------------------------------------------------------------

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

class Reader {
 public:
  Reader(std::string_view bytes, std::string_view source) : s_(bytes), source_(source) {}

  bool at_end() const { return pos_ >= s_.size(); }
  std::size_t line_number() const { return line_; }

  /// The next line without its line break; advances.
  std::string_view next_line() {
    const std::size_t nl = s_.find('\n', pos_);
    const std::size_t end = nl == std::string_view::npos ? s_.size() : nl;
    std::string_view l = s_.substr(pos_, end - pos_);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    pos_ = nl == std::string_view::npos ? s_.size() : nl + 1;
    ++line_;
    return l;
  }

  std::vector<Record58> read_all() {
    std::vector<Record58> out;
    std::size_t dataset = 0;
    while (!at_end()) {
      const std::string_view l = next_line();
      if (trim(l).empty()) continue;
      if (trim(l) != "-1") {
        fail_at(line_, "expected the delimiter '    -1' that opens a dataset, found '" +
                           std::string(l.substr(0, 40)) + "'");
      }
      ++dataset;
      const std::size_t open = line_;
      if (at_end()) fail_at(open, "dataset " + std::to_string(dataset) + " ends after its '-1'");
      const std::string_view head = next_line();
      const std::string_view number = trim(head.substr(0, std::min<std::size_t>(6, head.size())));
      if (number == "58") {
        dataset_ = dataset;
        Record58 r;
        r.dataset_index = dataset;
        r.line = open;
        const bool binary = head.size() > 6 && (head[6] == 'b' || head[6] == 'B');
        read_58(r, head, binary);
        out.push_back(std::move(r));
      } else {
        skip_dataset(dataset, open);
      }
    }
    return out;
  }

 private:
  std::string_view s_;
  std::string source_;
  std::size_t pos_ = 0;
  std::size_t line_ = 0;
  std::size_t dataset_ = 0;

  [[noreturn]] void fail_at(std::size_t line, const std::string& what) const {
    throw InputError(source_ + ":" + std::to_string(line) + ": " + what);
  }
  /// "dataset N (line L): record R field F (NAME) ..."
  [[noreturn]] void fail(const std::string& record, const std::string& what) const {
    throw InputError(source_ + ": dataset " + std::to_string(dataset_) + " (line " +
                     std::to_string(line_) + "): " + record + " " + what);
  }

  void skip_dataset(std::size_t dataset, std::size_t open) {
    while (!at_end()) {
      if (trim(next_line()) == "-1") return;
    }
    fail_at(open, "dataset " + std::to_string(dataset) + " has no closing '    -1'");
  }

  static std::string_view field(std::string_view line, std::size_t start, std::size_t width) {
    if (start >= line.size()) return {};
    return line.substr(start, std::min(width, line.size() - start));
  }

  long long int_field(std::string_view line, std::size_t start, std::size_t width,
                      const std::string& where) const {
    std::string_view t = trim(field(line, start, width));
    if (t.empty()) return 0;  // a blank integer field reads as 0 (Fortran)
    if (t.front() == '+') t.remove_prefix(1);
    long long v = 0;
    const auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || p != t.data() + t.size()) {
      fail(where, "'" + std::string(trim(field(line, start, width))) + "' (columns " +
                      std::to_string(start + 1) + "-" + std::to_string(start + width) +
                      ") is not an integer");
    }
    return v;
  }

  int small_int(std::string_view line, std::size_t start, std::size_t width,
                const std::string& where) const {
    const long long v = int_field(line, start, width, where);
    if (v < -2147483647LL || v > 2147483647LL)
      fail(where, "= " + std::to_string(v) + " is too large");
    return static_cast<int>(v);
  }

  /// A Fortran E or D field (an exponent letter D reads as E, a leading + is allowed); false for
  /// an empty field or any other text.
  bool parse_real(std::string_view t, double& v) const {
    t = trim(t);
    if (t.empty()) return false;
    char buf[64];
    if (t.size() >= sizeof buf) return false;
    std::size_t n = 0;
    for (char c : t) buf[n++] = (c == 'D' || c == 'd') ? 'E' : c;
    const char* b = buf;
    if (*b == '+') ++b;
    const auto [p, ec] = std::from_chars(b, buf + n, v);
    return ec == std::errc() && p == buf + n;
  }

  double real_field(std::string_view line, std::size_t start, std::size_t width,
                    const std::string& where) const {
    const std::string_view f = field(line, start, width);
    if (trim(f).empty()) return 0.0;
    double v = 0.0;
    if (!parse_real(f, v) || !std::isfinite(v)) {
      fail(where, "'" + std::string(trim(f)) + "' (columns " + std::to_string(start + 1) + "-" +
                      std::to_string(start + width) + ") is not a finite number");
    }
    return v;
  }

  static std::string text_field(std::string_view line, std::size_t start, std::size_t width) {
    return std::string(trim(field(line, start, width)));
  }

  std::string_view record_line(const char* record) {
    if (at_end()) fail(record, "is missing: the file ends");
    const std::string_view l = next_line();
    if (trim(l) == "-1") fail(record, "is missing: the dataset ends at this line");
    return l;
  }

  void read_axis(AxisData& a, const char* record) {
    const std::string_view l = record_line(record);
    const std::string r = record;
    a.data_type = small_int(l, 0, 10, r + " field 1 (specific data type)");
    a.length_exp = small_int(l, 10, 5, r + " field 2 (length units exponent)");
    a.force_exp = small_int(l, 15, 5, r + " field 3 (force units exponent)");
    a.temperature_exp = small_int(l, 20, 5, r + " field 4 (temperature units exponent)");
    a.label = text_field(l, 26, 20);
    a.units = text_field(l, 47, 20);
  }

  void read_58(Record58& r, std::string_view head, bool binary) {
    int byte_order = 0;
    long long n_bytes = 0;
    if (binary) {
      const std::string h = "58b header";
      byte_order = small_int(head, 7, 6, h + " field 3 (byte ordering)");
      if (byte_order != 1 && byte_order != 2) {
        fail(h, "field 3 (byte ordering) = " + std::to_string(byte_order) +
                    " is not 1 (little endian) or 2 (big endian)");
      }
      const int fp = small_int(head, 13, 6, h + " field 4 (floating-point format)");
      if (fp != 2) {
        fail(h, "field 4 (floating-point format) = " + std::to_string(fp) +
                    " is not 2 (IEEE 754), the only one read");
      }
      const long long ascii = int_field(head, 19, 12, h + " field 5 (number of ASCII lines)");
      if (ascii != 11) {
        fail(h, "field 5 (number of ASCII lines) = " + std::to_string(ascii) +
                    " is not 11 (records 1-11)");
      }
      n_bytes = int_field(head, 31, 12, h + " field 6 (number of bytes)");
      r.encoding = Encoding::binary;
      r.byte_order = byte_order == 1 ? ByteOrder::little : ByteOrder::big;
    }
    for (std::size_t k = 0; k < 5; ++k) {
      const std::string rec =
          "record " + std::to_string(k + 1) + " (ID line " + std::to_string(k + 1) + ")";
      r.id[k] = std::string(trim(record_line(rec.c_str())));
    }
    {
      const std::string_view l = record_line("record 6");
      const std::string p = "record 6 field ";
      r.function_type = small_int(l, 0, 5, p + "1 (function type)");
      r.function_id = small_int(l, 5, 10, p + "2 (function identification number)");
      r.version = small_int(l, 15, 5, p + "3 (version number)");
      r.load_case = small_int(l, 20, 10, p + "4 (load case)");
      r.response_entity = text_field(l, 31, 10);
      r.response_node = small_int(l, 41, 10, p + "6 (response node)");
      r.response_direction = small_int(l, 51, 4, p + "7 (response direction)");
      r.reference_entity = text_field(l, 56, 10);
      r.reference_node = small_int(l, 66, 10, p + "9 (reference node)");
      r.reference_direction = small_int(l, 76, 4, p + "10 (reference direction)");
      for (const auto& [dir, name] :
           {std::pair{r.response_direction, "7 (response direction)"},
            std::pair{r.reference_direction, "10 (reference direction)"}}) {
        if (dir < -6 || dir > 6) {
          fail("record 6", "field " + std::string(name) + " = " + std::to_string(dir) +
                               " is not in [-6, 6] (0 scalar, 1-3 X Y Z, 4-6 RX RY RZ)");
        }
      }
    }
    std::size_t n = 0;
    {
      const std::string_view l = record_line("record 7");
      const std::string p = "record 7 field ";
      const int t = small_int(l, 0, 10, p + "1 (ordinate data type)");
      if (t != 2 && t != 4 && t != 5 && t != 6) {
        fail("record 7", "field 1 (ordinate data type) = " + std::to_string(t) +
                             " is not 2 (real single), 4 (real double), 5 (complex single) or 6 "
                             "(complex double)");
      }
      r.ordinate_type = static_cast<OrdinateType>(t);
      const long long points = int_field(l, 10, 10, p + "2 (number of points)");
      // A bound from the bytes left: an absurd count is refused before any allocation (a point
      // takes at least one value, 4 bytes in 58b, a 13-column field in ASCII).
      const std::size_t bound = (s_.size() - pos_) / (binary ? 4 : 13) + 1;
      if (points < 1 || static_cast<unsigned long long>(points) > bound) {
        fail("record 7", "field 2 (number of points) = " + std::to_string(points) +
                             " is not in [1, " + std::to_string(bound) +
                             "] (the points the rest of the file can hold)");
      }
      n = static_cast<std::size_t>(points);
      const long long spacing = int_field(l, 20, 10, p + "3 (abscissa spacing)");
      if (spacing != 0 && spacing != 1) {
        fail("record 7", "field 3 (abscissa spacing) = " + std::to_string(spacing) +
                             " is not 0 (uneven) or 1 (even)");
      }
      r.even = spacing == 1;
      r.abscissa_min = real_field(l, 30, 13, p + "4 (abscissa minimum)");
      r.abscissa_increment = real_field(l, 43, 13, p + "5 (abscissa increment)");
      r.z_axis_value = real_field(l, 56, 13, p + "6 (z-axis value)");
    }
    read_axis(r.abscissa, "record 8");
    read_axis(r.numerator, "record 9");
    read_axis(r.denominator, "record 10");
    read_axis(r.z_axis, "record 11");
    const std::size_t per = values_per_point(r.ordinate_type, r.even);
    std::vector<double> v(n * per);
    if (binary) {
      const std::size_t size = is_double(r.ordinate_type) ? 8 : 4;
      const std::size_t want = n * per * size;
      // Field 6 repeats what record 7 says; some writers get it wrong. Record 7 decides where the
      // delimiter must follow; a count that disagrees is reported only when it does not.
      const bool count_agrees = n_bytes >= 0 && static_cast<std::size_t>(n_bytes) == want;
      const std::string count_text = "field 6 (number of bytes) = " + std::to_string(n_bytes) +
                                     " is not " + std::to_string(want) + " (" + std::to_string(n) +
                                     " points of " + std::to_string(per) + " " +
                                     (size == 8 ? "doubles" : "floats") + " each, record 7)";
      if (s_.size() - pos_ < want) {
        if (!count_agrees) fail("58b header", count_text);
        fail("record 12", "(binary data) has " + std::to_string(s_.size() - pos_) +
                              " bytes left in the file, fewer than the " + std::to_string(want) +
                              " of the 58b header's field 6");
      }
      const bool swap = (byte_order == 2) == (std::endian::native == std::endian::little);
      const char* p = s_.data() + pos_;
      for (std::size_t k = 0; k < v.size(); ++k, p += size) {
        char b[8];
        std::memcpy(b, p, size);
        if (swap) std::reverse(b, b + size);
        if (size == 8) {
          std::memcpy(&v[k], b, 8);
        } else {
          float f;
          std::memcpy(&f, b, 4);
          v[k] = f;
        }
      }
      for (const char* q = s_.data() + pos_; q < p; ++q) line_ += *q == '\n' ? 1 : 0;
      pos_ += want;
      // the delimiter follows on a line of its own, or directly after the last byte
      if (pos_ < s_.size() && s_[pos_] == '\r') ++pos_;
      if (pos_ < s_.size() && s_[pos_] == '\n') {
        ++pos_;
        ++line_;
      }
      if (at_end() || trim(next_line()) != "-1") {
        if (!count_agrees) fail("58b header", count_text);
        fail("record 12", "(binary data) is not followed by the delimiter '    -1' after the " +
                              std::to_string(want) + " bytes of the 58b header's field 6");
      }
    } else {
      read_ascii_values(r, v, n);
    }
    r.x.resize(n);
    r.y.resize(n);
    const bool cplx = is_complex(r.ordinate_type);
    for (std::size_t k = 0; k < n; ++k) {
      const double* q = v.data() + k * per;
      if (!r.even) r.x[k] = *q++;
      r.y[k] = {q[0], cplx ? q[1] : 0.0};
    }
    if (r.even) {
      for (std::size_t k = 0; k < n; ++k) {
        r.x[k] = r.abscissa_min + static_cast<double>(k) * r.abscissa_increment;
      }
    }
  }

  void read_ascii_values(const Record58& r, std::vector<double>& v, std::size_t n) {
    const std::vector<int> widths = data_line_widths(r.ordinate_type, r.even);
    std::size_t k = 0;
    while (k < v.size()) {
      if (at_end()) {
        fail("record 12", "(data) ends after " + std::to_string(k) + " of its " +
                              std::to_string(v.size()) + " values (" + std::to_string(n) +
                              " points, record 7 field 2): the file ends");
      }
      const std::string_view l = next_line();
      if (trim(l) == "-1") {
        fail("record 12", "(data) ends after " + std::to_string(k) + " of its " +
                              std::to_string(v.size()) + " values (" + std::to_string(n) +
                              " points, record 7 field 2)");
      }
      std::size_t start = 0;
      for (std::size_t c = 0; c < widths.size() && k < v.size(); ++c) {
        const std::size_t w = static_cast<std::size_t>(widths[c]);
        const std::string_view f = field(l, start, w);
        if (trim(f).empty()) {
          if (trim(l.substr(std::min(start, l.size()))).empty()) break;  // a short line
          fail("record 12", "(data) value " + std::to_string(k + 1) + " (columns " +
                                std::to_string(start + 1) + "-" + std::to_string(start + w) +
                                ") is blank");
        }
        if (!parse_real(f, v[k])) {
          fail("record 12", "(data) value " + std::to_string(k + 1) + " '" + std::string(trim(f)) +
                                "' (columns " + std::to_string(start + 1) + "-" +
                                std::to_string(start + w) + ") is not a number");
        }
        ++k;
        start += w;
      }
      if (k == 0) fail("record 12", "(data) line holds no value");
    }
    if (at_end()) fail("record 12", "(data) is not closed by the delimiter '    -1'");
    const std::string_view end = next_line();
    if (trim(end) != "-1") {
      fail("record 12", "(data) has more values than the " + std::to_string(n) +
                            " points of record 7 field 2 ('" +
                            std::string(trim(end).substr(0, 40)) +
                            "' where the delimiter '    -1' belongs)");
    }
  }
};

}  // namespace

std::vector<Record58> read_records(std::string_view bytes, std::string_view source_name) {
  return Reader(bytes, source_name).read_all();
}

std::vector<Record58> read_file(const std::string& path) {
  const std::string bytes = files::read_regular_file(path, "UFF file", kMaxFileBytes);
  return read_records(bytes, path);
}

bool is_even_grid(const std::vector<double>& x) {
  if (x.size() <= 1) return true;
  const double span = x.back() - x.front();
  const double step = span / static_cast<double>(x.size() - 1);
  if (!(step > 0.0)) return false;
  for (std::size_t k = 1; k < x.size(); ++k) {
    if (std::abs((x[k] - x[k - 1]) - step) > 1e-9 * span) return false;
  }
  return true;
}

// ---- ringtire's transfer functions --------------------------------------------------------------

namespace {

/// What a degree of freedom of u = (v, w, theta_r, x, z) or a Case function's variable is.
enum class Var { length, angle, force, moment };

struct Dof {
  int node, direction;
  Var var;
};

/// u = (v, w, theta_r, x, z) and f = (p_v, p_w, T, f_x, f_z) of transfer.h, Eq. (6.12): v, w and
/// p_v, p_w at the contact point G (tangential along X, radial along Z), theta_r and T about the
/// axle (RY), x, z and f_x, f_z at the wheel centre O.
Dof row_dof(int i, bool at_g) {
  const int ring = at_g ? kNodeContactPoint : kNodeResponsePoint;
  constexpr Dof kRows[5] = {{0, kDirX, Var::length},
                            {0, kDirZ, Var::length},
                            {kNodeWheelCentre, kDirRY, Var::angle},
                            {kNodeWheelCentre, kDirX, Var::length},
                            {kNodeWheelCentre, kDirZ, Var::length}};
  Dof d = kRows[i];
  if (i <= 1) d.node = ring;
  return d;
}
Dof col_dof(int j, bool at_g) {
  const int ring = at_g ? kNodeContactPoint : kNodeForcePoint;
  constexpr Dof kCols[5] = {{0, kDirX, Var::force},
                            {0, kDirZ, Var::force},
                            {kNodeWheelCentre, kDirRY, Var::moment},
                            {kNodeWheelCentre, kDirX, Var::force},
                            {kNodeWheelCentre, kDirZ, Var::force}};
  Dof d = kCols[j];
  if (j <= 1) d.node = ring;
  return d;
}

/// The response and reference of the Case functions (Eqs. 7.15-7.22): W is the road's vertical
/// motion at G; Z, X, Theta_r the axle's motion at O; F_z, F_x the axle forces at O.
std::pair<Dof, Dof> case_dofs(CaseFunction c) {
  const Dof W{kNodeContactPoint, kDirZ, Var::length};
  const Dof Z{kNodeWheelCentre, kDirZ, Var::length}, X{kNodeWheelCentre, kDirX, Var::length};
  const Dof Th{kNodeWheelCentre, kDirRY, Var::angle};
  const Dof Fz{kNodeWheelCentre, kDirZ, Var::force}, Fx{kNodeWheelCentre, kDirX, Var::force};
  switch (c) {
    case CaseFunction::Ha1:
      return {Z, W};  // Eq. (7.15)
    case CaseFunction::Ha2:
      return {X, W};  // Eq. (7.16)
    case CaseFunction::Hb1:
      return {Fz, W};  // Eq. (7.17)
    case CaseFunction::Hb2:
      return {Fx, W};  // Eq. (7.18)
    case CaseFunction::Hb3:
      return {Th, W};  // Eq. (7.19)
    case CaseFunction::Hg1:
      return {Z, Fz};  // Eq. (7.20)
    case CaseFunction::Hg2:
      return {X, Fz};  // Eq. (7.21)
    case CaseFunction::Hg3:
      return {X, Fx};  // Eq. (7.22)
  }
  return {Z, W};
}

/// Records 8-11 of a variable; a motion as displacement, velocity or acceleration; `reaction`:
/// a force that responds (Case II) rather than excites.
AxisData axis_of(Var v, Quantity q, bool reaction, const char* label) {
  AxisData a;
  a.label = label;
  const char* rate = q == Quantity::receptance ? "" : q == Quantity::mobility ? "/s" : "/s^2";
  const int motion_type = q == Quantity::receptance ? kDataDisplacement
                          : q == Quantity::mobility ? kDataVelocity
                                                    : kDataAcceleration;
  switch (v) {
    case Var::length:
      a.data_type = motion_type;
      a.length_exp = 1;
      a.units = std::string("m") + rate;
      break;
    case Var::angle:
      a.data_type = motion_type;
      a.units = std::string("rad") + rate;
      break;
    case Var::force:
      a.data_type = reaction ? kDataReactionForce : kDataExcitationForce;
      a.force_exp = 1;
      a.units = "N";
      break;
    case Var::moment:
      a.data_type = kDataExcitationForce;
      a.force_exp = 1;
      a.length_exp = 1;
      a.units = "N m";
      break;
  }
  return a;
}

const char* label_of(Var v, bool response) {
  switch (v) {
    case Var::length:
      return response ? "Response" : "Motion";
    case Var::angle:
      return "Rotation";
    case Var::force:
      return response ? "Reaction force" : "Force";
    case Var::moment:
      return "Moment";
  }
  return "NONE";
}

}  // namespace

std::string unit_ratio(const std::string& numerator, const std::string& denominator) {
  auto part = [](const std::string& s) {
    return s.find_first_of(" /") == std::string::npos ? s : "(" + s + ")";
  };
  return part(numerator) + "/" + part(denominator);
}

void describe_function(Record58& r, const FunctionInfo& f, Quantity quantity,
                       bool at_contact_point) {
  r.function_type = kFunctionFrf;
  r.ordinate_type = OrdinateType::complex_double;
  r.abscissa = AxisData{kDataFrequency, 0, 0, 0, "Frequency", "Hz"};
  r.z_axis = AxisData{};
  if (f.kind == FunctionKind::determinant) {
    // a product of two receptances (Section 7.5): not one response per one reference
    r.function_type = kFunctionGeneral;
    r.response_node = kNodeContactPoint;
    r.reference_node = kNodeContactPoint;
    r.response_direction = r.reference_direction = kDirScalar;
    const char* rate2 = quantity == Quantity::receptance ? ""
                        : quantity == Quantity::mobility ? " s^2"
                                                         : " s^4";
    r.numerator = AxisData{kDataGeneral, 2, 0, 0, "Determinant", "m^2"};
    r.denominator = AxisData{kDataGeneral, 0, 2, 0, "NONE", std::string("N^2") + rate2};
    return;
  }
  Dof out, in;
  bool reaction = false;
  if (f.kind == FunctionKind::case_fn) {
    std::tie(out, in) = case_dofs(static_cast<CaseFunction>(f.row));
    reaction = !f.output_motion;
  } else {
    const bool g = f.kind == FunctionKind::free_h || at_contact_point;
    out = row_dof(f.row, g);
    in = col_dof(f.col, g);
  }
  r.response_node = out.node;
  r.response_direction = out.direction;
  r.reference_node = in.node;
  r.reference_direction = in.direction;
  r.numerator = axis_of(out.var, quantity, reaction, label_of(out.var, true));
  // A prescribed motion W (Cases I, II) takes the rate like the response motions; forces and
  // moments do not (apply_quantity: motions times j omega or -omega^2, force/motion divided).
  r.denominator = f.input_motion
                      ? axis_of(in.var, quantity, false, "Road motion")
                      : axis_of(in.var, Quantity::receptance, false, label_of(in.var, false));
}

}  // namespace ringtire::uff
