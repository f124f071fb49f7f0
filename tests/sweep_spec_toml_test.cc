// to_toml() against parse_sweep_spec(): every example spec of sweeps/examples/ and specs of every
// axis kind, design and frequency unit, written as TOML and read back, give the same spec bit for
// bit, and the same points and values when run (the report's specs go this way to TOML files).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include <ringtire/sweep/memory.h>
#include <ringtire/sweep/spec.h>

namespace ringtire::sweeps {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same_spec(const SweepSpec& a, const SweepSpec& b) {
  for (const ParamInfo& info : param_table()) {
    EXPECT_TRUE(same_bits(a.base.*info.field, b.base.*info.field)) << info.key;
  }
  EXPECT_EQ(a.preset_name, b.preset_name);
  EXPECT_EQ(a.model.ring, b.model.ring);
  EXPECT_EQ(a.model.wheel, b.model.wheel);
  EXPECT_EQ(a.model.pressure, b.model.pressure);
  EXPECT_EQ(a.model.frame, b.model.frame);
  EXPECT_TRUE(same_bits(a.model.Omega_rad_s, b.model.Omega_rad_s));
  EXPECT_EQ(a.model.modes, b.model.modes);
  EXPECT_EQ(a.model.damping, b.model.damping);
  EXPECT_EQ(a.model.tail, b.model.tail);
  EXPECT_TRUE(same_bits(a.model.modes_tolerance, b.model.modes_tolerance));
  EXPECT_TRUE(same_bits(a.model.ring_damping_s, b.model.ring_damping_s));
  EXPECT_EQ(a.design, b.design);
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.chunk_points, b.chunk_points);
  EXPECT_EQ(a.output.compression, b.output.compression);
  EXPECT_EQ(a.output.compression_level, b.output.compression_level);
  EXPECT_EQ(a.output.precision, b.output.precision);
  ASSERT_EQ(a.axes.size(), b.axes.size());
  for (std::size_t i = 0; i < a.axes.size(); ++i) {
    const Axis& x = a.axes[i];
    const Axis& y = b.axes[i];
    SCOPED_TRACE("axis " + x.param);
    EXPECT_EQ(x.param, y.param);
    EXPECT_EQ(x.kind, y.kind);
    ASSERT_EQ(x.values.size(), y.values.size());
    for (std::size_t k = 0; k < x.values.size(); ++k) {
      EXPECT_TRUE(same_bits(x.values[k], y.values[k])) << k;
    }
    EXPECT_TRUE(same_bits(x.from, y.from));
    EXPECT_TRUE(same_bits(x.to, y.to));
    EXPECT_EQ(x.count, y.count);
    EXPECT_EQ(x.coupled_to, y.coupled_to);
    EXPECT_TRUE(same_bits(x.factor, y.factor));
    EXPECT_TRUE(same_bits(x.offset, y.offset));
  }
  EXPECT_EQ(a.frequency_unit, b.frequency_unit);
  ASSERT_EQ(a.frequencies_rad_s.size(), b.frequencies_rad_s.size());
  for (std::size_t k = 0; k < a.frequencies_rad_s.size(); ++k) {
    EXPECT_TRUE(same_bits(a.frequencies_rad_s[k], b.frequencies_rad_s[k])) << k;
  }
  ASSERT_EQ(a.quantities.size(), b.quantities.size());
  for (std::size_t i = 0; i < a.quantities.size(); ++i) {
    EXPECT_EQ(a.quantities[i].kind, b.quantities[i].kind);
    EXPECT_EQ(a.quantities[i].name, b.quantities[i].name);
    EXPECT_EQ(a.quantities[i].named, b.quantities[i].named);
    EXPECT_EQ(a.quantities[i].options, b.quantities[i].options);
  }
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

TEST(SweepSpecToml, EveryExampleReadsBackToTheSameSpec) {
  int n = 0;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(RINGTIRE_SOURCE_DIR) + "/sweeps/examples")) {
    if (e.path().extension() != ".toml") continue;
    SCOPED_TRACE(e.path().filename().string());
    const SweepSpec a = parse_sweep_spec(slurp(e.path().string()), e.path().string());
    const SweepSpec b = parse_sweep_spec(to_toml(a), "written.toml");
    expect_same_spec(a, b);
    ++n;
  }
  EXPECT_GE(n, 9);
}

TEST(SweepSpecToml, EveryAxisKindDesignAndUnitReadsBack) {
  const char* specs[] = {
      // factorial: list, lin, log and a coupled axis; Hz grid from a log range; named quantity
      "[base]\npreset = \"pirelli-light\"\nset = { kw = 8.1e5, lambda = 0.031 }\n"
      "[model]\nring = \"extensible\"\nOmega = 33.3\nmodes = 57\ntail = false\n"
      "damping = \"local\"\nring_damping = 1.3e-4\n"
      "[design]\nchunk_points = 3\n"
      "[[axis]]\nparam = \"EA\"\nlog = { from = 1e4, to = 1e8, count = 7 }\n"
      "[[axis]]\nparam = \"kw\"\nlin = { from = 2e5, to = 2e6, count = 3 }\n"
      "[[axis]]\nparam = \"kv\"\ncoupled = { param = \"kw\", factor = 0.6, offset = 1.5 }\n"
      "[[axis]]\nparam = \"Omega\"\nvalues = [0.1, 2.5, -7]\n"
      "[frequency]\nunit = \"Hz\"\nlog = { from = 0.3, to = 411.7, count = 23 }\n"
      "[[quantity]]\nkind = \"frf\"\nname = \"h\"\nfunctions = [\"H22\", \"Hb1\"]\n"
      "motion = \"mobility\"\n"
      "[[quantity]]\nkind = \"natural_frequencies\"\nn = 3\nset = \"both\"\n",
      // latin hypercube with a seed, rad/s grid from a lin range
      "[design]\ntype = \"latin-hypercube\"\nsamples = 11\nseed = 12345\n"
      "[[axis]]\nparam = \"EI\"\nlog = { from = 0.1, to = 10 }\n"
      "[[axis]]\nparam = \"kw\"\nlin = { from = 5e5, to = 1e6 }\n"
      "[frequency]\nunit = \"rad/s\"\nlin = { from = 10, to = 2000, count = 17 }\n"
      "[[quantity]]\nkind = \"frf_peaks\"\nfunction = \"H22\"\ncount = 2\n"
      "[output]\ncompression = \"deflate\"\ncompression_level = 7\nprecision = \"float32\"\n",
      // one at a time
      "[design]\ntype = \"one-at-a-time\"\n"
      "[[axis]]\nparam = \"m\"\nvalues = [5, 10, 20]\n"
      "[[axis]]\nparam = \"Ir\"\nvalues = [0.1, 0.3]\n"
      "[[quantity]]\nkind = \"natural_frequencies\"\nn = 1\n"
      "[output]\nprecision = \"float32\"\n",
  };
  for (const char* text : specs) {
    SCOPED_TRACE(text);
    const SweepSpec a = parse_sweep_spec(text, "s.toml");
    const std::string written = to_toml(a);
    SCOPED_TRACE(written);
    const SweepSpec b = parse_sweep_spec(written, "written.toml");
    expect_same_spec(a, b);
    // and the run: the same points and values, bit for bit
    const SweepResult ra = run_in_memory(a, 1);
    const SweepResult rb = run_in_memory(b, 1);
    ASSERT_EQ(ra.points, rb.points);
    EXPECT_EQ(std::memcmp(ra.axis_values.data(), rb.axis_values.data(),
                          ra.axis_values.size() * sizeof(double)),
              0);
    ASSERT_EQ(ra.datasets.size(), rb.datasets.size());
    for (std::size_t d = 0; d < ra.datasets.size(); ++d) {
      ASSERT_EQ(ra.datasets[d].values.size(), rb.datasets[d].values.size());
      EXPECT_EQ(std::memcmp(ra.datasets[d].values.data(), rb.datasets[d].values.data(),
                            ra.datasets[d].values.size() * sizeof(double)),
                0)
          << ra.datasets[d].name;
    }
  }
}

TEST(SweepSpecToml, StringsAreEscapedAndTheWrittenTextIsCommented) {
  SweepSpec a = parse_sweep_spec("[[quantity]]\nkind = \"lowest_high_set\"\nring = \"extensible\"\n",
                                 "a \"quoted\" name.toml");
  const std::string t = to_toml(a);
  EXPECT_THAT(t, ::testing::StartsWith("# a \"quoted\" name.toml, as read by ringtire"));
  EXPECT_THAT(t, ::testing::HasSubstr("ring = \"extensible\""));
  expect_same_spec(a, parse_sweep_spec(t, "b.toml"));
}

TEST(SweepSpecToml, QuantityOptionsAreWrittenAsTheirTomlValues) {
  // Numbers as numbers, lists as arrays, booleans as booleans; each reads back to the same text.
  SweepSpec a = parse_sweep_spec(
      "[frequency]\nunit = \"Hz\"\nvalues = [10, 20]\n"
      "[[quantity]]\nkind = \"frf_patch\"\npatch = \"-5,5\"\ngrid = 120\n"
      "functions = [\"Fz\", \"Z\"]\ntangential_tread = \"tied\"\n"
      "[[quantity]]\nkind = \"contact\"\nd0 = [0.0025, 0.02]\nmodes = 30\n",
      "options.toml");
  const std::string t = to_toml(a);
  EXPECT_THAT(t, ::testing::HasSubstr("\ngrid = 120\n"));
  EXPECT_THAT(t, ::testing::HasSubstr("\npatch = [-5, 5]\n"));
  EXPECT_THAT(t, ::testing::HasSubstr("\nfunctions = [\"Fz\", \"Z\"]\n"));
  EXPECT_THAT(t, ::testing::HasSubstr("\nd0 = [0.0025, 0.02]\n"));
  expect_same_spec(a, parse_sweep_spec(t, "b.toml"));
}

TEST(SweepSpecToml, AHzGridThatHzCannotHoldExactlyIsWrittenInRadPerSecond) {
  // A grid built in rad/s but labelled Hz: where some w / 2 pi does not read back as w, the file
  // gives the grid in rad/s, so that it still reads back bit for bit.
  SweepSpec a = parse_sweep_spec("[[quantity]]\nkind = \"frf\"\nfunction = \"H22\"\n", "grid.toml");
  a.frequency_unit = "Hz";
  int inexact = 0;
  for (int k = 1; k <= 200; ++k) {
    const double w = 0.37 * k;  // [rad/s]
    a.frequencies_rad_s.push_back(w);
    inexact += (w / (2.0 * std::numbers::pi)) * (2.0 * std::numbers::pi) != w ? 1 : 0;
  }
  ASSERT_GT(inexact, 0);  // the case this test is about
  const std::string t = to_toml(a);
  EXPECT_THAT(t, ::testing::HasSubstr("unit = \"rad/s\""));
  const SweepSpec b = parse_sweep_spec(t, "b.toml");
  ASSERT_EQ(b.frequencies_rad_s.size(), a.frequencies_rad_s.size());
  for (std::size_t i = 0; i < a.frequencies_rad_s.size(); ++i) {
    EXPECT_TRUE(same_bits(a.frequencies_rad_s[i], b.frequencies_rad_s[i])) << i;
  }
}

TEST(SweepSpecToml, AnIntegerOptionBeyondTwoToThe53IsWrittenAsText) {
  // The parser refuses TOML integers beyond 2^53; such option text stays a string.
  SweepSpec a = parse_sweep_spec("[[quantity]]\nkind = \"natural_frequencies\"\n", "big.toml");
  a.quantities.front().options["n"] = "9007199254740993";
  const std::string t = to_toml(a);
  EXPECT_THAT(t, ::testing::HasSubstr("n = \"9007199254740993\""));
  EXPECT_EQ(parse_sweep_spec(t, "b.toml").quantities.front().options.at("n"), "9007199254740993");
}

TEST(SweepSpecBuild, ASpecBuiltInCodeIsTheSpecOfItsFile) {
  // The same sweep written by hand as a file and built with the helpers of spec.h.
  const SweepSpec file = parse_sweep_spec(
      "[base]\npreset = \"pirelli-light\"\n[base.set]\nkw = 8.1e5\n"
      "[model]\nring = \"extensible\"\nOmega = 33.3\n"
      "[[axis]]\nparam = \"kv\"\ncoupled = { param = \"kw\", factor = 0.6 }\n"
      "[[axis]]\nparam = \"EA\"\nlog = { from = 1e4, to = 1e8, count = 7 }\n"
      "[[axis]]\nparam = \"kw\"\nvalues = [2e5, 7e5]\n"
      "[frequency]\nunit = \"Hz\"\nlog = { from = 0.3, to = 411.7, count = 23 }\n"
      "[[quantity]]\nkind = \"natural_frequencies\"\nn = [1, 2]\nset = \"both\"\n"
      "[[quantity]]\nkind = \"frf\"\nname = \"h\"\nfunctions = [\"H22\", \"Hb1\"]\n"
      "[[quantity]]\nkind = \"contact\"\nd0 = [0.0025, 0.02]\nmodes = 30\n",
      "hand.toml");
  ParamSource base;
  base.preset = "pirelli-light";
  base.overrides = {{"kw", 8.1e5}};
  SweepSpec code = make_sweep_spec("code", base);
  code.model.ring = RingType::extensible;
  code.model.Omega_rad_s = 33.3;
  code.axes.push_back(coupled_axis("kv", "kw", 0.6));  // finish_sweep_spec moves it last
  code.axes.push_back(range_axis("EA", AxisKind::log, 1e4, 1e8, 7));
  code.axes.push_back(list_axis("kw", {2e5, 7e5}));
  set_frequency_grid(code, "Hz", range_values(AxisKind::log, 0.3, 411.7, 23));
  add_quantity(code, "natural_frequencies", "", {{"n", std::vector<int>{1, 2}}, {"set", "both"}});
  add_quantity(code, "frf", "h", {{"functions", std::vector<std::string>{"H22", "Hb1"}}});
  add_quantity(code, "contact", "", {{"d0", std::vector<double>{0.0025, 0.02}}, {"modes", 30}});
  finish_sweep_spec(code);
  expect_same_spec(file, code);
  EXPECT_EQ(code.axes.back().param, "kv");
  EXPECT_THROW(add_quantity(code, "frf", "h"), std::invalid_argument);
  EXPECT_THROW(add_quantity(code, "frf", "bad name"), std::invalid_argument);
}

}  // namespace
}  // namespace ringtire::sweeps
