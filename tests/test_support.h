#pragma once
// Helpers shared by the test suites: the thesis reference tables and running the CLI.

#include <map>
#include <string>
#include <vector>

namespace ringtire::test {

/// A CSV file of ../shared/reference: '#' comment lines skipped, first line the header.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  /// Column index by name; fails the test when missing.
  std::size_t col(const std::string& name) const;
  double num(std::size_t row, const std::string& name) const;
  bool empty_cell(std::size_t row, const std::string& name) const;
};
CsvTable read_reference_csv(const std::string& file_name);
/// Parses CSV text the same way (comments skipped).
CsvTable parse_csv(const std::string& text);

struct RunResult {
  int exit_code = -1;
  std::string out;  ///< standard output
  std::string err;  ///< standard error
};
/// Runs `ringtire ARGS` (ARGS as one shell-quoted string) and captures its output.
RunResult run_cli(const std::string& args);

/// A fresh empty temporary folder for one test.
std::string temp_dir(const std::string& tag);

}  // namespace ringtire::test
