#include "reports/report.h"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <kainjow/mustache.hpp>
#include <map>
#include <set>
#include <sstream>

#include "reports/embedded.h"
#include "reports/render.h"
#include "ringtire/version.h"
#include "sweeps/files.h"
#include <ringtire/table.h>

namespace ringtire::report {
namespace fs = std::filesystem;
namespace mu = kainjow::mustache;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// v with `digits` significant digits.
std::string fmt(double v, int digits) { return output::number_text(v, digits); }

void write_file(const fs::path& p, const std::string& content) {
  files::write_file_atomically(p.string(), content, "report file");
}

/// The file that marks a folder as a report written by ringtire: only such a folder (or a missing
/// or empty one) is ever replaced or deleted, so that --out never destroys a user's files.
constexpr const char* kReportMarker = ".ringtire-report";

/// A report folder written before the marker existed: its report.json names ringtire's version.
bool older_report(const fs::path& dir) {
  try {
    const std::string json = files::read_regular_file((dir / "report.json").string(), "report.json");
    return json.find("\"ringtire_version\"") != std::string::npos;
  } catch (const InputError&) {
    return false;
  }
}

/// InputError unless ringtire may replace or delete `dir` (missing, an empty folder, or a folder
/// with the marker); with `force`, anything but the file system root is replaced.
void check_replaceable(const fs::path& dir, const std::string& what, bool force) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(dir, ec);
  if (!fs::exists(st)) return;
  if (force) {
    if (dir == dir.root_path()) throw InputError(what + " '" + dir.string() + "' is the root folder");
    return;
  }
  if (fs::is_directory(st)) {
    if (fs::exists(dir / kReportMarker) || fs::is_empty(dir, ec) || older_report(dir)) return;
    throw InputError(what + " '" + dir.string() +
                     "' is a folder that ringtire did not write (it has no " + kReportMarker +
                     " file) and is not empty: choose another --out folder, or give --force to "
                     "replace it with all its files");
  }
  throw InputError(what + " '" + dir.string() + "' exists and is not a folder (" +
                   (fs::is_regular_file(st) ? "a regular file" : "not a regular file") +
                   "): choose another --out folder, or give --force to replace it");
}

std::string chapter_title(int ch) {
  switch (ch) {
    case 3: return "Natural frequencies and modes";
    case 5: return "Rolling contact with a flat road";
    case 6: return "The free tire-wheel system";
    case 7: return "Boundary conditions (Cases I, II, III)";
    case 8: return "Parameter estimation and validation (Pirelli P4 175/70R13)";
    case 10: return "Independent check";
    case kRoadInputChapter:
      return "Road input: the cleat test and random roads (Sections 7.3.2, 9.2)";
    default: return "";
  }
}

int table_chapter(const std::string& id) {
  if (id.rfind("X.", 0) == 0) return 10;  // the section "Independent check"
  return id.rfind("3.", 0) == 0 ? 3 : 8;
}

/// Whether a chapter id is a section beyond the thesis (10: "Independent check", the road input).
bool beyond_thesis(int ch) { return ch == 10 || ch == kRoadInputChapter; }

/// Section heading: "Chapter 3: ..." for the thesis chapters, the title alone for the sections
/// beyond the thesis.
std::string chapter_heading(int ch) {
  return beyond_thesis(ch) ? chapter_title(ch)
                           : "Chapter " + std::to_string(ch) + ": " + chapter_title(ch);
}

/// The short name in the report's index of figures.
std::string chapter_short_heading(int ch) {
  if (ch == kRoadInputChapter) return "Road input";
  return beyond_thesis(ch) ? chapter_title(ch) : "Ch. " + std::to_string(ch);
}

/// The paragraph under a section's heading: what a section beyond the thesis is ("" for none).
std::string chapter_intro(int ch) {
  if (ch != kRoadInputChapter) return "";
  return "These figures extend the thesis; they do not reproduce figures of it. They apply the "
         "Case II functions of Chapter 7 (Eqs. 7.17, 7.18) to the cleat test of Section 7.3.2 and "
         "to ISO 8608 random roads, and the finite contact patch of the direct solver to the "
         "enveloping of Section 9.2 (docs/cleat.md). Linear about the static contact, fixed axle.";
}

}  // namespace

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[64];
  std::tm tm{};
  gmtime_r(&t, &tm);
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", &tm);
  return buf;
}

nlohmann::json manifest_header(const std::string& command_line, const std::string& kind) {
  nlohmann::json j;
  j["ringtire_version"] = kVersion;
  j["commit"] = kGitCommit;
  j["command"] = command_line;
  j["generated"] = utc_now();
  if (!kind.empty()) {
    j["kind"] = kind;
    j["complete"] = true;
  }
  return j;
}

namespace {

std::string params_text(const TireParams& p) {
  std::string s;
  for (const auto& info : param_table()) {
    s += (s.empty() ? "" : ", ") + std::string(info.key) + "=" + fmt(p.*info.field, 10) + " " +
         info.unit;
  }
  return s;
}

std::vector<std::string> provenance(const ReportOptions& o, const std::string& what,
                                    const std::string& preset_name, const TireParams* p,
                                    const std::vector<std::pair<std::string, std::string>>& s,
                                    const std::vector<Assignment>& set) {
  std::vector<std::string> lines = {
      std::string("ringtire ") + kVersion + " (" + kGitCommit + "): " + o.command_line, what};
  if (p != nullptr) lines.push_back("preset " + preset_name + "; parameters: " + params_text(*p));
  std::string settings;
  for (const auto& [k, v] : s) settings += (settings.empty() ? "" : "; ") + k + ": " + v;
  if (!settings.empty()) lines.push_back("settings: " + settings);
  std::string extra;
  for (const auto& [k, v] : set) extra += (extra.empty() ? "" : ", ") + k + "=" + fmt(v, 10);
  if (!extra.empty()) lines.push_back("--set " + extra);
  return lines;
}

// ---- errata (docs/errata.md) as sections of paragraphs and list items ---------------------------

}  // namespace

/// HTML of a caption, claim or note: escaped, with the report's plain-text sub- and superscripts
/// typeset as the thesis writes them: ω_ni, H_α1, k_{w}, m^2 -> ω<sub>ni</sub>, ..., m<sup>2</sup>.
std::string html_text(const std::string& text) {
  std::string out;
  const auto escaped = [](char c) -> std::string {
    switch (c) {
      case '&':
        return "&amp;";
      case '<':
        return "&lt;";
      case '>':
        return "&gt;";
      case '"':
        return "&quot;";
      default:
        return std::string(1, c);
    }
  };
  // a letter, digit or a byte of a UTF-8 sequence (Greek letters)
  const auto word = [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return std::isalnum(u) || u >= 0x80;
  };
  // An identifier stays as it is: two or more underscores (a column name, w_ref_m), or a base of
  // more than two bytes before its one underscore (function_index, frf_patch; a symbol is one
  // letter, a Greek one two bytes, or one with a prime: K'_n).
  const auto identifier = [&](std::size_t i) {
    std::size_t lo = i, hi = i;
    while (lo > 0 && (word(text[lo - 1]) || text[lo - 1] == '_' || text[lo - 1] == '\'')) --lo;
    while (hi < text.size() && (word(text[hi]) || text[hi] == '_')) ++hi;
    const auto underscores =
        std::count(text.begin() + static_cast<long>(lo), text.begin() + static_cast<long>(hi), '_');
    std::size_t base = i - lo;
    if (base > 0 && text[i - 1] == '\'') --base;
    return underscores > 1 || base > 2;
  };
  // Greek names in a subscript, as the thesis writes them: H_gamma1 -> H<sub>γ1</sub>
  const auto greek = [](std::string s) {
    static const std::pair<const char*, const char*> kNames[] = {
        {"alpha", "α"}, {"beta", "β"},  {"gamma", "γ"}, {"lambda", "λ"},
        {"omega", "ω"}, {"theta", "θ"}, {"phi", "φ"}};
    for (const auto& [name, letter] : kNames) {
      if (s.rfind(name, 0) == 0) return letter + s.substr(std::string(name).size());
    }
    return s;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    // a sub- or superscript follows a symbol (a letter or digit, also primed: k'_n), a
    // superscript also a closing parenthesis: (1 - n^2)^2
    const bool primed = i > 1 && text[i - 1] == '\'' && word(text[i - 2]);
    const bool after_word = i > 0 &&
                            (word(text[i - 1]) || primed || (c == '^' && text[i - 1] == ')')) &&
                            !(c == '_' && identifier(i));
    if ((c == '_' || c == '^') && after_word && i + 1 < text.size()) {
      const std::string tag = c == '_' ? "sub" : "sup";
      std::size_t end = i + 1;
      std::string inner;
      if (text[end] == '{' && text.find('}', end) != std::string::npos) {
        const std::size_t close = text.find('}', end);
        inner = text.substr(end + 1, close - end - 1);
        end = close + 1;
      } else {
        // sub: a run of letters and digits; sup: digits (with a minus sign)
        while (end < text.size() &&
               (c == '_' ? word(text[end])
                         : (std::isdigit(static_cast<unsigned char>(text[end])) ||
                            (end == i + 1 && text[end] == '-')))) {
          ++end;
        }
        inner = text.substr(i + 1, end - i - 1);
      }
      if (!inner.empty()) {
        if (c == '_') inner = greek(inner);
        out += "<" + tag + ">";
        for (char ch : inner) out += escaped(ch);
        out += "</" + tag + ">";
        i = end - 1;
        continue;
      }
    }
    out += escaped(c);
  }
  return out;
}

namespace {

/// HTML of one line of Markdown text: `code` (literal), **bold**, *emphasis*, and the sub- and
/// superscripts of html_text (n^2, K_e) in the rest.
std::string markdown_inline(const std::string& text) {
  // a span "delim ... delim" becomes <tag>...</tag> when both delimiters are present
  const auto spans = [](const std::string& in, const std::string& delim, const std::string& tag) {
    std::string out;
    std::size_t pos = 0;
    while (true) {
      const std::size_t a = in.find(delim, pos);
      if (a == std::string::npos) break;
      const std::size_t b = in.find(delim, a + delim.size());
      if (b == std::string::npos || b == a + delim.size()) break;
      const std::string inner = in.substr(a + delim.size(), b - a - delim.size());
      // emphasis needs a word inside the stars (not "a * b * c")
      if (delim == "*" && (inner.front() == ' ' || inner.back() == ' ')) {
        out += in.substr(pos, a + 1 - pos);
        pos = a + 1;
        continue;
      }
      out += in.substr(pos, a - pos) + "<" + tag + ">" + inner + "</" + tag + ">";
      pos = b + delim.size();
    }
    return out + in.substr(pos);
  };
  // code spans are cut out first (kept literal, escaped), the rest typeset, then put back
  std::vector<std::string> code;
  std::string rest;
  std::size_t pos = 0;
  while (true) {
    const std::size_t a = text.find('`', pos);
    const std::size_t b = a == std::string::npos ? a : text.find('`', a + 1);
    if (b == std::string::npos) break;
    rest += text.substr(pos, a - pos) + "\x01" + std::to_string(code.size()) + "\x02";
    code.push_back(text.substr(a + 1, b - a - 1));
    pos = b + 1;
  }
  rest += text.substr(pos);
  std::string html = spans(spans(html_text(rest), "**", "strong"), "*", "em");
  for (std::size_t k = 0; k < code.size(); ++k) {
    std::string esc;
    for (char ch : code[k]) {
      esc += ch == '&' ? "&amp;" : ch == '<' ? "&lt;" : ch == '>' ? "&gt;" : std::string(1, ch);
    }
    const std::string mark = "\x01" + std::to_string(k) + "\x02";
    html.replace(html.find(mark), mark.size(), "<code>" + esc + "</code>");
  }
  return html;
}

/// The label of an errata entry ("12. ..." or "R3. ...": an optional capital and one or two
/// digits before ". "), or "".
std::string entry_label(const std::string& line) {
  std::size_t i = 0;
  if (i < line.size() && std::isupper(static_cast<unsigned char>(line[i]))) ++i;
  const std::size_t digits = i;
  while (i < line.size() && i < digits + 2 && std::isdigit(static_cast<unsigned char>(line[i])))
    ++i;
  if (i == digits || line.compare(i, 2, ". ") != 0) return "";
  return line.substr(0, i);
}

mu::data errata_data() {
  mu::data sections{mu::data::type::list};
  std::string text;
  try {
    text = std::string(embedded_file("docs/errata.md"));
  } catch (const std::out_of_range&) {
    return sections;
  }
  mu::data current;
  mu::data items{mu::data::type::list};
  std::string heading;
  std::string para;
  bool any = false;
  auto flush_para = [&] {
    if (!para.empty()) {
      // an entry "N. text" or "- text" is a list item, its number kept; else a paragraph
      mu::data item;
      std::string body = para;
      std::string number;
      if (body.rfind("- ", 0) == 0) {
        body.erase(0, 2);
      } else if (const std::string label = entry_label(body); !label.empty()) {
        number = label;
        body.erase(0, label.size() + 2);
      } else {
        number = "-";
      }
      // numbered entries show their label; bullets and paragraphs do not
      item.set("entry", !number.empty() && number != "-");
      item.set("number", number == "-" ? "" : number);
      item.set("html", markdown_inline(body));
      items.push_back(item);
      para.clear();
    }
  };
  auto flush_section = [&] {
    flush_para();
    if (any) {
      mu::data sec;
      sec.set("heading", heading);
      sec.set("items", items);
      sections.push_back(sec);
    }
    items = mu::data{mu::data::type::list};
    any = false;
  };
  std::istringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) {
    if (line.rfind("#", 0) == 0) {
      flush_section();
      heading = line.substr(line.find_first_not_of('#'));
      if (!heading.empty() && heading[0] == ' ') heading.erase(0, 1);
      heading = markdown_inline(heading);
      any = true;
      continue;
    }
    const bool item_start = line.rfind("- ", 0) == 0 || !entry_label(line).empty();
    if (line.find_first_not_of(' ') == std::string::npos) {
      flush_para();
    } else if (item_start) {
      flush_para();
      para = line;
      any = true;
    } else {
      para += (para.empty() ? "" : " ") + line.substr(line.find_first_not_of(' '));
      any = true;
    }
  }
  flush_section();
  return sections;
}

}  // namespace

std::string figure_stem(const std::string& id) { return "fig-" + id; }

std::vector<const FigureSpec*> select_figures(const std::vector<std::string>& only) {
  const auto& all = figure_registry();
  std::set<std::string> chosen;
  bool any_table = false;
  for (const auto& want : only) {
    if (want == "tables" || want.rfind("table-", 0) == 0) {
      if (want != "tables") {
        const std::string tid = want.substr(6);
        if (tid != "3.2" && tid != "8.3" && tid != "8.4" && tid != "8.5" && tid != "8.6" &&
            tid != "X.1") {
          throw InputError("--only: unknown table '" + want +
                           "'; tables: table-3.2, table-8.3, table-8.4, table-8.5, table-8.6, "
                           "table-X.1");
        }
      }
      any_table = true;
      continue;
    }
    bool matched = false;
    for (const auto& f : all) {
      const bool panel_of = f.id.size() == want.size() + 1 && f.id.rfind(want, 0) == 0 &&
                            std::isalpha(static_cast<unsigned char>(f.id.back()));
      if (f.id == want || panel_of) {
        chosen.insert(f.id);
        matched = true;
      }
    }
    if (!matched) {
      std::string ids;
      for (const auto& f : all) ids += (ids.empty() ? "" : ", ") + f.id;
      throw InputError("--only: no figure '" + want + "'; figures: " + ids +
                       "; tables: table-3.2, table-8.3 .. table-8.6, table-X.1, or 'tables'");
    }
  }
  (void)any_table;
  // the figures whose data a selected figure's checks compare with
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& f : all) {
      if (!chosen.count(f.id)) continue;
      for (const auto& c : f.checks) {
        for (const auto& n : c.needs) grew = chosen.insert(n).second || grew;
      }
    }
  }
  std::vector<const FigureSpec*> out;
  for (const auto& f : all) {
    if (only.empty() || chosen.count(f.id)) out.push_back(&f);
  }
  return out;
}

bool tables_selected(const std::vector<std::string>& only, const std::string& table_id) {
  if (only.empty()) return true;
  for (const auto& w : only) {
    if (w == "tables" || w == "table-" + table_id) return true;
  }
  return false;
}

std::vector<FigureResult> compute_figures(const std::vector<const FigureSpec*>& figures,
                                          const std::vector<Assignment>& extra, int threads) {
  std::vector<FigureResult> results(figures.size());
  // Validate the overrides once, before the parallel region (InputError for misuse).
  for (const auto* f : figures) {
    if (f->pending.empty()) (void)figure_params(*f, extra);
  }
  const long n = static_cast<long>(figures.size());
  // Figures differ widely in cost (a surface vs. a table of seven roots): dynamic scheduling
  // balances them; each result slot is written by one thread only, so the data are the same for
  // any thread count.
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads > 0 ? threads : 1)
  for (long i = 0; i < n; ++i) {
    FigureResult& r = results[static_cast<std::size_t>(i)];
    r.spec = figures[static_cast<std::size_t>(i)];
    if (!r.spec->pending.empty()) {
      r.status = "not reproducible";
      r.message = r.spec->pending;
      continue;
    }
    const auto t0 = Clock::now();
    try {
      r.data = compute_figure(*r.spec, extra, 1);
      if (r.spec->notes) {
        for (auto& s : r.spec->notes(applicable_set(*r.spec, extra)))
          r.data.notes.push_back(std::move(s));
      }
      r.status = "computed";
    } catch (const std::exception& e) {
      r.status = "failed";
      r.message = e.what();
    }
    r.compute_s = seconds_since(t0);
  }
  // Checks after all data exist (some compare panels).
  std::map<std::string, const DataTable*> by_id;
  for (const auto& r : results) {
    if (r.status == "computed") by_id[r.spec->id] = &r.data.table;
  }
  const DataLookup lookup = [&](const std::string& id) -> const DataTable* {
    const auto it = by_id.find(id);
    return it == by_id.end() ? nullptr : it->second;
  };
  for (auto& r : results) {
    if (r.status != "computed") continue;
    // Once per figure: for engine figures it parses the spec (validated above, so no throw).
    const TireParams params = figure_params(*r.spec, extra);
    for (const auto& c : r.spec->checks) {
      CheckOutcome o;
      o.claim = c.claim;
      try {
        const CheckResult cr = c.run(r.data.table, lookup, params);
        o.pass = cr.pass;
        o.detail = cr.detail;
      } catch (const std::exception& e) {
        o.pass = false;
        o.detail = std::string("check failed to run: ") + e.what();
      }
      r.checks.push_back(std::move(o));
    }
  }
  return results;
}

namespace {

/// Checks the options before any work; InputError naming the option.
void check_report_options(const ReportOptions& o) {
  if (o.out_dir.empty()) throw InputError("--out: the report folder must not be empty");
  if (o.out_dir.find('\'') != std::string::npos) {
    throw InputError("--out '" + o.out_dir + "': the folder name must not contain a quote");
  }
  if (o.threads < 1 || o.threads > 256) {
    throw InputError("--threads " + std::to_string(o.threads) + ": must be in [1, 256]");
  }
  for (const auto& [k, v] : o.extra) {
    TireParams probe;
    set_param(probe, k, v);  // InputError for an unknown key or a value out of range
  }
}

}  // namespace

ReportFolders prepare_report_folders(const std::string& out_dir, bool force,
                                     const std::string& option) {
  fs::path out = fs::absolute(fs::path(out_dir)).lexically_normal();
  if (!out.has_filename()) out = out.parent_path();  // "report/" names the folder report
  const fs::path work = out.string() + ".partial";
  const fs::path old = out.string() + ".old";
  // Before any work: every folder this run will replace or delete must be one of ours.
  check_replaceable(out, option, force);
  check_replaceable(work, "the report's temporary folder", false);
  check_replaceable(old, "the report's previous-version folder", false);
  if (out.has_parent_path() && !fs::is_directory(out.parent_path())) {
    throw InputError(option + " '" + out_dir + "': the folder '" + out.parent_path().string() +
                     "' does not exist");
  }
  std::error_code ec;
  fs::remove_all(work, ec);
  fs::create_directories(work);
  write_file(work / kReportMarker, "ringtire report folder: `ringtire report` replaces it\n");
  return {out, work, old};
}

namespace {

/// The data of every computed figure (CSV with provenance) and the engine sweeps behind it, and
/// the tables' CSV files.
void write_data_files(const fs::path& work, const ReportOptions& o, const ReportResult& res) {
  // Data files, then plots (one gnuplot process per figure, in parallel).
  for (const auto& r : res.figures) {
    if (r.status != "computed") continue;
    const FigureSpec& f = *r.spec;
    const TireParams p = figure_params(f, o.extra);
    std::vector<std::pair<std::string, std::string>> s = f.settings;
    std::string swept;
    for (const auto& k : f.swept) swept += (swept.empty() ? "" : ", ") + k;
    if (!swept.empty()) s.push_back({"axes", swept});
    write_file(work / (figure_stem(f.id) + ".csv"),
               to_csv(r.data.table, provenance(o,
                                               "figure " + f.id + ": " + f.caption +
                                                   (f.panel.empty() ? "" : "; " + f.panel),
                                               f.preset, &p, s, applicable_set(f, o.extra))));
    // The engine sweeps behind the figure as run (the --set included), so that `ringtire sweep`
    // reruns them.
    for (std::size_t k = 0; k < f.engine_sweeps.size(); ++k) {
      std::string text = "# The sweep behind figure " + f.id + " of ringtire report ";
      text += kVersion;
      text += ": ringtire sweep " + figure_sweep_file(f, k) + " -o data.h5\n";
      if (const auto set = applicable_set(f, o.extra); !set.empty()) {
        text += "# The report ran it with --set";
        for (const auto& [key, v] : set) {
          text += " " + key + "=" + output::number_text(v, 17);
        }
        text += ", included in [base.set].\n";
      }
      text += sweeps::to_toml(figure_sweep_spec(f, k, o.extra));
      write_file(work / figure_sweep_file(f, k), text);
    }
  }
  for (const auto& t : res.tables) {
    write_file(
        work / ("table-" + t.id + ".csv"),
        to_csv(t.data, provenance(o, "Table " + t.id + ": " + t.title, "", nullptr, t.settings,
                                  table_takes_set(t.id) ? o.extra : std::vector<Assignment>{})));
  }
}

/// One gnuplot process per figure, in parallel.
void render_plots(const fs::path& work, const ReportOptions& o, ReportResult& res) {
  const long n = static_cast<long>(res.figures.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(o.threads)
  for (long i = 0; i < n; ++i) {
    FigureResult& r = res.figures[static_cast<std::size_t>(i)];
    if (r.status != "computed") continue;
    const auto t0 = Clock::now();
    const bool multi = r.data.plots.size() > 1;
    const std::string title =
        "Fig. " + r.spec->id + (multi || r.spec->panel.empty() ? "" : " " + r.spec->panel);
    const std::string problems =
        render_figure(work.string(), figure_stem(r.spec->id), r.spec->id, title, r.data);
    if (!problems.empty()) r.message = "gnuplot: " + problems;
    r.render_s = seconds_since(t0);
  }
}

/// The figure lint of every plotted figure, in parallel.
void lint_plots(const fs::path& work, const ReportOptions& o, ReportResult& res) {
  const long n = static_cast<long>(res.figures.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(o.threads)
  for (long i = 0; i < n; ++i) {
    FigureResult& r = res.figures[static_cast<std::size_t>(i)];
    if (r.status != "computed") continue;
    r.lint = lint_figure(work.string(), figure_stem(r.spec->id), r.spec->id, r.data);
  }
  for (const auto& r : res.figures) res.lint_findings += static_cast<int>(r.lint.size());
}

/// Failed figures (a computation, or a plot file missing) and failed checks.
void count_failures(const fs::path& work, const ReportOptions& o, ReportResult& res) {
  for (const auto& r : res.figures) {
    if (r.status == "failed") ++res.failed_figures;
    if (o.plots && r.status == "computed" &&
        (!fs::exists(work / (figure_stem(r.spec->id) + ".svg")) ||
         !fs::exists(work / (figure_stem(r.spec->id) + ".png")))) {
      ++res.failed_figures;
    }
    for (const auto& c : r.checks) res.failed_checks += c.pass ? 0 : 1;
  }
}

nlohmann::json report_manifest(const ReportOptions& o, const ReportResult& res) {
  nlohmann::json manifest = manifest_header(o.command_line, "");
  manifest["threads"] = o.threads;
  manifest["complete"] = o.only.empty();
  manifest["only"] = o.only;
  nlohmann::json setj = nlohmann::json::object();
  for (const auto& [k, v] : o.extra) setj[k] = v;
  manifest["set"] = setj;
  manifest["figures"] = nlohmann::json::array();
  for (const auto& r : res.figures) {
    nlohmann::json fj;
    fj["id"] = r.spec->id;
    fj["status"] = r.status;
    fj["message"] = r.message;
    fj["compute_s"] = r.compute_s;
    fj["render_s"] = r.render_s;
    if (r.status == "computed") fj["csv"] = figure_stem(r.spec->id) + ".csv";
    fj["checks"] = nlohmann::json::array();
    for (const auto& c : r.checks) {
      fj["checks"].push_back({{"claim", c.claim}, {"pass", c.pass}, {"detail", c.detail}});
    }
    if (o.lint) {
      fj["lint"] = nlohmann::json::array();
      for (const auto& l : r.lint) {
        fj["lint"].push_back({{"plot", l.plot}, {"check", l.check}, {"detail", l.detail}});
      }
    }
    manifest["figures"].push_back(fj);
  }
  manifest["tables"] = nlohmann::json::array();
  for (const auto& t : res.tables) manifest["tables"].push_back("table-" + t.id);
  if (o.lint) manifest["lint_findings"] = res.lint_findings;
  manifest["seconds"] = res.seconds;
  return manifest;
}

/// The template list of (name, value) settings of a figure or table.
mu::data settings_data(const std::vector<std::pair<std::string, std::string>>& settings) {
  mu::data list{mu::data::type::list};
  for (const auto& [k, v] : settings) {
    mu::data sd;
    sd.set("name", k);
    sd.set("value", html_text(v));
    list.push_back(sd);
  }
  return list;
}

/// The template data of one figure: its files, checks, notes, parameters and settings.
mu::data figure_page_data(const FigureResult& r, const ReportOptions& o) {
  const FigureSpec& f = *r.spec;
  mu::data fd;
  fd.set("id", f.id);
  fd.set("caption", f.caption);  // plain, for the image's alt text
  fd.set("caption_html", html_text(f.caption));
  if (!f.panel.empty()) fd.set("panel", html_text(f.panel));
  const bool computed = r.status == "computed";
  const std::string stem = figure_stem(f.id);
  if (computed) {
    fd.set("computed", true);
    fd.set("svg", stem + ".svg");
    fd.set("png", stem + ".png");
    fd.set("csv", stem + ".csv");
    mu::data specs{mu::data::type::list};
    for (std::size_t k = 0; k < f.engine_sweeps.size(); ++k) {
      specs.push_back(mu::data{"file", figure_sweep_file(f, k)});
    }
    fd.set("sweeps", specs);
  } else if (r.status == "not reproducible") {
    fd.set("pending", r.message);
  } else {
    fd.set("failed", r.message);
  }
  if (computed && !r.message.empty()) fd.set("problem", r.message);
  mu::data notes{mu::data::type::list};
  for (const auto& nt : r.data.notes) notes.push_back(mu::data{"text", html_text(nt)});
  fd.set("notes", notes);
  mu::data checks{mu::data::type::list};
  for (const auto& c : r.checks) {
    mu::data cd;
    cd.set("claim", html_text(c.claim));
    cd.set("detail", html_text(c.detail));
    cd.set("cls", c.pass ? "pass" : "fail");
    cd.set("mark", c.pass ? "✓" : "✗");
    checks.push_back(cd);
  }
  fd.set("checks", checks);
  fd.set("has_checks", !r.checks.empty());
  if (f.pending.empty()) {
    const TireParams p = figure_params(f, o.extra);
    mu::data params{mu::data::type::list};
    for (const auto& info : param_table()) {
      mu::data pd;
      pd.set("key", std::string(info.key));
      bool swept = false;
      for (const auto& k : f.swept) swept = swept || k == info.key;
      // an axis of the figure's sweeps: its values when it has one or a few ("0.1"), else
      // "axis" (a grid); coupled axes (kv = 0.6 kw) stay "axis"
      std::vector<double> values;
      bool grid = false;
      for (const auto& s : f.engine_sweeps) {
        for (const auto& a : s.axes) {
          if (a.param != info.key) continue;
          if (!a.coupled_to.empty() || a.values.size() > 4) grid = true;
          for (double v : a.values) {
            if (std::find(values.begin(), values.end(), v) == values.end()) values.push_back(v);
          }
        }
      }
      std::string shown = fmt(p.*info.field, 6);
      if (swept || !values.empty()) {
        shown = "axis";
        if (!grid && !values.empty() && values.size() <= 4) {
          shown.clear();
          for (double v : values) shown += (shown.empty() ? "" : ", ") + fmt(v, 6);
          shown += values.size() == 1 ? " (fixed by the figure)" : " (one per curve)";
        }
      }
      pd.set("value", shown);
      pd.set("unit", html_text(info.unit));
      pd.set("help", std::string(info.help));
      params.push_back(pd);
    }
    fd.set("params", params);
    fd.set("has_params", true);
    fd.set("preset", f.preset);
    fd.set("settings", settings_data(f.settings));
  }
  return fd;
}

/// The template data of one table.
mu::data table_page_data(const ReportTable& t) {
  mu::data td;
  td.set("id", t.id);
  td.set("title", html_text(t.title));
  td.set("csv", "table-" + t.id + ".csv");
  mu::data header{mu::data::type::list};
  for (const auto& h : t.header) header.push_back(mu::data{"text", html_text(h)});
  td.set("header", header);
  mu::data rows{mu::data::type::list};
  for (const auto& row : t.cells) {
    mu::data cells{mu::data::type::list};
    for (const auto& c : row) cells.push_back(mu::data{"text", html_text(c)});
    rows.push_back(mu::data{"cells", cells});
  }
  td.set("rows", rows);
  td.set("settings", settings_data(t.settings));
  mu::data notes{mu::data::type::list};
  for (const auto& nt : t.notes) notes.push_back(mu::data{"text", html_text(nt)});
  td.set("notes", notes);
  return td;
}

/// The template data of the whole page.
mu::data report_page(const ReportOptions& o, const ReportResult& res) {
  mu::data page;
  page.set("version", std::string(kVersion));
  page.set("commit", std::string(kGitCommit));
  page.set("command", o.command_line);
  page.set("generated", utc_now());
  page.set("threads", std::to_string(o.threads));
  std::string extra_text;
  for (const auto& [k, v] : o.extra)
    extra_text += (extra_text.empty() ? "" : ", ") + k + " = " + fmt(v, 10);
  page.set("overrides", extra_text.empty() ? std::string("none") : extra_text);
  page.set("has_overrides", !extra_text.empty());

  int n_computed = 0, n_pending = 0, n_checks = 0;
  std::string pending_ids;
  std::map<int, mu::data> chapter_figs;
  std::map<int, mu::data> chapter_tabs;
  mu::data timing{mu::data::type::list};
  for (const auto& r : res.figures) {
    const FigureSpec& f = *r.spec;
    n_computed += r.status == "computed" ? 1 : 0;
    if (r.status == "not reproducible") {
      ++n_pending;
      pending_ids += (pending_ids.empty() ? "" : ", ") + f.id +
                     (f.pending_summary.empty() ? "" : ": " + f.pending_summary);
    }
    n_checks += static_cast<int>(r.checks.size());
    if (!chapter_figs.count(f.chapter)) chapter_figs[f.chapter] = mu::data{mu::data::type::list};
    chapter_figs[f.chapter].push_back(figure_page_data(r, o));
    mu::data td;
    td.set("id", f.id);
    td.set("status", r.status);
    td.set("compute_ms", output::fixed_text(1e3 * r.compute_s, 1));
    td.set("render_ms", output::fixed_text(1e3 * r.render_s, 1));
    timing.push_back(td);
  }
  for (const auto& t : res.tables) {
    const int ch = table_chapter(t.id);
    if (!chapter_tabs.count(ch)) chapter_tabs[ch] = mu::data{mu::data::type::list};
    chapter_tabs[ch].push_back(table_page_data(t));
  }
  mu::data chapters{mu::data::type::list};
  for (int ch : {3, 5, 6, 7, kRoadInputChapter, 8, 10}) {
    if (!chapter_figs.count(ch) && !chapter_tabs.count(ch)) continue;
    mu::data cd;
    cd.set("number", std::to_string(ch));
    cd.set("title", chapter_title(ch));
    cd.set("heading", chapter_heading(ch));
    cd.set("short_heading", chapter_short_heading(ch));
    cd.set("intro", html_text(chapter_intro(ch)));
    cd.set("has_intro", !chapter_intro(ch).empty());
    cd.set("figures", chapter_figs.count(ch) ? chapter_figs[ch] : mu::data{mu::data::type::list});
    cd.set("tables", chapter_tabs.count(ch) ? chapter_tabs[ch] : mu::data{mu::data::type::list});
    chapters.push_back(cd);
  }
  page.set("chapters", chapters);
  page.set("errata", errata_data());
  page.set("timing", timing);
  page.set("n_figures", std::to_string(res.figures.size()));
  page.set("n_computed", std::to_string(n_computed));
  page.set("n_pending", std::to_string(n_pending));
  page.set("pending_ids", pending_ids.empty() ? "" : " (" + pending_ids + ")");
  page.set("n_checks", std::to_string(n_checks));
  page.set("n_failed_checks", std::to_string(res.failed_checks));
  page.set("all_checks_pass", res.failed_checks == 0);
  page.set("total_s", output::fixed_text(res.seconds, 2));

  return page;
}

}  // namespace

void publish_report(const ReportFolders& d) {
  std::error_code ec;
  if (fs::exists(fs::symlink_status(d.out))) {
    fs::remove_all(d.old, ec);
    fs::rename(d.out, d.old);
    fs::rename(d.work, d.out);
    fs::remove_all(d.old, ec);
  } else {
    fs::rename(d.work, d.out);
  }
}

ReportResult run_report(const ReportOptions& o) {
  const auto t_start = Clock::now();
  check_report_options(o);
  const auto selected = select_figures(o.only);
  const ReportFolders folders = prepare_report_folders(o.out_dir, o.force);
  ReportResult res;
  res.figures = compute_figures(selected, o.extra, o.threads);
  for (auto& t : compute_tables(o.extra)) {
    if (tables_selected(o.only, t.id)) res.tables.push_back(std::move(t));
  }
  write_data_files(folders.work, o, res);
  if (o.plots) render_plots(folders.work, o, res);
  if (o.plots && o.lint) lint_plots(folders.work, o, res);
  count_failures(folders.work, o, res);
  res.seconds = seconds_since(t_start);

  mu::mustache tmpl{std::string(embedded_file("templates/report.html.mustache"))};
  if (!tmpl.is_valid()) throw std::runtime_error("report.html.mustache: " + tmpl.error_message());
  write_file(folders.work / "index.html", tmpl.render(report_page(o, res)));
  write_file(folders.work / "report.css", std::string(embedded_file("templates/report.css")));
  write_file(folders.work / "report.json", report_manifest(o, res).dump(2) + "\n");
  publish_report(folders);
  return res;
}

}  // namespace ringtire::report
