#pragma once
// The sensitivity analysis of a finished sweep file (`ringtire analyze`): reads the design's
// structure (the /axes attributes), the points and every real quantity column, computes the
// estimators of <ringtire/sweep/sensitivity.h> and writes them back into the file as the group
// /analysis/METHOD/QUANTITY/COLUMN (the file is copied, written and renamed into place, so that
// it is never left half-written).
//
// The DGSM (method dgsm) pairs each response column QUANTITY[label] with the derivative datasets
// d_QUANTITY_P of every design parameter P, column `label`: the datasets that a
// natural_frequency_derivatives quantity named "d_QUANTITY" with wrt = the design's parameters
// writes (e.g. natural_frequencies and d_natural_frequencies_EI, d_natural_frequencies_kw).

#include <string>
#include <vector>

#include <ringtire/sweep/sensitivity.h>

namespace ringtire::sweeps {

struct AnalysisOptions {
  std::string response;         ///< a quantity name, or "NAME[column label]"; empty: every one
  std::string method = "auto";  ///< auto | morris | sobol | surface | dgsm
  BootstrapOptions bootstrap;   ///< sobol, dgsm: the intervals
};

/// One scalar response: a column of a real quantity dataset.
struct ResponseAnalysis {
  std::string quantity;               ///< the dataset under /quantities
  std::size_t column = 0;             ///< its column
  std::string label;                  ///< the column's label (attribute columns)
  std::string unit;                   ///< the quantity's unit
  MorrisIndices morris;               ///< method morris
  SobolIndices sobol;                 ///< method sobol
  ResponseSurface linear, quadratic;  ///< method surface (quadratic: when enough points)
  bool has_quadratic = false;
  DgsmIndices dgsm;  ///< method dgsm (per unit of each parameter, or of its log)
  std::vector<std::string> derivatives;  ///< method dgsm: the derivative datasets, per parameter
};

struct SweepAnalysis {
  std::string method;                   ///< morris | sobol | surface | dgsm
  std::string design;                   ///< the file's design type
  std::vector<std::string> parameters;  ///< the design's factors in order
  std::vector<std::string> units;       ///< their units
  std::vector<std::string> spacing;     ///< lin | log per parameter (the unit coordinates)
  std::vector<double> from, to;         ///< their ranges [SI units]
  std::size_t points = 0;
  std::vector<ResponseAnalysis> responses;
};

/// The design of a complete sweep file: type, parameters, units, ranges, spacing and the number
/// of points (a.responses stays empty); returns the number of factors k. InputError naming the
/// file for a file that is not a complete, unsharded ringtire sweep with a design structure.
std::size_t read_design(const std::string& path, SweepAnalysis& a);

/// Reads the complete (unsharded or merged) sweep file `path` and analyses its responses.
/// InputError naming the file, option or response for: a file that is not a complete ringtire
/// sweep, a method the design does not support (morris needs a morris design, sobol a saltelli
/// design, dgsm a random or quasi-random one: sobol, halton, latin-hypercube or saltelli), an
/// unknown response, a dgsm response without its derivative datasets, or no real response.
SweepAnalysis analyze_sweep_file(const std::string& path, const AnalysisOptions& options);

/// Writes `a` into the file as /analysis/METHOD (replacing an earlier analysis of that method):
/// on a copy beside the file, renamed onto it when complete. `command` is recorded.
void write_analysis(const std::string& path, const SweepAnalysis& a, const AnalysisOptions& options,
                    const std::string& command);

/// The analyses stored in a sweep file by write_analysis, one per method (in the order of the
/// group names: dgsm, morris, sobol, surface), each with the file's design; empty when there is
/// none. Surface: the linear coefficients and R^2 only.
std::vector<SweepAnalysis> read_analyses(const std::string& path);

}  // namespace ringtire::sweeps
