#pragma once
// The values printed in the thesis tables, for side-by-side comparison in the CLI and the report.
// (The tests compare against tests/data/thesis/ instead, an independent copy.)
// Rows whose printed values are withheld from this project's sources appear without them.

#include <array>
#include <optional>
#include <vector>

namespace ringtire::thesis {

/// Table 3.2: low-set natural frequencies [rad/s], rotating-frame definition, Table 3.1 tire.
/// Columns: fixed wheel (+, -), free wheel (+, -); the (-) roots are printed as magnitudes.
struct Table32Row {
  double Omega_rad_s;
  int n;
  std::optional<std::array<double, 4>> printed;  ///< fixed+, fixed-, free+, free-
};
const std::vector<Table32Row>& table_3_2();

/// Table 8.1: measured natural frequencies [Hz] of the Pirelli P4 175/70R13 at 2 bar, Omega = 0.
struct Table81Row {
  int n;
  double fixed_hz;
  double free_heavy_hz;
  double free_light_hz;
};
const std::vector<Table81Row>& table_8_1();

/// Table 8.3: the estimated stiffnesses of the Pirelli tire.
struct Table83 {
  double EI_N_m2;
  double kw_N_per_m2;
  double kv_N_per_m2;
};
Table83 table_8_3();

/// Table 8.4: fixed-wheel frequencies [Hz], measured and calculated (none printed for the modes
/// used in the estimation).
struct Table84Row {
  int n;
  double measured_hz;
  std::optional<double> calculated_hz;
  std::optional<double> error_percent;
};
const std::vector<Table84Row>& table_8_4();

}  // namespace ringtire::thesis
