// The mode_shape sweep quantity against solver/include/ringtire/modes.h called directly, and the Ch. 3 report
// figures against `ringtire sweep` runs of the same specs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "reports/figure.h"
#include "reports/report.h"
#include <ringtire/modes.h>
#include <ringtire/sweep/memory.h>
#include <ringtire/sweep/output.h>
#include <ringtire/sweep/spec.h>
#include "tests/test_support.h"

namespace ringtire {
namespace {

sweeps::SweepSpec parse(const std::string& text) {
  return sweeps::parse_sweep_spec(text, "test.toml");
}

const char* kShapeSpec = R"(
[base]
preset = "bohm"
[model]
ring = "extensible"
wheel = "free"
Omega = 50.0
[[axis]]
param = "EA"
values = [2e5, 1e6, 1e7]
[[quantity]]
kind = "mode_shape"
name = "s2"
n = 2
set = "low"
branch = "backward"
points = 37
[[quantity]]
kind = "mode_shape"
name = "s1"
n = 1
set = "high"
branch = "forward"
points = 37
[[quantity]]
kind = "mode_shape"
name = "s0"
n = 0
set = "high"
points = 37
)";

struct Request {
  const char* name;
  int n;
  FrequencySet set;
  Branch branch;
};

TEST(ModeShapeQuantity, EqualsTheSolversSampledModeShapeAtEveryPoint) {
  const sweeps::SweepSpec spec = parse(kShapeSpec);
  const sweeps::SweepResult r = sweeps::run_in_memory(spec, 2);
  ModeOptions opt;
  opt.ring = RingType::extensible;
  opt.wheel = WheelType::free;
  const Request reqs[] = {{"s2", 2, FrequencySet::low, Branch::backward},
                          {"s1", 1, FrequencySet::high, Branch::forward},
                          {"s0", 0, FrequencySet::high, Branch::forward}};
  ASSERT_EQ(r.points, 3u);
  for (const Request& q : reqs) {
    const auto& w = r.dataset(std::string(q.name) + "_w");
    const auto& v = r.dataset(std::string(q.name) + "_v");
    ASSERT_EQ(w.entries, 37u);
    ASSERT_EQ(v.entries, 37u);
    for (std::size_t p = 0; p < r.points; ++p) {
      TireParams tp = spec.base;
      tp.EA = r.axis(p, r.axis_index("EA"));
      // The reference: natural_frequencies -> natural_mode -> sample_mode_shape, called here.
      const NaturalFrequency* root = nullptr;
      const auto roots = natural_frequencies(tp, opt, q.n, 50.0);
      for (const auto& f : roots) {
        if (f.set == q.set && f.branch == q.branch) root = &f;
      }
      ASSERT_NE(root, nullptr);
      const SampledShape ref = sample_mode_shape(natural_mode(tp, opt, q.n, 50.0, *root), 37);
      EXPECT_EQ(w.status[p], 0) << q.name;
      for (std::size_t i = 0; i < 37; ++i) {
        // The same functions with the same arguments: the same bits.
        EXPECT_EQ(w.at(p, i), ref.w[i]) << q.name << " point " << p << " angle " << i;
        EXPECT_EQ(v.at(p, i), ref.v[i]) << q.name << " point " << p << " angle " << i;
        const std::string& label = w.columns[i];
        EXPECT_EQ(std::stod(label.substr(label.find('=') + 1)), ref.theta_rad[i]) << label;
      }
    }
  }
}

TEST(ModeShapeQuantity, IsAPureHarmonicOfOrderNWithUnitPeak) {
  // An independent property of Eq. (3.22): w = 2 Re(A e^{j n theta}), v = 2 Re(B e^{j n theta})
  // are pure harmonics of order n, so their samples fit a cos/sin pair of order n exactly (a
  // discrete Fourier projection); natural_mode makes A real and positive (w = 2 A cos n theta)
  // and the larger peak of w and v equal to 1.
  constexpr double kTolHarmonic = 1e-12;  // rounding of 37 samples of unit amplitude
  const sweeps::SweepResult r = sweeps::run_in_memory(parse(kShapeSpec), 1);
  const auto& w = r.dataset("s2_w");
  const auto& v = r.dataset("s2_v");
  const double N = 36.0;  // distinct samples (the last repeats theta = 0)
  for (std::size_t p = 0; p < r.points; ++p) {
    double aw = 0, bw = 0, av = 0, bv = 0;
    for (std::size_t i = 0; i < 36; ++i) {
      const double th = 2.0 * std::numbers::pi * static_cast<double>(i) / N;
      aw += 2.0 / N * w.at(p, i) * std::cos(2 * th);
      bw += 2.0 / N * w.at(p, i) * std::sin(2 * th);
      av += 2.0 / N * v.at(p, i) * std::cos(2 * th);
      bv += 2.0 / N * v.at(p, i) * std::sin(2 * th);
    }
    double residual = 0.0;
    for (std::size_t i = 0; i < 37; ++i) {
      const double th = 2.0 * std::numbers::pi * static_cast<double>(i) / N;
      residual = std::max(residual, std::abs(w.at(p, i) - aw * std::cos(2 * th) -
                                             bw * std::sin(2 * th)));
      residual = std::max(residual, std::abs(v.at(p, i) - av * std::cos(2 * th) -
                                             bv * std::sin(2 * th)));
    }
    EXPECT_LT(residual, kTolHarmonic) << "point " << p;
    const double amp = std::max(std::hypot(aw, bw), std::hypot(av, bv));
    EXPECT_NEAR(amp, 1.0, kTolHarmonic) << "point " << p;
    EXPECT_GT(aw, 0.0) << "point " << p;
    EXPECT_NEAR(bw, 0.0, kTolHarmonic) << "point " << p;
  }
}

TEST(ModeShapeQuantity, RejectsARootTheModelDoesNotHave) {
  const std::string inext = R"(
[model]
ring = "inextensible"
[[quantity]]
kind = "mode_shape"
n = 2
set = "high"
)";
  try {
    (void)sweeps::run_in_memory(parse(inext), 1);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("needs ring = \"extensible\""), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("mode_shape"), std::string::npos) << e.what();
  }
  const std::string points = R"(
[[quantity]]
kind = "mode_shape"
points = 1
)";
  EXPECT_THROW((void)sweeps::run_in_memory(parse(points), 1), InputError);
}

// ---- the report's Ch. 3 figures and `ringtire sweep` ------------------------------------------

const report::FigureResult* find(const std::vector<report::FigureResult>& all,
                                 const std::string& id) {
  for (const auto& r : all) {
    if (r.spec->id == id) return &r;
  }
  return nullptr;
}

TEST(ExampleSpecOfFig34, GivesTheReportsPanelDataInItsHdf5Output) {
  // Two routes to the same numbers: the report's ten panel specs, and the one example spec with a
  // log axis (the same grid formula as the report's logspace), run by the CLI into HDF5.
  constexpr double kTolSame = 1e-12;  // relative; allows a last-bit difference of the grid
  const std::string dir = test::temp_dir("fig34");
  const std::string h5 = dir + "/fig3_4.h5";
  const std::string example =
      std::string(RINGTIRE_SOURCE_DIR) + "/sweeps/examples/fig_3_4_bending_stiffness.toml";
  const auto run = test::run_cli("sweep " + example + " -o " + h5 + " --threads 2 -q");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto values = sweeps::read_dataset(h5, "/quantities/natural_frequencies");
  const auto labels =
      sweeps::read_string_list_attribute(h5, "/quantities/natural_frequencies", "columns");
  const auto ei = sweeps::read_dataset(h5, "/points/EI");
  ASSERT_EQ(values.dims.size(), 2u);
  const std::size_t points = values.dims[0];
  const std::size_t entries = values.dims[1];
  ASSERT_EQ(points, 81u);
  ASSERT_EQ(labels.size(), entries);

  const auto figs = report::compute_figures(report::select_figures({"3.4"}), {}, 2);
  const char letters[] = "abcdefghij";
  int compared = 0;
  for (int k = 0; k < 10; ++k) {
    const int n = 2 * (k / 2 + 1);
    const bool low = k % 2 == 0;
    const auto* fig = find(figs, std::string("3.4") + letters[k]);
    ASSERT_NE(fig, nullptr) << "panel " << letters[k];
    ASSERT_EQ(fig->status, "computed") << fig->message;
    const auto& t = fig->data.table;
    ASSERT_EQ(t.rows.size(), points);
    for (const char* b : {"forward", "backward"}) {
      const std::string label =
          "n=" + std::to_string(n) + (low ? " low " : " high ") + b;
      std::size_t e = 0;
      while (e < labels.size() && labels[e] != label) ++e;
      ASSERT_LT(e, labels.size()) << label;
      const std::string column = "omega_n" + std::to_string(n) + (low ? "_low" : "_high") +
                                 (std::string(b) == "forward" ? "_fwd" : "_bwd") + "_rad_s";
      const auto col = t.column(column);
      const auto x = t.column("EI_N_m2");
      for (std::size_t p = 0; p < points; ++p) {
        const double h = values.values[p * entries + e];
        EXPECT_NEAR(col[p], h, kTolSame * std::abs(h)) << column << " point " << p;
        EXPECT_NEAR(x[p], ei.values[p], kTolSame * ei.values[p]) << "EI point " << p;
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 10 * 2 * 81);
}

TEST(Chapter3Figures, WriteSpecsThatRingtireSweepReproducesBitwise) {
  // The report writes fig-ID.sweep.toml beside the CSV; the sweep of Fig. 3.2a's first group
  // (a group axis and a coupled axis) and of Fig. 3.7 (mode shapes) give the same numbers when
  // run by `ringtire sweep`.
  const std::string dir = test::temp_dir("ch3spec");
  for (const std::string id : {"3.2a", "3.7"}) {
    const report::FigureSpec* f = report::find_figure(id);
    ASSERT_NE(f, nullptr);
    ASSERT_FALSE(f->engine_sweeps.empty()) << id;
    const std::string toml = dir + "/" + report::figure_sweep_file(*f, 0);
    std::ofstream(toml) << sweeps::to_toml(f->engine_sweeps.front());
    const std::string h5 = dir + "/fig-" + id + ".h5";
    const auto run = test::run_cli("sweep " + toml + " -o " + h5 + " --threads 1 -q");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const sweeps::SweepResult mem =
        sweeps::run_in_memory(report::figure_sweep_spec(*f, 0, {}), 2);
    for (const auto& d : mem.datasets) {
      const auto file = sweeps::read_dataset(h5, "/quantities/" + d.name);
      ASSERT_EQ(file.values.size(), d.values.size()) << d.name;
      for (std::size_t i = 0; i < d.values.size(); ++i) {
        if (std::isnan(d.values[i])) {
          EXPECT_TRUE(std::isnan(file.values[i])) << d.name << " " << i;
        } else {
          EXPECT_EQ(file.values[i], d.values[i]) << d.name << " " << i;
        }
      }
    }
  }
}

}  // namespace
}  // namespace ringtire

// ---- natural_frequencies: set = "all" and value = growth / D / E
// ---------------------------------

namespace ringtire {
namespace {

// The in-extensible ring's condition w = -dv/dtheta (Eq. 2.24) fixes A = -j n B, so D = jB/A is
// -1/n for every root of order n >= 1, whatever the wheel and the speed.
constexpr double kInextensibleDTol = 1e-12;

sweeps::SweepResult all_roots(const std::string& model, const std::string& value) {
  return sweeps::run_in_memory(parse(R"(
[base]
preset = "bohm"
[model]
)" + model + R"(
[[axis]]
param = "Omega"
values = [0.0, 60.0, 150.0]
[[quantity]]
kind = "natural_frequencies"
name = "q"
n = [0, 1, 2, 3, 4, 5, 6]
set = "all"
value = ")" + value + "\"\n"),
                               1);
}

TEST(NaturalFrequenciesQuantity, TheInextensibleRingHasDEqualToMinusOneOverN) {
  for (const char* wheel : {"free", "fixed"}) {
    const auto r = all_roots(std::string("wheel = \"") + wheel + "\"", "D");
    const auto& d = r.dataset("q");
    ASSERT_EQ(d.roots.size(), d.entries);
    int checked = 0;
    for (std::size_t p = 0; p < r.points; ++p) {
      for (std::size_t e = 0; e < d.entries; ++e) {
        const sweeps::RootKey& k = d.roots[e];
        if (k.n == 0 || k.set == FrequencySet::rigid) continue;
        EXPECT_NEAR(d.at(p, e), -1.0 / k.n, kInextensibleDTol)
            << wheel << " n=" << k.n << " Omega=" << r.axis(p, 0);
        ++checked;
      }
    }
    EXPECT_EQ(checked, 3 * 6 * 2) << wheel;  // 3 speeds x n = 1..6 x (backward, forward)
  }
}

/// Every root of natural_frequencies() for n = 0..6 at the result's speeds, in order, bit for bit.
void expect_all_roots(const sweeps::SweepResult& r, const ModeOptions& opt) {
  const auto& d = r.dataset("q");
  const TireParams p = preset("bohm");
  for (std::size_t pt = 0; pt < r.points; ++pt) {
    std::size_t e = 0;
    for (int n = 0; n <= 6; ++n) {
      for (const auto& root : natural_frequencies(p, opt, n, r.axis(pt, 0))) {
        ASSERT_LT(e, d.entries);
        EXPECT_EQ(d.roots[e].n, n);
        EXPECT_EQ(d.roots[e].set, root.set);
        EXPECT_EQ(d.roots[e].branch, root.branch);
        EXPECT_EQ(d.at(pt, e), root.omega_rad_s);
        ++e;
      }
    }
    EXPECT_EQ(e, d.entries);
  }
}

TEST(NaturalFrequenciesQuantity, SetAllListsEveryRootOfTheModelInTheSolversOrder) {
  const auto r = all_roots("ring = \"extensible\"\nwheel = \"free\"", "omega");
  ModeOptions opt;
  opt.ring = RingType::extensible;
  expect_all_roots(r, opt);
  // n = 0, 1 of a free wheel: the rigid-body root and two pairs; n >= 2: two pairs.
  EXPECT_EQ(r.dataset("q").entries, 2u * 5 + 5u * 4);
}

TEST(NaturalFrequenciesQuantity, SetAllKeepsTwoRootsOfTheSameSetAndBranchApartByRank) {
  // Without the follower pressure term the free wheel's n = 0 has no rigid root: two low
  // backward and two low forward roots.
  const auto r = all_roots("pressure = \"omitted\"\nwheel = \"free\"", "omega");
  ModeOptions opt;
  opt.pressure = PressureTerm::omitted;
  expect_all_roots(r, opt);
  const auto& d = r.dataset("q");
  const std::size_t first = d.column(sweeps::RootKey{0, FrequencySet::low, Branch::backward, 0});
  const std::size_t second = d.column(sweeps::RootKey{0, FrequencySet::low, Branch::backward, 1});
  EXPECT_EQ(d.columns[second], "n=0 low backward #2");
  EXPECT_LT(d.at(0, first), d.at(0, second));  // ascending, as the solver lists them
}

TEST(NaturalFrequenciesQuantity, GrowthIsZeroForTheStableRootsAndEMatchesTheMode) {
  const auto g = all_roots("wheel = \"free\"", "growth");
  const auto e = all_roots("wheel = \"free\"", "E");
  const auto& gd = g.dataset("q");
  const auto& ed = e.dataset("q");
  const TireParams p = preset("bohm");
  ModeOptions opt;
  for (std::size_t pt = 0; pt < g.points; ++pt) {
    for (std::size_t k = 0; k < gd.entries; ++k) EXPECT_EQ(gd.at(pt, k), 0.0);
  }
  // E of n = 1, low forward, by the solver's natural_mode directly.
  const std::size_t col = ed.column(sweeps::RootKey{1, FrequencySet::low, Branch::forward});
  for (std::size_t pt = 0; pt < e.points; ++pt) {
    const double Omega = e.axis(pt, 0);
    for (const auto& root : natural_frequencies(p, opt, 1, Omega)) {
      if (root.set != FrequencySet::low || root.branch != Branch::forward) continue;
      EXPECT_EQ(ed.at(pt, col), natural_mode(p, opt, 1, Omega, root).E);
    }
  }
  EXPECT_EQ(ed.unit, "1 or rad/m");
}

TEST(NaturalFrequenciesQuantity, AnInfiniteDIsAValueNotASingularPoint) {
  // n = 0: the rigid root and the low pair are purely tangential (A = 0), D = jB/A infinite.
  const auto r = all_roots("wheel = \"free\"", "D");
  const auto& d = r.dataset("q");
  EXPECT_TRUE(
      std::isinf(d.at(0, d.column(sweeps::RootKey{0, FrequencySet::low, Branch::forward}))));
  for (std::size_t p = 0; p < r.points; ++p) EXPECT_EQ(d.status[p], 0) << p;
}

TEST(NaturalFrequenciesQuantity, ANamedRootThatIsNotUniqueIsAnInputError) {
  try {
    (void)sweeps::run_in_memory(parse(R"(
[model]
pressure = "omitted"
[[quantity]]
kind = "natural_frequencies"
n = [0]
)"),
                                1);
    FAIL() << "no error";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("use set = \"all\""), std::string::npos) << err.what();
  }
}

TEST(NaturalFrequenciesQuantity, RigidRootsNeedAFreeWheel) {
  try {
    (void)all_roots("wheel = \"fixed\"", "omega");  // set = "all": fine, no rigid roots
    (void)sweeps::run_in_memory(parse(R"(
[model]
wheel = "fixed"
[[quantity]]
kind = "natural_frequencies"
set = "rigid"
)"),
                                1);
    FAIL() << "no error";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("set = 'rigid' needs wheel = \"free\""),
              std::string::npos)
        << err.what();
  }
}

}  // namespace
}  // namespace ringtire
