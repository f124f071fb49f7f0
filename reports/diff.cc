#include "reports/diff.h"

#include <algorithm>
#include <boost/iostreams/copy.hpp>
#include <boost/iostreams/filter/gzip.hpp>
#include <boost/iostreams/filtering_stream.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <kainjow/mustache.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "reports/data_table.h"
#include "reports/embedded.h"
#include "reports/render.h"
#include "ringtire/version.h"
#include <ringtire/params.h>
#include "sweeps/files.h"
#include <ringtire/table.h>

namespace ringtire::report {
namespace fs = std::filesystem;
namespace mu = kainjow::mustache;

namespace {

bool is_gzip(const fs::path& p) { return p.extension() == ".gz"; }

/// The text of a data file; a .csv.gz file is decompressed.
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw InputError("cannot read '" + p.string() + "'");
  std::ostringstream ss;
  if (is_gzip(p)) {
    try {
      boost::iostreams::filtering_istream z;
      z.push(boost::iostreams::gzip_decompressor());
      z.push(in);
      boost::iostreams::copy(z, ss);
    } catch (const std::exception& e) {
      throw InputError("'" + p.string() + "' is not a valid gzip file: " + e.what());
    }
  } else {
    ss << in.rdbuf();
  }
  return ss.str();
}

std::string g(double v) { return output::number_text(v, 6); }

/// The data part of a CSV (provenance comments removed), for the bitwise "same" verdict.
std::string data_lines(const std::string& text) {
  std::string out;
  std::istringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) {
    if (!line.empty() && line[0] == '#') continue;
    out += line + "\n";
  }
  return out;
}

/// Resonance positions of |y| over x: interior local maxima, refined by a parabola through the
/// three points around each (in x, log|y|).
std::vector<double> peaks(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> out;
  for (std::size_t i = 1; i + 1 < y.size(); ++i) {
    const double a = std::abs(y[i - 1]), b = std::abs(y[i]), c = std::abs(y[i + 1]);
    if (!(b > a && b >= c) || a <= 0 || c <= 0) continue;
    const double la = std::log(a), lb = std::log(b), lc = std::log(c);
    const double den = la - 2 * lb + lc;
    double t = den != 0 ? 0.5 * (la - lc) / den : 0.0;  // offset in grid steps, |t| <= 1/2
    t = std::clamp(t, -0.5, 0.5);
    out.push_back(t >= 0 ? x[i] + t * (x[i + 1] - x[i]) : x[i] + t * (x[i] - x[i - 1]));
  }
  return out;
}

bool strictly_increasing(const std::vector<double>& v) {
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (!(v[i] > v[i - 1])) return false;
  }
  return v.size() > 2;
}

bool has_manifest_complete(const fs::path& dir) {
  const fs::path m = dir / "report.json";
  if (!fs::exists(m)) return true;  // a bare data folder (a baseline) counts as complete
  try {
    const auto j = nlohmann::json::parse(slurp(m));
    return j.value("complete", true);
  } catch (const std::exception&) {
    return true;
  }
}

/// The data files of a folder by their CSV name: NAME.csv, or NAME.csv.gz (a compressed
/// baseline). InputError when both exist for one name.
std::map<std::string, fs::path> csv_files(const fs::path& dir) {
  std::map<std::string, fs::path> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    std::string name = e.path().filename().string();
    const bool gz = name.size() > 7 && name.compare(name.size() - 7, 7, ".csv.gz") == 0;
    if (gz) name.resize(name.size() - 3);
    if (!gz && e.path().extension() != ".csv") continue;
    if (!out.emplace(name, e.path()).second) {
      throw InputError("'" + dir.string() + "' holds both " + name + " and " + name +
                       ".gz: keep one");
    }
  }
  return out;
}

}  // namespace

namespace {

/// Records a regression; the first five problems are kept for the message.
void add_problem(FileDiff& d, const std::string& p) {
  d.regression = true;
  if (d.problems.size() < 5) d.problems.push_back(p);
}

/// Every value of table b against the same cell of a (same columns and rows), with the
/// tolerance of its column kind; updates the worst relative change.
void compare_values(const DataTable& a, const DataTable& b, const DiffOptions& o, FileDiff& d) {
  for (std::size_t c = 0; c < a.columns.size(); ++c) {
    const bool freq = is_frequency_column(a.columns[c]);
    const bool error = is_error_column(a.columns[c]);
    const double rtol = error ? 0.0 : freq ? o.freq_shift_tol : o.rtol;
    const double atol = error ? std::max(o.atol, o.error_atol) : o.atol;
    for (std::size_t r = 0; r < a.rows.size(); ++r) {
      const double x = a.rows[r][c];
      const double y = b.rows[r][c];
      if (std::isnan(x) || std::isnan(y)) {
        if (std::isnan(x) != std::isnan(y)) {
          add_problem(d, a.columns[c] + " row " + std::to_string(r + 1) + ": " +
                             (std::isnan(x) ? "no value in the baseline, " + g(y) + " now"
                                            : g(x) + " in the baseline, no value now"));
        }
        continue;
      }
      const double diff = std::abs(x - y);
      const double rel = diff / std::max(std::abs(x), 1e-300);
      if (rel > d.max_rel && diff > atol) {
        d.max_rel = rel;
        d.worst_column = a.columns[c];
      }
      if (diff > atol + rtol * std::abs(x)) {
        add_problem(d,
                    a.columns[c] + " row " + std::to_string(r + 1) + ": " + g(x) + " -> " + g(y) +
                        (error ? " (absolute " + g(diff) + ", error-column tolerance " + g(atol)
                               : " (relative " + g(rel) +
                                     (freq ? ", frequency tolerance " : ", tolerance ") + g(rtol)) +
                        ")");
      }
    }
  }
}

/// Resonance positions of series over a frequency axis: the same count, each within the
/// frequency-shift tolerance.
void compare_resonances(const DataTable& a, const DataTable& b, const DiffOptions& o, FileDiff& d) {
  if (a.columns.empty() || !is_frequency_column(a.columns[0])) return;
  const auto xa = a.column(a.columns[0]);
  if (!strictly_increasing(xa)) return;
  for (std::size_t c = 1; c < a.columns.size(); ++c) {
    if (is_frequency_column(a.columns[c]) || is_error_column(a.columns[c])) continue;
    const auto pa = peaks(xa, a.column(a.columns[c]));
    const auto pb = peaks(b.column(b.columns[0]), b.column(b.columns[c]));
    if (pa.size() != pb.size()) {
      add_problem(d, a.columns[c] + ": " + std::to_string(pa.size()) +
                         " resonances in the baseline, " + std::to_string(pb.size()) + " now");
      continue;
    }
    for (std::size_t k = 0; k < pa.size(); ++k) {
      const double shift = std::abs(pb[k] - pa[k]) / pa[k];
      if (shift > o.freq_shift_tol) {
        add_problem(d, a.columns[c] + ": resonance " + std::to_string(k + 1) + " moved " +
                           g(pa[k]) + " -> " + g(pb[k]) + " (relative " + g(shift) + ")");
      }
    }
  }
}

}  // namespace

FileDiff diff_csv(const std::string& file, const std::string& baseline_text,
                  const std::string& new_text, const DiffOptions& o) {
  FileDiff d;
  d.file = file;
  if (data_lines(baseline_text) == data_lines(new_text)) {
    d.status = "same";
    return d;
  }
  DataTable a, b;
  try {
    a = parse_data_csv(baseline_text, "baseline " + file);
    b = parse_data_csv(new_text, "new " + file);
  } catch (const std::exception& e) {
    add_problem(d, e.what());
  }
  if (!d.regression && a.columns != b.columns) add_problem(d, "the columns differ");
  if (!d.regression && a.rows.size() != b.rows.size()) {
    add_problem(d, "rows: baseline " + std::to_string(a.rows.size()) + ", new " +
                       std::to_string(b.rows.size()));
  }
  if (!d.regression) {
    compare_values(a, b, o, d);
    compare_resonances(a, b, o, d);
  }
  d.status = d.regression ? "REGRESSION" : "within tolerance";
  return d;
}

DiffResult diff_reports(const std::string& baseline_dir, const std::string& new_dir,
                        const DiffOptions& o) {
  for (const auto& [dir, what] : {std::pair{baseline_dir, "BASELINE_DIR"}, std::pair{new_dir, "NEW_DIR"}}) {
    if (!fs::is_directory(dir)) {
      throw InputError(std::string(what) + " '" + dir + "' is not a folder");
    }
  }
  if (!(o.rtol >= 0) || !(o.atol >= 0) || !(o.freq_shift_tol >= 0) || !(o.error_atol >= 0)) {
    throw InputError("--rtol, --atol, --freq-shift-tol and --error-atol must be >= 0 (got " +
                     g(o.rtol) + ", " + g(o.atol) + ", " + g(o.freq_shift_tol) + ", " +
                     g(o.error_atol) + ")");
  }
  const auto base_files = csv_files(baseline_dir);
  const auto new_files = csv_files(new_dir);
  if (base_files.empty()) {
    throw InputError("BASELINE_DIR '" + baseline_dir + "' holds no CSV data files");
  }
  const bool complete = has_manifest_complete(new_dir);
  DiffResult res;
  for (const auto& [f, base_path] : base_files) {
    if (!new_files.count(f)) {
      FileDiff d;
      d.file = f;
      d.status = complete ? "missing" : "not in this report";
      d.regression = complete;
      if (complete) d.problems.push_back("not in the new report");
      res.files.push_back(d);
      continue;
    }
    res.files.push_back(diff_csv(f, slurp(base_path), slurp(new_files.at(f)), o));
  }
  for (const auto& [f, new_path] : new_files) {
    if (base_files.count(f)) continue;
    FileDiff d;
    d.file = f;
    d.status = "new";
    res.files.push_back(d);
  }
  for (const auto& f : res.files) res.regressions += f.regression ? 1 : 0;
  return res;
}

namespace {

/// The summary table's row of one file.
mu::data diff_row(const FileDiff& f) {
  mu::data r;
  r.set("file", f.file);
  r.set("status", f.status);
  r.set("cls", f.regression                                             ? "fail"
               : (f.status == "same" || f.status == "within tolerance") ? "pass"
                                                                        : "other");
  r.set("max_rel", f.max_rel > 0 ? g(f.max_rel) : std::string(""));
  r.set("worst", f.worst_column);
  std::string p;
  for (const auto& s : f.problems) p += (p.empty() ? "" : "; ") + s;
  r.set("problems", p);
  return r;
}

/// The overlay plot of a changed figure: every data column of the new table over the first (or
/// the row number when that is not monotone), the baseline's in grey beneath.
Plot overlay_plot(const DataTable& t, const DataTable& base_table, const fs::path& bpath,
                  const fs::path& npath) {
  const bool mono = strictly_increasing(t.column(t.columns[0]));
  Plot plot;
  plot.xlabel = mono ? t.columns[0] : "row";
  plot.ylabel = "value";
  plot.logx = mono && t.columns[0].find("_hz") == std::string::npos &&
              t.column(t.columns[0]).front() > 0 &&
              t.column(t.columns[0]).back() / t.column(t.columns[0]).front() > 100;
  plot.extra = "set key outside right top";
  int style = 1;
  for (std::size_t c = 1; c < t.columns.size(); ++c) {
    const std::string x = mono ? "1" : "0";
    const std::string y = "(column('" + t.columns[c] + "'))";
    if (base_table.has(t.columns[c]) && base_table.has(t.columns[0])) {
      plot.curves.push_back({x + ":" + y, "", 8, false, true, false, bpath.string()});
    }
    plot.curves.push_back({x + ":" + y, t.columns[c], style, false, false, false, npath.string()});
    style = style % 7 + 1;
  }
  return plot;
}

/// Draws the overlay of one changed figure file into `out`; appends any problem to `problems`.
/// Returns its entry for the page, or an empty value when none was drawn.
std::optional<mu::data> draw_overlay(const std::string& file, const fs::path& base_path,
                                     const fs::path& new_path, const fs::path& out,
                                     std::string& problems) {
  // gnuplot reads plain CSV: a compressed file is plotted from a copy beside the page.
  auto plain = [&](const fs::path& p, const std::string& tag) {
    if (!is_gzip(p)) return fs::absolute(p);
    const fs::path copy = out / (tag + "-" + file);
    std::ofstream(copy, std::ios::binary) << slurp(p);
    return copy;
  };
  DataTable t;
  fs::path bpath, npath;
  try {
    bpath = plain(base_path, "baseline");
    npath = plain(new_path, "new");
    t = parse_data_csv(slurp(npath), file);
  } catch (const std::exception& e) {
    problems += file + ": " + e.what() + "\n";
    return std::nullopt;
  }
  DataTable base_table;
  try {
    base_table = parse_data_csv(slurp(bpath), file);
  } catch (const std::exception&) {
    // a malformed baseline: the new series are drawn alone
  }
  FigureData fd;
  fd.plots.push_back(overlay_plot(t, base_table, bpath, npath));
  const std::string stem = "overlay-" + file.substr(0, file.size() - 4);
  // render_figure reads "<stem>.csv" for curves without their own file: none here
  const std::string err =
      render_figure(out.string(), stem, file, file + ": baseline (grey) and new (colour)", fd);
  if (!err.empty()) problems += file + ": " + err + "\n";
  mu::data ov;
  ov.set("file", file);
  ov.set("svg", stem + ".svg");
  return ov;
}

}  // namespace

std::string write_diff_html(const DiffResult& result, const std::string& baseline_dir,
                            const std::string& new_dir, const std::string& html_dir,
                            const DiffOptions& o, const std::string& command_line) {
  const fs::path out = fs::absolute(fs::path(html_dir));
  fs::create_directories(out);
  std::string problems;
  mu::data rows{mu::data::type::list};
  mu::data overlays{mu::data::type::list};
  const auto base_files = csv_files(baseline_dir);
  const auto new_files = csv_files(new_dir);
  for (const auto& f : result.files) {
    rows.push_back(diff_row(f));
    const bool changed = f.status == "REGRESSION" || f.status == "within tolerance";
    if (!changed || f.file.rfind("fig-", 0) != 0) continue;
    if (!base_files.count(f.file) || !new_files.count(f.file)) continue;
    if (auto ov =
            draw_overlay(f.file, base_files.at(f.file), new_files.at(f.file), out, problems)) {
      overlays.push_back(*ov);
    }
  }
  mu::data page;
  page.set("version", std::string(kVersion));
  page.set("commit", std::string(kGitCommit));
  page.set("command", command_line);
  page.set("baseline", baseline_dir);
  page.set("new", new_dir);
  page.set("rtol", g(o.rtol));
  page.set("atol", g(o.atol));
  page.set("ftol", g(o.freq_shift_tol));
  page.set("regressions", std::to_string(result.regressions));
  page.set("ok", result.regressions == 0);
  page.set("rows", rows);
  page.set("overlays", overlays);
  mu::mustache tmpl{std::string(embedded_file("templates/diff.html.mustache"))};
  if (!tmpl.is_valid()) throw std::runtime_error("diff.html.mustache: " + tmpl.error_message());
  files::write_file_atomically((out / "index.html").string(), tmpl.render(page), "--html page");
  files::write_file_atomically((out / "report.css").string(),
                               std::string(embedded_file("templates/report.css")), "--html page");
  return problems;
}

}  // namespace ringtire::report
