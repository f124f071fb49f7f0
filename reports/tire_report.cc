#include "reports/tire_report.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <kainjow/mustache.hpp>
#include <limits>
#include <numbers>

#include "reports/checks.h"
#include "reports/embedded.h"
#include "reports/mode_shapes.h"
#include "reports/render.h"
#include "reports/report.h"
#include "ringtire/version.h"
#include "sweeps/files.h"
#include <ringtire/contact.h>
#include <ringtire/frf_functions.h>
#include <ringtire/modes.h>
#include <ringtire/sweep/memory.h>
#include <ringtire/table.h>

namespace ringtire::report {
namespace fs = std::filesystem;
namespace mu = kainjow::mustache;

namespace {

using Clock = std::chrono::steady_clock;
using checks::num;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTwoPi = 2.0 * std::numbers::pi;
/// Orders n = 0 .. kOrders - 1 of the frequency figures and the rim-fixed table (as Fig. 3.6,
/// whose panels are n = 1..6, and Table 8.1, n = 0..6).
constexpr int kOrders = 6;
/// The influence plots span this factor below and above the tire's own value (a factor of 16
/// overall: about the spread of the thesis's ranges around Table 3.1 in Figs. 3.1-3.4).
constexpr double kInfluenceSpan = 4.0;
/// Road speed up to which the natural frequencies are drawn at least [km/h].
constexpr double kSpeedAxisMinKmh = 200.0;
/// The transfer functions' frequency grid [Hz]: beyond the first few ring resonances of a car
/// tire (80 .. 250 Hz in Chs. 6-8), at 0.5 Hz steps (a tenth of the half-power width of a
/// resonance at 50 Hz with lambda = 0.05).
constexpr double kFrfFirstHz = 1.0;
constexpr double kFrfLastHz = 300.0;
constexpr int kFrfPoints = 599;
/// A local maximum of |H| is a resonance when it stands this factor above the valleys on either
/// side (not a hump of the background).
constexpr double kResonanceProminence = 1.2;
/// Relative step of the load (or deflection) for the tangent vertical stiffness (a central
/// difference: its error, about (step)^2 times the curvature of Fz(d0), is below 0.1 %).
constexpr double kStiffnessStep = 0.02;

const char* kSpeedLabel = "rotating speed Ω [rad/s]";
const char* kOmegaLabel = "natural frequency |ω_{ni}| [rad/s]";

std::string tag(std::size_t t) { return "t" + std::to_string(t + 1); }

/// A text for gnuplot's enhanced mode, shown as written (no sub- or superscripts).
std::string gp_literal(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '_' || c == '^' || c == '{' || c == '}' || c == '@' || c == '&' || c == '~') {
      out += '\\';
    }
    out += c;
  }
  return out;
}

std::string speed_label(double v, bool km_h) {
  return km_h ? num(v) + " km/h" : "Ω = " + num(v) + " rad/s";
}

/// A speed in a column name: 60kmh, 50p5rads.
std::string speed_key(double v, bool km_h) {
  std::string s = output::number_text(v, 6);
  std::replace(s.begin(), s.end(), '.', 'p');
  return s + (km_h ? "kmh" : "rads");
}

ModeOptions mode_options(WheelType wheel, RingType ring = RingType::inextensible) {
  ModeOptions o;
  o.ring = ring;
  o.wheel = wheel;
  return o;
}

double root_or_nan(const TireParams& p, const ModeOptions& o, int n, double Omega, Branch branch) {
  const auto r = find_root(p, o, n, Omega, FrequencySet::low, branch);
  return r ? r->omega_rad_s : kNaN;
}

/// The legend entries that name the tires by their line style (two tires only).
void add_tire_keys(Plot& plot, const std::vector<ReportTire>& tires) {
  if (tires.size() < 2) return;
  for (std::size_t t = 0; t < tires.size(); ++t) {
    Curve c;
    c.key_only = true;
    c.thin = true;
    c.dashed = t == 1;
    c.title = gp_literal(tires[t].name) + (t == 0 ? " (solid)" : " (dashed)");
    plot.curves.push_back(c);
  }
}

/// What the key of a cell of a 2 x 2 multiplot shows: nothing (the top row), the curves (orders,
/// speeds: bottom left, and bottom right for one tire) or the tires' line styles (bottom right
/// of a comparison). One key per meaning, so that it stays short beneath its cell.
enum class KeyCell { none, curves, tires };
KeyCell key_cell(std::size_t cell, std::size_t tires) {
  if (cell < 2) return KeyCell::none;
  return cell == 3 && tires > 1 ? KeyCell::tires : KeyCell::curves;
}
void finish_key_cell(Plot& p, KeyCell key, const std::vector<ReportTire>& tires) {
  if (key == KeyCell::none) p.extra += "\nunset key";
  // two rows of key beneath the axis label (gnuplot's automatic margin lets them touch it)
  if (key != KeyCell::none) p.extra += "\nset bmargin 7.5";
  if (key == KeyCell::curves) p.extra += "\nset key maxcols 3";
  if (key == KeyCell::tires) add_tire_keys(p, tires);
}

/// "solid: A; dashed: B" for a figure's notes.
std::string line_styles(const std::vector<ReportTire>& tires) {
  if (tires.size() < 2) return "";
  return "Solid lines: " + tires[0].name + "; dashed lines: " + tires[1].name + ".";
}

/// The plot cell's abscissa range: the data's ends.
std::string xrange(double lo, double hi) {
  return "set xrange [" + output::number_text(lo, 10) + ":" + output::number_text(hi, 10) + "]";
}

// ---- natural frequencies vs speed (Fig. 3.6) ----------------------------------------------------

TireFigure speed_figure(const TireReportOptions& o) {
  // the road speed of at least kSpeedAxisMinKmh and a quarter beyond the fastest given speed
  const double fastest = *std::max_element(o.speeds.begin(), o.speeds.end());
  double top = 0.0;
  for (const auto& tire : o.tires) {
    const double slowest_top = report_Omega_rad_s(tire.params, kSpeedAxisMinKmh, true);
    top = std::max(
        {top, slowest_top, report_Omega_rad_s(tire.params, 1.25 * fastest, o.speeds_km_h)});
  }
  top = 10.0 * std::ceil(top / 10.0);
  const std::vector<double> Omega = linspace(0.0, top, 101);
  TireFigure f;
  f.id = "speed";
  f.title = "Natural frequencies vs rotating speed, fixed and free wheel";
  f.caption =
      "The bifurcation of the natural frequencies ω_ni of the low set by rotation (as Fig. 3.6), "
      "orders n = 0 .. " +
      std::to_string(kOrders - 1) +
      ", rotating frame, in-extensible ring with the follower pressure term, Ω = 0 .. " + num(top) +
      " rad/s (" + std::string(o.speeds_km_h ? "at least " : "") + num(kSpeedAxisMinKmh) +
      " km/h at v = Ω (R + τ)). Left: the forward (+) branch; right: "
      "the backward (−) branch as |ω|. Top: free wheel (x, z, θ_r free); bottom: fixed wheel.";
  DataTable& tb = f.data.table;
  tb.columns = {"Omega_rad_s"};
  const WheelType wheels[2] = {WheelType::free, WheelType::fixed};
  const Branch branches[2] = {Branch::forward, Branch::backward};
  const auto name = [](WheelType w, int n, Branch b, std::size_t t) {
    return std::string("omega_") + to_string(w) + "_n" + std::to_string(n) + "_" +
           (b == Branch::forward ? "fwd" : "bwd") + "_" + tag(t) + "_rad_s";
  };
  for (std::size_t t = 0; t < o.tires.size(); ++t) {
    for (WheelType w : wheels) {
      for (int n = 0; n < kOrders; ++n) {
        for (Branch b : branches) tb.columns.push_back(name(w, n, b, t));
      }
    }
  }
  tb.rows.resize(Omega.size());
  const long rows = static_cast<long>(Omega.size());
  // Each row is written by one thread: the data are the same for any thread count.
#pragma omp parallel for schedule(static) num_threads(o.threads)
  for (long i = 0; i < rows; ++i) {
    auto& row = tb.rows[static_cast<std::size_t>(i)];
    row.push_back(Omega[static_cast<std::size_t>(i)]);
    for (const auto& tire : o.tires) {
      for (WheelType w : wheels) {
        for (int n = 0; n < kOrders; ++n) {
          for (Branch b : branches) {
            row.push_back(root_or_nan(tire.params, mode_options(w), n,
                                      Omega[static_cast<std::size_t>(i)], b));
          }
        }
      }
    }
  }
  for (WheelType w : wheels) {
    for (Branch b : branches) {
      Plot p;
      p.title = std::string(w == WheelType::free ? "free wheel" : "fixed wheel") + ", " +
                (b == Branch::forward ? "forward (+) branch" : "backward (−) branch, |ω|");
      p.xlabel = kSpeedLabel;
      p.ylabel = kOmegaLabel;
      p.extra = xrange(0.0, top);
      const KeyCell key = key_cell(f.data.plots.size(), o.tires.size());
      for (std::size_t t = 0; t < o.tires.size(); ++t) {
        for (int n = 0; n < kOrders; ++n) {
          Curve c;
          c.using_expr = "1:(abs(column('" + name(w, n, b, t) + "')))";
          c.title = t == 0 && key == KeyCell::curves ? "n = " + std::to_string(n) : "";
          c.style = n + 1;
          c.dashed = t == 1;
          p.curves.push_back(c);
        }
      }
      finish_key_cell(p, key, o.tires);
      f.data.plots.push_back(p);
    }
  }
  f.data.rows = 2;
  f.data.cols = 2;
  if (o.tires.size() > 1) f.data.notes.push_back(line_styles(o.tires));
  for (const auto& tire : o.tires) {
    const double R = tire.params.R + tire.params.tau;
    f.data.notes.push_back(tire.name + ": Ω = 100 rad/s is " + num(100.0 * R * 3.6) +
                           " km/h (R + τ = " + num(R) + " m).");
  }
  return f;
}

// ---- influence of EA, EI, kw/kv (Figs. 3.1-3.4) -------------------------------------------------

TireFigure influence_figure(const TireReportOptions& o) {
  const std::vector<double> scale = logspace(1.0 / kInfluenceSpan, kInfluenceSpan, 49);
  struct Param {
    const char* id;
    const char* title;
    const char* unit;
  };
  const Param params[3] = {
      {"EA", "EA", "N"}, {"EI", "EI", "N m^2"}, {"kw", "k_w and k_v", "N/m^2"}};
  TireFigure f;
  f.id = "influence";
  f.title = "Influence of EA, EI and kw/kv on the rim-fixed natural frequencies";
  f.caption = "The forward natural frequencies of the low set, orders n = 0 .. " +
              std::to_string(kOrders - 1) +
              ", fixed wheel, Ω = 0, extensible ring (finite EA, Eq. 3.2) with the follower "
              "pressure term, as one parameter goes from 1/" +
              num(kInfluenceSpan) + " to " + num(kInfluenceSpan) +
              " times the tire's own value (as Figs. 3.1-3.4 around Table 3.1); kw and kv are "
              "scaled together (kv/kw fixed, as the coupling kv = 0.6 kw of Figs. 3.2/3.3).";
  DataTable& tb = f.data.table;
  tb.columns = {"scale"};
  tb.units = {{"scale", "- (multiple of the tire's own value)"}};
  const auto name = [](const Param& q, int n, std::size_t t) {
    return std::string("omega_") + q.id + "_n" + std::to_string(n) + "_" + tag(t) + "_rad_s";
  };
  for (std::size_t t = 0; t < o.tires.size(); ++t) {
    for (const auto& q : params) {
      for (int n = 0; n < kOrders; ++n) tb.columns.push_back(name(q, n, t));
    }
  }
  tb.rows.resize(scale.size());
  const long rows = static_cast<long>(scale.size());
#pragma omp parallel for schedule(static) num_threads(o.threads)
  for (long i = 0; i < rows; ++i) {
    const double s = scale[static_cast<std::size_t>(i)];
    auto& row = tb.rows[static_cast<std::size_t>(i)];
    row.push_back(s);
    for (const auto& tire : o.tires) {
      for (const auto& q : params) {
        TireParams p = tire.params;
        if (std::string(q.id) == "EA") p.EA *= s;
        if (std::string(q.id) == "EI") p.EI *= s;
        if (std::string(q.id) == "kw") p.kw *= s, p.kv *= s;
        for (int n = 0; n < kOrders; ++n) {
          row.push_back(root_or_nan(p, mode_options(WheelType::fixed, RingType::extensible), n, 0.0,
                                    Branch::forward));
        }
      }
    }
  }
  for (const auto& q : params) {
    Plot p;
    std::string values;
    for (const auto& tire : o.tires) {
      const double v = get_param(tire.params, q.id);
      values += (values.empty() ? "" : "; ") +
                (o.tires.size() > 1 ? gp_literal(tire.name) + ": " : std::string()) +
                num(v / kInfluenceSpan) + " .. " + num(v * kInfluenceSpan) + " " + q.unit;
    }
    // the range of kw (kv goes with it, as the abscissa says)
    p.title = (std::string(q.id) == "kw" ? std::string("k_w") : std::string(q.title)) +
              " varied over " + values;
    p.xlabel = std::string(q.title) + " / the tire's value [-]";
    p.ylabel = kOmegaLabel;
    p.logx = true;
    p.extra = xrange(scale.front(), scale.back());
    static_assert(kInfluenceSpan == 4.0, "the tics below label 1/4 .. 4");
    p.extra += "\nset xtics ('1/4' 0.25, '1/2' 0.5, '1' 1, '2' 2, '4' 4)";
    if (std::string(q.id) != "kw") p.extra += "\nunset key";
    for (std::size_t t = 0; t < o.tires.size(); ++t) {
      for (int n = 0; n < kOrders; ++n) {
        Curve c;
        c.using_expr = "1:'" + name(q, n, t) + "'";
        c.title = t == 0 ? "n = " + std::to_string(n) : "";
        c.style = n + 1;
        c.dashed = t == 1;
        p.curves.push_back(c);
      }
    }
    if (std::string(q.id) == "kw") add_tire_keys(p, o.tires);
    f.data.plots.push_back(p);
  }
  f.data.rows = 3;
  f.data.cols = 1;
  f.data.cell_height = 320;
  if (o.tires.size() > 1) f.data.notes.push_back(line_styles(o.tires));
  return f;
}

// ---- mode shapes (Fig. 3.7) ---------------------------------------------------------------------

/// Every parameter of a tire as an assignment (the base of an engine sweep).
std::vector<Assignment> all_params(const TireParams& p) {
  std::vector<Assignment> out;
  for (const auto& info : param_table()) out.emplace_back(info.key, p.*info.field);
  return out;
}

TireFigure modes_figure(const TireReportOptions& o) {
  TireFigure f;
  f.id = "modes";
  f.title = "Mode shapes of the rim-fixed tire";
  f.caption = "The natural modes n = 0 .. " + std::to_string(kOrders - 1) +
              " of the low set (forward root), fixed wheel, Ω = 0, in-extensible ring (as Fig. "
              "3.7), from the mode_shape quantity of the sweep engine.";
  const ModeOptions opt = mode_options(WheelType::fixed);
  std::vector<FigureData> per_tire;
  for (std::size_t t = 0; t < o.tires.size(); ++t) {
    std::vector<ShapeRequest> req;
    for (int n = 0; n < kOrders; ++n) {
      req.push_back({n, FrequencySet::low, Branch::forward, "n" + std::to_string(n) + "_" + tag(t),
                     "n = " + std::to_string(n)});
    }
    const sweeps::SweepSpec s =
        mode_shape_sweep(kDefaultPreset, all_params(o.tires[t].params), opt, 0.0, req, 181);
    per_tire.push_back(mode_shape_data(sweeps::run_in_memory(s, 1), req, 3, 2));
  }
  f.data = per_tire[0];
  for (std::size_t t = 1; t < per_tire.size(); ++t) {
    const DataTable& b = per_tire[t].table;
    for (std::size_t c = 1; c < b.columns.size(); ++c) f.data.table.columns.push_back(b.columns[c]);
    for (std::size_t r = 0; r < f.data.table.rows.size(); ++r) {
      for (std::size_t c = 1; c < b.columns.size(); ++c) {
        f.data.table.rows[r].push_back(b.rows[r][c]);
      }
    }
    for (std::size_t k = 0; k < f.data.plots.size(); ++k) {
      Curve ring = per_tire[t].plots[k].curves.at(1);  // the deformed ring
      ring.dashed = true;
      f.data.plots[k].curves.push_back(ring);
    }
  }
  for (int n = 0; n < kOrders; ++n) {
    std::string title = "n = " + std::to_string(n) + ", ω = ";
    for (std::size_t t = 0; t < o.tires.size(); ++t) {
      const double w = root_or_nan(o.tires[t].params, opt, n, 0.0, Branch::forward);
      title += (t == 0 ? "" : " / ") + num(std::abs(w));
    }
    f.data.plots[static_cast<std::size_t>(n)].title = title + " rad/s";
  }
  if (o.tires.size() > 1) {
    f.data.notes.push_back(
        line_styles(o.tires) + " The arrows belong to " + o.tires[0].name +
        "; the cell titles give ω of both (solid / dashed). The in-extensible ring's mode of "
        "order n has the shape cos nθ whatever the tire (Eq. 3.22), so the two rings overlie: "
        "the tires differ in the frequencies.");
  }
  return f;
}

// ---- transfer functions (Chs. 6, 7) -------------------------------------------------------------

/// The functions of the report: the free system's radial point receptance at the contact point
/// and the first function of each boundary case.
struct FrfChoice {
  const char* name;
  const char* title;
};
constexpr FrfChoice kFunctions[4] = {
    {"H22", "free system: H_{22} = w / p_w at the contact point (Eq. 6.12)"},
    {"Ha1", "Case I: H_{α1} = Z / W, axle free (Eq. 7.15)"},
    {"Hb1", "Case II: H_{β1} = F_z / W, axle fixed (Eq. 7.17)"},
    {"Hg1", "Case III: H_{γ1} = Z / F_z, contact point fixed (Eq. 7.20)"}};

FrfOptions frf_options(double Omega_rad_s) {
  FrfOptions fo;  // the thesis's model: in-extensible ring, Eq. (4.9) damping, N = 100 + tail
  fo.Omega_rad_s = Omega_rad_s;
  return fo;
}

/// |F| of one function over a grid of omega [rad/s] (NaN at a singular point).
std::vector<double> frf_magnitude(const FrfModel& model, const FunctionInfo* fn,
                                  const std::vector<double>& omega) {
  FrfWorkspace ws(model);
  std::vector<double> out(omega.size(), kNaN);
  const FunctionInfo* fns[1] = {fn};
  cdouble value[1];
  for (std::size_t i = 0; i < omega.size(); ++i) {
    if (evaluate_named(model, ws, omega[i], fns, Quantity::receptance, value)) {
      out[i] = std::abs(value[0]);
    }
  }
  return out;
}

struct Resonance {
  double omega_rad_s = kNaN;
  double zeta = kNaN;  ///< half-power damping ratio (omega2 - omega1) / (2 omega_r) [-]
};

/// The index of the first resonance of a sampled |F|: the lowest local maximum whose
/// topographic prominence is at least `factor`, i.e. that stands `factor` above the higher of the
/// two lowest points between it and the nearest higher sample on either side (or the grid's end).
/// Unlike the nearest valleys, this keeps the larger peak of a pair split by rotation.
std::optional<std::size_t> first_prominent_peak(const std::vector<double>& m, double factor) {
  for (std::size_t i = 1; i + 1 < m.size(); ++i) {
    if (!(std::isfinite(m[i]) && m[i] > m[i - 1] && m[i] >= m[i + 1])) continue;
    double left = m[i], right = m[i];
    for (std::size_t k = i; k-- > 0 && !(m[k] > m[i]);) {
      if (std::isfinite(m[k])) left = std::min(left, m[k]);
    }
    for (std::size_t k = i + 1; k < m.size() && !(m[k] > m[i]); ++k) {
      if (std::isfinite(m[k])) right = std::min(right, m[k]);
    }
    if (m[i] >= factor * std::max(left, right)) return i;
  }
  return std::nullopt;
}

/// The first resonance of |F| on the grid, refined on a fine grid around it, and its damping
/// ratio from the half-power bandwidth (the single-degree-of-freedom estimate). No damping ratio
/// when another peak lies within the half-power band (overlapping resonances, such as the pair
/// that rotation splits) or the band is not within +-30 % of the peak.
Resonance first_resonance(const FrfModel& model, const FunctionInfo* fn,
                          const std::vector<double>& omega, const std::vector<double>& mag) {
  Resonance r;
  const auto peak = first_prominent_peak(mag, kResonanceProminence);
  if (!peak) return r;
  const double w0 = omega[*peak];
  // steps of 0.05 % of the peak's frequency over +-30 %: the half-power points of a damping
  // ratio up to 0.25 lie inside
  const std::vector<double> fine = linspace(0.7 * w0, 1.3 * w0, 1201);
  const std::vector<double> m = frf_magnitude(model, fn, fine);
  std::size_t i = fine.size() / 2;  // at w0; climb to the local maximum
  while (i + 1 < m.size() && m[i + 1] > m[i]) ++i;
  while (i > 0 && m[i - 1] > m[i]) --i;
  if (i == 0 || i + 1 == m.size() || !std::isfinite(m[i])) return r;
  r.omega_rad_s = fine[i];
  const double half = m[i] / std::sqrt(2.0);
  std::size_t lo = i, hi = i;
  bool overlap = false;
  while (lo > 0 && m[lo] > half) {
    overlap = overlap || m[lo - 1] > m[lo];
    --lo;
  }
  while (hi + 1 < m.size() && m[hi] > half) {
    overlap = overlap || m[hi + 1] > m[hi];
    ++hi;
  }
  if (overlap || m[lo] > half || m[hi] > half) return r;
  const auto cross = [&](std::size_t a, std::size_t b) {  // linear between samples a and b
    return fine[a] + (half - m[a]) * (fine[b] - fine[a]) / (m[b] - m[a]);
  };
  r.zeta = (cross(hi - 1, hi) - cross(lo, lo + 1)) / (2.0 * r.omega_rad_s);
  return r;
}

struct FrfResults {
  TireFigure figure;
  /// [tire][speed][function]
  std::vector<std::vector<std::vector<Resonance>>> first;
};

FrfResults frf_figure(const TireReportOptions& o) {
  FrfResults res;
  TireFigure& f = res.figure;
  f.id = "frf";
  f.title = "Transfer functions of the free system and of Cases I, II, III";
  f.caption =
      "Receptance magnitudes at the contact point G and the wheel centre O (Eqs. 6.12, "
      "7.15-7.22) at the speeds " +
      [&] {
        std::string s;
        for (double v : o.speeds) s += (s.empty() ? "" : ", ") + speed_label(v, o.speeds_km_h);
        return s;
      }() +
      (o.speeds_km_h ? " (Ω = v / (R + τ) per tire)" : "") +
      ", in-extensible ring, damping of Eq. (4.9) with the tire's λ, N = 100 orders and the "
      "tail, f = " +
      num(kFrfFirstHz) + " .. " + num(kFrfLastHz) +
      " Hz (ω = 2π f; the CSV "
      "has both).";
  std::vector<const FunctionInfo*> fns;
  for (const auto& c : kFunctions) fns.push_back(find_function(c.name));
  const std::vector<double> f_hz = linspace(kFrfFirstHz, kFrfLastHz, kFrfPoints);
  std::vector<double> omega(f_hz.size());
  for (std::size_t i = 0; i < f_hz.size(); ++i) omega[i] = kTwoPi * f_hz[i];
  DataTable& tb = f.data.table;
  tb.columns = {"f_hz", "omega_rad_s"};
  const auto name = [&](std::size_t k, std::size_t s, std::size_t t) {
    return std::string(kFunctions[k].name) + "_" + speed_key(o.speeds[s], o.speeds_km_h) + "_" +
           tag(t) + "_abs";
  };
  // the columns of every (tire, speed, function), computed in parallel, each by one thread
  struct Job {
    std::size_t t, s, k;
  };
  std::vector<Job> jobs;
  for (std::size_t t = 0; t < o.tires.size(); ++t) {
    for (std::size_t s = 0; s < o.speeds.size(); ++s) {
      for (std::size_t k = 0; k < fns.size(); ++k) {
        jobs.push_back({t, s, k});
        tb.columns.push_back(name(k, s, t));
        tb.units.emplace_back(name(k, s, t), function_unit(*fns[k], Quantity::receptance));
      }
    }
  }
  std::vector<std::vector<double>> cols(jobs.size());
  std::vector<Resonance> first(jobs.size());
  const long n = static_cast<long>(jobs.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(o.threads)
  for (long j = 0; j < n; ++j) {
    const Job& job = jobs[static_cast<std::size_t>(j)];
    const TireParams& p = o.tires[job.t].params;
    const FrfModel model(p, frf_options(report_Omega_rad_s(p, o.speeds[job.s], o.speeds_km_h)));
    cols[static_cast<std::size_t>(j)] = frf_magnitude(model, fns[job.k], omega);
    first[static_cast<std::size_t>(j)] =
        first_resonance(model, fns[job.k], omega, cols[static_cast<std::size_t>(j)]);
  }
  for (std::size_t i = 0; i < f_hz.size(); ++i) {
    std::vector<double> row = {f_hz[i], omega[i]};
    for (const auto& c : cols) row.push_back(c[i]);
    tb.add_row(std::move(row));
  }
  res.first.assign(o.tires.size(), std::vector<std::vector<Resonance>>(
                                       o.speeds.size(), std::vector<Resonance>(fns.size())));
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    res.first[jobs[j].t][jobs[j].s][jobs[j].k] = first[j];
  }
  for (std::size_t k = 0; k < fns.size(); ++k) {
    Plot p;
    p.title = kFunctions[k].title;
    p.xlabel = "frequency f [Hz]";
    p.ylabel = "|H| [" + function_unit(*fns[k], Quantity::receptance) + "]";
    p.logy = true;
    p.extra = xrange(kFrfFirstHz, kFrfLastHz);
    const KeyCell key = key_cell(k, o.tires.size());
    for (std::size_t t = 0; t < o.tires.size(); ++t) {
      for (std::size_t s = 0; s < o.speeds.size(); ++s) {
        Curve c;
        c.using_expr = "1:'" + name(k, s, t) + "'";
        c.title = t == 0 && key == KeyCell::curves ? speed_label(o.speeds[s], o.speeds_km_h) : "";
        c.style = static_cast<int>(s) + 1;
        c.dashed = t == 1;
        p.curves.push_back(c);
      }
    }
    finish_key_cell(p, key, o.tires);
    f.data.plots.push_back(p);
  }
  f.data.rows = 2;
  f.data.cols = 2;
  if (o.tires.size() > 1) f.data.notes.push_back(line_styles(o.tires));
  return res;
}

// ---- contact (Ch. 5) ----------------------------------------------------------------------------

ContactSolution solve_contact(const TireReportOptions& o, const TireParams& p, double Omega,
                              double scale = 1.0) {
  ContactOptions co;
  co.Omega_rad_s = Omega;
  return o.deflection_m ? solve_contact_deflection(p, co, scale * *o.deflection_m)
                        : solve_contact_load(p, co, scale * o.load_N);
}

struct ContactResults {
  TireFigure figure;
  /// static (Omega = 0) values per tire
  std::vector<double> Fz_N, d0_m, length_m, k_secant_N_per_m, k_tangent_N_per_m;
};

ContactResults contact_figure(const TireReportOptions& o) {
  ContactResults res;
  TireFigure& f = res.figure;
  f.id = "contact";
  f.title = "Contact pressure at the given " + std::string(o.deflection_m ? "deflection" : "load");
  f.caption =
      "The contact pressure q(φ) of the rolling tire on a flat road (Eqs. 5.2, 5.12, "
      "5.15) at " +
      (o.deflection_m ? "the deflection d0 = " + num(*o.deflection_m) + " m"
                      : "the vertical load Fz = " + num(o.load_N) + " N") +
      ", the tread k2 and τ of the tire, N = 100 orders, fixed wheel centre, follower "
      "pressure term; one curve per speed.";
  // every solution of the figure and the summary (per tire: the speeds, then Omega = 0 at the
  // load or deflection scaled by 1 -+ kStiffnessStep), in parallel, each slot by one thread
  const std::size_t per_tire = o.speeds.size() + 2;
  std::vector<ContactSolution> all(o.tires.size() * per_tire);
  const long n_jobs = static_cast<long>(all.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(o.threads)
  for (long j = 0; j < n_jobs; ++j) {
    const std::size_t t = static_cast<std::size_t>(j) / per_tire;
    const std::size_t k = static_cast<std::size_t>(j) % per_tire;
    const TireParams& p = o.tires[t].params;
    all[static_cast<std::size_t>(j)] =
        k < o.speeds.size()
            ? solve_contact(o, p, report_Omega_rad_s(p, o.speeds[k], o.speeds_km_h))
            : solve_contact(o, p, 0.0,
                            k == o.speeds.size() ? 1.0 - kStiffnessStep : 1.0 + kStiffnessStep);
  }
  std::vector<std::vector<ContactSolution>> sol(o.tires.size());
  double phi_max = 0.0;
  for (std::size_t t = 0; t < o.tires.size(); ++t) {
    for (std::size_t k = 0; k < o.speeds.size(); ++k) {
      sol[t].push_back(all[t * per_tire + k]);
      const auto& s = sol[t].back();
      if (s.status == ContactStatus::converged) {
        phi_max = std::max({phi_max, -s.phi_f_rad, s.phi_r_rad});
      } else {
        f.data.notes.push_back(o.tires[t].name + " at " + speed_label(o.speeds[k], o.speeds_km_h) +
                               ": no contact solution (" + s.message + ")");
      }
    }
  }
  if (!(phi_max > 0)) phi_max = 0.1;
  phi_max *= 1.25;  // the patch and a margin of unloaded tread on either side
  DataTable& tb = f.data.table;
  tb.columns = {"phi_deg"};
  const auto name = [&](std::size_t s, std::size_t t) {
    return "q_" + speed_key(o.speeds[s], o.speeds_km_h) + "_" + tag(t) + "_N_per_m";
  };
  constexpr int kPoints = 241;
  std::vector<std::vector<double>> cols;
  for (std::size_t t = 0; t < o.tires.size(); ++t) {
    for (std::size_t s = 0; s < o.speeds.size(); ++s) {
      tb.columns.push_back(name(s, t));
      if (sol[t][s].status == ContactStatus::converged) {
        cols.push_back(contact_profile(sol[t][s], -phi_max, phi_max, kPoints).q_N_per_m);
      } else {
        cols.emplace_back(kPoints, kNaN);
      }
    }
  }
  const std::vector<double> phi = linspace(-phi_max, phi_max, kPoints);
  for (std::size_t i = 0; i < phi.size(); ++i) {
    std::vector<double> row = {phi[i] * 180.0 / std::numbers::pi};
    for (const auto& c : cols) row.push_back(c[i]);
    tb.add_row(std::move(row));
  }
  Plot p;
  p.xlabel = "angle φ from below the wheel centre [deg] (negative: front of the patch)";
  p.ylabel = "contact pressure q [N/m]";
  p.extra = xrange(-phi_max * 180.0 / std::numbers::pi, phi_max * 180.0 / std::numbers::pi);
  for (std::size_t t = 0; t < o.tires.size(); ++t) {
    for (std::size_t s = 0; s < o.speeds.size(); ++s) {
      Curve c;
      c.using_expr = "1:'" + name(s, t) + "'";
      c.title = t == 0 ? speed_label(o.speeds[s], o.speeds_km_h) : "";
      c.style = static_cast<int>(s) + 1;
      c.dashed = t == 1;
      p.curves.push_back(c);
    }
  }
  add_tire_keys(p, o.tires);
  f.data.plots.push_back(p);
  if (o.tires.size() > 1) f.data.notes.insert(f.data.notes.begin(), line_styles(o.tires));
  // the static values and the vertical stiffness (Omega = 0)
  for (std::size_t t = 0; t < o.tires.size(); ++t) {
    const auto zero = std::find(o.speeds.begin(), o.speeds.end(), 0.0);
    const ContactSolution s0 = zero != o.speeds.end()
                                   ? sol[t][static_cast<std::size_t>(zero - o.speeds.begin())]
                                   : solve_contact(o, o.tires[t].params, 0.0);
    const ContactSolution& lo = all[t * per_tire + o.speeds.size()];
    const ContactSolution& hi = all[t * per_tire + o.speeds.size() + 1];
    const bool ok = s0.status == ContactStatus::converged;
    const bool ok2 =
        ok && lo.status == ContactStatus::converged && hi.status == ContactStatus::converged;
    res.Fz_N.push_back(ok ? s0.Fz_N : kNaN);
    res.d0_m.push_back(ok ? s0.d0_m : kNaN);
    res.length_m.push_back(ok ? s0.contact_length_m : kNaN);
    res.k_secant_N_per_m.push_back(ok ? s0.Fz_N / s0.d0_m : kNaN);
    res.k_tangent_N_per_m.push_back(ok2 ? (hi.Fz_N - lo.Fz_N) / (hi.d0_m - lo.d0_m) : kNaN);
  }
  return res;
}

// ---- the summary table --------------------------------------------------------------------------

struct SummaryRow {
  std::string quantity;
  std::string unit;
  std::string column;          ///< CSV column, unit in the name
  std::vector<double> values;  ///< per tire
};

ReportTable summary_table(const TireReportOptions& o, const FrfResults& frf,
                          const ContactResults& contact) {
  std::vector<SummaryRow> rows;
  const std::size_t nt = o.tires.size();
  const auto per_tire = [&](auto fn) {
    std::vector<double> v;
    for (std::size_t t = 0; t < nt; ++t) v.push_back(fn(t));
    return v;
  };
  for (std::size_t s = 0; s < o.speeds.size(); ++s) {
    const std::string sl = speed_label(o.speeds[s], o.speeds_km_h);
    const std::string sk = speed_key(o.speeds[s], o.speeds_km_h);
    for (std::size_t k = 0; k < std::size(kFunctions); ++k) {
      const std::string what = std::string(kFunctions[k].title);
      const std::string fn = kFunctions[k].name;
      const std::string head = what.substr(0, what.find(':'));
      const std::string label = head + " (" + fn + "), first resonance at " + sl;
      auto w = per_tire([&](std::size_t t) { return frf.first[t][s][k].omega_rad_s; });
      auto fz = w;
      for (double& x : fz) x /= kTwoPi;
      rows.push_back({label, "Hz", fn + "_" + sk + "_f1_hz", fz});
      rows.push_back({label, "rad/s", fn + "_" + sk + "_omega1_rad_s", w});
      rows.push_back({head + " (" + fn + "), its half-power damping ratio at " + sl, "-",
                      fn + "_" + sk + "_zeta1",
                      per_tire([&](std::size_t t) { return frf.first[t][s][k].zeta; })});
    }
  }
  const std::string at =
      o.deflection_m ? "at d0 = " + num(*o.deflection_m) + " m" : "at Fz = " + num(o.load_N) + " N";
  rows.push_back({"vertical stiffness Fz / d0 " + at + ", Ω = 0 (secant)", "N/m",
                  "kz_secant_N_per_m", contact.k_secant_N_per_m});
  rows.push_back({"vertical stiffness dFz / dd0 " + at + ", Ω = 0 (tangent)", "N/m",
                  "kz_tangent_N_per_m", contact.k_tangent_N_per_m});
  if (o.deflection_m) {
    rows.push_back({"vertical load " + at + ", Ω = 0", "N", "Fz_N", contact.Fz_N});
  } else {
    rows.push_back({"tire deflection " + at + ", Ω = 0", "m", "d0_m", contact.d0_m});
  }
  rows.push_back({"contact length " + at + ", Ω = 0", "m", "contact_length_m", contact.length_m});
  for (int n = 0; n < kOrders; ++n) {
    const auto w = per_tire([&](std::size_t t) {
      return root_or_nan(o.tires[t].params, mode_options(WheelType::fixed), n, 0.0,
                         Branch::forward);
    });
    auto fz = w;
    for (double& x : fz) x /= kTwoPi;
    const std::string label = "rim-fixed belt frequency, n = " + std::to_string(n) + ", Ω = 0";
    rows.push_back({label, "Hz", "rim_fixed_n" + std::to_string(n) + "_hz", fz});
    rows.push_back({label, "rad/s", "rim_fixed_n" + std::to_string(n) + "_rad_s", w});
  }

  ReportTable t;
  t.id = "summary";
  t.title = nt > 1 ? "Summary: " + o.tires[0].name + " and " + o.tires[1].name +
                         ", and the difference of the second from the first"
                   : "Summary: " + o.tires[0].name;
  t.header = {"quantity", "unit"};
  for (const auto& tire : o.tires) t.header.push_back(tire.name);
  if (nt > 1) t.header.push_back("difference [%]");
  t.data.columns = {"tire"};
  t.data.units = {{"tire", "- (1: the first tire, 2: the second)"}};
  for (const auto& r : rows) {
    std::vector<std::string> cells = {r.quantity, r.unit};
    for (double v : r.values) cells.push_back(std::isfinite(v) ? num(v) : "—");
    if (nt > 1) {
      const double d = 100.0 * (r.values[1] - r.values[0]) / r.values[0];
      cells.push_back(std::isfinite(d) ? output::fixed_text(d, 2) : "—");
    }
    t.cells.push_back(std::move(cells));
    t.data.columns.push_back(r.column);
    if (r.unit == "-") t.data.units.emplace_back(r.column, "-");
  }
  for (std::size_t k = 0; k < nt; ++k) {
    std::vector<double> row = {static_cast<double>(k + 1)};
    for (const auto& r : rows) row.push_back(r.values[k]);
    t.data.add_row(std::move(row));
  }
  t.notes.push_back(
      "The first resonance is the lowest local maximum of |H| on the figure's grid that stands " +
      num(kResonanceProminence) +
      " times above the lowest points between it and the nearest higher values on either side "
      "(its topographic prominence), refined on a grid of 0.05 % of its frequency; its damping "
      "ratio is the half-power bandwidth (ω2 − ω1) / (2 ω_r), the single degree-of-freedom "
      "estimate, — where another peak lies within the half-power band (overlapping resonances, "
      "such as the pair of forward and backward waves that rotation splits). The tangent stiffness "
      "is the central difference over ±" +
      num(100.0 * kStiffnessStep) + " % of the " + (o.deflection_m ? "deflection" : "load") +
      ". The rim-fixed frequencies are the forward roots of the low set, in-extensible ring, "
      "fixed wheel (as Table 8.1).");
  return t;
}

// ---- files --------------------------------------------------------------------------------------

void write_file(const fs::path& p, const std::string& content) {
  files::write_file_atomically(p.string(), content, "report file");
}

std::string params_line(const TireParams& p) {
  std::string s;
  for (const auto& info : param_table()) {
    s += (s.empty() ? "" : ", ") + std::string(info.key) + "=" +
         output::number_text(p.*info.field, 10) + " " + info.unit;
  }
  return s;
}

std::vector<std::string> provenance(const TireReportOptions& o, const std::string& what) {
  std::vector<std::string> lines = {
      std::string("ringtire ") + kVersion + " (" + kGitCommit + "): " + o.command_line, what};
  for (std::size_t t = 0; t < o.tires.size(); ++t) {
    lines.push_back("tire " + std::to_string(t + 1) + " (columns _" + tag(t) +
                    "): " + o.tires[t].name + " (" + o.tires[t].source +
                    "); parameters: " + params_line(o.tires[t].params));
  }
  return lines;
}

/// The tire as a parameter file that loads to it exactly (17 significant digits).
std::string tire_toml(const ReportTire& tire) {
  const auto quoted = [](const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
    return out + "\"";
  };
  std::string s = "# The tire of a ringtire tire-report (" + std::string(kVersion) + "), from " +
                  tire.source + "\n";
  s += "name = " + quoted(tire.name) + "\n";
  if (!tire.description.empty()) s += "description = " + quoted(tire.description) + "\n";
  for (const auto& info : param_table()) {
    s += std::string(info.key) + " = " + output::number_text(tire.params.*info.field, 17) +
         "  # [" + info.unit + "] " + info.help + "\n";
  }
  return s;
}

mu::data page_data(const TireReportOptions& o, const TireReportResult& r) {
  mu::data page;
  std::string names;
  for (const auto& tire : o.tires) names += (names.empty() ? "" : " vs ") + tire.name;
  page.set("names", names);
  page.set("version", std::string(kVersion));
  page.set("commit", std::string(kGitCommit));
  page.set("command", o.command_line);
  page.set("generated", utc_now());
  page.set("total_s", output::fixed_text(r.seconds, 2));
  mu::data tires{mu::data::type::list};
  for (std::size_t t = 0; t < o.tires.size(); ++t) {
    mu::data td;
    td.set("name", o.tires[t].name);
    td.set("description", o.tires[t].description);
    td.set("source", o.tires[t].source);
    td.set("file", "tire-" + std::to_string(t + 1) + ".toml");
    td.set("style", o.tires.size() < 2 ? "" : t == 0 ? "solid lines" : "dashed lines");
    tires.push_back(td);
  }
  page.set("tires", tires);
  // the parameters side by side
  mu::data head{mu::data::type::list};
  for (const auto& tire : o.tires) head.push_back(mu::data{"text", tire.name});
  if (o.tires.size() > 1) head.push_back(mu::data{"text", "difference [%]"});
  page.set("param_head", head);
  mu::data params{mu::data::type::list};
  for (const auto& info : param_table()) {
    mu::data pd;
    pd.set("key", std::string(info.key));
    pd.set("unit", html_text(info.unit));
    pd.set("help", std::string(info.help));
    mu::data vals{mu::data::type::list};
    for (const auto& tire : o.tires) {
      vals.push_back(mu::data{"text", output::number_text(tire.params.*info.field, 6)});
    }
    if (o.tires.size() > 1) {
      const double a = o.tires[0].params.*info.field, b = o.tires[1].params.*info.field;
      vals.push_back(mu::data{
          "text", a != 0 ? output::fixed_text(100.0 * (b - a) / a, 2) : (b == a ? "0" : "—")});
    }
    pd.set("values", vals);
    params.push_back(pd);
  }
  page.set("params", params);
  // the summary
  mu::data sh{mu::data::type::list};
  for (const auto& h : r.summary.header) sh.push_back(mu::data{"text", html_text(h)});
  page.set("summary_head", sh);
  mu::data srows{mu::data::type::list};
  for (const auto& row : r.summary.cells) {
    mu::data cells{mu::data::type::list};
    for (const auto& c : row) cells.push_back(mu::data{"text", html_text(c)});
    srows.push_back(mu::data{"cells", cells});
  }
  page.set("summary_rows", srows);
  page.set("summary_title", html_text(r.summary.title));
  mu::data snotes{mu::data::type::list};
  for (const auto& n : r.summary.notes) snotes.push_back(mu::data{"text", html_text(n)});
  page.set("summary_notes", snotes);
  // the figures
  mu::data figs{mu::data::type::list};
  for (const auto& f : r.figures) {
    mu::data fd;
    const std::string stem = figure_stem(f.id);
    fd.set("id", f.id);
    fd.set("title", html_text(f.title));
    fd.set("alt", f.title);
    fd.set("caption", html_text(f.caption));
    fd.set("plots", o.plots);
    fd.set("svg", stem + ".svg");
    fd.set("png", stem + ".png");
    fd.set("csv", stem + ".csv");
    if (!f.problem.empty()) fd.set("problem", f.problem);
    mu::data notes{mu::data::type::list};
    for (const auto& n : f.data.notes) notes.push_back(mu::data{"text", html_text(n)});
    fd.set("notes", notes);
    figs.push_back(fd);
  }
  page.set("figures", figs);
  return page;
}

nlohmann::json manifest(const TireReportOptions& o, const TireReportResult& r) {
  nlohmann::json j = manifest_header(o.command_line, "tire-report");
  j["tires"] = nlohmann::json::array();
  for (const auto& tire : o.tires) {
    nlohmann::json tj;
    tj["name"] = tire.name;
    tj["description"] = tire.description;
    tj["source"] = tire.source;
    for (const auto& info : param_table()) tj["params"][info.key] = tire.params.*info.field;
    j["tires"].push_back(tj);
  }
  j["speeds"] = o.speeds;
  j["speed_unit"] = o.speeds_km_h ? "km/h" : "rad/s";
  if (o.deflection_m) {
    j["deflection_m"] = *o.deflection_m;
  } else {
    j["load_N"] = o.load_N;
  }
  j["figures"] = nlohmann::json::array();
  for (const auto& f : r.figures) {
    j["figures"].push_back({{"id", f.id},
                            {"csv", figure_stem(f.id) + ".csv"},
                            {"problem", f.problem},
                            {"compute_s", f.compute_s}});
  }
  j["tables"] = {"table-summary"};
  j["seconds"] = r.seconds;
  return j;
}

}  // namespace

double report_Omega_rad_s(const TireParams& p, double speed, bool km_h) {
  return km_h ? speed / 3.6 / (p.R + p.tau) : speed;
}

std::vector<std::string> tire_figure_ids() {
  return {"speed", "influence", "modes", "frf", "contact"};
}

void TireReportOptions::validate() const {
  if (out_dir.empty()) throw InputError("--out: the report folder must not be empty");
  if (out_dir.find('\'') != std::string::npos) {
    throw InputError("--out '" + out_dir + "': the folder name must not contain a quote");
  }
  if (tires.empty() || tires.size() > 2) {
    throw InputError("tire-report: one tire, or two to compare; got " +
                     std::to_string(tires.size()));
  }
  if (threads < 1 || threads > 256) {
    throw InputError("--threads " + std::to_string(threads) + ": must be in [1, 256]");
  }
  constexpr std::size_t kMaxSpeeds = 7;  // one colour of the report style each
  if (speeds.empty() || speeds.size() > kMaxSpeeds) {
    throw InputError("--speeds: " + std::to_string(speeds.size()) + " speeds given; allowed 1 .. " +
                     std::to_string(kMaxSpeeds));
  }
  const std::string unit = speeds_km_h ? "km/h" : "rad/s";
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    const double v = speeds[i];
    for (const auto& tire : tires) {
      const double Omega = std::isfinite(v) ? report_Omega_rad_s(tire.params, v, speeds_km_h) : v;
      if (!(v >= 0) || !std::isfinite(v) || Omega > kMaxAbsOmega_rad_s) {
        throw InputError("--speeds: " + output::number_text(v, 10) + " " + unit +
                         " is out of range: allowed [0, " +
                         output::number_text(speeds_km_h ? kMaxAbsOmega_rad_s * 3.6 *
                                                               (tire.params.R + tire.params.tau)
                                                         : kMaxAbsOmega_rad_s,
                                             4) +
                         "] " + unit);
      }
    }
    for (std::size_t k = 0; k < i; ++k) {
      if (speeds[k] == v) {
        throw InputError("--speeds: " + output::number_text(v, 10) + " " + unit +
                         " is given twice");
      }
    }
  }
  for (const auto& tire : tires) {
    ContactOptions co;
    try {
      validate_contact_input(tire.params, co, !deflection_m, deflection_m ? *deflection_m : load_N);
    } catch (const InputError& e) {
      throw InputError(std::string(deflection_m ? "--deflection" : "--load") + " (tire " +
                       tire.name + "): " + e.what());
    }
  }
}

TireReportResult compute_tire_report(const TireReportOptions& o) {
  o.validate();
  TireReportResult r;
  const auto timed = [&](auto make) {
    const auto t0 = Clock::now();
    auto out = make();
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    return std::make_pair(std::move(out), s);
  };
  auto [speed, speed_s] = timed([&] { return speed_figure(o); });
  auto [influence, influence_s] = timed([&] { return influence_figure(o); });
  auto [modes, modes_s] = timed([&] { return modes_figure(o); });
  auto [frf, frf_s] = timed([&] { return frf_figure(o); });
  auto [contact, contact_s] = timed([&] { return contact_figure(o); });
  speed.compute_s = speed_s;
  influence.compute_s = influence_s;
  modes.compute_s = modes_s;
  frf.figure.compute_s = frf_s;
  contact.figure.compute_s = contact_s;
  r.summary = summary_table(o, frf, contact);
  r.figures.push_back(std::move(speed));
  r.figures.push_back(std::move(influence));
  r.figures.push_back(std::move(modes));
  r.figures.push_back(std::move(frf.figure));
  r.figures.push_back(std::move(contact.figure));
  return r;
}

TireReportResult run_tire_report(const TireReportOptions& o) {
  const auto t0 = Clock::now();
  o.validate();
  const ReportFolders folders = prepare_report_folders(o.out_dir, o.force);
  TireReportResult r = compute_tire_report(o);
  for (const auto& f : r.figures) {
    write_file(folders.work / (figure_stem(f.id) + ".csv"),
               to_csv(f.data.table, provenance(o, "figure " + f.id + ": " + f.title)));
  }
  write_file(folders.work / "table-summary.csv",
             to_csv(r.summary.data, provenance(o, r.summary.title)));
  for (std::size_t t = 0; t < o.tires.size(); ++t) {
    write_file(folders.work / ("tire-" + std::to_string(t + 1) + ".toml"), tire_toml(o.tires[t]));
  }
  if (o.plots) {
    const long n = static_cast<long>(r.figures.size());
    // one gnuplot process per figure; each result slot written by one thread
#pragma omp parallel for schedule(dynamic, 1) num_threads(o.threads)
    for (long i = 0; i < n; ++i) {
      TireFigure& f = r.figures[static_cast<std::size_t>(i)];
      f.problem = render_figure(folders.work.string(), figure_stem(f.id), f.id, f.title, f.data);
    }
    for (const auto& f : r.figures) r.failed_figures += f.problem.empty() ? 0 : 1;
  }
  r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  mu::mustache tmpl{std::string(embedded_file("templates/tire_report.html.mustache"))};
  if (!tmpl.is_valid()) {
    throw std::runtime_error("tire_report.html.mustache: " + tmpl.error_message());
  }
  write_file(folders.work / "index.html", tmpl.render(page_data(o, r)));
  write_file(folders.work / "report.css", std::string(embedded_file("templates/report.css")));
  write_file(folders.work / "report.json", manifest(o, r).dump(2) + "\n");
  publish_report(folders);
  return r;
}

}  // namespace ringtire::report
