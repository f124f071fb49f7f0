#pragma once
// The sensitivity report page of a finished sweep (`ringtire analyze OUT.h5 --report DIR`): for
// each analysed response, a tornado plot of every analysis stored in the file (Sobol' S1 and ST
// with their bootstrap intervals, Morris mu* with sigma, the DGSM bound of ST with its interval),
// the parameters sorted by the total effect, and the scatter plots of the response against each
// parameter at the design's points. It uses the report machinery: figure data
// (reports/figure.h), gnuplot rendering (reports/render.h), the report folder and its
// replacement (reports/report.h).

#include <string>
#include <vector>

#include "reports/figure.h"
#include <ringtire/sweep/analysis.h>

namespace ringtire::report {

struct SweepReportOptions {
  std::string sweep_file;    ///< the analysed sweep file (HDF5)
  std::string out_dir;       ///< the report folder
  std::string command_line;  ///< for provenance
  bool plots = true;         ///< false: data and HTML only (no gnuplot)
  bool force = false;        ///< replace out_dir even when ringtire did not write it
  int threads = 2;           ///< gnuplot processes at a time, 1 .. 256

  /// InputError naming the option, its value and the allowed range.
  void validate() const;
  /// validate(), and that out_dir may be replaced (reports/report.h), without writing it.
  void check_folder() const;
};

/// One figure of the page.
struct SweepFigure {
  std::string id;        ///< "tornado-sobol-natural_frequencies-0": files fig-ID.csv/.svg/.png
  std::string kind;      ///< tornado | scatter
  std::string method;    ///< the tornado's analysis; "" for a scatter figure
  std::string response;  ///< QUANTITY[label]
  std::string title;     ///< heading, naming the response
  std::string caption;   ///< what it shows
  FigureData data;
  std::string problem;  ///< a plotting problem ("" = none)
};

struct SweepReportResult {
  std::vector<SweepFigure> figures;
  std::vector<std::string> methods;  ///< the analyses stored in the file
};

/// The figures (no files) of the responses of `current` (an analysis of the file, written into
/// it), with every analysis stored in the file that holds the same response.
SweepReportResult compute_sweep_report(const SweepReportOptions& o,
                                       const sweeps::SweepAnalysis& current);

/// Everything, written to o.out_dir (built under a temporary name and moved into place).
SweepReportResult run_sweep_report(const SweepReportOptions& o,
                                   const sweeps::SweepAnalysis& current);

}  // namespace ringtire::report
