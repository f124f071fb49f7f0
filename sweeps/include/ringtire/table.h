#pragma once
// A table of results and its writers, used by the command line, the sweep files and the report's
// figure data: named columns with units, rows of numbers, integers or text, and the provenance
// lines written above them. One number formatter, one CSV writer (whole tables, or row by row for
// a sweep that does not fit in memory), one aligned-text writer; <ringtire/table_json.h> adds the
// JSON form.
//
//   output::Table t;
//   t.columns = {{"Omega_rad_s", 1, "rad/s"}, {"n"}, {"omega_rad_s", 2, "rad/s"}};
//   t.add_row({50.0, 1LL, 647.83});
//   output::write_csv(std::cout, t);        // "# " provenance lines, header, rows

#include <cstddef>
#include <iosfwd>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace ringtire::output {

/// A number (significant digits set by the writer), an integer or a text.
using Cell = std::variant<double, long long, std::string>;

struct Column {
  Column(std::string name_, int decimals_ = -1, std::string unit_ = {})
      : name(std::move(name_)), decimals(decimals_), unit(std::move(unit_)) {}
  std::string name;   ///< CSV/JSON name, unit in the name where it has one (omega_rad_s)
  int decimals = -1;  ///< aligned text: fixed decimals; -1: general format
  std::string unit;   ///< the unit as text ("rad/s", "m/N", "-"); empty: no unit (a label)
};

struct Table {
  std::vector<Column> columns;
  std::vector<std::vector<Cell>> rows;
  /// Comment lines written above the header, each as "# LINE".
  std::vector<std::string> provenance;
  /// Rows per block (a surface for gnuplot's splot): a blank line after every block; 0: one block.
  std::size_t block_rows = 0;

  void add_row(std::vector<Cell> row) { rows.push_back(std::move(row)); }
};

/// How numbers are written to CSV.
struct CsvStyle {
  int digits = 12;                  ///< significant digits; 17 round-trips every double exactly
  bool nonfinite_as_empty = false;  ///< NaN and +-inf as an empty cell (gnuplot skips it)
};

/// v with `digits` significant digits ("%.*g"); "nan", "inf", "-inf" when not finite.
[[nodiscard]] std::string number_text(double v, int digits);
/// v with a fixed number of decimals, never "-0.00" for a value that rounds to zero.
[[nodiscard]] std::string fixed_text(double v, int decimals);

/// Writes CSV row by row: the comment lines, the header, then cells and row ends. A cell is
/// preceded by a comma unless it opens its row.
class CsvWriter {
 public:
  explicit CsvWriter(std::ostream& os, CsvStyle style = {});
  void comments(const std::vector<std::string>& lines);
  void header(const std::vector<std::string>& names);
  void cell(double v);
  void cell(long long v);
  void cell(std::size_t v) { cell(static_cast<long long>(v)); }
  void cell(int v) { cell(static_cast<long long>(v)); }
  void cell(const std::string& text);
  void cell(const Cell& c);
  void end_row();
  /// A blank line (the end of a surface block).
  void blank_line();

 private:
  void separator();
  std::ostream& os_;
  CsvStyle style_;
  bool row_open_ = false;
};

/// The whole table as CSV: provenance comment lines, the header, the rows.
void write_csv(std::ostream& os, const Table& t, const CsvStyle& style = {});
[[nodiscard]] std::string to_csv(const Table& t, const CsvStyle& style = {});
/// Aligned text for a terminal: the title line, right-aligned columns two spaces apart; numbers
/// with the column's decimals, or 12 significant digits.
void write_text(std::ostream& os, const Table& t, const std::string& title = "");

}  // namespace ringtire::output
