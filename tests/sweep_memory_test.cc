// The in-memory sweep: the same values, bitwise, as the HDF5 file of `ringtire sweep` for real,
// complex and multi-part quantities and any thread count, and the natural frequencies of the
// modes solver called directly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <ringtire/modes.h>
#include <ringtire/sweep/memory.h>
#include <ringtire/sweep/output.h>
#include <ringtire/sweep/spec.h>
#include "tests/test_support.h"

namespace ringtire::sweeps {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSpec = R"(
[model]
modes = 30
[design]
chunk_points = 2
[[axis]]
param = "kw"
values = [5e5, 1e6]
[[axis]]
param = "kv"
coupled = { param = "kw", factor = 0.6 }
[[axis]]
param = "Omega"
values = [0.0, 50.0, 100.0]
[frequency]
unit = "Hz"
lin = { from = 5, to = 200, count = 40 }
[[quantity]]
kind = "natural_frequencies"
n = [1, 2]
[[quantity]]
kind = "frf"
functions = ["H22", "Ha1"]
[[quantity]]
kind = "contact"
d0 = [0.01]
modes = 30
)";

bool bitwise_equal(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(SweepInMemory, EqualsTheHdf5FileOfRingtireSweepBitwise) {
  const std::string dir = test::temp_dir("sweep_memory");
  const std::string spec_path = dir + "/s.toml";
  std::ofstream(spec_path) << kSpec;
  ASSERT_EQ(test::run_cli("sweep " + spec_path + " -o " + dir + "/s.h5 -q").exit_code, 0);

  const SweepSpec spec = parse_sweep_spec(kSpec, "s.toml");
  for (int threads : {1, 2}) {
    const SweepResult r = run_in_memory(spec, threads);
    ASSERT_EQ(r.points, 6u);
    ASSERT_EQ(r.axes, (std::vector<std::string>{"kw", "Omega", "kv"}));
    for (const auto& d : r.datasets) {
      const DatasetValues v = read_dataset(dir + "/s.h5", "quantities/" + d.name);
      EXPECT_EQ(v.is_complex, d.is_complex) << d.name;
      EXPECT_TRUE(bitwise_equal(v.values, d.values)) << d.name << ", threads " << threads;
      EXPECT_EQ(read_status(dir + "/s.h5", d.name), d.status) << d.name;
    }
    EXPECT_EQ(r.datasets.size(), 1u + 2u + 6u);  // frequencies, two FRFs, six contact results
    EXPECT_EQ(r.dataset("Fz").entries, 1u);
    EXPECT_EQ(r.dataset("H22").entries, 40u);
  }
  fs::remove_all(dir);
}

TEST(SweepInMemory, NaturalFrequenciesEqualTheModesSolverAtEveryPoint) {
  const SweepSpec spec = parse_sweep_spec(kSpec, "s.toml");
  const SweepResult r = run_in_memory(spec, 2);
  const ResultDataset& d = r.dataset("natural_frequencies");
  const std::size_t kw = r.axis_index("kw"), Om = r.axis_index("Omega"), kv = r.axis_index("kv");
  for (std::size_t p = 0; p < r.points; ++p) {
    TireParams t = preset("bohm");
    t.kw = r.axis(p, kw);
    t.kv = r.axis(p, kv);
    EXPECT_DOUBLE_EQ(t.kv, 0.6 * t.kw);  // the coupled axis follows its target
    for (const auto& root : natural_frequencies(t, ModeOptions{}, 2, r.axis(p, Om))) {
      if (root.set != FrequencySet::low) continue;
      const std::string label =
          std::string("n=2 low ") + (root.branch == Branch::forward ? "forward" : "backward");
      EXPECT_EQ(d.at(p, d.column(label)), root.omega_rad_s) << label << " at point " << p;
    }
  }
}

TEST(SweepInMemory, RejectsABadSpecBeforeAnyWork) {
  SweepSpec spec = parse_sweep_spec(kSpec, "s.toml");
  spec.axes[0].values = {-1.0};
  EXPECT_THROW(run_in_memory(spec, 1), InputError);
}

}  // namespace
}  // namespace ringtire::sweeps
