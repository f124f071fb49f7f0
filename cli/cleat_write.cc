// The files of a finished `ringtire cleat` run: --history (CSV, or HDF5 by its extension),
// --spectra (CSV) and --plot (PNG or SVG), each written atomically.
#include "cli/cleat_output.h"
#include "cli/common.h"

namespace ringtire::cli {
namespace {

void write_series_csv(const std::string& path, const std::string& option,
                      const std::vector<CleatSeries>& series, const nlohmann::json& prov) {
  ResultTable t;
  for (const CleatSeries& s : series) t.columns.push_back({s.name});
  const std::size_t n = series.empty() ? 0 : series.front().values.size();
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<Cell> row;
    row.reserve(series.size());
    for (const CleatSeries& s : series) row.emplace_back(s.values[i]);
    t.add_row(row);
  }
  OutputFile f(path, option);
  write_csv(f.stream(), t, prov);
  f.commit();
}

}  // namespace

void write_cleat_files(const CleatRun& run, const std::string& history, const std::string& spectra,
                       const std::string& plot) {
  if (is_hdf5_path(history)) {
    write_cleat_hdf5(history, run);
  } else {
    write_series_csv(history, "--history", run.history, run.provenance);
  }
  if (!spectra.empty()) write_series_csv(spectra, "--spectra", run.spectra, run.provenance);
  if (!plot.empty()) write_cleat_plot(plot, run);
}

}  // namespace ringtire::cli
