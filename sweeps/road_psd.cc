// The PSD route of a random road over a range of speeds (sweeps/include/ringtire/sweep/road_psd.h).
#include <ringtire/sweep/road_psd.h>

#include <exception>

#include <omp.h>

namespace ringtire::sweeps {

std::vector<SpeedPsd> road_force_psd_over_speeds(const TireParams& p, const CleatOptions& options,
                                                 const IsoRoadSpec& road,
                                                 std::span<const double> speeds_m_s,
                                                 int points_per_decade, int threads) {
  road.validate();
  return road_force_psd_over_speeds(p, options, road, RoadPsd::iso8608(road.road_class), speeds_m_s,
                                    points_per_decade, threads);
}

std::vector<SpeedPsd> road_force_psd_over_speeds(const TireParams& p, const CleatOptions& options,
                                                 const IsoRoadSpec& road, const RoadPsd& road_psd,
                                                 std::span<const double> speeds_m_s,
                                                 int points_per_decade, int threads) {
  // every input checked before the parallel loop: an exception does not leave an OpenMP region
  road.validate_band();
  std::vector<CleatOptions> per_speed(speeds_m_s.size(), options);
  for (std::size_t i = 0; i < speeds_m_s.size(); ++i) {
    per_speed[i].speed_m_s = speeds_m_s[i];
    per_speed[i].validate(p);
  }
  std::vector<SpeedPsd> out(speeds_m_s.size());
  std::exception_ptr failure;
  const int team = threads > 0 ? threads : omp_get_max_threads();
  // dynamic, 1: every speed costs about the same (one FrfModel, a few hundred frequencies), and
  // one at a time keeps the threads busy on a shared machine; each slot is written by the thread
  // that computes it alone, so the result does not depend on the schedule or the thread count
#pragma omp parallel for schedule(dynamic, 1) num_threads(team)
  for (std::size_t i = 0; i < per_speed.size(); ++i) {
    try {
      out[i].speed_m_s = per_speed[i].speed_m_s;
      out[i].Omega_rad_s = per_speed[i].Omega_rad_s(p);
      out[i].psd = random_road_force_psd(p, per_speed[i], road, road_psd, points_per_decade);
    } catch (...) {
#pragma omp critical(road_psd_failure)
      if (!failure) failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
  return out;
}

}  // namespace ringtire::sweeps
