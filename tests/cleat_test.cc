// The cleat test (Case II, point contact) by the FFT of Eqs. (7.17)-(7.19), and the road profiles:
// checked against closed forms (profile areas, the static stiffness from the modal sums), the
// quasi-static limit, linearity and the record's rest at both ends.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include <ringtire/cleat.h>
#include <ringtire/frf_functions.h>
#include <ringtire/road.h>
#include "tests/cleat_test_support.h"
#include "tests/test_support.h"

namespace ringtire {
namespace {

using ::testing::HasSubstr;
constexpr double kPi = std::numbers::pi;

/// The area of a profile by the midpoint rule on n intervals of its support [m^2].
double area(const RoadProfile& p, int n) {
  const double w = (p.end_m() - p.start_m()) / n;
  double s = 0.0;
  for (int i = 0; i < n; ++i) s += p.height_m(p.start_m() + (i + 0.5) * w) * w;
  return s;
}

// The midpoint rule on 2e5 intervals of a profile with kinks (ramps, quarter circles) errs by
// O(h^2 + h^1.5 at the circle's vertical tangent) ~ 1e-8 of h L.
constexpr double kAreaTol = 1e-7;

TEST(RoadProfile, CleatAreasAreTheClosedFormsOfTheirShapes) {
  CleatSpec c;
  c.height_m = 0.01;
  c.length_m = 0.05;
  const double hL = c.height_m * c.length_m;
  c.shape = CleatShape::rectangular;
  c.edge_radius_m = 0.004;
  // each rounded corner removes r^2 - pi r^2 / 4
  EXPECT_NEAR(area(RoadProfile::cleat(c), 200000),
              hL - 2.0 * (1.0 - kPi / 4.0) * c.edge_radius_m * c.edge_radius_m, kAreaTol * hL);
  c.shape = CleatShape::trapezoidal;
  c.ramp_m = 0.01;
  EXPECT_NEAR(area(RoadProfile::cleat(c), 200000), c.height_m * (c.length_m - c.ramp_m),
              kAreaTol * hL);
  c.shape = CleatShape::half_cosine;
  EXPECT_NEAR(area(RoadProfile::cleat(c), 200000), 0.5 * hL, kAreaTol * hL);
}

TEST(RoadProfile, MirroredProfileReadsTheSameHeightsFromTheOtherEnd) {
  const RoadProfile s = RoadProfile::samples({0.0, 0.1, 0.3, 0.4}, {0.0, 0.02, 0.005, 0.0}, 0.0);
  const RoadProfile r = s.reversed();
  for (double x : {0.05, 0.1, 0.2, 0.33}) {
    EXPECT_DOUBLE_EQ(r.height_m(x), s.height_m(0.4 - x)) << "x = " << x;
  }
  EXPECT_DOUBLE_EQ(s.height_m(0.2), 0.5 * (0.02 + 0.005));  // linear between the samples
}

TEST(RoadProfile, TaperBringsASampledProfileToTheLevelRoadAtBothEnds) {
  const RoadProfile s = RoadProfile::samples({0.0, 1.0}, {0.01, 0.01}, 0.25);
  EXPECT_NEAR(s.height_m(1e-9), 0.0, 1e-12);
  EXPECT_NEAR(s.height_m(0.125), 0.005, 1e-15);  // half way up the cosine taper
  EXPECT_DOUBLE_EQ(s.height_m(0.5), 0.01);
  EXPECT_NEAR(s.height_m(1.0 - 1e-9), 0.0, 1e-12);
}

TEST(RoadProfile, IsoRoadHasTheMeanSquareOfItsPsdAndTheClassesStepByFour) {
  IsoRoadSpec s;
  s.road_class = 'C';
  s.length_m = 1000.0;
  s.spacing_m = 0.1;
  const RoadProfile p = iso8608_profile(s, 0.0);
  // whole periods on a grid below Nyquist: the sampled cosines are orthogonal, so the mean square
  // of the samples over one period of the road is the PSD's sum, to rounding
  double ms = 0.0;
  const long n = static_cast<long>(s.length_m / s.spacing_m);
  for (long k = 0; k < n; ++k) ms += std::pow(p.height_m(k * s.spacing_m + 1e-12), 2);
  ms /= n;
  // x + 1e-12 m (z = 0 at the support's ends by definition): an error of 1e-12 m times the slope
  constexpr double kOrthogonalityTol = 1e-9;
  EXPECT_NEAR(ms, iso8608_mean_square_m2(s), kOrthogonalityTol * ms);
  // the sum against the integral G_d(n0) n0^2 (1/n_lo - 1/n_hi) of G_d over the cells of the
  // harmonics n_i = i dn, [n_lo, n_hi] = [(i_0 - 1/2) dn, (i_1 + 1/2) dn]: the midpoint rule on
  // n^-2 from i_0 = 11 errs by ~ (1/4) sum_i i^-4 / i_0^-1 ~ 0.2 %
  const double dn = 1.0 / s.length_m;
  const double n_lo = (std::ceil(s.n_min_cycles_per_m * s.length_m) - 0.5) * dn;
  const double n_hi = (std::floor(s.n_max_cycles_per_m * s.length_m) + 0.5) * dn;
  const double n0 = kIsoN0_cycles_per_m;
  const double integral = iso8608_gd0_m3('C') * n0 * n0 * (1.0 / n_lo - 1.0 / n_hi);
  constexpr double kRectangleRuleTol = 0.01;
  EXPECT_NEAR(iso8608_mean_square_m2(s), integral, kRectangleRuleTol * integral);
  EXPECT_DOUBLE_EQ(iso8608_gd0_m3('A'), 16e-6);
  EXPECT_DOUBLE_EQ(iso8608_gd0_m3('H') / iso8608_gd0_m3('G'), 4.0);
  EXPECT_THROW(iso8608_gd0_m3('I'), InputError);
}

TEST(RoadProfile, BadInputNamesTheFieldItsValueAndTheRange) {
  CleatSpec c;
  c.height_m = -0.01;
  try {
    RoadProfile::cleat(c);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cleat height = -0.01 m is out of range: allowed (0, 0.5] m"));
  }
  c = CleatSpec{};
  c.edge_radius_m = 0.02;  // above min(h, L/2) = 0.01
  EXPECT_THROW(RoadProfile::cleat(c), InputError);
  try {
    RoadProfile::from_csv_text("x_m,z_m\n0,0\n0.1,abc\n", "road.csv", 0.0);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("road.csv line 3"));
  }
  EXPECT_THROW(RoadProfile::from_csv_text("0,0\n0.1,0.01\n0.1,0\n", "r.csv", 0.0), InputError);
}

TEST(CleatPointContact, StaticCaseTwoStiffnessIsTheModalSumOfTheFixedAxleRing) {
  // H_beta1 at a low frequency from the synthesis (Eqs. 7.13, 7.14, 7.17 on H) against
  // 1/k = (1/pi R) sum n^2 / k_n (Eq. 6.13f at omega = 0, axle fixed), summed to n = 20000.
  const TireParams p = preset("bohm");
  for (double Omega : {0.0, 36.63}) {
    FrfOptions o;
    o.Omega_rad_s = Omega;
    const FrfModel model(p, o);
    FrfWorkspace ws(model);
    const FunctionInfo* f = find_function("Hb1");
    std::array<cdouble, 1> out{};
    // at 1e-3 rad/s the damping term j omega c is 1e-8 of k and the inertia term 1e-11
    ASSERT_TRUE(evaluate_named(model, ws, 1e-3, std::span(&f, 1), Quantity::receptance, out));
    const double k = case2_static_stiffness_N_per_m(p, Omega, 20000);
    // the n-series' tail correction of the orders above 100 is exact to ~1e-9 of the sum
    constexpr double kStaticTol = 1e-7;
    EXPECT_NEAR(out[0].real(), k, kStaticTol * k) << "Omega = " << Omega;
  }
}

CleatOptions slow_options(double v) {
  CleatOptions o;
  o.speed_m_s = v;
  return o;
}

TEST(CleatPointContact, LongSmoothBumpAtLowSpeedGivesTheStaticStiffnessTimesTheHeight) {
  const TireParams p = preset("bohm");
  CleatSpec c;
  c.shape = CleatShape::half_cosine;
  c.height_m = 0.01;
  c.length_m = 2.0;
  const RoadProfile road = RoadProfile::cleat(c);
  const CleatOptions o = slow_options(0.2);
  const CleatResponse r = cleat_point_contact(p, road, o);
  ASSERT_TRUE(r.finite);
  const double k = case2_static_stiffness_N_per_m(p, r.Omega_rad_s, 20000);
  // The bump's 0.1 Hz against the first Case II resonance near 80 Hz: inertia (0.1/80)^2 ~ 2e-6,
  // damping 2 lambda (0.1/80) ~ 1e-4 of the static force.
  constexpr double kQuasiStaticTol = 3e-4;
  double worst = 0.0;
  for (std::size_t i = 0; i < r.t_s.size(); ++i) {
    worst = std::max(worst, std::abs(r.Fz_N[i] - k * r.road_m[i]));
  }
  EXPECT_LT(worst, kQuasiStaticTol * k * c.height_m);
  // and the longitudinal force and the speed change vanish with the rate of the input
  EXPECT_LT(*std::max_element(r.Fx_N.begin(), r.Fx_N.end()), 1e-2 * k * c.height_m);
}

TEST(CleatPointContact, ResponseIsLinearInTheCleatHeight) {
  const TireParams p = preset("bohm");
  CleatSpec c;
  c.height_m = 0.005;
  c.length_m = 0.02;
  const CleatOptions o = slow_options(10.0);
  const CleatResponse a = cleat_point_contact(p, RoadProfile::cleat(c), o);
  c.height_m = 0.015;
  const CleatResponse b = cleat_point_contact(p, RoadProfile::cleat(c), o);
  ASSERT_EQ(a.t_s.size(), b.t_s.size());
  double peak = 0.0, worst = 0.0, worst_x = 0.0;
  for (std::size_t i = 0; i < a.t_s.size(); ++i) {
    peak = std::max(peak, std::abs(b.Fz_N[i]));
    worst = std::max(worst, std::abs(b.Fz_N[i] - 3.0 * a.Fz_N[i]));
    worst_x = std::max(worst_x, std::abs(b.Fx_N[i] - 3.0 * a.Fx_N[i]));
  }
  constexpr double kLinearTol = 1e-12;  // the same FFT on scaled inputs: rounding only
  EXPECT_LT(worst, kLinearTol * peak);
  EXPECT_LT(worst_x, kLinearTol * peak);
}

TEST(CleatPointContact, RecordStartsAndEndsAtRest) {
  const TireParams p = preset("bohm");
  CleatSpec c;  // 10 x 20 mm
  const CleatOptions o = slow_options(10.0);
  const CleatResponse r = cleat_point_contact(p, RoadProfile::cleat(c), o);
  ASSERT_TRUE(r.finite);
  constexpr double kRingingSamples = 16.0;  // 8 periods of f_max
  double peak = 0.0, before = 0.0, end = 0.0;
  for (std::size_t i = 0; i < r.t_s.size(); ++i) {
    peak = std::max(peak, std::abs(r.Fz_N[i]));
    if (r.t_s[i] < r.grid.t_arrival_s - kRingingSamples * r.grid.dt_s) {
      before = std::max(before, std::abs(r.Fz_N[i]));
    }
    if (i + r.t_s.size() / 10 >= r.t_s.size()) end = std::max(end, std::abs(r.Fz_N[i]));
  }
  EXPECT_LE(end, o.settle_tolerance * peak);
  // before the road arrives only the ringing of the band limit f_max is left (the point-contact
  // H_beta1 falls slowly with frequency, so a sharp edge rings like a sinc, decaying as 1/t):
  // below 1e-4 of the peak from kRingingSamples before the arrival
  constexpr double kPreArrivalTol = 1e-4;
  EXPECT_LE(before, kPreArrivalTol * peak);
  // the grid follows the rule: f_max = 8 v / L, resolution 1 / record
  EXPECT_DOUBLE_EQ(r.grid.f_max_hz, 8.0 * 10.0 / 0.02);
  EXPECT_DOUBLE_EQ(r.grid.df_hz, 1.0 / (r.grid.samples * r.grid.dt_s));
}

TEST(CleatPointContact, SpectrumOfTheForceIsTheCaseTwoFunctionTimesTheRoadSpectrum) {
  const TireParams p = preset("bohm");
  CleatSpec c;
  const CleatOptions o = slow_options(10.0);
  const CleatResponse r = cleat_point_contact(p, RoadProfile::cleat(c), o);
  FrfOptions fo;
  fo.Omega_rad_s = r.Omega_rad_s;
  const FrfModel model(p, fo);
  FrfWorkspace ws(model);
  const FunctionInfo* f = find_function("Hb1");
  for (std::size_t k : {std::size_t{50}, std::size_t{200}, std::size_t{1000}}) {
    std::array<cdouble, 1> out{};
    ASSERT_TRUE(evaluate_named(model, ws, 2.0 * kPi * r.f_hz[k], std::span(&f, 1),
                               Quantity::receptance, out));
    constexpr double kSpectrumTol = 1e-10;  // the batched kernel against the scalar path
    EXPECT_NEAR(r.Fz_spectrum_N_s[k], std::abs(out[0]) * r.road_spectrum_m_s[k],
                kSpectrumTol * r.Fz_spectrum_N_s[k])
        << "f = " << r.f_hz[k] << " Hz";
  }
}

TEST(CleatCli, PrintsThePeakForcesAndWritesTheTimeHistories) {
  const std::string dir = test::temp_dir("cleat_cli");
  const std::string hist = dir + "/h.csv";
  const std::string spec = dir + "/s.csv";
  const test::RunResult r =
      test::run_cli("cleat --preset bohm --height 0.01 --length 0.02 --speed 10 --history " + hist +
                    " --spectra " + spec + " --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const CleatResponse ref =
      cleat_point_contact(preset("bohm"), RoadProfile::cleat(CleatSpec{}), slow_options(10.0));
  EXPECT_DOUBLE_EQ(j.at("Fz_max_N").get<double>(),
                   *std::max_element(ref.Fz_N.begin(), ref.Fz_N.end()));
  EXPECT_DOUBLE_EQ(j.at("samples").get<double>(), ref.grid.samples);
  const test::CsvTable h = test::parse_csv([&] {
    std::ifstream in(hist);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }());
  EXPECT_EQ(h.rows.size(), ref.t_s.size());
  h.col("Fz_N");
  h.col("dOmega_rad_s");
  EXPECT_TRUE(std::filesystem::exists(spec));
}

TEST(CleatCli, BadInputNamesTheOptionValueAndRangeAndExitsTwo) {
  const test::RunResult a = test::run_cli("cleat --height 0.7 --history /dev/null");
  EXPECT_EQ(a.exit_code, 2);
  EXPECT_THAT(a.err, HasSubstr("cleat height = 0.7 m is out of range: allowed (0, 0.5] m"));
  const test::RunResult b = test::run_cli("cleat --speed -3 --history /dev/null");
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_THAT(b.err, HasSubstr("speed = -3 m/s is out of range: allowed (0, 100] m/s"));
  const test::RunResult c = test::run_cli("cleat --shape round --history /dev/null");
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_THAT(c.err, HasSubstr("valid are rectangular, trapezoidal, half-cosine"));
}

}  // namespace
}  // namespace ringtire

namespace ringtire {
namespace {

/// The case of the Newmark checks: the bohm tire on the direct model of grid 120 (both routes on
/// the same discrete model: its accuracy is not the question), relative damping, a 10 mm x 0.1 m
/// half-cosine bump at the speed v, f_resonance 1500 Hz (the bump's spectrum to 1e-5 of its peak at
/// 5 and 15 m/s).
struct NewmarkCase {
  TireParams p = preset("bohm");
  DirectOptions d;
  RoadProfile road = RoadProfile::cleat(bump());
  CleatOptions o;
  explicit NewmarkCase(double v) {
    d.grid = 120;
    d.damping = relative_damping(p);
    o.speed_m_s = v;
    o.f_resonance_hz = 1500.0;
  }
  static CleatSpec bump() {
    CleatSpec c;
    c.shape = CleatShape::half_cosine;
    c.height_m = 0.01;
    c.length_m = 0.1;
    return c;
  }
};

/// The FFT route on the direct solver's Case II functions against Newmark on its matrices, a
/// half-cosine bump at a speed; returns max |F_fft - F_newmark| / max |F_fft| over the record for
/// F_z and F_x (the F_x difference relative to the F_z peak).
std::pair<double, double> fft_against_newmark(double v) {
  const NewmarkCase nc(v);
  const TireParams& p = nc.p;
  DirectOptions d = nc.d;
  const RoadProfile& road = nc.road;
  const CleatOptions& o = nc.o;
  const CleatResponse f = cleat_point_contact_direct(p, road, o, d);
  EXPECT_TRUE(f.finite);
  d.Omega_rad_s = o.Omega_rad_s(p);
  const DirectModel model(p, d);
  // Newmark's period error (omega dt)^2 / 12 at 8 steps per FFT sample: 1e-4 at 200 Hz
  constexpr int kSubSteps = 8;
  const double dt = f.grid.dt_s / kSubSteps;
  const NewmarkHistory h = integrate_cleat_newmark(
      model, road, v, f.grid.t_arrival_s, dt, kSubSteps * (static_cast<int>(f.t_s.size()) - 1));
  double peak = 0.0, dz = 0.0, dx = 0.0;
  for (std::size_t i = 0; i < f.t_s.size(); ++i) {
    const std::size_t j = i * kSubSteps;
    peak = std::max(peak, std::abs(f.Fz_N[i]));
    dz = std::max(dz, std::abs(f.Fz_N[i] - h.Fz_N[j]));
    dx = std::max(dx, std::abs(f.Fx_N[i] - h.Fx_N[j]));
  }
  return {dz / peak, dx / peak};
}

// "within 1 % of the peak force": the FFT's band limit and Newmark's period error are each well
// below it for a smooth bump
constexpr double kNewmarkTol = 0.01;

TEST(CleatNewmark, TimeIntegrationOfTheDirectModelAgreesWithTheFftAtFiveMetresPerSecond) {
  const auto [dz, dx] = fft_against_newmark(5.0);
  EXPECT_LT(dz, kNewmarkTol);
  EXPECT_LT(dx, kNewmarkTol);
}

TEST(CleatNewmark, TimeIntegrationOfTheDirectModelAgreesWithTheFftAtFifteenMetresPerSecond) {
  const auto [dz, dx] = fft_against_newmark(15.0);
  EXPECT_LT(dz, kNewmarkTol);
  EXPECT_LT(dx, kNewmarkTol);
}

}  // namespace
}  // namespace ringtire

namespace ringtire {
namespace {

/// The direct model of the enveloping tests: grid 180 (a cell of 9.5 mm, 14 cells on the patch of
/// 3000 N), relative damping.
DirectOptions patch_direct(const TireParams& p) {
  DirectOptions d;
  d.grid = 180;
  d.damping = relative_damping(p);
  return d;
}

/// The road coordinate under the contact point at sample i [m] (the profile starts at x = 0).
double v_position(const CleatResponse& r, std::size_t i, double v) {
  return v * (r.t_s[i] - r.grid.t_arrival_s);
}

TEST(CleatEnveloping, LongSmoothBumpAtLowSpeedGivesThePatchStaticStiffnessTimesTheHeight) {
  const TireParams p = preset("bohm");
  const ContactPatch patch = contact_patch_from_load(p, 0.0, 3000.0);
  CleatSpec c;
  c.shape = CleatShape::half_cosine;
  c.height_m = 0.01;
  c.length_m = 2.0;
  CleatOptions o;
  o.speed_m_s = 0.2;
  o.f_resonance_hz = 25.0;  // quasi-static: the bump's spectrum ends near 1 Hz
  o.max_samples = 4096;
  const CleatResponse r = cleat_patch_contact(p, RoadProfile::cleat(c), o, patch_direct(p), patch);
  ASSERT_TRUE(r.finite);
  EXPECT_LE(r.grid.settle_residual, o.settle_tolerance) << r.grid.samples << " samples";
  // the static stiffness of the same model: the patch functions at omega = 0 (the tread holds
  // the wheel), road displacement W down, so F on the axle per road rise is +Fz/W
  DirectOptions d = patch_direct(p);
  d.Omega_rad_s = r.Omega_rad_s;
  PatchWorkspace ws(std::make_shared<const DirectModel>(p, d, patch));
  const double k = evaluate_patch(ws, 0.0).Fz.real();
  ASSERT_GT(k, 0.0);
  // The effective (enveloped) height: the road averaged over the patch [x - a_r, x + a_f]
  // ahead/behind the contact point, closed form for the cosine: the patch's curvature averaging
  // lowers the peak by (2 pi a / L)^2 / 6 ~ 7e-3 (a = 0.065 m), which k z alone would miss.
  // The tread's load over the patch is not uniform (it peaks at the centre, so the true weights
  // average less curvature than the uniform ones: the 3e-3 measured) and damping at 0.1 Hz adds
  // ~1e-4.
  const double a_f = -(p.R + p.tau) * std::sin(patch.phi_f_rad);
  const double a_r = (p.R + p.tau) * std::sin(patch.phi_r_rad);
  const double kw = 2.0 * kPi / c.length_m;
  double worst = 0.0, worst_point = 0.0;
  for (std::size_t i = 0; i < r.t_s.size(); ++i) {
    const double x = v_position(r, i, 0.2);
    // mean of h/2 (1 - cos kw s) over s in [x - a_r, x + a_f], the bump only on [0, L]
    const double lo = std::clamp(x - a_r, 0.0, c.length_m),
                 hi = std::clamp(x + a_f, 0.0, c.length_m);
    const double integral =
        0.5 * c.height_m * ((hi - lo) - (std::sin(kw * hi) - std::sin(kw * lo)) / kw);
    const double z_eff = integral / (a_f + a_r);
    worst = std::max(worst, std::abs(r.Fz_N[i] - k * z_eff));
    worst_point = std::max(worst_point, std::abs(r.Fz_N[i] - k * r.road_m[i]));
  }
  constexpr double kEnvelopedTol = 4e-3;
  EXPECT_LT(worst, kEnvelopedTol * k * c.height_m);
  EXPECT_GT(worst_point, 2.0 * worst);  // the enveloped height is the better description
}

TEST(CleatEnveloping, CleatShorterThanThePatchGivesALowerPeakOverTheLengthOfPatchPlusCleat) {
  const ShortCleat s = short_cleat();
  const CleatResponse point = cleat_point_contact_direct(s.p, s.road, s.o, patch_direct(s.p));
  expect_enveloped(s, cleat_patch_contact(s.p, s.road, s.o, patch_direct(s.p), s.patch), point);
  EXPECT_NEAR(loaded_length(point, s.o.speed_m_s, 0.05), s.cleat.length_m, kShortCleatLengthTol_m);
}

}  // namespace
}  // namespace ringtire

namespace ringtire {
namespace {

TEST(RandomRoad, PsdRouteAndTimeRouteGiveTheSameForceRmsOnAnIsoRoad) {
  const TireParams p = preset("bohm");
  IsoRoadSpec iso;
  iso.road_class = 'C';
  iso.length_m = 300.0;
  // the profile is linear between its samples: at 0.01 m that attenuates the top of the band
  // (2.83 cycles/m) by sinc^2(n dx) ~ 0.3 %; at 0.05 m by 6.5 %, which F_x (its PSD grows as f^2
  // up to the band's top) would show as a 4 % lower RMS
  iso.spacing_m = 0.01;
  // from 0.1 cycles/m: the lowest harmonic has 28 periods in the window below, so one
  // realisation's mean square is the harmonics' sum to ~1 / (2 pi 28) ~ 0.6 %
  iso.n_min_cycles_per_m = 0.1;
  CleatOptions o;
  o.speed_m_s = 10.0;
  o.f_max_hz = 200.0;  // the road band ends at v n_max = 28.3 Hz
  const RoadForcePsd psd = random_road_force_psd(p, o, iso, 400);
  ASSERT_TRUE(psd.finite);
  const CleatResponse r = cleat_point_contact(p, iso8608_profile(iso, 1.0), o);
  ASSERT_TRUE(r.finite);
  // the time route's mean square over the road without its tapers and the start-up: [10, 290] m
  double mz = 0.0, mf = 0.0, mx = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < r.t_s.size(); ++i) {
    const double x = o.speed_m_s * (r.t_s[i] - r.grid.t_arrival_s);
    if (x < 10.0 || x > 290.0) continue;
    mz += r.road_m[i] * r.road_m[i];
    mf += r.Fz_N[i] * r.Fz_N[i];
    mx += r.Fx_N[i] * r.Fx_N[i];
    ++count;
  }
  // Parseval within 2 %: the harmonics' sum against the PSD integral, and the 280 m window of the
  // road's 300 m period
  constexpr double kParsevalTol = 0.02;
  EXPECT_NEAR(std::sqrt(mz / count), psd.road_rms_m, kParsevalTol * psd.road_rms_m);
  EXPECT_NEAR(std::sqrt(mf / count), psd.Fz_rms_N, kParsevalTol * psd.Fz_rms_N);
  EXPECT_NEAR(std::sqrt(mx / count), psd.Fx_rms_N, kParsevalTol * psd.Fx_rms_N);
  // the 1/3-octave bands partition the mean square
  double sum = 0.0;
  for (const BandRms& b : third_octave_rms(psd)) sum += b.Fz_rms_N * b.Fz_rms_N;
  EXPECT_NEAR(std::sqrt(sum), psd.Fz_rms_N, 1e-12 * psd.Fz_rms_N);
}

}  // namespace
}  // namespace ringtire

namespace ringtire {
namespace {

/// A response built by hand: F_z = -a sin(pi t / T) on [0, T], the road h on [t_r1, t_r2], on
/// samples dt apart.
CleatResponse constructed_response(double a_N, double T_s, double h_m, double t_r1_s, double t_r2_s,
                                   double dt_s, int n) {
  CleatResponse r;
  for (int i = 0; i < n; ++i) {
    const double t = i * dt_s;
    r.t_s.push_back(t);
    r.Fz_N.push_back(t <= T_s ? -a_N * std::sin(kPi * t / T_s) : 0.0);
    r.road_m.push_back(t >= t_r1_s && t <= t_r2_s ? h_m : 0.0);
  }
  return r;
}

TEST(CleatValidity, MarksLossOfContactWhereTheDynamicForceExceedsTheStaticLoad) {
  // 1000 N static load, a dip of 2000 N: the total is below zero where sin(pi t / T) > 1/2, on
  // (T / 6, 5 T / 6) in closed form
  constexpr double kT = 0.6, kDt = 1e-4;
  const CleatResponse r = constructed_response(2000.0, kT, 0.0, 0.0, 0.0, kDt, 10000);
  const CleatValidity v = cleat_validity(r, 1000.0, 0.02);
  ASSERT_EQ(v.intervals.size(), 1u);
  // the first and last flagged samples lie within one sample of the closed-form edges (an edge
  // that falls on a sample, where the total is zero to rounding, may or may not be flagged)
  constexpr double kEdgeTol = 1.01 * kDt;
  EXPECT_NEAR(v.intervals[0].t1_s, kT / 6.0, kEdgeTol);
  EXPECT_NEAR(v.intervals[0].t2_s, 5.0 * kT / 6.0, kEdgeTol);
  EXPECT_TRUE(v.intervals[0].contact_loss);
  EXPECT_FALSE(v.intervals[0].above_deflection);
  EXPECT_NEAR(v.min_total_load_N, -1000.0, 1e-6);  // the sine's peak falls on a sample
  for (std::size_t i = 0; i < r.t_s.size(); ++i) {
    const bool inside = r.t_s[i] > kT / 6.0 + kDt && r.t_s[i] < 5.0 * kT / 6.0 - kDt;
    const bool outside = r.t_s[i] < kT / 6.0 - kDt || r.t_s[i] > 5.0 * kT / 6.0 + kDt;
    if (inside) {
      EXPECT_EQ(v.valid[i], 0) << "t = " << r.t_s[i];
    }
    if (outside) {
      EXPECT_EQ(v.valid[i], 1) << "t = " << r.t_s[i];
    }
  }
}

TEST(CleatValidity, MarksARoadAboveTheStaticDeflectionAsItsOwnInterval) {
  // a 30 mm step on [0.7, 0.8] s against a 20 mm deflection, after a 500 N dip (load 1000 N)
  const CleatResponse r = constructed_response(500.0, 0.6, 0.03, 0.7, 0.8, 1e-3, 1000);
  const CleatValidity v = cleat_validity(r, 1000.0, 0.02);
  ASSERT_EQ(v.intervals.size(), 1u);
  EXPECT_DOUBLE_EQ(v.intervals[0].t1_s, r.t_s[700]);
  EXPECT_DOUBLE_EQ(v.intervals[0].t2_s, r.t_s[800]);
  EXPECT_FALSE(v.intervals[0].contact_loss);
  EXPECT_TRUE(v.intervals[0].above_deflection);
  EXPECT_DOUBLE_EQ(v.max_abs_deflection_change_m, 0.03);
  // the same road below the deflection is valid throughout
  EXPECT_TRUE(cleat_validity(r, 1000.0, 0.031).all_valid());
}

TEST(CleatValidity, BadStaticLoadOrDeflectionNamesTheFieldItsValueAndTheRange) {
  const CleatResponse r = constructed_response(1.0, 0.1, 0.0, 0.0, 0.0, 1e-3, 10);
  try {
    (void)cleat_validity(r, -5.0, 0.02);
    ADD_FAILURE() << "a negative load was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("static load = -5 N is out of range: allowed (0, "));
  }
  try {
    (void)cleat_validity(r, 1000.0, 0.0);
    ADD_FAILURE() << "a zero deflection was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("static deflection = 0 m is out of range: allowed (0, 1] m"));
  }
}

TEST(CleatCli, LightLoadOnACleatWarnsAndMarksTheLossOfContactInTheHistory) {
  const std::string dir = test::temp_dir("cleat_valid");
  const std::string hist = dir + "/h.csv";
  // the 10 x 20 mm cleat at 10 m/s takes F_z about 510 N below its static value: a 300 N wheel
  // load lifts off
  constexpr double kLoad_N = 300.0;
  const test::RunResult r = test::run_cli(
      "cleat --height 0.01 --length 0.02 --speed 10 --load 300 --format json --history " + hist);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("warning: the linear model about the static contact of 300 N"));
  EXPECT_THAT(r.err, HasSubstr("loss of contact"));
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GE(j.at("invalid_intervals").get<double>(), 1.0);
  EXPECT_LT(j.at("Fz_total_min_N").get<double>(), 0.0);
  const test::CsvTable h = test::parse_csv([&] {
    std::ifstream in(hist);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }());
  const double d0 = j.at("static_deflection_m").get<double>();
  int flagged = 0;
  bool minimum_flagged = false;
  for (std::size_t i = 0; i < h.rows.size(); ++i) {
    // the rule from the file's own columns: valid = 0 exactly where the load lifts or the road
    // departs by more than the deflection
    const bool lifts = kLoad_N + h.num(i, "Fz_N") < 0.0 || std::abs(h.num(i, "road_m")) > d0;
    EXPECT_EQ(h.num(i, "valid"), lifts ? 0.0 : 1.0) << "t = " << h.num(i, "t_s");
    flagged += lifts ? 1 : 0;
    const double fz_min = j.at("Fz_min_N").get<double>();
    if (std::abs(h.num(i, "Fz_N") - fz_min) <= 1e-9 * std::abs(fz_min)) {
      minimum_flagged = h.num(i, "valid") == 0.0;
    }
  }
  EXPECT_TRUE(minimum_flagged);
  EXPECT_EQ(flagged, j.at("invalid_samples").get<double>());
  const auto& list = j.at("invalid_intervals_list");
  ASSERT_FALSE(list.empty());
  EXPECT_DOUBLE_EQ(list[0].at("t1_s").get<double>(), j.at("invalid1_t1_s").get<double>());
  // at the default 3000 N the same cleat is valid, and no warning is printed
  const test::RunResult ok =
      test::run_cli("cleat --height 0.01 --length 0.02 --speed 10 --format json --history " + hist);
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(nlohmann::json::parse(ok.out).at("invalid_intervals").get<double>(), 0.0);
  EXPECT_THAT(ok.err, ::testing::Not(HasSubstr("warning")));
}

TEST(CleatCli, CleatHigherThanTheStaticDeflectionIsMarkedWhileItIsUnderTheContactPoint) {
  const std::string dir = test::temp_dir("cleat_high");
  const test::RunResult r = test::run_cli(
      "cleat --height 0.05 --length 0.1 --speed 5 --load 3000 --format json --history " + dir +
      "/h.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_LT(j.at("static_deflection_m").get<double>(), 0.05);
  EXPECT_THAT(r.err, HasSubstr("deflection change beyond the static deflection"));
  // the rectangular cleat is under the contact point from t_arrival to t_passed: the first
  // interval with that reason lies within it (one sample of the box-filtered edges)
  const double dt = j.at("dt_s").get<double>();
  bool found = false;
  for (const auto& iv : j.at("invalid_intervals_list")) {
    if (!iv.at("above_deflection").get<bool>()) continue;
    EXPECT_GE(iv.at("t1_s").get<double>(), j.at("t_arrival_s").get<double>() - dt);
    EXPECT_LE(iv.at("t2_s").get<double>(), j.at("t_passed_s").get<double>() + dt);
    found = true;
  }
  EXPECT_TRUE(found);
}

TEST(CleatCli, PsdRouteSaysWhenThreeTimesTheRmsForceExceedsTheStaticLoad) {
  const std::string dir = test::temp_dir("cleat_psd_valid");
  const std::string args =
      "cleat --iso-class C --road-length 60 --road-spacing 0.05 --speed 10 --f-max 100 "
      "--format json --history " +
      dir + "/h.csv --psd " + dir + "/psd.csv";
  const test::RunResult light = test::run_cli(args + " --load 3000");
  ASSERT_EQ(light.exit_code, 0) << light.err;
  const auto j = nlohmann::json::parse(light.out);
  const double rms = j.at("Fz_rms_N").get<double>();
  ASSERT_GT(3.0 * rms, 3000.0);  // a class C road at 10 m/s: about 1.9 kN RMS, docs/cleat.md
  EXPECT_DOUBLE_EQ(j.at("Fz_3sigma_per_load").get<double>(), 3.0 * rms / 3000.0);
  EXPECT_THAT(light.err, HasSubstr("exceeds the static load 3000 N"));
  const std::string psd = [&] {
    std::ifstream in(dir + "/psd.csv");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  EXPECT_THAT(psd, HasSubstr("loss of contact"));
  // a load above 3 x RMS: no 3-sigma warning
  const test::RunResult heavy = test::run_cli(args + " --load 8000");
  ASSERT_EQ(heavy.exit_code, 0) << heavy.err;
  EXPECT_THAT(heavy.err, ::testing::Not(HasSubstr("exceeds the static load")));
}

}  // namespace
}  // namespace ringtire

namespace ringtire {
namespace {

/// The quarter car with a huge body on a stiff spring against the fixed axle: max differences of
/// the suspension force from F_z less the fixed axle's zero bin (the static stiffness k times the
/// record's mean road height, which a free body does not carry), of F_x, and of the axle from the
/// mean road; and the peak F_z.
struct FixedAxleLimit {
  double dz = 0.0, dx = 0.0, za_m = 0.0, peak_N = 0.0;
};
FixedAxleLimit fixed_axle_limit(const CleatResponse& fixed, const QuarterCarResponse& qc,
                                double k) {
  EXPECT_EQ(qc.t_s.size(), fixed.t_s.size());
  double mean_road = 0.0;
  for (double z : fixed.road_m) mean_road += z / static_cast<double>(fixed.road_m.size());
  FixedAxleLimit e;
  for (std::size_t i = 0; i < std::min(fixed.t_s.size(), qc.t_s.size()); ++i) {
    e.peak_N = std::max(e.peak_N, std::abs(fixed.Fz_N[i]));
    e.dz = std::max(e.dz, std::abs(qc.Fz_suspension_N[i] - (fixed.Fz_N[i] - k * mean_road)));
    e.dx = std::max(e.dx, std::abs(qc.Fx_N[i] - fixed.Fx_N[i]));
    e.za_m = std::max(e.za_m, std::abs(qc.z_axle_m[i] - mean_road));
  }
  return e;
}

TEST(QuarterCar, HugeSprungMassOnAStiffSpringGivesTheFixedAxleForces) {
  const TireParams p = preset("bohm");
  const RoadProfile road = RoadProfile::cleat(CleatSpec{});  // 10 x 20 mm
  CleatOptions o;
  o.speed_m_s = 10.0;
  const CleatResponse fixed = cleat_point_contact(p, road, o);  // Eq. (7.17), Case II
  const QuarterCar car = axle_holding_car();
  // the body bounces on the tire at sqrt(k / m_b) = 0.35 rad/s and does not settle: the same
  // record as the fixed axle's, periodic
  o.max_samples = fixed.grid.samples;
  const QuarterCarResponse qc = quarter_car_point_contact(p, road, o, car);
  ASSERT_TRUE(qc.finite);
  // the fixed axle's zero bin: H_beta1(0) times the mean road
  const FixedAxleLimit e =
      fixed_axle_limit(fixed, qc, case2_static_stiffness_N_per_m(p, fixed.Omega_rad_s, 20000));
  // the body's bounce: the cleat's impulse k h L / v = 2.4 N s gives it a force amplitude of at
  // most sqrt(k / m_b) x 2.4 N s = 0.8 N, 8e-4 of the 1000 N peak (measured: 3e-5); the link
  // keeps X = 0 as the fixed axle does, so F_x follows Eq. (7.18) as closely (measured: 5e-7)
  constexpr double kFixedAxleTol = 1e-3;
  EXPECT_LT(e.dz, kFixedAxleTol * e.peak_N);
  EXPECT_LT(e.dx, kFixedAxleTol * e.peak_N);
  // the axle stays at the mean road level (the zero bin) to the spring's F / k_s = 1e-10 m and
  // the bounce's amplitude, at most 0.8 N / k = 7 micrometres (measured: 0.2 micrometres)
  constexpr double kAxleTol_m = 1e-5;
  EXPECT_LT(e.za_m, kAxleTol_m);
}

TEST(QuarterCar, LongSmoothBumpAtLowSpeedCarriesTheBodyAlongWithNoDynamicTireForce) {
  const TireParams p = preset("bohm");
  CleatSpec c;
  c.shape = CleatShape::half_cosine;
  c.height_m = 0.01;
  c.length_m = 2.0;
  const RoadProfile road = RoadProfile::cleat(c);
  CleatOptions o;
  o.speed_m_s = 0.2;  // the bump at 0.1 Hz
  QuarterCar car;
  car.sprung_mass_kg = 300.0;
  car.stiffness_N_per_m = 20000.0;
  car.damping_N_s_per_m = 300.0;
  const QuarterCarResponse qc = quarter_car_point_contact(p, road, o, car);
  ASSERT_TRUE(qc.finite);
  const double k = case2_static_stiffness_N_per_m(p, qc.Omega_rad_s, 20000);
  double body = 0.0, axle = 0.0, tire = 0.0, susp = 0.0;
  for (std::size_t i = 0; i < qc.t_s.size(); ++i) {
    body = std::max(body, std::abs(qc.z_body_m[i] - qc.road_m[i]));
    axle = std::max(axle, std::abs(qc.z_axle_m[i] - qc.road_m[i]));
    tire = std::max(tire, std::abs(qc.Fz_road_N[i]));
    susp = std::max(susp, std::abs(qc.Fz_suspension_N[i]));
  }
  // at omega = 0.63 rad/s against the body's sqrt(k_s / m_b) = 8.2 rad/s: the body lags the road
  // by (omega / omega_b)^2 = 0.6 % and c_s omega / k_s = 0.9 % of h
  constexpr double kFollowTol = 0.02;
  EXPECT_LT(body, kFollowTol * c.height_m);
  EXPECT_LT(axle, kFollowTol * c.height_m);
  // the tire and the spring carry only the inertia of the masses, (m_b + m_wheel) omega^2 h
  // ~ 1.3 N, 1e-3 of the k h the fixed axle would carry
  constexpr double kQuasiStaticForceTol = 3e-3;
  EXPECT_LT(tire, kQuasiStaticForceTol * k * c.height_m);
  EXPECT_LT(susp, kQuasiStaticForceTol * k * c.height_m);
}

/// The FFT route of the quarter car on the direct solver's free H against Newmark on its
/// matrices with the suspension, a half-cosine bump at a speed: max differences over the record
/// relative to the FFT peaks of the road force, the suspension force and the axle displacement.
/// With `patch`: enveloping on the static patch of 3000 N, the road moving through its cells.
std::array<double, 3> quarter_car_fft_against_newmark(double v, bool patch = false) {
  const NewmarkCase nc(v);
  const TireParams& p = nc.p;
  DirectOptions d = nc.d;
  const RoadProfile& road = nc.road;
  const CleatOptions& o = nc.o;
  const QuarterCar car;
  const ContactPatch cp = contact_patch_from_load(p, o.Omega_rad_s(p), 3000.0);
  const QuarterCarResponse f = patch ? quarter_car_patch_contact(p, road, o, d, cp, car)
                                     : quarter_car_point_contact_direct(p, road, o, d, car);
  EXPECT_TRUE(f.finite);
  d.Omega_rad_s = o.Omega_rad_s(p);
  constexpr int kSubSteps = 8;
  const double dt = f.grid.dt_s / kSubSteps;
  const int steps = kSubSteps * (static_cast<int>(f.t_s.size()) - 1);
  const QuarterCarHistory h =
      patch ? integrate_quarter_car_newmark_patch(DirectModel(p, d, cp), car, road, v,
                                                  f.grid.t_arrival_s, dt, steps)
            : integrate_quarter_car_newmark(DirectModel(p, d), car, road, v, f.grid.t_arrival_s, dt,
                                            steps);
  std::array<double, 3> peak{}, diff{};
  for (std::size_t i = 0; i < f.t_s.size(); ++i) {
    const std::size_t j = i * kSubSteps;
    const std::array<double, 3> a = {f.Fz_road_N[i], f.Fz_suspension_N[i], f.z_axle_m[i]};
    const std::array<double, 3> b = {h.Fz_road_N[j], h.Fz_suspension_N[j], h.z_axle_m[j]};
    for (std::size_t k = 0; k < 3; ++k) {
      peak[k] = std::max(peak[k], std::abs(a[k]));
      diff[k] = std::max(diff[k], std::abs(a[k] - b[k]));
    }
  }
  return {diff[0] / peak[0], diff[1] / peak[1], diff[2] / peak[2]};
}

TEST(QuarterCar, TimeIntegrationOfTheDirectModelAgreesWithTheFftAtFiveMetresPerSecond) {
  const auto e = quarter_car_fft_against_newmark(5.0);
  // "within 1 % of the peak", as for the fixed axle
  constexpr double kQuarterCarNewmarkTol = 0.01;
  EXPECT_LT(e[0], kQuarterCarNewmarkTol) << "road force";
  EXPECT_LT(e[1], kQuarterCarNewmarkTol) << "suspension force";
  EXPECT_LT(e[2], kQuarterCarNewmarkTol) << "axle displacement";
}

TEST(QuarterCar, EnvelopingTimeIntegrationThroughThePatchCellsAgreesWithTheFftAtTwoSpeeds) {
  // "within 1 % of the peak", as for point contact
  constexpr double kQuarterCarNewmarkTol = 0.01;
  for (const double v : {5.0, 15.0}) {
    const auto e = quarter_car_fft_against_newmark(v, true);
    EXPECT_LT(e[1], kQuarterCarNewmarkTol) << "suspension force, " << v << " m/s";
    EXPECT_LT(e[2], kQuarterCarNewmarkTol) << "axle displacement, " << v << " m/s";
    // The road force is the tread's: it carries the tread band's own vibration, which the cells
    // excite as the road moves through them, beyond the record's f_max of 1500 Hz at 15 m/s
    // (measured there: 8.5 % at f_max 1500 Hz, 2.3 % at 3000 Hz, 0.6 % at 6000 Hz, the band
    // limit's f^-2): the 5 m/s record covers it.
    if (v == 5.0) {
      EXPECT_LT(e[0], kQuarterCarNewmarkTol) << "road force, " << v << " m/s";
    }
  }
}

TEST(QuarterCar, EnvelopingWithAHugeSprungMassOnAStiffSpringGivesTheFixedAxlePatchForces) {
  const TireParams p = preset("bohm");
  DirectOptions d;
  d.grid = 120;
  d.damping = relative_damping(p);
  CleatSpec c;
  c.shape = CleatShape::half_cosine;
  c.height_m = 0.01;
  c.length_m = 0.1;
  const RoadProfile road = RoadProfile::cleat(c);
  CleatOptions o;
  o.speed_m_s = 10.0;
  const ContactPatch cp = contact_patch_from_load(p, o.Omega_rad_s(p), 3000.0);
  const CleatResponse fixed = cleat_patch_contact(p, road, o, d, cp);
  const QuarterCar car = axle_holding_car();
  o.max_samples = fixed.grid.samples;  // the body does not settle: the fixed axle's record
  const QuarterCarResponse qc = quarter_car_patch_contact(p, road, o, d, cp, car);
  ASSERT_TRUE(qc.finite && fixed.finite);
  // the fixed axle's zero bin: the patch's static stiffness (the patch functions at omega = 0)
  // times the mean road
  d.Omega_rad_s = fixed.Omega_rad_s;
  PatchWorkspace ws(std::make_shared<const DirectModel>(p, d, cp));
  const FixedAxleLimit e = fixed_axle_limit(fixed, qc, evaluate_patch(ws, 0.0).Fz.real());
  // as for point contact (HugeSprungMassOnAStiffSpringGivesTheFixedAxleForces): the body's
  // bounce at sqrt(k / m_b) ~ 0.35 rad/s stays below 1e-3 of the peak
  constexpr double kFixedAxleTol = 1e-3;
  EXPECT_LT(e.dz, kFixedAxleTol * e.peak_N);
  EXPECT_LT(e.dx, kFixedAxleTol * e.peak_N);
  constexpr double kAxleTol_m = 1e-5;
  EXPECT_LT(e.za_m, kAxleTol_m);
}

}  // namespace
}  // namespace ringtire

namespace ringtire {
namespace {

TEST(QuarterCarCli, CaseThreeWritesTheForcesAndDisplacementsOfAxleAndBody) {
  const std::string dir = test::temp_dir("cleat_qc");
  const std::string hist = dir + "/q.csv";
  const test::RunResult r = test::run_cli(
      "cleat --case 3 --sprung-mass 400 --suspension-stiffness 20000 --suspension-damping 1500 "
      "--shape half-cosine --height 0.01 --length 0.5 --speed 5 --format json --history " +
      hist);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  QuarterCar car;  // the same values as the command line
  CleatSpec c;
  c.shape = CleatShape::half_cosine;
  c.length_m = 0.5;
  CleatOptions o;
  o.speed_m_s = 5.0;
  const QuarterCarResponse ref =
      quarter_car_point_contact(preset("bohm"), RoadProfile::cleat(c), o, car);
  EXPECT_DOUBLE_EQ(j.at("Fz_suspension_max_N").get<double>(),
                   *std::max_element(ref.Fz_suspension_N.begin(), ref.Fz_suspension_N.end()));
  EXPECT_DOUBLE_EQ(j.at("z_body_max_m").get<double>(),
                   *std::max_element(ref.z_body_m.begin(), ref.z_body_m.end()));
  const test::CsvTable h = test::parse_csv([&] {
    std::ifstream in(hist);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }());
  EXPECT_EQ(h.rows.size(), ref.t_s.size());
  for (const char* col :
       {"Fz_road_N", "Fz_suspension_N", "Fx_N", "z_axle_m", "z_body_m", "valid"}) {
    h.col(col);
  }
}

TEST(QuarterCarCli, BadSuspensionNamesTheOptionValueAndRangeAndExitsTwo) {
  const test::RunResult a = test::run_cli("cleat --case 3 --sprung-mass -1 --history /dev/null");
  EXPECT_EQ(a.exit_code, 2);
  EXPECT_THAT(
      a.err,
      HasSubstr("--sprung-mass: sprung mass = -1 kg is out of range: allowed (0, 1e+06] kg"));
  const test::RunResult b = test::run_cli("cleat --case 4 --history /dev/null");
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_THAT(b.err, HasSubstr("--case = 4 is not a boundary condition"));
  const test::RunResult c =
      test::run_cli("cleat --case 3 --contact patch --iso-class C --psd /dev/null");
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_THAT(c.err, HasSubstr("--case 3 --psd takes --solver modal and --contact point only"));
}

TEST(QuarterCarCli, CaseThreeWithThePatchOnTheDirectSolverIsTheEnvelopingQuarterCarOfTheLibrary) {
  const std::string dir = test::temp_dir("cleat_qc_patch");
  const std::string hist = dir + "/q.csv";
  const CliBump b;
  const test::RunResult r =
      test::run_cli(std::string("cleat --case 3 --contact patch --solver direct ") + b.cli_args +
                    " --format json --history " + hist);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  DirectOptions d;
  d.grid = b.grid;
  d.damping = relative_damping(b.p);
  const QuarterCarResponse ref =
      quarter_car_patch_contact(b.p, b.road, b.o, d, b.patch, QuarterCar{});
  ASSERT_TRUE(ref.finite);
  EXPECT_DOUBLE_EQ(j.at("Fz_suspension_max_N").get<double>(),
                   *std::max_element(ref.Fz_suspension_N.begin(), ref.Fz_suspension_N.end()));
  EXPECT_DOUBLE_EQ(j.at("Fz_road_max_N").get<double>(),
                   *std::max_element(ref.Fz_road_N.begin(), ref.Fz_road_N.end()));
  const test::CsvTable h = test::parse_csv([&] {
    std::ifstream in(hist);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }());
  ASSERT_EQ(h.rows.size(), ref.t_s.size());
  const double peak = *std::max_element(ref.Fz_road_N.begin(), ref.Fz_road_N.end());
  constexpr double kCsvDigitsTol = 1e-11;  // the CSV's 12 significant digits
  for (std::size_t i = 0; i < ref.t_s.size(); i += 97) {
    EXPECT_NEAR(h.num(i, "Fz_road_N"), ref.Fz_road_N[i], kCsvDigitsTol * peak);
  }
}

}  // namespace
}  // namespace ringtire

namespace ringtire {
namespace {

/// Linear interpolation of a record at t [s] (0 outside it).
double at_time(const CleatResponse& r, const std::vector<double>& y, double t) {
  const double s = t / r.grid.dt_s;
  const auto i = static_cast<std::ptrdiff_t>(std::floor(s));
  if (i < 0 || i + 1 >= static_cast<std::ptrdiff_t>(y.size())) return 0.0;
  const double w = s - static_cast<double>(i);
  return (1.0 - w) * y[static_cast<std::size_t>(i)] + w * y[static_cast<std::size_t>(i + 1)];
}

TEST(CleatEnveloping, ReversedCleatOnTheStandingTireMirrorsTheLongitudinalForce) {
  const TireParams p = preset("bohm");
  // the patch of the standing tire is symmetric fore and aft (Omega = 0 in Ch. 5)
  const ContactPatch patch = contact_patch_from_load(p, 0.0, 3000.0);
  // an asymmetric bump: up over 50 mm, down over 150 mm, 5 mm high
  const RoadProfile road = RoadProfile::samples({0.0, 0.05, 0.2}, {0.0, 0.005, 0.0}, 0.0);
  const RoadProfile reversed = road.reversed();
  CleatOptions o;
  o.speed_m_s = 0.05;       // Omega = 0.18 rad/s: the standing tire's limit
  o.f_resonance_hz = 25.0;  // quasi-static: the ramps' spectrum ends near 3 Hz
  o.max_samples = 4096;
  const CleatResponse a = cleat_patch_contact(p, road, o, patch_direct(p), patch);
  const CleatResponse b = cleat_patch_contact(p, reversed, o, patch_direct(p), patch);
  ASSERT_TRUE(a.finite && b.finite);
  ASSERT_EQ(a.grid.t_arrival_s, b.grid.t_arrival_s);
  // the mirror image of t about the passage of the bump's middle under the contact point
  const double t_mid = a.grid.t_arrival_s + 0.5 * (road.end_m() - road.start_m()) / o.speed_m_s;
  double peak_x = 0.0, peak_z = 0.0, dx = 0.0, dz = 0.0;
  for (std::size_t i = 0; i < a.t_s.size(); ++i) {
    const double t = a.t_s[i];
    peak_x = std::max(peak_x, std::abs(a.Fx_N[i]));
    peak_z = std::max(peak_z, std::abs(a.Fz_N[i]));
    // the reversed road under the mirrored tire: F_x changes sign, F_z does not
    dx = std::max(dx, std::abs(a.Fx_N[i] + at_time(b, b.Fx_N, 2.0 * t_mid - t)));
    dz = std::max(dz, std::abs(a.Fz_N[i] - at_time(b, b.Fz_N, 2.0 * t_mid - t)));
  }
  ASSERT_GT(peak_x, 1e-3 * peak_z);  // the patch's F_x is there to be mirrored
  // the symmetry holds for the quasi-static response; damping lags the response by
  // 2 lambda f / f_1 ~ 2 x 0.05 x 1 / 80 ~ 1.3e-3 of the peak (odd under reversal; the ramps
  // take 1 s and 3 s), rotation at Omega = 0.18 rad/s and the linear interpolation of the
  // mirrored samples add less (measured: 6e-4 for F_x, 3e-4 for F_z)
  constexpr double kMirrorTol = 3e-3;
  EXPECT_LT(dx, kMirrorTol * peak_x);
  EXPECT_LT(dz, kMirrorTol * peak_z);
}

}  // namespace
}  // namespace ringtire

namespace ringtire {
namespace {

/// The enveloping FFT route (cleat_patch_contact) against Newmark on the same patch model, the
/// road moving through the patch cells: a 10 mm x 0.1 m half-cosine bump on the static patch of
/// 3000 N at a speed, grid 120. Returns the history and max |F_fft - F_newmark| / max |F_z fft|
/// for F_z and F_x.
struct PatchNewmarkRun {
  PatchNewmarkHistory h;
  double dz = 0.0, dx = 0.0, peak_N = 0.0;
};
PatchNewmarkRun patch_fft_against_newmark(double v) {
  const NewmarkCase nc(v);
  const TireParams& p = nc.p;
  DirectOptions d = nc.d;
  const RoadProfile& road = nc.road;
  const CleatOptions& o = nc.o;
  const ContactPatch patch = contact_patch_from_load(p, o.Omega_rad_s(p), 3000.0);
  const CleatResponse f = cleat_patch_contact(p, road, o, d, patch);
  EXPECT_TRUE(f.finite);
  d.Omega_rad_s = o.Omega_rad_s(p);
  const DirectModel model(p, d, patch);
  // Newmark's period error (omega dt)^2 / 12 at 8 steps per FFT sample: 1e-4 at 200 Hz
  constexpr int kSubSteps = 8;
  PatchNewmarkRun run;
  run.h = integrate_cleat_newmark_patch(model, road, v, f.grid.t_arrival_s, f.grid.dt_s / kSubSteps,
                                        kSubSteps * (static_cast<int>(f.t_s.size()) - 1));
  for (std::size_t i = 0; i < f.t_s.size(); ++i) {
    const std::size_t j = i * kSubSteps;
    run.peak_N = std::max(run.peak_N, std::abs(f.Fz_N[i]));
    run.dz = std::max(run.dz, std::abs(f.Fz_N[i] - run.h.forces.Fz_N[j]));
    run.dx = std::max(run.dx, std::abs(f.Fx_N[i] - run.h.forces.Fx_N[j]));
  }
  run.dz /= run.peak_N;
  run.dx /= run.peak_N;
  return run;
}

// "within 1 % of the peak force", as for point contact (kNewmarkTol)
constexpr double kPatchNewmarkTol = 0.01;

TEST(CleatNewmark, RoadMovingThroughThePatchCellsAgreesWithTheEnvelopingFftAtTwoSpeeds) {
  for (const double v : {5.0, 15.0}) {
    const PatchNewmarkRun r = patch_fft_against_newmark(v);
    EXPECT_GT(r.peak_N, 100.0) << v << " m/s";  // a 10 mm bump on a ~1e5 N/m patch
    EXPECT_LT(r.dz, kPatchNewmarkTol) << v << " m/s";
    EXPECT_LT(r.dx, kPatchNewmarkTol) << v << " m/s";
  }
}

TEST(CleatNewmark, WorkOfTheRoadIsTheDampedWorkPlusTheStoredEnergyAndAllIsDampedAtRest) {
  for (const double v : {5.0, 15.0}) {
    const PatchNewmarkHistory h = patch_fft_against_newmark(v).h;
    const NewmarkEnergy& e = h.energy;
    const double peak_work = *std::max_element(e.input_work_J.begin(), e.input_work_J.end());
    const double peak_stored = *std::max_element(e.stored_J.begin(), e.stored_J.end());
    ASSERT_GT(peak_stored, 0.0);
    double imbalance = 0.0, lowest_damped = 0.0;
    for (std::size_t i = 0; i < e.stored_J.size(); ++i) {
      imbalance =
          std::max(imbalance, std::abs(e.input_work_J[i] - e.dissipated_J[i] - e.stored_J[i]));
      lowest_damped = std::min(lowest_damped, e.dissipated_J[i]);
    }
    // Newmark's average acceleration conserves the discrete energy exactly (M, K_sym symmetric,
    // G skew): what is left is the rounding of the sparse solves over ~1e4 steps
    constexpr double kBalanceTol = 1e-9;
    EXPECT_LT(imbalance / peak_stored, kBalanceTol) << v << " m/s";
    // the damping takes energy out: its work from the start is never negative beyond rounding,
    // and the record ends at rest (the FFT record's settle tolerance 1e-4 of the peak response
    // leaves ~1e-8 of the peak energy), so the road's work has all gone into the damping
    EXPECT_GT(lowest_damped, -kBalanceTol * peak_stored) << v << " m/s";
    constexpr double kAtRestTol = 1e-3;
    EXPECT_LT(e.stored_J.back() / peak_stored, kAtRestTol) << v << " m/s";
    EXPECT_NEAR(e.input_work_J.back(), e.dissipated_J.back(), kAtRestTol * peak_stored)
        << v << " m/s";
    EXPECT_GT(e.dissipated_J.back() / peak_work, kAtRestTol) << v << " m/s";  // damped: lost
  }
}

}  // namespace
}  // namespace ringtire
