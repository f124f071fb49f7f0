// The report section "Road input: the cleat test and random roads (Sections 7.3.2, 9.2)", shown
// after Chapter 7. Beyond the thesis: no figure of it is reproduced. The Case II functions of
// Chapter 7 (fixed axle) drive the axle forces from the road (docs/cleat.md):
//   R.1  F_z(t), F_x(t) for a 10 mm x 20 mm rectangular cleat at 5, 10 and 20 m/s, point
//        contact (Eqs. 7.17, 7.18; cleat_point_contact), over the distance travelled
//   R.2  point contact against enveloping by the static contact patch of 3000 N (Section 9.2;
//        the direct solver's tread springs, cleat_patch_contact), the same cleat at 10 m/s
//   R.3  the PSD of F_z and F_x for ISO 8608 classes B and C at 20 m/s,
//        S_F(f) = |H_beta(2 pi f)|^2 G_d(f / v) / v (random_road_force_psd)
//   R.4  their 1/3-octave band RMS (third_octave_rms)
// The data come from the solver's functions directly (FigureSpec::compute): time histories are
// no sweep of the sweep engine.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "reports/checks.h"
#include "reports/figure.h"
#include <ringtire/cleat.h>
#include <ringtire/direct.h>
#include <ringtire/road.h>
#include <ringtire/table.h>

namespace ringtire::report {
namespace {

using checks::num;
constexpr double kPi = std::numbers::pi;

// ---- the cleat and the runs --------------------------------------------------------------------

constexpr double kCleatHeight_m = 0.01;  // 10 mm x 20 mm rectangular cleat, sharp edges
constexpr double kCleatLength_m = 0.02;
constexpr double kSpeeds_m_s[] = {5.0, 10.0, 20.0};
// f_max = 4 v / L at every speed: the same road sample v dt = L / 8 = 2.5 mm, so that the three
// records share one distance axis (at 5 m/s f_max = 1000 Hz, above the default 600 Hz of the
// resonances; the default 8 v / L would double the cost for the band above the plotted ringing).
constexpr double kRoadHarmonics = 4.0;
// The distance window shown: from 50 mm before the cleat reaches the contact point to 1.5 m
// after, where the ringing at 5 m/s has decayed below 1e-3 of its peak.
constexpr double kBefore_m = 0.05;
constexpr double kAfter_m = 1.5;

// The enveloping run: the patch of the bohm tire's nominal load, on a modest grid of the direct
// solver (M = 180: cells of 9.9 mm, 14 cells on the 0.135 m patch), f_max = 1000 Hz (a road
// sample of 5 mm at 10 m/s, 4 per cleat length).
constexpr double kPatchLoad_N = 3000.0;
constexpr double kPatchSpeed_m_s = 10.0;
constexpr int kPatchGrid = 180;
constexpr double kPatchFmax_Hz = 1000.0;
// The record stops doubling at 2048 samples (1.02 s): the default settling to 1e-4 of the peak
// takes 4096 for the slow wheel rotation in F_x, twice the cost; the residual that wraps round
// to the record's start is printed under the figure.
constexpr int kPatchMaxSamples = 2048;

// The random roads: ISO 8608's n^-2 fit from its lowest band, 0.011 cycles/m, to 5 cycles/m
// (wavelength 0.2 m, above the contact length, where point contact holds), so that at 20 m/s the
// band (0.22 .. 100 Hz) reaches the first Case II resonance (88 Hz).
constexpr double kPsdSpeed_m_s = 20.0;
constexpr double kPsdNmax_cycles_per_m = 5.0;
constexpr int kPsdPointsPerDecade = 40;

RoadProfile the_cleat() {
  CleatSpec c;
  c.shape = CleatShape::rectangular;
  c.height_m = kCleatHeight_m;
  c.length_m = kCleatLength_m;
  return RoadProfile::cleat(c);
}

std::string speed_key(double v) { return std::to_string(static_cast<int>(v)); }

std::vector<std::pair<std::string, std::string>> cleat_settings() {
  return {{"case", "II (fixed axle, Table 7.1)"},
          {"ring", "in-extensible, modal n-series (N = 100 + tail)"},
          {"road", "rectangular cleat 10 mm high, 20 mm long, sharp edges"},
          {"contact", "point (road displacement W under the contact point)"},
          {"f_max", "4 v / L: 1000, 2000, 4000 Hz (2.5 mm road samples)"}};
}

CleatOptions cleat_options(double v) {
  CleatOptions o;
  o.speed_m_s = v;
  o.road_harmonics = kRoadHarmonics;
  return o;
}

// The first sample of a record whose distance v (t - t_arrival) is at least -before_m.
std::size_t first_sample(const CleatResponse& r, double v, double before_m) {
  std::size_t i = 0;
  while (i < r.t_s.size() && v * (r.t_s[i] - r.grid.t_arrival_s) < -before_m - 1e-9) ++i;
  return i;
}

// The rectangular cleat [0, L] x h averaged over the road from x_a to x_b (x_a < x_b) [m].
double cleat_mean_m(double x_a, double x_b) {
  const double overlap = std::max(0.0, std::min(x_b, kCleatLength_m) - std::max(x_a, 0.0));
  return kCleatHeight_m * overlap / (x_b - x_a);
}

// ---- R.1: three speeds
// ---------------------------------------------------------------------------

// Eq. (7.17) at omega -> 0: the impulse of F_z over the whole record is the static Case II
// stiffness times the integral of the road height over time, k h L / v.
CheckResult impulse_check(const DataTable& t, const TireParams& p) {
  // The record's sum F_z dt is its zero-frequency bin, H_beta1 at 1e-6 df times the road's area
  // over v (the box-filtered samples keep it); the synthesis's H_beta1 at low frequency agrees
  // with the modal sums to 1e-7 (tests/cleat_test.cc), and (omega / omega_1)^2 < 1e-12 there.
  constexpr double kTolImpulse = 1e-5;
  constexpr int kOrders = 20000;  // the modal sums of the static stiffness (Eq. 6.13f), n <= 20000
  bool ok = true;
  std::string detail;
  for (double v : kSpeeds_m_s) {
    const double J = t.column("Fz_impulse_" + speed_key(v) + "_N_s").at(0);
    const double k = case2_static_stiffness_N_per_m(p, v / p.R, kOrders);
    const double ref = k * kCleatHeight_m * kCleatLength_m / v;
    const double err = std::abs(J - ref) / ref;
    ok = ok && err < kTolImpulse;
    detail += (detail.empty() ? "" : "; ") + speed_key(v) + " m/s: " + num(J) + " N s against " +
              num(ref) + " (relative " + num(err) + ")";
  }
  return {ok, detail + "; limit " + num(kTolImpulse)};
}

CheckResult at_rest_check(const DataTable& t) {
  // No force before the road arrives, but for the band-limited sinc of the sharp edge: below
  // 1e-4 of the peak from 16 samples (40 mm) ahead on (docs/cleat.md, "Band limit").
  constexpr double kTolAhead = 1e-3;
  constexpr double kAhead_m = -0.04;
  const auto x = t.column("x_m");
  bool ok = true;
  std::string detail;
  for (double v : kSpeeds_m_s) {
    double worst = 0.0;
    for (const char* q : {"Fz", "Fx"}) {
      const auto F = t.column(std::string(q) + "_" + speed_key(v) + "_N");
      const double peak = checks::max_abs(F);
      for (std::size_t i = 0; i < x.size() && x[i] <= kAhead_m; ++i) {
        worst = std::max(worst, std::abs(F[i]) / peak);
      }
    }
    ok = ok && worst < kTolAhead;
    detail += (detail.empty() ? "" : ", ") + speed_key(v) + " m/s " + num(worst);
  }
  return {ok, "largest |F| / peak 40 mm and more ahead: " + detail + "; limit " + num(kTolAhead)};
}

FigureData speeds_data(const TireParams& p) {
  const RoadProfile road = the_cleat();
  FigureData d;
  d.table.columns = {"x_m", "road_m"};
  std::vector<CleatResponse> runs;
  for (double v : kSpeeds_m_s) {
    runs.push_back(cleat_point_contact(p, road, cleat_options(v)));
    if (!runs.back().finite) throw std::runtime_error("a Case II function is not finite");
    d.table.columns.push_back("Fz_" + speed_key(v) + "_N");
    d.table.columns.push_back("Fx_" + speed_key(v) + "_N");
  }
  for (double v : kSpeeds_m_s) d.table.columns.push_back("Fz_impulse_" + speed_key(v) + "_N_s");
  std::vector<double> impulse;  // sum F_z dt over each whole record [N s]
  for (const CleatResponse& r : runs) {
    double J = 0.0;
    for (double F : r.Fz_N) J += F * r.grid.dt_s;
    impulse.push_back(J);
  }
  // one distance axis: every record samples the road every L / 8 (kRoadHarmonics)
  const double dx = kCleatLength_m / (2.0 * kRoadHarmonics);
  std::vector<std::size_t> i0;
  for (std::size_t s = 0; s < runs.size(); ++s)
    i0.push_back(first_sample(runs[s], kSpeeds_m_s[s], kBefore_m));
  for (std::size_t k = 0;; ++k) {
    const CleatResponse& r0 = runs[0];
    const double x = kSpeeds_m_s[0] * (r0.t_s[i0[0] + k] - r0.grid.t_arrival_s);
    if (x > kAfter_m + 1e-9) break;
    std::vector<double> row{x, r0.road_m[i0[0] + k]};
    for (std::size_t s = 0; s < runs.size(); ++s) {
      const CleatResponse& r = runs[s];
      const std::size_t i = i0[s] + k;
      if (i >= r.t_s.size()) throw std::runtime_error("the record ends inside the window");
      const double xs = kSpeeds_m_s[s] * (r.t_s[i] - r.grid.t_arrival_s);
      if (std::abs(xs - x) > 1e-6 * dx) throw std::runtime_error("the distance axes differ");
      row.insert(row.end(), {r.Fz_N[i], r.Fx_N[i]});
    }
    row.insert(row.end(), impulse.begin(), impulse.end());
    d.table.add_row(row);
  }
  const int styles[] = {1, 2, 3};
  for (const char* q : {"Fz", "Fx"}) {
    Plot plot;
    const bool z = std::string(q) == "Fz";
    plot.title = z ? "vertical force F_z on the axle" : "longitudinal force F_x on the axle";
    plot.xlabel = "distance travelled since the cleat reached the contact point [m]";
    plot.ylabel = z ? "dynamic F_z [N]" : "dynamic F_x [N]";
    plot.extra = "set xrange [" + num(-kBefore_m) + ":" + num(kAfter_m) + "]";
    for (std::size_t s = 0; s < runs.size(); ++s) {
      const std::string c = std::string(q) + "_" + speed_key(kSpeeds_m_s[s]) + "_N";
      const auto values = d.table.column(c);
      const double peak = *std::max_element(values.begin(), values.end());
      plot.curves.push_back(
          {"1:(column('" + c + "'))",
           speed_key(kSpeeds_m_s[s]) + " m/s (peak " + output::fixed_text(peak, 0) + " N)",
           styles[s], false, false, false, ""});
    }
    d.plots.push_back(plot);
  }
  d.rows = 2;
  d.notes.push_back(
      "The cleat passes the contact point in L / v = 4, 2, 1 ms: shorter than the period of the "
      "first Case II resonance (about 88 Hz, 11 ms), so the peak F_z falls with speed, with the "
      "impulse k h L / v, while the free ringing after the cleat carries the tire's resonances.");
  return d;
}

void add_speeds(std::vector<FigureSpec>& out) {
  FigureSpec f;
  f.id = "R.1";
  f.chapter = kRoadInputChapter;
  f.caption =
      "The cleat test (Section 7.3.2), Case II: the dynamic axle forces of the default tire on a "
      "10 mm x 20 mm rectangular cleat at 5, 10 and 20 m/s, point contact";
  f.panel = "over the distance travelled, so that the three speeds overlay";
  f.settings = cleat_settings();
  f.compute = speeds_data;
  f.checks.push_back(
      {"the impulse of F_z over the record is the static Case II stiffness times "
       "the cleat's area over the speed, k h L / v (Eq. 7.17 at ω → 0, k from the modal sums of "
       "Eq. 6.13f)",
       [](const DataTable& t, const DataLookup&, const TireParams& p) {
         return impulse_check(t, p);
       }});
  f.checks.push_back(
      {"no force on the axle before the cleat reaches the contact point",
       [](const DataTable& t, const DataLookup&, const TireParams&) { return at_rest_check(t); }});
  out.push_back(std::move(f));
}

// ---- R.2: point contact against enveloping ------------------------------------------------------

FigureData envelope_data(const TireParams& p) {
  const RoadProfile road = the_cleat();
  CleatOptions o;
  o.speed_m_s = kPatchSpeed_m_s;
  o.f_max_hz = kPatchFmax_Hz;
  o.max_samples = kPatchMaxSamples;
  DirectOptions direct;
  direct.grid = kPatchGrid;
  direct.damping = relative_damping(p);
  direct.pressure = o.frf.pressure;
  const ContactPatch patch = contact_patch_from_load(p, o.Omega_rad_s(p), kPatchLoad_N);
  const CleatResponse point = cleat_point_contact_direct(p, road, o, direct);
  const CleatResponse env = cleat_patch_contact(p, road, o, direct, patch);
  if (!point.finite || !env.finite) throw std::runtime_error("a Case II function is not finite");
  // the patch's extent ahead of and behind the contact point, x_i = -(R + tau) sin psi_i
  const double ahead_m = (p.R + p.tau) * std::sin(-patch.phi_f_rad);
  const double behind_m = (p.R + p.tau) * std::sin(patch.phi_r_rad);
  const double v = kPatchSpeed_m_s;
  const double before_m = kBefore_m + ahead_m;  // the patch meets the cleat ahead_m earlier
  const std::size_t ip = first_sample(point, v, before_m), ie = first_sample(env, v, before_m);
  FigureData d;
  d.table.columns = {"x_point_m",     "Fz_point_N",    "Fx_point_N", "road_m",
                     "x_patch_m",     "Fz_patch_N",    "Fx_patch_N", "road_patch_mean_m",
                     "patch_ahead_m", "patch_behind_m"};
  for (std::size_t k = 0; ip + k < point.t_s.size() && ie + k < env.t_s.size(); ++k) {
    const double xp = v * (point.t_s[ip + k] - point.grid.t_arrival_s);
    const double xe = v * (env.t_s[ie + k] - env.grid.t_arrival_s);
    if (xp > kAfter_m && xe > kAfter_m) break;
    // the road under the patch's cells, averaged over the patch: the geometric envelope
    d.table.add_row({xp, point.Fz_N[ip + k], point.Fx_N[ip + k], point.road_m[ip + k], xe,
                     env.Fz_N[ie + k], env.Fx_N[ie + k], cleat_mean_m(xe - behind_m, xe + ahead_m),
                     ahead_m, behind_m});
  }
  const std::string xr = "set xrange [" + num(-before_m) + ":0.6]";
  for (const char* q : {"Fz", "Fx"}) {
    Plot plot;
    const bool z = std::string(q) == "Fz";
    plot.title = z ? "vertical force F_z on the axle" : "longitudinal force F_x on the axle";
    plot.xlabel = "distance travelled since the cleat reached the contact point [m]";
    plot.ylabel = z ? "dynamic F_z [N]" : "dynamic F_x [N]";
    plot.extra = xr + "";
    const std::string cp = std::string(q) + "_point_N", ce = std::string(q) + "_patch_N";
    const double pp = checks::max_abs(d.table.column(cp));
    const double pe = checks::max_abs(d.table.column(ce));
    plot.curves.push_back({"(column('x_point_m')):(column('" + cp + "'))",
                           "point contact (max |F| " + output::fixed_text(pp, 0) + " N)", 1, false,
                           false, false, ""});
    plot.curves.push_back(
        {"(column('x_patch_m')):(column('" + ce + "'))",
         "enveloping, patch of 3000 N (max |F| " + output::fixed_text(pe, 0) + " N)", 2, false,
         false, false, ""});
    d.plots.push_back(plot);
  }
  Plot road_plot;
  road_plot.title = "road height";
  road_plot.xlabel = "distance travelled since the cleat reached the contact point [m]";
  road_plot.ylabel = "road height [mm]";
  road_plot.extra = xr + "\nset yrange [-1:12]";
  road_plot.wide_y_range = "the cleat is 10 mm high; the range shows it whole with the level road";
  road_plot.curves.push_back({"(column('x_point_m')):(1e3*column('road_m'))",
                              "under the contact point", 1, false, false, false, ""});
  road_plot.curves.push_back({"(column('x_patch_m')):(1e3*column('road_patch_mean_m'))",
                              "averaged over the contact patch (enveloped)", 2, false, false, false,
                              ""});
  d.plots.push_back(road_plot);
  d.rows = 3;
  d.notes.push_back(
      "The static contact patch of 3000 N reaches " + output::fixed_text(1e3 * ahead_m, 1) +
      " mm ahead of and " + output::fixed_text(1e3 * behind_m, 1) +
      " mm behind the contact point (Ch. 5, at Omega = v / R); point contact on the "
      "same model (direct solver, grid " +
      std::to_string(kPatchGrid) + ", relative damping), f_max = " +
      output::fixed_text(kPatchFmax_Hz, 0) + " Hz for both; records of " +
      std::to_string(env.grid.samples) + " samples, their last tenth below " +
      output::number_text(std::max(point.grid.settle_residual, env.grid.settle_residual), 2) +
      " of the peak. The enveloped forces step as the cleat passes the patch's "
      "cells, 9.9 mm apart (at 10 m/s about 1 kHz, the band limit).");
  return d;
}

// The first distance at which |F| exceeds a fraction of its peak.
double onset_m(const std::vector<double>& x, const std::vector<double>& F, double fraction) {
  const double peak = checks::max_abs(F);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (std::abs(F[i]) > fraction * peak) return x[i];
  }
  return NAN;
}

void add_envelope(std::vector<FigureSpec>& out) {
  FigureSpec f;
  f.id = "R.2";
  f.chapter = kRoadInputChapter;
  f.caption =
      "Point contact against enveloping (Section 9.2): the 10 mm x 20 mm cleat at 10 m/s, Case "
      "II, on the direct solver's model with the static contact patch of 3000 N";
  f.settings = {{"case", "II (fixed axle, Table 7.1)"},
                {"ring", "extensible, direct solver (grid " + std::to_string(kPatchGrid) +
                             "), relative damping"},
                {"road", "rectangular cleat 10 mm high, 20 mm long, sharp edges, 10 m/s"},
                {"contact", "point; patch of the static load 3000 N (tread springs k2, kt = k2)"},
                {"f_max", "1000 Hz (5 mm road samples)"}};
  f.compute = envelope_data;
  f.checks.push_back(
      {"the enveloped peak F_z is below the point-contact peak: the cleat is shorter than the "
       "patch, which spreads it",
       [](const DataTable& t, const DataLookup&, const TireParams&) {
         const double pp = checks::max_abs(t.column("Fz_point_N"));
         const double pe = checks::max_abs(t.column("Fz_patch_N"));
         const double patch = t.column("patch_ahead_m").at(0) + t.column("patch_behind_m").at(0);
         const bool shorter = kCleatLength_m < patch;
         return CheckResult{shorter && pe < pp, "max |F_z| " + num(pe) + " N enveloped, " +
                                                    num(pp) + " N point; patch " +
                                                    num(1e3 * patch) + " mm, cleat " +
                                                    num(1e3 * kCleatLength_m) + " mm"};
       }});
  f.checks.push_back(
      {"the enveloped F_z begins when the cleat meets the patch's front edge, the point-contact "
       "F_z "
       "when it meets the contact point",
       [](const DataTable& t, const DataLookup&, const TireParams& p) {
         // 5 % of the peak is reached while the cleat enters the first cell it meets: within the
         // cleat's length and one cell (2 pi (R + tau) / grid) after the edge
         constexpr double kOnsetFraction = 0.05;
         const double cell = 2.0 * kPi * (p.R + p.tau) / kPatchGrid;
         const double ahead = t.column("patch_ahead_m").at(0);
         const double xe = onset_m(t.column("x_patch_m"), t.column("Fz_patch_N"), kOnsetFraction);
         const double xp = onset_m(t.column("x_point_m"), t.column("Fz_point_N"), kOnsetFraction);
         const bool ok = xe >= -ahead - cell && xe <= -ahead + kCleatLength_m + cell &&
                         xp >= -cell && xp <= kCleatLength_m + cell;
         return CheckResult{ok, "5 % of the peak at " + num(1e3 * xe) + " mm (front edge at " +
                                    num(-1e3 * ahead) + " mm), point contact at " + num(1e3 * xp) +
                                    " mm; allowed: the cleat's " + num(1e3 * kCleatLength_m) +
                                    " mm and a cell of " + num(1e3 * cell) + " mm after the edge"};
       }});
  out.push_back(std::move(f));
}

// ---- R.3, R.4: ISO 8608 classes B and C
// ----------------------------------------------------------

IsoRoadSpec iso_spec(char c) {
  IsoRoadSpec s;
  s.road_class = c;
  s.n_max_cycles_per_m = kPsdNmax_cycles_per_m;
  return s;
}

RoadForcePsd iso_psd(const TireParams& p, char c) {
  CleatOptions o;
  o.speed_m_s = kPsdSpeed_m_s;
  RoadForcePsd r = random_road_force_psd(p, o, iso_spec(c), kPsdPointsPerDecade);
  if (!r.finite) throw std::runtime_error("a Case II function is not finite");
  return r;
}

std::vector<std::pair<std::string, std::string>> psd_settings() {
  return {{"case", "II (fixed axle, Table 7.1), point contact, modal n-series"},
          {"road",
           "ISO 8608 classes B and C, G_d(n) = G_d(n0) (n / n0)^-2, "
           "0.011 .. 5 cycles/m"},
          {"speed", "20 m/s: 0.22 .. 100 Hz"},
          {"PSD", "one-sided, S_F(f) = |H_β(2π f)|^2 G_d(f / v) / v"}};
}

const char* const kClasses = "BC";
// Plain numbers on the frequency axes, 1-2-5 steps (Hz below, rad/s above).
const std::string kHzTics =
    "set xtics (0.2, 0.5, 1, 2, 5, 10, 20, 50, 100)\nset format x '%g'\n"
    "set x2tics (1, 2, 5, 10, 20, 50, 100, 200, 500)\nset format x2 '%g'\n";

// three significant digits, without an exponent from 100 up
std::string rms_text(double v, const char* unit) {
  return (std::abs(v) >= 100.0 ? output::fixed_text(v, 0) : output::number_text(v, 3)) + " " + unit;
}

FigureData psd_data(const TireParams& p) {
  const RoadForcePsd b = iso_psd(p, 'B'), c = iso_psd(p, 'C');
  FigureData d;
  d.table.columns = {"f_hz",     "omega_rad_s", "road_B_psd", "Fz_B_psd",
                     "Fx_B_psd", "road_C_psd",  "Fz_C_psd",   "Fx_C_psd"};
  for (const char* k : {"road_B_psd", "road_C_psd"}) d.table.units.emplace_back(k, "m^2/Hz");
  for (const char* k : {"Fz_B_psd", "Fx_B_psd", "Fz_C_psd", "Fx_C_psd"}) {
    d.table.units.emplace_back(k, "N^2/Hz");
  }
  for (std::size_t i = 0; i < b.f_hz.size(); ++i) {
    if (std::abs(b.f_hz[i] - c.f_hz[i]) > 1e-12 * b.f_hz[i]) {
      throw std::runtime_error("the PSD grids of the classes differ");
    }
    d.table.add_row({b.f_hz[i], 2.0 * kPi * b.f_hz[i], b.road_m2_per_hz[i], b.Fz_N2_per_hz[i],
                     b.Fx_N2_per_hz[i], c.road_m2_per_hz[i], c.Fz_N2_per_hz[i], c.Fx_N2_per_hz[i]});
  }
  for (const char* q : {"Fz", "Fx"}) {
    const bool z = std::string(q) == "Fz";
    Plot plot;
    plot.title = z ? "vertical force F_z on the axle" : "longitudinal force F_x on the axle";
    plot.xlabel = "frequency f [Hz]";
    plot.ylabel = std::string(z ? "PSD of F_z" : "PSD of F_x") + " [N^2/Hz]";
    plot.logx = true;
    plot.logy = true;
    plot.extra = "set xrange [0.2:100]\nset format y '10^{%T}'\n" + kHzTics +
                 "set logscale x2\nset x2range [" + output::number_text(2 * kPi * 0.2, 17) + ":" +
                 output::number_text(2 * kPi * 100, 17) +
                 "]\nset x2label 'angular frequency ω [rad/s]'";
    for (int k = 0; k < 2; ++k) {
      const RoadForcePsd& r = k == 0 ? b : c;
      const double rms = z ? r.Fz_rms_N : r.Fx_rms_N;
      plot.curves.push_back({"1:(column('" + std::string(q) + "_" + kClasses[k] + "_psd'))",
                             std::string("class ") + kClasses[k] + ", RMS " + rms_text(rms, "N"),
                             k + 1, false, false, false, ""});
    }
    d.plots.push_back(plot);
  }
  d.rows = 2;
  d.notes.push_back("Road RMS " + rms_text(b.road_rms_m * 1e3, "mm") + " (class B), " +
                    rms_text(c.road_rms_m * 1e3, "mm") +
                    " (class C) over 0.011 .. 5 cycles/m; the RMS in the key integrate the PSD "
                    "over the band (trapezoidal rule). The long waves dominate F_z, on the static "
                    "Case II stiffness.");
  return d;
}

// int S df by the trapezoidal rule on the table's grid
double mean_square(const DataTable& t, const std::string& c) {
  const auto f = t.column("f_hz");
  const auto S = t.column(c);
  double m = 0.0;
  for (std::size_t i = 1; i < f.size(); ++i) m += 0.5 * (S[i] + S[i - 1]) * (f[i] - f[i - 1]);
  return m;
}

void add_psd(std::vector<FigureSpec>& out) {
  FigureSpec f;
  f.id = "R.3";
  f.chapter = kRoadInputChapter;
  f.caption =
      "Random road input: the PSD of the dynamic axle forces F_z and F_x for ISO 8608 classes B "
      "and C at 20 m/s, Case II, point contact";
  f.settings = psd_settings();
  f.compute = psd_data;
  f.checks.push_back(
      {"class C gives twice the RMS of class B (ISO 8608: G_d steps by 4 per class, the model "
       "is linear)",
       [](const DataTable& t, const DataLookup&, const TireParams&) {
         // the same grid and transfer functions: the ratio is exact up to rounding
         constexpr double kTolClassRatio = 1e-9;
         bool ok = true;
         std::string detail;
         for (const char* q : {"road", "Fz", "Fx"}) {
           const double ratio = std::sqrt(mean_square(t, std::string(q) + "_C_psd") /
                                          mean_square(t, std::string(q) + "_B_psd"));
           ok = ok && std::abs(ratio - 2.0) < kTolClassRatio;
           detail +=
               (detail.empty() ? "" : ", ") + std::string(q) + " " + output::number_text(ratio, 12);
         }
         return CheckResult{ok, "RMS C / B: " + detail + "; limit 2 ± " + num(kTolClassRatio)};
       }});
  f.checks.push_back(
      {"at the lowest frequency the F_z PSD is k^2 times the road's: the tire on its static "
       "Case II stiffness (k from the modal sums of Eq. 6.13f)",
       [](const DataTable& t, const DataLookup&, const TireParams& p) {
         // at 0.22 Hz (omega / omega_1)^2 ~ 1e-5 below the first Case II resonance; the 100
         // modes and tail of the synthesis against the sums to n = 20000 agree to 1e-7
         constexpr double kTolStatic = 1e-3;
         constexpr int kOrders = 20000;
         const double k = case2_static_stiffness_N_per_m(p, kPsdSpeed_m_s / p.R, kOrders);
         const double ratio = t.column("Fz_B_psd").at(0) / (k * k * t.column("road_B_psd").at(0));
         return CheckResult{std::abs(ratio - 1.0) < kTolStatic,
                            "S_Fz / (k^2 G_z) = " + output::number_text(ratio, 8) + " at " +
                                num(t.column("f_hz").at(0)) + " Hz, k = " + num(k) +
                                " N/m; limit " + num(kTolStatic)};
       }});
  out.push_back(std::move(f));
}

FigureData bands_data(const TireParams& p) {
  const RoadForcePsd b = iso_psd(p, 'B'), c = iso_psd(p, 'C');
  const auto bb = third_octave_rms(b), bc = third_octave_rms(c);
  if (bb.size() != bc.size()) throw std::runtime_error("the band grids of the classes differ");
  FigureData d;
  d.table.columns = {"f_center_hz",  "f_lo_hz",      "f_hi_hz",     "road_B_m", "Fz_B_N",
                     "Fx_B_N",       "road_C_m",     "Fz_C_N",      "Fx_C_N",   "Fz_B_total_N",
                     "Fz_C_total_N", "Fx_B_total_N", "Fx_C_total_N"};
  for (std::size_t i = 0; i < bb.size(); ++i) {
    d.table.add_row({bb[i].f_center_hz, bb[i].f_lo_hz, bb[i].f_hi_hz, bb[i].road_rms_m,
                     bb[i].Fz_rms_N, bb[i].Fx_rms_N, bc[i].road_rms_m, bc[i].Fz_rms_N,
                     bc[i].Fx_rms_N, b.Fz_rms_N, c.Fz_rms_N, b.Fx_rms_N, c.Fx_rms_N});
  }
  for (const char* q : {"Fz", "Fx"}) {
    const bool z = std::string(q) == "Fz";
    Plot plot;
    plot.title = z ? "vertical force F_z on the axle" : "longitudinal force F_x on the axle";
    plot.xlabel = "1/3-octave band centre frequency f [Hz]";
    plot.ylabel = std::string(z ? "band RMS of F_z" : "band RMS of F_x") + " [N]";
    plot.logx = true;
    plot.logy = true;
    plot.extra = "set xrange [0.15:130]\nset format y '10^{%T}'\n" + kHzTics +
                 "set logscale x2\nset x2range [" + output::number_text(2 * kPi * 0.15, 17) + ":" +
                 output::number_text(2 * kPi * 130, 17) +
                 "]\nset x2label 'angular frequency ω [rad/s]'";
    for (int k = 0; k < 2; ++k) {
      const RoadForcePsd& r = k == 0 ? b : c;
      const double rms = z ? r.Fz_rms_N : r.Fx_rms_N;
      Curve cv{"1:(column('" + std::string(q) + "_" + kClasses[k] + "_N'))",
               std::string("class ") + kClasses[k] + ", total RMS " + rms_text(rms, "N"),
               k + 1,
               false,
               false,
               false,
               ""};
      cv.with = "histeps";
      plot.curves.push_back(cv);
    }
    d.plots.push_back(plot);
  }
  d.rows = 2;
  return d;
}

void add_bands(std::vector<FigureSpec>& out) {
  FigureSpec f;
  f.id = "R.4";
  f.chapter = kRoadInputChapter;
  f.caption =
      "Random road input: the 1/3-octave band RMS of F_z and F_x for ISO 8608 classes B and C at "
      "20 m/s (bands 1000 · 2^(k/3) Hz), Case II, point contact";
  f.settings = psd_settings();
  f.compute = bands_data;
  f.checks.push_back(
      {"the bands add up to the total: the sum of the band mean squares is the mean square of "
       "the PSD",
       [](const DataTable& t, const DataLookup&, const TireParams&) {
         // every grid interval counts in one band: equal up to rounding
         constexpr double kTolBandSum = 1e-9;
         bool ok = true;
         std::string detail;
         for (const char* q : {"Fz_B", "Fz_C", "Fx_B", "Fx_C"}) {
           double m = 0.0;
           for (double r : t.column(std::string(q) + "_N")) m += r * r;
           const double total = t.column(std::string(q) + "_total_N").at(0);
           const double err = std::abs(std::sqrt(m) - total) / total;
           ok = ok && err < kTolBandSum;
           detail += (detail.empty() ? "" : ", ") + std::string(q) + " " + num(err);
         }
         return CheckResult{ok, "relative difference " + detail + "; limit " + num(kTolBandSum)};
       }});
  f.checks.push_back(
      {"class C gives twice the band RMS of class B in every band",
       [](const DataTable& t, const DataLookup&, const TireParams&) {
         constexpr double kTolClassRatio = 1e-9;  // linear, the same grid: exact up to rounding
         double worst = 0.0;
         for (const char* q : {"road", "Fz", "Fx"}) {
           const auto b = t.column(std::string(q) + "_B_" + (q[0] == 'r' ? "m" : "N"));
           const auto c = t.column(std::string(q) + "_C_" + (q[0] == 'r' ? "m" : "N"));
           for (std::size_t i = 0; i < b.size(); ++i) {
             if (b[i] > 0) worst = std::max(worst, std::abs(c[i] / b[i] - 2.0));
           }
         }
         return CheckResult{worst < kTolClassRatio, "largest |C / B - 2| " + num(worst) + " over " +
                                                        std::to_string(t.rows.size()) +
                                                        " bands; limit " + num(kTolClassRatio)};
       }});
  out.push_back(std::move(f));
}

}  // namespace

void add_road_input_figures(std::vector<FigureSpec>& out) {
  add_speeds(out);
  add_envelope(out);
  add_psd(out);
  add_bands(out);
}

}  // namespace ringtire::report
