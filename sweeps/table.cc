#include <ringtire/table.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace ringtire::output {

std::string number_text(double v, int digits) {
  if (std::isnan(v)) return "nan";
  if (!std::isfinite(v)) return v > 0 ? "inf" : "-inf";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string fixed_text(double v, int decimals) {
  if (!std::isfinite(v)) return number_text(v, 1);
  const double shown = std::abs(v) < 0.5 * std::pow(10.0, -decimals) ? 0.0 : v;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, shown);
  return buf;
}

CsvWriter::CsvWriter(std::ostream& os, CsvStyle style) : os_(os), style_(style) {}

void CsvWriter::comments(const std::vector<std::string>& lines) {
  for (const auto& l : lines) os_ << "# " << l << "\n";
}

void CsvWriter::header(const std::vector<std::string>& names) {
  for (const auto& n : names) cell(n);
  end_row();
}

void CsvWriter::separator() {
  if (row_open_) os_ << ',';
  row_open_ = true;
}

void CsvWriter::cell(double v) {
  separator();
  if (std::isfinite(v) || !style_.nonfinite_as_empty) os_ << number_text(v, style_.digits);
}

void CsvWriter::cell(long long v) {
  separator();
  os_ << v;
}

void CsvWriter::cell(const std::string& text) {
  separator();
  os_ << text;
}

void CsvWriter::cell(const Cell& c) {
  std::visit([&](const auto& v) { cell(v); }, c);
}

void CsvWriter::end_row() {
  os_ << '\n';
  row_open_ = false;
}

void CsvWriter::blank_line() { os_ << '\n'; }

void write_csv(std::ostream& os, const Table& t, const CsvStyle& style) {
  CsvWriter w(os, style);
  w.comments(t.provenance);
  std::vector<std::string> names;
  for (const auto& c : t.columns) names.push_back(c.name);
  w.header(names);
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    for (const auto& c : t.rows[r]) w.cell(c);
    w.end_row();
    if (t.block_rows > 0 && (r + 1) % t.block_rows == 0 && r + 1 < t.rows.size()) w.blank_line();
  }
}

std::string to_csv(const Table& t, const CsvStyle& style) {
  std::ostringstream ss;
  write_csv(ss, t, style);
  return ss.str();
}

namespace {
std::string text_cell(const Cell& c, int decimals) {
  if (const auto* d = std::get_if<double>(&c)) {
    return decimals >= 0 ? fixed_text(*d, decimals) : number_text(*d, 12);
  }
  if (const auto* i = std::get_if<long long>(&c)) return std::to_string(*i);
  return std::get<std::string>(c);
}
}  // namespace

void write_text(std::ostream& os, const Table& t, const std::string& title) {
  std::vector<std::size_t> width(t.columns.size());
  std::vector<std::vector<std::string>> text;
  for (std::size_t i = 0; i < t.columns.size(); ++i) width[i] = t.columns[i].name.size();
  for (const auto& row : t.rows) {
    std::vector<std::string> cells;
    for (std::size_t i = 0; i < row.size() && i < t.columns.size(); ++i) {
      cells.push_back(text_cell(row[i], t.columns[i].decimals));
      width[i] = std::max(width[i], cells.back().size());
    }
    text.push_back(std::move(cells));
  }
  if (!title.empty()) os << title << "\n";
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    os << (i ? "  " : "") << std::setw(static_cast<int>(width[i])) << t.columns[i].name;
  }
  os << "\n";
  for (const auto& cells : text) {
    for (std::size_t i = 0; i < cells.size(); ++i) {
      os << (i ? "  " : "") << std::setw(static_cast<int>(width[i])) << cells[i];
    }
    os << "\n";
  }
}

}  // namespace ringtire::output
