// The cleat test by the FFT of the Case II functions (solver/include/ringtire/cleat.h).
#include <ringtire/cleat.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <functional>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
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
/// The lowest frequency of the modal enveloping routes (cleat_patch_contact_modal,
/// quarter_car_patch_contact_modal), as a fraction of omega_r = sqrt((kw + kv + EI / R^4) / rhoA)
/// [-] (ModalPatch).
constexpr double kModalZeroFraction = 1e-4;
/// The most cells the modal enveloping routes take: their dense system of 2 x cells unknowns is
/// factorized per frequency, (2 x 500)^3 / 3 ~ 3e8 complex operations.
constexpr std::size_t kMaxModalPatchCells = 500;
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
  if (max_samples < 1024 || max_samples > kMaxCleatSamples) {
    throw InputError("max samples = " + std::to_string(max_samples) +
                     " is out of range: allowed [1024, " + std::to_string(kMaxCleatSamples) +
                     "] samples");
  }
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

/// The transfer functions of the output channels per unit road height z at each frequency:
/// out[channels k + c] for channel c at omega_k.
using ChannelSource =
    std::function<bool(std::span<const double> omega_rad_s, std::vector<cdouble>& out)>;

/// The record of several channels by the FFT (docs/cleat.md, "Record").
struct ChannelRecord {
  CleatGrid grid;
  std::vector<double> t_s, road_m;
  std::vector<std::vector<double>> y;  ///< y[c][i]: channel c at t_i
  std::vector<double> f_hz, road_spectrum_m_s;
  std::vector<std::vector<double>> spectra;  ///< |FFT| dt of each channel
  bool finite = true;
};

/// ahead_m, behind_m: how far the contact reaches ahead of and behind the contact point [m] (the
/// patch's edges; 0 for point contact): the record leads and trails by that much more.
/// floor_of_first[c]: the settle check measures channel c against at least 1e-9 of channel 0's
/// peak (a channel that vanishes by symmetry, F_x at Omega = 0, is rounding only).
ChannelRecord record_channels(const RoadProfile& road, const CleatOptions& options, int channels,
                              const std::vector<bool>& floor_of_first, const ChannelSource& source,
                              double ahead_m, double behind_m) {
  ChannelRecord r;
  const double v = options.speed_m_s;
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
  const auto nc = static_cast<std::size_t>(channels);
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
    std::vector<cdouble> H((half + 1) * nc);
    r.finite = source(omega, H);
    std::vector<std::vector<std::complex<double>>> Y(nc, std::vector<std::complex<double>>(n));
    r.y.assign(nc, {});
    for (std::size_t c = 0; c < nc; ++c) {
      for (int k = 0; k <= half; ++k) {
        Y[c][k] = H[k * nc + c] * Zk[k];
        if (k == half) Y[c][k] = Y[c][k].real();  // the Nyquist bin of a real signal is real
      }
      for (int k = 1; k < half; ++k) Y[c][n - k] = std::conj(Y[c][k]);
      fft.inv(r.y[c], Y[c]);
    }
    // the record must end at rest: the last tenth of each signal against its peak
    const std::size_t tail = static_cast<std::size_t>(n) - static_cast<std::size_t>(n) / 10;
    const double peak0 = max_abs(r.y[0], 0, n);
    double residual = 0.0;
    for (std::size_t c = 0; c < nc; ++c) {
      double peak = max_abs(r.y[c], 0, n);
      if (c < floor_of_first.size() && floor_of_first[c]) peak = std::max(peak, 1e-9 * peak0);
      if (peak > 0.0) residual = std::max(residual, max_abs(r.y[c], tail, n) / peak);
    }
    r.grid = {n, dt, T, f_max, df, t_arrival, t_passed, residual, doublings};
    if (!r.finite || residual <= options.settle_tolerance || n >= options.max_samples) {
      r.f_hz.resize(half + 1);
      r.road_spectrum_m_s.resize(half + 1);
      r.spectra.assign(nc, std::vector<double>(half + 1));
      for (int k = 0; k <= half; ++k) {
        r.f_hz[k] = k * df;
        r.road_spectrum_m_s[k] = std::abs(Zk[k]) * dt;
        for (std::size_t c = 0; c < nc; ++c) r.spectra[c][k] = std::abs(Y[c][k]) * dt;
      }
      return r;
    }
    n *= 2;
  }
}

/// The Case II functions (H_beta1, H_beta2, H_beta3) at each frequency: out[3 k + i].
using CaseTwoSource =
    std::function<bool(std::span<const double> omega_rad_s, std::vector<cdouble>& out)>;

CleatResponse respond(const RoadProfile& road, const CleatOptions& options, double Omega_rad_s,
                      const CaseTwoSource& source, double ahead_m = 0.0, double behind_m = 0.0) {
  // the channels per unit road height z: the forces on the axle are minus the reactions of
  // Eqs. (7.17)/(7.18), -H W = H z; Eq. (7.19), Theta_r = H_beta3 W, times j omega
  const ChannelSource channels = [&](std::span<const double> omega, std::vector<cdouble>& out) {
    const bool ok = source(omega, out);
    for (std::size_t k = 0; k < omega.size(); ++k) out[3 * k + 2] *= -cdouble(0.0, omega[k]);
    return ok;
  };
  ChannelRecord c =
      record_channels(road, options, 3, {false, true, false}, channels, ahead_m, behind_m);
  CleatResponse r;
  r.Omega_rad_s = Omega_rad_s;
  r.grid = c.grid;
  r.t_s = std::move(c.t_s);
  r.road_m = std::move(c.road_m);
  r.Fz_N = std::move(c.y[0]);
  r.Fx_N = std::move(c.y[1]);
  r.dOmega_rad_s = std::move(c.y[2]);
  r.f_hz = std::move(c.f_hz);
  r.road_spectrum_m_s = std::move(c.road_spectrum_m_s);
  r.Fz_spectrum_N_s = std::move(c.spectra[0]);
  r.Fx_spectrum_N_s = std::move(c.spectra[1]);
  r.finite = c.finite;
  return r;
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

std::vector<PatchCell> patch_cells(const DirectModel& model) {
  std::vector<PatchCell> cells;
  if (model.road_load.empty()) return cells;
  const DirectDofs& d = model.dofs();
  const TireParams& p = model.params();
  for (int i = 0; i < d.M; ++i) {
    const auto w = static_cast<std::size_t>(d.w(i));
    const auto vv = static_cast<std::size_t>(d.v(i));
    if (model.road_load[w] == 0.0 && model.road_load[vv] == 0.0) continue;
    double psi = i * model.h_rad();  // from the patch centre (node 0), positive to the rear
    if (psi > kPi) psi -= 2.0 * kPi;
    cells.push_back({i, psi, -(p.R + p.tau) * std::sin(psi)});
  }
  return cells;
}

CleatResponse cleat_patch_contact(const TireParams& p, const RoadProfile& road,
                                  const CleatOptions& options, DirectOptions direct,
                                  const ContactPatch& patch) {
  options.validate(p);
  direct.Omega_rad_s = options.Omega_rad_s(p);
  auto model = std::make_shared<const DirectModel>(p, direct, patch);
  PatchWorkspace ws(model);
  const DirectDofs& d = model->dofs();
  // the patch cells and their delays x_i / v [s]
  struct Cell {
    int node;
    double delay_s;
  };
  std::vector<Cell> cells;
  for (const PatchCell& c : patch_cells(*model)) {
    cells.push_back({c.node, c.x_ahead_m / options.speed_m_s});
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
          // F = sum_i H_i e^{j omega x_i / v} Z: cell i sees the road x_i / v earlier; by
          // linearity one solve with the delayed loads of all cells
          for (const Cell& c : cells) {
            const auto w = static_cast<std::size_t>(d.w(c.node));
            const auto vv = static_cast<std::size_t>(d.v(c.node));
            const cdouble shift = std::exp(cdouble(0.0, omega[k] * c.delay_s));
            load[w] = model->road_load[w] * shift;
            load[vv] = model->road_load[vv] * shift;
          }
          ws.fixed_axle().solve(load, {cdouble{0.0}, cdouble{0.0}}, ws.u, ws.reactions);
          const cdouble fz = ws.reactions[1], fx = ws.reactions[0];
          const cdouble th = ws.u[static_cast<std::size_t>(d.theta())];
          out[3 * k + 0] = fz;
          out[3 * k + 1] = fx;
          out[3 * k + 2] = th;
        }
        return ok;
      },
      ahead, behind);
}

namespace {

/// The modal enveloping system of cleat_patch_contact_modal and quarter_car_patch_contact_modal:
/// the cells of the patch on the ring of the free system's T(phi, phi0) (Eq. 6.10), the axle held
/// at x = 0 and either held at z = 0 (the fixed axle) or on the suspension's impedance D_s
/// (F_z = -D_s Z), the wheel free to turn (T = 0). Per frequency, with the wheel forces
/// f = (f_x, f_z) = -S sum_j T_wr(phi_j) p_j,
///   S = T_ww^-1 (fixed axle),  S = [T_xx, T_xz; D_s T_zx, D_s T_zz + 1]^-1 diag(1, D_s),
/// the ring's receptance between the cells R_ij = T_rr(phi_i, phi_j) - T_rw(phi_i) S T_wr(phi_j)
/// and the tread forces p of the road under the cells (I + K_c R) p = sum_i g_i e^{j omega x_i/v}.
class ModalPatch {
 public:
  /// The responses per unit road displacement W (down) under the contact point.
  struct Point {
    cdouble fx, fz;   ///< the wheel forces: the link's reaction, the axle's (or suspension's) [N/m]
    cdouble theta;    ///< the wheel's rotation [rad/m]
    cdouble z;        ///< the axle's vertical displacement [m/m]
    cdouble road_up;  ///< the road's force on the tire, up: -sum_i d_i . p_i [N/m]
    double omega_rad_s;  ///< the frequency evaluated: omega, or the floor below it [rad/s]
  };
  /// D_s at omega, or nullptr for the fixed axle.
  using Suspension = std::function<cdouble(double omega)>;

  ModalPatch(const TireParams& p, const FrfOptions& fo, const ContactPatch& patch, int grid,
             double speed_m_s)
      : omega_floor_(kModalZeroFraction *
                     std::sqrt((p.kw + p.kv + p.EI / (p.R * p.R * p.R * p.R)) / p.rhoA)) {
    patch.validate();
    const std::vector<PatchShare> shares = patch_shares(patch, grid, p.R);
    // ContactPatch::validate keeps 0 inside the patch, so point 0 always has a share
    if (shares.empty()) throw std::logic_error("ModalPatch: the patch covers no grid point");
    if (shares.size() > kMaxModalPatchCells) {
      throw InputError("grid", "option 'grid' (number of grid points M) = " + std::to_string(grid) +
                                   " puts " + std::to_string(shares.size()) +
                                   " cells on the patch: the modal route takes at most " +
                                   std::to_string(kMaxModalPatchCells) +
                                   " (a dense system per frequency); give a smaller grid or the "
                                   "direct solver");
    }
    const double h = 2.0 * kPi / grid;
    int k_min = 0, k_max = 0;
    for (const PatchShare& s : shares) {
      const int k = static_cast<int>(std::lround(s.psi_rad / h));
      const double kv = patch.tangential_tied ? patch.kt * s.length_m : 0.0;
      const double kw = patch.k2 * s.length_m;
      const double x = -(p.R + p.tau) * std::sin(s.psi_rad);
      cells_.push_back({k, kv, kw, -std::sin(s.psi_rad), std::cos(s.psi_rad), x / speed_m_s});
      k_min = std::min(k_min, k);
      k_max = std::max(k_max, k);
      ahead_m = std::max(ahead_m, x);
      behind_m = std::max(behind_m, -x);
    }
    span_ = k_max - k_min;
    // one n-series per cell offset k_i - k_j (the ring block) and per cell (the wheel rows and
    // columns at phi = phi0 = phi_i)
    const auto model_at = [&](double phi, double phi0) {
      FrfOptions o = fo;
      o.phi_rad = phi;
      o.phi0_rad = phi0;
      return FrfModel(p, o);
    };
    offset_models_.reserve(static_cast<std::size_t>(2 * span_ + 1));
    for (int d = -span_; d <= span_; ++d) {
      offset_models_.push_back(model_at(kContactPointRad + d * h, kContactPointRad));
    }
    cell_models_.reserve(cells_.size());
    for (const Cell& c : cells_) {
      cell_models_.push_back(model_at(kContactPointRad + c.k * h, kContactPointRad + c.k * h));
    }
    for (int r = 1; r <= 5; ++r) {
      for (int col = 1; col <= 5; ++col) {
        const std::string name{'T', static_cast<char>('0' + r), static_cast<char>('0' + col)};
        all_fns_.push_back(find_function(name));
        if (r <= 2 && col <= 2) ring_fns_.push_back(find_function(name));
      }
    }
    offset_ws_.reserve(offset_models_.size());
    cell_ws_.reserve(cell_models_.size());
    for (const FrfModel& m : offset_models_) offset_ws_.emplace_back(m);
    for (const FrfModel& m : cell_models_) cell_ws_.emplace_back(m);
    offset_T_.assign(offset_models_.size(), std::vector<cdouble>(kChunk * ring_fns_.size()));
    cell_T_.assign(cell_models_.size(), std::vector<cdouble>(kChunk * all_fns_.size()));
    const auto n = static_cast<Eigen::Index>(cells_.size());
    A_.resize(2 * n, 2 * n);
    Twr_.resize(2, 2 * n);
    Ttr_.resize(1, 2 * n);
    g_.resize(2 * n);
  }

  double ahead_m = 0.0, behind_m = 0.0;  ///< the patch's reach ahead of and behind G [m]

  /// The responses at every omega (out resized); false when a value is not finite.
  bool evaluate(std::span<const double> omega, const Suspension& suspension,
                std::vector<Point>& out) {
    out.resize(omega.size());
    bool ok = true;
    // the T elements by the batched kernel, kChunk frequencies at a time
    for (std::size_t q0 = 0; q0 < omega.size(); q0 += kChunk) {
      const std::size_t nq = std::min(kChunk, omega.size() - q0);
      w_chunk_.resize(nq);
      for (std::size_t q = 0; q < nq; ++q) w_chunk_[q] = std::max(omega[q0 + q], omega_floor_);
      for (std::size_t m = 0; m < offset_models_.size(); ++m) {
        ok = evaluate_named_block(offset_models_[m], offset_ws_[m], w_chunk_, ring_fns_,
                                  Quantity::receptance, offset_T_[m]) &&
             ok;
      }
      for (std::size_t m = 0; m < cell_models_.size(); ++m) {
        ok = evaluate_named_block(cell_models_[m], cell_ws_[m], w_chunk_, all_fns_,
                                  Quantity::receptance, cell_T_[m]) &&
             ok;
      }
      for (std::size_t q = 0; q < nq; ++q) {
        out[q0 + q] = solve(q, w_chunk_[q], suspension);
        const Point& pt = out[q0 + q];
        for (const cdouble v : {pt.fx, pt.fz, pt.theta, pt.z, pt.road_up}) {
          ok = ok && std::isfinite(v.real()) && std::isfinite(v.imag());
        }
      }
    }
    return ok;
  }

 private:
  static constexpr std::size_t kChunk = 256;  ///< frequencies per batched evaluation
  struct Cell {
    int k;           // offset from the patch centre in grid steps (psi = k h)
    double kv, kw;   // tread stiffness of the cell: kt L (0 when free), k2 L [N/m]
    double dv, dw;   // the road's direction at the cell, (-sin psi, cos psi)
    double delay_s;  // x_i / v
  };

  /// Element (r, c) (0-based) of the cell model i's T at chunk frequency q.
  [[nodiscard]] cdouble Tc(std::size_t i, std::size_t q, int r, int c) const {
    return cell_T_[i][q * all_fns_.size() + static_cast<std::size_t>(5 * r + c)];
  }

  Point solve(std::size_t q, double w, const Suspension& suspension) {
    const auto n = static_cast<Eigen::Index>(cells_.size());
    Eigen::Matrix2cd Tww;
    Tww << Tc(0, q, 3, 3), Tc(0, q, 3, 4), Tc(0, q, 4, 3), Tc(0, q, 4, 4);  // not cell-dependent
    Eigen::Matrix2cd S;
    if (!suspension) {
      S = Tww.inverse();  // x = z = 0
    } else {
      const cdouble D = suspension(w);  // x = 0, f_z = -D_s z
      Eigen::Matrix2cd Mw;
      Mw << Tww(0, 0), Tww(0, 1), D * Tww(1, 0), D * Tww(1, 1) + 1.0;
      S = Mw.inverse() * Eigen::DiagonalMatrix<cdouble, 2>(1.0, D);
    }
    for (Eigen::Index j = 0; j < n; ++j) {
      const auto cj = static_cast<std::size_t>(j);
      Twr_(0, 2 * j) = Tc(cj, q, 3, 0);
      Twr_(0, 2 * j + 1) = Tc(cj, q, 3, 1);
      Twr_(1, 2 * j) = Tc(cj, q, 4, 0);
      Twr_(1, 2 * j + 1) = Tc(cj, q, 4, 1);
      Ttr_(0, 2 * j) = Tc(cj, q, 2, 0);
      Ttr_(0, 2 * j + 1) = Tc(cj, q, 2, 1);
    }
    const Eigen::MatrixXcd reduce = S * Twr_;  // 2 x 2n: wheel forces per tread force
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto si = static_cast<std::size_t>(i);
      const Cell& ci = cells_[si];
      Eigen::Matrix2cd Trw;
      Trw << Tc(si, q, 0, 3), Tc(si, q, 0, 4), Tc(si, q, 1, 3), Tc(si, q, 1, 4);
      for (Eigen::Index j = 0; j < n; ++j) {
        const Cell& cj = cells_[static_cast<std::size_t>(j)];
        const cdouble* Tij =
            &offset_T_[static_cast<std::size_t>(ci.k - cj.k + span_)][q * ring_fns_.size()];
        // R_ij, the reduced receptance; row i of I + K_c R
        Eigen::Matrix2cd Rij;
        Rij << Tij[0], Tij[1], Tij[2], Tij[3];
        Rij -= Trw * reduce.middleCols<2>(2 * j);
        A_.block<1, 2>(2 * i, 2 * j) = ci.kv * Rij.row(0);
        A_.block<1, 2>(2 * i + 1, 2 * j) = ci.kw * Rij.row(1);
      }
      A_(2 * i, 2 * i) += 1.0;
      A_(2 * i + 1, 2 * i + 1) += 1.0;
      // F = sum_i H_i e^{j omega x_i / v} W: cell i sees the road x_i / v earlier; its load per
      // unit road displacement K_c d_i (the direct model's road_load)
      const cdouble shift = std::exp(cdouble(0.0, w * ci.delay_s));
      g_(2 * i) = ci.kv * ci.dv * shift;
      g_(2 * i + 1) = ci.kw * ci.dw * shift;
    }
    const Eigen::VectorXcd tread = A_.partialPivLu().solve(g_);
    const Eigen::Vector2cd f = -(reduce * tread);
    Point pt;
    pt.omega_rad_s = w;
    pt.fx = f(0);
    pt.fz = f(1);
    pt.theta = (Ttr_ * tread)(0) + Tc(0, q, 2, 3) * f(0) + Tc(0, q, 2, 4) * f(1);
    cdouble z = Tc(0, q, 4, 3) * f(0) + Tc(0, q, 4, 4) * f(1);
    cdouble up = 0.0;
    for (Eigen::Index j = 0; j < n; ++j) {
      const Cell& cj = cells_[static_cast<std::size_t>(j)];
      z += Twr_(1, 2 * j) * tread(2 * j) + Twr_(1, 2 * j + 1) * tread(2 * j + 1);
      up -= cj.dv * tread(2 * j) + cj.dw * tread(2 * j + 1);
    }
    pt.z = z;
    pt.road_up = up;
    return pt;
  }

  /// The lowest frequency evaluated: the free system's rigid-body receptances grow as
  /// 1 / omega^2 and R is their difference, so near omega = 0 it loses (omega_r / omega)^2 ulps
  /// (omega_r ~ sqrt(kw / rhoA), the ring's translation on its sidewall). The fixed axle's
  /// response is flat there, changing by (omega / omega_1)^2: at kModalZeroFraction omega_r both
  /// are ~1e-8. The quarter car varies on its body's scale (~6 rad/s), so a bin below the floor
  /// (records longer than 2 pi / floor ~ 90 s) is evaluated at the floor, the whole system
  /// (D_s, the delays, the body) at that one frequency.
  double omega_floor_;
  std::vector<Cell> cells_;
  int span_ = 0;
  std::vector<FrfModel> offset_models_, cell_models_;
  std::vector<const FunctionInfo*> ring_fns_, all_fns_;
  std::vector<FrfBlockWorkspace> offset_ws_, cell_ws_;
  std::vector<std::vector<cdouble>> offset_T_, cell_T_;  // out[k * fns.size() + i] per model
  std::vector<double> w_chunk_;
  Eigen::MatrixXcd A_, Twr_, Ttr_;
  Eigen::VectorXcd g_;
};

}  // namespace

CleatResponse cleat_patch_contact_modal(const TireParams& p, const RoadProfile& road,
                                        const CleatOptions& options, const ContactPatch& patch,
                                        int grid) {
  options.validate(p);
  FrfOptions fo = options.frf;
  fo.Omega_rad_s = options.Omega_rad_s(p);
  fo.validate();
  ModalPatch system(p, fo, patch, grid, options.speed_m_s);
  std::vector<ModalPatch::Point> pts;
  return respond(
      road, options, fo.Omega_rad_s,
      [&](std::span<const double> omega, std::vector<cdouble>& out) {
        const bool ok = system.evaluate(omega, nullptr, pts);
        for (std::size_t k = 0; k < omega.size(); ++k) {
          out[3 * k + 0] = pts[k].fz;  // the reactions per unit W, as the direct route's
          out[3 * k + 1] = pts[k].fx;
          out[3 * k + 2] = pts[k].theta;
        }
        return ok;
      },
      system.ahead_m, system.behind_m);
}

void QuarterCar::validate() const {
  check("sprung mass", sprung_mass_kg, "kg", 0.0, 1e6, true);
  check("suspension stiffness", stiffness_N_per_m, "N/m", 0.0, 1e13, true);
  check("suspension damping", damping_N_s_per_m, "N s/m", 0.0, 1e9, false);
}

namespace {

/// The free-system receptances of Eq. (6.12): H[i][k], i of (V, W, Theta_r, X, Z), k of
/// (P_v, P_w, T, F_x, F_z).
using FreeH = std::array<std::array<cdouble, 5>, 5>;

/// The quarter car's channels per unit road height z at omega (QuarterCar, docs/cleat.md):
/// Fz_road, Fz_suspension, Fx, z_axle, z_body.
/// The suspension as an impedance at the wheel centre, F_z = -D_s Z (QuarterCar):
/// D_s = -omega^2 m_b K_s / (K_s - omega^2 m_b), K_s = k_s + j omega c_s, and the body's
/// Z_b / Z = K_s / (K_s - omega^2 m_b).
struct Suspension {
  cdouble Ds, body_per_axle;
};
Suspension suspension_at(const QuarterCar& car, double omega) {
  const cdouble Ks(car.stiffness_N_per_m, omega * car.damping_N_s_per_m);
  const cdouble mb_w2 = omega * omega * car.sprung_mass_kg;
  return {-mb_w2 * Ks / (Ks - mb_w2), Ks / (Ks - mb_w2)};
}

std::array<cdouble, 5> quarter_car_channels(const FreeH& H, double omega, const QuarterCar& car) {
  constexpr int kV = 0, kW = 1, kX = 3, kZ = 4;  // rows / columns of H
  const cdouble W = -1.0;                        // W = -z per unit z
  // Eq. (7.13): the boundary block (V, W) inverted
  const cdouble det = H[kV][kV] * H[kW][kW] - H[kV][kW] * H[kW][kV];
  const std::array<std::array<cdouble, 2>, 2> inv = {
      {{H[kW][kW] / det, -H[kV][kW] / det}, {-H[kW][kV] / det, H[kV][kV] / det}}};
  // Eq. (7.14): alpha_{r,b} = H_rb H_bb^-1 (column W), alpha_rr = H_rr - H_rb H_bb^-1 H_br
  auto a_w = [&](int r) { return H[r][kV] * inv[0][1] + H[r][kW] * inv[1][1]; };
  auto a_f = [&](int r, int f) {
    return H[r][f] - (H[r][kV] * (inv[0][0] * H[kV][f] + inv[0][1] * H[kW][f]) +
                      H[r][kW] * (inv[1][0] * H[kV][f] + inv[1][1] * H[kW][f]));
  };
  const cdouble a42 = a_w(kX), a52 = a_w(kZ);          // Eqs. (7.16), (7.15)
  const cdouble a44 = a_f(kX, kX), a45 = a_f(kX, kZ);  // Eqs. (7.22), (7.21)
  const cdouble a54 = a_f(kZ, kX), a55 = a_f(kZ, kZ);  // a55: Eq. (7.20)
  // the suspension as an impedance at the wheel centre: F_z = -D_s Z
  const Suspension sus = suspension_at(car, omega);
  const cdouble Ds = sus.Ds;
  // X = a42 W + a44 F_x + a45 F_z = 0 and Z = a52 W + a54 F_x + a55 F_z with F_z = -D_s Z:
  //   a44 F_x - a45 D_s Z = -a42 W,   a54 F_x - (1 + a55 D_s) Z = -a52 W   (Cramer)
  const cdouble m11 = a44, m12 = -a45 * Ds, m21 = a54, m22 = -(1.0 + a55 * Ds);
  const cdouble b1 = -a42 * W, b2 = -a52 * W;
  const cdouble dm = m11 * m22 - m12 * m21;
  const cdouble Fx = (b1 * m22 - m12 * b2) / dm;
  const cdouble Z = (m11 * b2 - m21 * b1) / dm;
  const cdouble Fz = -Ds * Z;
  const cdouble Zb = sus.body_per_axle * Z;
  // Eq. (7.13), first block row: P_w = [H_bb^-1 ((V, W) - H_br (T, F_x, F_z))]_W, V = T = 0
  const cdouble rv = -(H[kV][kX] * Fx + H[kV][kZ] * Fz);
  const cdouble rw = W - (H[kW][kX] * Fx + H[kW][kZ] * Fz);
  const cdouble Pw = inv[1][0] * rv + inv[1][1] * rw;
  // road on the tire (-P_w: P_w is outward, down), suspension on the body (-F_z), tire on the
  // link (-F_x), axle, body
  return {-Pw, -Fz, -Fx, Z, Zb};
}

/// The quarter car's five channels per unit road height at omega > 0; false when not finite.
using QuarterCarChannels = std::function<bool(double omega, std::array<cdouble, 5>& c)>;

/// The channels at a block of frequencies: c[k] at omega[k].
using QuarterCarBlock =
    std::function<bool(std::span<const double> omega, std::span<std::array<cdouble, 5>> c)>;

QuarterCarResponse quarter_car_record_blocks(const RoadProfile& road, const CleatOptions& options,
                                             double Omega_rad_s, const QuarterCarBlock& channels,
                                             double ahead_m = 0.0, double behind_m = 0.0) {
  std::vector<std::array<cdouble, 5>> ch;
  const ChannelSource source = [&](std::span<const double> omega, std::vector<cdouble>& out) {
    ch.resize(omega.size());
    // the zero bin (record_channels' first frequency): at omega = 0 the quarter car, free above
    // the road, follows it as a rigid body (Z = Z_b = z, no dynamic force), where the free
    // system H itself is singular (its rigid-body modes)
    ch[0] = {0.0, 0.0, 0.0, 1.0, 1.0};
    bool ok = channels(omega.subspan(1), std::span(ch).subspan(1));
    for (std::size_t k = 0; k < omega.size(); ++k) {
      for (std::size_t i = 0; i < 5; ++i) {
        ok = ok && std::isfinite(ch[k][i].real()) && std::isfinite(ch[k][i].imag());
        out[5 * k + i] = ch[k][i];
      }
    }
    return ok;
  };
  // F_x vanishes by symmetry at Omega = 0: measured against 1e-9 of the road force's peak; the
  // displacements against their own peaks
  ChannelRecord c = record_channels(road, options, 5, {false, false, true, false, false}, source,
                                    ahead_m, behind_m);
  QuarterCarResponse r;
  r.grid = c.grid;
  r.Omega_rad_s = Omega_rad_s;
  r.t_s = std::move(c.t_s);
  r.road_m = std::move(c.road_m);
  r.Fz_road_N = std::move(c.y[0]);
  r.Fz_suspension_N = std::move(c.y[1]);
  r.Fx_N = std::move(c.y[2]);
  r.z_axle_m = std::move(c.y[3]);
  r.z_body_m = std::move(c.y[4]);
  r.f_hz = std::move(c.f_hz);
  r.road_spectrum_m_s = std::move(c.road_spectrum_m_s);
  r.Fz_road_spectrum_N_s = std::move(c.spectra[0]);
  r.Fz_suspension_spectrum_N_s = std::move(c.spectra[1]);
  r.Fx_spectrum_N_s = std::move(c.spectra[2]);
  r.z_axle_spectrum_m_s = std::move(c.spectra[3]);
  r.z_body_spectrum_m_s = std::move(c.spectra[4]);
  r.finite = c.finite;
  return r;
}

QuarterCarResponse quarter_car_record(const RoadProfile& road, const CleatOptions& options,
                                      double Omega_rad_s, const QuarterCarChannels& channels,
                                      double ahead_m = 0.0, double behind_m = 0.0) {
  return quarter_car_record_blocks(
      road, options, Omega_rad_s,
      [&](std::span<const double> omega, std::span<std::array<cdouble, 5>> c) {
        bool ok = true;
        for (std::size_t k = 0; k < omega.size(); ++k) ok = channels(omega[k], c[k]) && ok;
        return ok;
      },
      ahead_m, behind_m);
}

/// The free-system elements of Eq. (6.12) that V = T = 0, X = 0 involve (the others vanish), from
/// the modal n-series at one frequency at a time.
class ModalFreeH {
 public:
  ModalFreeH(const TireParams& p, const FrfOptions& fo) : model_(p, fo), ws_(model_) {
    for (const char* name : kNames) fns_.push_back(find_function(name));
  }
  ModalFreeH(const ModalFreeH&) = delete;
  ModalFreeH& operator=(const ModalFreeH&) = delete;
  bool operator()(double omega, FreeH& H) {
    const std::array<double, 1> om = {omega};
    const bool ok = evaluate_named_block(model_, ws_, om, fns_, Quantity::receptance, h_);
    H = FreeH{};
    for (std::size_t i = 0; i < kElements.size(); ++i) H[kElements[i][0]][kElements[i][1]] = h_[i];
    return ok;
  }

 private:
  static constexpr std::array<std::array<int, 2>, 10> kElements = {
      {{0, 0}, {0, 1}, {0, 3}, {1, 0}, {1, 1}, {1, 4}, {3, 0}, {3, 3}, {4, 1}, {4, 4}}};
  static constexpr std::array<const char*, 10> kNames = {"H11", "H12", "H14", "H21", "H22",
                                                         "H25", "H41", "H44", "H52", "H55"};
  FrfModel model_;
  FrfBlockWorkspace ws_;
  std::vector<const FunctionInfo*> fns_;
  std::vector<cdouble> h_ = std::vector<cdouble>(kElements.size());
};

}  // namespace

QuarterCarResponse quarter_car_point_contact(const TireParams& p, const RoadProfile& road,
                                             const CleatOptions& options, const QuarterCar& car) {
  options.validate(p);
  car.validate();
  FrfOptions fo = options.frf;
  fo.Omega_rad_s = options.Omega_rad_s(p);
  ModalFreeH free_h(p, fo);
  return quarter_car_record(road, options, fo.Omega_rad_s,
                            [&](double omega, std::array<cdouble, 5>& c) {
                              FreeH H{};
                              const bool ok = free_h(omega, H);
                              c = quarter_car_channels(H, omega, car);
                              return ok;
                            });
}

QuarterCarResponse quarter_car_point_contact_direct(const TireParams& p, const RoadProfile& road,
                                                    const CleatOptions& options,
                                                    DirectOptions direct, const QuarterCar& car) {
  options.validate(p);
  car.validate();
  direct.Omega_rad_s = options.Omega_rad_s(p);
  auto model = std::make_shared<const DirectModel>(p, direct);
  DirectWorkspace ws(model);
  DirectSelection sel;
  sel.contact = false;
  sel.case2 = false;
  return quarter_car_record(road, options, direct.Omega_rad_s,
                            [&](double omega, std::array<cdouble, 5>& c) {
                              const DirectPoint pt = evaluate_point_contact(ws, omega, sel);
                              c = quarter_car_channels(pt.H, omega, car);
                              return pt.free_status.ok();
                            });
}

QuarterCarResponse quarter_car_patch_contact(const TireParams& p, const RoadProfile& road,
                                             const CleatOptions& options, DirectOptions direct,
                                             const ContactPatch& patch, const QuarterCar& car) {
  options.validate(p);
  car.validate();
  direct.Omega_rad_s = options.Omega_rad_s(p);
  auto model = std::make_shared<const DirectModel>(p, direct, patch);
  const DirectDofs& d = model->dofs();
  const std::vector<PatchCell> cells = patch_cells(*model);
  // the link holds X = 0; Z and the wheel's rotation are free
  DirectSystem system(model, {d.x()});
  const std::size_t n = static_cast<std::size_t>(d.size());
  std::vector<cdouble> load(n), u, reactions;
  const std::vector<cdouble> none = {cdouble{0.0}};
  // the tread's force of the road on the tire, up, for the response u to the road motions W_i
  // under the cells: -(sum_i road_load_i . (W_i d_i) - sum_j road_load_j . u_j)
  const auto tread_up = [&](std::span<const cdouble> W) {
    cdouble f = 0.0;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const auto w = static_cast<std::size_t>(d.w(cells[i].node));
      const auto vv = static_cast<std::size_t>(d.v(cells[i].node));
      f += model->road_load[w] * u[w] + model->road_load[vv] * u[vv];
      if (!W.empty()) {
        f -= W[i] * (model->road_load[w] * std::cos(cells[i].psi_rad) -
                     model->road_load[vv] * std::sin(cells[i].psi_rad));
      }
    }
    return f;
  };
  std::vector<cdouble> W_cells(cells.size());
  double ahead = 0.0, behind = 0.0;
  for (const PatchCell& c : cells) {
    ahead = std::max(ahead, c.x_ahead_m);
    behind = std::max(behind, -c.x_ahead_m);
  }
  const double v = options.speed_m_s;
  return quarter_car_record(
      road, options, direct.Omega_rad_s,
      [&](double omega, std::array<cdouble, 5>& out) {
        const DirectStatus st = system.factorize(omega);
        // per unit road height z (W = -z): the road under cell i arrives x_i / v earlier; by
        // linearity one solve with the delayed loads of all cells
        std::fill(load.begin(), load.end(), cdouble{0.0});
        for (std::size_t i = 0; i < cells.size(); ++i) {
          const auto w = static_cast<std::size_t>(d.w(cells[i].node));
          const auto vv = static_cast<std::size_t>(d.v(cells[i].node));
          W_cells[i] = -std::exp(cdouble(0.0, omega * cells[i].x_ahead_m / v));  // W = -z
          load[w] = model->road_load[w] * W_cells[i];
          load[vv] = model->road_load[vv] * W_cells[i];
        }
        system.solve(load, none, u, reactions);
        const cdouble Z_road = u[static_cast<std::size_t>(d.z())], R_road = reactions[0];
        const cdouble P_road = tread_up(W_cells);
        // a unit vertical force at the wheel centre
        std::fill(load.begin(), load.end(), cdouble{0.0});
        load[static_cast<std::size_t>(d.z())] = 1.0;
        system.solve(load, none, u, reactions);
        const cdouble Z_F = u[static_cast<std::size_t>(d.z())], R_F = reactions[0];
        const cdouble P_F = tread_up({});
        // the suspension on the axle, F_s = -D_s Z
        const Suspension sus = suspension_at(car, omega);
        const cdouble Z = Z_road / (1.0 + Z_F * sus.Ds);
        const cdouble Fs = -sus.Ds * Z;
        // road on the tire, suspension on the body, tire on the link, axle, body
        out = {P_road + P_F * Fs, -Fs, -(R_road + R_F * Fs), Z, sus.body_per_axle * Z};
        return st.ok();
      },
      ahead, behind);
}

QuarterCarResponse quarter_car_patch_contact_modal(const TireParams& p, const RoadProfile& road,
                                                   const CleatOptions& options,
                                                   const ContactPatch& patch, int grid,
                                                   const QuarterCar& car) {
  options.validate(p);
  car.validate();
  FrfOptions fo = options.frf;
  fo.Omega_rad_s = options.Omega_rad_s(p);
  fo.validate();
  ModalPatch system(p, fo, patch, grid, options.speed_m_s);
  std::vector<ModalPatch::Point> pts;
  const ModalPatch::Suspension Ds = [&](double omega) { return suspension_at(car, omega).Ds; };
  return quarter_car_record_blocks(
      road, options, fo.Omega_rad_s,
      [&](std::span<const double> omega, std::span<std::array<cdouble, 5>> c) {
        const bool ok = system.evaluate(omega, Ds, pts);
        for (std::size_t k = 0; k < omega.size(); ++k) {
          // per unit road height z, W = -z: road on the tire, suspension on the body (-F_s), tire
          // on the link (-f_x), axle, body
          const ModalPatch::Point& q = pts[k];
          const cdouble Z = -q.z;
          c[k] = {-q.road_up, q.fz, q.fx, Z, suspension_at(car, q.omega_rad_s).body_per_axle * Z};
        }
        return ok;
      },
      system.ahead_m, system.behind_m);
}

namespace {

/// The PSD route's grid: points_per_decade log-spaced frequencies over the road band
/// v n_min .. v n_max [Hz], both ends included.
std::vector<double> road_band_grid_hz(const IsoRoadSpec& road, double v, int points_per_decade) {
  const double f_lo = v * road.n_min_cycles_per_m, f_hi = v * road.n_max_cycles_per_m;
  const int n =
      std::max(2, static_cast<int>(std::ceil(points_per_decade * std::log10(f_hi / f_lo))) + 1);
  std::vector<double> f(n);
  for (int k = 0; k < n; ++k) f[k] = f_lo * std::pow(f_hi / f_lo, static_cast<double>(k) / (n - 1));
  return f;
}

/// sqrt(int S df) by the trapezoidal rule on the grid f.
double trapezoid_rms(const std::vector<double>& f, const std::vector<double>& s) {
  double m = 0.0;
  for (std::size_t k = 1; k < f.size(); ++k) m += 0.5 * (f[k] - f[k - 1]) * (s[k] + s[k - 1]);
  return std::sqrt(m);
}

}  // namespace

RoadForcePsd random_road_force_psd(const TireParams& p, const CleatOptions& options,
                                   const IsoRoadSpec& road, int points_per_decade) {
  road.validate();
  return random_road_force_psd(p, options, road, RoadPsd::iso8608(road.road_class),
                               points_per_decade);
}

RoadForcePsd random_road_force_psd(const TireParams& p, const CleatOptions& options,
                                   const IsoRoadSpec& road, const RoadPsd& road_psd,
                                   int points_per_decade) {
  options.validate(p);
  road.validate_band();
  check("points per decade", points_per_decade, "-", 10, 10000, false);
  const double v = options.speed_m_s;
  FrfOptions fo = options.frf;
  fo.Omega_rad_s = options.Omega_rad_s(p);
  const FrfModel model(p, fo);
  FrfBlockWorkspace ws(model);
  const std::array<const FunctionInfo*, 3> fns = {find_function("Hb1"), find_function("Hb2"),
                                                  find_function("Hb3")};
  RoadForcePsd r;
  r.f_hz = road_band_grid_hz(road, v, points_per_decade);
  const int n = static_cast<int>(r.f_hz.size());
  std::vector<double> omega(n);
  for (int k = 0; k < n; ++k) omega[k] = 2.0 * kPi * r.f_hz[k];
  std::vector<cdouble> H(3 * static_cast<std::size_t>(n));
  r.finite = evaluate_named_block(model, ws, omega, fns, Quantity::receptance, H);
  r.road_m2_per_hz.resize(n);
  r.Fz_N2_per_hz.resize(n);
  r.Fx_N2_per_hz.resize(n);
  for (int k = 0; k < n; ++k) {
    const double gz = road_psd.gd_m3(r.f_hz[k] / v) / v;  // G_z(f) = G_d(f/v) / v
    r.road_m2_per_hz[k] = gz;
    r.Fz_N2_per_hz[k] = std::norm(H[3 * k + 0]) * gz;  // S_F = |H|^2 G_z
    r.Fx_N2_per_hz[k] = std::norm(H[3 * k + 1]) * gz;
  }
  r.road_rms_m = trapezoid_rms(r.f_hz, r.road_m2_per_hz);
  r.Fz_rms_N = trapezoid_rms(r.f_hz, r.Fz_N2_per_hz);
  r.Fx_rms_N = trapezoid_rms(r.f_hz, r.Fx_N2_per_hz);
  return r;
}

QuarterCarPsd quarter_car_road_psd(const TireParams& p, const CleatOptions& options,
                                   const QuarterCar& car, const IsoRoadSpec& road,
                                   const RoadPsd& road_psd, int points_per_decade) {
  options.validate(p);
  car.validate();
  road.validate_band();
  check("points per decade", points_per_decade, "-", 10, 10000, false);
  const double v = options.speed_m_s;
  FrfOptions fo = options.frf;
  fo.Omega_rad_s = options.Omega_rad_s(p);
  ModalFreeH free_h(p, fo);
  QuarterCarPsd r;
  r.f_hz = road_band_grid_hz(road, v, points_per_decade);
  const std::size_t n = r.f_hz.size();
  for (std::vector<double>* s :
       {&r.road_m2_per_hz, &r.Fz_road_N2_per_hz, &r.Fz_suspension_N2_per_hz, &r.Fx_N2_per_hz,
        &r.z_axle_m2_per_hz, &r.z_body_m2_per_hz, &r.deflection_change_m2_per_hz}) {
    s->resize(n);
  }
  FreeH H{};
  for (std::size_t k = 0; k < n; ++k) {
    const double omega = 2.0 * kPi * r.f_hz[k];
    r.finite = free_h(omega, H) && r.finite;
    // the channels per unit road height z, as the time route's (Eqs. 7.13-7.22)
    const std::array<cdouble, 5> c = quarter_car_channels(H, omega, car);
    for (const cdouble& x : c)
      r.finite = r.finite && std::isfinite(x.real()) && std::isfinite(x.imag());
    const double gz = road_psd.gd_m3(r.f_hz[k] / v) / v;  // G_z(f) = G_d(f/v) / v
    r.road_m2_per_hz[k] = gz;
    r.Fz_road_N2_per_hz[k] = std::norm(c[0]) * gz;  // S_c = |H_c|^2 G_z
    r.Fz_suspension_N2_per_hz[k] = std::norm(c[1]) * gz;
    r.Fx_N2_per_hz[k] = std::norm(c[2]) * gz;
    r.z_axle_m2_per_hz[k] = std::norm(c[3]) * gz;
    r.z_body_m2_per_hz[k] = std::norm(c[4]) * gz;
    r.deflection_change_m2_per_hz[k] = std::norm(1.0 - c[3]) * gz;  // road less axle
  }
  r.road_rms_m = trapezoid_rms(r.f_hz, r.road_m2_per_hz);
  r.Fz_road_rms_N = trapezoid_rms(r.f_hz, r.Fz_road_N2_per_hz);
  r.Fz_suspension_rms_N = trapezoid_rms(r.f_hz, r.Fz_suspension_N2_per_hz);
  r.Fx_rms_N = trapezoid_rms(r.f_hz, r.Fx_N2_per_hz);
  r.z_axle_rms_m = trapezoid_rms(r.f_hz, r.z_axle_m2_per_hz);
  r.z_body_rms_m = trapezoid_rms(r.f_hz, r.z_body_m2_per_hz);
  r.deflection_change_rms_m = trapezoid_rms(r.f_hz, r.deflection_change_m2_per_hz);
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
  return cleat_validity(r.t_s, r.road_m, r.Fz_N, static_load_N, static_deflection_m);
}

CleatValidity cleat_validity(const std::vector<double>& t_s,
                             const std::vector<double>& deflection_change_m,
                             const std::vector<double>& Fz_N, double static_load_N,
                             double static_deflection_m) {
  check("static load", static_load_N, "N", 0.0, kMaxContactLoad_N, true);
  check("static deflection", static_deflection_m, "m", 0.0, 1.0, true);
  CleatValidity v;
  v.static_load_N = static_load_N;
  v.static_deflection_m = static_deflection_m;
  if (deflection_change_m.size() != t_s.size() || Fz_N.size() != t_s.size()) {
    throw InputError("cleat_validity: " + std::to_string(t_s.size()) + " times, " +
                     std::to_string(deflection_change_m.size()) + " deflection changes, " +
                     std::to_string(Fz_N.size()) + " forces: allowed equal lengths");
  }
  const std::size_t n = Fz_N.size();
  v.valid.assign(n, 1);
  v.min_total_load_N = static_load_N;
  CleatValidity::Interval run;
  bool in_run = false;
  for (std::size_t i = 0; i < n; ++i) {
    const double total = static_load_N + Fz_N[i];  // the wheel load about the static contact
    v.min_total_load_N = std::min(v.min_total_load_N, total);
    v.max_abs_deflection_change_m =
        std::max(v.max_abs_deflection_change_m, std::abs(deflection_change_m[i]));
    const bool lifts = total < 0.0;
    const bool deep = std::abs(deflection_change_m[i]) > static_deflection_m;
    if (lifts || deep) {
      v.valid[i] = 0;
      if (!in_run) run = {t_s[i], t_s[i], false, false};
      in_run = true;
      run.t2_s = t_s[i];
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
