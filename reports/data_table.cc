#include "reports/data_table.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <ringtire/table.h>

namespace ringtire::report {

std::size_t DataTable::col(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return i;
  }
  throw std::out_of_range("data column '" + name + "' does not exist");
}

bool DataTable::has(const std::string& name) const {
  for (const auto& c : columns) {
    if (c == name) return true;
  }
  return false;
}

std::vector<double> DataTable::column(const std::string& name) const {
  const std::size_t c = col(name);
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& r : rows) out.push_back(r.at(c));
  return out;
}

bool is_frequency_column(const std::string& name) {
  auto ends_with = [&](const std::string& s) {
    return name.size() >= s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0;
  };
  return ends_with("_rad_s") || ends_with("_hz");
}

bool is_error_column(const std::string& name) {
  auto ends_with = [&](const std::string& s) {
    return name.size() >= s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0;
  };
  return ends_with("_rel_err") || ends_with("_rel_diff") || ends_with("rel_error");
}

bool has_unit(const DataTable& t, const std::string& name) {
  for (const auto& [c, u] : t.units) {
    if (c == name) return !u.empty();
  }
  // the unit suffixes of the report's column names
  static const char* const kSuffixes[] = {"_rad_s", "_hz", "_N",       "_m",        "_deg",
                                          "_rad",   "_m2", "_N_per_m", "_N_per_m2", "_m2_per_N",
                                          "_N_m2",  "_kg", "_s",       "_Pa"};
  for (const char* s : kSuffixes) {
    const std::string suffix = s;
    if (name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      return true;
    }
  }
  return false;
}

std::string to_csv(const DataTable& t, const std::vector<std::string>& provenance) {
  output::Table out;
  out.provenance = provenance;
  if (!t.units.empty()) {
    std::string line = "units:";
    for (const auto& [c, u] : t.units) line += " " + c + " [" + u + "];";
    line.pop_back();
    out.provenance.push_back(line);
  }
  out.block_rows = t.block_rows;
  for (const auto& name : t.columns) out.columns.push_back({name});
  out.rows.reserve(t.rows.size());
  for (const auto& row : t.rows) out.rows.emplace_back(row.begin(), row.end());
  return output::to_csv(out, output::CsvStyle{.digits = 12, .nonfinite_as_empty = true});
}

DataTable parse_data_csv(const std::string& text, const std::string& what) {
  DataTable t;
  std::istringstream ss(text);
  std::string line;
  int line_no = 0;
  while (std::getline(ss, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream ls(line);
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    if (line.back() == ',') cells.emplace_back();
    if (t.columns.empty()) {
      t.columns = cells;
      continue;
    }
    if (cells.size() != t.columns.size()) {
      throw std::runtime_error(what + ": line " + std::to_string(line_no) + " has " +
                               std::to_string(cells.size()) + " cells, the header " +
                               std::to_string(t.columns.size()));
    }
    std::vector<double> row;
    row.reserve(cells.size());
    for (const auto& c : cells) {
      if (c.empty()) {
        row.push_back(std::numeric_limits<double>::quiet_NaN());
        continue;
      }
      double v = 0.0;
      const auto res = std::from_chars(c.data(), c.data() + c.size(), v);
      if (res.ec != std::errc() || res.ptr != c.data() + c.size()) {
        throw std::runtime_error(what + ": line " + std::to_string(line_no) + ": '" + c +
                                 "' is not a number");
      }
      row.push_back(v);
    }
    t.rows.push_back(std::move(row));
  }
  if (t.columns.empty()) throw std::runtime_error(what + ": no header line");
  return t;
}

}  // namespace ringtire::report
