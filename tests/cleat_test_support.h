#pragma once
// Helpers shared by the cleat tests.
#include <cmath>
#include <vector>

#include <ringtire/cleat.h>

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

}  // namespace ringtire
