#include "reports/render.h"

#include <filesystem>
#include <fstream>
#include <gnuplot-iostream.h>
#include <kainjow/mustache.hpp>
#include <sstream>

#include "reports/embedded.h"

namespace ringtire::report {
namespace fs = std::filesystem;
namespace mu = kainjow::mustache;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

std::string gp_quote(const std::string& s) {
  std::string out;
  for (char c : s) {
    out += c;
    if (c == '\'') out += '\'';
  }
  return out;
}

CanvasSize canvas_size(const FigureData& d) {
  // Every figure is shown at its own width on the page (at most 1040 px), so that its text has
  // the one size of the report: a single plot 720 x 480, cells stacked in one column 720 x 300
  // each, two cells side by side 360 px each, four cells 260 px each.
  if (d.plots.size() <= 1) return {720, 480};
  if (d.cols == 1) return {720, (d.cell_height > 0 ? d.cell_height : 300) * d.rows};
  const int cell_width = d.cols >= 4 ? 260 : 360;
  const int cell_height = d.cols >= 4 ? 280 : 380;
  return {cell_width * d.cols, cell_height * d.rows + 20};
}

std::string terminal(const std::string& kind, const CanvasSize& size) {
  if (kind == "svg") {
    return "svg size " + std::to_string(size.width) + "," + std::to_string(size.height) +
           " dynamic enhanced font 'Helvetica,11' background rgb 'white'";
  }
  // The PNG is the SVG at 1.5 times its size. pngcairo sizes fonts in points at 96 dpi where the
  // SVG counts pixels (x 0.75), and draws points at half and dashes at twice the SVG's size for
  // the same line width (measured on gnuplot 5.4).
  return "pngcairo size " + std::to_string(size.width * 3 / 2) + "," +
         std::to_string(size.height * 3 / 2) +
         " enhanced font 'Helvetica,11' fontscale 1.125 linewidth 1.5 pointscale 2 dashlength 0.5"
         " background rgb 'white'";
}

std::string gnuplot_script(const std::string& id, const std::string& title, const FigureData& d,
                           const std::string& csv_path, const ScriptOptions& o) {
  const bool multi = d.plots.size() > 1;
  const CanvasSize size = o.canvas ? *o.canvas : canvas_size(d);
  const std::string& kind = o.kind;
  mu::data data;
  data.set("id", id);
  data.set("style", std::string(embedded_file("templates/gnuplot/style.gp")));
  data.set("terminal", terminal(kind, size));
  // The SVG terminal spaces lines at 1.38, pngcairo at 1.05 times the font size: a key spacing
  // of each that gives both a pitch of 1.36 font sizes (room for the superscripts of units).
  data.set("key_spacing", kind == "svg" ? "0.98" : "1.3");
  data.set("output", gp_quote(o.output));
  data.set("multiplot", multi);
  data.set("rows", std::to_string(d.rows));
  data.set("cols", std::to_string(d.cols));
  data.set("figure_title", gp_quote(title));
  mu::data plots{mu::data::type::list};
  for (const auto& p : d.plots) {
    mu::data pd;
    // The page's heading names the figure: a single plot has no title of its own (unless it
    // sets one), the cells of a multiplot their panel titles.
    pd.set("cell_title", gp_quote(p.title));
    pd.set("xlabel", gp_quote(p.xlabel));
    pd.set("ylabel", gp_quote(p.ylabel));
    if (!p.zlabel.empty()) pd.set("zlabel", gp_quote(p.zlabel));
    pd.set("logx", p.logx);
    pd.set("logy", p.logy);
    pd.set("square", p.square);
    pd.set("no_axes", p.no_axes);
    pd.set("surface", p.surface);
    pd.set("extra", p.extra);
    pd.set("command", p.surface ? "splot" : "plot");
    mu::data curves{mu::data::type::list};
    for (std::size_t i = 0; i < p.curves.size(); ++i) {
      const Curve& c = p.curves[i];
      mu::data cd;
      cd.set("data", gp_quote(c.data.empty() ? csv_path : c.data));
      cd.set("using", c.using_expr);
      cd.set("key_only", c.key_only);
      cd.set("y2", c.y2);
      // a style's own options ("points pt 6") follow the line style, which would reset them
      const std::string with = !c.with.empty() ? c.with : c.points ? "points" : "lines";
      const auto space = with.find(' ');
      cd.set("with", with.substr(0, space));
      cd.set("style_options", space == std::string::npos ? "" : with.substr(space + 1));
      const int base = c.thin ? 8 : ((c.style - 1) % 7 + 1);
      cd.set("ls", std::to_string(base + (c.dashed ? 10 : 0)));
      if (!o.line_colour.empty()) cd.set("lc", o.line_colour);
      // set for every curve: an unset name would be looked up in the enclosing context
      cd.set("has_title", !c.title.empty());
      cd.set("title", gp_quote(c.title));
      cd.set("last", i + 1 == p.curves.size());
      curves.push_back(cd);
    }
    pd.set("curves", curves);
    plots.push_back(pd);
  }
  data.set("plots", plots);
  mu::mustache tmpl{std::string(embedded_file("templates/gnuplot/figure.gp.mustache"))};
  if (!tmpl.is_valid()) throw std::runtime_error("figure.gp.mustache: " + tmpl.error_message());
  return tmpl.render(data);
}

std::string render_figure(const std::string& dir, const std::string& stem, const std::string& id,
                          const std::string& title, const FigureData& d) {
  const fs::path base = fs::absolute(fs::path(dir));
  const std::string csv = (base / (stem + ".csv")).string();
  const fs::path err = base / (stem + ".gnuplot-errors.tmp");
  // One gnuplot process writes both files (its start-up is a good part of the cost).
  std::string script;
  for (const std::string kind : {"svg", "png"}) {
    ScriptOptions so;
    so.kind = kind;
    so.output = (base / (stem + "." + kind + ".tmp")).string();
    script += gnuplot_script(id, title, d, csv, so);
    script += "\nset output\n";
  }
  {
    Gnuplot gp("gnuplot 2>'" + gp_quote(err.string()) + "'");
    gp << script << "exit\n";
  }  // the destructor closes the pipe and waits for gnuplot
  const std::string err_text = slurp(err);
  std::error_code ec;
  fs::remove(err, ec);
  // gnuplot warnings (e.g. an empty range) count as problems as well
  std::string problems = err_text;
  for (const std::string kind : {"svg", "png"}) {
    const fs::path final_path = base / (stem + "." + kind);
    const fs::path tmp = base / (stem + "." + kind + ".tmp");
    if (!fs::exists(tmp) || fs::file_size(tmp) == 0) {
      fs::remove(tmp, ec);
      if (problems.empty()) problems = kind + ": gnuplot wrote no output";
      continue;
    }
    fs::rename(tmp, final_path);
  }
  return problems;
}

}  // namespace ringtire::report
