// The quasi-random and screening designs: the Sobol' sequence against Joe & Kuo's published
// points, the balance of scrambled samples, the Halton radical inverse, the Morris trajectories,
// the Saltelli blocks, the committed reference design (a second implementation in Python,
// scripts/design_reference.py) and the spec's checks of the design keys.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <ringtire/sweep/design.h>
#include <ringtire/sweep/output.h>
#include <ringtire/sweep/sequences.h>
#include <ringtire/sweep/spec.h>
#include "tests/test_support.h"

namespace ringtire::sweeps {
namespace {

using ::testing::HasSubstr;

constexpr const char* kQuantity = "[[quantity]]\nkind = \"natural_frequencies\"\nn = [2]\n";

/// A design of `type` over kw (lin), EI (log) and kv (lin) with the given extra [design] keys.
SweepSpec design_spec(const std::string& type, const std::string& keys, int axes = 3) {
  std::string text = "[design]\ntype = \"" + type + "\"\n" + keys +
                     "\n[[axis]]\nparam = \"kw\"\nlin = { from = 2e5, to = 2e6 }\n";
  if (axes > 1) text += "[[axis]]\nparam = \"EI\"\nlog = { from = 0.5, to = 8 }\n";
  if (axes > 2) text += "[[axis]]\nparam = \"kv\"\nlin = { from = 1e5, to = 1e6 }\n";
  return parse_sweep_spec(text + kQuantity, "spec.toml");
}

std::string error_of(const std::string& text) {
  try {
    const SweepSpec spec = parse_sweep_spec(text, "spec.toml");
    const Design d(spec);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SobolSequence, FirstPointsOfDimensionsOneToThreeAreJoeAndKuosPublishedOnes) {
  // Joe & Kuo, "Sobol sequence generator" (web page of F. Kuo, example output of sobol.cc with
  // new-joe-kuo-6.21201): the points 1..8 in Gray-code order, dimensions 1, 2, 3.
  const double published[8][3] = {{0, 0, 0},
                                  {0.5, 0.5, 0.5},
                                  {0.75, 0.25, 0.25},
                                  {0.25, 0.75, 0.75},
                                  {0.375, 0.375, 0.625},
                                  {0.875, 0.875, 0.125},
                                  {0.625, 0.125, 0.875},
                                  {0.125, 0.625, 0.375}};
  for (unsigned i = 0; i < 8; ++i) {
    for (unsigned d = 0; d < 3; ++d) {
      EXPECT_EQ(sobol_point(i, d, false, 0), published[i][d]) << "point " << i << " dim " << d + 1;
    }
  }
}

/// The direction numbers of Joe & Kuo's recurrence (their Eq. (3)) from a row "d s a m_1..m_s"
/// of new-joe-kuo-6.21201, typed here from the file, independent of Boost's table.
std::vector<std::uint32_t> joe_kuo_directions(unsigned s, unsigned a,
                                              std::vector<std::uint64_t> m) {
  for (unsigned j = s; j < 32; ++j) {
    std::uint64_t v = m[j - s] ^ (m[j - s] << s);
    for (unsigned i = 1; i < s; ++i) {
      if ((a >> (s - 1 - i)) & 1U) v ^= m[j - i] << i;
    }
    m.push_back(v);
  }
  std::vector<std::uint32_t> out;
  for (unsigned j = 0; j < 32; ++j) out.push_back(static_cast<std::uint32_t>(m[j] << (31 - j)));
  return out;
}

TEST(SobolSequence, AgreesWithTheRecurrenceOfJoeAndKuosFileRowsForTheFirst4096Points) {
  struct Row {
    unsigned d, s, a;
    std::vector<std::uint64_t> m;
  };
  // new-joe-kuo-6.21201, lines d = 2..8.
  const std::vector<Row> rows = {{2, 1, 0, {1}},
                                 {3, 2, 1, {1, 3}},
                                 {4, 3, 1, {1, 3, 1}},
                                 {5, 3, 2, {1, 1, 1}},
                                 {6, 4, 1, {1, 1, 3, 3}},
                                 {7, 4, 4, {1, 3, 5, 13}},
                                 {8, 5, 2, {1, 1, 5, 5, 17}}};
  for (const Row& row : rows) {
    const auto v = joe_kuo_directions(row.s, row.a, row.m);
    for (std::uint64_t i = 0; i < 4096; ++i) {
      std::uint64_t g = i ^ (i >> 1);
      std::uint32_t x = 0;
      for (unsigned j = 0; g; ++j, g >>= 1) {
        if (g & 1U) x ^= v[j];
      }
      ASSERT_EQ(sobol_u32(i, row.d - 1), x) << "dimension " << row.d << ", point " << i;
    }
  }
}

TEST(SobolSequence, ScrambledSampleOfTwoToTheMPointsHasOnePointInEveryDyadicInterval) {
  constexpr unsigned kM = 10;
  constexpr std::size_t kN = std::size_t{1} << kM;
  for (std::uint64_t seed : {1ULL, 2ULL, 12345ULL}) {
    for (unsigned d = 0; d < 12; ++d) {
      std::set<std::size_t> cells;
      for (std::size_t i = 0; i < kN; ++i) {
        const double u = sobol_point(i, d, true, seed);
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
        cells.insert(static_cast<std::size_t>(u * kN));
      }
      EXPECT_EQ(cells.size(), kN) << "seed " << seed << ", dimension " << d + 1;
    }
  }
}

TEST(SobolSequence, ScrambledPairsOfDimensionsKeepTheTwoDimensionalNetProperty) {
  // Dimensions 1 and 2 of Sobol' form a (0, m, 2)-net: every box of 2^-a x 2^-(m-a) holds
  // exactly one of 2^m points, which Owen scrambling preserves (Owen 1995, Prop. 1).
  constexpr unsigned kM = 8;
  constexpr std::size_t kN = std::size_t{1} << kM;
  for (unsigned a = 0; a <= kM; ++a) {
    std::set<std::pair<std::size_t, std::size_t>> boxes;
    for (std::size_t i = 0; i < kN; ++i) {
      boxes.insert({static_cast<std::size_t>(sobol_point(i, 0, true, 9) * (1U << a)),
                    static_cast<std::size_t>(sobol_point(i, 1, true, 9) * (1U << (kM - a)))});
    }
    EXPECT_EQ(boxes.size(), kN) << "a = " << a;
  }
}

TEST(SobolSequence, ScramblingChangesThePointsWithTheSeed) {
  int same = 0;
  for (std::size_t i = 0; i < 64; ++i)
    same += sobol_point(i, 0, true, 1) == sobol_point(i, 0, true, 2);
  EXPECT_LT(same, 4);
}

TEST(HaltonSequence, PlainPointsAreTheRadicalInversesInBasesTwoThreeAndFive) {
  // Halton (1960): index 1..5 in base 2: 1/2, 1/4, 3/4, 1/8, 5/8; base 3: 1/3, 2/3, 1/9, 4/9,
  // 7/9; base 5: 1/5 .. 4/5, 1/25.
  const double b2[] = {0.5, 0.25, 0.75, 0.125, 0.625};
  const double b3[] = {1.0 / 3, 2.0 / 3, 1.0 / 9, 4.0 / 9, 7.0 / 9};
  const double b5[] = {0.2, 0.4, 0.6, 0.8, 1.0 / 25};
  // The integer numerator over b^D, divided once, is the nearest double of the fraction or
  // its neighbour.
  constexpr double kTolUlp = 2.3e-16;
  for (unsigned i = 1; i <= 5; ++i) {
    EXPECT_EQ(halton_point(i, 0, false, 0), b2[i - 1]);
    EXPECT_NEAR(halton_point(i, 1, false, 0), b3[i - 1], kTolUlp);
    EXPECT_NEAR(halton_point(i, 2, false, 0), b5[i - 1], kTolUlp);
  }
  EXPECT_EQ(nth_prime(0), 2u);
  EXPECT_EQ(nth_prime(5), 13u);
  EXPECT_EQ(nth_prime(15), 53u);
}

TEST(HaltonSequence, ScrambledSampleOfBToTheMPointsHasOnePointInEveryElementaryInterval) {
  for (unsigned d : {0U, 1U, 2U, 4U}) {
    const std::size_t b = nth_prime(d);
    std::size_t n = 1;
    while (n * b <= 2000) n *= b;
    std::set<std::size_t> cells;
    for (std::size_t i = 0; i < n; ++i) {
      cells.insert(static_cast<std::size_t>(halton_point(i, d, true, 3) * static_cast<double>(n)));
    }
    EXPECT_EQ(cells.size(), n) << "base " << b;
  }
}

TEST(SweepDesign, SobolDesignMapsTheUnitSampleToTheRangesInLinAndLogSpace) {
  const SweepSpec spec = design_spec("sobol", "samples = 64\nseed = 5");
  const Design d(spec);
  ASSERT_EQ(d.size(), 64u);
  constexpr double kTolRelative = 1e-12;  // exp(log) round trip
  std::vector<double> u(3);
  for (std::size_t i = 0; i < d.size(); ++i) {
    d.unit_values(i, u);
    const auto p = d.point(i).params;
    EXPECT_NEAR(p.kw, 2e5 + (2e6 - 2e5) * u[0], kTolRelative * 2e6);
    EXPECT_NEAR(p.EI, std::exp(std::log(0.5) + (std::log(8.0) - std::log(0.5)) * u[1]),
                kTolRelative * 8);
    EXPECT_EQ(u[0], sobol_point(i, 0, true, 5));
    EXPECT_EQ(u[2], sobol_point(i, 2, true, 5));
  }
}

/// The reference design file: rows "design,index,u1,u2[,u3]".
std::vector<std::vector<double>> reference_rows(const std::string& design) {
  std::ifstream in(std::string(RINGTIRE_SOURCE_DIR) + "/tests/data/design_reference.csv");
  EXPECT_TRUE(in) << "tests/data/design_reference.csv";
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::getline(ss, cell, ',');
    if (cell != design) continue;
    std::getline(ss, cell, ',');
    std::vector<double> u;
    while (std::getline(ss, cell, ',')) u.push_back(std::stod(cell));
    rows.push_back(u);
  }
  return rows;
}

void expect_reference(const std::string& type, const std::string& keys, int axes) {
  const SweepSpec spec = design_spec(type, keys, axes);
  const Design d(spec);
  const auto rows = reference_rows(type);
  ASSERT_EQ(rows.size(), d.size()) << type;
  std::vector<double> u(static_cast<std::size_t>(axes));
  for (std::size_t i = 0; i < d.size(); ++i) {
    d.unit_values(i, u);
    ASSERT_EQ(rows[i].size(), u.size());
    for (std::size_t k = 0; k < u.size(); ++k) {
      EXPECT_EQ(u[k], rows[i][k]) << type << " point " << i << " axis " << k;  // bit for bit
    }
  }
}

TEST(SweepDesign, EveryQuasiRandomDesignIsBitForBitTheCommittedReferenceDesign) {
  expect_reference("sobol", "samples = 8\nseed = 1", 3);
  expect_reference("halton", "samples = 9\nseed = 1", 3);
  expect_reference("morris", "trajectories = 2\nlevels = 4\nseed = 1", 3);
  expect_reference("saltelli", "samples = 4\nseed = 1", 2);
}

TEST(SweepDesign, MorrisTrajectoriesMoveOneAxisAtATimeByTheStepOnTheLevelGrid) {
  constexpr int kLevels = 6;
  const double delta = kLevels / (2.0 * (kLevels - 1));  // Campolongo et al. (2007)
  const SweepSpec spec = design_spec("morris", "trajectories = 20\nlevels = 6\nseed = 3");
  const Design d(spec);
  ASSERT_EQ(d.size(), 20u * 4u);
  constexpr double kTolLevel = 1e-15;
  std::vector<double> prev(3), u(3);
  for (std::size_t t = 0; t < 20; ++t) {
    std::set<std::size_t> moved;
    d.unit_values(t * 4, prev);
    for (std::size_t j = 1; j <= 3; ++j) {
      d.unit_values(t * 4 + j, u);
      int changed = 0;
      for (std::size_t k = 0; k < 3; ++k) {
        const double level = u[k] * (kLevels - 1);
        EXPECT_NEAR(level, std::round(level), kTolLevel * kLevels);
        if (u[k] != prev[k]) {
          ++changed;
          moved.insert(k);
          EXPECT_NEAR(std::abs(u[k] - prev[k]), delta, kTolLevel);
        }
      }
      EXPECT_EQ(changed, 1) << "trajectory " << t << " step " << j;
      prev = u;
    }
    EXPECT_EQ(moved.size(), 3u);  // every axis once
  }
}

TEST(SweepDesign, SaltelliBlocksAreATwoKDimensionalSobolSampleWithColumnsOfBInAB) {
  constexpr std::size_t kN = 16;
  const SweepSpec spec = design_spec("saltelli", "samples = 16\nseed = 7");
  const Design d(spec);
  ASSERT_EQ(d.size(), kN * (3 + 2));
  std::vector<double> a(3), b(3), ab(3);
  for (std::size_t row = 0; row < kN; ++row) {
    d.unit_values(row, a);
    d.unit_values(kN + row, b);
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(a[k], sobol_point(row, static_cast<unsigned>(k), true, 7));
      EXPECT_EQ(b[k], sobol_point(row, static_cast<unsigned>(3 + k), true, 7));
    }
    for (std::size_t i = 0; i < 3; ++i) {
      d.unit_values((2 + i) * kN + row, ab);
      for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(ab[k], k == i ? b[k] : a[k]);
    }
  }
}

TEST(SweepDesign, NewDesignsReadBackFromTheirTomlUnchanged) {
  for (const auto& [type, keys] : std::vector<std::pair<std::string, std::string>>{
           {"sobol", "samples = 32\nseed = 4\nscramble = false"},
           {"halton", "samples = 10\nseed = 4"},
           {"morris", "trajectories = 3\nlevels = 8\nseed = 4"},
           {"saltelli", "samples = 8\nseed = 4"}}) {
    SweepSpec a = design_spec(type, keys);
    a.analysis = {true, "surface", "natural_frequencies", 250, 0.9, 17};
    const SweepSpec b = parse_sweep_spec(to_toml(a), "again.toml");
    EXPECT_EQ(b.design, a.design);
    EXPECT_EQ(b.samples, a.samples);
    EXPECT_EQ(b.seed, a.seed);
    EXPECT_EQ(b.scramble, a.scramble);
    EXPECT_EQ(b.trajectories, a.trajectories);
    EXPECT_EQ(b.levels, a.levels);
    EXPECT_TRUE(b.analysis.enabled);
    EXPECT_EQ(b.analysis.method, "surface");
    EXPECT_EQ(b.analysis.response, "natural_frequencies");
    EXPECT_EQ(b.analysis.bootstrap, 250u);
    EXPECT_EQ(b.analysis.confidence, 0.9);
    EXPECT_EQ(b.analysis.seed, 17u);
    const Design da(a), db(b);
    ASSERT_EQ(da.size(), db.size());
    for (std::size_t i = 0; i < da.size(); ++i)
      EXPECT_EQ(da.point(i).params.kw, db.point(i).params.kw);
  }
}

TEST(SweepDesignSpec, SobolSamplesThatAreNotAPowerOfTwoAreRefusedWithTheNearestOnes) {
  const std::string axis = "[[axis]]\nparam = \"kw\"\nlin = { from = 2e5, to = 2e6 }\n";
  for (const char* type : {"sobol", "saltelli"}) {
    const auto msg = error_of(std::string("[design]\ntype = \"") + type + "\"\nsamples = 1000\n" +
                              axis + kQuantity);
    EXPECT_THAT(msg, HasSubstr("spec.toml:3"));
    EXPECT_THAT(msg, HasSubstr("design.samples = 1000 is not a power of two"));
    EXPECT_THAT(msg, HasSubstr("balanced"));
    EXPECT_THAT(msg, HasSubstr("use 512 or 1024"));
  }
}

TEST(SweepDesignSpec, MorrisNeedsTrajectoriesAndAnEvenNumberOfLevels) {
  const std::string axis = "[[axis]]\nparam = \"kw\"\nlin = { from = 2e5, to = 2e6 }\n";
  EXPECT_THAT(error_of("[design]\ntype = \"morris\"\n" + axis + kQuantity),
              HasSubstr("design.trajectories (number r of trajectories) is required for morris"));
  const auto odd =
      error_of("[design]\ntype = \"morris\"\ntrajectories = 4\nlevels = 5\n" + axis + kQuantity);
  EXPECT_THAT(odd, HasSubstr("spec.toml:4"));
  EXPECT_THAT(odd, HasSubstr("design.levels = 5 is odd"));
  EXPECT_THAT(odd, HasSubstr("allowed 2, 4, ..., 1000"));
  EXPECT_THAT(error_of("[design]\ntype = \"morris\"\ntrajectories = 0\n" + axis + kQuantity),
              HasSubstr("design.trajectories = 0 is out of range: allowed [1, 100000000]"));
  EXPECT_THAT(error_of("[design]\ntype = \"sobol\"\nsamples = 8\nlevels = 4\n" + axis + kQuantity),
              HasSubstr("design.levels applies to morris only"));
}

TEST(SweepDesignSpec, QuasiRandomDesignsNeedRangesAndRefuseListsAndCounts) {
  EXPECT_THAT(error_of("[design]\ntype = \"halton\"\nsamples = 8\n[[axis]]\nparam = \"kw\"\n"
                       "values = [1e5, 2e5]\n" +
                       std::string(kQuantity)),
              HasSubstr("a halton axis needs a range (lin or log), not a list"));
  EXPECT_THAT(error_of("[design]\ntype = \"sobol\"\nsamples = 8\n[[axis]]\nparam = \"kw\"\n"
                       "lin = { from = 1e5, to = 2e5, count = 3 }\n" +
                       std::string(kQuantity)),
              HasSubstr("'count' does not apply to sobol"));
  EXPECT_THAT(error_of("[design]\ntype = \"morris\"\ntrajectories = 2\nscramble = true\n"
                       "[[axis]]\nparam = \"kw\"\nlin = { from = 1e5, to = 2e5 }\n" +
                       std::string(kQuantity)),
              HasSubstr("design.scramble applies to sobol, halton and saltelli only"));
  EXPECT_THAT(error_of("[design]\ntype = \"sobl\"\n" + std::string(kQuantity)),
              HasSubstr("not one of: factorial, latin-hypercube, one-at-a-time, sobol, halton, "
                        "morris, saltelli"));
}

TEST(SweepDesignSpec, SaltelliSizeIsNTimesAxesPlusTwoAndIsCheckedAgainstTheLimit) {
  const SweepSpec spec = design_spec("saltelli", "samples = 1024");
  EXPECT_EQ(Design(spec).size(), 1024u * 5u);
  SweepSpec small = spec;
  small.max_points = 4000;
  try {
    const Design d(small);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("saltelli, design.samples x (3 axes + 2)"));
  }
}

TEST(SweepDesignOutput, HdfFileCarriesTheDesignStructureAsAttributesOfAxes) {
  const std::string dir = test::temp_dir("sweep-design-attrs");
  const std::string spec = dir + "/s.toml";
  std::ofstream(spec) << "[design]\ntype = \"morris\"\ntrajectories = 3\nlevels = 6\nseed = 11\n"
                         "[[axis]]\nparam = \"kw\"\nlin = { from = 4e5, to = 1.5e6 }\n"
                         "[[axis]]\nparam = \"EI\"\nlog = { from = 0.2, to = 5.0 }\n"
                         "[[axis]]\nparam = \"kv\"\ncoupled = { param = \"kw\", factor = 0.5 }\n"
                         "[[quantity]]\nkind = \"natural_frequencies\"\nn = [2]\n";
  const std::string out = dir + "/o.h5";
  ASSERT_EQ(test::run_cli("sweep " + spec + " -o " + out + " -q").exit_code, 0);
  EXPECT_EQ(read_string_attribute(out, "axes", "design"), "morris");
  EXPECT_EQ(read_number_attribute(out, "axes", "design_k"), 2.0);  // the coupled kv is no factor
  EXPECT_EQ(read_number_attribute(out, "axes", "design_trajectories"), 3.0);
  EXPECT_EQ(read_number_attribute(out, "axes", "design_levels"), 6.0);
  EXPECT_EQ(read_string_attribute(out, "axes", "design_seed"), "11");
  EXPECT_EQ(read_string_list_attribute(out, "axes", "design_parameters"),
            (std::vector<std::string>{"kw", "EI"}));
  EXPECT_EQ(read_string_list_attribute(out, "axes", "design_spacing"),
            (std::vector<std::string>{"lin", "log"}));
  const DatasetValues kw = read_dataset(out, "points/kw");
  EXPECT_EQ(kw.values.size(), 3u * 3u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ringtire::sweeps
