#include "reports/frf_data.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ringtire::report {

namespace {
std::vector<double> extrema(const std::vector<double>& x, const std::vector<double>& y, bool max) {
  std::vector<double> out;
  for (std::size_t i = 1; i + 1 < y.size(); ++i) {
    const double a = y[i - 1], b = y[i], c = y[i + 1];
    if (!(a > 0 && b > 0 && c > 0)) continue;
    const bool hit = max ? (b > a && b >= c) : (b < a && b <= c);
    if (!hit) continue;
    const double la = std::log(a), lb = std::log(b), lc = std::log(c);
    const double den = la - 2 * lb + lc;
    double t = den != 0 ? 0.5 * (la - lc) / den : 0.0;
    t = std::max(-0.5, std::min(0.5, t));
    // the grid is logarithmic: interpolate in log x
    const double lx = std::log(x[i]);
    const double step = t >= 0 ? std::log(x[i + 1]) - lx : lx - std::log(x[i - 1]);
    out.push_back(std::exp(lx + t * step));
  }
  return out;
}
}  // namespace

std::vector<double> local_maxima(const std::vector<double>& x, const std::vector<double>& y) {
  return extrema(x, y, true);
}
std::vector<double> local_minima(const std::vector<double>& x, const std::vector<double>& y) {
  return extrema(x, y, false);
}

std::vector<double> prominent_maxima(const std::vector<double>& x, const std::vector<double>& y,
                                     double factor) {
  std::vector<double> out;
  for (std::size_t i = 1; i + 1 < y.size(); ++i) {
    if (!(y[i] > y[i - 1] && y[i] >= y[i + 1])) continue;
    // the valleys on either side: walk down to the next local minimum
    std::size_t lo = i, hi = i;
    while (lo > 0 && y[lo - 1] <= y[lo]) --lo;
    while (hi + 1 < y.size() && y[hi + 1] <= y[hi]) ++hi;
    if (!(y[i] >= factor * std::max(y[lo], y[hi]))) continue;
    const std::vector<double> xs = {x[i - 1], x[i], x[i + 1]};
    const std::vector<double> ys = {y[i - 1], y[i], y[i + 1]};
    const auto refined = extrema(xs, ys, true);
    out.push_back(refined.empty() ? x[i] : refined.front());
  }
  return out;
}

double worst_match(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0.0;
  for (double v : a) {
    double best = std::numeric_limits<double>::infinity();
    for (double u : b) best = std::min(best, std::abs(u - v) / v);
    worst = std::max(worst, best);
  }
  return worst;
}

}  // namespace ringtire::report
