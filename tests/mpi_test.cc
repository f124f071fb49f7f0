// `mpirun -n K ringtire sweep`: the output of 1, 2 and 3 ranks has the bytes of the serial run,
// for a modal and a direct-solver example; a job killed with kill -9 resumes on another number of
// ranks to the serial result; a rank that exits early fails the job with a message naming it, no
// output file and a checkpoint that resumes. Skipped when ringtire is built without MPI.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>
#include <sys/wait.h>
#include <unistd.h>

#include <ringtire/sweep/engine.h>
#include <ringtire/sweep/spec.h>
#include "ringtire/version.h"
#include "tests/test_support.h"

namespace ringtire {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Debian's interpreter, where python3-h5py installs (a python3 earlier in PATH may lack it).
constexpr const char* kPython = "/usr/bin/python3";
const std::string kModal =
    std::string(RINGTIRE_SOURCE_DIR) + "/sweeps/examples/natural_frequencies_vs_EA.toml";
const std::string kDirect =
    std::string(RINGTIRE_SOURCE_DIR) + "/sweeps/examples/direct_frf_vs_speed.toml";
/// Longest wait for a killed job's ranks to let go of the checkpoint's lock [s]: they die with
/// SIGKILL, so well under a second; generous for a loaded machine.
constexpr double kLockReleaseTimeoutS = 30.0;

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// `mpirun -n N` as it works in a container as root on two cores: more ranks than cores
/// (--oversubscribe), unbound so that a rank's OpenMP threads may use both cores, the shared-memory
/// transport and the loopback interface only. OpenMPI leaks at exit what LeakSanitizer would
/// report in the asan build (scripts/check-asan.sh): leak checking is off for these processes
/// only, every other sanitizer check stays fatal.
std::string mpirun(int ranks) {
  std::string cmd = std::string(RINGTIRE_TEST_MPIEXEC) + " -n " + std::to_string(ranks) +
                    " --oversubscribe --bind-to none --mca btl self,vader"
                    " --mca oob_tcp_if_include lo";
  if (::geteuid() == 0) cmd += " --allow-run-as-root";
  return cmd;
}
std::string mpi_env() {
  const char* asan = std::getenv("ASAN_OPTIONS");
  return std::string("ASAN_OPTIONS='") + (asan ? std::string(asan) + ":" : "") + "detect_leaks=0'";
}

/// Compares the bytes of every dataset of two HDF5 files with h5py (names, dtypes, shapes and
/// values; not the attributes, which hold the time and command of each run). Empty when equal.
std::string dataset_difference(const std::string& a, const std::string& b) {
  const std::string dir = test::temp_dir("mpi-compare");
  const std::string script = dir + "/compare.py";
  std::ofstream(script)
      << "import h5py, sys\n"
         "def datasets(f):\n"
         "    out = {}\n"
         "    f.visititems(lambda n, o: out.update({n: o}) if isinstance(o, h5py.Dataset) "
         "else None)\n"
         "    return out\n"
         "a, b = (datasets(h5py.File(p, 'r')) for p in sys.argv[1:3])\n"
         "if sorted(a) != sorted(b):\n"
         "    sys.exit('datasets differ: ' + repr(sorted(set(a) ^ set(b))))\n"
         "for n in sorted(a):\n"
         "    x, y = a[n], b[n]\n"
         "    if x.dtype != y.dtype or x.shape != y.shape:\n"
         "        sys.exit(n + ': dtype or shape differs')\n"
         "    vx, vy = x[()], y[()]\n"
         "    same = (vx.tobytes() == vy.tobytes()) if x.dtype.kind != 'O' else "
         "(vx.tolist() == vy.tolist())\n"
         "    if not same:\n"
         "        sys.exit(n + ': values differ')\n"
         "print(len(a), 'datasets equal')\n";
  const std::string result = dir + "/result.txt";
  const int rc = std::system(
      (std::string(kPython) + " " + script + " " + a + " " + b + " > " + result + " 2>&1").c_str());
  const std::string text = read_file(result);
  return rc == 0 && text.find("datasets equal") != std::string::npos ? "" : text;
}

class MpiSweep : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::string(RINGTIRE_TEST_MPIEXEC).empty()) {
      GTEST_SKIP() << "ringtire is built without MPI (RINGTIRE_MPI=OFF or no MPI library found)";
    }
    dir_ = test::temp_dir("mpi");
  }
  /// The serial run of a spec (one process, as without mpirun).
  std::string serial(const std::string& spec) {
    const std::string out = dir_ + "/serial-" + fs::path(spec).stem().string() + ".h5";
    const auto r = test::run_cli("sweep " + spec + " --output " + out + " --threads 1 -q");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return out;
  }
  test::RunResult run_mpi(int ranks, const std::string& args, const std::string& env = "") {
    return test::run_cli_shell(mpi_env() + " " + env, "sweep " + args, "", mpirun(ranks));
  }
  std::string dir_;
};

TEST_F(MpiSweep, OneTwoAndThreeRanksWriteTheBytesOfTheSerialRunForAModalAndADirectSweep) {
  for (const std::string& spec : {kModal, kDirect}) {
    const std::string reference = serial(spec);
    for (int ranks : {1, 2, 3}) {
      const std::string out = dir_ + "/n" + std::to_string(ranks) + ".h5";
      const auto r = run_mpi(ranks, spec + " --output " + out + " --threads 1");
      ASSERT_EQ(r.exit_code, 0) << spec << " on " << ranks << " ranks:\n" << r.err;
      EXPECT_EQ(dataset_difference(reference, out), "") << spec << " on " << ranks << " ranks";
      if (ranks > 1) {
        EXPECT_THAT(r.err, HasSubstr("on " + std::to_string(ranks - 1) + " MPI worker rank"));
      } else {
        EXPECT_THAT(r.err, ::testing::Not(HasSubstr("MPI worker rank")));  // the serial path
      }
      fs::remove(out);
    }
  }
}

/// The build identity that the ringtire under test puts in its plans, "VERSION COMMIT", from its
/// `--version` line "ringtire VERSION (COMMIT)": a test binary and a ringtire relinked at another
/// commit would otherwise disagree on the checkpoint's fingerprint.
std::string build_identity() {
  const auto r = test::run_cli("--version");
  std::istringstream line(r.out);
  std::string name, version, commit;
  line >> name >> version >> commit;
  EXPECT_EQ(name, "ringtire") << r.out;
  EXPECT_TRUE(commit.size() > 2 && commit.front() == '(' && commit.back() == ')') << r.out;
  if (commit.size() > 2) commit = commit.substr(1, commit.size() - 2);
  EXPECT_EQ(version, kVersion) << r.out;
  return version + " " + commit;
}

/// The processes of session `sid` (field 6 of /proc/PID/stat, after the parenthesised name).
std::vector<pid_t> session_members(pid_t sid) {
  std::vector<pid_t> out;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(e.path() / "stat");
    std::string stat;
    if (!std::getline(in, stat)) continue;  // the process has ended
    const auto close = stat.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream fields(stat.substr(close + 1));
    std::string state;
    long ppid = 0, pgrp = 0, session = 0;
    if (fields >> state >> ppid >> pgrp >> session && session == sid && state != "Z") {
      out.push_back(static_cast<pid_t>(std::stol(name)));
    }
  }
  return out;
}

/// The finished chunks of the checkpoint `journal` of the direct example.
std::size_t chunks_done(const sweeps::Plan& plan, const std::string& journal) {
  return sweeps::Journal::inspect(journal, plan).chunks_done;
}

TEST_F(MpiSweep, AJobKilledWithSigkillResumesOnAnotherNumberOfRanksToTheSerialResult) {
  const std::string reference = serial(kDirect);
  const sweeps::SweepSpec spec = sweeps::parse_sweep_spec(read_file(kDirect), kDirect);
  const sweeps::Plan plan(spec, sweeps::Shard{}, build_identity());
  ASSERT_GE(plan.total_chunks(), 8u) << "the example needs chunks enough to be killed mid-run";
  const std::string out = dir_ + "/killed.h5";
  const std::string journal = out + ".partial";
  // mpirun and its ranks in a session of their own, every process of it killed with kill -9, as
  // a batch system ends a job (mpirun puts each rank in a process group of its own, and a rank
  // may outlive its mpirun long enough to finish the sweep).
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::setsid();
    const std::string cmd = mpi_env() + " exec " + mpirun(3) + " " + test::ringtire_exe() +
                            " sweep " + kDirect + " --output " + out +
                            " --threads 1 -q >/dev/null 2>&1 </dev/null";
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    std::_Exit(127);
  }
  // Killed once a few chunks are journaled and before the last.
  const auto t0 = std::chrono::steady_clock::now();
  while (!fs::exists(journal) || chunks_done(plan, journal) < 3) {
    ASSERT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(60));
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const auto members = session_members(pid);
  ASSERT_GE(members.size(), 4u) << "mpirun and its 3 ranks";
  for (const pid_t p : members) ::kill(p, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  // The killed ranks let go of the checkpoint's lock once they are gone.
  const auto t1 = std::chrono::steady_clock::now();
  while (sweeps::Journal::lock_holder(journal) != 0) {
    ASSERT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count(),
              kLockReleaseTimeoutS);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const std::size_t done = chunks_done(plan, journal);
  ASSERT_LT(done, plan.total_chunks()) << "the job finished before it was killed";
  EXPECT_FALSE(fs::exists(out)) << "a killed job left a final output";
  const auto r = run_mpi(2, kDirect + " --output " + out + " --threads 1 --resume");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("from the checkpoint"));
  EXPECT_EQ(dataset_difference(reference, out), "");
}

TEST_F(MpiSweep, ARankThatExitsEarlyFailsTheJobNamingItWithoutOutputAndTheCheckpointResumes) {
  const std::string reference = serial(kDirect);
  const std::string out = dir_ + "/early.h5";
  const auto r = run_mpi(3, kDirect + " --output " + out + " --threads 1",
                         "RINGTIRE_TEST_MPI_EXIT_RANK=2 RINGTIRE_TEST_MPI_EXIT_AFTER_CHUNKS=1");
  EXPECT_NE(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("rank 2 exits without computing chunk"));
  EXPECT_THAT(r.err, HasSubstr("--resume"));
  EXPECT_FALSE(fs::exists(out)) << "a failed job left a final output";
  ASSERT_TRUE(fs::exists(out + ".partial")) << r.err;
  const auto resumed = run_mpi(2, kDirect + " --output " + out + " --threads 1 --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(dataset_difference(reference, out), "");
}

TEST_F(MpiSweep, AJobThatFindsItsOutputCompleteStopsItsWorkersAndExitsWithStatusZero) {
  // A Slurm task started again finds its shard file complete: rank 0 returns before any chunk is
  // handed out, and the waiting workers must be told to stop (timeout: a hang fails the test).
  const std::string out = dir_ + "/again.h5";
  const std::string args = kModal + " --output " + out + " --shard slurm:1 --threads 1";
  ASSERT_EQ(run_mpi(2, args, "SLURM_ARRAY_TASK_ID=0").exit_code, 0);
  const auto r = test::run_cli_shell(mpi_env() + " SLURM_ARRAY_TASK_ID=0", "sweep " + args, "",
                                     "timeout 60 " + mpirun(3));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("is complete"));
}

TEST_F(MpiSweep, AMalformedTestHookIsAnErrorNamingTheVariable) {
  const auto r = run_mpi(2, kModal + " --output " + dir_ + "/hook.h5 --threads 1",
                         "RINGTIRE_TEST_MPI_EXIT_RANK=seven");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.err, HasSubstr("RINGTIRE_TEST_MPI_EXIT_RANK='seven' is not an integer in [1, 1]"));
}

}  // namespace
}  // namespace ringtire
