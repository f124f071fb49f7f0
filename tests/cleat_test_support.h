#pragma once
// Helpers shared by the cleat tests.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <ringtire/cleat.h>
#include <ringtire/direct.h>
#include <ringtire/params.h>
#include <ringtire/road.h>

namespace ringtire {

/// The length over which F_z exceeds a fraction of its peak, times v [m].
inline double loaded_length(const CleatResponse& r, double v, double fraction) {
  double peak = 0.0;
  for (double f : r.Fz_N) peak = std::max(peak, f);
  double first = NAN, last = NAN;
  for (std::size_t i = 0; i < r.t_s.size(); ++i) {
    if (r.Fz_N[i] > fraction * peak) {
      if (std::isnan(first)) first = r.t_s[i];
      last = r.t_s[i];
    }
  }
  return (last - first) * v;
}

/// A sprung mass of 1e6 kg on a spring of 1e13 N/m: the quarter car that holds its axle (the
/// body bounces on the tire at 0.35 rad/s and does not settle).
inline QuarterCar axle_holding_car() {
  QuarterCar car;
  car.sprung_mass_kg = 1e6;
  car.stiffness_N_per_m = 1e13;
  return car;
}

/// The command-line case of the enveloping CLI tests: a 10 mm x 0.1 m half-cosine at 5 m/s,
/// --f-resonance 500 Hz, the 3000 N patch at that speed, grid 120; cli_args are the options of
/// `ringtire cleat` that give it (add --contact, --solver, --case, the outputs).
struct CliBump {
  TireParams p = preset("bohm");
  RoadProfile road = [] {
    CleatSpec c;
    c.shape = CleatShape::half_cosine;
    c.length_m = 0.1;
    return RoadProfile::cleat(c);
  }();
  CleatOptions o = [] {
    CleatOptions x;
    x.speed_m_s = 5.0;
    x.f_resonance_hz = 500.0;
    return x;
  }();
  ContactPatch patch = contact_patch_from_load(p, o.Omega_rad_s(p), 3000.0);
  int grid = 120;
  const char* cli_args =
      "--load 3000 --grid 120 --shape half-cosine --height 0.01 --length 0.1 --speed 5 "
      "--f-resonance 500";
};

/// The short-cleat case of the enveloping tests: a 5 x 20 mm trapezoid (5 mm ramps) at 0.5 m/s
/// (quasi-static: the passage of patch + cleat takes 0.3 s) on the standing tire's 3000 N patch,
/// f_max 400 Hz (the ramps pass in 10 ms), at most 4096 samples.
struct ShortCleat {
  TireParams p = preset("bohm");
  ContactPatch patch = contact_patch_from_load(p, 0.0, 3000.0);
  double patch_length_m = (p.R + p.tau) * (std::sin(patch.phi_r_rad) - std::sin(patch.phi_f_rad));
  CleatSpec cleat = [] {
    CleatSpec c;
    c.shape = CleatShape::trapezoidal;
    c.height_m = 0.005;
    c.length_m = 0.02;
    c.ramp_m = 0.005;
    return c;
  }();
  RoadProfile road = RoadProfile::cleat(cleat);
  CleatOptions o = [] {
    CleatOptions x;
    x.speed_m_s = 0.5;
    x.f_max_hz = 400.0;
    x.max_samples = 4096;
    return x;
  }();
};
inline ShortCleat short_cleat() { return {}; }

/// At 5 % of its peak (above the ringing of the band limit) the loaded length's ends are cut by
/// about a cell each: two cells of 9.5 mm [m].
inline constexpr double kShortCleatLengthTol_m = 0.02;

/// The enveloping property on the short cleat: the patch's peak below half the point contact's,
/// and the effective profile (nonzero while any cell is on the cleat) patch + cleat long.
inline void expect_enveloped(const ShortCleat& s, const CleatResponse& env,
                             const CleatResponse& point) {
  ASSERT_TRUE(env.finite && point.finite);
  EXPECT_LE(env.grid.settle_residual, s.o.settle_tolerance) << env.grid.samples << " samples";
  const double peak_env = *std::max_element(env.Fz_N.begin(), env.Fz_N.end());
  const double peak_point = *std::max_element(point.Fz_N.begin(), point.Fz_N.end());
  EXPECT_LT(peak_env, 0.5 * peak_point)
      << "enveloping " << peak_env << " N, point " << peak_point << " N";
  EXPECT_NEAR(loaded_length(env, s.o.speed_m_s, 0.05), s.patch_length_m + s.cleat.length_m,
              kShortCleatLengthTol_m);
}

}  // namespace ringtire
