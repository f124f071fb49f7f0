#pragma once
// Plots a figure with gnuplot (through gnuplot-iostream) from its CSV, as SVG and PNG, with the
// one report style (templates/gnuplot/style.gp) and the script template
// templates/gnuplot/figure.gp.mustache.

#include <optional>
#include <string>

#include "reports/figure.h"

namespace ringtire::report {

/// A gnuplot single-quoted string: each quote doubled.
std::string gp_quote(const std::string& s);

/// A figure's canvas in SVG pixels (the PNG has 1.5 times as many in each direction).
struct CanvasSize {
  int width = 720;
  int height = 480;
};
CanvasSize canvas_size(const FigureData& d);

/// The gnuplot terminal of one kind ("svg" or "png"): the PNG is the same picture as the SVG.
std::string terminal(const std::string& kind, const CanvasSize& size);

/// How gnuplot_script renders: the terminal kind ("svg" or "png"), the output file, and for the
/// figure lint a canvas of another size and one colour for every curve.
struct ScriptOptions {
  std::string kind = "svg";
  std::string output;
  std::optional<CanvasSize> canvas;  ///< default: canvas_size(d)
  std::string line_colour;           ///< "" = the report style, else e.g. "rgb 'black'"
};

/// Renders the gnuplot script of a figure.
std::string gnuplot_script(const std::string& id, const std::string& title, const FigureData& d,
                           const std::string& csv_path, const ScriptOptions& o);

/// Writes dir/stem.svg and dir/stem.png from dir/stem.csv (each under a temporary name, renamed
/// when complete). Returns "" on success, else gnuplot's error text.
std::string render_figure(const std::string& dir, const std::string& stem, const std::string& id,
                          const std::string& title, const FigureData& d);

}  // namespace ringtire::report
