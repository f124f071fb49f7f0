#include "reports/tables.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "reports/mode_shapes.h"
#include "reports/thesis_tables.h"
#include <ringtire/modes.h>
#include <ringtire/table.h>

namespace ringtire::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string fixed(double v, int decimals) {
  return std::isfinite(v) ? output::fixed_text(v, decimals) : "—";
}
std::string sci(double v) { return output::number_text(v, 4); }

ModeOptions inextensible(WheelType wheel, PressureTerm pressure) {
  ModeOptions o;
  o.ring = RingType::inextensible;
  o.wheel = wheel;
  o.pressure = pressure;
  return o;
}

/// |omega| of the low-set root of a branch (the forward one when the backward is absent).
double low_root(const TireParams& p, const ModeOptions& o, int n, double Omega, Branch b) {
  auto r = find_root(p, o, n, Omega, FrequencySet::low, b);
  if (!r && b == Branch::backward) r = find_root(p, o, n, Omega, FrequencySet::low, Branch::forward);
  return r ? std::abs(r->omega_rad_s) : kNaN;
}

}  // namespace

std::array<double, 4> table_3_2_row(const TireParams& p, int n, double Omega_rad_s) {
  const PressureTerm pt = n >= 2 ? PressureTerm::omitted : PressureTerm::follower;
  std::array<double, 4> roots{};
  for (int c = 0; c < 4; ++c) {
    const WheelType w = c < 2 ? WheelType::fixed : WheelType::free;
    const Branch b = c % 2 == 0 ? Branch::forward : Branch::backward;
    roots[static_cast<std::size_t>(c)] = low_root(p, inextensible(w, pt), n, Omega_rad_s, b);
  }
  return roots;
}

namespace {

ReportTable table_3_2(const std::vector<Assignment>& extra) {
  ReportTable t;
  t.id = "3.2";
  t.title = "Natural frequencies ω_ni [rad/s] of the ring model (low set, Table 3.1 tire)";
  t.settings = {{"ring", "in-extensible"},
                {"pressure term", "follower for n = 0, 1; omitted for n ≥ 2 (docs/errata.md)"},
                {"frequency definition", "rotating frame; (−) roots as magnitudes"}};
  t.notes = {
      "The printed rows n ≥ 2 are reproduced only by the in-extensible ring without the "
      "follower term -p0 b/R (1 - n^2); with it every n ≥ 2 entry is 9-11 rad/s higher "
      "(errata). The figures of Ch. 3 (e.g. Fig. 3.6) keep the follower term for every n, "
      "so their n ≥ 2 values at Ω = 0 lie that much above this table. Rows Ω = 150 and "
      "200 rad/s are withheld in the reference: only ours."};
  SweepSpec base;
  const TireParams p = sweep_base(base, extra);
  t.header = {"Ω [rad/s]", "n"};
  const char* names[] = {"fixed wheel (+)", "fixed wheel (−)", "free wheel (+)", "free wheel (−)"};
  const char* tags[] = {"fixed_fwd", "fixed_bwd", "free_fwd", "free_bwd"};
  for (const char* nm : names) {
    t.header.push_back(std::string(nm) + " ours");
    t.header.push_back("thesis");
    t.header.push_back("Δ");
  }
  t.data.columns = {"Omega_rad_s", "n"};
  for (const char* tag : tags) {
    t.data.columns.push_back(std::string(tag) + "_rad_s");
    t.data.columns.push_back(std::string(tag) + "_thesis_rad_s");
  }
  for (const auto& row : thesis::table_3_2()) {
    std::vector<std::string> cells = {fixed(row.Omega_rad_s, 0), std::to_string(row.n)};
    std::vector<double> data = {row.Omega_rad_s, static_cast<double>(row.n)};
    const std::array<double, 4> roots = table_3_2_row(p, row.n, row.Omega_rad_s);
    for (int c = 0; c < 4; ++c) {
      const double ours = roots[static_cast<std::size_t>(c)];
      const double printed = row.printed ? (*row.printed)[static_cast<std::size_t>(c)] : kNaN;
      cells.push_back(fixed(ours, 2));
      cells.push_back(fixed(printed, 2));
      cells.push_back(row.printed ? fixed(ours - printed, 2) : "");
      data.push_back(ours);
      data.push_back(printed);
    }
    t.cells.push_back(std::move(cells));
    t.data.add_row(std::move(data));
  }
  return t;
}

ReportTable table_8_3(const std::vector<Assignment>& extra) {
  const EstimateResult e = pirelli_estimate(extra);
  const auto printed = thesis::table_8_3();
  ReportTable t;
  t.id = "8.3";
  t.title = "Stiffness parameters for a Pirelli P4 175/70R13 tire (p0 = 2e5 N/m^2)";
  t.settings = {{"method", "Eq. (8.3) solved for EI, kw, kv from the fixed-wheel frequencies "
                           "n = 0, 5, 6 of Table 8.1"},
                {"ring", "in-extensible, follower pressure term"}};
  t.header = {"parameter", "unit", "ours", "thesis", "deviation %"};
  t.data.columns = {"row", "value", "thesis"};
  t.data.units = {{"row", "- (0 = EI, 1 = kw, 2 = kv)"},
                  {"value", "N m^2 (EI), N/m^2 (kw, kv)"},
                  {"thesis", "N m^2 (EI), N/m^2 (kw, kv)"}};
  const double ours[] = {e.EI, e.kw, e.kv};
  const double thes[] = {printed.EI_N_m2, printed.kw_N_per_m2, printed.kv_N_per_m2};
  const char* names[] = {"bending stiffness EI", "radial spring stiffness k_w",
                         "tangential spring stiffness k_v"};
  const char* units[] = {"N m^2", "N/m^2", "N/m^2"};
  for (int i = 0; i < 3; ++i) {
    t.cells.push_back({names[i], units[i], sci(ours[i]), sci(thes[i]),
                       fixed(100.0 * (ours[i] - thes[i]) / thes[i], 2)});
    t.data.add_row({static_cast<double>(i), ours[i], thes[i]});
  }
  t.notes.push_back("Condition number of the (column-equilibrated) system: " + sci(e.condition_number) + ".");
  return t;
}

ReportTable table_8_4(const std::vector<Assignment>& extra) {
  const TireParams p = pirelli_estimated("pirelli-heavy", extra);
  ReportTable t;
  t.id = "8.4";
  t.title = "Natural frequencies of the Pirelli tire with a fixed wheel as measured in tests and "
            "calculated from the model";
  t.settings = {{"ring", "in-extensible, fixed wheel, follower pressure term, Ω = 0"},
                {"stiffnesses", "estimated (Table 8.3), unrounded"}};
  t.header = {"n", "measured [Hz]", "ours [Hz]", "ours [rad/s]", "error % (ours)",
              "thesis [Hz]", "thesis error %"};
  t.data.columns = {"n", "measured_hz", "calculated_hz", "thesis_hz"};
  const auto o = inextensible(WheelType::fixed, PressureTerm::follower);
  for (const auto& row : thesis::table_8_4()) {
    const double w = low_root(p, o, row.n, 0.0, Branch::forward);
    const double f = w / (2.0 * std::numbers::pi);
    const double err = 100.0 * (f - row.measured_hz) / row.measured_hz;
    t.cells.push_back({std::to_string(row.n), fixed(row.measured_hz, 0), fixed(f, 1),
                       fixed(w, 1), fixed(err, 2),
                       row.calculated_hz ? fixed(*row.calculated_hz, 1) : "—",
                       row.error_percent ? fixed(*row.error_percent, 2) : "—"});
    t.data.add_row({static_cast<double>(row.n), row.measured_hz, f,
                    row.calculated_hz ? *row.calculated_hz : kNaN});
  }
  t.notes = {"n = 0, 5, 6 were used for the estimation: ours reproduce the measurement there by "
             "construction."};
  return t;
}

ReportTable table_8_5_8_6(const std::vector<Assignment>& extra, bool corrected) {
  ReportTable t;
  t.id = corrected ? "8.6" : "8.5";
  t.title = corrected ? "The zeroth and first order natural frequencies of the free tire-wheel "
                        "system calculated using the modified wheel parameters"
                      : "The zeroth and first order natural frequencies of the free tire-wheel "
                        "system as measured in tests and calculated from the model";
  t.settings = {{"ring", "in-extensible, free wheel, follower pressure term, Ω = 0"},
                {"stiffnesses", "estimated (Table 8.3), unrounded"}};
  if (corrected) {
    t.settings.push_back({"wheel", "sidewall correction, Eqs. (8.4)/(8.5), R_r = 0.160 m"});
  }
  t.header = {"wheel", "n", "measured [Hz]", "ours [Hz]", "error %", "thesis"};
  t.data.columns = {"wheel", "n", "measured_hz", "calculated_hz"};
  const auto o = inextensible(WheelType::free, PressureTerm::follower);
  int wheel_index = 0;
  for (const char* name : {"pirelli-heavy", "pirelli-light"}) {
    TireParams p = pirelli_estimated(name, extra);
    if (corrected) p = with_sidewall_correction(p);
    for (int n = 0; n <= 1; ++n) {
      const auto& m = thesis::table_8_1().at(static_cast<std::size_t>(n));
      const double measured = wheel_index == 0 ? m.free_heavy_hz : m.free_light_hz;
      const double f = low_root(p, o, n, 0.0, Branch::forward) / (2.0 * std::numbers::pi);
      t.cells.push_back({wheel_index == 0 ? "heavy steel" : "light alloy", std::to_string(n),
                         fixed(measured, 0), fixed(f, 1),
                         fixed(100.0 * (f - measured) / measured, 2), "withheld"});
      t.data.add_row({static_cast<double>(wheel_index), static_cast<double>(n), measured, f});
    }
    ++wheel_index;
  }
  t.notes = {"The printed values of this table are withheld in the reference: only ours."};
  return t;
}

}  // namespace

EstimateResult pirelli_estimate(const std::vector<Assignment>& extra) {
  const TireParams p = build_params({"pirelli-heavy", "", "", extra});
  const auto& m = thesis::table_8_1();
  // Section 8.2.3: the zeroth, fifth and sixth fixed-wheel frequencies
  const std::vector<MeasuredFrequency> measured = {
      {0, m.at(0).fixed_hz}, {5, m.at(5).fixed_hz}, {6, m.at(6).fixed_hz}};
  return estimate_stiffness(p, measured);
}

TireParams pirelli_estimated(const std::string& preset_name,
                             const std::vector<Assignment>& extra) {
  TireParams p = build_params({preset_name, "", "", extra});
  const EstimateResult e = pirelli_estimate(extra);
  p.EI = e.EI;
  p.kw = e.kw;
  p.kv = e.kv;
  p.validate();
  return p;
}

bool table_takes_set(const std::string& id) { return id == "3.2" || id == "X.1"; }

std::vector<ReportTable> compute_tables(const std::vector<Assignment>& extra) {
  // --set changes the default tire (Table 3.1) only: the Pirelli tables compare with the
  // thesis's measurements of that tire and keep it.
  return {table_3_2(extra),         table_8_3({}),           table_8_4({}),
          table_8_5_8_6({}, false), table_8_5_8_6({}, true), independent_check_table(extra)};
}

}  // namespace ringtire::report
