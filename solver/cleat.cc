// The cleat test by the FFT of the Case II functions (solver/include/ringtire/cleat.h).
#include <ringtire/cleat.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <functional>
#include <memory>
#include <span>
#include <numbers>

#include <unsupported/Eigen/FFT>

#include <ringtire/contact.h>
#include <ringtire/frf_functions.h>
#include "solver/number_text.h"

namespace ringtire {
namespace {

constexpr double kPi = std::numbers::pi;
/// The omega = 0 bin is evaluated at this fraction of the resolution: the free system's rigid-body
/// modes make omega = 0 itself a singular point of the synthesis, and the Case II functions are
/// flat there (their change over 1e-6 df is below 1e-12 relative).
constexpr double kZeroBinFraction = 1e-6;
/// The largest effective rolling radius accepted [m].
constexpr double kMaxRollingRadius_m = 5.0;
constexpr double kMaxSpeed_m_s = 100.0;

std::string num(double v) { return number_text(v, 6); }

void check(const char* field, double v, const char* unit, double lo, double hi, bool lo_open) {
  const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi;
  if (!ok) {
    throw InputError(std::string(field) + " = " + num(v) + " " + unit +
                     " is out of range: allowed " + (lo_open ? "(" : "[") + num(lo) + ", " +
                     num(hi) + "] " + unit);
  }
}

int next_power_of_two(double n) {
  int p = 1;
  while (p < n && p < kMaxCleatSamples) p *= 2;
  return p;
}

double max_abs(const std::vector<double>& v, std::size_t from, std::size_t to) {
  double m = 0.0;
  for (std::size_t i = from; i < to; ++i) m = std::max(m, std::abs(v[i]));
  return m;
}

}  // namespace

void CleatOptions::validate(const TireParams& p) const {
  check("speed", speed_m_s, "m/s", 0.0, kMaxSpeed_m_s, true);
  if (rolling_radius_m != 0.0) {
    check("rolling radius", rolling_radius_m, "m", 0.0, kMaxRollingRadius_m, true);
  }
  if (f_max_hz != 0.0) check("f_max", f_max_hz, "Hz", 0.0, kMaxCleatFrequency_Hz, true);
  check("resonance frequency", f_resonance_hz, "Hz", 0.0, kMaxCleatFrequency_Hz, true);
  check("road harmonics", road_harmonics, "-", 1.0, 100.0, false);
  check("settle tolerance", settle_tolerance, "-", 0.0, 0.1, true);
  check("settle time", settle_s, "s", 0.0, 100.0, true);
  check("max samples", max_samples, "-", 1024, kMaxCleatSamples, false);
  check_Omega(Omega_rad_s(p));
  FrfOptions f = frf;
  f.Omega_rad_s = Omega_rad_s(p);
  f.validate();
}

double CleatOptions::Omega_rad_s(const TireParams& p) const {
  return speed_m_s / (rolling_radius_m > 0.0 ? rolling_radius_m : p.R);  // v = Omega R_eff
}

double case2_static_stiffness_N_per_m(const TireParams& p, double Omega_rad_s, int n_max) {
  FrfOptions o;
  o.Omega_rad_s = Omega_rad_s;
  o.modes = 8;
  const FrfModel model(p, o);
  // Eq. (6.13f) at omega = 0, axle fixed: W / P_w = (1 / pi R) sum_{n >= 1} n^2 / k'_n
  double compliance = 0.0;
  for (int n = n_max; n >= 1; --n) {  // smallest terms first
    compliance += static_cast<double>(n) * n / model.modal(n).k;
  }
  compliance /= kPi * p.R;
  return 1.0 / compliance;
}

namespace {

/// The Case II functions (H_beta1, H_beta2, H_beta3) at each frequency: out[3 k + i].
using CaseTwoSource =
    std::function<bool(std::span<const double> omega_rad_s, std::vector<cdouble>& out)>;

/// ahead_m, behind_m: how far the contact reaches ahead of and behind the contact point [m] (the
/// patch's edges; 0 for point contact): the record leads and trails by that much more.
CleatResponse respond(const RoadProfile& road, const CleatOptions& options, double Omega_rad_s,
                      const CaseTwoSource& source, double ahead_m = 0.0, double behind_m = 0.0) {
  CleatResponse r;
  const double v = options.speed_m_s;
  r.Omega_rad_s = Omega_rad_s;
  const double f_max =
      options.f_max_hz > 0.0
          ? options.f_max_hz
          : std::min(kMaxCleatFrequency_Hz,
                     std::max(options.f_resonance_hz,
                              options.road_harmonics * v / road.shortest_feature_m()));
  const double dt = 0.5 / f_max;
  const double t_arrival = kLeadSamples * dt + ahead_m / v;
  const double t_passed = t_arrival + (road.end_m() - road.start_m() + behind_m) / v;
  int n = next_power_of_two((t_passed + options.settle_s) / dt);
  Eigen::FFT<double> fft;
  for (int doublings = 0;; ++doublings) {
    const int half = n / 2;
    const double T = n * dt;
    const double df = 1.0 / T;
    // road under the contact point: the mean over each sample's interval v dt
    r.t_s.assign(n, 0.0);
    r.road_m.assign(n, 0.0);
    for (int i = 0; i < n; ++i) {
      const double t = i * dt;
      const double x = road.start_m() + v * (t - t_arrival);
      r.t_s[i] = t;
      r.road_m[i] = road.mean_height_m(x - 0.5 * v * dt, x + 0.5 * v * dt);
    }
    std::vector<std::complex<double>> Zk;  // the road's spectrum; W = -z (W outward, down, at G)
    fft.fwd(Zk, r.road_m);
    std::vector<double> omega(half + 1);
    for (int k = 0; k <= half; ++k) omega[k] = 2.0 * kPi * df * (k == 0 ? kZeroBinFraction : k);
    std::vector<cdouble> H((half + 1) * 3);
    r.finite = source(omega, H);
    std::vector<std::complex<double>> Fz(n), Fx(n), dO(n);
    for (int k = 0; k <= half; ++k) {
      const cdouble s(0.0, omega[k]);
      // the forces on the axle are minus the reactions of Eqs. (7.17)/(7.18): -H W = H z
      Fz[k] = H[k * 3 + 0] * Zk[k];       // Eq. (7.17)
      Fx[k] = H[k * 3 + 1] * Zk[k];       // Eq. (7.18)
      dO[k] = -s * H[k * 3 + 2] * Zk[k];  // Eq. (7.19), Theta_r = H_beta3 W, times j omega
      if (k == half) {                    // the Nyquist bin of a real signal is real
        Fz[k] = Fz[k].real();
        Fx[k] = Fx[k].real();
        dO[k] = dO[k].real();
      }
    }
    for (int k = 1; k < half; ++k) {
      Fz[n - k] = std::conj(Fz[k]);
      Fx[n - k] = std::conj(Fx[k]);
      dO[n - k] = std::conj(dO[k]);
    }
    fft.inv(r.Fz_N, Fz);
    fft.inv(r.Fx_N, Fx);
    fft.inv(r.dOmega_rad_s, dO);

    // the record must end at rest: the last tenth of each signal against its peak; F_x against
    // at least 1e-9 of the F_z peak (at Omega = 0 it is rounding only)
    const std::size_t tail = static_cast<std::size_t>(n) - static_cast<std::size_t>(n) / 10;
    const double peak_z = max_abs(r.Fz_N, 0, n);
    const double peak_x = std::max(max_abs(r.Fx_N, 0, n), 1e-9 * peak_z);
    const double peak_o = max_abs(r.dOmega_rad_s, 0, n);
    double residual = 0.0;
    if (peak_z > 0.0) residual = std::max(residual, max_abs(r.Fz_N, tail, n) / peak_z);
    if (peak_x > 0.0) residual = std::max(residual, max_abs(r.Fx_N, tail, n) / peak_x);
    if (peak_o > 0.0) residual = std::max(residual, max_abs(r.dOmega_rad_s, tail, n) / peak_o);
    r.grid = {n, dt, T, f_max, df, t_arrival, t_passed, residual, doublings};
    if (!r.finite || residual <= options.settle_tolerance || n >= options.max_samples) {
      r.f_hz.resize(half + 1);
      r.road_spectrum_m_s.resize(half + 1);
      r.Fz_spectrum_N_s.resize(half + 1);
      r.Fx_spectrum_N_s.resize(half + 1);
      for (int k = 0; k <= half; ++k) {
        r.f_hz[k] = k * df;
        r.road_spectrum_m_s[k] = std::abs(Zk[k]) * dt;
        r.Fz_spectrum_N_s[k] = std::abs(Fz[k]) * dt;
        r.Fx_spectrum_N_s[k] = std::abs(Fx[k]) * dt;
      }
      return r;
    }
    n *= 2;
  }
}

}  // namespace

CleatResponse cleat_point_contact(const TireParams& p, const RoadProfile& road,
                                  const CleatOptions& options) {
  options.validate(p);
  FrfOptions fo = options.frf;
  fo.Omega_rad_s = options.Omega_rad_s(p);
  const FrfModel model(p, fo);
  FrfBlockWorkspace ws(model);
  const std::array<const FunctionInfo*, 3> fns = {find_function("Hb1"), find_function("Hb2"),
                                                  find_function("Hb3")};
  return respond(road, options, fo.Omega_rad_s,
                 [&](std::span<const double> omega, std::vector<cdouble>& out) {
                   return evaluate_named_block(model, ws, omega, fns, Quantity::receptance, out);
                 });
}

CleatResponse cleat_point_contact_direct(const TireParams& p, const RoadProfile& road,
                                         const CleatOptions& options, DirectOptions direct) {
  options.validate(p);
  direct.Omega_rad_s = options.Omega_rad_s(p);
  auto model = std::make_shared<const DirectModel>(p, direct);
  DirectWorkspace ws(model);
  DirectSelection sel;
  sel.free = false;
  sel.contact = false;
  return respond(road, options, direct.Omega_rad_s,
                 [&](std::span<const double> omega, std::vector<cdouble>& out) {
                   bool ok = true;
                   for (std::size_t k = 0; k < omega.size(); ++k) {
                     const DirectPoint pt = evaluate_point_contact(ws, omega[k], sel);
                     ok = ok && pt.case2_status.ok();
                     out[3 * k + 0] = pt.Hb1;  // Eq. (7.17), the direct solver's reaction
                     out[3 * k + 1] = pt.Hb2;
                     out[3 * k + 2] = pt.Hb3;
                   }
                   return ok;
                 });
}

CleatResponse cleat_patch_contact(const TireParams& p, const RoadProfile& road,
                                  const CleatOptions& options, DirectOptions direct,
                                  const ContactPatch& patch) {
  options.validate(p);
  direct.Omega_rad_s = options.Omega_rad_s(p);
  auto model = std::make_shared<const DirectModel>(p, direct, patch);
  PatchWorkspace ws(model);
  const DirectDofs& d = model->dofs();
  // the patch cells: the nodes that carry a share of the road load, and their positions ahead
  struct Cell {
    int node;
    double delay_s;  ///< x_i / v [s]
  };
  std::vector<Cell> cells;
  for (int i = 0; i < d.M; ++i) {
    const auto w = static_cast<std::size_t>(d.w(i));
    const auto vv = static_cast<std::size_t>(d.v(i));
    if (model->road_load[w] == 0.0 && model->road_load[vv] == 0.0) continue;
    double psi = i * model->h_rad();  // from the patch centre (node 0), positive to the rear
    if (psi > kPi) psi -= 2.0 * kPi;
    const double x_ahead = -(p.R + p.tau) * std::sin(psi);
    cells.push_back({i, x_ahead / options.speed_m_s});
  }
  const std::size_t n = static_cast<std::size_t>(d.size());
  std::vector<cdouble> load(n);
  double ahead = 0.0, behind = 0.0;
  for (const Cell& c : cells) {
    ahead = std::max(ahead, c.delay_s * options.speed_m_s);
    behind = std::max(behind, -c.delay_s * options.speed_m_s);
  }
  return respond(
      road, options, direct.Omega_rad_s,
      [&](std::span<const double> omega, std::vector<cdouble>& out) {
        bool ok = true;
        for (std::size_t k = 0; k < omega.size(); ++k) {
          const DirectStatus st = ws.fixed_axle().factorize(omega[k]);
          ok = ok && st.ok();
          cdouble fz = 0.0, fx = 0.0, th = 0.0;
          for (const Cell& c : cells) {
            std::fill(load.begin(), load.end(), cdouble{0.0});
            const auto w = static_cast<std::size_t>(d.w(c.node));
            const auto vv = static_cast<std::size_t>(d.v(c.node));
            load[w] = model->road_load[w];
            load[vv] = model->road_load[vv];
            ws.fixed_axle().solve(load, {cdouble{0.0}, cdouble{0.0}}, ws.u, ws.reactions);
            // F = sum_i H_i e^{j omega x_i / v} Z: cell i sees the road x_i / v earlier
            const cdouble shift = std::exp(cdouble(0.0, omega[k] * c.delay_s));
            fz += ws.reactions[1] * shift;
            fx += ws.reactions[0] * shift;
            th += ws.u[static_cast<std::size_t>(d.theta())] * shift;
          }
          out[3 * k + 0] = fz;
          out[3 * k + 1] = fx;
          out[3 * k + 2] = th;
        }
        return ok;
      },
      ahead, behind);
}

RoadForcePsd random_road_force_psd(const TireParams& p, const CleatOptions& options,
                                   const IsoRoadSpec& road, int points_per_decade) {
  options.validate(p);
  road.validate();
  check("points per decade", points_per_decade, "-", 10, 10000, false);
  const double v = options.speed_m_s;
  FrfOptions fo = options.frf;
  fo.Omega_rad_s = options.Omega_rad_s(p);
  const FrfModel model(p, fo);
  FrfBlockWorkspace ws(model);
  const std::array<const FunctionInfo*, 3> fns = {find_function("Hb1"), find_function("Hb2"),
                                                  find_function("Hb3")};
  const double f_lo = v * road.n_min_cycles_per_m, f_hi = v * road.n_max_cycles_per_m;
  const int n =
      std::max(2, static_cast<int>(std::ceil(points_per_decade * std::log10(f_hi / f_lo))) + 1);
  RoadForcePsd r;
  r.f_hz.resize(n);
  std::vector<double> omega(n);
  for (int k = 0; k < n; ++k) {
    r.f_hz[k] = f_lo * std::pow(f_hi / f_lo, static_cast<double>(k) / (n - 1));
    omega[k] = 2.0 * kPi * r.f_hz[k];
  }
  std::vector<cdouble> H(3 * static_cast<std::size_t>(n));
  r.finite = evaluate_named_block(model, ws, omega, fns, Quantity::receptance, H);
  r.road_m2_per_hz.resize(n);
  r.Fz_N2_per_hz.resize(n);
  r.Fx_N2_per_hz.resize(n);
  for (int k = 0; k < n; ++k) {
    const double gz = iso8608_psd_m3(road.road_class, r.f_hz[k] / v) / v;  // G_d(f/v) / v
    r.road_m2_per_hz[k] = gz;
    r.Fz_N2_per_hz[k] = std::norm(H[3 * k + 0]) * gz;  // S_F = |H|^2 G_z
    r.Fx_N2_per_hz[k] = std::norm(H[3 * k + 1]) * gz;
  }
  double mz = 0.0, mf = 0.0, mx = 0.0;
  for (int k = 1; k < n; ++k) {
    const double df = r.f_hz[k] - r.f_hz[k - 1];
    mz += 0.5 * df * (r.road_m2_per_hz[k] + r.road_m2_per_hz[k - 1]);
    mf += 0.5 * df * (r.Fz_N2_per_hz[k] + r.Fz_N2_per_hz[k - 1]);
    mx += 0.5 * df * (r.Fx_N2_per_hz[k] + r.Fx_N2_per_hz[k - 1]);
  }
  r.road_rms_m = std::sqrt(mz);
  r.Fz_rms_N = std::sqrt(mf);
  r.Fx_rms_N = std::sqrt(mx);
  return r;
}

std::vector<BandRms> third_octave_rms(const RoadForcePsd& psd) {
  std::vector<BandRms> bands;
  if (psd.f_hz.size() < 2) return bands;
  auto band_of = [](double f) {
    return static_cast<int>(std::lround(3.0 * std::log2(f / 1000.0)));
  };
  const int k0 = band_of(psd.f_hz.front()), k1 = band_of(psd.f_hz.back());
  for (int k = k0; k <= k1; ++k) {
    BandRms b;
    b.f_center_hz = 1000.0 * std::pow(2.0, k / 3.0);
    b.f_lo_hz = b.f_center_hz * std::pow(2.0, -1.0 / 6.0);
    b.f_hi_hz = b.f_center_hz * std::pow(2.0, 1.0 / 6.0);
    bands.push_back(b);
  }
  for (std::size_t i = 1; i < psd.f_hz.size(); ++i) {
    const double df = psd.f_hz[i] - psd.f_hz[i - 1];
    const double mid = std::sqrt(psd.f_hz[i] * psd.f_hz[i - 1]);
    BandRms& b = bands[static_cast<std::size_t>(band_of(mid) - k0)];
    b.road_rms_m += 0.5 * df * (psd.road_m2_per_hz[i] + psd.road_m2_per_hz[i - 1]);
    b.Fz_rms_N += 0.5 * df * (psd.Fz_N2_per_hz[i] + psd.Fz_N2_per_hz[i - 1]);
    b.Fx_rms_N += 0.5 * df * (psd.Fx_N2_per_hz[i] + psd.Fx_N2_per_hz[i - 1]);
  }
  for (BandRms& b : bands) {  // mean squares to RMS
    b.road_rms_m = std::sqrt(b.road_rms_m);
    b.Fz_rms_N = std::sqrt(b.Fz_rms_N);
    b.Fx_rms_N = std::sqrt(b.Fx_rms_N);
  }
  return bands;
}

CleatValidity cleat_validity(const CleatResponse& r, double static_load_N,
                             double static_deflection_m) {
  check("static load", static_load_N, "N", 0.0, kMaxContactLoad_N, true);
  check("static deflection", static_deflection_m, "m", 0.0, 1.0, true);
  CleatValidity v;
  v.static_load_N = static_load_N;
  v.static_deflection_m = static_deflection_m;
  const std::size_t n = r.Fz_N.size();
  v.valid.assign(n, 1);
  v.min_total_load_N = static_load_N;
  CleatValidity::Interval run;
  bool in_run = false;
  for (std::size_t i = 0; i < n; ++i) {
    const double total = static_load_N + r.Fz_N[i];  // the wheel load about the static contact
    v.min_total_load_N = std::min(v.min_total_load_N, total);
    v.max_abs_road_m = std::max(v.max_abs_road_m, std::abs(r.road_m[i]));
    const bool lifts = total < 0.0;
    const bool deep = std::abs(r.road_m[i]) > static_deflection_m;
    if (lifts || deep) {
      v.valid[i] = 0;
      if (!in_run) run = {r.t_s[i], r.t_s[i], false, false};
      in_run = true;
      run.t2_s = r.t_s[i];
      run.contact_loss = run.contact_loss || lifts;
      run.above_deflection = run.above_deflection || deep;
    } else if (in_run) {
      v.intervals.push_back(run);
      in_run = false;
    }
  }
  if (in_run) v.intervals.push_back(run);
  return v;
}

}  // namespace ringtire
