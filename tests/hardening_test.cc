// Hostile-user behaviour of the front ends: outputs that never replace a device, a folder or an
// input; numbers that are never misread; inputs that are regular files; designs that are refused
// before they cost memory or time; one lock per output; and the writer under faults (a full disk,
// a read-only folder, a kill during the final rename), each ending with nothing lost and nothing
// that looks complete.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <csignal>
#include <chrono>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <set>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <toml++/toml.h>
#include <unistd.h>

#include "solver/toml_number.h"
#include <ringtire/sweep/design.h>
#include <ringtire/sweep/output.h>
#include <ringtire/sweep/spec.h>
#include "tests/test_support.h"

extern char** environ;

namespace ringtire {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using test::run_cli;
using test::run_cli_shell;

void write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}
std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
bool is_fifo(const std::string& p) { return fs::is_fifo(fs::symlink_status(p)); }
/// Files in `dir` whose names contain `part` (temporary outputs ".NAME.tmp.PID").
int count_files_containing(const std::string& dir, const std::string& part) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    n += e.path().filename().string().find(part) != std::string::npos ? 1 : 0;
  }
  return n;
}

/// A small sweep: 6 tires x 400 frequencies, 4 functions, one point per checkpoint chunk.
constexpr const char* kSmallSweep = R"([model]
modes = 50
[design]
chunk_points = 1
[[axis]]
param = "kw"
log = { from = 3e5, to = 2e6, count = 6 }
[frequency]
unit = "Hz"
lin = { from = 1, to = 300, count = 400 }
[[quantity]]
kind = "frf"
functions = ["H22", "Ha1", "Hb1", "Hg1"]
)";

/// A sweep that runs for seconds on one thread: 200 tires x 20000 frequencies, one tire a chunk.
constexpr const char* kSlowSweep = R"([design]
chunk_points = 1
[[axis]]
param = "kw"
log = { from = 3e5, to = 2e6, count = 200 }
[frequency]
unit = "Hz"
lin = { from = 1, to = 500, count = 20000 }
[[quantity]]
kind = "frf"
functions = ["H22", "Ha1", "Hb1", "Hg1"]
)";

/// Starts `ringtire ARGS` in the background (stdout, stderr to files in dir); returns its pid.
pid_t spawn_cli(const std::vector<std::string>& args, const std::string& dir) {
  const std::string exe = test::ringtire_exe();
  std::vector<std::string> argv_s{exe};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, (dir + "/bg.out").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, (dir + "/bg.err").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

/// Waits until `path` exists and is larger than `bytes` (the first chunks are in the checkpoint).
bool wait_for_size(const std::string& path, std::uintmax_t bytes) {
  for (int i = 0; i < 6000; ++i) {  // up to 60 s: a sanitizer build is slow
    std::error_code ec;
    if (fs::exists(path, ec) && fs::file_size(path, ec) > bytes) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

/// Every dataset of a sweep file, for comparing a faulted-and-resumed run with a clean one.
void expect_same_datasets(const std::string& a, const std::string& b) {
  for (const std::string name :
       {"quantities/H22", "quantities/Ha1", "quantities/Hb1", "quantities/Hg1",
        "points/kw", "axes/frequency"}) {
    const auto da = sweeps::read_dataset(a, name);
    const auto db = sweeps::read_dataset(b, name);
    EXPECT_EQ(da.dims, db.dims) << name;
    EXPECT_EQ(da.values, db.values) << name;  // bitwise
  }
}

// ---- 1: outputs that are not regular files ------------------------------------------------------

TEST(Hardening, AnOutputFolderIsRefusedAndStaysAFolder) {
  const std::string dir = test::temp_dir("out-dir");
  fs::create_directory(dir + "/target");
  const auto r = run_cli("modes --format csv --output " + dir + "/target");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("Is a directory"));
  EXPECT_TRUE(fs::is_directory(dir + "/target"));
}

TEST(Hardening, AFifoOutputIsWrittenThroughAndStaysAFifo) {
  const std::string dir = test::temp_dir("out-fifo");
  const std::string fifo = dir + "/pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  // A reader on the FIFO collects what ringtire writes.
  const std::string cmd = "cat " + fifo + " > " + dir + "/read.csv &";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto r = run_cli("modes --format csv --n-max 2 --output " + fifo);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (int i = 0; i < 500 && slurp(dir + "/read.csv").find("f_hz") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(is_fifo(fifo)) << "the FIFO was replaced by a regular file";
  EXPECT_THAT(slurp(dir + "/read.csv"), HasSubstr("omega_rad_s,f_hz"));
}

TEST(Hardening, AFifoWithoutAReaderFailsAtOnceInsteadOfBlocking) {
  const std::string dir = test::temp_dir("out-fifo2");
  const std::string fifo = dir + "/pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const auto r = run_cli("modes --format csv --output " + fifo);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.err, HasSubstr("No such device or address"));
  EXPECT_TRUE(is_fifo(fifo));
}

TEST(Hardening, ASymbolicLinkOutputKeepsTheLinkAndReplacesItsTarget) {
  const std::string dir = test::temp_dir("out-link");
  write(dir + "/real.csv", "old\n");
  fs::create_symlink(dir + "/real.csv", dir + "/link.csv");
  const auto r = run_cli("modes --format csv --output " + dir + "/link.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(dir + "/link.csv"));
  EXPECT_THAT(slurp(dir + "/real.csv"), HasSubstr("omega_rad_s"));
}

// ---- 2: TOML integers that a double cannot hold --------------------------------------------------

TEST(Hardening, TomlIntegersAreReadExactlyOrRefused) {
  auto value = [](const std::string& text, std::string& problem) {
    const toml::table t = toml::parse(text);
    return toml_double(*t.get("x"), problem);
  };
  std::string problem;
  EXPECT_EQ(value("x = 9007199254740992", problem), 9007199254740992.0);  // 2^53: exact
  EXPECT_EQ(value("x = -9007199254740992", problem), -9007199254740992.0);
  EXPECT_EQ(value("x = 0x20", problem), 32.0);
  EXPECT_FALSE(value("x = 9007199254740993", problem).has_value());
  EXPECT_THAT(problem, HasSubstr("exactly"));
  EXPECT_FALSE(value("x = 0x7fffffffffffffff", problem).has_value());
  EXPECT_FALSE(value("x = inf", problem).has_value());
  EXPECT_FALSE(value("x = 'a'", problem).has_value());
  EXPECT_EQ(problem, "not a number");
}

TEST(Hardening, AParameterFileIntegerAbove2To53IsRefusedWithFileLineAndKey) {
  const std::string dir = test::temp_dir("toml-big");
  write(dir + "/p.toml", "# tire\nlambda = 9007199254740993\n");
  const auto r = run_cli("modes --params " + dir + "/p.toml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("p.toml:2"));
  EXPECT_THAT(r.err, HasSubstr("'lambda'"));
  EXPECT_THAT(r.err, HasSubstr("exactly"));
}

TEST(Hardening, ASweepSpecHexIntegerSpeedIsRefusedTheSameOnEveryRun) {
  const std::string dir = test::temp_dir("toml-hex");
  write(dir + "/s.toml",
        "[model]\nOmega = 0x7fffffffffffffff\n[[quantity]]\nkind = \"natural_frequencies\"\n");
  for (int run = 0; run < 3; ++run) {
    const auto r = run_cli("sweep " + dir + "/s.toml --output " + dir + "/o.h5");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_THAT(r.err, HasSubstr("s.toml:2: model.Omega"));
    EXPECT_THAT(r.err, HasSubstr("9223372036854775807"));
  }
  EXPECT_FALSE(fs::exists(dir + "/o.h5"));
}

TEST(Hardening, SmallHexIntegersAndExactQuantityOptionsAreKept) {
  const auto spec = sweeps::parse_sweep_spec(
      "[model]\nmodes = 0x20\n[[quantity]]\nkind = \"contact\"\nd0 = [0.0123456789012345]\n",
      "s.toml");
  EXPECT_EQ(spec.model.modes, 32);
  // The option text reads back to the same double (no rounding to 12 digits).
  EXPECT_EQ(std::stod(spec.quantities.at(0).options.at("d0")), 0.0123456789012345);
}

// ---- 3: report --out ---------------------------------------------------------------------------

TEST(Hardening, ReportOutRefusesAFileAndAFolderItDidNotWrite) {
  const std::string dir = test::temp_dir("report-out");
  write(dir + "/notes.txt", "mine\n");
  auto r = run_cli("report --only table-3.2 --no-plots --out " + dir + "/notes.txt");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--force"));
  EXPECT_EQ(slurp(dir + "/notes.txt"), "mine\n");

  fs::create_directory(dir + "/mine");
  write(dir + "/mine/keep.txt", "keep\n");
  r = run_cli("report --only table-3.2 --no-plots --out " + dir + "/mine");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("did not write"));
  EXPECT_EQ(slurp(dir + "/mine/keep.txt"), "keep\n");
}

TEST(Hardening, ReportOutReplacesItsOwnFolderAndWithForceAnyOther) {
  const std::string dir = test::temp_dir("report-own");
  auto r = run_cli("report --only table-3.2 --no-plots --out " + dir + "/rep");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir + "/rep/.ringtire-report"));
  r = run_cli("report --only table-3.2 --no-plots --out " + dir + "/rep");  // its own: replaced
  EXPECT_EQ(r.exit_code, 0) << r.err;
  fs::create_directory(dir + "/other");
  write(dir + "/other/x.txt", "x\n");
  r = run_cli("report --only table-3.2 --no-plots --force --out " + dir + "/other");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/other/x.txt"));
  EXPECT_TRUE(fs::exists(dir + "/other/index.html"));
}

// ---- 4: an output that is an input ---------------------------------------------------------------

TEST(Hardening, ASweepSpecIsNeverOverwrittenByItsOwnOutput) {
  const std::string dir = test::temp_dir("same-inode");
  write(dir + "/s.h5", kSmallSweep);
  auto r = run_cli("sweep " + dir + "/s.h5 --output " + dir + "/s.h5 -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("one of the inputs"));
  EXPECT_EQ(slurp(dir + "/s.h5"), kSmallSweep);
  // The same file under another name (a hard link) is caught by its inode.
  fs::create_hard_link(dir + "/s.h5", dir + "/o.h5");
  r = run_cli("sweep " + dir + "/s.h5 --output " + dir + "/o.h5 -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(slurp(dir + "/s.h5"), kSmallSweep);
}

TEST(Hardening, AParameterFileIsNeverOverwrittenByTheOutputOfModes) {
  const std::string dir = test::temp_dir("same-inode2");
  write(dir + "/t.toml", "kw = 8e5\n");
  const auto r = run_cli("modes --params " + dir + "/t.toml --output " + dir + "/t.toml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("one of the inputs"));
  EXPECT_EQ(slurp(dir + "/t.toml"), "kw = 8e5\n");
}

// ---- 5: write errors on standard output and files ------------------------------------------------

TEST(Hardening, AFullStandardOutputIsAFailureWithTheReason) {
  const auto r = run_cli_shell("", "modes --format csv", "/dev/full");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("standard output"));
  EXPECT_THAT(r.err, HasSubstr("No space left on device"));
}

TEST(Hardening, AFileSizeLimitIsReportedAsFileTooLargeAndLeavesNoFile) {
  const std::string dir = test::temp_dir("efbig");
  // A limit of one 512-byte block (the shell's unit): the modes CSV is larger.
  const auto r = run_cli_shell("ulimit -f 1;", "modes --format csv --n-max 40 --output " + dir +
                                                   "/m.csv");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("File too large"));
  EXPECT_FALSE(fs::exists(dir + "/m.csv"));
  EXPECT_EQ(count_files_containing(dir, ".tmp."), 0);
}

// ---- 6: design size ----------------------------------------------------------------------------

TEST(Hardening, AHugeFactorialIsRefusedBeforeItIsBuiltEvenInADryRun) {
  const std::string dir = test::temp_dir("huge");
  std::string spec;
  for (const char* p : {"kw", "kv", "EI", "EA", "p0", "rhoA"}) {
    spec += std::string("[[axis]]\nparam = \"") + p + "\"\nlin = {from = 1, to = 2, count = 100000}\n";
  }
  spec += "[[quantity]]\nkind = \"natural_frequencies\"\n";
  write(dir + "/s.toml", spec);
  for (const char* extra : {"", " --dry-run"}) {
    const auto r = run_cli("sweep " + dir + "/s.toml --output " + dir + "/o.h5" + extra);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_THAT(r.err, HasSubstr("s.toml:6: axis 'kv'"));  // refused at the second axis
    EXPECT_THAT(r.err, HasSubstr("100000 points"));
    EXPECT_THAT(r.err, HasSubstr("--max-points"));
  }
}

TEST(Hardening, ABillionSampleHypercubeIsRefusedBeforeItsPermutationsAreBuilt) {
  const std::string dir = test::temp_dir("lhs");
  write(dir + "/s.toml",
        "[design]\ntype = \"latin-hypercube\"\nsamples = 1000000000\n[[axis]]\nparam = \"kw\"\n"
        "lin = {from = 1e5, to = 1e6}\n[[quantity]]\nkind = \"natural_frequencies\"\n");
  const auto r = run_cli("sweep " + dir + "/s.toml --output " + dir + "/o.h5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("1e+09 points"));
}

TEST(Hardening, AxesAreCountedBeforeTheirValuesAreBuilt) {
  // Eight axes of 1e7 values: the second axis already makes 1e14 points, so the parser stops
  // there instead of building 8e7 values (seconds and 700 MB) before the design is refused.
  std::string text;
  for (const char* p : {"kw", "kv", "EI", "EA", "p0", "rhoA", "m", "Ir"}) {
    text += std::string("[[axis]]\nparam = \"") + p +
            "\"\nlin = {from = 1, to = 2, count = 10000000}\n";
  }
  text += "[[quantity]]\nkind = \"natural_frequencies\"\n";
  try {
    sweeps::parse_sweep_spec(text, "s.toml");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("s.toml:6: axis 'kv'.lin.count = 10000000 is more than"));
  }
  // One axis of 1e7 values is fine for the parser (the design limit is the Design's).
  const auto spec = sweeps::parse_sweep_spec(
      "[[axis]]\nparam = \"kw\"\nlin = {from = 1, to = 2, count = 10000000}\n"
      "[[quantity]]\nkind = \"natural_frequencies\"\n",
      "s.toml");
  EXPECT_EQ(spec.axes.at(0).count, 10000000u);
  EXPECT_EQ(spec.axes.at(0).values.size(), 10000000u);
}

TEST(Hardening, MaxPointsRaisesOrLowersTheLimitAndIsRangeChecked) {
  const std::string dir = test::temp_dir("maxpoints");
  write(dir + "/s.toml", kSmallSweep);  // 6 points
  auto r = run_cli("sweep " + dir + "/s.toml --output " + dir + "/o.h5 --dry-run --max-points 5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("6 points"));
  r = run_cli("sweep " + dir + "/s.toml --output " + dir + "/o.h5 --dry-run --max-points 6");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = run_cli("sweep " + dir + "/s.toml --output " + dir + "/o.h5 --max-points 0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--max-points 0 is out of range"));
}

TEST(Hardening, TheExtremePointsOfADesignAreItsCornersWithCoupledAxesFollowing) {
  const auto spec = sweeps::parse_sweep_spec(
      "[[axis]]\nparam = \"kw\"\nvalues = [3e5, 1e5, 2e6]\n[[axis]]\nparam = \"EI\"\n"
      "log = {from = 0.1, to = 10, count = 50}\n[[axis]]\nparam = \"kv\"\n"
      "coupled = {param = \"kw\", factor = 0.5}\n[[quantity]]\nkind = \"natural_frequencies\"\n",
      "s.toml");
  const sweeps::Design d(spec);
  EXPECT_EQ(d.size(), 150u);
  const auto corners = d.extreme_points();
  ASSERT_EQ(corners.size(), 4u);
  std::set<std::pair<double, double>> seen;
  for (const auto& c : corners) {
    seen.emplace(c.params.kw, c.params.EI);
    EXPECT_EQ(c.params.kv, 0.5 * c.params.kw);
  }
  EXPECT_EQ(seen, (std::set<std::pair<double, double>>{{1e5, 0.1}, {1e5, 10}, {2e6, 0.1}, {2e6, 10}}));
}

TEST(Hardening, ADesignWhoseCornerBreaksACrossFieldRuleIsRefused) {
  // tau < R holds at the base but not at the corner R = 0.005 m, tau = 0.05 m.
  EXPECT_THROW(
      {
        const auto spec = sweeps::parse_sweep_spec(
            "[[axis]]\nparam = \"R\"\nlin = {from = 0.005, to = 0.3, count = 100}\n[[axis]]\n"
            "param = \"tau\"\nvalues = [0.001, 0.05]\n[[quantity]]\nkind = \"natural_frequencies\"\n",
            "s.toml");
        sweeps::Design(spec).validate();
      },
      InputError);
}

// ---- 7: inputs that are not regular files --------------------------------------------------------

TEST(Hardening, AFolderAFifoAndTheZeroDeviceAreRefusedAsParameterFiles) {
  const std::string dir = test::temp_dir("params-kinds");
  const std::string fifo = dir + "/p.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  for (const std::string& p : {dir, fifo, std::string("/dev/zero")}) {
    const auto r = run_cli("modes --params " + p);
    EXPECT_EQ(r.exit_code, 2) << p;
    EXPECT_THAT(r.err, HasSubstr("not a regular file")) << p;
  }
  fs::create_directory(dir + "/tire");
  write(dir + "/s.toml",
        "[base]\nparams = \"tire\"\n[[quantity]]\nkind = \"natural_frequencies\"\n");
  const auto r = run_cli("sweep " + dir + "/s.toml --output " + dir + "/o.h5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("s.toml:2"));
  EXPECT_THAT(r.err, HasSubstr("not a regular file"));
}

// ---- 8: one run per output ---------------------------------------------------------------------

TEST(Hardening, ASecondRunOnTheSameOutputIsRefusedWithTheFirstRunsPid) {
  const std::string dir = test::temp_dir("lock");
  write(dir + "/s.toml", kSlowSweep);
  const std::string out = dir + "/o.h5";
  const pid_t first = spawn_cli({"sweep", dir + "/s.toml", "--output", out, "--threads", "1", "-q"}, dir);
  ASSERT_TRUE(wait_for_size(out + ".partial", 64)) << slurp(dir + "/bg.err");
  ::kill(first, SIGSTOP);  // frozen mid-run, holding the lock
  for (const char* extra : {"", " --resume"}) {
    const auto r = run_cli("sweep " + dir + "/s.toml --output " + out + " -q" + extra);
    EXPECT_EQ(r.exit_code, 2) << extra;
    EXPECT_THAT(r.err, HasSubstr("in use by another ringtire run (pid " + std::to_string(first) + ")"));
  }
  ::kill(first, SIGKILL);
  ::kill(first, SIGCONT);
  EXPECT_EQ(wait_exit(first), -SIGKILL);
  // The lock dies with its process: the checkpoint resumes.
  const auto r = run_cli("sweep " + dir + "/s.toml --output " + out + " -q --resume --threads 2");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out));
}

TEST(Hardening, ACheckpointDeletedDuringTheRunStopsItWithoutAnOutput) {
  const std::string dir = test::temp_dir("deleted");
  write(dir + "/s.toml", kSlowSweep);
  const std::string out = dir + "/o.h5";
  const pid_t run = spawn_cli({"sweep", dir + "/s.toml", "--output", out, "--threads", "1", "-q"}, dir);
  ASSERT_TRUE(wait_for_size(out + ".partial", 64)) << slurp(dir + "/bg.err");
  ::kill(run, SIGSTOP);
  fs::remove(out + ".partial");
  ::kill(run, SIGCONT);
  EXPECT_EQ(wait_exit(run), 1);
  EXPECT_THAT(slurp(dir + "/bg.err"), HasSubstr("deleted or replaced"));
  EXPECT_FALSE(fs::exists(out));
}

// ---- 9: one validation of the contact input ------------------------------------------------------

TEST(Hardening, ASweepRefusesTheContactDeflectionThatTheContactCommandRefuses) {
  const std::string dir = test::temp_dir("contact-d0");
  write(dir + "/s.toml", "[[axis]]\nparam = \"Omega\"\nvalues = [0, 100]\n"
                         "[[quantity]]\nkind = \"contact\"\nd0 = [0.5]\n");
  const auto sweep = run_cli("sweep " + dir + "/s.toml --output " + dir + "/o.h5");
  const auto contact = run_cli("contact --deflection 0.5");
  EXPECT_EQ(sweep.exit_code, 2);
  EXPECT_EQ(contact.exit_code, 2);
  const std::string message = "tire deflection d0 = 0.5 m is out of range: allowed (0, 0.283) m";
  EXPECT_THAT(sweep.err, HasSubstr(message));
  EXPECT_THAT(contact.err, HasSubstr(message));
  EXPECT_THAT(sweep.err, HasSubstr("s.toml:4"));  // the [[quantity]] line
  EXPECT_FALSE(fs::exists(dir + "/o.h5.partial"));
}

// ---- 10: nothing silently ignored ----------------------------------------------------------------

TEST(Hardening, StrayArgumentsAndOptionsThatDoNotApplyAreRefused) {
  struct Case {
    const char* args;
    const char* words;
  };
  for (const Case& c : std::initializer_list<Case>{
           {"modes junk", "unexpected argument 'junk'"},
           {"version junk", "unexpected argument 'junk'"},
           {"frf --freq 10:500:1", "COUNT = 1"},
           {"frf --grid 360 --freq 1:10:3", "--grid applies to --solver direct only"},
           {"frf --tangential-tread free --freq 1:10:3", "--tangential-tread applies"},
           {"estimate --preset pirelli-heavy --measured 0:69,5:18600,6:21600",
            "outside the parameter's range"},
           {"sweep-merge --output m.csv a.h5", "must end in .h5"},
           {"sweep s.toml --output o.h5 --stop-after-chunks -1", "--stop-after-chunks -1"},
           {"sweep s.toml --output o.h5 --stop-after-chunks 0", "--stop-after-chunks 0"},
       }) {
    const auto r = run_cli(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr(c.words)) << c.args;
  }
}

TEST(Hardening, OneFrequencyIsStillAllowedWhenStartEqualsStop) {
  const auto r = run_cli("frf --freq 50:50:1 --functions H22 --format csv");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(test::parse_csv(r.out).rows.size(), 1u);
}

// ---- 11: the writer under faults ---------------------------------------------------------------

TEST(Hardening, AMissingOrReadOnlyOutputFolderIsReportedBeforeAnyWork) {
  const std::string dir = test::temp_dir("rofolder");
  write(dir + "/s.toml", kSmallSweep);
  auto r = run_cli("sweep " + dir + "/s.toml --output " + dir + "/nowhere/o.h5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("does not exist"));
  // A folder this user cannot write: run as 'nobody' (root ignores permission bits).
  if (::geteuid() != 0 || std::system("command -v setpriv >/dev/null") != 0) {
    GTEST_SKIP() << "needs root and setpriv to run as an unprivileged user";
  }
  fs::create_directory(dir + "/ro");
  fs::permissions(dir, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                           fs::perms::others_read | fs::perms::others_exec);
  fs::permissions(dir + "/s.toml", fs::perms::owner_read | fs::perms::owner_write |
                                       fs::perms::group_read | fs::perms::others_read);
  r = run_cli_shell("", "sweep " + dir + "/s.toml --output " + dir + "/ro/o.h5", "",
                    "setpriv --reuid=65534 --regid=65534 --clear-groups");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("Permission denied"));
  EXPECT_THAT(r.err, Not(HasSubstr("H5Fcreate")));
  EXPECT_TRUE(fs::is_empty(dir + "/ro"));
}

TEST(Hardening, AKillBeforeTheFinalRenameLeavesNoOutputAndResumeFinishesAndCleansUp) {
  const std::string dir = test::temp_dir("kill-rename");
  write(dir + "/s.toml", kSmallSweep);
  const auto ref = run_cli("sweep " + dir + "/s.toml --output " + dir + "/ref.h5 -q");
  ASSERT_EQ(ref.exit_code, 0) << ref.err;
  const std::string out = dir + "/o.h5";
  auto r = run_cli_shell("export RINGTIRE_FAULT=kill-before-rename;",
                         "sweep " + dir + "/s.toml --output " + out + " -q");
  EXPECT_EQ(r.signal, SIGKILL);
  EXPECT_FALSE(fs::exists(out));                      // nothing that looks complete
  EXPECT_TRUE(fs::exists(out + ".partial.data"));     // the unrenamed file
  EXPECT_TRUE(fs::exists(out + ".partial"));          // nothing lost
  r = run_cli("sweep " + dir + "/s.toml --output " + out + " -q --resume");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(count_files_containing(dir, ".tmp."), 0);
  EXPECT_FALSE(fs::exists(out + ".partial"));
  EXPECT_FALSE(fs::exists(out + ".partial.data"));
  expect_same_datasets(out, dir + "/ref.h5");
}

TEST(Hardening, AFullDiskDuringTheCheckpointKeepsTheFinishedChunksForResume) {
  const std::string dir = test::temp_dir("full-journal");
  write(dir + "/s.toml", kSmallSweep);
  ASSERT_EQ(run_cli("sweep " + dir + "/s.toml --output " + dir + "/ref.h5 -q").exit_code, 0);
  // A compressed output: its checkpoint keeps a copy of every chunk.
  write(dir + "/z.toml", std::string(kSmallSweep) + "[output]\ncompression = \"deflate\"\n");
  const std::string out = dir + "/o.h5";
  // Each chunk is 4 x 400 complex values (25.6 kB): a limit of 64 blocks of 512 bytes (32 kB)
  // holds the first of six.
  auto r = run_cli_shell("ulimit -f 64;", "sweep " + dir + "/z.toml --output " + out + " -q");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("File too large"));
  EXPECT_FALSE(fs::exists(out));
  ASSERT_TRUE(fs::exists(out + ".partial"));
  r = run_cli("sweep " + dir + "/z.toml --output " + out + " -q --resume");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, Not(HasSubstr("error")));
  expect_same_datasets(out, dir + "/ref.h5");
}

TEST(Hardening, AFullDiskUnderTheHdf5OutputKeepsTheCheckpointAndLeavesNoOutput) {
  const std::string dir = test::temp_dir("full-hdf5");
  write(dir + "/s.toml", kSmallSweep);
  ASSERT_EQ(run_cli("sweep " + dir + "/s.toml --output " + dir + "/ref.h5 -q").exit_code, 0);
  const std::string out = dir + "/o.h5";
  // The checkpoint (six digests) fits under 360 blocks of 512 bytes (180 kB), the HDF5 file that
  // is the run's data store (about 205 kB, allocated when it is created) does not.
  auto r = run_cli_shell("ulimit -f 360;", "sweep " + dir + "/s.toml --output " + out + " -q");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("File too large"));
  EXPECT_THAT(r.err, HasSubstr("--resume"));
  EXPECT_THAT(r.err, Not(HasSubstr("close failed")));  // no noise of the HDF5 library
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(count_files_containing(dir, ".tmp."), 0);
  ASSERT_TRUE(fs::exists(out + ".partial"));
  r = run_cli("sweep " + dir + "/s.toml --output " + out + " -q --resume");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_datasets(out, dir + "/ref.h5");
}

TEST(Hardening, AFullDiskDuringTheFinalWriteKeepsTheCheckpointAndLeavesNoOutput) {
  const std::string dir = test::temp_dir("full-output");
  write(dir + "/s.toml", kSmallSweep);
  const std::string out = dir + "/o.csv";
  // The checkpoint (6 x 25.6 kB) fits under 600 blocks of 512 bytes (300 kB), the CSV text
  // (about 1.3 MB) does not.
  auto r = run_cli_shell("ulimit -f 600;", "sweep " + dir + "/s.toml --output " + out + " -q");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.err, HasSubstr("File too large"));
  EXPECT_THAT(r.err, HasSubstr("--resume"));
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(count_files_containing(dir, ".tmp."), 0);
  ASSERT_TRUE(fs::exists(out + ".partial"));
  r = run_cli("sweep " + dir + "/s.toml --output " + out + " -q --resume");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(slurp(out).find("\npoint,kw_N_m_2,omega_rad_s,f_hz,H22_re_m_per_N"), std::string::npos);
  EXPECT_FALSE(fs::exists(out + ".partial"));
}

}  // namespace
}  // namespace ringtire
