#include "reports/sweep_report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <kainjow/mustache.hpp>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>

#include "reports/embedded.h"
#include "reports/render.h"
#include "reports/report.h"
#include "ringtire/version.h"
#include "sweeps/files.h"
#include <ringtire/params.h>
#include <ringtire/sweep/output.h>
#include <ringtire/table.h>

namespace ringtire::report {
namespace fs = std::filesystem;
namespace mu = kainjow::mustache;
using sweeps::ResponseAnalysis;
using sweeps::SweepAnalysis;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// The share of each parameter's row that its bars fill (the rest separates the rows).
constexpr double kBarGroupHeight = 0.7;

std::string num(double v) { return output::number_text(v, 4); }

std::string response_name(const ResponseAnalysis& r) { return r.quantity + "[" + r.label + "]"; }

/// A response in the words of a plot (gnuplot enhanced text takes '_' for a subscript).
std::string response_words(const ResponseAnalysis& r) {
  std::string q = r.quantity;
  std::replace(q.begin(), q.end(), '_', ' ');
  return q + ", " + r.label;
}

std::string quantity_words(const ResponseAnalysis& r) {
  std::string q = r.quantity;
  std::replace(q.begin(), q.end(), '_', ' ');
  return q;
}

/// The unit a response is shown in: frequencies in Hz, everything else as stored.
struct DisplayUnit {
  std::string unit;
  double scale = 1.0;
};
DisplayUnit display_unit(const std::string& unit) {
  if (unit == "rad/s") return {"Hz", 1.0 / (2.0 * std::numbers::pi)};
  return {unit.empty() ? "-" : unit, 1.0};
}

/// "kw [N/m^2]": the parameter with its unit.
std::string parameter_label(const SweepAnalysis& a, std::size_t i) {
  return a.parameters[i] + " [" + (a.units[i].empty() ? "-" : a.units[i]) + "]";
}

/// Tics at a round step (1, 2.5 or 5 times a power of ten) giving about four intervals over lo ..
/// hi, in plain digits (gnuplot's
/// own choice crowds six-digit stiffnesses into each other on a cell 360 px wide).
std::string linear_tics(double lo, double hi) {
  const double raw = (hi - lo) / 4.0;
  if (!(raw > 0.0) || !std::isfinite(raw)) return "";
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / mag;
  const double step = (norm < 1.7 ? 1.0 : norm < 3.7 ? 2.5 : norm < 7.5 ? 5.0 : 10.0) * mag;
  std::string s = "set xtics " + output::number_text(step, 6) + "\n";
  if (std::max(std::abs(lo), std::abs(hi)) >= 1e4) s += "set format x '%.0f'\n";
  return s;
}

/// The file-name part of a response: quantity and column number.
std::string slug(const ResponseAnalysis& r) { return r.quantity + "-" + std::to_string(r.column); }

/// One bar series of a tornado: values with an optional interval.
struct Bars {
  std::string column;  ///< data column ("S1"; the interval in S1_low, S1_high)
  std::string title;   ///< legend (enhanced text)
  std::vector<double> value, low, high;
};

struct TornadoInput {
  std::string what;  ///< "Sobol' indices", for the heading
  std::string xlabel;
  std::string unit;      ///< of the bars
  std::string interval;  ///< legend of the intervals ("" = none)
  std::vector<Bars> bars;
  std::vector<double> total;  ///< the sort key per parameter
  std::string caption;
};

std::string interval_words(const SweepAnalysis& a) {
  return a.method == "sobol" || a.method == "dgsm" ? "bootstrap percentile interval" : "";
}

/// What a tornado shows of one analysis of one response.
TornadoInput tornado_input(const SweepAnalysis& a, const ResponseAnalysis& r) {
  TornadoInput t;
  const std::size_t k = a.parameters.size();
  if (a.method == "sobol") {
    t.what = "Sobol' indices";
    t.xlabel = "Sobol' index [-]";
    t.unit = "-";
    t.bars = {{"S1", "first order S_1", r.sobol.S1, r.sobol.S1_low, r.sobol.S1_high},
              {"ST", "total S_T", r.sobol.ST, r.sobol.ST_low, r.sobol.ST_high}};
    t.total = r.sobol.ST;
    t.caption =
        "First-order S1 (Saltelli et al. 2010) and total ST (Jansen 1999) Sobol' indices of the " +
        a.design + " design of " + std::to_string(a.points) +
        " points, with their bootstrap percentile intervals, the parameters sorted by ST.";
  } else if (a.method == "dgsm") {
    t.what = "DGSM bounds of the total indices";
    t.xlabel = "upper bound of S_T, (b − a)^2 ν / (π^2 D) [-]";
    t.unit = "-";
    t.bars = {{"ST_bound", "DGSM bound (b − a)^2 ν / (π^2 D) ≥ S_T", r.dgsm.bound, r.dgsm.bound_low,
               r.dgsm.bound_high}};
    t.total = r.dgsm.bound;
    t.caption =
        "The derivative-based measure nu = E[(df/dp)^2] (Sobol' & Kucherenko 2009), "
        "normalised to the upper bound (b - a)^2 nu / (pi^2 D) of the total Sobol' "
        "index of a uniform parameter (Lamboni et al. 2013), from the " +
        a.design + " design of " + std::to_string(a.points) +
        " points, with its bootstrap percentile interval, the parameters sorted by it.";
  } else {
    const DisplayUnit u = display_unit(r.unit);
    t.what = "Morris elementary effects";
    t.xlabel = "effect over the parameter's range [" + u.unit + "]";
    t.unit = u.unit;
    std::vector<double> mu_star, sigma;
    for (std::size_t i = 0; i < k; ++i) {
      mu_star.push_back(u.scale * r.morris.mu_star[i]);
      sigma.push_back(u.scale * r.morris.sigma[i]);
    }
    const std::vector<double> none(k, kNaN);
    t.bars = {{"mu_star", "μ* mean |effect|", mu_star, none, none},
              {"sigma", "σ spread of the effects", sigma, none, none}};
    t.total = mu_star;
    t.caption =
        "Morris (1991) elementary effects over each parameter's whole range: mu* (the "
        "mean of |EE|, Campolongo et al. 2007) and their standard deviation sigma (a "
        "large sigma: interactions or a curved response), the parameters sorted by mu*.";
  }
  t.interval = interval_words(a);
  return t;
}

SweepFigure tornado_figure(const SweepAnalysis& a, const ResponseAnalysis& r) {
  const TornadoInput in = tornado_input(a, r);
  const std::size_t k = a.parameters.size();
  SweepFigure f;
  f.kind = "tornado";
  f.method = a.method;
  f.response = response_name(r);
  f.id = "tornado-" + a.method + "-" + slug(r);
  f.title = in.what + " of " + f.response;
  f.caption = in.caption;
  // The rows sorted by the total effect, largest first; position k is the top of the plot. A
  // NaN (an index that could not be estimated) goes last.
  std::vector<std::size_t> order(k);
  for (std::size_t i = 0; i < k; ++i) order[i] = i;
  const auto key = [&](std::size_t i) {
    return std::isfinite(in.total[i]) ? in.total[i] : -std::numeric_limits<double>::infinity();
  };
  std::stable_sort(order.begin(), order.end(), [&](auto x, auto y) { return key(x) > key(y); });
  DataTable& t = f.data.table;
  t.columns = {"position", "parameter"};
  t.units = {{"position", "-"}, {"parameter", "-"}};
  for (const Bars& b : in.bars) {
    for (const std::string& c : {b.column, b.column + "_low", b.column + "_high"}) {
      t.columns.push_back(c);
      t.units.emplace_back(c, in.unit);
    }
  }
  double lo = 0.0, hi = 0.0;
  std::string tics;
  for (std::size_t rank = 0; rank < k; ++rank) {
    const std::size_t i = order[rank];
    const double position = static_cast<double>(k - rank);
    std::vector<double> row = {position, static_cast<double>(i + 1)};
    for (const Bars& b : in.bars) {
      for (double v : {b.value[i], b.low[i], b.high[i]}) {
        row.push_back(v);
        if (std::isfinite(v)) {
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
      }
    }
    t.add_row(std::move(row));
    tics += std::string(tics.empty() ? "" : ", ") + "'" + gp_quote(parameter_label(a, i)) + "' " +
            num(position);
  }
  if (!(hi > lo)) hi = lo + 1.0;
  const double pad = 0.06 * (hi - lo);
  Plot p;
  p.title = in.what + ": " + response_words(r);
  p.xlabel = in.xlabel;
  p.ylabel = "parameter [unit]";
  p.extra = "set ytics (" + tics +
            ")\nset grid xtics noytics\nset yrange [0.4:" + num(static_cast<double>(k) + 0.6) +
            "]\nset xrange [" + num(lo < 0 ? lo - pad : 0.0) + ":" + num(hi + pad) +
            "]\nset style fill solid 0.55 border\n";
  const double h = kBarGroupHeight / static_cast<double>(in.bars.size());
  for (std::size_t j = 0; j < in.bars.size(); ++j) {
    const Bars& b = in.bars[j];
    // bar j's centre, the first series on top within its parameter's row
    const std::string y = "(column('position') + " +
                          num(kBarGroupHeight / 2 - h * (static_cast<double>(j) + 0.5)) + ")";
    const std::string v = "column('" + b.column + "')";
    Curve bar;
    bar.using_expr = "(0.5 * " + v + "):" + y + ":(0):(" + v + "):(" + y + " - " + num(0.42 * h) +
                     "):(" + y + " + " + num(0.42 * h) + ")";
    bar.with = "boxxyerror";
    bar.title = b.title;
    bar.style = static_cast<int>(j) + 1;
    p.curves.push_back(bar);
  }
  bool first_interval = true;
  for (std::size_t j = 0; j < in.bars.size(); ++j) {
    const Bars& b = in.bars[j];
    if (std::none_of(b.low.begin(), b.low.end(), [](double v) { return std::isfinite(v); })) {
      continue;
    }
    const std::string y = "(column('position') + " +
                          num(kBarGroupHeight / 2 - h * (static_cast<double>(j) + 0.5)) + ")";
    Curve ci;
    ci.using_expr = "(column('" + b.column + "')):" + y + ":(column('" + b.column +
                    "_low')):(column('" + b.column + "_high'))";
    ci.with = "xerrorbars pt 7 ps 0.5";
    ci.title = first_interval ? in.interval : "";
    ci.thin = true;
    first_interval = false;
    p.curves.push_back(ci);
  }
  f.data.plots = {p};
  return f;
}

SweepFigure scatter_figure(const std::string& path, const SweepAnalysis& a,
                           const ResponseAnalysis& r) {
  const std::size_t k = a.parameters.size();
  const DisplayUnit u = display_unit(r.unit);
  SweepFigure f;
  f.kind = "scatter";
  f.response = response_name(r);
  f.id = "scatter-" + slug(r);
  f.title = f.response + " against each parameter";
  f.caption = "The response at each of the " + std::to_string(a.points) + " points of the " +
              a.design + " design" + (u.scale != 1.0 ? ", in Hz" : "") +
              ": a band that tilts shows a parameter's effect, its width the effect of the "
              "others.";
  const sweeps::DatasetValues d = sweeps::read_dataset(path, "quantities/" + r.quantity);
  const std::size_t cols = d.dims.size() > 1 ? static_cast<std::size_t>(d.dims[1]) : 1;
  DataTable& t = f.data.table;
  std::vector<std::vector<double>> x;
  for (std::size_t i = 0; i < k; ++i) {
    t.columns.push_back(a.parameters[i]);
    t.units.emplace_back(a.parameters[i], a.units[i].empty() ? "-" : a.units[i]);
    x.push_back(sweeps::read_dataset(path, "points/" + a.parameters[i]).values);
  }
  t.columns.push_back("response");
  t.units.emplace_back("response", u.unit);
  for (std::size_t p = 0; p < a.points; ++p) {
    std::vector<double> row;
    for (std::size_t i = 0; i < k; ++i) row.push_back(x[i][p]);
    const double y = d.values[p * cols + r.column];
    row.push_back(std::isfinite(y) ? u.scale * y : kNaN);
    t.add_row(std::move(row));
  }
  f.data.cols = static_cast<int>(std::min<std::size_t>(k, 3));
  f.data.rows = static_cast<int>((k + 2) / 3);
  for (std::size_t i = 0; i < k; ++i) {
    Plot p;
    p.xlabel = parameter_label(a, i);
    // the response's label on the first cell of each row only
    if (i % 3 == 0) p.ylabel = quantity_words(r) + " [" + u.unit + "]";
    p.title = response_words(r);
    p.logx = a.spacing[i] == "log";
    if (!p.logx) p.extra = linear_tics(a.from[i], a.to[i]);
    Curve c;
    c.using_expr = "(column('" + a.parameters[i] + "')):(column('response'))";
    c.with = "points pt 7 ps 0.3";
    c.style = 1;
    p.curves = {c};
    f.data.plots.push_back(p);
  }
  if (k == 1) f.data.cols = f.data.rows = 1;
  return f;
}

std::vector<std::string> provenance(const SweepReportOptions& o, const SweepAnalysis& a,
                                    const std::string& what) {
  // built with append (GCC 12 warns falsely, -Wrestrict, on " " + std::string)
  std::string params = "parameter numbers:";
  for (std::size_t i = 0; i < a.parameters.size(); ++i) {
    params.append(" ").append(std::to_string(i + 1)).append(" = ").append(a.parameters[i]);
    if (i + 1 < a.parameters.size()) params.append(",");
  }
  return {std::string("ringtire ") + kVersion + " (" + kGitCommit + "): " + o.command_line,
          "sweep file: " + o.sweep_file + ", " + a.design + " design of " +
              std::to_string(a.points) + " points",
          what, params};
}

void write_file(const fs::path& p, const std::string& content) {
  files::write_file_atomically(p.string(), content, "report file");
}

mu::data page_data(const SweepReportOptions& o, const SweepAnalysis& design,
                   const SweepReportResult& r) {
  mu::data page;
  page.set("file", o.sweep_file);
  page.set("design", design.design);
  page.set("points", std::to_string(design.points));
  page.set("version", std::string(kVersion));
  page.set("commit", std::string(kGitCommit));
  page.set("command", o.command_line);
  page.set("generated", utc_now());
  std::string methods;
  for (const auto& m : r.methods) methods += (methods.empty() ? "" : ", ") + m;
  page.set("methods", methods);
  mu::data params{mu::data::type::list};
  for (std::size_t i = 0; i < design.parameters.size(); ++i) {
    mu::data pd;
    pd.set("name", design.parameters[i]);
    pd.set("unit", html_text(design.units[i]));
    pd.set("from", output::number_text(design.from[i], 6));
    pd.set("to", output::number_text(design.to[i], 6));
    pd.set("spacing", design.spacing[i]);
    params.push_back(pd);
  }
  page.set("params", params);
  // the figures grouped by response, in the order computed
  mu::data responses{mu::data::type::list};
  std::string current;
  mu::data figs{mu::data::type::list};
  int index = 0;
  const auto flush = [&] {
    if (current.empty()) return;
    mu::data rd;
    rd.set("name", current);
    rd.set("anchor", "response-" + std::to_string(index++));
    rd.set("figures", figs);
    responses.push_back(rd);
    figs = mu::data{mu::data::type::list};
  };
  for (const auto& f : r.figures) {
    if (f.response != current) {
      flush();
      current = f.response;
    }
    mu::data fd;
    const std::string stem = figure_stem(f.id);
    fd.set("id", f.id);
    fd.set("title", html_text(f.title));
    fd.set("alt", f.title);
    fd.set("caption", html_text(f.caption));
    fd.set("plots", o.plots);
    fd.set("svg", stem + ".svg");
    fd.set("png", stem + ".png");
    fd.set("csv", stem + ".csv");
    if (!f.problem.empty()) fd.set("problem", f.problem);
    figs.push_back(fd);
  }
  flush();
  page.set("responses", responses);
  return page;
}

nlohmann::json manifest(const SweepReportOptions& o, const SweepReportResult& r) {
  nlohmann::json j = manifest_header(o.command_line, "sweep-report");
  j["sweep_file"] = o.sweep_file;
  j["methods"] = r.methods;
  j["figures"] = nlohmann::json::array();
  for (const auto& f : r.figures) {
    const std::string stem = figure_stem(f.id);
    j["figures"].push_back({{"id", f.id},
                            {"kind", f.kind},
                            {"method", f.method},
                            {"response", f.response},
                            {"csv", stem + ".csv"},
                            {"svg", o.plots ? stem + ".svg" : ""},
                            {"png", o.plots ? stem + ".png" : ""},
                            {"problem", f.problem}});
  }
  return j;
}

}  // namespace

void SweepReportOptions::validate() const {
  if (out_dir.empty()) throw InputError("--report: the report folder must not be empty");
  if (out_dir.find('\'') != std::string::npos) {
    throw InputError("--report '" + out_dir + "': the folder name must not contain a quote");
  }
  if (threads < 1 || threads > 256) {
    throw InputError("--threads " + std::to_string(threads) + ": must be in [1, 256]");
  }
}

void SweepReportOptions::check_folder() const {
  validate();
  const ReportFolders folders = prepare_report_folders(out_dir, force, "--report");
  std::error_code ec;
  fs::remove_all(folders.work, ec);
}

SweepReportResult compute_sweep_report(const SweepReportOptions& o, const SweepAnalysis& current) {
  o.validate();
  const std::vector<SweepAnalysis> stored = sweeps::read_analyses(o.sweep_file);
  SweepReportResult r;
  // Sobol' first, then the DGSM bound of the same total index, then Morris.
  std::vector<const SweepAnalysis*> tornado_order;
  for (const char* m : {"sobol", "dgsm", "morris"}) {
    for (const auto& a : stored) {
      if (a.method == m) {
        tornado_order.push_back(&a);
        r.methods.push_back(a.method);
      }
    }
  }
  for (const auto& a : stored) {
    if (a.method == "surface") r.methods.push_back(a.method);
  }
  for (const ResponseAnalysis& resp : current.responses) {
    for (const SweepAnalysis* a : tornado_order) {
      for (const ResponseAnalysis& s : a->responses) {
        if (s.quantity == resp.quantity && s.column == resp.column) {
          r.figures.push_back(tornado_figure(*a, s));
        }
      }
    }
    r.figures.push_back(scatter_figure(o.sweep_file, current, resp));
  }
  return r;
}

SweepReportResult run_sweep_report(const SweepReportOptions& o, const SweepAnalysis& current) {
  o.validate();
  const ReportFolders folders = prepare_report_folders(o.out_dir, o.force, "--report");
  SweepReportResult r = compute_sweep_report(o, current);
  for (const auto& f : r.figures) {
    write_file(folders.work / (figure_stem(f.id) + ".csv"),
               to_csv(f.data.table, provenance(o, current, "figure " + f.id + ": " + f.title)));
  }
  if (o.plots) {
    const long n = static_cast<long>(r.figures.size());
    // one gnuplot process per figure; each result slot written by one thread
#pragma omp parallel for schedule(dynamic, 1) num_threads(o.threads)
    for (long i = 0; i < n; ++i) {
      SweepFigure& f = r.figures[static_cast<std::size_t>(i)];
      f.problem = render_figure(folders.work.string(), figure_stem(f.id), f.id, f.title, f.data);
    }
  }
  mu::mustache tmpl{std::string(embedded_file("templates/sweep_report.html.mustache"))};
  if (!tmpl.is_valid()) {
    throw std::runtime_error("sweep_report.html.mustache: " + tmpl.error_message());
  }
  write_file(folders.work / "index.html", tmpl.render(page_data(o, current, r)));
  write_file(folders.work / "report.css", std::string(embedded_file("templates/report.css")));
  write_file(folders.work / "report.json", manifest(o, r).dump(2) + "\n");
  publish_report(folders);
  return r;
}

}  // namespace ringtire::report
