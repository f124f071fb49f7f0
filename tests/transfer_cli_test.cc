// `ringtire frf`: the CSV/JSON contract, the values against the library, bad input, atomic output.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include <ringtire/frf_functions.h>
#include <ringtire/transfer.h>
#include <ringtire/sweep/memory.h>
#include <ringtire/sweep/spec.h>
#include "tests/test_support.h"

namespace ringtire {
namespace {

using ::testing::HasSubstr;

// CSV prints 12 significant digits.
constexpr double kTolPrinted = 1e-11;

TEST(FrfCommand, CsvHasTheContractColumnsAndTheLibraryValues) {
  const auto r = test::run_cli(
      "frf --speed 100 --freq 100:1000:3:lin --freq-unit rad/s "
      "--functions H22,Hg1 --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto csv = test::parse_csv(r.out);
  EXPECT_THAT(csv.header, ::testing::ElementsAre("f_hz", "omega_rad_s", "H22_re", "H22_im",
                                                 "Hg1_re", "Hg1_im"));
  ASSERT_EQ(csv.rows.size(), 3u);
  FrfOptions o;
  o.Omega_rad_s = 100.0;
  const FrfModel m(preset("bohm"), o);
  FrfWorkspace ws(m);
  const std::vector<const FunctionInfo*> fns{find_function("H22"), find_function("Hg1")};
  const double omegas[] = {100.0, 550.0, 1000.0};
  for (std::size_t k = 0; k < 3; ++k) {
    std::vector<cdouble> v(2);
    evaluate_named(m, ws, omegas[k], fns, Quantity::receptance, v);
    EXPECT_NEAR(csv.num(k, "omega_rad_s"), omegas[k], 1e-9);
    EXPECT_NEAR(csv.num(k, "f_hz"), omegas[k] / (2.0 * std::numbers::pi), 1e-9);
    EXPECT_NEAR(csv.num(k, "H22_re"), v[0].real(), kTolPrinted * std::abs(v[0]));
    EXPECT_NEAR(csv.num(k, "H22_im"), v[0].imag(), kTolPrinted * std::abs(v[0]));
    EXPECT_NEAR(csv.num(k, "Hg1_re"), v[1].real(), kTolPrinted * std::abs(v[1]));
  }
}

TEST(FrfCommand, GivesBitForBitTheNumbersOfTheSameSweepFile) {
  // The command and a sweep file of the same tire, model and grid (a Hz lin range, the local
  // damping model with ring damping, the general points, mobility): the same doubles, since the
  // command runs that spec through the engine. JSON prints round-trip doubles.
  const auto r = test::run_cli(
      "frf --ring extensible --damping-model local --ring-damping 2e-4 --speed 30 "
      "--set kw=9e5 --freq 5:300:40:lin --points 20,-70 --functions T22,T21 "
      "--quantity mobility --modes 60 --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const sweeps::SweepSpec spec = sweeps::parse_sweep_spec(
      "[base.set]\nkw = 9e5\n"
      "[model]\nring = \"extensible\"\ndamping = \"local\"\nring_damping = 2e-4\n"
      "Omega = 30.0\nmodes = 60\n"
      "[frequency]\nunit = \"Hz\"\nlin = { from = 5, to = 300, count = 40 }\n"
      "[[quantity]]\nkind = \"frf\"\nfunctions = [\"T22\", \"T21\"]\npoints = \"20,-70\"\n"
      "motion = \"mobility\"\n",
      "same.toml");
  const sweeps::SweepResult s = sweeps::run_in_memory(spec, 2);
  ASSERT_EQ(j["rows"].size(), 40u);
  for (std::size_t k = 0; k < 40; ++k) {
    const auto& row = j["rows"][k];
    EXPECT_EQ(row["omega_rad_s"].get<double>(), s.frequencies_rad_s[k]) << k;
    for (const char* fn : {"T22", "T21"}) {
      const auto& d = s.dataset(fn);
      EXPECT_EQ(row[std::string(fn) + "_re"].get<double>(), d.re(0, k)) << fn << " " << k;
      EXPECT_EQ(row[std::string(fn) + "_im"].get<double>(), d.im(0, k)) << fn << " " << k;
    }
  }
}

TEST(FrfCommand, JsonCarriesUnitsAndProvenance) {
  const auto r = test::run_cli(
      "frf --freq 10:20:2 --functions H33,Hb1 --quantity mobility "
      "--format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["functions"][0]["unit"], "(rad/s)/(N m)");
  EXPECT_EQ(j["functions"][1]["unit"], "N/(m/s)");
  EXPECT_EQ(j["provenance"]["settings"]["quantity"], "mobility");
  EXPECT_EQ(j["rows"].size(), 2u);
  EXPECT_TRUE(j["rows"][0].contains("Hb1_im"));
}

TEST(FrfCommand, PointsSelectTheGeneralMatrix) {
  const auto r = test::run_cli("frf --points 0,-90 --freq 50:60:2 --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(test::parse_csv(r.out).header,
              ::testing::ElementsAre("f_hz", "omega_rad_s", "T11_re", "T11_im", "T12_re", "T12_im",
                                     "T21_re", "T21_im", "T22_re", "T22_im"));
}

TEST(FrfCommand, BadInputNamesTheOptionAndFails) {
  struct Case {
    const char* args;
    const char* message;
  };
  for (const auto& c : std::vector<Case>{
           {"frf --freq 0:100:10", "START"},
           {"frf --freq 10:5:10", "STOP"},
           {"frf --freq 1:2:3:cubic", "spacing"},
           {"frf --modes 0", "--modes"},
           {"frf --tol 2", "--tol"},
           {"frf --modes 10 --tol 1e-3", "exclude"},
           {"frf --functions H23", "unknown function 'H23'"},
           {"frf --points 0,0 --functions H22", "contact point"},
           {"frf --damping 3", "lambda"},
           {"frf --damping-model viscous", "--damping-model"},
           {"frf --quantity force", "--quantity"},
           {"frf --ring elastic", "elastic"},
           {"frf --speed 1e9", "--speed"},
       }) {
    const auto r = test::run_cli(c.args);
    EXPECT_NE(r.exit_code, 0) << c.args;
    EXPECT_THAT(r.err, HasSubstr(c.message)) << c.args;
  }
}

TEST(FrfCommand, OutputFileIsWrittenWholeOrNotAtAll) {
  const std::string dir = test::temp_dir("frf-out");
  const std::string file = dir + "/h.csv";
  auto r = test::run_cli("frf --freq 10:20:3 --format csv --output " + file);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(file));
  const std::string bad = dir + "/bad.csv";
  r = test::run_cli("frf --freq 10:20:3 --functions H23 --format csv --output " + bad);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_FALSE(std::filesystem::exists(bad));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ringtire
