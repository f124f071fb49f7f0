#pragma once
// The PSD route of a random road over a range of speeds (docs/cleat.md, "Random roads"): at each
// speed v the wheel turns at Omega = v / R_eff, so the Case II functions H_beta(omega) change
// with v, and
//   S_F(f) = |H_beta(2 pi f)|^2 G_d(f / v) / v
// on the road band v n_min .. v n_max (random_road_force_psd of <ringtire/cleat.h>). The speeds
// are independent: one thread per speed, each with its own FrfModel and workspace.

#include <span>
#include <vector>

#include <ringtire/cleat.h>
#include <ringtire/params.h>
#include <ringtire/road.h>

namespace ringtire::sweeps {

/// The PSD route at one speed of the range.
struct SpeedPsd {
  double speed_m_s = 0.0;    ///< v [m/s]
  double Omega_rad_s = 0.0;  ///< the wheel's speed v / R_eff [rad/s]
  RoadForcePsd psd;          ///< S_F, the road's G_z and their RMS at v
};

/// random_road_force_psd at each speed of speeds_m_s (options.speed_m_s is replaced by each),
/// on up to `threads` threads (0: OpenMP's default). Every speed is validated before any is
/// computed (InputError naming the speed, its value, unit and range); the results are the same
/// bits for any number of threads.
std::vector<SpeedPsd> road_force_psd_over_speeds(const TireParams& p, const CleatOptions& options,
                                                 const IsoRoadSpec& road,
                                                 std::span<const double> speeds_m_s,
                                                 int points_per_decade, int threads = 0);
/// The same for any road PSD (a user table): the band of `road`, its class not used.
std::vector<SpeedPsd> road_force_psd_over_speeds(const TireParams& p, const CleatOptions& options,
                                                 const IsoRoadSpec& road, const RoadPsd& road_psd,
                                                 std::span<const double> speeds_m_s,
                                                 int points_per_decade, int threads = 0);

}  // namespace ringtire::sweeps
