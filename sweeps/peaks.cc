#include "sweeps/peaks.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ringtire::sweeps {

std::vector<Extremum> find_extrema(std::span<const double> w, std::span<const double> mag,
                                   bool find_max, std::size_t max_count) {
  std::vector<Extremum> out;
  const double sign = find_max ? 1.0 : -1.0;
  for (const std::size_t i : extremum_indices(mag, find_max, max_count)) {
    const double a = mag[i - 1], b = mag[i], c = mag[i + 1];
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

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The frequency between a (level not crossed) and b (crossed) where |H| = level, by bisection.
double crossing(const MagnitudeFn& f, double a, double b, double level, bool below) {
  for (int it = 0; it < 200 && std::abs(b - a) > 1e-14 * std::abs(a); ++it) {
    const double m = 0.5 * (a + b);
    const double v = f(m);
    if (!std::isfinite(v)) return kNaN;
    ((below ? v <= level : v >= level) ? b : a) = m;
  }
  return 0.5 * (a + b);
}

/// Walks the grid from the extremum outwards (step -1 or +1) to the first sample past the
/// half-power level and refines the crossing there; NaN where |H| turns back first (a
/// neighbouring extremum) or the grid ends.
double half_power_side(const MagnitudeFn& f, std::span<const double> w, std::span<const double> mag,
                       std::size_t i, int step, const RefinedExtremum& e, double level,
                       bool find_max) {
  const double sign = find_max ? 1.0 : -1.0;
  double prev_w = e.omega_rad_s;
  double prev_m = e.magnitude;
  for (std::size_t k = i;; k += step) {
    if ((w[k] - e.omega_rad_s) * step > 0.0) {  // the samples beyond the refined extremum
      const double m = mag[k];
      if (!std::isfinite(m)) return kNaN;
      if (sign * (m - level) <= 0.0) return crossing(f, prev_w, w[k], level, find_max);
      if (sign * (m - prev_m) > 0.0) return kNaN;  // |H| turns back before the level
      prev_w = w[k];
      prev_m = m;
    }
    if ((step < 0 && k == 0) || (step > 0 && k + 1 >= w.size())) return kNaN;
  }
}

}  // namespace

std::vector<std::size_t> extremum_indices(std::span<const double> mag, bool find_max,
                                          std::size_t max_count) {
  std::vector<std::size_t> out;
  const double sign = find_max ? 1.0 : -1.0;
  for (std::size_t i = 1; i + 1 < mag.size() && out.size() < max_count; ++i) {
    const double a = mag[i - 1], b = mag[i], c = mag[i + 1];
    if (!(a > 0.0 && b > 0.0 && c > 0.0) || !std::isfinite(a + b + c)) continue;
    if (!(sign * (b - a) > 0.0 && sign * (b - c) >= 0.0)) continue;
    out.push_back(i);
  }
  return out;
}

RefinedExtremum refine_extremum(const MagnitudeFn& f, std::span<const double> w,
                                std::span<const double> mag, std::size_t i, bool find_max) {
  const double sign = find_max ? 1.0 : -1.0;
  // Golden-section search of sign * log|H| on [w_(i-1), w_(i+1)], which brackets the extremum.
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = w[i - 1], b = w[i + 1];
  auto g = [&](double x) {
    const double v = f(x);
    return std::isfinite(v) && v > 0.0 ? sign * std::log(v)
                                       : -std::numeric_limits<double>::infinity();
  };
  double x1 = b - r * (b - a), x2 = a + r * (b - a);
  double g1 = g(x1), g2 = g(x2);
  while (b - a > kExtremumRelTol * std::abs(w[i])) {
    if (g1 >= g2) {
      b = x2;
      x2 = x1;
      g2 = g1;
      x1 = b - r * (b - a);
      g1 = g(x1);
    } else {
      a = x1;
      x1 = x2;
      g1 = g2;
      x2 = a + r * (b - a);
      g2 = g(x2);
    }
  }
  RefinedExtremum e;
  e.omega_rad_s = 0.5 * (a + b);
  e.magnitude = f(e.omega_rad_s);
  // a grid sample at least as extreme (a plateau of rounding) keeps the grid value
  if (sign * (mag[i] - e.magnitude) > 0.0) {
    e.omega_rad_s = w[i];
    e.magnitude = mag[i];
  }
  const double level = find_max ? e.magnitude / std::sqrt(2.0) : e.magnitude * std::sqrt(2.0);
  e.lower_rad_s = half_power_side(f, w, mag, i, -1, e, level, find_max);
  e.upper_rad_s = half_power_side(f, w, mag, i, +1, e, level, find_max);
  // the half-power bandwidth: zeta = (w_upper - w_lower) / (2 w)
  e.damping_ratio = (e.upper_rad_s - e.lower_rad_s) / (2.0 * e.omega_rad_s);
  return e;
}

namespace {

struct Panel {
  double a, b, fa, fm, fb, s;
};
double simpson(double a, double b, double fa, double fm, double fb) {
  return (b - a) / 6.0 * (fa + 4.0 * fm + fb);
}
/// Adaptive Simpson with Richardson's correction, to the absolute tolerance tol.
double adapt(const std::function<double(double)>& h, const Panel& p, double tol, int depth,
             bool& ok) {
  const double m = 0.5 * (p.a + p.b);
  const double lm = 0.5 * (p.a + m), rm = 0.5 * (m + p.b);
  const double flm = h(lm), frm = h(rm);
  if (!std::isfinite(flm) || !std::isfinite(frm)) {
    ok = false;
    return kNaN;
  }
  const double left = simpson(p.a, m, p.fa, flm, p.fm);
  const double right = simpson(m, p.b, p.fm, frm, p.fb);
  const double diff = left + right - p.s;
  if (depth <= 0 || std::abs(diff) <= 15.0 * tol) return left + right + diff / 15.0;
  return adapt(h, {p.a, m, p.fa, flm, p.fm, left}, 0.5 * tol, depth - 1, ok) +
         adapt(h, {m, p.b, p.fm, frm, p.fb, right}, 0.5 * tol, depth - 1, ok);
}

}  // namespace

double band_rms(const MagnitudeFn& f, double w1, double w2, double rel_tol, int panels) {
  const auto h = [&](double x) {
    const double v = f(x);
    return v * v;
  };
  // a first pass on the panels sets the scale of the tolerance
  std::vector<Panel> ps;
  double total = 0.0;
  for (int k = 0; k < panels; ++k) {
    const double a = w1 + (w2 - w1) * k / panels, b = w1 + (w2 - w1) * (k + 1) / panels;
    Panel p{a, b, h(a), h(0.5 * (a + b)), h(b), 0.0};
    if (!std::isfinite(p.fa + p.fm + p.fb)) return kNaN;
    p.s = simpson(p.a, p.b, p.fa, p.fm, p.fb);
    total += p.s;
    ps.push_back(p);
  }
  bool ok = true;
  double integral = 0.0;
  const double tol = rel_tol * std::abs(total) / panels;
  for (const Panel& p : ps) integral += adapt(h, p, tol, 40, ok);
  if (!ok || !std::isfinite(integral)) return kNaN;
  return std::sqrt(integral / (w2 - w1));  // RMS over the band
}

}  // namespace ringtire::sweeps
