#include "tests/test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace ringtire::test {

namespace {
std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream ss(line);
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}
std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

std::size_t CsvTable::col(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  ADD_FAILURE() << "column '" << name << "' missing";
  return 0;
}
double CsvTable::num(std::size_t row, const std::string& name) const {
  return std::stod(rows.at(row).at(col(name)));
}
bool CsvTable::empty_cell(std::size_t row, const std::string& name) const {
  const auto c = col(name);
  return c >= rows.at(row).size() || rows.at(row)[c].empty();
}

CsvTable parse_csv(const std::string& text) {
  CsvTable t;
  std::istringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (t.header.empty()) {
      t.header = split_csv_line(line);
    } else {
      t.rows.push_back(split_csv_line(line));
    }
  }
  return t;
}

CsvTable read_reference_csv(const std::string& file_name) {
  const std::string path = std::string(RINGTIRE_SOURCE_DIR) + "/tests/data/thesis/" + file_name;
  const std::string text = slurp(path);
  EXPECT_FALSE(text.empty()) << "reference table " << path << " missing";
  return parse_csv(text);
}

namespace {
/// The folders temp_dir made in this process, removed when it exits (a test's files are kept
/// for a look with RINGTIRE_KEEP_TEST_FILES=1).
struct TempDirs {
  std::vector<std::filesystem::path> paths;
  ~TempDirs() {
    const char* keep = std::getenv("RINGTIRE_KEEP_TEST_FILES");
    if (keep != nullptr && *keep != '\0' && std::string(keep) != "0") return;
    std::error_code ec;
    for (const auto& p : paths) std::filesystem::remove_all(p, ec);
  }
};
TempDirs& temp_dirs() {
  static TempDirs dirs;
  return dirs;
}
}  // namespace

std::string temp_dir(const std::string& tag) {
  const auto base = std::filesystem::temp_directory_path() /
                    ("ringtire-test-" + tag + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(base);
  std::filesystem::create_directories(base);
  auto& dirs = temp_dirs().paths;
  if (std::find(dirs.begin(), dirs.end(), base) == dirs.end()) dirs.push_back(base);
  return base.string();
}

std::string ringtire_exe() {
  const char* other = std::getenv("RINGTIRE_TEST_EXE");
  return other != nullptr && *other != '\0' ? other : RINGTIRE_EXE;
}

RunResult run_cli(const std::string& args) { return run_cli_shell("", args); }

RunResult run_cli_shell(const std::string& before, const std::string& args,
                        const std::string& stdout_path, const std::string& wrapper) {
  const std::string dir = temp_dir("cli");
  const std::string out = stdout_path.empty() ? dir + "/out.txt" : stdout_path;
  const std::string err = dir + "/err.txt";
  const std::string cmd = before + " exec " + wrapper + " " + ringtire_exe() + " " + args +
                          " >" + out + " 2>" + err + " </dev/null";
  const int status = std::system(cmd.c_str());
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  r.out = stdout_path.empty() ? slurp(out) : "";
  r.err = slurp(err);
  std::filesystem::remove_all(dir);
  // In a sanitizer build (RINGTIRE_SANITIZE) a report aborts the child, which a test that expects
  // a failing exit code would otherwise accept.
  for (const char* tool : {"AddressSanitizer", "LeakSanitizer", "UndefinedBehaviorSanitizer"}) {
    if (r.err.find(std::string("SUMMARY: ") + tool) != std::string::npos) {
      ADD_FAILURE() << "ringtire " << args << ": " << tool << " report\n" << r.err;
      break;
    }
  }
  return r;
}

}  // namespace ringtire::test
