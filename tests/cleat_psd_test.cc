// The PSD route of random roads (docs/cleat.md, "Random roads"): over a range of speeds, checked
// against the single-speed route at each speed and the ISO 8608 class steps.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include <ringtire/cleat.h>
#include <ringtire/road.h>
#include <ringtire/sweep/road_psd.h>
#include "tests/test_support.h"

namespace ringtire {
namespace {

using ::testing::HasSubstr;
constexpr double kPi = std::numbers::pi;

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(SpeedRange, EachSpeedIsTheSingleSpeedRouteAtThatSpeedForAnyNumberOfThreads) {
  const TireParams p = preset("bohm");
  IsoRoadSpec iso;
  iso.road_class = 'C';
  CleatOptions o;
  const std::vector<double> speeds = {5.0, 12.5, 20.0, 30.0};
  const auto one = sweeps::road_force_psd_over_speeds(p, o, iso, speeds, 200, 1);
  const auto two = sweeps::road_force_psd_over_speeds(p, o, iso, speeds, 200, 2);
  ASSERT_EQ(one.size(), speeds.size());
  ASSERT_EQ(two.size(), speeds.size());
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    CleatOptions single = o;
    single.speed_m_s = speeds[i];
    const RoadForcePsd ref = random_road_force_psd(p, single, iso, 200);
    // the same computation in another thread: the same bits (a deterministic parallel loop)
    EXPECT_EQ(one[i].psd.Fz_rms_N, ref.Fz_rms_N) << "v = " << speeds[i] << " m/s";
    EXPECT_EQ(one[i].psd.Fx_rms_N, ref.Fx_rms_N) << "v = " << speeds[i] << " m/s";
    EXPECT_EQ(one[i].psd.road_rms_m, ref.road_rms_m) << "v = " << speeds[i] << " m/s";
    EXPECT_EQ(one[i].psd.Fz_N2_per_hz, ref.Fz_N2_per_hz) << "v = " << speeds[i] << " m/s";
    EXPECT_EQ(two[i].psd.Fz_N2_per_hz, ref.Fz_N2_per_hz) << "v = " << speeds[i] << " m/s";
    EXPECT_EQ(two[i].psd.Fx_N2_per_hz, ref.Fx_N2_per_hz) << "v = " << speeds[i] << " m/s";
    EXPECT_EQ(one[i].speed_m_s, speeds[i]);
    EXPECT_DOUBLE_EQ(one[i].Omega_rad_s, speeds[i] / p.R);  // v = Omega R (R_eff = R)
    // the road band moves with v: v n_min .. v n_max
    EXPECT_DOUBLE_EQ(one[i].psd.f_hz.front(), speeds[i] * iso.n_min_cycles_per_m);
    EXPECT_DOUBLE_EQ(one[i].psd.f_hz.back(), speeds[i] * iso.n_max_cycles_per_m);
  }
}

TEST(SpeedRange, RmsForceDoublesPerIsoClassStepAtEverySpeed) {
  const TireParams p = preset("bohm");
  CleatOptions o;
  const std::vector<double> speeds = {5.0, 15.0, 30.0};
  std::vector<std::vector<sweeps::SpeedPsd>> classes;
  for (char c : {'B', 'C', 'D'}) {
    IsoRoadSpec iso;
    iso.road_class = c;
    classes.push_back(sweeps::road_force_psd_over_speeds(p, o, iso, speeds, 200));
  }
  // ISO 8608 steps G_d(n0) by 4 per class: the RMS by sqrt(4) = 2. Scaling by a power of two is
  // exact in binary, so only the last bit of the square root may differ
  constexpr double kClassStepTol = 1e-15;
  for (std::size_t k = 1; k < classes.size(); ++k) {
    for (std::size_t i = 0; i < speeds.size(); ++i) {
      const RoadForcePsd& lo = classes[k - 1][i].psd;
      const RoadForcePsd& hi = classes[k][i].psd;
      EXPECT_NEAR(hi.Fz_rms_N / lo.Fz_rms_N, 2.0, 2.0 * kClassStepTol);
      EXPECT_NEAR(hi.Fx_rms_N / lo.Fx_rms_N, 2.0, 2.0 * kClassStepTol);
      EXPECT_NEAR(hi.road_rms_m / lo.road_rms_m, 2.0, 2.0 * kClassStepTol);
    }
  }
}

TEST(SpeedRangeCli, EachRowOfTheTableIsTheSingleSpeedRunAtThatSpeed) {
  const std::string dir = test::temp_dir("cleat_speeds");
  const std::string table = dir + "/speeds.csv";
  const test::RunResult r =
      test::run_cli("cleat --iso-class C --speeds 5:20:4 --load 3000 --speed-table " + table);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("Fz_3sigma_per_load"));
  const test::CsvTable t = test::parse_csv(read_file(table));
  ASSERT_EQ(t.rows.size(), 4u);
  // the table's CSV carries 12 significant digits, the JSON of the single run all 17
  constexpr double kCsvDigitsTol = 1e-11;
  const TireParams p = preset("bohm");
  IsoRoadSpec iso;
  iso.road_class = 'C';
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const double v = t.num(i, "v_m_s");
    EXPECT_DOUBLE_EQ(v, 5.0 + 5.0 * static_cast<double>(i));
    CleatOptions o;
    o.speed_m_s = v;
    const RoadForcePsd ref = random_road_force_psd(p, o, iso, 200);
    EXPECT_NEAR(t.num(i, "Omega_rad_s"), v / p.R, kCsvDigitsTol * v / p.R);
    EXPECT_NEAR(t.num(i, "Omega_hz"), v / p.R / (2.0 * kPi), kCsvDigitsTol * v / p.R);
    EXPECT_NEAR(t.num(i, "road_rms_m"), ref.road_rms_m, kCsvDigitsTol * ref.road_rms_m);
    EXPECT_NEAR(t.num(i, "Fz_rms_N"), ref.Fz_rms_N, kCsvDigitsTol * ref.Fz_rms_N);
    EXPECT_NEAR(t.num(i, "Fx_rms_N"), ref.Fx_rms_N, kCsvDigitsTol * ref.Fx_rms_N);
    EXPECT_NEAR(t.num(i, "Fz_3sigma_per_load"), 3.0 * ref.Fz_rms_N / 3000.0,
                kCsvDigitsTol * ref.Fz_rms_N / 1000.0);
    EXPECT_EQ(t.num(i, "contact_loss"), 3.0 * ref.Fz_rms_N > 3000.0 ? 1.0 : 0.0) << "v = " << v;
  }
  // the row at 10 m/s against the command's own single-speed PSD route (--speed 10 --psd)
  const test::RunResult single = test::run_cli(
      "cleat --iso-class C --road-length 60 --road-spacing 0.05 --f-max 100 --format json "
      "--load 3000 --history " +
      dir + "/h.csv --psd " + dir + "/psd.csv --speed 10");
  ASSERT_EQ(single.exit_code, 0) << single.err;
  const auto j = nlohmann::json::parse(single.out);
  for (const char* key :
       {"Omega_rad_s", "Omega_hz", "road_rms_m", "Fz_rms_N", "Fx_rms_N", "Fz_3sigma_per_load"}) {
    const double ref = j.at(key).get<double>();
    EXPECT_NEAR(t.num(1, key), ref, kCsvDigitsTol * std::abs(ref)) << key;
  }
  // a class C road lifts the 3000 N wheel at these speeds (docs/cleat.md): the warning says so
  EXPECT_THAT(r.err, HasSubstr("contact_loss = 1"));
}

TEST(SpeedRangeCli, BadSpeedRangeNamesTheOptionItsValueAndTheRangeAndExitsTwo) {
  const test::RunResult a = test::run_cli("cleat --iso-class C --speeds 5:200:4");
  EXPECT_EQ(a.exit_code, 2);
  EXPECT_THAT(a.err, HasSubstr("--speeds '5:200:4': need 0 < FROM <= TO <= 100 m/s"));
  const test::RunResult b = test::run_cli("cleat --iso-class C --speeds 5:20:2.5");
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_THAT(b.err, HasSubstr("COUNT = 2.5 must be an integer in [1, 10000]"));
  const test::RunResult c = test::run_cli("cleat --speeds 5:20:4");
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_THAT(c.err, HasSubstr("--speeds needs a random road"));
}

}  // namespace
}  // namespace ringtire
