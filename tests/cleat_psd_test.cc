// The PSD route of random roads (docs/cleat.md, "Random roads"): over a range of speeds, checked
// against the single-speed route at each speed and the ISO 8608 class steps.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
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

namespace ringtire {
namespace {

/// "n_cycles_per_m,Gd_m3" lines of G_d(n) of an ISO class at `points` log-spaced n over
/// [n_lo, n_hi], 17 digits.
std::string iso_class_file(char road_class, double n_lo, double n_hi, int points) {
  std::ostringstream os;
  os << std::setprecision(17) << "# ISO 8608 class " << road_class << "\nn_cycles_per_m,Gd_m3\n";
  for (int i = 0; i < points; ++i) {
    const double n = i + 1 == points
                         ? n_hi
                         : n_lo * std::pow(n_hi / n_lo, static_cast<double>(i) / (points - 1));
    os << n << "," << iso8608_psd_m3(road_class, n) << "\n";
  }
  return os.str();
}

TEST(RoadPsd, TableIsLogLogBetweenItsPointsLinearNextToAZeroAndZeroOutsideItsBand) {
  const RoadPsd psd =
      RoadPsd::table({0.1, 1.0, 2.0, 3.0}, {1e-4, 1e-6, 0.0, 4e-6}, "a constructed PSD");
  // a straight line in log-log: at the geometric mean of n, the geometric mean of G_d
  constexpr double kRoundingTol = 1e-14;  // exp / log / pow, a few ulp
  EXPECT_NEAR(psd.gd_m3(std::sqrt(0.1)), 1e-5, kRoundingTol * 1e-5);
  EXPECT_NEAR(psd.gd_m3(0.1 * std::pow(10.0, 0.25)), 1e-4 * std::pow(1e-2, 0.25),
              kRoundingTol * 1e-4);
  EXPECT_EQ(psd.gd_m3(0.1), 1e-4);  // the points themselves
  EXPECT_EQ(psd.gd_m3(3.0), 4e-6);
  EXPECT_NEAR(psd.gd_m3(1.5), 0.5e-6, kRoundingTol * 1e-6);  // next to the zero at 2: linear
  EXPECT_NEAR(psd.gd_m3(2.25), 1e-6, kRoundingTol * 1e-6);
  EXPECT_EQ(psd.gd_m3(0.0999), 0.0);  // outside the band
  EXPECT_EQ(psd.gd_m3(3.0001), 0.0);
  EXPECT_EQ(psd.n_first_cycles_per_m(), 0.1);
  EXPECT_EQ(psd.n_last_cycles_per_m(), 3.0);
}

TEST(RoadPsd, FileOfTheIsoClassCurveGivesTheIsoClassRmsOfRoadAndForces) {
  const TireParams p = preset("bohm");
  IsoRoadSpec iso;
  iso.road_class = 'C';
  const RoadPsd file = RoadPsd::from_csv_text(
      iso_class_file('C', iso.n_min_cycles_per_m, iso.n_max_cycles_per_m, 40), "classC.csv");
  // log-log interpolation is exact for the power law n^-2 of ISO 8608: only the rounding of
  // exp, log and pow (and of the 17 printed digits) separates the two
  constexpr double kLogLogRoundingTol = 1e-12;
  for (double v : {5.0, 20.0}) {
    CleatOptions o;
    o.speed_m_s = v;
    const RoadForcePsd ref = random_road_force_psd(p, o, iso, 200);
    const RoadForcePsd got = random_road_force_psd(p, o, iso, file, 200);
    EXPECT_NEAR(got.road_rms_m, ref.road_rms_m, kLogLogRoundingTol * ref.road_rms_m);
    EXPECT_NEAR(got.Fz_rms_N, ref.Fz_rms_N, kLogLogRoundingTol * ref.Fz_rms_N);
    EXPECT_NEAR(got.Fx_rms_N, ref.Fx_rms_N, kLogLogRoundingTol * ref.Fx_rms_N);
  }
  // and through the command line, the file's band being the ISO band of --iso-class
  const std::string dir = test::temp_dir("cleat_road_psd");
  {
    std::ofstream f(dir + "/classC.csv");
    f << iso_class_file('C', iso.n_min_cycles_per_m, iso.n_max_cycles_per_m, 40);
  }
  const test::RunResult a =
      test::run_cli("cleat --road-psd " + dir + "/classC.csv --speeds 5:20:4 --format json");
  const test::RunResult b = test::run_cli("cleat --iso-class C --speeds 5:20:4 --format json");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const auto ja = nlohmann::json::parse(a.out).at("speeds");
  const auto jb = nlohmann::json::parse(b.out).at("speeds");
  ASSERT_EQ(ja.size(), 4u);
  ASSERT_EQ(jb.size(), 4u);
  for (std::size_t i = 0; i < ja.size(); ++i) {
    for (const char* key : {"road_rms_m", "Fz_rms_N", "Fx_rms_N"}) {
      const double ref = jb[i].at(key).get<double>();
      EXPECT_NEAR(ja[i].at(key).get<double>(), ref, kLogLogRoundingTol * ref) << key;
    }
  }
}

TEST(RoadPsd, PsdRouteAndTimeRouteGiveTheSameRmsOnAUserPsd) {
  const TireParams p = preset("bohm");
  // not a power law: a flatter, a steeper and a falling-to-zero stretch, zero above 2.83
  const RoadPsd psd = RoadPsd::table({0.1, 0.3, 1.0, 2.0, 2.83}, {3e-4, 1e-4, 2e-6, 1e-6, 0.0},
                                     "a constructed PSD");
  IsoRoadSpec band;  // the harmonics and the sampling of the Parseval test of cleat_test.cc
  band.length_m = 300.0;
  band.spacing_m = 0.01;  // linear between samples: sinc^2 at 2.83 cycles/m ~ 0.3 % below
  band.n_min_cycles_per_m = 0.1;
  band.n_max_cycles_per_m = 2.83;
  CleatOptions o;
  o.speed_m_s = 10.0;
  o.f_max_hz = 200.0;  // the road band ends at 28.3 Hz
  const RoadForcePsd route = random_road_force_psd(p, o, band, psd, 400);
  ASSERT_TRUE(route.finite);
  const CleatResponse r = cleat_point_contact(p, random_road_profile(band, psd, 1.0), o);
  ASSERT_TRUE(r.finite);
  double mz = 0.0, mf = 0.0, mx = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < r.t_s.size(); ++i) {
    const double x = o.speed_m_s * (r.t_s[i] - r.grid.t_arrival_s);
    if (x < 10.0 || x > 290.0) continue;  // without the tapers and the start-up
    mz += r.road_m[i] * r.road_m[i];
    mf += r.Fz_N[i] * r.Fz_N[i];
    mx += r.Fx_N[i] * r.Fx_N[i];
    ++count;
  }
  // Parseval within 2 %: one realisation's harmonics against the PSD integral over a 280 m window
  constexpr double kParsevalTol = 0.02;
  EXPECT_NEAR(std::sqrt(mz / count), route.road_rms_m, kParsevalTol * route.road_rms_m);
  EXPECT_NEAR(std::sqrt(mf / count), route.Fz_rms_N, kParsevalTol * route.Fz_rms_N);
  EXPECT_NEAR(std::sqrt(mx / count), route.Fx_rms_N, kParsevalTol * route.Fx_rms_N);
  // whole periods on a grid below Nyquist: the sampled cosines are orthogonal, so the samples'
  // mean square over the road's period is the harmonics' sum of G_d(n_i) dn, to rounding (x +
  // 1e-12 m: z = 0 at the support's ends by definition)
  constexpr double kOrthogonalityTol = 1e-9;
  const RoadProfile untapered = random_road_profile(band, psd, 0.0);
  const long n = static_cast<long>(band.length_m / band.spacing_m);
  double ms = 0.0;
  for (long k = 0; k < n; ++k) ms += std::pow(untapered.height_m(k * band.spacing_m + 1e-12), 2);
  ms /= static_cast<double>(n);
  EXPECT_NEAR(ms, random_road_mean_square_m2(band, psd), kOrthogonalityTol * ms);
}

TEST(RoadPsd, BadFileNamesTheFileTheLineTheValueAndTheRule) {
  auto error_of = [](const std::string& text) {
    try {
      RoadPsd::from_csv_text(text, "road.csv");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error_of("n_cycles_per_m,Gd_m3\n0.1,1e-4\n0.05,1e-5\n"),
              HasSubstr("road.csv line 3: n = 0.05 cycles/m is not above the previous n = 0.1 "
                        "cycles/m: n must increase strictly"));
  EXPECT_THAT(error_of("0.1,1e-4\n0.2,-1e-5\n"),
              HasSubstr("road.csv line 2: G_d = -1e-05 m^3 is out of range: allowed G_d >= 0 m^3"));
  EXPECT_THAT(error_of("0,1e-4\n0.2,1e-5\n"),
              HasSubstr("road.csv line 1: n = 0 cycles/m is out of range: allowed a positive"));
  EXPECT_THAT(error_of("# one point\n0.1,1e-4\n"),
              HasSubstr("road.csv: 1 line(s) of 'n_cycles_per_m,Gd_m3': allowed at least 2"));
  EXPECT_THAT(error_of("0.1,1e-4\n0.2;1e-5\n"),
              HasSubstr("road.csv line 2: '0.2;1e-5' is not 'n_cycles_per_m,Gd_m3'"));
}

TEST(RoadPsdCli, BadRoadPsdFileNamesTheFileAndLineAndExitsTwo) {
  const std::string dir = test::temp_dir("cleat_road_psd_bad");
  {
    std::ofstream f(dir + "/bad.csv");
    f << "n_cycles_per_m,Gd_m3\n0.1,1e-4\n0.1,1e-5\n";
  }
  const test::RunResult a =
      test::run_cli("cleat --road-psd " + dir + "/bad.csv --history /dev/null");
  EXPECT_EQ(a.exit_code, 2);
  EXPECT_THAT(a.err, HasSubstr(dir + "/bad.csv line 3: n = 0.1 cycles/m is not above"));
  const test::RunResult b =
      test::run_cli("cleat --road-psd " + dir + "/bad.csv --iso-class C --history /dev/null");
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_THAT(b.err, HasSubstr("--road-psd and --iso-class exclude each other"));
}

}  // namespace
}  // namespace ringtire

namespace ringtire {
namespace {

TEST(QuarterCarPsd, HugeSprungMassOnAStiffSpringGivesTheFixedAxlePsd) {
  const TireParams p = preset("bohm");
  IsoRoadSpec band;
  band.road_class = 'C';
  // from 0.2 cycles/m: at 10 m/s the band starts at 2 Hz, far above the body's bounce on the
  // tire at sqrt(k / m_b) = 0.35 rad/s
  band.n_min_cycles_per_m = 0.2;
  CleatOptions o;
  o.speed_m_s = 10.0;
  const RoadForcePsd fixed = random_road_force_psd(p, o, band, 200);  // Case II, Eq. (7.17)
  QuarterCar car;
  car.sprung_mass_kg = 1e6;
  car.stiffness_N_per_m = 1e13;
  const QuarterCarPsd qc =
      quarter_car_road_psd(p, o, car, band, RoadPsd::iso8608(band.road_class), 200);
  ASSERT_TRUE(qc.finite);
  ASSERT_EQ(qc.f_hz, fixed.f_hz);
  // the body, a mass m_b on the tire's stiffness k, moves by k z / (omega^2 m_b) and takes that
  // share off the tire's force: the PSD differs by 2 k / (omega^2 m_b) (the square), at most at
  // the band's lowest omega; twice that for |H_beta1| above k in the band (measured: 1.5e-3,
  // the 2 k / (omega^2 m_b) at 2 Hz)
  const double k = case2_static_stiffness_N_per_m(p, o.Omega_rad_s(p), 20000);
  const double w_lo = 2.0 * kPi * qc.f_hz.front();
  const double kHugeMassTol = 2.0 * 2.0 * k / (w_lo * w_lo * car.sprung_mass_kg);
  ASSERT_LT(kHugeMassTol, 1e-2);
  double worst_fz = 0.0, worst_fx = 0.0;
  for (std::size_t i = 0; i < qc.f_hz.size(); ++i) {
    worst_fz =
        std::max(worst_fz, std::abs(qc.Fz_suspension_N2_per_hz[i] / fixed.Fz_N2_per_hz[i] - 1.0));
    worst_fx = std::max(worst_fx, std::abs(qc.Fx_N2_per_hz[i] / fixed.Fx_N2_per_hz[i] - 1.0));
    // the axle stays put: |Z|^2 against the road's G_z, the same ratio squared
    EXPECT_LT(qc.z_axle_m2_per_hz[i], kHugeMassTol * kHugeMassTol * qc.road_m2_per_hz[i]);
  }
  EXPECT_LT(worst_fz, kHugeMassTol);
  EXPECT_LT(worst_fx, kHugeMassTol);
  EXPECT_NEAR(qc.Fz_suspension_rms_N, fixed.Fz_rms_N, kHugeMassTol * fixed.Fz_rms_N);
  EXPECT_NEAR(qc.Fx_rms_N, fixed.Fx_rms_N, kHugeMassTol * fixed.Fx_rms_N);
  EXPECT_EQ(qc.road_rms_m, fixed.road_rms_m);
}

TEST(QuarterCarPsd, PsdRouteAndTimeRouteGiveTheSameRmsOfForcesAndDisplacements) {
  const TireParams p = preset("bohm");
  const RoadPsd psd = RoadPsd::table({0.1, 0.3, 1.0, 2.0, 2.83}, {3e-4, 1e-4, 2e-6, 1e-6, 0.0},
                                     "a constructed PSD");
  IsoRoadSpec band;
  // 1000 m: the body's response is narrow-band (its resonance, 1.1 Hz with zeta = 0.27, spans
  // 0.6 Hz, 60 harmonics of dn = 1 / 1000 cycles/m at 10 m/s), and one realisation seen through a
  // window that is not whole periods carries the harmonics' cross terms; on 300 m the body's RMS
  // came out 3 % high, on 1000 m 0.2 %
  band.length_m = 1000.0;
  band.spacing_m = 0.01;
  band.n_min_cycles_per_m = 0.1;
  band.n_max_cycles_per_m = 2.83;
  CleatOptions o;
  o.speed_m_s = 10.0;
  o.f_max_hz = 200.0;
  const QuarterCar car;  // 400 kg, 20 kN/m, 1.5 kN s/m: the body at 1.1 Hz, the band from 1 Hz
  const QuarterCarPsd route = quarter_car_road_psd(p, o, car, band, psd, 400);
  ASSERT_TRUE(route.finite);
  const QuarterCarResponse r =
      quarter_car_point_contact(p, random_road_profile(band, psd, 1.0), o, car);
  ASSERT_TRUE(r.finite);
  // the window [20, 990] m: the body's start-up decays as exp(-zeta omega_b t), zeta = 0.27,
  // by e^-3.6 over the first 20 m (2 s)
  double m[6] = {};
  int count = 0;
  for (std::size_t i = 0; i < r.t_s.size(); ++i) {
    const double x = o.speed_m_s * (r.t_s[i] - r.grid.t_arrival_s);
    if (x < 20.0 || x > band.length_m - 10.0) continue;
    const double d = r.road_m[i] - r.z_axle_m[i];
    const double y[6] = {r.Fz_road_N[i], r.Fz_suspension_N[i], r.Fx_N[i],
                         r.z_axle_m[i],  r.z_body_m[i],        d};
    for (int c = 0; c < 6; ++c) m[c] += y[c] * y[c];
    ++count;
  }
  const double ref[6] = {route.Fz_road_rms_N, route.Fz_suspension_rms_N,
                         route.Fx_rms_N,      route.z_axle_rms_m,
                         route.z_body_rms_m,  route.deflection_change_rms_m};
  const char* names[6] = {"Fz_road", "Fz_suspension", "Fx", "z_axle", "z_body", "deflection"};
  constexpr double kParsevalTol = 0.02;  // one realisation's harmonics against the PSD integral
  for (int c = 0; c < 6; ++c) {
    EXPECT_NEAR(std::sqrt(m[c] / count), ref[c], kParsevalTol * ref[c]) << names[c];
  }
}

TEST(QuarterCarPsdCli, CaseThreeWritesTheChannelPsdsAndPrintsTheirRms) {
  const std::string dir = test::temp_dir("cleat_qc_psd");
  const test::RunResult r = test::run_cli(
      "cleat --case 3 --iso-class C --road-length 60 --road-spacing 0.05 --f-max 100 --speed 10 "
      "--format json --history " +
      dir + "/h.csv --psd " + dir + "/psd.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const TireParams p = preset("bohm");
  IsoRoadSpec iso;
  iso.road_class = 'C';
  CleatOptions o;
  o.speed_m_s = 10.0;
  const QuarterCarPsd ref =
      quarter_car_road_psd(p, o, QuarterCar{}, iso, RoadPsd::iso8608('C'), 200);
  EXPECT_DOUBLE_EQ(j.at("Fz_road_rms_N").get<double>(), ref.Fz_road_rms_N);
  EXPECT_DOUBLE_EQ(j.at("Fz_suspension_rms_N").get<double>(), ref.Fz_suspension_rms_N);
  EXPECT_DOUBLE_EQ(j.at("z_body_rms_m").get<double>(), ref.z_body_rms_m);
  EXPECT_DOUBLE_EQ(j.at("Fz_3sigma_per_load").get<double>(), 3.0 * ref.Fz_road_rms_N / 3000.0);
  const test::CsvTable t = test::parse_csv(read_file(dir + "/psd.csv"));
  ASSERT_EQ(t.rows.size(), ref.f_hz.size());
  constexpr double kCsvDigitsTol = 1e-11;  // 12 significant digits in the CSV
  for (const std::size_t i : {std::size_t{0}, ref.f_hz.size() / 2, ref.f_hz.size() - 1}) {
    EXPECT_NEAR(t.num(i, "Fz_suspension_N2_per_hz"), ref.Fz_suspension_N2_per_hz[i],
                kCsvDigitsTol * ref.Fz_suspension_N2_per_hz[i]);
    EXPECT_NEAR(t.num(i, "z_axle_m2_per_hz"), ref.z_axle_m2_per_hz[i],
                kCsvDigitsTol * ref.z_axle_m2_per_hz[i]);
  }
  t.col("deflection_change_m2_per_hz");
  // the direct solver's quarter car has no PSD route: refused, not ignored
  const test::RunResult d = test::run_cli("cleat --case 3 --solver direct --iso-class C --psd " +
                                          dir + "/d.csv --history /dev/null");
  EXPECT_EQ(d.exit_code, 2);
  EXPECT_THAT(d.err, HasSubstr("--case 3 --psd takes --solver modal and --contact point only"));
}

}  // namespace
}  // namespace ringtire
