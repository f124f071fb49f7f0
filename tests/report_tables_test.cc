// The thesis tables of the report against the printed values (tests/data/thesis/, an
// independent copy) and against closed forms where the printed values are withheld.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "reports/tables.h"
#include "tests/test_support.h"

namespace ringtire::report {
namespace {

using test::read_reference_csv;

const ReportTable& table(const std::string& id) {
  static const std::vector<ReportTable> all = compute_tables({});
  for (const auto& t : all) {
    if (t.id == id) return t;
  }
  throw std::runtime_error("no table " + id);
}

TEST(Table32, ReproducesThePrintedFrequenciesToTheirRounding) {
  // printed with two decimals: half a unit of the last digit
  constexpr double kTolPrinted = 0.005 + 1e-9;
  const auto ref = read_reference_csv("table_3_2_natural_frequencies.csv");
  const auto& t = table("3.2").data;
  const char* cols[] = {"fixed_forward", "fixed_backward", "free_forward", "free_backward"};
  const char* ours[] = {"fixed_fwd_rad_s", "fixed_bwd_rad_s", "free_fwd_rad_s", "free_bwd_rad_s"};
  std::size_t matched = 0;
  for (std::size_t i = 0; i < ref.rows.size(); ++i) {
    const double Om = ref.num(i, "Omega");
    const double n = ref.num(i, "n");
    for (const auto& row : t.rows) {
      if (row[0] != Om || row[1] != n) continue;
      for (int c = 0; c < 4; ++c) {
        EXPECT_NEAR(row[t.col(ours[c])], ref.num(i, cols[c]), kTolPrinted)
            << "Omega " << Om << " n " << n << " " << cols[c];
      }
      ++matched;
    }
  }
  EXPECT_EQ(matched, ref.rows.size());
  EXPECT_EQ(t.rows.size(), 25u);  // Omega = 150, 200 are computed although withheld
}

TEST(Table83, ReproducesThePrintedStiffnessesToTheirRounding) {
  const auto ref = read_reference_csv("table_8_2_8_3_pirelli_parameters.csv");
  auto printed = [&](const std::string& sym) {
    for (std::size_t i = 0; i < ref.rows.size(); ++i) {
      if (ref.rows[i][ref.col("symbol")] == sym) return ref.num(i, "value");
    }
    ADD_FAILURE() << sym;
    return 0.0;
  };
  const auto& t = table("8.3").data;
  // four significant digits printed: half a unit of the fourth
  EXPECT_NEAR(t.rows[0][1], printed("EI"), 0.0005);
  EXPECT_NEAR(t.rows[1][1], printed("kw"), 500.0);
  EXPECT_NEAR(t.rows[2][1], printed("kv"), 50.0);
}

TEST(Table84, ReproducesThePrintedCalculatedFrequencies) {
  constexpr double kTolPrinted = 0.05 + 1e-9;  // one decimal printed
  const auto ref = read_reference_csv("table_8_4_fixed_wheel.csv");
  const auto& t = table("8.4").data;
  for (std::size_t i = 0; i < ref.rows.size(); ++i) {
    const auto& row = t.rows.at(i);
    ASSERT_EQ(row[0], ref.num(i, "n"));
    if (ref.empty_cell(i, "calculated")) {
      // the estimation orders reproduce the measurement exactly
      EXPECT_NEAR(row[t.col("calculated_hz")], ref.num(i, "measured"), 1e-9);
    } else {
      EXPECT_NEAR(row[t.col("calculated_hz")], ref.num(i, "calculated"), kTolPrinted);
    }
  }
}

TEST(Table85, AgreesWithTheClosedFormsOfEquations330And331) {
  // Table 8.5's values are withheld: the free-wheel n = 0 and n = 1 frequencies at Omega = 0
  // have the closed forms (3.31) and (3.30), independent of the eigen-solver.
  constexpr double kTolClosedForm = 1e-9;  // relative
  const auto& t = table("8.5").data;
  int wheel = 0;
  for (const char* name : {"pirelli-heavy", "pirelli-light"}) {
    const TireParams p = pirelli_estimated(name, {});
    const double pi = std::numbers::pi;
    // Eq. (3.31): omega_0 = sqrt((Ir + 2 pi rhoA R^3) / (Ir rhoA) kv)
    const double w0 = std::sqrt((p.Ir + 2 * pi * p.rhoA * std::pow(p.R, 3)) / (p.Ir * p.rhoA) * p.kv);
    // Eq. (3.30) at Omega = 0: omega_1 = sqrt((2 pi R rhoA + m)(kw + kv) / (2 rhoA m))
    const double w1 = std::sqrt((2 * pi * p.R * p.rhoA + p.m) * (p.kw + p.kv) / (2 * p.rhoA * p.m));
    for (const auto& row : t.rows) {
      if (row[0] != wheel) continue;
      const double want = (row[1] == 0 ? w0 : w1) / (2 * pi);
      EXPECT_NEAR(row[3], want, kTolClosedForm * want) << name << " n " << row[1];
    }
    ++wheel;
  }
}

TEST(Table86, TheSidewallCorrectionBringsTheLightWheelCloserToTheMeasurement) {
  // Section 8.3: the modified wheel parameters "dramatically" improve the light wheel
  const auto& a = table("8.5").data;
  const auto& b = table("8.6").data;
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    if (a.rows[i][0] != 1) continue;  // light alloy wheel
    const double before = std::abs(a.rows[i][3] - a.rows[i][2]);
    const double after = std::abs(b.rows[i][3] - b.rows[i][2]);
    EXPECT_LT(after, 0.5 * before) << "n " << a.rows[i][1];
  }
}

TEST(ReportTables, ShowOursThePrintedValueAndTheDeviationSideBySide) {
  const auto& t = table("3.2");
  ASSERT_EQ(t.header.size(), 14u);
  EXPECT_EQ(t.header[2], "fixed wheel (+) ours");
  EXPECT_EQ(t.header[3], "thesis");
  EXPECT_EQ(t.header[4], "Δ");
  EXPECT_FALSE(t.settings.empty());
}

}  // namespace
}  // namespace ringtire::report
