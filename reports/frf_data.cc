#include "reports/frf_data.h"

#include <cmath>
#include <limits>
#include <numbers>

#include "reports/sweep_spec.h"
#include "solver/transfer.h"

namespace ringtire::report {

DataTable frf_magnitudes(const TireParams& p, double Omega_rad_s,
                         const std::vector<std::string>& functions, double omega_lo_rad_s,
                         double omega_hi_rad_s, int points, bool with_det) {
  FrfOptions opt;  // in-extensible ring, thesis damping, N = 100 with the tail correction
  opt.Omega_rad_s = Omega_rad_s;
  std::vector<std::string> names = functions;
  const auto fns = resolve_functions(names, opt);
  const FrfModel model(p, opt);
  FrfWorkspace ws(model);
  DataTable t;
  t.columns = {"omega_rad_s", "f_hz"};
  for (const auto& f : functions) t.columns.push_back(f + "_abs");
  if (with_det) {
    t.columns.push_back("det_abs");
  }
  TransferMatrix full;
  std::vector<cdouble> out(fns.size());
  for (double w : logspace(omega_lo_rad_s, omega_hi_rad_s, points)) {
    std::vector<double> row = {w, w / (2.0 * std::numbers::pi)};
    const bool ok = evaluate_named(model, ws, w, fns, Quantity::receptance, out);
    for (std::size_t i = 0; i < functions.size(); ++i) {
      row.push_back(ok ? std::abs(out[i]) : std::numeric_limits<double>::quiet_NaN());
    }
    if (with_det) {
      evaluate_transfer(model, ws, w, full);
      const Matrix5c& H = full.T;  // DOFs (v, w, theta_r, x, z)
      // H11 H22 - H12 H21, whose zeros are the Case I/III resonances (Section 7.5)
      const cdouble det = H(0, 0) * H(1, 1) - H(0, 1) * H(1, 0);
      const double nan = std::numeric_limits<double>::quiet_NaN();
      row.push_back(ok && full.finite ? std::abs(det) : nan);
    }
    t.add_row(std::move(row));
  }
  return t;
}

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
