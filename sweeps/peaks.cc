#include "sweeps/peaks.h"

#include <cmath>

namespace ringtire::sweeps {

std::vector<Extremum> find_extrema(std::span<const double> w, std::span<const double> mag,
                                   bool find_max, std::size_t max_count) {
  std::vector<Extremum> out;
  const double sign = find_max ? 1.0 : -1.0;
  for (std::size_t i = 1; i + 1 < w.size() && out.size() < max_count; ++i) {
    const double a = mag[i - 1], b = mag[i], c = mag[i + 1];
    if (!(a > 0.0 && b > 0.0 && c > 0.0) || !std::isfinite(a + b + c)) continue;
    if (!(sign * (b - a) > 0.0 && sign * (b - c) >= 0.0)) continue;
    // Parabola through (x_k, y_k), y = log|H|, on a possibly non-uniform grid.
    const double x0 = w[i - 1], x1 = w[i], x2 = w[i + 1];
    const double y0 = std::log(a), y1 = std::log(b), y2 = std::log(c);
    const double d01 = (y1 - y0) / (x1 - x0);
    const double d12 = (y2 - y1) / (x2 - x1);
    const double curv = (d12 - d01) / (x2 - x0);  // = half the second derivative
    Extremum e{x1, b};
    if (curv != 0.0 && sign * curv < 0.0) {
      // y = y1 + d01 (x - x1) + curv (x - x0)(x - x1) ... vertex of the interpolating parabola
      const double slope_at_x1 = d01 + curv * (x1 - x0);
      const double dx = -slope_at_x1 / (2.0 * curv);
      if (std::abs(dx) <= 0.5 * (x2 - x0)) {
        e.omega_rad_s = x1 + dx;
        e.magnitude = std::exp(y1 + slope_at_x1 * dx + curv * dx * dx);
      }
    }
    out.push_back(e);
  }
  return out;
}

}  // namespace ringtire::sweeps
