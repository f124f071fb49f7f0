#pragma once
// A sweep evaluated in memory: the same plan, chunks and parallel evaluation as `ringtire sweep`
// (so the same numbers, bitwise, for any thread count), without a checkpoint or an output file.
// For sweeps whose results are used at once, such as the data of a report figure.

#include <cstdint>
#include <string>
#include <vector>

#include <ringtire/sweep/engine.h>

namespace ringtire::sweeps {

/// One dataset of the result (a quantity, or one part of a quantity with parts).
struct ResultDataset {
  std::string name;
  std::string unit;
  std::string description;
  bool is_complex = false;
  bool on_frequency_grid = false;
  std::vector<std::string> columns;  ///< entry labels (frequency-grid datasets: empty)
  std::vector<double> coordinates;   ///< the entries' coordinate (Quantity::coordinates)
  std::vector<RootKey> roots;        ///< the entries' root (Quantity::roots)
  std::size_t entries = 0;           ///< per point
  std::vector<double> values;        ///< points x entries (complex: re, im pairs)
  std::vector<std::uint8_t> status;  ///< per point (sweeps::Status)
  /// Per point: the quantity's notes (why a point failed, a warning of the solver), in entry
  /// order; the same for every dataset of a quantity with parts.
  std::vector<std::vector<std::string>> notes;

  /// Entry e of point p (real datasets).
  double at(std::size_t p, std::size_t e) const { return values[p * entries + e]; }
  /// Real and imaginary part of entry e of point p (complex datasets).
  double re(std::size_t p, std::size_t e) const { return values[2 * (p * entries + e)]; }
  double im(std::size_t p, std::size_t e) const { return values[2 * (p * entries + e) + 1]; }
  /// Index of an entry label; std::out_of_range naming the dataset and label when missing.
  std::size_t column(const std::string& label) const;
  /// Index of a natural frequency entry; std::out_of_range when the dataset has none.
  std::size_t column(const RootKey& key) const { return column(root_label(key)); }
};

struct SweepResult {
  std::size_t points = 0;
  std::vector<std::string> axes;          ///< spec.axes order
  std::vector<double> axis_values;        ///< points x axes [SI units]
  std::vector<double> frequencies_rad_s;  ///< the frequency grid [rad/s]
  std::vector<ResultDataset> datasets;

  double axis(std::size_t p, std::size_t a) const { return axis_values[p * axes.size() + a]; }
  /// Index of an axis parameter; std::out_of_range naming it when missing.
  std::size_t axis_index(const std::string& param) const;
  /// The dataset of a name; std::out_of_range naming it when missing.
  const ResultDataset& dataset(const std::string& name) const;
};

/// Validates the spec (Plan) and evaluates every point with `threads` threads.
SweepResult run_in_memory(const SweepSpec& spec, int threads);

}  // namespace ringtire::sweeps
