// The one output module (<ringtire/table.h>): number formatting, CSV, aligned text and JSON of a
// result table, as the command line, the sweep files and the report's figure data write them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>

#include "reports/data_table.h"
#include <ringtire/table.h>
#include <ringtire/table_json.h>

namespace ringtire::output {
namespace {

// 12 significant digits leave a relative rounding error of at most 5e-12.
constexpr double kTwelveDigitRelTol = 5e-12;

TEST(TableNumbers, SeventeenDigitsReadBackToTheSameBits) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> mantissa(1.0, 10.0);
  std::uniform_int_distribution<int> exponent(-300, 300);
  for (int i = 0; i < 20000; ++i) {
    const double v = (i % 2 ? -1.0 : 1.0) * mantissa(rng) * std::pow(10.0, exponent(rng));
    const std::string t = number_text(v, 17);
    const double back = std::strtod(t.c_str(), nullptr);
    ASSERT_EQ(std::memcmp(&v, &back, sizeof v), 0) << t;
  }
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(std::strtod(number_text(tiny, 17).c_str(), nullptr), tiny);
}

TEST(TableNumbers, TwelveDigitsAndTheNonFiniteValues) {
  EXPECT_EQ(number_text(0.1, 12), "0.1");
  EXPECT_EQ(number_text(1.0 / 3.0, 12), "0.333333333333");
  EXPECT_EQ(number_text(647.83, 12), "647.83");
  EXPECT_EQ(number_text(std::nan(""), 12), "nan");
  EXPECT_EQ(number_text(-std::nan(""), 12), "nan");
  EXPECT_EQ(number_text(INFINITY, 12), "inf");
  EXPECT_EQ(number_text(-INFINITY, 12), "-inf");
}

TEST(TableNumbers, FixedDecimalsNeverShowMinusZero) {
  EXPECT_EQ(fixed_text(-0.004, 2), "0.00");
  EXPECT_EQ(fixed_text(-1e-300, 4), "0.0000");
  EXPECT_EQ(fixed_text(-0.006, 2), "-0.01");
  EXPECT_EQ(fixed_text(647.825, 1), "647.8");
  EXPECT_EQ(fixed_text(std::nan(""), 2), "nan");
}

Table small_table() {
  Table t;
  t.columns = {{"Omega_rad_s", 1, "rad/s"}, {"n"}, {"branch"}, {"omega_rad_s", 2, "rad/s"}};
  t.provenance = {"ringtire test", "parameters: R=0.3 [m]"};
  t.add_row({50.0, 1LL, std::string("forward"), 647.8312});
  t.add_row({50.0, 1LL, std::string("backward"), std::nan("")});
  return t;
}

TEST(TableCsv, ProvenanceLinesThenHeaderThenRows) {
  EXPECT_EQ(to_csv(small_table()),
            "# ringtire test\n# parameters: R=0.3 [m]\n"
            "Omega_rad_s,n,branch,omega_rad_s\n50,1,forward,647.8312\n50,1,backward,nan\n");
}

TEST(TableCsv, MissingValuesAsEmptyCellsAndBlocksSeparatedByABlankLine) {
  Table t;
  t.columns = {{"x"}, {"y"}, {"z"}};
  t.block_rows = 2;
  t.add_row({0.0, 0.0, 1.0});
  t.add_row({0.0, 1.0, std::nan("")});
  t.add_row({1.0, 0.0, INFINITY});
  t.add_row({1.0, 1.0, 4.0});
  EXPECT_EQ(to_csv(t, CsvStyle{.digits = 12, .nonfinite_as_empty = true}),
            "x,y,z\n0,0,1\n0,1,\n\n1,0,\n1,1,4\n");
}

TEST(TableCsv, TheRowByRowWriterWritesWhatTheWholeTableWriterWrites) {
  const Table t = small_table();
  std::ostringstream ss;
  CsvWriter w(ss);
  w.comments(t.provenance);
  w.header({"Omega_rad_s", "n", "branch", "omega_rad_s"});
  for (const auto& row : t.rows) {
    w.cell(std::get<double>(row[0]));
    w.cell(static_cast<std::size_t>(std::get<long long>(row[1])));
    w.cell(std::get<std::string>(row[2]));
    w.cell(std::get<double>(row[3]));
    w.end_row();
  }
  EXPECT_EQ(ss.str(), to_csv(t));
}

TEST(TableCsv, AReportSeriesReadsBackWithinTwelveDigits) {
  report::DataTable d;
  d.columns = {"omega_rad_s", "H_abs_m_per_N"};
  d.block_rows = 3;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  for (int i = 0; i < 9; ++i) d.add_row({u(rng), i == 4 ? std::nan("") : u(rng) * 1e-9});
  const report::DataTable back = report::parse_data_csv(report::to_csv(d, {"test"}), "test");
  ASSERT_EQ(back.columns, d.columns);
  ASSERT_EQ(back.rows.size(), d.rows.size());
  for (std::size_t r = 0; r < d.rows.size(); ++r) {
    for (std::size_t c = 0; c < 2; ++c) {
      const double a = d.rows[r][c], b = back.rows[r][c];
      if (std::isnan(a)) {
        EXPECT_TRUE(std::isnan(b));
      } else {
        EXPECT_NEAR(b, a, kTwelveDigitRelTol * std::abs(a));
      }
    }
  }
}

TEST(TableText, ColumnsAreRightAlignedWithTheirDecimals) {
  std::ostringstream ss;
  write_text(ss, small_table(), "title");
  EXPECT_EQ(ss.str(),
            "title\n"
            "Omega_rad_s  n    branch  omega_rad_s\n"
            "       50.0  1   forward       647.83\n"
            "       50.0  1  backward          nan\n");
}

TEST(TableJson, RowsKeepTheirTypesAndUnitsComeFromTheColumns) {
  const Table t = small_table();
  const nlohmann::json rows = rows_json(t);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_TRUE(rows[0]["n"].is_number_integer());
  EXPECT_EQ(rows[0]["branch"], "forward");
  EXPECT_DOUBLE_EQ(rows[0]["omega_rad_s"].get<double>(), 647.8312);
  EXPECT_EQ(units_json(t), nlohmann::json({{"Omega_rad_s", "rad/s"}, {"omega_rad_s", "rad/s"}}));
}

}  // namespace
}  // namespace ringtire::output
