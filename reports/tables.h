#pragma once
// The thesis tables the report reproduces (3.2, 8.3, 8.4, 8.5, 8.6): computed values side by
// side with the printed ones (reports/thesis_tables) and the deviation, with the model settings.

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "reports/data_table.h"
#include "reports/sweep_spec.h"
#include <ringtire/estimate.h>

namespace ringtire::report {

struct ReportTable {
  std::string id;      ///< "3.2" -> table-3.2.csv
  std::string title;   ///< the thesis caption
  std::vector<std::pair<std::string, std::string>> settings;
  std::vector<std::string> header;                 ///< display header
  std::vector<std::vector<std::string>> cells;     ///< display rows, formatted
  DataTable data;                                  ///< the numbers, for the CSV and report-diff
  std::vector<std::string> notes;
};

/// The Pirelli tire of Ch. 8 (preset pirelli-heavy or pirelli-light, then `extra`) with EI, kw,
/// kv estimated from the fixed-wheel frequencies n = 0, 5, 6 of Table 8.1 (Section 8.2.3),
/// unrounded (docs/errata.md: Table 8.4 was computed from the unrounded estimates).
TireParams pirelli_estimated(const std::string& preset_name, const std::vector<Assignment>& extra);
EstimateResult pirelli_estimate(const std::vector<Assignment>& extra);

/// One row of Table 3.2 in the settings the thesis computed it with (in-extensible ring,
/// rotating-frame definition, the follower pressure term for n = 0, 1 only; docs/errata.md,
/// entry 1): |omega| of the low-set roots [rad/s], fixed wheel (+), (-), free wheel (+), (-).
std::array<double, 4> table_3_2_row(const TireParams& p, int n, double Omega_rad_s);

/// Tables 3.2, 8.3, 8.4, 8.5, 8.6 in that order, then X.1.
/// The tables; `extra` (the report's --set) changes the tables of the default tire (3.2, X.1)
/// only.
std::vector<ReportTable> compute_tables(const std::vector<Assignment>& extra);
/// Whether a table (id "3.2") is computed with the report's --set: the default tire's tables.
bool table_takes_set(const std::string& id);
/// Table X.1 of the section "Independent check": convergence of the direct solver with the grid
/// (reports/figures_check.cc).
ReportTable independent_check_table(const std::vector<Assignment>& extra);

}  // namespace ringtire::report
