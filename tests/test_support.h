#pragma once
// Helpers shared by the test suites: the thesis reference tables and running the CLI.

#include <map>
#include <string>
#include <vector>

namespace ringtire::test {

/// A thesis table of tests/data/thesis/: '#' comment lines skipped, first line the header.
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
  int signal = 0;   ///< the signal that ended the process, 0 if it exited
};
/// The executable the CLI tests run: RINGTIRE_TEST_EXE when set (to run the same tests against
/// another build), else the one built with the tests.
std::string ringtire_exe();
/// Runs `ringtire ARGS` (ARGS as one shell-quoted string) and captures its output.
RunResult run_cli(const std::string& args);
/// The same, with shell commands run first (`before`, e.g. "ulimit -f 64;" or "VAR=1"; the
/// executable replaces the shell, so a signal that kills it is reported) and standard output sent
/// to `stdout_path` instead of being captured when that is given; `wrapper` runs the executable
/// (e.g. "setpriv --reuid=65534").
RunResult run_cli_shell(const std::string& before, const std::string& args,
                        const std::string& stdout_path = "", const std::string& wrapper = "");

/// A fresh empty temporary folder for one test, removed when the test process exits (kept with
/// RINGTIRE_KEEP_TEST_FILES=1).
std::string temp_dir(const std::string& tag);

}  // namespace ringtire::test
