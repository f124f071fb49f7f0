#include "reports/checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ringtire/table.h>

namespace ringtire::report::checks {

std::vector<double> abs_column(const DataTable& t, const std::string& name) {
  auto v = t.column(name);
  for (auto& x : v) x = std::abs(x);
  return v;
}

bool non_decreasing(const std::vector<double>& v, double rel_tol) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (!(v[i] >= v[i - 1] - rel_tol * m)) return false;
  }
  return true;
}

double relative_rise(const std::vector<double>& v) { return (v.back() - v.front()) / v.back(); }

double loglog_slope(const std::vector<double>& x, const std::vector<double>& y, std::size_t i,
                    std::size_t j) {
  return (std::log(y[j]) - std::log(y[i])) / (std::log(x[j]) - std::log(x[i]));
}

std::size_t argmin(const std::vector<double>& v) {
  return static_cast<std::size_t>(std::min_element(v.begin(), v.end()) - v.begin());
}

int periodic_sign_changes(const std::vector<double>& v, double zero_tol) {
  std::vector<int> s;
  std::size_t n = v.size();
  if (n > 1 && std::abs(v.front() - v.back()) <= zero_tol) --n;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::abs(v[i]) > zero_tol) s.push_back(v[i] > 0 ? 1 : -1);
  }
  int changes = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != s[(i + 1) % s.size()]) ++changes;
  }
  return changes;
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

double relative_spread(const std::vector<double>& v) {
  double mean = 0.0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double d = 0.0;
  for (double x : v) d = std::max(d, std::abs(x - mean));
  const double m = max_abs(v);
  return m > 0 ? d / m : 0.0;
}

std::string num(double v) { return output::number_text(v, 4); }

}  // namespace ringtire::report::checks
