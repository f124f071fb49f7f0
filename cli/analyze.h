#pragma once
// The analysis of a finished sweep file as `ringtire analyze` prints and stores it, also run by
// `ringtire sweep` for a spec with an [analysis] table.

#include <string>

#include "cli/common.h"
#include <ringtire/sweep/analysis.h>

namespace ringtire::cli {

/// Analyses `path` (analyze_sweep_file), prints the parameter ranges and the table to standard
/// output, writes /analysis/METHOD into the file and, with `csv_out`, the table as CSV (committed
/// here). `program` opens the line on standard error that names the written group. Returns the
/// analysis.
sweeps::SweepAnalysis analyze_and_print(const std::string& path, const sweeps::AnalysisOptions& opt,
                                        OutputFile* csv_out, const std::string& program);

}  // namespace ringtire::cli
