// The sweep engine end to end: determinism for thread counts and shard splits, resume after a
// stop and after SIGKILL at several points, the HDF5 round trip of values, units and provenance,
// numeric failures recorded as status, and the derived metrics against the natural frequencies.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <fcntl.h>
#include <cstring>
#include <complex>
#include <filesystem>
#include <numbers>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include <ringtire/frf_functions.h>
#include <ringtire/contact.h>
#include <ringtire/modes.h>
#include <ringtire/transfer.h>
#include <ringtire/sweep/engine.h>
#include <ringtire/sweep/output.h>
#include <ringtire/sweep/spec.h>
#include "tests/test_support.h"

namespace ringtire::sweeps {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}
std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// 12 points in 6 chunks; natural frequencies, a group of transfer functions and their peaks.
constexpr const char* kMixedSpec = R"(
[model]
modes = 40
[design]
chunk_points = 2
[[axis]]
param = "kw"
values = [5e5, 7.63e5, 1e6, 1.5e6]
[[axis]]
param = "Omega"
values = [0.0, 50.0, 100.0]
[frequency]
unit = "Hz"
lin = { from = 5, to = 200, count = 300 }
[[quantity]]
kind = "natural_frequencies"
n = [1, 2, 3]
[[quantity]]
kind = "frf"
functions = ["H11", "H22", "Hg1"]
[[quantity]]
kind = "frf_peaks"
function = "H22"
count = 2
)";

const std::vector<std::string> kMixedDatasets = {
    "quantities/natural_frequencies", "quantities/H11", "quantities/H22", "quantities/Hg1",
    "quantities/H22_resonance_omega", "quantities/H22_antiresonance_min", "points/kw",
    "points/Omega"};

/// Bitwise comparison of datasets and their status vectors.
void expect_same_datasets(const std::string& a, const std::string& b,
                          const std::vector<std::string>& names) {
  for (const auto& name : names) {
    const DatasetValues x = read_dataset(a, name), y = read_dataset(b, name);
    ASSERT_EQ(x.dims, y.dims) << name;
    ASSERT_EQ(x.values.size(), y.values.size()) << name;
    EXPECT_EQ(std::memcmp(x.values.data(), y.values.data(), x.values.size() * sizeof(double)), 0)
        << name << " differs between " << a << " and " << b;
    if (name.rfind("quantities/", 0) == 0) {
      EXPECT_EQ(read_status(a, name.substr(11)), read_status(b, name.substr(11))) << name;
    }
  }
}

class SweepEngine : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::temp_dir(std::string("sweep-") +
                          ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  std::string spec(const std::string& text, const std::string& name = "spec.toml") const {
    write_file(path(name), text);
    return path(name);
  }
  std::string dir_;
};

TEST_F(SweepEngine, ResultsAreBitwiseIdenticalForOneAndTwoThreads) {
  const std::string s = spec(kMixedSpec);
  ASSERT_EQ(test::run_cli("sweep " + s + " -o " + path("t1.h5") + " --threads 1 -q").exit_code, 0);
  ASSERT_EQ(test::run_cli("sweep " + s + " -o " + path("t2.h5") + " --threads 2 -q").exit_code, 0);
  expect_same_datasets(path("t1.h5"), path("t2.h5"), kMixedDatasets);
}

TEST_F(SweepEngine, MergedShardsEqualAnUnshardedRunForSeveralSplits) {
  const std::string s = spec(kMixedSpec);
  ASSERT_EQ(test::run_cli("sweep " + s + " -o " + path("all.h5") + " --threads 2 -q").exit_code, 0);
  for (int n : {2, 3, 6}) {
    std::string files;
    for (int k = n - 1; k >= 0; --k) {  // shards given out of order on purpose
      const std::string f = path(std::to_string(k) + "of" + std::to_string(n) + ".h5");
      const auto r = test::run_cli("sweep " + s + " -o " + f + " --shard " + std::to_string(k) +
                                   "/" + std::to_string(n) + " --threads 1 -q");
      ASSERT_EQ(r.exit_code, 0) << r.err;
      files += " " + f;
    }
    const std::string merged = path(std::to_string(n) + "-merged.h5");
    const auto r = test::run_cli("sweep-merge -o " + merged + files);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    expect_same_datasets(path("all.h5"), merged, kMixedDatasets);
    EXPECT_EQ(read_number_attribute(merged, "/", "complete"), 1.0);
  }
}

TEST_F(SweepEngine, MergeRejectsAnIncompleteSetOfShards) {
  const std::string s = spec(kMixedSpec);
  ASSERT_EQ(test::run_cli("sweep " + s + " -o " + path("a.h5") + " --shard 0/3 -q").exit_code, 0);
  ASSERT_EQ(test::run_cli("sweep " + s + " -o " + path("b.h5") + " --shard 2/3 -q").exit_code, 0);
  const auto r = test::run_cli("sweep-merge -o " + path("m.h5") + " " + path("a.h5") + " " +
                               path("b.h5"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("2 files given for 3 shards"));
  EXPECT_FALSE(fs::exists(path("m.h5")));
}

TEST_F(SweepEngine, StoppedRunLeavesNoOutputAndResumesToTheUninterruptedResult) {
  const std::string s = spec(kMixedSpec);
  ASSERT_EQ(test::run_cli("sweep " + s + " -o " + path("ref.h5") + " --threads 1 -q").exit_code, 0);
  for (int k : {1, 3, 5}) {
    const std::string out = path(std::to_string(k) + "-run.h5");
    const auto stopped = test::run_cli("sweep " + s + " -o " + out + " --threads 2 -q " +
                                       "--stop-after-chunks " + std::to_string(k));
    EXPECT_EQ(stopped.exit_code, 3);
    EXPECT_THAT(stopped.err, HasSubstr("--resume"));
    EXPECT_FALSE(fs::exists(out)) << "an unfinished run must not leave a finished-looking file";
    EXPECT_TRUE(fs::exists(out + ".partial"));
    // Starting afresh over an unfinished run is refused rather than losing it.
    EXPECT_EQ(test::run_cli("sweep " + s + " -o " + out + " -q").exit_code, 2);
    const auto resumed = test::run_cli("sweep " + s + " -o " + out + " --threads 2 --resume");
    ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
    EXPECT_THAT(resumed.err, HasSubstr(std::to_string(6 - k) + " chunks computed, " +
                                       std::to_string(k) + " from the checkpoint"));
    EXPECT_FALSE(fs::exists(out + ".partial"));
    expect_same_datasets(path("ref.h5"), out, kMixedDatasets);
  }
}

TEST_F(SweepEngine, TornLastRecordIsCutOffOnResume) {
  const std::string s = spec(kMixedSpec);
  ASSERT_EQ(test::run_cli("sweep " + s + " -o " + path("ref.h5") + " -q").exit_code, 0);
  const std::string out = path("torn.h5");
  EXPECT_EQ(test::run_cli("sweep " + s + " -o " + out + " -q --stop-after-chunks 2").exit_code, 3);
  // A kill in the middle of writing chunk 3: half a record at the end.
  const std::string journal = slurp(out + ".partial");
  const std::string record = journal.substr(64, (journal.size() - 64) / 2);
  std::ofstream(out + ".partial", std::ios::binary | std::ios::app)
      << record.substr(0, record.size() / 2);
  const auto r = test::run_cli("sweep " + s + " -o " + out + " --resume");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("2 from the checkpoint"));
  expect_same_datasets(path("ref.h5"), out, kMixedDatasets);
}

/// The first occurrence of `needle` in `hay` (npos when none).
std::size_t find_bytes(const std::string& hay, const void* needle, std::size_t n) {
  return hay.find(std::string(static_cast<const char*>(needle), n));
}

TEST_F(SweepEngine, AnHdf5OutputIsWrittenOnceAndItsCheckpointHoldsOnlyDigests) {
  const std::string s = spec(kMixedSpec);
  ASSERT_EQ(test::run_cli("sweep " + s + " -o " + path("ref.h5") + " -q").exit_code, 0);
  const std::string out = path("o.h5");
  ASSERT_EQ(test::run_cli("sweep " + s + " -o " + out + " -q --stop-after-chunks 3").exit_code, 3);
  // Header of 64 bytes and 3 records of [magic, chunk, length, digest, checksum]: no values.
  EXPECT_EQ(fs::file_size(out + ".partial"), 64u + 3u * 40u);
  // The values of the finished chunks are in the data store, the file that becomes the output.
  const std::string store = slurp(out + ".partial.data");
  const DatasetValues ref = read_dataset(path("ref.h5"), "quantities/H22");
  const std::size_t row = ref.values.size() / ref.dims[0];  // doubles per point
  EXPECT_NE(find_bytes(store, &ref.values[2 * row + 7], 16), std::string::npos);   // chunk 1
  EXPECT_EQ(find_bytes(store, &ref.values[10 * row + 7], 16), std::string::npos);  // chunk 5
  const auto r = test::run_cli("sweep " + s + " -o " + out + " --resume");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("3 chunks computed, 3 from the checkpoint"));
  EXPECT_FALSE(fs::exists(out + ".partial.data"));
  expect_same_datasets(path("ref.h5"), out, kMixedDatasets);
  // the factorial layout, written when the store was created, survives the final attributes
  for (const std::string& f : {path("ref.h5"), out}) {
    EXPECT_EQ(read_string_list_attribute(f, "/", "factorial_axes"),
              (std::vector<std::string>{"kw", "Omega"}));
    EXPECT_EQ(read_string_list_attribute(f, "/", "factorial_shape"),
              (std::vector<std::string>{"4", "3"}));
  }
}

TEST_F(SweepEngine, ResumeAfterAKillBetweenTheRenameAndTheCheckpointsRemovalKeepsTheOutput) {
  const std::string s = spec(kMixedSpec);
  const std::string out = path("o.h5");
  // Killed right before the rename: every chunk recorded, the store complete.
  const auto killed = test::run_cli_shell("export RINGTIRE_FAULT=kill-before-rename;",
                                          "sweep " + s + " -o " + out + " -q");
  ASSERT_EQ(killed.signal, SIGKILL);
  ASSERT_FALSE(fs::exists(out));
  const std::string journal = slurp(out + ".partial");
  ASSERT_EQ(test::run_cli("sweep " + s + " -o " + out + " -q --resume").exit_code, 0);
  const std::string finished = slurp(out);
  // the state of a run killed after renaming its file into place, before removing the checkpoint
  write_file(out + ".partial", journal);
  const auto r = test::run_cli("sweep " + s + " -o " + out + " --resume");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("is complete; removed its checkpoint"));
  EXPECT_FALSE(fs::exists(out + ".partial"));
  EXPECT_EQ(slurp(out), finished);  // not recomputed, not rewritten
}

TEST_F(SweepEngine, ResumeRecomputesAChunkThatTheDataStoreNoLongerHoldsIntact) {
  const std::string s = spec(kMixedSpec);
  ASSERT_EQ(test::run_cli("sweep " + s + " -o " + path("ref.h5") + " -q").exit_code, 0);
  const std::string out = path("o.h5");
  ASSERT_EQ(test::run_cli("sweep " + s + " -o " + out + " -q --stop-after-chunks 3").exit_code, 3);
  // One value of chunk 1 (points 2, 3) overwritten in the store, as a torn write would leave it.
  std::string store = slurp(out + ".partial.data");
  const DatasetValues ref = read_dataset(path("ref.h5"), "quantities/H22");
  const std::size_t row = ref.values.size() / ref.dims[0];
  const std::size_t at = find_bytes(store, &ref.values[3 * row + 11], 16);
  ASSERT_NE(at, std::string::npos);
  store[at + 3] = static_cast<char>(store[at + 3] ^ 0x5a);
  write_file(out + ".partial.data", store);
  const auto r = test::run_cli("sweep " + s + " -o " + out + " --resume");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("1 chunk of the checkpoint were not intact"));
  EXPECT_THAT(r.err, HasSubstr("4 chunks computed, 2 from the checkpoint"));
  expect_same_datasets(path("ref.h5"), out, kMixedDatasets);
}

TEST_F(SweepEngine, ResumeWithoutTheDataStoreComputesEveryChunkAgain) {
  const std::string s = spec(kMixedSpec);
  ASSERT_EQ(test::run_cli("sweep " + s + " -o " + path("ref.h5") + " -q").exit_code, 0);
  const std::string out = path("o.h5");
  ASSERT_EQ(test::run_cli("sweep " + s + " -o " + out + " -q --stop-after-chunks 2").exit_code, 3);
  fs::remove(out + ".partial.data");
  const auto r = test::run_cli("sweep " + s + " -o " + out + " --resume");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("6 chunks computed, 0 from the checkpoint"));
  expect_same_datasets(path("ref.h5"), out, kMixedDatasets);
}

TEST_F(SweepEngine, CompressedOutputHoldsTheSameValuesAndResumes) {
  const std::string s = spec(kMixedSpec);
  ASSERT_EQ(test::run_cli("sweep " + s + " -o " + path("ref.h5") + " -q").exit_code, 0);
  const std::string z = spec(
      std::string(kMixedSpec) + "\n[output]\ncompression = \"deflate\"\ncompression_level = 6\n",
      "z.toml");
  const std::string out = path("z.h5");
  ASSERT_EQ(test::run_cli("sweep " + z + " -o " + out + " -q --stop-after-chunks 2").exit_code, 3);
  // A compressed file's chunk index changes with every chunk: the checkpoint keeps the values.
  EXPECT_GT(fs::file_size(out + ".partial"), 64u + 2u * 2u * 300u * 3u * 16u);
  const auto r = test::run_cli("sweep " + z + " -o " + out + " --resume --threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_datasets(path("ref.h5"), out, kMixedDatasets);
  const DatasetValues h = read_dataset(out, "quantities/H22");
  EXPECT_EQ(h.filters, (std::vector<std::string>{"shuffle", "deflate"}));
  EXPECT_TRUE(read_dataset(path("ref.h5"), "quantities/H22").filters.empty());
}

TEST_F(SweepEngine, Float32OutputIsTheFloat64ResultRoundedToSinglePrecision) {
  const std::string s = spec(kMixedSpec);
  ASSERT_EQ(test::run_cli("sweep " + s + " -o " + path("ref.h5") + " -q").exit_code, 0);
  const std::string f =
      spec(std::string(kMixedSpec) + "\n[output]\nprecision = \"float32\"\n", "f.toml");
  const std::string out = path("f.h5");
  ASSERT_EQ(test::run_cli("sweep " + f + " -o " + out + " -q --stop-after-chunks 4").exit_code, 3);
  ASSERT_EQ(test::run_cli("sweep " + f + " -o " + out + " -q --resume").exit_code, 0);
  for (const char* name : {"quantities/H22", "quantities/natural_frequencies"}) {
    const DatasetValues a = read_dataset(path("ref.h5"), name), b = read_dataset(out, name);
    EXPECT_EQ(b.stored_bytes, a.stored_bytes / 2) << name;  // complex64 / float32
    ASSERT_EQ(a.values.size(), b.values.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.values.size(); ++i) {
      const double rounded = static_cast<double>(static_cast<float>(a.values[i]));
      if (std::memcmp(&rounded, &b.values[i], sizeof rounded) != 0) ++differ;
    }
    EXPECT_EQ(differ, 0u) << name;
  }
  // The points and statuses stay exact.
  expect_same_datasets(path("ref.h5"), out, {"points/kw", "points/Omega"});
  EXPECT_EQ(read_status(path("ref.h5"), "H22"), read_status(out, "H22"));
  EXPECT_THAT(read_string_attribute(out, "quantities/H22", "precision"), HasSubstr("float32"));
}

TEST_F(SweepEngine, ResumeRefusesTheCheckpointOfAnotherSpec) {
  const std::string s = spec(kMixedSpec);
  EXPECT_EQ(test::run_cli("sweep " + s + " -o " + path("o.h5") + " -q --stop-after-chunks 1").exit_code,
            3);
  spec(std::string(kMixedSpec) + "\n# edited\n");
  const auto r = test::run_cli("sweep " + s + " -o " + path("o.h5") + " --resume");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("different spec"));
}

// 600 points in 200 chunks of natural frequencies: long enough to be killed part way.
constexpr const char* kLongSpec = R"(
[design]
chunk_points = 3
[[axis]]
param = "EA"
log = { from = 1e4, to = 1e8, count = 600 }
[model]
ring = "extensible"
Omega = 50.0
[[quantity]]
kind = "natural_frequencies"
n = [1, 2, 3, 4]
set = "both"
)";

/// Starts `ringtire sweep` as a child and sends it `sig` once its checkpoint has grown past
/// min_bytes (or lets it finish). Returns true when the signal was sent; `exit_status` is the
/// child's exit code (or -1 when it died from the signal).
bool run_and_kill(const std::string& spec_path, const std::string& out, std::uintmax_t min_bytes,
                  int sig = SIGKILL, int* exit_status = nullptr) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int devnull = ::open("/dev/null", O_WRONLY);
    ::dup2(devnull, 1);
    ::dup2(devnull, 2);
    ::execl(RINGTIRE_EXE, RINGTIRE_EXE, "sweep", spec_path.c_str(), "-o", out.c_str(),
            "--threads", "2", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const std::string journal = out + ".partial";
  bool killed = false;
  while (true) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) {  // finished before the signal
      if (exit_status) *exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      break;
    }
    std::error_code ec;
    if (fs::exists(journal, ec) && fs::file_size(journal, ec) >= min_bytes) {
      ::kill(pid, sig);
      ::waitpid(pid, &status, 0);
      if (exit_status) *exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      killed = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  return killed;
}

TEST_F(SweepEngine, ResumeAfterSigkillAtSeveralPointsEqualsAnUninterruptedRun) {
  const std::string s = spec(kLongSpec);
  ASSERT_EQ(test::run_cli("sweep " + s + " -o " + path("ref.h5") + " --threads 1 -q").exit_code, 0);
  // One record of an HDF5 output's checkpoint: the chunk's digest (8 bytes) in 32 bytes of
  // framing; the values are in the data store.
  constexpr std::uintmax_t kRecord = 8 + 32;
  int killed = 0;
  for (std::uintmax_t records : {1, 20, 120}) {
    const std::string out = path(std::to_string(records) + "-records.h5");
    if (run_and_kill(s, out, 64 + records * kRecord)) {
      ++killed;
      EXPECT_FALSE(fs::exists(out));
      const auto r = test::run_cli("sweep " + s + " -o " + out + " --threads 2 --resume");
      ASSERT_EQ(r.exit_code, 0) << r.err;
      EXPECT_THAT(r.err, ::testing::Not(HasSubstr(" 0 from the checkpoint")));
    }
    expect_same_datasets(path("ref.h5"), out, {"quantities/natural_frequencies", "points/EA"});
  }
  EXPECT_GE(killed, 1) << "every run finished before it could be killed";
}

TEST_F(SweepEngine, SigintExitsCleanlyWithAResumableCheckpoint) {
  const std::string s = spec(kLongSpec);
  ASSERT_EQ(test::run_cli("sweep " + s + " -o " + path("ref.h5") + " --threads 1 -q").exit_code, 0);
  const std::string out = path("int.h5");
  int status = 0;
  if (run_and_kill(s, out, 64 + 10 * (8 + 32), SIGINT, &status)) {
    EXPECT_EQ(status, 130);  // a clean exit, not death by the signal
    EXPECT_FALSE(fs::exists(out));
    const auto r = test::run_cli("sweep " + s + " -o " + out + " --resume");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  expect_same_datasets(path("ref.h5"), out, {"quantities/natural_frequencies"});
}

TEST_F(SweepEngine, Hdf5FileCarriesValuesUnitsAndProvenance) {
  const std::string text = R"(
[model]
Omega = 30.0
[[axis]]
param = "EI"
values = [0.5, 0.706, 2.0]
[[quantity]]
kind = "natural_frequencies"
n = [2, 5]
branch = "backward"
)";
  const std::string s = spec(text);
  const std::string out = path("nf.h5");
  ASSERT_EQ(test::run_cli("sweep " + s + " -o " + out + " -q").exit_code, 0);
  const DatasetValues v = read_dataset(out, "quantities/natural_frequencies");
  ASSERT_EQ(v.dims, (std::vector<unsigned long long>{3, 2}));
  // Independent path: the solver called directly for each point.
  const double EI[] = {0.5, 0.706, 2.0};
  const int ns[] = {2, 5};
  for (int p = 0; p < 3; ++p) {
    TireParams params = preset("bohm");
    params.EI = EI[p];
    for (int c = 0; c < 2; ++c) {
      double expect = NAN;
      for (const auto& r : natural_frequencies(params, ModeOptions{}, ns[c], 30.0)) {
        if (r.set == FrequencySet::low && r.branch == Branch::backward) expect = r.omega_rad_s;
      }
      EXPECT_EQ(v.values[p * 2 + c], expect) << "point " << p << " n " << ns[c];
    }
  }
  EXPECT_EQ(read_string_attribute(out, "quantities/natural_frequencies", "unit"), "rad/s");
  EXPECT_EQ(read_string_list_attribute(out, "quantities/natural_frequencies", "columns"),
            (std::vector<std::string>{"n=2 low backward", "n=5 low backward"}));
  EXPECT_EQ(read_string_attribute(out, "points/EI", "unit"), "N m^2");
  EXPECT_EQ(read_dataset(out, "points/EI").values, (std::vector<double>{0.5, 0.706, 2.0}));
  EXPECT_EQ(read_string_attribute(out, "/", "spec"), text);
  EXPECT_THAT(read_string_attribute(out, "/", "command_line"), HasSubstr("ringtire sweep"));
  EXPECT_THAT(read_string_attribute(out, "/", "start_time"), ::testing::MatchesRegex("20..-..-..T..:..:..Z"));
  EXPECT_FALSE(read_string_attribute(out, "/", "ringtire_commit").empty());
  EXPECT_EQ(read_number_attribute(out, "/", "complete"), 1.0);
  EXPECT_EQ(read_string_attribute(out, "base_parameters/kw", "unit"), "N/m^2");
}

TEST_F(SweepEngine, CsvHoldsTheSameNumbersAsHdf5) {
  const std::string s = spec(kMixedSpec);
  ASSERT_EQ(test::run_cli("sweep " + s + " -o " + path("o.h5") + " -q").exit_code, 0);
  ASSERT_EQ(test::run_cli("sweep " + s + " -o " + path("o.csv") + " -q").exit_code, 0);
  const auto csv = test::parse_csv(slurp(path("o.csv")));
  ASSERT_EQ(csv.rows.size(), 12u * 300u);
  const DatasetValues h22 = read_dataset(path("o.h5"), "quantities/H22");
  const DatasetValues nf = read_dataset(path("o.h5"), "quantities/natural_frequencies");
  for (std::size_t row : {std::size_t{0}, std::size_t{1234}, std::size_t{3599}}) {
    const std::size_t p = row / 300, f = row % 300;
    EXPECT_EQ(csv.num(row, "H22_re_m_per_N"), h22.values[(p * 300 + f) * 2]);
    EXPECT_EQ(csv.num(row, "H22_im_m_per_N"), h22.values[(p * 300 + f) * 2 + 1]);
    EXPECT_EQ(csv.num(row, "natural_frequencies_n_3_low_backward_rad_s"), nf.values[p * 6 + 5]);
  }
}

TEST_F(SweepEngine, SingularPointIsRecordedAsStatusAndTheSweepGoesOn) {
  // omega = 0: the receptance of the free wheel to ground is infinite (rigid-body motion).
  const std::string s = spec(R"(
[[axis]]
param = "lambda"
values = [0.0, 0.05]
[frequency]
unit = "rad/s"
values = [0.0, 100.0, 200.0]
[[quantity]]
kind = "frf"
function = "H44"
[[quantity]]
kind = "natural_frequencies"
n = [2]
)");
  const auto r = test::run_cli("sweep " + s + " -o " + path("o.h5") + " -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_status(path("o.h5"), "H44"), (std::vector<std::uint8_t>{1, 1}));
  EXPECT_EQ(read_status(path("o.h5"), "natural_frequencies"), (std::vector<std::uint8_t>{0, 0}));
  const DatasetValues v = read_dataset(path("o.h5"), "quantities/H44");
  for (int p = 0; p < 2; ++p) {
    EXPECT_FALSE(std::isfinite(v.values[p * 6]));
    for (int i = 2; i < 6; ++i) EXPECT_TRUE(std::isfinite(v.values[p * 6 + i]));  // 100, 200 rad/s
  }
}

TEST_F(SweepEngine, ResonancesOfH22ApproachTheNaturalFrequenciesAsDampingVanishes) {
  // Free, non-rotating, in-extensible ring: the radial driving-point receptance H22 peaks at the
  // natural frequencies of orders n = 1..6 (n = 0 has no radial motion in the in-extensible ring).
  const SweepSpec sp = parse_sweep_spec(R"(
[base.set]
lambda = 0.002
[model]
modes = 200
[frequency]
unit = "rad/s"
lin = { from = 300, to = 1200, count = 9001 }
[[quantity]]
kind = "frf_peaks"
function = "H22"
which = "resonance"
count = 6
)", "metrics.toml");
  const Plan plan(sp, Shard{}, "test");
  ChunkEvaluator eval(plan, 2);
  ChunkData data;
  eval.compute(0, data);
  ASSERT_EQ(data.status[0][0], 0);
  // lambda = 0.002 shifts a peak by O(lambda^2) itself; the neighbouring modes' background
  // shifts it by about 1e-4 relative (measured 0.6e-4 .. 1.0e-4).
  constexpr double kTolRelative = 3e-4;
  for (int n = 1; n <= 6; ++n) {
    double omega_n = NAN;
    for (const auto& r : natural_frequencies(sp.base, ModeOptions{}, n, 0.0)) {
      if (r.set == FrequencySet::low && r.branch == Branch::forward) omega_n = r.omega_rad_s;
    }
    const double resonance = data.values[0][(n - 1) * 2];  // parts: omega, peak
    EXPECT_NEAR(resonance / omega_n, 1.0, kTolRelative) << "n = " << n;
  }
}

TEST_F(SweepEngine, ContactQuantityEqualsTheContactSolverCalledDirectly) {
  const std::string s = spec(R"(
[base.set]
lambda = 0.1
[[axis]]
param = "Omega"
values = [0.0, 100.0]
[[quantity]]
kind = "contact"
d0 = [0.01, 0.02]
modes = 40
)");
  ASSERT_EQ(test::run_cli("sweep " + s + " -o " + path("c.h5") + " -q").exit_code, 0);
  const DatasetValues phi_f = read_dataset(path("c.h5"), "quantities/phi_f");
  const DatasetValues fz = read_dataset(path("c.h5"), "quantities/Fz");
  ASSERT_EQ(phi_f.dims, (std::vector<unsigned long long>{2, 2}));
  EXPECT_EQ(read_string_attribute(path("c.h5"), "quantities/Fz", "unit"), "N");
  TireParams p = preset("bohm");
  p.lambda = 0.1;
  const double omegas[] = {0.0, 100.0}, d0s[] = {0.01, 0.02};
  for (int i = 0; i < 2; ++i) {
    for (int k = 0; k < 2; ++k) {
      ContactOptions o;
      o.n_modes = 40;
      o.Omega_rad_s = omegas[i];
      const ContactSolution sol = solve_contact_deflection(p, o, d0s[k]);
      EXPECT_EQ(phi_f.values[i * 2 + k], sol.phi_f_rad);
      EXPECT_EQ(fz.values[i * 2 + k], sol.Fz_N);
    }
  }
  EXPECT_EQ(read_status(path("c.h5"), "Fz"), (std::vector<std::uint8_t>{0, 0}));
}

TEST_F(SweepEngine, ModesToleranceChoosesTheNumberOfModesPerPointAsChooseModesDoes) {
  // No axes: a single point (the base); N from the tolerance, not from `modes`.
  const std::string s = spec(R"(
[model]
modes = 5
modes_tolerance = 1e-4
[frequency]
unit = "Hz"
lin = { from = 5, to = 300, count = 200 }
[[quantity]]
kind = "frf"
function = "H22"
)");
  ASSERT_EQ(test::run_cli("sweep " + s + " -o " + path("t.h5") + " -q").exit_code, 0);
  const DatasetValues v = read_dataset(path("t.h5"), "quantities/H22");
  ASSERT_EQ(v.dims, (std::vector<unsigned long long>{1, 200}));
  const SweepSpec sp = parse_sweep_spec(slurp(s), s);
  FrfOptions o;
  o.modes = choose_modes(sp.base, o, sp.frequencies_rad_s, 1e-4);
  EXPECT_GT(o.modes, 5);
  const FrfModel model(sp.base, o);
  FrfBlockWorkspace ws(model);  // the engine's evaluation: the same numbers bit for bit
  const auto fns = resolve_functions({"H22"}, o);
  for (std::size_t i : {std::size_t{0}, std::size_t{99}, std::size_t{199}}) {
    std::complex<double> h;
    evaluate_named_block(model, ws, std::span(&sp.frequencies_rad_s[i], 1), fns,
                         ringtire::Quantity::receptance, std::span(&h, 1));
    EXPECT_EQ(v.values[2 * i], h.real());
    EXPECT_EQ(v.values[2 * i + 1], h.imag());
  }
}

}  // namespace
}  // namespace ringtire::sweeps

namespace ringtire::sweeps {
namespace {

TEST_F(SweepEngine, TreadbandTransferFunctionsAtGivenPointsEqualTheSolverCalledDirectly) {
  // points = "PHI,PHI0" selects T(phi, phi0) of Eq. (6.11), as `ringtire frf --points`.
  const std::string s = spec(R"(
[model]
modes = 30
[[axis]]
param = "Omega"
values = [0.0, 80.0]
[frequency]
unit = "rad/s"
lin = { from = 100, to = 900, count = 5 }
[[quantity]]
kind = "frf"
functions = ["T22", "T21"]
points = "0,-90"
)");
  ASSERT_EQ(test::run_cli("sweep " + s + " -o " + path("t.h5") + " -q").exit_code, 0);
  const DatasetValues t22 = read_dataset(path("t.h5"), "quantities/T22");
  ASSERT_TRUE(t22.is_complex);
  ASSERT_EQ(t22.values.size(), 2u * 5u * 2u);
  const double omegas[] = {0.0, 80.0};
  for (int i = 0; i < 2; ++i) {
    FrfOptions o;
    o.modes = 30;
    o.Omega_rad_s = omegas[i];
    o.phi_rad = 0.0;
    o.phi0_rad = -0.5 * std::numbers::pi;
    const FrfModel model(preset("bohm"), o);
    FrfBlockWorkspace ws(model);  // the engine's evaluation: the same numbers bit for bit
    const auto fns = resolve_functions({"T22"}, o);
    for (int k = 0; k < 5; ++k) {
      std::complex<double> v;
      const double w = 100.0 + 200.0 * k;
      evaluate_named_block(model, ws, std::span(&w, 1), fns, ringtire::Quantity::receptance,
                           {&v, 1});
      EXPECT_EQ(t22.values[(i * 5 + k) * 2], v.real()) << i << " " << k;
      EXPECT_EQ(t22.values[(i * 5 + k) * 2 + 1], v.imag()) << i << " " << k;
    }
  }
  const std::string bad = spec(R"(
[frequency]
unit = "rad/s"
lin = { from = 100, to = 900, count = 5 }
[[quantity]]
kind = "frf"
function = "T22"
points = "zero"
)", "bad.toml");
  const auto r = test::run_cli("sweep " + bad + " -o " + path("b.h5") + " -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("PHI,PHI0"));
}

}  // namespace
}  // namespace ringtire::sweeps
