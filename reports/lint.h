#pragma once
// The figure lint: what a reader of the report would object to in a plot, measured on the
// rendered pictures (gnuplot's own PNG of each plot, read back with libpng):
//  - key: the legend lies inside the canvas and covers no curve;
//  - border: no curve runs along the top or bottom border of the plot area;
//  - empty: neither axis has more than kMaxEmptyFraction of its span without data (a plot may
//    declare a wide y range, with its reason: Plot::wide_y_range);
//  - unit: every axis label names a unit in [...] (dimensionless: [-]), every data column has one
//    (in its name, EA_N, or in the table's units line).
// Each plot (each cell of a multiplot) is rendered alone, at its size in the figure, three
// times: as in the report, then its key alone and its curves alone on the same plot area.

#include <string>
#include <vector>

#include "reports/figure.h"

namespace ringtire::report {

/// Share of an axis span that may hold no data (curves, reference lines included).
constexpr double kMaxEmptyFraction = 0.25;

struct LintFinding {
  std::string plot;   ///< "" for a single plot, else the cell's title or number
  std::string check;  ///< "key", "border", "empty", "unit"
  std::string detail;
};

/// Lints every plot of a figure whose data file is dir/stem.csv; temporary pictures go to dir
/// and are removed. gnuplot errors are findings too ("gnuplot").
std::vector<LintFinding> lint_figure(const std::string& dir, const std::string& stem,
                                     const std::string& id, const FigureData& d);

/// The unit check alone (no rendering): each label that should carry a unit and does not.
std::vector<LintFinding> lint_labels(const FigureData& d);

}  // namespace ringtire::report
