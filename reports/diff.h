#pragma once
// `ringtire report-diff`: compares the data series of a fresh report with a baseline (CSV files
// of the same names) and finds numeric regressions. Values are compared with a relative and an
// absolute tolerance; frequency columns (unit rad/s or Hz) and the positions of resonance peaks
// of series over a frequency axis with a relative frequency tolerance.

#include <string>
#include <vector>

namespace ringtire::report {

struct DiffOptions {
  double rtol = 1e-6;            ///< relative tolerance of values [-]
  double atol = 1e-12;           ///< absolute tolerance of values [unit of the column]
  double freq_shift_tol = 1e-6;  ///< relative tolerance of frequencies and resonance positions [-]
  /// Absolute tolerance of error columns (is_error_column: relative errors between two
  /// computations) [-]: far above their round-off, far below any change of a verdict.
  double error_atol = 1e-9;
};

/// The verdict for one file.
struct FileDiff {
  std::string file;
  /// "same" (bitwise), "within tolerance", "REGRESSION", "missing" (in the new report: a
  /// regression when the new report is complete), "not in this report" (a --only report),
  /// "new" (not in the baseline)
  std::string status;
  bool regression = false;
  double max_rel = 0.0;         ///< largest relative deviation of any value
  std::string worst_column;     ///< where it occurs
  std::vector<std::string> problems;  ///< what exceeded which tolerance, first few
};

struct DiffResult {
  std::vector<FileDiff> files;
  int regressions = 0;
};

/// Compares the two folders. Throws InputError when a folder does not exist or holds no CSV.
DiffResult diff_reports(const std::string& baseline_dir, const std::string& new_dir,
                        const DiffOptions& options);

/// Compares two CSV texts (used by diff_reports and by tests).
FileDiff diff_csv(const std::string& file, const std::string& baseline_text,
                  const std::string& new_text, const DiffOptions& options);

/// Writes html_dir/index.html with the summary and, for each changed figure, an SVG overlay of
/// the baseline (grey) and new (colour) series. Returns gnuplot problems ("" if none).
std::string write_diff_html(const DiffResult& result, const std::string& baseline_dir,
                            const std::string& new_dir, const std::string& html_dir,
                            const DiffOptions& options, const std::string& command_line);

}  // namespace ringtire::report
