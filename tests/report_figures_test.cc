// The figures of the report: every figure of the thesis (tests/data/thesis/figures.md) is registered,
// and every "must show" claim of the catalog holds on the figure's data.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "reports/report.h"

namespace ringtire::report {
namespace {

/// The figure ids of FIGURES.md: "3.1a-j" -> 3.1a .. 3.1j, "3.4a-f+" -> 3.4a .. 3.4f; a "+"
/// (further panels) records the figure and its last listed panel in `open`.
struct Catalog {
  std::set<std::string> ids;
  std::map<std::string, char> open;
};
Catalog read_catalog() {
  std::ifstream in(std::string(RINGTIRE_SOURCE_DIR) + "/tests/data/thesis/figures.md");
  EXPECT_TRUE(in.good()) << "tests/data/thesis/figures.md not found";
  Catalog cat;
  const std::regex row(R"(^\| (\d\.\d+)([a-z])?(?:-([a-z]))?(\+)? \|)");
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_search(line, m, row)) continue;
    if (!m[2].matched) {
      cat.ids.insert(m[1]);
      continue;
    }
    const char last = m[3].matched ? m[3].str()[0] : m[2].str()[0];
    for (char c = m[2].str()[0]; c <= last; ++c) cat.ids.insert(m[1].str() + c);
    if (m[4].matched) cat.open[m[1]] = last;
  }
  cat.ids.insert("5.7");  // measured (Yamagishi): registered as "not reproducible"
  // the report's own section "Independent check" (beyond the thesis, docs/report.md)
  cat.ids.insert("X.1");
  cat.ids.insert("X.2");
  // the report's own section "Road input" (beyond the thesis: the cleat test, random roads)
  for (const char* id : {"R.1", "R.2", "R.3", "R.4"}) cat.ids.insert(id);
  return cat;
}

TEST(ReportRegistry, HoldsEveryFigureOfTheCatalogAndNoOther) {
  const Catalog cat = read_catalog();
  ASSERT_GT(cat.ids.size(), 50u);
  std::set<std::string> have;
  for (const auto& f : figure_registry()) {
    EXPECT_TRUE(have.insert(f.id).second) << "duplicate id " << f.id;
  }
  // Panels beyond the listed ones only for a "+" figure, continuing its letters without a gap.
  std::set<std::string> want = cat.ids;
  for (const auto& [fig, last] : cat.open) {
    for (char c = static_cast<char>(last + 1); c <= 'z' && have.count(fig + c); ++c) {
      want.insert(fig + c);
    }
  }
  EXPECT_EQ(have, want);
}

TEST(ReportRegistry, DeclaresExactlyOneDataSourcePerFigure) {
  for (const auto& f : figure_registry()) {
    const int sources =
        (f.engine_sweeps.empty() ? 0 : 1) + (f.compute ? 1 : 0) + (f.pending.empty() ? 0 : 1);
    EXPECT_EQ(f.engine_sweeps.empty(), !f.from_sweeps) << f.id;
    EXPECT_EQ(sources, 1) << f.id;
    EXPECT_FALSE(f.caption.empty()) << f.id;
  }
}

TEST(ReportRegistry, WritesEveryEngineSweepAsAFileThatReadsBackToTheSameSpec) {
  // The specs are built in code; the file beside the figure must parse into the spec that ran
  // (to_toml writes every value exactly, so equal texts mean bitwise equal specs).
  int n = 0;
  for (const auto& f : report::figure_registry()) {
    for (std::size_t k = 0; k < f.engine_sweeps.size(); ++k) {
      SCOPED_TRACE(f.id + " sweep " + std::to_string(k + 1));
      const sweeps::SweepSpec s = report::figure_sweep_spec(f, k, {{"lambda", 0.07}});
      const std::string text = sweeps::to_toml(s);
      sweeps::SweepSpec back = sweeps::parse_sweep_spec(text, s.source_name);
      back.title = s.title;  // a comment of the file
      EXPECT_EQ(sweeps::to_toml(back), text);
      ++n;
    }
  }
  EXPECT_GE(n, 60);
}

TEST(ReportRegistry, LeavesOnlyFigure57UncomputedAndSaysWhy) {
  for (const auto& f : figure_registry()) {
    if (f.id == "5.7") {
      EXPECT_NE(f.pending.find("does not print"), std::string::npos);
    } else {
      EXPECT_TRUE(f.pending.empty()) << f.id;
    }
  }
}

TEST(ReportRegistry, GivesEveryComputedFigureOfTheCatalogAtLeastOneCheck) {
  for (const auto& f : figure_registry()) {
    // 8.3: the catalog lists no claim
    if (!f.pending.empty() || f.id == "8.3") continue;
    EXPECT_FALSE(f.checks.empty()) << f.id;
  }
}

class FigureClaims : public ::testing::TestWithParam<std::string> {};

TEST_P(FigureClaims, HoldOnTheFiguresData) {
  // the figure and the figures its checks compare with
  for (const auto& r : compute_figures(select_figures({GetParam()}), {}, 2)) {
    if (r.spec->id != GetParam()) continue;
    if (!r.spec->pending.empty()) {
      EXPECT_EQ(r.status, "not reproducible");
      EXPECT_TRUE(r.data.table.rows.empty()) << "a pending figure must have no data";
      return;
    }
    ASSERT_EQ(r.status, "computed") << r.message;
    EXPECT_FALSE(r.data.table.rows.empty());
    for (const auto& c : r.checks) EXPECT_TRUE(c.pass) << c.claim << ": " << c.detail;
    return;
  }
  FAIL() << "figure " << GetParam() << " not computed";
}

std::vector<std::string> all_ids() {
  std::vector<std::string> ids;
  for (const auto& f : figure_registry()) ids.push_back(f.id);
  return ids;
}

INSTANTIATE_TEST_SUITE_P(Figure, FigureClaims, ::testing::ValuesIn(all_ids()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string s = "Fig" + info.param;
                           for (char& c : s) c = (c == '.') ? '_' : c;
                           return s;
                         });

TEST(FigureData, IsTheSameForOneAndTwoThreads) {
  const auto sel = select_figures({"3.1", "3.3", "3.6"});
  const auto a = compute_figures(sel, {}, 1);
  const auto b = compute_figures(sel, {}, 2);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(to_csv(a[i].data.table, {}), to_csv(b[i].data.table, {})) << a[i].spec->id;
  }
}

TEST(FigureData, ChangesWithAParameterOverride) {
  // --set reaches the figure's tire: the data of Fig. 3.6a change with kw...
  const auto sel = select_figures({"3.6a"});
  const auto base = compute_figures(sel, {}, 1);
  const auto changed = compute_figures(sel, {{"kw", 1e5}}, 1);
  EXPECT_NE(to_csv(base[0].data.table, {}), to_csv(changed[0].data.table, {}));
  // ...but the checks use the figure's own parameters, so the claim still holds.
  for (const auto& c : changed[0].checks) EXPECT_TRUE(c.pass) << c.claim << ": " << c.detail;
}

TEST(FigureSelection, ExpandsAnIdToItsPanelsAndAddsTheFiguresItsChecksCompare) {
  std::set<std::string> ids;
  for (const auto* f : select_figures({"3.1j"})) ids.insert(f->id);
  // 3.1j compares the high set of n = 5 with n = 1..4 (3.1b, d, f, h)
  EXPECT_EQ(ids, (std::set<std::string>{"3.1b", "3.1d", "3.1f", "3.1h", "3.1j"}));
  ids.clear();
  for (const auto* f : select_figures({"3.2"})) ids.insert(f->id);
  EXPECT_EQ(ids, (std::set<std::string>{"3.2a", "3.2b"}));
}

TEST(FigureSelection, RejectsAnUnknownIdNamingTheOptionAndTheValidIds) {
  try {
    (void)select_figures({"9.9"});
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("--only"), std::string::npos) << m;
    EXPECT_NE(m.find("9.9"), std::string::npos) << m;
    EXPECT_NE(m.find("3.1a"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace ringtire::report
