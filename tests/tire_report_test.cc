// ringtire tire-report: the tire files of examples/tires, the report's numbers against the solver
// called here directly, the comparison overlay, report-diff on two tire reports, and the thesis
// report's refusal of another tire.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "reports/mode_shapes.h"
#include "reports/tire_report.h"
#include "tests/test_support.h"
#include <ringtire/contact.h>
#include <ringtire/frf_functions.h>
#include <ringtire/modes.h>
#include <ringtire/params.h>

namespace ringtire::report {
namespace {

namespace fs = std::filesystem;
using test::run_cli;
using test::temp_dir;
using ::testing::HasSubstr;

const std::string kSource = RINGTIRE_SOURCE_DIR;

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

ReportTire preset_tire(const std::string& name) {
  return {name, preset_description(name), "preset " + name, preset(name)};
}

/// The report of Pirelli (heavy wheel) and Bohm's tire at 0 and 60 km/h, computed once.
const TireReportResult& two_tires() {
  static const TireReportResult r = [] {
    TireReportOptions o;
    o.tires = {preset_tire("pirelli-heavy"), preset_tire("bohm")};
    o.speeds = {0.0, 60.0};
    o.threads = 2;
    return compute_tire_report(o);
  }();
  return r;
}

const TireFigure& figure(const std::string& id) {
  for (const auto& f : two_tires().figures) {
    if (f.id == id) return f;
  }
  throw std::out_of_range("no figure " + id);
}

/// The summary's value of a column for tire t (0 or 1).
double summary(const std::string& column, std::size_t t) {
  const DataTable& d = two_tires().summary.data;
  return d.rows.at(t).at(d.col(column));
}

double forward_low_root(const TireParams& p, WheelType wheel, int n, double Omega) {
  ModeOptions o;
  o.wheel = wheel;
  for (const auto& r : natural_frequencies(p, o, n, Omega)) {
    if (r.set == FrequencySet::low && r.branch == Branch::forward) return r.omega_rad_s;
  }
  return std::nan("");
}

TEST(TireFiles, EachExampleFileLoadsToItsPresetExactly) {
  for (const std::string name : {"bohm", "pirelli-heavy", "pirelli-light"}) {
    const std::string path = kSource + "/examples/tires/" + name + ".toml";
    const std::string text = slurp(path);
    ASSERT_FALSE(text.empty()) << path;
    const TireParams p = parse_params_toml(text, path, TireParams{});
    const TireParams want = preset(name);
    for (const auto& info : param_table()) {
      EXPECT_EQ(p.*info.field, want.*info.field) << name << ": " << info.key;
      // every key is written out, with its unit and allowed range in the comment
      // (strings built by append: "x" + std::string(...) draws a false -Wrestrict of GCC 12)
      std::string line_start(1, '\n');
      line_start.append(info.key).append(" = ");
      std::string unit_text(1, '[');
      unit_text.append(info.unit).append("] in ");
      const auto at = text.find(line_start);
      ASSERT_NE(at, std::string::npos) << name << ": no line for " << info.key;
      const std::string line = text.substr(at + 1, text.find('\n', at + 1) - at - 1);
      EXPECT_THAT(line, HasSubstr(unit_text)) << line;
    }
    const TireFileInfo info = parse_tire_file_info(text, path);
    EXPECT_FALSE(info.name.empty()) << name;
    EXPECT_THAT(info.description, HasSubstr("preset " + name));
  }
}

TEST(TireFiles, NameAndDescriptionAreStringsAndOtherKeysStayUnknown) {
  const TireParams p =
      parse_params_toml("name = \"mine\"\ndescription = \"a test tire\"\nkw = 9e5\n", "t.toml", {});
  EXPECT_EQ(p.kw, 9e5);
  const TireFileInfo info = parse_tire_file_info("name = \"mine\"\ndescription = \"d\"\n", "t");
  EXPECT_EQ(info.name, "mine");
  EXPECT_EQ(info.description, "d");
  std::string bad;
  try {
    (void)parse_params_toml("name = 3\n", "t.toml", {});
  } catch (const InputError& e) {
    bad = e.what();
  }
  EXPECT_THAT(bad, HasSubstr("t.toml:1: 'name' must be a string"));
  std::string unknown;
  try {
    (void)parse_params_toml("title = \"x\"\n", "t.toml", {});
  } catch (const InputError& e) {
    unknown = e.what();
  }
  EXPECT_THAT(unknown, HasSubstr("unknown parameter 'title'"));
  EXPECT_THAT(unknown, HasSubstr("valid keys: preset, name, description, R"));
}

TEST(TireReport, RimFixedFrequenciesOfTheSummaryAreTheSolversRoots) {
  // the same root finder: only the transcription into the table can differ
  constexpr double kTol = 1e-12;
  for (std::size_t t = 0; t < 2; ++t) {
    const TireParams p = preset(t == 0 ? "pirelli-heavy" : "bohm");
    for (int n = 0; n < 6; ++n) {
      const double w = forward_low_root(p, WheelType::fixed, n, 0.0);
      const std::string c = "rim_fixed_n" + std::to_string(n);
      EXPECT_NEAR(summary(c + "_rad_s", t), w, kTol * w) << c;
      EXPECT_NEAR(summary(c + "_hz", t), w / (2 * std::numbers::pi), kTol * w) << c;
    }
  }
}

TEST(TireReport, VerticalStiffnessIsTheContactSolutionsLoadOverDeflection) {
  constexpr double kTolSecant = 1e-12;  // the same solution, divided
  // the central difference over +-2 % against one over +-0.5 %: the curvature of Fz(d0) makes
  // them differ by about (0.02^2 - 0.005^2) times a relative curvature of order one
  constexpr double kTolTangent = 2e-3;
  for (std::size_t t = 0; t < 2; ++t) {
    const TireParams p = preset(t == 0 ? "pirelli-heavy" : "bohm");
    const ContactSolution s = solve_contact_load(p, ContactOptions{}, 3000.0);
    ASSERT_EQ(s.status, ContactStatus::converged);
    EXPECT_NEAR(summary("kz_secant_N_per_m", t), s.Fz_N / s.d0_m, kTolSecant * s.Fz_N / s.d0_m);
    EXPECT_NEAR(summary("d0_m", t), s.d0_m, kTolSecant * s.d0_m);
    const ContactSolution lo = solve_contact_load(p, ContactOptions{}, 3000.0 * 0.995);
    const ContactSolution hi = solve_contact_load(p, ContactOptions{}, 3000.0 * 1.005);
    const double k = (hi.Fz_N - lo.Fz_N) / (hi.d0_m - lo.d0_m);
    EXPECT_NEAR(summary("kz_tangent_N_per_m", t), k, kTolTangent * k);
  }
}

TEST(TireReport, FirstCaseIResonanceIsTheMaximumOfTheSolversFunction) {
  // the report refines on steps of 0.05 % of the peak; here a parabola through the maximum of a
  // 0.001 Hz grid: they agree to a fraction of the report's step
  constexpr double kTol = 5e-4;
  const FunctionInfo* fn = find_function("Ha1");
  for (std::size_t t = 0; t < 2; ++t) {
    const TireParams p = preset(t == 0 ? "pirelli-heavy" : "bohm");
    FrfOptions fo;
    fo.Omega_rad_s = 60.0 / 3.6 / (p.R + p.tau);
    const FrfModel model(p, fo);
    FrfWorkspace ws(model);
    const FunctionInfo* fns[1] = {fn};
    cdouble v[1];
    double best = 0, best_f = 0;
    for (double f = 5.0; f <= 30.0; f += 0.001) {
      ASSERT_TRUE(
          evaluate_named(model, ws, 2 * std::numbers::pi * f, fns, Quantity::receptance, v));
      if (std::abs(v[0]) > best) best = std::abs(v[0]), best_f = f;
    }
    EXPECT_NEAR(summary("Ha1_60kmh_f1_hz", t), best_f, kTol * best_f);
    EXPECT_NEAR(summary("Ha1_60kmh_omega1_rad_s", t), 2 * std::numbers::pi * best_f,
                kTol * 2 * std::numbers::pi * best_f);
  }
}

TEST(TireReport, TransferFunctionDataAreTheSolversValuesAtTheTiresOwnRotatingSpeed) {
  constexpr double kTol = 1e-10;  // the data file's 12 digits; the same evaluation
  const DataTable& d = figure("frf").data.table;
  const FunctionInfo* fn = find_function("Hb1");
  const FunctionInfo* fns[1] = {fn};
  for (std::size_t t = 0; t < 2; ++t) {
    const TireParams p = preset(t == 0 ? "pirelli-heavy" : "bohm");
    FrfOptions fo;
    fo.Omega_rad_s = 60.0 / 3.6 / (p.R + p.tau);  // 60 km/h on the free tread radius
    const FrfModel model(p, fo);
    FrfWorkspace ws(model);
    for (std::size_t row : {std::size_t{10}, std::size_t{300}}) {
      const double omega = d.rows[row][d.col("omega_rad_s")];
      EXPECT_NEAR(omega, 2 * std::numbers::pi * d.rows[row][d.col("f_hz")], 1e-12 * omega);
      cdouble v[1];
      ASSERT_TRUE(evaluate_named(model, ws, omega, fns, Quantity::receptance, v));
      const double got = d.rows[row][d.col("Hb1_60kmh_t" + std::to_string(t + 1) + "_abs")];
      EXPECT_NEAR(got, std::abs(v[0]), kTol * std::abs(v[0]));
    }
  }
}

TEST(TireReport, SpeedFigureHoldsTheRootsOfBothWheelsAtEverySpeed) {
  constexpr double kTol = 1e-12;
  const DataTable& d = figure("speed").data.table;
  const TireParams p = preset("bohm");  // the second tire
  const std::size_t row = 40;
  const double Omega = d.rows[row][d.col("Omega_rad_s")];
  EXPECT_GT(Omega, 0.0);
  for (WheelType w : {WheelType::free, WheelType::fixed}) {
    const double want = forward_low_root(p, w, 3, Omega);
    const double got =
        d.rows[row][d.col(std::string("omega_") + to_string(w) + "_n3_fwd_t2_rad_s")];
    EXPECT_NEAR(got, want, kTol * want) << to_string(w);
  }
}

TEST(TireReport, EveryFigureOfAComparisonDrawsTheSecondTireDashedAndNamesBoth) {
  for (const auto& f : two_tires().figures) {
    int solid = 0, dashed = 0;
    bool named_first = false, named_second = false;
    for (const auto& p : f.data.plots) {
      for (const auto& c : p.curves) {
        if (c.key_only) {
          named_first = named_first || c.title.find("pirelli-heavy (solid)") != std::string::npos;
          named_second = named_second || c.title.find("bohm (dashed)") != std::string::npos;
          continue;
        }
        if (c.thin) continue;  // the undeformed ring of the mode shapes
        (c.dashed ? dashed : solid) += 1;
      }
    }
    EXPECT_GT(solid, 0) << f.id;
    EXPECT_GT(dashed, 0) << f.id;
    std::string notes;
    for (const auto& n : f.data.notes) notes += n;
    // the legend names both tires; the mode shapes (no legend) say it in their notes
    EXPECT_TRUE((named_first && named_second) ||
                notes.find("dashed lines: bohm") != std::string::npos)
        << f.id;
  }
  EXPECT_EQ(two_tires().summary.header.back(), "difference [%]");
}

TEST(TireReport, SummaryDifferenceIsTheSecondTiresChangeFromTheFirstInPercent) {
  constexpr double kTolShown = 0.006;  // the shown percentage has two decimals
  const ReportTable& t = two_tires().summary;
  for (std::size_t r = 0; r < t.cells.size(); ++r) {
    if (t.cells[r][0].rfind("rim-fixed belt frequency, n = 2", 0) != 0) continue;
    const double a = summary("rim_fixed_n2_hz", 0), b = summary("rim_fixed_n2_hz", 1);
    EXPECT_NEAR(std::stod(t.cells[r].back()), 100 * (b - a) / a, kTolShown);
    return;
  }
  FAIL() << "no row for n = 2";
}

TEST(TireReportCli, WritesAComparisonWhoseFiguresNameBothTires) {
  const std::string out = temp_dir("tire-report-cmp") + "/r";
  const auto r = run_cli("tire-report --params " + kSource +
                         "/examples/tires/pirelli-heavy.toml --compare-preset bohm --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  for (const auto& id : tire_figure_ids()) {
    for (const std::string ext : {".csv", ".svg", ".png"}) {
      EXPECT_TRUE(fs::exists(out + "/fig-" + id + ext)) << id << ext;
    }
  }
  const std::string svg = slurp(out + "/fig-speed.svg");
  EXPECT_THAT(svg, HasSubstr("Pirelli P4 175/70R13, steel wheel (solid)"));
  EXPECT_THAT(svg, HasSubstr("bohm (dashed)"));
  const std::string html = slurp(out + "/index.html");
  EXPECT_THAT(html, HasSubstr("Pirelli P4 175/70R13 at p0 = 2 bar on the heavy steel wheel"));
  EXPECT_THAT(html, HasSubstr("difference [%]"));
  // the tire files written beside the report load to the tires
  const TireParams p = parse_params_toml(slurp(out + "/tire-1.toml"), "tire-1.toml", {});
  for (const auto& info : param_table()) {
    EXPECT_EQ(p.*info.field, preset("pirelli-heavy").*info.field) << info.key;
  }
}

TEST(TireReportCli, ReportDiffPassesForTheSameTireAndFailsForAChangedParameter) {
  const std::string dir = temp_dir("tire-report-diff");
  const std::string args = "tire-report --no-plots --preset pirelli-light --speeds 0,80";
  ASSERT_EQ(run_cli(args + " --out " + dir + "/a").exit_code, 0);
  ASSERT_EQ(run_cli(args + " --out " + dir + "/b").exit_code, 0);
  ASSERT_EQ(run_cli(args + " --set kw=1.2e6 --out " + dir + "/c").exit_code, 0);
  const auto same = run_cli("report-diff " + dir + "/a " + dir + "/b");
  EXPECT_EQ(same.exit_code, 0) << same.out << same.err;
  EXPECT_THAT(same.out, HasSubstr(" 0 regressions"));
  const auto changed = run_cli("report-diff " + dir + "/a " + dir + "/c");
  EXPECT_EQ(changed.exit_code, 1) << changed.out << changed.err;
  EXPECT_THAT(changed.out, HasSubstr("table-summary.csv"));
  EXPECT_THAT(changed.out, HasSubstr("REGRESSION"));
}

TEST(TireReportCli, BadInputNamesTheOptionItsValueAndTheAllowedRange) {
  const std::string out = temp_dir("tire-report-bad") + "/r";
  const auto speed = run_cli("tire-report --preset bohm --speeds 0,-5 --out " + out);
  EXPECT_EQ(speed.exit_code, 2);
  EXPECT_THAT(speed.err, HasSubstr("--speeds: -5 km/h is out of range: allowed [0,"));
  const auto none = run_cli("tire-report --out " + out);
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_THAT(none.err, HasSubstr("exactly one of --preset NAME"));
  const auto load = run_cli("tire-report --preset bohm --load -1 --out " + out);
  EXPECT_EQ(load.exit_code, 2);
  EXPECT_THAT(load.err, HasSubstr("--load"));
  EXPECT_THAT(load.err, HasSubstr("N"));
  EXPECT_FALSE(fs::exists(out));
}

TEST(ThesisReportCli, RefusesAnotherTireAndPointsToTireReport) {
  const std::string out = temp_dir("report-preset") + "/r";
  for (const std::string opt : {"--preset pirelli-heavy", "--params mytire.toml"}) {
    const auto r = run_cli("report --no-plots " + opt + " --out " + out);
    EXPECT_EQ(r.exit_code, 2) << opt;
    EXPECT_THAT(r.err, HasSubstr("ringtire tire-report " + opt)) << opt;
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST(ThesisReportCli, SetChangesTheDefaultTiresFiguresAndLeavesThePirelliChecksPassing) {
  const std::string out = temp_dir("report-set-pirelli") + "/r";
  const auto r =
      run_cli("report --no-plots --only 3.6b,8.2,8.3,table-8.4 --set kw=1e6 --out " + out);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr(" 0 failed checks"));
  // Fig. 3.6b has the changed kw, Fig. 8.2 the Pirelli tire's
  EXPECT_THAT(slurp(out + "/fig-3.6b.csv"), HasSubstr("kw=1000000 N/m^2"));
  EXPECT_THAT(slurp(out + "/fig-8.2.csv"), HasSubstr("kw="));
  EXPECT_THAT(slurp(out + "/fig-8.2.csv"), ::testing::Not(HasSubstr("kw=1000000 N/m^2")));
  EXPECT_THAT(slurp(out + "/index.html"), HasSubstr("applied to the figures and tables of the "
                                                    "default tire"));
}

}  // namespace
}  // namespace ringtire::report
