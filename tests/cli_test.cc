// The ringtire executable: output contracts of `modes` and `estimate` and the handling of bad
// input (exit code 2 and a message naming the option, its value, unit and range).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include <ringtire/modes.h>
#include <ringtire/params.h>
#include "tests/test_support.h"

namespace ringtire {
namespace {

using ::testing::HasSubstr;
using test::run_cli;

constexpr double kTable32TolRadS = 0.01;  // two printed decimals
constexpr double kTable83RelTol = 5e-4;   // four printed significant digits

TEST(Cli, ModesCsvHasTheContractColumns) {
  const auto r = run_cli("modes --format csv --speed 0,50 --n-max 3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto t = test::parse_csv(r.out);
  const std::vector<std::string> first(t.header.begin(), t.header.begin() + 6);
  EXPECT_EQ(first, (std::vector<std::string>{"Omega_rad_s", "n", "set", "branch", "omega_rad_s",
                                             "f_hz"}));
  // 2 speeds x (n=0: rigid + 2, n=1: rigid + 2, n=2,3: 2 each)
  EXPECT_EQ(t.rows.size(), 2u * 10u);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    EXPECT_NEAR(t.num(i, "f_hz"), t.num(i, "omega_rad_s") / (2 * M_PI), 1e-6);
    const std::string branch = t.rows[i][t.col("branch")];
    EXPECT_TRUE(branch == "forward" || branch == "backward");
    const std::string set = t.rows[i][t.col("set")];
    EXPECT_TRUE(set == "low" || set == "rigid");
  }
  EXPECT_THAT(r.out, HasSubstr("# ringtire"));  // provenance
}

TEST(Cli, ThesisTable32CsvReproducesThePrintedTable) {
  const auto r = run_cli("modes --thesis-table 3.2 --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto ours = test::parse_csv(r.out);
  const auto ref = test::read_reference_csv("table_3_2_natural_frequencies.csv");
  int matched = 0;
  for (std::size_t i = 0; i < ref.rows.size(); ++i) {
    for (std::size_t j = 0; j < ours.rows.size(); ++j) {
      if (ours.num(j, "Omega_rad_s") != ref.num(i, "Omega") || ours.num(j, "n") != ref.num(i, "n")) {
        continue;
      }
      for (const std::string c : {"fixed_forward", "fixed_backward", "free_forward",
                                  "free_backward"}) {
        EXPECT_NEAR(ours.num(j, c + "_rad_s"), ref.num(i, c), kTable32TolRadS) << c;
      }
      ++matched;
    }
  }
  EXPECT_EQ(matched, 15);
}

TEST(Cli, ModesJsonGivesBitForBitTheSolversRootsAndModes) {
  const auto r = run_cli(
      "modes --format json --ring extensible --wheel free --speed 0,80 --n-max 4 --preset "
      "pirelli-light");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = nlohmann::json::parse(r.out)["frequencies"];
  const TireParams p = preset("pirelli-light");
  ModeOptions opt;
  opt.ring = RingType::extensible;
  std::size_t i = 0;
  for (double Omega : {0.0, 80.0}) {
    for (int n = 0; n <= 4; ++n) {
      for (const auto& f : natural_frequencies(p, opt, n, Omega)) {
        ASSERT_LT(i, rows.size());
        const auto& row = rows[i++];
        const NaturalMode m = natural_mode(p, opt, n, Omega, f);
        EXPECT_EQ(row["Omega_rad_s"].get<double>(), Omega);
        EXPECT_EQ(row["n"].get<int>(), n);
        EXPECT_EQ(row["set"], to_string(f.set));
        EXPECT_EQ(row["branch"], to_string(f.branch));
        EXPECT_EQ(row["omega_rad_s"].get<double>(), f.omega_rad_s);
        EXPECT_EQ(row["f_hz"].get<double>(), f.f_hz());
        EXPECT_EQ(row["growth_rad_s"].get<double>(), f.growth_rad_s);
        if (std::isfinite(m.D)) {
          EXPECT_EQ(row["D"].get<double>(), m.D);
        } else {
          EXPECT_TRUE(row["D"].is_null());  // JSON has no infinity: a purely tangential mode
        }
        EXPECT_EQ(row["E"].get<double>(), m.E);
      }
    }
  }
  EXPECT_EQ(i, rows.size());
}

TEST(Cli, EstimateJsonReproducesTable83) {
  const auto r =
      run_cli("estimate --preset pirelli-heavy --measured 0:69,5:186,6:216 --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["EI"].get<double>(), 1.571, kTable83RelTol * 1.571);
  EXPECT_NEAR(j["kw"].get<double>(), 1.156e6, kTable83RelTol * 1.156e6);
  EXPECT_NEAR(j["kv"].get<double>(), 4.699e5, kTable83RelTol * 4.699e5);
  EXPECT_EQ(j["units"]["kw"], "N/m^2");
  EXPECT_EQ(j["residuals"].size(), 3u);
}

TEST(Cli, EstimateReadsAMeasurementFileAndComparesTheUnusedModes) {
  const std::string dir = test::temp_dir("estimate");
  {
    std::ofstream f(dir + "/measured.csv");
    f << "# Table 8.1, fixed wheel\nn,f_hz\n0,69\n1,89\n2,112\n3,134\n4,159\n5,186\n6,216\n";
  }
  const auto r = run_cli("estimate --preset pirelli-heavy --measured " + dir +
                         "/measured.csv --use 0,5,6 --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto t = test::parse_csv(r.out);
  ASSERT_EQ(t.rows.size(), 7u);
  const auto ref = test::read_reference_csv("table_8_4_fixed_wheel.csv");
  for (std::size_t i = 0; i < ref.rows.size(); ++i) {
    if (ref.empty_cell(i, "calculated")) continue;
    EXPECT_NEAR(t.num(i, "calculated_hz"), ref.num(i, "calculated"), 0.05);
    EXPECT_EQ(t.rows[i][t.col("used")], "no");
  }
  std::filesystem::remove_all(dir);
}

TEST(Cli, OutputFileIsWrittenCompletelyOrNotAtAll) {
  const std::string dir = test::temp_dir("output");
  const auto ok = run_cli("modes --format csv --output " + dir + "/modes.csv");
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/modes.csv"));
  const auto bad = run_cli("modes --n-max 99999 --output " + dir + "/bad.csv");
  EXPECT_EQ(bad.exit_code, 2);
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1u);  // neither bad.csv nor a temporary file
  std::filesystem::remove_all(dir);
}

struct BadInput {
  std::string args;
  std::vector<std::string> message_parts;
};

class CliBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(CliBadInput, ExitsWithCode2AndNamesTheProblem) {
  const auto r = run_cli(GetParam().args);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  for (const auto& part : GetParam().message_parts) EXPECT_THAT(r.err, HasSubstr(part));
  EXPECT_TRUE(r.out.empty());
}

INSTANTIATE_TEST_SUITE_P(
    Messages, CliBadInput,
    ::testing::Values(
        BadInput{"modes --set kw=-1", {"'kw'", "-1", "N/m^2", "allowed [0,"}},
        BadInput{"modes --set R=0", {"'R'", "m", "allowed (0,"}},
        BadInput{"modes --set EI=abc", {"'EI'", "not a number"}},
        BadInput{"modes --set kx=1", {"unknown parameter 'kx'", "valid keys", "kw"}},
        BadInput{"modes --preset michelin", {"unknown preset 'michelin'", "bohm"}},
        BadInput{"modes --n-max -1", {"--n-max", "-1", "0..2000"}},
        BadInput{"modes --speed 0,fast", {"--speed", "fast"}},
        BadInput{"modes --speed 1e6", {"--speed", "rad/s", "out of range"}},
        BadInput{"modes --ring stiff", {"ring type 'stiff'", "extensible, inextensible"}},
        BadInput{"modes --wheel loose", {"wheel 'loose'", "free, fixed"}},
        BadInput{"modes --format xml", {"--format 'xml'", "table, csv, json"}},
        BadInput{"modes --params /nonexistent/tire.toml", {"parameter file", "cannot be read"}},
        BadInput{"modes --thesis-table 9.9", {"--thesis-table", "3.2"}},
        BadInput{"modes --sidewall-correction", {"'mt'", "kg"}},
        BadInput{"modes --bogus", {"unrecognised option", "--bogus"}},
        BadInput{"estimate", {"--measured"}},
        BadInput{"estimate --measured 0:69,5:186", {"at least 3 distinct"}},
        BadInput{"estimate --measured 0:69,5:186,5:190", {"n = 5 is given twice"}},
        BadInput{"estimate --measured 0:69,5:-186,6:216", {"-186 Hz is out of range: allowed (0, 1e5] Hz"}},
        BadInput{"estimate --measured 0:69,5:x,6:216", {"'x'", "Hz"}},
        BadInput{"estimate --measured 0:69,5:186,6:216 --use 0,5,7", {"n = 7 is not measured"}},
        BadInput{"modes --output /nonexistent/dir/out.csv", {"--output", "does not exist"}},
        BadInput{"nosuchcommand", {"unknown command 'nosuchcommand'"}}));

TEST(Cli, ParameterFileErrorsNameTheFileAndLine) {
  const std::string dir = test::temp_dir("params");
  {
    std::ofstream f(dir + "/tire.toml");
    f << "preset = \"pirelli-light\"\n# softer\nkw = -3\n";
  }
  const auto r = run_cli("modes --params " + dir + "/tire.toml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr(dir + "/tire.toml:3:"));
  EXPECT_THAT(r.err, HasSubstr("'kw'"));
  std::filesystem::remove_all(dir);
}

TEST(Cli, EveryCommandHasHelpWithUnits) {
  for (const std::string cmd : {"modes", "estimate", "fit"}) {
    const auto r = run_cli(cmd + " --help");
    EXPECT_EQ(r.exit_code, 0) << cmd;
    EXPECT_THAT(r.out, HasSubstr("usage: ringtire " + cmd));
    EXPECT_THAT(r.out, HasSubstr("N/m^2"));
  }
}

}  // namespace
}  // namespace ringtire
