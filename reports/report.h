#pragma once
// `ringtire report`: computes every figure of the registry and the thesis tables, writes each
// figure's data (CSV with provenance), plots (SVG, PNG), the tables' CSV, a manifest
// (report.json) and the HTML report (index.html, from templates/report.html.mustache) into one
// self-contained folder. The folder is built under a temporary name and moved into place at the
// end, so an interrupted run never leaves a report that looks complete.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "reports/figure.h"
#include "reports/lint.h"
#include "reports/tables.h"

namespace ringtire::report {

struct ReportOptions {
  std::string out_dir = "report";
  /// Figure ids ("3.1a"), id prefixes ("3.1" = all its panels), table ids ("table-3.2") or
  /// "tables"; empty = everything.
  std::vector<std::string> only;
  int threads = 1;
  std::vector<Assignment> extra;   ///< --set overrides applied to every figure's tire
  std::string command_line;        ///< for provenance
  bool plots = true;               ///< false: data and HTML only (no gnuplot)
  bool lint = false;               ///< run the figure lint (reports/lint.h) on every plot
  /// Replace out_dir even when it is not a folder that ringtire wrote (a file, or a folder of
  /// other files); without it such an out_dir is an error and nothing is touched.
  bool force = false;
};

struct CheckOutcome {
  std::string claim;
  bool pass = false;
  std::string detail;
};

struct FigureResult {
  const FigureSpec* spec = nullptr;
  std::string status;   ///< "computed", "not reproducible", "failed"
  std::string message;  ///< the reason for the last two, or a plotting problem
  FigureData data;
  std::vector<CheckOutcome> checks;
  std::vector<LintFinding> lint;  ///< with ReportOptions::lint
  double compute_s = 0.0;
  double render_s = 0.0;
};

struct ReportResult {
  std::vector<FigureResult> figures;
  std::vector<ReportTable> tables;
  double seconds = 0.0;
  int failed_checks = 0;
  int failed_figures = 0;
  int lint_findings = 0;
};

/// The figures selected by `only` (and the figures their checks compare with). Throws InputError
/// for an id that matches nothing, listing the valid ids.
std::vector<const FigureSpec*> select_figures(const std::vector<std::string>& only);
bool tables_selected(const std::vector<std::string>& only, const std::string& table_id);

/// Computes the figures and their checks (no files). Figures run in parallel on `threads`.
std::vector<FigureResult> compute_figures(const std::vector<const FigureSpec*>& figures,
                                          const std::vector<Assignment>& extra, int threads);

/// Everything, written to options.out_dir.
ReportResult run_report(const ReportOptions& options);

/// File stem of a figure: "fig-3.1a".
std::string figure_stem(const std::string& id);

/// The current time, "2026-12-22 01:30:00 UTC".
std::string utc_now();

/// The fields every report.json starts with: ringtire_version, commit, command, generated (now)
/// and, when kind is not empty, kind and complete = true.
nlohmann::json manifest_header(const std::string& command_line, const std::string& kind);

/// HTML of a caption, claim or note: escaped, with the report's plain-text sub- and superscripts
/// (ω_ni, k_{w}, m^2) typeset as <sub>/<sup>.
std::string html_text(const std::string& text);

/// A report's folders: the final one, the one it is written in (out.partial), and the previous
/// report's (out.old) while it is being replaced.
struct ReportFolders {
  std::filesystem::path out, work, old;
};
/// Checks that every folder the run will replace is one ringtire wrote (or, with `force`, any
/// but the root), then creates the empty work folder with its marker. InputError naming `option`
/// (the command's name of the folder option).
ReportFolders prepare_report_folders(const std::string& out_dir, bool force,
                                     const std::string& option = "--out");
/// Moves the finished report (folders.work) into place, replacing the previous one.
void publish_report(const ReportFolders& folders);

}  // namespace ringtire::report
