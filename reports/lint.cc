#include "reports/lint.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gnuplot-iostream.h>
#include <sstream>

#include "reports/render.h"

namespace ringtire::report {
namespace fs = std::filesystem;

namespace {

// A pixel darker than this (0 = black, 255 = white) is ink; antialiasing leaves lighter edges.
constexpr int kInk = 200;
// Pixels of curves under the key that count as covering data (a few are antialiased edges).
constexpr int kMaxCoveredPixels = 4;
// Width of the band inside the top and bottom border in which a curve counts as on the border,
// and the pixels in it that do.
constexpr int kBorderBand = 2;
constexpr int kMaxBorderPixels = 6;

/// An 8-bit grey picture, rows from the top.
struct Picture {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> grey;
  bool ink(int x, int y) const { return grey[static_cast<std::size_t>(y) * width + x] < kInk; }
};

bool read_png(const fs::path& path, Picture& out) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&image, path.c_str()) == 0) return false;
  image.format = PNG_FORMAT_GRAY;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  out.grey.assign(PNG_IMAGE_SIZE(image), 255);
  if (png_image_finish_read(&image, nullptr, out.grey.data(), 0, nullptr) == 0) {
    png_image_free(&image);
    return false;
  }
  return true;
}

/// Ink bounding box, inclusive; empty when x1 < x0.
struct Box {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  bool empty() const { return x1 < x0; }
  void add(int x, int y) {
    x0 = std::min(x0, x);
    y0 = std::min(y0, y);
    x1 = std::max(x1, x);
    y1 = std::max(y1, y);
  }
};

Box ink_box(const Picture& p, int x0, int y0, int x1, int y1) {
  Box b;
  for (int y = std::max(0, y0); y <= std::min(p.height - 1, y1); ++y) {
    for (int x = std::max(0, x0); x <= std::min(p.width - 1, x1); ++x) {
      if (p.ink(x, y)) b.add(x, y);
    }
  }
  return b;
}

int ink_count(const Picture& p, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = std::max(0, y0); y <= std::min(p.height - 1, y1); ++y) {
    for (int x = std::max(0, x0); x <= std::min(p.width - 1, x1); ++x) n += p.ink(x, y) ? 1 : 0;
  }
  return n;
}

/// The plot area of a rendered plot in pixels from the top left, and its ranges.
struct Geometry {
  double left = 0, right = 0, bottom = 0, top = 0;  // gnuplot's terminal pixels (y up)
};

/// Runs a gnuplot script; returns its error output.
std::string run_gnuplot(const std::string& script, const fs::path& err) {
  {
    Gnuplot gp("gnuplot 2>'" + gp_quote(err.string()) + "'");
    gp << script << "exit\n";
  }
  std::ifstream in(err);
  std::ostringstream ss;
  ss << in.rdbuf();
  std::error_code ec;
  fs::remove(err, ec);
  return ss.str();
}

bool has_unit(const std::string& label) {
  const auto open = label.find('[');
  return open != std::string::npos && label.find(']', open) != std::string::npos;
}

std::string cell_name(const FigureData& d, std::size_t i) {
  if (d.plots.size() <= 1) return "";
  return d.plots[i].title.empty() ? "cell " + std::to_string(i + 1) : d.plots[i].title;
}

}  // namespace

std::vector<LintFinding> lint_labels(const FigureData& d) {
  std::vector<LintFinding> out;
  for (const auto& c : d.table.columns) {
    if (!has_unit(d.table, c)) {
      out.push_back(
          {"", "unit", "data column '" + c + "' has no unit (in its name or the units line)"});
    }
  }
  for (std::size_t i = 0; i < d.plots.size(); ++i) {
    const Plot& p = d.plots[i];
    if (p.no_axes) continue;
    const std::pair<const char*, const std::string*> labels[] = {
        {"x", &p.xlabel}, {"y", &p.ylabel}, {"z", &p.zlabel}};
    for (const auto& [axis, label] : labels) {
      if (std::string(axis) == "z" && !p.surface) continue;
      // a cell of a stacked multiplot may leave the shared abscissa to the cell below
      if (label->empty() && d.plots.size() > 1) continue;
      if (!has_unit(*label)) {
        out.push_back({cell_name(d, i), "unit",
                       std::string(axis) + " label '" + *label + "' names no unit in [...]"});
      }
    }
  }
  return out;
}

std::vector<LintFinding> lint_figure(const std::string& dir, const std::string& stem,
                                     const std::string& id, const FigureData& d) {
  std::vector<LintFinding> out = lint_labels(d);
  const fs::path base = fs::absolute(fs::path(dir));
  const std::string csv = (base / (stem + ".csv")).string();
  const CanvasSize canvas = canvas_size(d);
  CanvasSize cell = canvas;
  if (d.plots.size() > 1) {
    cell.width = canvas.width / std::max(1, d.cols);
    cell.height = canvas.height / std::max(1, d.rows);
  }
  const auto tmp = [&](std::size_t i, const char* what) {
    return base / (stem + ".lint-" + std::to_string(i) + "-" + what + ".png");
  };
  const fs::path geom_file = base / (stem + ".lint-geometry.txt");
  const fs::path err = base / (stem + ".lint-errors.txt");

  // Each plot three times with the layout of the report, each time with all but one part
  // drawn in white: the frame (axes, tics, labels), the key, the curves (in black, without the
  // key and its samples, on the plot area of the key's picture). gnuplot prints that area.
  const auto hide_frame = [] {
    return std::string(
        "\nset border lc rgb 'white'\nset tics textcolor rgb 'white'\n"
        "set xlabel textcolor rgb 'white'\nset ylabel textcolor rgb 'white'\n"
        "set y2label textcolor rgb 'white'\nset x2label textcolor rgb 'white'\n"
        "set title textcolor rgb 'white'\n"
        "unset label\nunset arrow\nunset object\nunset grid\n");
  };
  const char* const kinds[] = {"frame", "key", "curves"};
  const double W = 1.5 * cell.width, H = 1.5 * cell.height;  // PNG pixels (reports/render.h)
  std::string script;
  for (std::size_t i = 0; i < d.plots.size(); ++i) {
    if (d.plots[i].surface) continue;  // a 3-D view has no plot area to measure
    for (const std::string kind : {"frame", "key"}) {
      FigureData one;
      one.plots = {d.plots[i]};
      one.plots[0].extra += kind == "frame"
                                ? "\nunset grid\nset key textcolor rgb 'white' box lc rgb 'white'\n"
                                : hide_frame();
      one.plots[0].extra += "LINT_COLOUR = 'white'\n";
      ScriptOptions so;
      so.kind = "png";
      so.output = tmp(i, kind.c_str()).string();
      so.canvas = cell;
      so.line_colour = "rgb LINT_COLOUR";
      script += gnuplot_script(id, id, one, csv, so) + "\nset output\n";
    }
    // the curves on the key picture's plot area
    script += "set lmargin at screen " + std::to_string(1.0 / W) + " * GPVAL_TERM_XMIN\n";
    script += "set rmargin at screen " + std::to_string(1.0 / W) + " * GPVAL_TERM_XMAX\n";
    script += "set bmargin at screen " + std::to_string(1.0 / H) + " * GPVAL_TERM_YMIN\n";
    script += "set tmargin at screen " + std::to_string(1.0 / H) + " * GPVAL_TERM_YMAX\n";
    script += "unset key\nLINT_COLOUR = 'black'\nset output '" +
              gp_quote(tmp(i, "curves").string()) + "'\nreplot\nset output\n";
    script += "set print '" + gp_quote(geom_file.string()) + "' append\n";
    script += "print " + std::to_string(i) +
              ", GPVAL_TERM_XMIN, GPVAL_TERM_XMAX, GPVAL_TERM_YMIN, GPVAL_TERM_YMAX\n"
              "unset print\n";
  }
  std::error_code ec;
  fs::remove(geom_file, ec);
  if (script.empty()) return out;
  const std::string problems = run_gnuplot(script, err);
  if (!problems.empty()) out.push_back({"", "gnuplot", problems});
  std::vector<std::pair<std::size_t, Geometry>> geoms;
  {
    std::ifstream in(geom_file);
    std::size_t i = 0;
    Geometry g;
    while (in >> i >> g.left >> g.right >> g.bottom >> g.top) geoms.emplace_back(i, g);
  }
  fs::remove(geom_file, ec);

  for (const auto& [i, g] : geoms) {
    const Plot& p = d.plots[i];
    const std::string name = cell_name(d, i);
    Picture key, curves, frame;
    const bool read = read_png(tmp(i, "key"), key) && read_png(tmp(i, "curves"), curves) &&
                      read_png(tmp(i, "frame"), frame);
    for (const char* what : kinds) fs::remove(tmp(i, what), ec);
    if (!read) {
      out.push_back({name, "gnuplot", "a lint picture was not written"});
      continue;
    }
    // gnuplot's pixels count from the bottom; the PNG rows from the top.
    const int H = curves.height;
    const int left = static_cast<int>(g.left + 0.5), right = static_cast<int>(g.right + 0.5);
    const int top = H - static_cast<int>(g.top + 0.5),
              bottom = H - static_cast<int>(g.bottom + 0.5);

    const Box k = ink_box(key, 0, 0, key.width - 1, key.height - 1);
    if (!k.empty()) {
      if (k.x0 <= 0 || k.y0 <= 0 || k.x1 >= key.width - 1 || k.y1 >= key.height - 1) {
        out.push_back({name, "key", "the key reaches the edge of the canvas"});
      }
      const int covered = ink_count(curves, k.x0, k.y0, k.x1, k.y1);
      if (covered > kMaxCoveredPixels) {
        out.push_back(
            {name, "key", "the key covers " + std::to_string(covered) + " pixels of curves"});
      }
      const int text = ink_count(frame, k.x0, k.y0, k.x1, k.y1);
      if (text > kMaxCoveredPixels) {
        out.push_back({name, "key",
                       "the key covers " + std::to_string(text) + " pixels of the axes or labels"});
      }
    }
    if (p.square || p.no_axes) continue;  // mode shapes: the ring's own scale, no axes
    for (const auto& [row, where] :
         {std::pair{top + 1, "top"}, std::pair{bottom - kBorderBand, "bottom"}}) {
      const int n = ink_count(curves, left + 1, row, right - 1, row + kBorderBand - 1);
      if (n > kMaxBorderPixels) {
        out.push_back(
            {name, "border", std::to_string(n) + " pixels of curves on the " + where + " border"});
      }
    }
    const Box c = ink_box(curves, left + 1, top + 1, right - 1, bottom - 1);
    if (c.empty()) {
      out.push_back({name, "empty", "no curve inside the plot area"});
      continue;
    }
    const double wx = std::max(1, right - left - 1), wy = std::max(1, bottom - top - 1);
    const double empty_x = 1.0 - (c.x1 - c.x0 + 1) / wx;
    const double empty_y = 1.0 - (c.y1 - c.y0 + 1) / wy;
    if (empty_x > kMaxEmptyFraction) {
      out.push_back({name, "empty",
                     "x axis: " + std::to_string(std::lround(100 * empty_x)) +
                         " % of the span holds no data"});
    }
    if (empty_y > kMaxEmptyFraction && p.wide_y_range.empty()) {
      out.push_back({name, "empty",
                     "y axis: " + std::to_string(std::lround(100 * empty_y)) +
                         " % of the span holds no data"});
    }
  }
  return out;
}

}  // namespace ringtire::report
