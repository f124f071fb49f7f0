// The bad-input catalog: every case of tests/data/bad_inputs.json runs the ringtire executable on
// one bad input and checks that it is rejected cleanly. One GoogleTest test per case, named after
// the case (BadInputCatalog.<name>), so a failure names the case.
//
//   build/tests/bad_input_catalog_test                                   every case
//   build/tests/bad_input_catalog_test --gtest_filter='*sweep_axis_*'    some of them
//
// A case is an object with
//   name     letters, digits and _ (the test name; says what is wrong)
//   args     the argument vector after the executable, run without a shell
//   files    optional {"relative/path": "content"}: written into the case folder before the run;
//            a path ending in "/" makes an empty folder instead
//   stdin    optional text on standard input (default: empty)
//   exit     the expected exit code (2 bad input, 1 an I/O failure)
//   message  substrings that standard error must contain (case-sensitive)
//   absent   optional paths (relative to the case folder) that must not exist afterwards
//   present  optional paths that must still exist: a file unchanged (the content of `files`), a
//            folder still a folder
// In args, stdin and file contents "{dir}" is replaced by the case's own fresh empty temporary
// folder (also the working directory of the run) and "{source}" by the source tree.
//
// Each run has a wall-clock limit (kTimeout) and an address-space limit (kAddressSpaceBytes): a
// missing bound that makes ringtire compute or allocate without end fails the case instead of
// stalling or exhausting the shared machine. Under AddressSanitizer, which reserves terabytes of
// address space for its shadow memory at start-up, the sanitizer's resident-memory limit
// (ASAN_OPTIONS hard_rss_limit_mb, appended to the inherited options) takes the place of the
// address-space limit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace ringtire {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr auto kTimeout = std::chrono::seconds(60);
constexpr rlim_t kAddressSpaceBytes = rlim_t{1} << 30;  // 1 GiB
constexpr int kExitTimedOut = -1000;                    // RunOutcome::exit_code after a kill

const char* const kCatalog = RINGTIRE_SOURCE_DIR "/tests/data/bad_inputs.json";

// Whether this build is instrumented by AddressSanitizer (RINGTIRE_SANITIZE instruments the tests
// and ringtire alike).
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

/// The environment of a run: this process's, with the memory limit for AddressSanitizer.
std::vector<std::string> child_environment() {
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) env.emplace_back(*e);
  if (kAddressSanitizer) {
    const std::string limit = "hard_rss_limit_mb=" + std::to_string(kAddressSpaceBytes >> 20);
    const auto it = std::find_if(env.begin(), env.end(), [](const std::string& v) {
      return v.rfind("ASAN_OPTIONS=", 0) == 0;
    });
    if (it == env.end()) {
      env.push_back("ASAN_OPTIONS=" + limit);
    } else {
      *it += ":" + limit;
    }
  }
  return env;
}

struct Case {
  std::string name;
  std::vector<std::string> args;
  std::vector<std::pair<std::string, std::string>> files;
  std::string stdin_text;
  int exit_code = 2;
  std::vector<std::string> message;
  std::vector<std::string> absent;
  std::vector<std::string> present;
};

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
    s.replace(at, from.size(), to);
  }
  return s;
}

std::string expand(const std::string& s, const std::string& dir) {
  return replace_all(replace_all(s, "{dir}", dir), "{source}", RINGTIRE_SOURCE_DIR);
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_file(const fs::path& path, const std::string& content) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << content;
  ASSERT_TRUE(out.good()) << "cannot write " << path;
}

/// A fresh empty folder under the system's temporary folder.
fs::path make_temp_dir(const std::string& tag) {
  std::string templ = (fs::temp_directory_path() / ("ringtire-badinput-" + tag + "-XXXXXX")).string();
  if (::mkdtemp(templ.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + templ);
  return templ;
}

/// Removes the folders when the test body ends, also on a failed assertion or an exception.
struct RemoveOnExit {
  std::vector<fs::path> paths;
  ~RemoveOnExit() {
    std::error_code ec;
    for (const auto& p : paths) fs::remove_all(p, ec);
  }
};

struct RunOutcome {
  int exit_code = 0;  ///< exit status; -signal when killed by a signal; kExitTimedOut
  std::string out;
  std::string err;
  double seconds = 0.0;
};

/// Runs RINGTIRE_EXE with `args` in `cwd`, stdin from `stdin_path`, stdout and stderr into files
/// of `scratch`; kills its process group after kTimeout.
RunOutcome run(const std::vector<std::string>& args, const fs::path& cwd, const fs::path& stdin_path,
               const fs::path& scratch) {
  const std::string out_path = (scratch / "stdout").string();
  const std::string err_path = (scratch / "stderr").string();
  std::vector<std::string> argv_text{RINGTIRE_EXE};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_text = child_environment();
  std::vector<char*> envp;
  for (auto& e : env_text) envp.push_back(e.data());
  envp.push_back(nullptr);
  const std::string cwd_text = cwd.string();
  const std::string stdin_text = stdin_path.string();

  const auto t0 = Clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    // The child: only async-signal-safe calls until exec.
    ::setpgid(0, 0);
    if (!kAddressSanitizer) {
      const rlimit as{kAddressSpaceBytes, kAddressSpaceBytes};
      ::setrlimit(RLIMIT_AS, &as);
    }
    const int in = ::open(stdin_text.c_str(), O_RDONLY);
    const int out = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || out < 0 || err < 0 || ::dup2(in, 0) < 0 || ::dup2(out, 1) < 0 ||
        ::dup2(err, 2) < 0 || ::chdir(cwd_text.c_str()) != 0) {
      ::_exit(127);
    }
    ::execve(argv[0], argv.data(), envp.data());
    ::_exit(127);
  }
  ::setpgid(pid, pid);  // also from the parent: no race with the kill below

  RunOutcome r;
  int status = 0;
  for (;;) {
    const pid_t w = ::waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    if (w < 0 && errno != EINTR) throw std::runtime_error("waitpid failed");
    if (Clock::now() - t0 > kTimeout) {
      ::kill(-pid, SIGKILL);
      while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      r.exit_code = kExitTimedOut;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  if (r.exit_code != kExitTimedOut) {
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
  }
  r.out = slurp(out_path);
  r.err = slurp(err_path);
  return r;
}

std::string describe_exit(int code) {
  if (code == kExitTimedOut) {
    return "killed after " + std::to_string(kTimeout.count()) + " s (no exit)";
  }
  if (code < 0) return "killed by signal " + std::to_string(-code);
  return "exit code " + std::to_string(code);
}

class BadInputCase : public testing::Test {
 public:
  explicit BadInputCase(Case c) : c_(std::move(c)) {}

  void TestBody() override {
    const fs::path dir = make_temp_dir("case");
    const fs::path scratch = make_temp_dir("io");
    const RemoveOnExit cleanup{{dir, scratch}};
    const std::string d = dir.string();
    for (const auto& [rel, content] : c_.files) {
      if (!rel.empty() && rel.back() == '/') {
        fs::create_directories(dir / rel);
      } else {
        write_file(dir / rel, expand(content, d));
      }
    }
    write_file(scratch / "stdin", expand(c_.stdin_text, d));
    std::vector<std::string> args;
    for (const auto& a : c_.args) args.push_back(expand(a, d));

    const RunOutcome r = run(args, dir, scratch / "stdin", scratch);
    std::string command = "ringtire";
    for (const auto& a : args) command += " " + a;
    const std::string context = "command: " + command + "\n" + describe_exit(r.exit_code) +
                                " after " + std::to_string(r.seconds) + " s\nstderr:\n" + r.err +
                                "stdout (first 2000 characters):\n" + r.out.substr(0, 2000);

    EXPECT_EQ(r.exit_code, c_.exit_code)
        << "expected exit code " << c_.exit_code << ", got " << describe_exit(r.exit_code) << "\n"
        << context;
    for (const auto& m : c_.message) {
      EXPECT_NE(r.err.find(expand(m, d)), std::string::npos)
          << "standard error lacks \"" << expand(m, d) << "\"\n" << context;
    }
    for (const auto& rel : c_.absent) {
      std::error_code ec;
      EXPECT_FALSE(fs::exists(fs::symlink_status(dir / rel, ec)))
          << "'" << rel << "' exists afterwards\n" << context;
    }
    for (const auto& rel : c_.present) {
      const fs::path p = dir / rel;
      const auto given = std::find_if(c_.files.begin(), c_.files.end(),
                                      [&](const auto& f) { return f.first == rel; });
      if (!rel.empty() && rel.back() == '/') {
        EXPECT_TRUE(fs::is_directory(p)) << "'" << rel << "' is no longer a folder\n" << context;
      } else if (!fs::is_regular_file(p)) {
        ADD_FAILURE() << "'" << rel << "' is no longer a regular file\n" << context;
      } else if (given != c_.files.end()) {
        EXPECT_EQ(slurp(p), expand(given->second, d))
            << "'" << rel << "' was changed\n" << context;
      }
    }
  }

 private:
  Case c_;
};

std::vector<std::string> strings(const nlohmann::json& j, const char* key) {
  std::vector<std::string> out;
  if (j.contains(key)) {
    for (const auto& s : j.at(key)) out.push_back(s.get<std::string>());
  }
  return out;
}

/// Reads the catalog; throws with the case name for a malformed entry.
std::vector<Case> read_catalog() {
  std::ifstream in(kCatalog);
  if (!in) throw std::runtime_error(std::string("cannot read ") + kCatalog);
  const nlohmann::json doc = nlohmann::json::parse(in);
  if (!doc.is_array()) throw std::runtime_error(std::string(kCatalog) + ": not an array");
  static const std::vector<std::string> kKeys{"name",  "args",    "files",  "stdin",
                                              "exit",  "message", "absent", "present"};
  std::vector<Case> out;
  std::map<std::string, int> seen;
  for (const auto& j : doc) {
    Case c;
    c.name = j.at("name").get<std::string>();
    const bool name_ok =
        !c.name.empty() && std::all_of(c.name.begin(), c.name.end(), [](char ch) {
          return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_';
        });
    if (!name_ok) throw std::runtime_error("case name '" + c.name + "': use letters, digits, _");
    if (seen[c.name]++ != 0) throw std::runtime_error("case name '" + c.name + "' is used twice");
    for (const auto& [key, value] : j.items()) {
      if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end()) {
        throw std::runtime_error("case '" + c.name + "': unknown key '" + key + "'");
      }
    }
    c.args = strings(j, "args");
    if (j.contains("files")) {
      for (const auto& [rel, content] : j.at("files").items()) {
        c.files.emplace_back(rel, content.get<std::string>());
      }
    }
    c.stdin_text = j.value("stdin", std::string());
    c.exit_code = j.at("exit").get<int>();
    c.message = strings(j, "message");
    if (c.message.empty()) throw std::runtime_error("case '" + c.name + "' checks no message");
    c.absent = strings(j, "absent");
    c.present = strings(j, "present");
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace
}  // namespace ringtire

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  std::vector<ringtire::Case> cases;
  try {
    cases = ringtire::read_catalog();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bad_input_catalog_test: %s\n", e.what());
    return 1;
  }
  for (const auto& c : cases) {
    testing::RegisterTest("BadInputCatalog", c.name.c_str(), nullptr, nullptr, __FILE__, __LINE__,
                          [c]() -> ringtire::BadInputCase* { return new ringtire::BadInputCase(c); });
  }
  return RUN_ALL_TESTS();
}
