#pragma once
// Plots a figure with gnuplot (through gnuplot-iostream) from its CSV, as SVG and PNG, with the
// one report style (templates/gnuplot/style.gp) and the script template
// templates/gnuplot/figure.gp.mustache.

#include <string>

#include "reports/figure.h"

namespace ringtire::report {

/// Renders the gnuplot script for one terminal ("svg" or "png") and output file.
std::string gnuplot_script(const std::string& id, const std::string& title, const FigureData& d,
                           const std::string& csv_path, const std::string& kind,
                           const std::string& output_path);

/// Writes dir/stem.svg and dir/stem.png from dir/stem.csv (each under a temporary name, renamed
/// when complete). Returns "" on success, else gnuplot's error text.
std::string render_figure(const std::string& dir, const std::string& stem, const std::string& id,
                          const std::string& title, const FigureData& d);

}  // namespace ringtire::report
