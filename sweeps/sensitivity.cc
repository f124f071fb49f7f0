#include <ringtire/sweep/sensitivity.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <Eigen/Dense>

#include <ringtire/sweep/sequences.h>

namespace ringtire::sweeps {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// The bootstrap's stream of stream_hash().
constexpr std::uint64_t kBootstrapStream = 0xb0075;
/// The DGSM bootstrap's stream (independent of the Sobol' one).
constexpr std::uint64_t kDgsmBootstrapStream = 0xd65a;

/// nu_i and the bound of the points `rows` (with repetition for a bootstrap resample).
void estimate_dgsm(std::span<const double> gradient, std::span<const double> y,
                   std::span<const double> range, const std::vector<std::size_t>& rows,
                   std::vector<double>& nu, std::vector<double>& bound, double& variance) {
  const std::size_t k = range.size();
  const double n = static_cast<double>(rows.size());
  double mean = 0.0;
  for (std::size_t r : rows) mean += y[r];
  mean /= n;
  double v = 0.0;
  for (std::size_t r : rows) v += (y[r] - mean) * (y[r] - mean);
  variance = v / (n - 1.0);
  nu.assign(k, 0.0);
  for (std::size_t r : rows) {
    for (std::size_t i = 0; i < k; ++i) nu[i] += gradient[r * k + i] * gradient[r * k + i];
  }
  bound.assign(k, kNaN);
  for (std::size_t i = 0; i < k; ++i) {
    nu[i] /= n;  // Sobol' & Kucherenko (2009): nu_i = E[(df/dx_i)^2]
    if (variance > 0.0) {
      // Sobol' & Kucherenko (2009), Lamboni et al. (2013): D_i^tot <= (b_i - a_i)^2 nu_i / pi^2
      bound[i] = range[i] * range[i] * nu[i] / (std::numbers::pi * std::numbers::pi * variance);
    }
  }
}

/// The indices of the rows `rows` of the blocks (with repetition for a bootstrap resample).
void estimate(std::span<const double> y, std::size_t N, std::size_t k,
              const std::vector<std::size_t>& rows, std::vector<double>& S1,
              std::vector<double>& ST, double& variance) {
  const std::size_t n = rows.size();
  // V: the variance of the 2n responses of A and B (Saltelli et al. 2010, Sec. 4).
  double mean = 0.0;
  for (std::size_t r : rows) mean += y[r] + y[N + r];
  mean /= static_cast<double>(2 * n);
  double v = 0.0;
  for (std::size_t r : rows) {
    v += (y[r] - mean) * (y[r] - mean) + (y[N + r] - mean) * (y[N + r] - mean);
  }
  variance = v / static_cast<double>(2 * n);
  S1.assign(k, kNaN);
  ST.assign(k, kNaN);
  if (!(variance > 0.0)) return;
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t ab = (2 + i) * N;
    double s1 = 0.0, st = 0.0;
    for (std::size_t r : rows) {
      const double fa = y[r], fb = y[N + r], fab = y[ab + r];
      // Saltelli et al. (2010) Table 2 (b), f_B centred on the mean f0: the same expectation
      // (E[f_AB - f_A] = 0), but without the variance f0^2 var(f_AB - f_A) that an offset of
      // the response (a frequency of 500 rad/s varying by 10) adds (Sobol' 2001).
      s1 += (fb - mean) * (fab - fa);
      st += (fa - fab) * (fa - fab);  // Jansen (1999), Saltelli et al. (2010) Table 2 (f)
    }
    S1[i] = s1 / static_cast<double>(n) / variance;
    ST[i] = st / (2.0 * static_cast<double>(n)) / variance;
  }
}

}  // namespace

double percentile(std::vector<double>& values, double q) {
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  const double h = q * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (h - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

MorrisIndices morris_indices(std::span<const double> unit_x, std::span<const double> y,
                             std::size_t k, std::size_t trajectories) {
  if (k == 0 || unit_x.size() != trajectories * (k + 1) * k || y.size() != trajectories * (k + 1)) {
    throw std::invalid_argument("morris_indices: " + std::to_string(y.size()) + " responses and " +
                                std::to_string(unit_x.size()) + " coordinates are not " +
                                std::to_string(trajectories) + " trajectories of " +
                                std::to_string(k + 1) + " points");
  }
  std::vector<std::vector<double>> ee(k);
  for (std::size_t t = 0; t < trajectories; ++t) {
    for (std::size_t j = 1; j <= k; ++j) {
      const std::size_t p = t * (k + 1) + j;
      std::size_t moved = k;
      int count = 0;
      for (std::size_t i = 0; i < k; ++i) {
        if (unit_x[p * k + i] != unit_x[(p - 1) * k + i]) {
          moved = i;
          ++count;
        }
      }
      if (count != 1) {
        throw std::invalid_argument("morris_indices: step " + std::to_string(j) +
                                    " of trajectory " + std::to_string(t) + " moves " +
                                    std::to_string(count) + " factors, not one");
      }
      const double du = unit_x[p * k + moved] - unit_x[(p - 1) * k + moved];
      const double effect = (y[p] - y[p - 1]) / du;  // Morris (1991) Eq. (1)
      if (std::isfinite(effect)) ee[moved].push_back(effect);
    }
  }
  MorrisIndices out;
  for (std::size_t i = 0; i < k; ++i) {
    const auto& e = ee[i];
    const double n = static_cast<double>(e.size());
    double mu = 0.0, mu_star = 0.0;
    for (double v : e) {
      mu += v;
      mu_star += std::abs(v);  // Campolongo et al. (2007) Eq. (2)
    }
    mu = e.empty() ? kNaN : mu / n;
    mu_star = e.empty() ? kNaN : mu_star / n;
    double ss = 0.0;
    for (double v : e) ss += (v - mu) * (v - mu);
    out.mu.push_back(mu);
    out.mu_star.push_back(mu_star);
    out.sigma.push_back(e.size() < 2 ? kNaN : std::sqrt(ss / (n - 1.0)));
    out.effects.push_back(e.size());
  }
  return out;
}

SobolIndices sobol_indices(std::span<const double> y, std::size_t k,
                           const BootstrapOptions& bootstrap) {
  if (k == 0 || y.size() % (k + 2) != 0 || y.size() < 2 * (k + 2)) {
    throw std::invalid_argument("sobol_indices: " + std::to_string(y.size()) +
                                " responses are not N (k + 2) with k = " + std::to_string(k) +
                                " and N >= 2");
  }
  if (!(bootstrap.confidence > 0.0 && bootstrap.confidence < 1.0)) {
    throw std::invalid_argument("sobol_indices: confidence = " +
                                std::to_string(bootstrap.confidence) + " is not in (0, 1)");
  }
  const std::size_t N = y.size() / (k + 2);
  std::vector<std::size_t> rows;
  for (std::size_t r = 0; r < N; ++r) {
    bool finite = true;
    for (std::size_t b = 0; b < k + 2; ++b) finite = finite && std::isfinite(y[b * N + r]);
    if (finite) rows.push_back(r);
  }
  SobolIndices out;
  out.rows = rows.size();
  out.S1_low.assign(k, kNaN);
  out.S1_high.assign(k, kNaN);
  out.ST_low.assign(k, kNaN);
  out.ST_high.assign(k, kNaN);
  if (rows.size() < 2) {
    out.S1.assign(k, kNaN);
    out.ST.assign(k, kNaN);
    out.variance = kNaN;
    return out;
  }
  estimate(y, N, k, rows, out.S1, out.ST, out.variance);
  if (bootstrap.resamples == 0) return out;
  // B resamples of the rows with replacement, drawn from the seed's stream (the same on every
  // platform); the interval is the percentiles (1 -+ confidence) / 2 of the B estimates.
  const std::size_t n = rows.size();
  std::vector<std::vector<double>> s1(k), st(k);
  std::vector<std::size_t> resample(n);
  std::vector<double> b_s1, b_st;
  double b_var = 0.0;
  for (std::size_t b = 0; b < bootstrap.resamples; ++b) {
    for (std::size_t j = 0; j < n; ++j) {
      const std::uint64_t h = stream_hash(bootstrap.seed, kBootstrapStream, b * n + j);
      resample[j] = rows[static_cast<std::size_t>(((h >> 32) * n) >> 32)];
    }
    estimate(y, N, k, resample, b_s1, b_st, b_var);
    for (std::size_t i = 0; i < k; ++i) {
      if (std::isfinite(b_s1[i])) s1[i].push_back(b_s1[i]);
      if (std::isfinite(b_st[i])) st[i].push_back(b_st[i]);
    }
  }
  const double lo = (1.0 - bootstrap.confidence) / 2.0, hi = (1.0 + bootstrap.confidence) / 2.0;
  for (std::size_t i = 0; i < k; ++i) {
    out.S1_low[i] = percentile(s1[i], lo);
    out.S1_high[i] = percentile(s1[i], hi);
    out.ST_low[i] = percentile(st[i], lo);
    out.ST_high[i] = percentile(st[i], hi);
  }
  return out;
}

DgsmIndices dgsm_indices(std::span<const double> gradient, std::span<const double> y,
                         std::span<const double> range, const BootstrapOptions& bootstrap) {
  const std::size_t k = range.size();
  if (k == 0 || gradient.size() != y.size() * k) {
    throw std::invalid_argument("dgsm_indices: " + std::to_string(gradient.size()) +
                                " derivatives are not " + std::to_string(y.size()) + " points x " +
                                std::to_string(k) + " factors");
  }
  if (!(bootstrap.confidence > 0.0 && bootstrap.confidence < 1.0)) {
    throw std::invalid_argument(
        "dgsm_indices: confidence = " + std::to_string(bootstrap.confidence) + " is not in (0, 1)");
  }
  for (std::size_t i = 0; i < k; ++i) {
    if (!(range[i] > 0.0) || !std::isfinite(range[i])) {
      throw std::invalid_argument("dgsm_indices: the range of factor " + std::to_string(i + 1) +
                                  " = " + std::to_string(range[i]) + " is not positive");
    }
  }
  std::vector<std::size_t> rows;
  for (std::size_t p = 0; p < y.size(); ++p) {
    bool finite = std::isfinite(y[p]);
    for (std::size_t i = 0; i < k; ++i) finite = finite && std::isfinite(gradient[p * k + i]);
    if (finite) rows.push_back(p);
  }
  DgsmIndices out;
  out.points = rows.size();
  out.nu_low.assign(k, kNaN);
  out.nu_high.assign(k, kNaN);
  out.bound_low.assign(k, kNaN);
  out.bound_high.assign(k, kNaN);
  if (rows.size() < 2) {
    out.nu.assign(k, kNaN);
    out.bound.assign(k, kNaN);
    out.variance = kNaN;
    return out;
  }
  estimate_dgsm(gradient, y, range, rows, out.nu, out.bound, out.variance);
  if (bootstrap.resamples == 0) return out;
  // B resamples of the points with replacement, as for the Sobol' indices.
  const std::size_t n = rows.size();
  std::vector<std::vector<double>> nu(k), bound(k);
  std::vector<std::size_t> resample(n);
  std::vector<double> b_nu, b_bound;
  double b_var = 0.0;
  for (std::size_t b = 0; b < bootstrap.resamples; ++b) {
    for (std::size_t j = 0; j < n; ++j) {
      const std::uint64_t h = stream_hash(bootstrap.seed, kDgsmBootstrapStream, b * n + j);
      resample[j] = rows[static_cast<std::size_t>(((h >> 32) * n) >> 32)];
    }
    estimate_dgsm(gradient, y, range, resample, b_nu, b_bound, b_var);
    for (std::size_t i = 0; i < k; ++i) {
      nu[i].push_back(b_nu[i]);
      if (std::isfinite(b_bound[i])) bound[i].push_back(b_bound[i]);
    }
  }
  const double lo = (1.0 - bootstrap.confidence) / 2.0, hi = (1.0 + bootstrap.confidence) / 2.0;
  for (std::size_t i = 0; i < k; ++i) {
    out.nu_low[i] = percentile(nu[i], lo);
    out.nu_high[i] = percentile(nu[i], hi);
    out.bound_low[i] = percentile(bound[i], lo);
    out.bound_high[i] = percentile(bound[i], hi);
  }
  return out;
}

ResponseSurface fit_response_surface(std::span<const double> unit_x, std::span<const double> y,
                                     std::size_t k, int order) {
  if (order != 1 && order != 2) {
    throw std::invalid_argument("fit_response_surface: order = " + std::to_string(order) +
                                " is not 1 (linear) or 2 (quadratic)");
  }
  if (k == 0 || unit_x.size() != y.size() * k) {
    throw std::invalid_argument("fit_response_surface: " + std::to_string(unit_x.size()) +
                                " coordinates are not " + std::to_string(y.size()) + " x " +
                                std::to_string(k));
  }
  ResponseSurface out;
  out.order = order;
  // The names built with append (GCC 12 warns falsely, -Wrestrict, on "x" + std::string).
  auto factor = [](std::size_t i) {
    std::string name = "x";
    name.append(std::to_string(i + 1));
    return name;
  };
  out.terms.push_back("1");
  for (std::size_t i = 0; i < k; ++i) out.terms.push_back(factor(i));
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  if (order == 2) {
    for (std::size_t i = 0; i < k; ++i) {
      for (std::size_t j = i; j < k; ++j) {
        pairs.emplace_back(i, j);
        std::string term = factor(i);
        if (i == j) {
          term.append("^2");
        } else {
          term.append("*");
          term.append(factor(j));
        }
        out.terms.push_back(term);
      }
    }
  }
  std::vector<std::size_t> finite;
  for (std::size_t p = 0; p < y.size(); ++p) {
    if (std::isfinite(y[p])) finite.push_back(p);
  }
  const std::size_t n = finite.size(), m = out.terms.size();
  if (n < m) {
    throw std::invalid_argument("fit_response_surface: " + std::to_string(n) +
                                " finite points are fewer than the " + std::to_string(m) +
                                " terms of the order-" + std::to_string(order) + " surface");
  }
  Eigen::MatrixXd X(n, m);
  Eigen::VectorXd Y(n);
  for (std::size_t r = 0; r < n; ++r) {
    const std::size_t p = finite[r];
    const double* u = &unit_x[p * k];
    X(r, 0) = 1.0;
    for (std::size_t i = 0; i < k; ++i) X(r, 1 + i) = u[i];
    for (std::size_t q = 0; q < pairs.size(); ++q)
      X(r, 1 + k + q) = u[pairs[q].first] * u[pairs[q].second];
    Y(r) = y[p];
  }
  const Eigen::VectorXd beta = X.colPivHouseholderQr().solve(Y);
  out.coefficients.assign(beta.data(), beta.data() + m);
  // R^2 = 1 - SS_res / SS_tot; adjusted: 1 - (1 - R^2) (n - 1) / (n - m).
  const double mean = Y.mean();
  const double ss_tot = (Y.array() - mean).square().sum();
  const double ss_res = (Y - X * beta).squaredNorm();
  out.r2 = ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : kNaN;
  out.r2_adjusted = n > m && ss_tot > 0.0 ? 1.0 - (1.0 - out.r2) * static_cast<double>(n - 1) /
                                                      static_cast<double>(n - m)
                                          : kNaN;
  out.points = n;
  return out;
}

}  // namespace ringtire::sweeps
