// Sweeps as Slurm job arrays: the shard of an array task from its environment, `sweep-plan`'s job
// scripts run task by task as Slurm would run them, `sweep-status` against the shards' own
// point counts, and (where the daemons can start) a real single-node Slurm that runs the array and
// the dependent merge. Every merged result is compared bit for bit with the serial run.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <regex>
#include <sstream>
#include <thread>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include <nlohmann/json.hpp>
#include <ringtire/sweep/engine.h>
#include <ringtire/sweep/output.h>
#include <ringtire/sweep/spec.h>
#include "ringtire/version.h"
#include "tests/test_support.h"

namespace ringtire {
namespace {

namespace fs = std::filesystem;
using sweeps::Shard;
using ::testing::HasSubstr;

/// 48 tires of a Latin hypercube over kw and kv, with natural frequencies, two transfer functions
/// and their peaks: 8 chunks of 6 points.
constexpr const char* kSpec = R"(
[base]
preset = "bohm"
[model]
Omega = 30.0
modes = 40
[design]
type = "latin-hypercube"
samples = 48
seed = 7
chunk_points = 6
[[axis]]
param = "kw"
lin = { from = 4e5, to = 1.5e6 }
[[axis]]
param = "kv"
lin = { from = 0.5e5, to = 3e5 }
[frequency]
unit = "Hz"
lin = { from = 5, to = 300, count = 120 }
[[quantity]]
kind = "natural_frequencies"
n = [1, 2, 3]
[[quantity]]
kind = "frf"
functions = ["H22", "Hb1"]
[[quantity]]
kind = "frf_peaks"
function = "H22"
count = 2
)";
constexpr std::size_t kChunks = 8;
const std::vector<std::string> kDatasets = {
    "quantities/natural_frequencies", "quantities/H22", "quantities/Hb1",
    "quantities/H22_resonance_omega", "points/kw",      "points/kv"};

void write_file(const std::string& path, const std::string& text) { std::ofstream(path) << text; }
std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Runs a shell command line (a job script as Slurm runs it) with its output captured, as
/// test::run_cli does for ringtire itself.
test::RunResult run_shell(const std::string& command) {
  const std::string dir = test::temp_dir("shell");
  const std::string cmd =
      "( " + command + " ) >" + dir + "/out.txt 2>" + dir + "/err.txt </dev/null";
  const int status = std::system(cmd.c_str());
  test::RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(dir + "/out.txt");
  r.err = read_file(dir + "/err.txt");
  fs::remove_all(dir);
  return r;
}

void expect_same_datasets(const std::string& a, const std::string& b) {
  for (const auto& name : kDatasets) {
    const sweeps::DatasetValues x = sweeps::read_dataset(a, name),
                                y = sweeps::read_dataset(b, name);
    ASSERT_EQ(x.dims, y.dims) << name;
    ASSERT_EQ(x.values.size(), y.values.size()) << name;
    EXPECT_EQ(std::memcmp(x.values.data(), y.values.data(), x.values.size() * sizeof(double)), 0)
        << name << " differs between " << a << " and " << b;
  }
}

/// The points of shard k of n, from the engine's Plan of that shard.
std::size_t shard_points(const std::string& spec_path, std::size_t k, std::size_t n) {
  const sweeps::SweepSpec spec = sweeps::parse_sweep_spec(read_file(spec_path), spec_path);
  const sweeps::Plan plan(spec, Shard{k, n}, std::string(kVersion) + " " + kGitCommit);
  return plan.point_end() - plan.point_begin();
}

// ---- the shard of an array task -----------------------------------------------------------------

Shard shard_of(const std::map<std::string, std::string>& env, std::size_t count = 0) {
  return sweeps::shard_from_slurm(
      [&](const char* name) -> const char* {
        const auto it = env.find(name);
        return it == env.end() ? nullptr : it->second.c_str();
      },
      count);
}

std::string error_of(const std::map<std::string, std::string>& env, std::size_t count = 0) {
  try {
    shard_of(env, count);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SlurmShard, IsTheTaskIdCountedFromTheArraysFirstTask) {
  const Shard a = shard_of({{"SLURM_ARRAY_TASK_ID", "3"},
                            {"SLURM_ARRAY_TASK_MIN", "0"},
                            {"SLURM_ARRAY_TASK_MAX", "4"},
                            {"SLURM_ARRAY_TASK_COUNT", "5"}});
  EXPECT_EQ(a.index, 3u);
  EXPECT_EQ(a.count, 5u);
  // an array numbered from 1, without COUNT (older Slurm)
  const Shard b = shard_of(
      {{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_MIN", "1"}, {"SLURM_ARRAY_TASK_MAX", "3"}});
  EXPECT_EQ(b.index, 0u);
  EXPECT_EQ(b.count, 3u);
  // slurm:N: K is the task id itself, so a resubmitted subset (--array=5) keeps its shard
  const Shard c = shard_of(
      {{"SLURM_ARRAY_TASK_ID", "5"}, {"SLURM_ARRAY_TASK_MIN", "5"}, {"SLURM_ARRAY_TASK_MAX", "5"}},
      8);
  EXPECT_EQ(c.index, 5u);
  EXPECT_EQ(c.count, 8u);
  EXPECT_EQ(sweeps::parse_slurm_shard("slurm"), 0u);
  EXPECT_EQ(sweeps::parse_slurm_shard("slurm:12"), 12u);
}

TEST(SlurmShard, RejectsAMissingVariableAnArrayWithGapsAndAnIdOutOfRange) {
  EXPECT_THAT(error_of({{"SLURM_ARRAY_TASK_MIN", "0"}, {"SLURM_ARRAY_TASK_MAX", "2"}}),
              HasSubstr("the environment variable SLURM_ARRAY_TASK_ID is not set"));
  EXPECT_THAT(error_of({{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_MAX", "2"}}),
              HasSubstr("SLURM_ARRAY_TASK_MIN is not set"));
  EXPECT_THAT(error_of({{"SLURM_ARRAY_TASK_ID", "x1"},
                        {"SLURM_ARRAY_TASK_MIN", "0"},
                        {"SLURM_ARRAY_TASK_MAX", "2"}}),
              HasSubstr("SLURM_ARRAY_TASK_ID = 'x1' is not a non-negative integer"));
  EXPECT_THAT(error_of({{"SLURM_ARRAY_TASK_ID", "4"},
                        {"SLURM_ARRAY_TASK_MIN", "0"},
                        {"SLURM_ARRAY_TASK_MAX", "7"},
                        {"SLURM_ARRAY_TASK_COUNT", "3"}}),
              HasSubstr("an array with gaps would leave shards uncomputed"));
  EXPECT_THAT(error_of({{"SLURM_ARRAY_TASK_ID", "9"},
                        {"SLURM_ARRAY_TASK_MIN", "0"},
                        {"SLURM_ARRAY_TASK_MAX", "7"}}),
              HasSubstr("SLURM_ARRAY_TASK_ID = 9 is out of range: allowed"));
  EXPECT_THAT(
      error_of({{"SLURM_ARRAY_TASK_ID", "8"}}, 8),
      HasSubstr("--shard slurm:8: SLURM_ARRAY_TASK_ID = 8 is out of range: allowed [0, 7]"));
  for (const char* bad : {"slurm:", "slurm:0", "slurm:x", "slurmy", "slurm:3:4"}) {
    try {
      sweeps::parse_slurm_shard(bad);
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("must be K/N, slurm (the whole job array) or slurm:N"));
    }
  }
}

TEST(SlurmShard, ShardFilesAreNumberedToSortInOrder) {
  EXPECT_EQ(sweeps::shard_file_path("/a/b/doe.h5", Shard{3, 12}), "/a/b/doe.shard-03-of-12.h5");
  EXPECT_EQ(sweeps::shard_file_path("doe.h5", Shard{0, 1}), "doe.shard-0-of-1.h5");
  EXPECT_EQ(sweeps::shard_file_path("x/doe.hdf5", Shard{99, 100}), "x/doe.shard-99-of-100.hdf5");
}

// ---- the job scripts, run as Slurm runs them ----------------------------------------------------

class SlurmJob : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::temp_dir(std::string("slurm-") +
                          ::testing::UnitTest::GetInstance()->current_test_info()->name());
    spec_ = dir_ + "/doe.toml";
    write_file(spec_, kSpec);
    const test::RunResult serial =
        test::run_cli("sweep " + spec_ + " --output " + dir_ + "/serial.h5 --threads 2 -q");
    ASSERT_EQ(serial.exit_code, 0) << serial.err;
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);  // kept for a look when the test failed
  }
  /// sweep-plan into dir_/job; its plan.json.
  nlohmann::json plan(int tasks) {
    const test::RunResult r = test::run_cli("sweep-plan " + spec_ + " --tasks " +
                                            std::to_string(tasks) + " --output " + job());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(read_file(job() + "/plan.json"));
  }
  /// The array script as Slurm runs task k: bash with the task's environment (an array of ten
  /// tasks: slurm:N takes K from the id alone), with `extra` arguments for ringtire sweep.
  test::RunResult task(std::size_t k, const std::string& extra = "") {
    const std::string env = "export SLURM_ARRAY_TASK_ID=" + std::to_string(k) +
                            " SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_MAX=9; ";
    if (extra.empty()) return run_shell(env + "bash " + job() + "/array.sbatch");
    std::string line;
    std::istringstream in(read_file(job() + "/array.sbatch"));
    for (std::string l; std::getline(in, l);) {
      if (l.rfind("exec ", 0) == 0) line = l.substr(5);
    }
    EXPECT_FALSE(line.empty());
    return run_shell(env + line + " " + extra);
  }
  test::RunResult status() { return test::run_cli("sweep-status " + job()); }
  std::string job() const { return dir_ + "/job"; }
  std::string dir_, spec_;
};

TEST_F(SlurmJob, PlanWritesTheArrayTheDependentMergeAndASubmitScript) {
  const nlohmann::json j = plan(3);
  EXPECT_EQ(j["tasks"].get<int>(), 3);
  EXPECT_EQ(j["points"].get<int>(), 48);
  EXPECT_EQ(j["chunks"].get<std::size_t>(), kChunks);
  const std::string array = read_file(job() + "/array.sbatch");
  EXPECT_THAT(array, HasSubstr("#SBATCH --array=0-2\n"));
  EXPECT_THAT(array, HasSubstr("#SBATCH --cpus-per-task=2\n"));
  EXPECT_THAT(array, HasSubstr("#SBATCH --requeue\n"));
  EXPECT_THAT(array, HasSubstr("--shard slurm:3 --threads 2"));
  // the time limit: Slurm's D-HH:MM:SS, at least the 5 minutes' floor
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(array, m, std::regex(R"(#SBATCH --time=(\d+)-(\d\d):(\d\d):00\n)")));
  const double limit_s = j["calibration"]["task_time_limit_s"].get<double>();
  EXPECT_GE(limit_s, 300.0);
  const int minutes = std::stoi(m[1]) * 1440 + std::stoi(m[2]) * 60 + std::stoi(m[3]);
  EXPECT_GE(minutes * 60.0, limit_s);
  EXPECT_LT(minutes * 60.0, limit_s + 60.0);
  const std::string merge = read_file(job() + "/merge.sbatch");
  for (int k = 0; k < 3; ++k) {
    EXPECT_THAT(merge, HasSubstr("doe.shard-" + std::to_string(k) + "-of-3.h5"));
  }
  EXPECT_THAT(merge, HasSubstr("sweep-merge --output '" + job() + "/doe.h5'"));
  const std::string submit = read_file(job() + "/submit.sh");
  EXPECT_THAT(submit, HasSubstr("sbatch --parsable array.sbatch"));
  EXPECT_THAT(submit, HasSubstr("sbatch --parsable --dependency=afterok:\"$array\" merge.sbatch"));
  EXPECT_TRUE((fs::status(job() + "/submit.sh").permissions() & fs::perms::owner_exec) !=
              fs::perms::none);
  EXPECT_TRUE(fs::is_directory(job() + "/logs"));  // Slurm does not create the log folder
  // a second plan into the same folder is refused: it would mix two jobs' shards
  const test::RunResult again =
      test::run_cli("sweep-plan " + spec_ + " --tasks 2 --output " + job());
  EXPECT_NE(again.exit_code, 0);
  EXPECT_THAT(again.err, HasSubstr("already holds a job (plan.json)"));
}

TEST_F(SlurmJob, TasksInAnyOrderAndTheMergeGiveTheSerialResultBitForBit) {
  plan(3);
  for (std::size_t k : {2u, 0u, 1u}) {
    const test::RunResult r = task(k);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const test::RunResult before = status();
  EXPECT_EQ(before.exit_code, 4);  // not merged yet
  EXPECT_THAT(before.out, HasSubstr("48 done, 0 remaining of 48"));
  EXPECT_THAT(before.out, HasSubstr("not merged yet"));
  const test::RunResult merge = run_shell("bash " + job() + "/merge.sbatch");
  ASSERT_EQ(merge.exit_code, 0) << merge.err;
  expect_same_datasets(dir_ + "/serial.h5", job() + "/doe.h5");
  const test::RunResult after = status();
  EXPECT_EQ(after.exit_code, 0);
  EXPECT_THAT(after.out, HasSubstr("(merged)"));
}

TEST_F(SlurmJob, StatusCountsEachShardsPointsAndARequeuedTaskContinuesItsShard) {
  plan(4);
  // task 1 stops after one chunk (as a node failure would leave it), task 3 finishes
  const test::RunResult stopped = task(1, "--stop-after-chunks 1");
  ASSERT_EQ(stopped.exit_code, 3) << stopped.err;
  ASSERT_EQ(task(3).exit_code, 0);
  const test::RunResult s = status();
  EXPECT_EQ(s.exit_code, 4);
  const std::size_t p1 = shard_points(spec_, 1, 4), p3 = shard_points(spec_, 3, 4);
  const std::size_t chunk1 = 6;     // chunk_points of the spec
  std::ostringstream line1, line3;  // task, state, points done / total
  line1 << "     1  " << std::left << std::setw(9) << "stopped" << std::right << "  "
        << std::setw(10) << chunk1 << " / " << p1;
  line3 << "     3  " << std::left << std::setw(9) << "done" << std::right << "  " << std::setw(10)
        << p3 << " / " << p3;
  EXPECT_THAT(s.out, HasSubstr(line1.str())) << s.out;
  EXPECT_THAT(s.out, HasSubstr(line3.str())) << s.out;
  EXPECT_THAT(s.out, HasSubstr(std::to_string(chunk1 + p3) + " done, " +
                               std::to_string(48 - chunk1 - p3) + " remaining of 48"));
  EXPECT_THAT(s.out, HasSubstr("1 done, 0 running, 1 stopped, 2 waiting of 4"));
  EXPECT_THAT(s.out, HasSubstr("resubmit with       sbatch --array=1 "));
  // the requeued task runs the same script and continues from its checkpoint
  const test::RunResult requeued = task(1);
  ASSERT_EQ(requeued.exit_code, 0) << requeued.err;
  EXPECT_TRUE(fs::exists(job() + "/doe.shard-1-of-4.h5"));
  EXPECT_FALSE(fs::exists(job() + "/doe.shard-1-of-4.h5.partial"));
  ASSERT_EQ(task(0).exit_code, 0);
  ASSERT_EQ(task(2).exit_code, 0);
  // a finished task started again finds its shard complete
  const test::RunResult twice = task(2);
  EXPECT_EQ(twice.exit_code, 0) << twice.err;
  ASSERT_EQ(run_shell("bash " + job() + "/merge.sbatch").exit_code, 0);
  expect_same_datasets(dir_ + "/serial.h5", job() + "/doe.h5");
}

TEST_F(SlurmJob, BadPlansAndTasksAreRefusedNamingTheCause) {
  const struct {
    std::string args, message;
  } cases[] = {
      {"--tasks 0 --output " + dir_ + "/a", "--tasks 0 is out of range: allowed [1, 100000]"},
      {"--tasks 9 --output " + dir_ + "/b",
       "--tasks 9 is more than the sweep's 8 chunks (48 points of 6 per chunk)"},
      {"--tasks 2 --threads 0 --output " + dir_ + "/c", "--threads 0 is out of range"},
      {"--tasks 2 --time-factor 0.5 --output " + dir_ + "/d", "--time-factor 0.5 is out of range"},
      {"--tasks 2 --name a/b --output " + dir_ + "/e", "--name 'a/b' must be a plain file name"},
      {"--output " + dir_ + "/f", "--tasks N is required"},
  };
  for (const auto& c : cases) {
    const test::RunResult r = test::run_cli("sweep-plan " + spec_ + " " + c.args);
    EXPECT_NE(r.exit_code, 0) << c.args;
    EXPECT_THAT(r.err, HasSubstr(c.message)) << c.args;
  }
  EXPECT_FALSE(fs::exists(dir_ + "/b/plan.json"));
  // a task outside any job array
  const test::RunResult r =
      test::run_cli_shell("unset SLURM_ARRAY_TASK_ID;",
                          "sweep " + spec_ + " --output " + dir_ + "/x.h5 --shard slurm -q");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.err, HasSubstr("SLURM_ARRAY_TASK_ID is not set"));
  const test::RunResult csv = test::run_cli_shell(
      "export SLURM_ARRAY_TASK_ID=0 SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_MAX=1;",
      "sweep " + spec_ + " --output " + dir_ + "/x.csv --shard slurm -q");
  EXPECT_NE(csv.exit_code, 0);
  EXPECT_THAT(csv.err, HasSubstr("--shard slurm needs HDF5 output"));
  const test::RunResult nojob = test::run_cli("sweep-status " + dir_);
  EXPECT_NE(nojob.exit_code, 0);
  EXPECT_THAT(nojob.err, HasSubstr("plan.json"));
}

// ---- a real single-node Slurm -------------------------------------------------------------------

/// Runs a shell command; its standard output.
std::string sh(const std::string& cmd, int* status = nullptr) {
  std::string out;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int rc = ::pclose(p);
  if (status) *status = rc;
  return out;
}

bool on_path(const char* exe) {
  return std::system(("command -v " + std::string(exe) + " > /dev/null 2>&1").c_str()) == 0;
}

/// slurmctld and slurmd on localhost with 2 CPUs (munge for authentication), started in a
/// temporary folder and stopped by the pids of their pid files when the test ends. Every client
/// command runs under `timeout`: a client retries a controller it cannot reach for minutes.
class LocalSlurm {
 public:
  explicit LocalSlurm(const std::string& dir) : dir_(dir) {}
  ~LocalSlurm() { stop(); }
  /// Empty when the daemons run; otherwise why they do not.
  std::string start() {
    for (const char* exe : {"munged", "slurmctld", "slurmd", "sbatch", "sinfo"}) {
      if (!on_path(exe))
        return std::string(exe) + " is not installed (Debian: slurmctld slurmd slurm-client munge)";
    }
    if (::geteuid() != 0)
      return "the daemons are started as root, and the tests run as uid " +
             std::to_string(::geteuid());
    int rc = 0;
    if (sh("munge -n 2>/dev/null | unmunge 2>/dev/null | grep -c 'STATUS: *Success'", &rc)
            .find('1') == std::string::npos) {
      // its socket folder is made by the service unit, which a test machine need not run
      fs::create_directories("/run/munge");
      sh("munged --force 2>&1");
      started_munge_ = true;
      for (int i = 0;
           i < 50 && sh("munge -n 2>/dev/null | unmunge 2>/dev/null | grep -c Success").find('1') ==
                         std::string::npos;
           ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      if (sh("munge -n 2>/dev/null | unmunge 2>/dev/null | grep -c Success").find('1') ==
          std::string::npos)
        return "munged does not authenticate (munge -n | unmunge)";
    }
    const std::string host = [] {
      char h[256] = {};
      ::gethostname(h, sizeof h - 1);
      return std::string(h);
    }();
    for (const char* sub : {"state", "spool", "log"}) fs::create_directories(dir_ + "/" + sub);
    conf_ = dir_ + "/slurm.conf";
    std::ofstream(conf_) << "ClusterName=local\nSlurmctldHost=" << host
                         << "\nSlurmUser=root\nSlurmdUser=root\nAuthType=auth/munge\n"
                         // not the default ports 6817/6818: a Slurm of the machine's own may run
                         << "SlurmctldPort=16817\nSlurmdPort=16818\n"
                         << "StateSaveLocation=" << dir_ << "/state\nSlurmdSpoolDir=" << dir_
                         << "/spool\nSlurmctldPidFile=" << dir_ << "/slurmctld.pid\n"
                         << "SlurmdPidFile=" << dir_ << "/slurmd.pid\nSlurmctldLogFile=" << dir_
                         << "/log/ctld.log\nSlurmdLogFile=" << dir_ << "/log/d.log\n"
                         << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
                         << "SelectType=select/cons_tres\nSelectTypeParameters=CR_Core\n"
                         << "ReturnToService=2\nSchedulerType=sched/backfill\nMpiDefault=none\n"
                         << "NodeName=" << host << " CPUs=2 State=UNKNOWN\n"
                         << "PartitionName=debug Nodes=" << host
                         << " Default=YES MaxTime=INFINITE State=UP\n";
    env_ = "SLURM_CONF=" + conf_ + " ";
    sh(env_ + "slurmctld -f " + conf_ + " 2>&1");
    sh(env_ + "slurmd -f " + conf_ + " 2>&1");
    for (int i = 0; i < 100; ++i) {
      if (sh(env_ + "timeout 10 sinfo -h -o %T 2>/dev/null").find("idle") != std::string::npos) return "";
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    return "the node does not become idle in 20 s (sinfo); logs in " + dir_ + "/log";
  }
  const std::string& env() const { return env_; }
  void stop() {
    std::vector<pid_t> stopped;
    for (const char* pid_file : {"slurmd.pid", "slurmctld.pid"}) {
      std::ifstream in(dir_ + "/" + pid_file);
      long pid = 0;
      if (in >> pid && pid > 0 && ::kill(static_cast<pid_t>(pid), SIGTERM) == 0) {
        stopped.push_back(static_cast<pid_t>(pid));
      }
    }
    // wait (up to 10 s) until they are gone, so that their folder can be removed after them
    for (int i = 0; i < 100; ++i) {
      bool alive = false;
      for (pid_t pid : stopped) alive = alive || ::kill(pid, 0) == 0;
      if (!alive) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    if (started_munge_) {
      for (const char* f : {"/run/munge/munged.pid", "/var/run/munge/munged.pid"}) {
        std::ifstream in(f);
        long pid = 0;
        if (in >> pid && pid > 0) {
          ::kill(static_cast<pid_t>(pid), SIGTERM);
          break;
        }
      }
      started_munge_ = false;
    }
  }

 private:
  std::string dir_, conf_, env_;
  bool started_munge_ = false;
};

/// Seconds the array of 3 tasks and its merge may take on the local node (measured: under 10 s).
constexpr int kJobTimeout_s = 180;

TEST_F(SlurmJob, ARealSlurmRunsTheArrayAndTheMergeToTheSerialResult) {
  // slurmd's step sockets live in its spool folder, and a Unix socket path has at most 107
  // characters: the daemons get a short folder of their own
  char short_dir[] = "/tmp/rtslurm.XXXXXX";
  ASSERT_NE(::mkdtemp(short_dir), nullptr);
  struct Remove {
    std::string path;
    ~Remove() {
      std::error_code ec;  // never throw from here: a daemon may still be removing its files
      fs::remove_all(path, ec);
    }
  } remove_later{short_dir};
  LocalSlurm slurm(short_dir);
  const std::string why = slurm.start();
  if (!why.empty()) GTEST_SKIP() << "no local Slurm: " << why;
  plan(3);
  int rc = 0;
  const std::string submitted = sh(slurm.env() + "timeout 60 bash " + job() + "/submit.sh 2>&1", &rc);
  ASSERT_EQ(rc, 0) << submitted;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(submitted, m,
                                std::regex(R"(array job (\d+) \(3 tasks\), merge job (\d+))")))
      << submitted;
  const std::string merge_id = m[2];
  bool finished = false;
  for (int i = 0; i < kJobTimeout_s * 2 && !finished; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    finished =
        sh(slurm.env() + "timeout 10 squeue -h 2>/dev/null").find_first_not_of(" \n") == std::string::npos &&
        fs::exists(job() + "/doe.h5");
  }
  ASSERT_TRUE(finished) << "the job did not finish in " << kJobTimeout_s << " s (files kept in "
                        << dir_ << "):\n"
                        << sh(slurm.env() + "timeout 10 squeue 2>&1")
                        << sh(slurm.env() + "timeout 10 scontrol show job 2>&1")
                        << read_file(job() + "/logs/task-0.log")
                        << read_file(job() + "/logs/merge.log");
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(fs::exists(job() + "/logs/task-" + std::to_string(k) + ".log"));
  }
  expect_same_datasets(dir_ + "/serial.h5", job() + "/doe.h5");
  const test::RunResult s = status();
  EXPECT_EQ(s.exit_code, 0) << s.out;
  EXPECT_THAT(s.out, HasSubstr("3 done, 0 running, 0 stopped, 0 waiting of 3"));
}

}  // namespace
}  // namespace ringtire
