#pragma once
// A figure's or a table's data series: named numeric columns (unit in the name, e.g. EA_N,
// omega_fwd_rad_s), written as CSV with '#' provenance lines above the header. The first column
// is the abscissa. A missing value (a root that does not exist at that point) is NaN and is
// written as an empty cell, which gnuplot skips and report-diff compares as "missing".

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace ringtire::report {

struct DataTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  /// Rows per block for surfaces (gnuplot splot): a blank line is written after every block.
  /// 0: one block.
  std::size_t block_rows = 0;
  /// The units of columns whose names carry none (H11_abs: "m/N", a normalised shape: "-"),
  /// written as a provenance line "units: ..." above the header.
  std::vector<std::pair<std::string, std::string>> units;

  /// Index of a column; throws std::out_of_range naming it when missing.
  [[nodiscard]] std::size_t col(const std::string& name) const;
  [[nodiscard]] bool has(const std::string& name) const;
  /// All values of one column.
  [[nodiscard]] std::vector<double> column(const std::string& name) const;
  void add_row(std::vector<double> row) { rows.push_back(std::move(row)); }
};

/// Column unit classes for comparisons: frequencies are compared with a frequency tolerance.
[[nodiscard]] bool is_frequency_column(const std::string& name);
/// Error columns (a relative error or difference between two computations, names ending in
/// "_rel_err", "_rel_diff" or "rel_error"): small differences of nearly equal values, whose
/// round-off is absolute (about 1e-12 of the values compared), so they are compared with an
/// absolute tolerance and carry no resonances.
[[nodiscard]] bool is_error_column(const std::string& name);
/// Whether a column's unit is known: its name ends in a unit (EA_N, omega_rad_s, q_N_per_m, ...)
/// or the table's `units` name it.
[[nodiscard]] bool has_unit(const DataTable& t, const std::string& name);

/// CSV text: each provenance line prefixed by "# ", then the header, then the rows (12 significant
/// digits: far below any comparison tolerance, and a baseline stays small).
[[nodiscard]] std::string to_csv(const DataTable& t, const std::vector<std::string>& provenance);
/// Parses CSV written by to_csv ('#' lines and blank lines skipped; empty cell = NaN). Throws
/// std::runtime_error naming `what` and the line for malformed input.
[[nodiscard]] DataTable parse_data_csv(const std::string& text, const std::string& what);

}  // namespace ringtire::report
