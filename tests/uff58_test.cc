// Universal File Format dataset 58 / 58b (<ringtire/uff58.h>): records typed by hand from the
// published field layout of "Universal Dataset Number 58" are read to their known values, written
// records put every field in its columns, the round trip keeps the values (58b bit for bit, the
// ASCII layout to its 13 significant digits), malformed records are rejected with their dataset
// and field, and `ringtire frf --format uff58` read back by `ringtire uff-read` matches the CSV of
// the same command.
//
//   build/tests/uff58_test
//   build/tests/uff58_test --gtest_filter='Uff58Benchmark.*'    the MB/s of a 64 MB file
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <ringtire/frf_functions.h>
#include <ringtire/params.h>
#include <ringtire/sweep/spec.h>
#include <ringtire/uff58.h>
#include "tests/test_support.h"

namespace ringtire {
namespace {

using ::testing::HasSubstr;
using uff::ByteOrder;
using uff::Encoding;
using uff::OrdinateType;
using uff::Record58;

// E20.12 keeps 13 significant digits: the rounding error is at most half a unit of the 13th
// digit, 0.5e-12 of a mantissa in [1, 10), so at most 5e-13 relative.
constexpr double kE20_12RelTol = 5e-13;
// E13.5 keeps 6 significant digits: at most 5e-6 relative.
constexpr double kE13_5RelTol = 5e-6;
// `ringtire frf --format csv` prints 12 significant digits (5e-12 relative); the UFF's E20.12
// adds at most 5e-13: the two agree within their sum, taken relative to the function's largest
// magnitude over the grid (values near a zero of the function carry the same absolute error).
constexpr double kCsvVsUffRelTol = 5e-12 + 5e-13;

/// Deterministic doubles over many binades, both signs, with every mantissa bit in play.
std::vector<double> test_doubles(std::size_t n, std::uint64_t seed) {
  std::vector<double> v(n);
  std::uint64_t s = seed;
  for (auto& x : v) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    const double mantissa = static_cast<double>(s >> 11) / 9007199254740992.0;  // [0, 1)
    const int exponent = static_cast<int>((s >> 3) % 41) - 20;
    x = (s & 1 ? -1.0 : 1.0) * (1.0 + mantissa) * std::ldexp(1.0, exponent);
  }
  return v;
}

Record58 sample_record(std::size_t n, bool even) {
  Record58 r;
  r.id = {"sample", "ID line 2", "ID line 3", "ID line 4", "ID line 5"};
  r.function_type = uff::kFunctionFrf;
  r.response_node = 2;
  r.response_direction = uff::kDirZ;
  r.reference_node = 1;
  r.reference_direction = uff::kDirZ;
  r.even = even;
  // An even grid whose minimum and increment E13.5 holds exactly (record 7 is ASCII in 58b too).
  r.abscissa_min = 0.5;
  r.abscissa_increment = 0.25;
  const std::vector<double> re = test_doubles(n, 1), im = test_doubles(n, 2);
  for (std::size_t k = 0; k < n; ++k) r.y.emplace_back(re[k], im[k]);
  if (!even) {
    r.x = test_doubles(n, 3);
    for (auto& x : r.x) x = std::abs(x);
  }
  return r;
}

std::string written(const Record58& r, Encoding e, ByteOrder b = ByteOrder::little) {
  std::ostringstream os;
  uff::write_record(os, r, e, b);
  return os.str();
}

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream is(s);
  for (std::string l; std::getline(is, l);) out.push_back(l);
  return out;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

// ---- round trip
// -----------------------------------------------------------------------------------

TEST(Uff58Binary, RoundTripsDoublesBitForBitWithEvenAndUnevenAbscissaInBothByteOrders) {
  for (const bool even : {true, false}) {
    for (const ByteOrder order : {ByteOrder::little, ByteOrder::big}) {
      const Record58 r = sample_record(1001, even);
      const auto back = uff::read_records(written(r, Encoding::binary, order), "mem");
      ASSERT_EQ(back.size(), 1u);
      const Record58& b = back.front();
      EXPECT_EQ(b.encoding, Encoding::binary);
      EXPECT_EQ(b.byte_order, order);
      ASSERT_EQ(b.y.size(), r.y.size());
      std::size_t differing = 0;
      for (std::size_t k = 0; k < r.y.size(); ++k) {
        const double x =
            even ? r.abscissa_min + static_cast<double>(k) * r.abscissa_increment : r.x[k];
        differing += !same_bits(b.y[k].real(), r.y[k].real()) ||
                     !same_bits(b.y[k].imag(), r.y[k].imag()) || !same_bits(b.x[k], x);
      }
      EXPECT_EQ(differing, 0u) << (even ? "even" : "uneven");
    }
  }
}

TEST(Uff58Ascii, RoundTripsDoublesToTheThirteenDigitsOfE20_12AndTheSixOfE13_5) {
  for (const bool even : {true, false}) {
    const Record58 r = sample_record(1001, even);
    const auto back = uff::read_records(written(r, Encoding::ascii), "mem");
    ASSERT_EQ(back.size(), 1u);
    const Record58& b = back.front();
    ASSERT_EQ(b.y.size(), r.y.size());
    double worst_y = 0.0, worst_x = 0.0;
    for (std::size_t k = 0; k < r.y.size(); ++k) {
      worst_y = std::max({worst_y, std::abs(b.y[k].real() / r.y[k].real() - 1.0),
                          std::abs(b.y[k].imag() / r.y[k].imag() - 1.0)});
      if (!even) worst_x = std::max(worst_x, std::abs(b.x[k] / r.x[k] - 1.0));
    }
    EXPECT_LE(worst_y, kE20_12RelTol);
    EXPECT_GT(worst_y, 0.0) << "E20.12 cannot hold 17 digits: a zero error means no rounding";
    EXPECT_LE(worst_x, kE13_5RelTol);
    // the even grid's min and increment, exact in E13.5, give the points exactly
    if (even) {
      EXPECT_EQ(b.x.back(), 0.5 + 1000 * 0.25);
    }
  }
}

TEST(Uff58Ascii, SinglePrecisionOrdinatesAreWrittenAsTheirFloatValues) {
  Record58 r = sample_record(7, true);
  r.ordinate_type = OrdinateType::complex_single;
  const auto b = uff::read_records(written(r, Encoding::binary), "mem").front();
  for (std::size_t k = 0; k < r.y.size(); ++k) {
    EXPECT_EQ(b.y[k].real(), static_cast<double>(static_cast<float>(r.y[k].real())));
  }
  r.ordinate_type = OrdinateType::real_double;
  const auto a = uff::read_records(written(r, Encoding::binary), "mem").front();
  for (std::size_t k = 0; k < r.y.size(); ++k) {
    EXPECT_EQ(a.y[k].real(), r.y[k].real());
    EXPECT_EQ(a.y[k].imag(), 0.0);
  }
}

TEST(Uff58Ascii, NonFiniteValuesOfASingularPointReadBackAsNanAndInf) {
  Record58 r = sample_record(2, true);
  r.y[0] = {std::nan(""), -std::numeric_limits<double>::infinity()};
  for (const Encoding e : {Encoding::ascii, Encoding::binary}) {
    const auto b = uff::read_records(written(r, e), "mem").front();
    EXPECT_TRUE(std::isnan(b.y[0].real()));
    EXPECT_EQ(b.y[0].imag(), -std::numeric_limits<double>::infinity());
  }
}

// ---- the published layout -----------------------------------------------------------------------

/// Records 1-11 typed field by field from the layout of "Universal Dataset Number 58".
std::string hand_typed_header(const std::string& record7) {
  return std::string("    -1\n") + "    58\n" +
         "Hand-typed FRF\n"  // record 1: ID line 1 (80A1)
         "second ID line\n"
         "17-DEC-26 12:00:00\n"
         "fourth\n"
         "fifth\n" +
         // record 6: 2(I5,I10),2(1X,10A1,I10,I4)
         "    4" + "         7" + "    1" + "         3" + " " + "TIRE      " + "        12" +
         "   3" + " " + "RIM       " + "         2" + "  -1" + "\n" + record7 +
         // records 8-11: I10,3I5,2(1X,20A1)
         "        18" + "    0" + "    0" + "    0" + " " + "Frequency           " + " " +
         "Hz                  " + "\n" +  //
         "         8" + "    1" + "    0" + "    0" + " " + "Displacement        " + " " +
         "m                   " + "\n" +  //
         "        13" + "    0" + "    1" + "    0" + " " + "Force               " + " " +
         "N                   " + "\n" +  //
         "         0" + "    0" + "    0" + "    0" + " " + "NONE                " + " " +
         "NONE                " + "\n";
}

TEST(Uff58Reader, ParsesAHandTypedRecordOfThePublishedLayoutToItsFieldValues) {
  // record 7: 3I10,3E13.5 -- complex single, 3 points, even, min 1, increment 0.5, z 0
  const std::string rec7 = std::string("         5") + "         3" + "         1" +
                           "  1.00000E+00" + "  5.00000E-01" + "  0.00000E+00" + "\n";
  // record 12, complex single: 6E13.5 (re, im of the three points)
  const std::string data = std::string("  1.50000E+00") + " -2.25000E+00" + "  3.00000E-03" +
                           "  4.00000E+05" + " -7.00000E+00" + "  1.25000E-01" + "\n";
  const auto recs = uff::read_records(hand_typed_header(rec7) + data + "    -1\n", "hand");
  ASSERT_EQ(recs.size(), 1u);
  const Record58& r = recs.front();
  EXPECT_EQ(r.id[0], "Hand-typed FRF");
  EXPECT_EQ(r.id[2], "17-DEC-26 12:00:00");
  EXPECT_EQ(r.function_type, 4);
  EXPECT_EQ(r.function_id, 7);
  EXPECT_EQ(r.version, 1);
  EXPECT_EQ(r.load_case, 3);
  EXPECT_EQ(r.response_entity, "TIRE");
  EXPECT_EQ(r.response_node, 12);
  EXPECT_EQ(r.response_direction, 3);
  EXPECT_EQ(r.reference_entity, "RIM");
  EXPECT_EQ(r.reference_node, 2);
  EXPECT_EQ(r.reference_direction, -1);
  EXPECT_EQ(r.ordinate_type, OrdinateType::complex_single);
  EXPECT_TRUE(r.even);
  EXPECT_EQ(r.abscissa_min, 1.0);
  EXPECT_EQ(r.abscissa_increment, 0.5);
  EXPECT_EQ(r.abscissa.data_type, 18);
  EXPECT_EQ(r.abscissa.label, "Frequency");
  EXPECT_EQ(r.abscissa.units, "Hz");
  EXPECT_EQ(r.numerator.data_type, 8);
  EXPECT_EQ(r.numerator.length_exp, 1);
  EXPECT_EQ(r.numerator.units, "m");
  EXPECT_EQ(r.denominator.data_type, 13);
  EXPECT_EQ(r.denominator.force_exp, 1);
  EXPECT_EQ(r.denominator.label, "Force");
  EXPECT_EQ(r.z_axis.label, "NONE");
  ASSERT_EQ(r.y.size(), 3u);
  EXPECT_EQ(r.x, (std::vector<double>{1.0, 1.5, 2.0}));
  EXPECT_EQ(r.y[0], std::complex<double>(1.5, -2.25));
  EXPECT_EQ(r.y[1], std::complex<double>(3.0e-3, 4.0e5));
  EXPECT_EQ(r.y[2], std::complex<double>(-7.0, 0.125));
}

TEST(Uff58Reader, ParsesAHandTypedRealDoubleUnevenRecordAndAShortLastLine) {
  // real double, 3 points, uneven: record 12 is 2(E13.5,E20.12), the last line one pair only
  const std::string rec7 = std::string("         4") + "         3" + "         0" +
                           "  0.00000E+00" + "  0.00000E+00" + "  0.00000E+00" + "\n";
  const std::string data = std::string("  1.00000E+01") + "  1.234567890123E+00" + "  2.05000E+01" +
                           " -9.876543210987E-03" + "\n" + "  3.10000E+01" +
                           "  5.000000000000E+02" + "\n";
  const auto r = uff::read_records(hand_typed_header(rec7) + data + "    -1\n", "hand").front();
  EXPECT_FALSE(r.even);
  EXPECT_EQ(r.ordinate_type, OrdinateType::real_double);
  EXPECT_EQ(r.x, (std::vector<double>{10.0, 20.5, 31.0}));
  ASSERT_EQ(r.y.size(), 3u);
  EXPECT_EQ(r.y[0].real(), 1.234567890123);
  EXPECT_EQ(r.y[1].real(), -9.876543210987e-3);
  EXPECT_EQ(r.y[2].real(), 500.0);
}

TEST(Uff58Reader, SkipsDatasetsOfOtherNumbersAndCountsThemInTheDatasetNumber) {
  const std::string units = "    -1\n   164\n         1SI Units\n    -1\n";
  const Record58 r = sample_record(3, true);
  const auto recs = uff::read_records(units + written(r, Encoding::ascii), "mixed");
  ASSERT_EQ(recs.size(), 1u);
  EXPECT_EQ(recs.front().dataset_index, 2u);
}

TEST(Uff58Writer, PutsEveryFieldInTheColumnsOfThePublishedLayout) {
  Record58 r;
  r.id = {"first", "second", "third", "fourth", "fifth"};
  r.function_type = 4;
  r.function_id = 12;
  r.version = 3;
  r.load_case = 45;
  r.response_entity = "TIRE";
  r.response_node = 2;
  r.response_direction = 3;
  r.reference_entity = "ROAD";
  r.reference_node = 1;
  r.reference_direction = -5;
  r.even = true;
  r.abscissa_min = 10.0;
  r.abscissa_increment = 2.5;
  r.abscissa = {18, 0, 0, 0, "Frequency", "Hz"};
  r.numerator = {9, 0, 1, 0, "Reaction force", "N"};
  r.denominator = {8, 1, 0, 0, "Road motion", "m"};
  r.y = {{1.5, -2.0}, {3.0, 0.25}, {-4.0, 1e-7}};
  const auto l = lines_of(written(r, Encoding::ascii));
  ASSERT_EQ(l.size(), 16u);  // -1, 58, 5 ID lines, records 6-11, two data lines, -1
  EXPECT_EQ(l[0], "    -1");
  EXPECT_EQ(l[1], "    58");
  EXPECT_EQ(l[2], "first");
  // record 6: I5 I10 I5 I10 1X A10 I10 I4 1X A10 I10 I4
  const std::string& r6 = l[7];
  ASSERT_EQ(r6.size(), 80u);
  EXPECT_EQ(r6.substr(0, 5), "    4");
  EXPECT_EQ(r6.substr(5, 10), "        12");
  EXPECT_EQ(r6.substr(15, 5), "    3");
  EXPECT_EQ(r6.substr(20, 10), "        45");
  EXPECT_EQ(r6.substr(30, 1), " ");
  EXPECT_EQ(r6.substr(31, 10), "TIRE      ");
  EXPECT_EQ(r6.substr(41, 10), "         2");
  EXPECT_EQ(r6.substr(51, 4), "   3");
  EXPECT_EQ(r6.substr(55, 1), " ");
  EXPECT_EQ(r6.substr(56, 10), "ROAD      ");
  EXPECT_EQ(r6.substr(66, 10), "         1");
  EXPECT_EQ(r6.substr(76, 4), "  -5");
  // record 7: 3I10 3E13.5
  const std::string& r7 = l[8];
  ASSERT_EQ(r7.size(), 69u);
  EXPECT_EQ(r7.substr(0, 10), "         6");
  EXPECT_EQ(r7.substr(10, 10), "         3");
  EXPECT_EQ(r7.substr(20, 10), "         1");
  EXPECT_EQ(r7.substr(30, 13), "  1.00000E+01");
  EXPECT_EQ(r7.substr(43, 13), "  2.50000E+00");
  EXPECT_EQ(r7.substr(56, 13), "  0.00000E+00");
  // record 9: I10 3I5 1X A20 1X A20
  const std::string& r9 = l[10];
  ASSERT_EQ(r9.size(), 67u);
  EXPECT_EQ(r9.substr(0, 10), "         9");
  EXPECT_EQ(r9.substr(10, 5), "    0");
  EXPECT_EQ(r9.substr(15, 5), "    1");
  EXPECT_EQ(r9.substr(20, 5), "    0");
  EXPECT_EQ(r9.substr(26, 20), "Reaction force      ");
  EXPECT_EQ(r9.substr(47, 20), "N                   ");
  EXPECT_EQ(l[11].substr(0, 25), "         8    1    0    0");
  // record 12, complex double even: 4E20.12
  const std::string& d = l[13];
  ASSERT_EQ(d.size(), 80u);
  EXPECT_EQ(d.substr(0, 20), "  1.500000000000E+00");
  EXPECT_EQ(d.substr(20, 20), " -2.000000000000E+00");
  EXPECT_EQ(d.substr(40, 20), "  3.000000000000E+00");
  EXPECT_EQ(d.substr(60, 20), "  2.500000000000E-01");
  EXPECT_EQ(l[14], " -4.000000000000E+00  1.000000000000E-07");  // the third point
  EXPECT_EQ(l[15], "    -1");
}

TEST(Uff58Writer, WritesThe58bHeaderFieldsInTheirColumns) {
  const Record58 r = sample_record(5, false);
  const std::string s = written(r, Encoding::binary, ByteOrder::big);
  const auto l = lines_of(s.substr(0, 200));
  // I6,1A1,I6,I6,I12,I12,I6,I6,I12,I12
  const std::string& h = l[1];
  EXPECT_EQ(h.substr(0, 6), "    58");
  EXPECT_EQ(h.substr(6, 1), "b");
  EXPECT_EQ(h.substr(7, 6), "     2");   // big endian
  EXPECT_EQ(h.substr(13, 6), "     2");  // IEEE 754
  EXPECT_EQ(h.substr(19, 12), "          11");
  EXPECT_EQ(h.substr(31, 12), "         120");  // 5 points x (x, re, im) x 8 bytes
}

TEST(Uff58Reader, ReadsABigEndian58bBuiltByHand) {
  // real double, even, 3 points; the doubles' bytes put most significant first by hand
  const std::string rec7 = std::string("         4") + "         3" + "         1" +
                           "  2.00000E+00" + "  1.00000E+00" + "  0.00000E+00" + "\n";
  std::string h = hand_typed_header(rec7);
  const std::string line2 =
      "    58b     2     2          11          24     0     0           0"
      "           0";
  h.replace(h.find("    58\n"), 6, line2);
  const double values[3] = {-1.25, 3.0e-300, 6.02214076e23};
  std::string bytes;
  for (double v : values) {
    const std::uint64_t u = std::bit_cast<std::uint64_t>(v);
    for (int shift = 56; shift >= 0; shift -= 8) bytes += static_cast<char>((u >> shift) & 0xff);
  }
  const auto recs = uff::read_records(h + bytes + "\n    -1\n", "big");
  ASSERT_EQ(recs.size(), 1u);
  const Record58& r = recs.front();
  EXPECT_EQ(r.byte_order, ByteOrder::big);
  EXPECT_EQ(r.encoding, Encoding::binary);
  EXPECT_EQ(r.x, (std::vector<double>{2.0, 3.0, 4.0}));
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(same_bits(r.y[k].real(), values[k])) << k;
  // the delimiter may also follow the last byte directly
  EXPECT_EQ(uff::read_records(h + bytes + "    -1\n", "big").size(), 1u);
}

// ---- malformed records
// ----------------------------------------------------------------------------

struct Mutation {
  const char* what;
  std::size_t line;         ///< line of the second dataset (0 = its "-1")
  std::string replacement;  ///< the new line; "<drop>" removes it
  std::vector<std::string> message;
};

TEST(Uff58Reader, RejectsMalformedRecordsNamingTheDatasetTheLineAndTheField) {
  const Record58 r = sample_record(6, true);  // 12 values: 3 data lines of 4E20.12
  const std::vector<std::string> base = lines_of(written(r, Encoding::ascii));
  const std::size_t n = base.size();
  const std::vector<Mutation> cases = {
      {"function type",
       7,
       "  abc" + base[7].substr(5),
       {"record 6 field 1 (function type)", "'abc'"}},
      {"direction",
       7,
       base[7].substr(0, 51) + "   9" + base[7].substr(55),
       {"record 6 field 7 (response direction) = 9", "[-6, 6]"}},
      {"ordinate type",
       8,
       "         3" + base[8].substr(10),
       {"record 7 field 1 (ordinate data type) = 3"}},
      {"no points",
       8,
       base[8].substr(0, 10) + "         0" + base[8].substr(20),
       {"record 7 field 2 (number of points) = 0"}},
      {"spacing",
       8,
       base[8].substr(0, 20) + "         2" + base[8].substr(30),
       {"record 7 field 3 (abscissa spacing) = 2"}},
      {"increment",
       8,
       base[8].substr(0, 43) + "  2.5000QE+00" + base[8].substr(56),
       {"record 7 field 5 (abscissa increment)", "2.5000QE+00"}},
      {"exponent",
       10,
       base[10].substr(0, 10) + "    x" + base[10].substr(15),
       {"record 9 field 2 (length units exponent)", "'x'"}},
      {"data value",
       14,
       "  1.00000000000XE+00" + base[14].substr(20),
       {"record 12", "value 5", "not a number"}},
      {"missing data line", 15, "<drop>", {"record 12", "ends after 8 of its 12 values"}},
      {"extra data line", 16, base[15], {"record 12", "more values than the 6 points"}},
      {"record 7 missing", 8, "    -1", {"record 7", "is missing"}},
  };
  for (const Mutation& c : cases) {
    std::vector<std::string> lines = base;
    lines.insert(lines.end(), base.begin(), base.end());  // dataset 2: lines n .. 2n-1
    if (c.replacement == "<drop>") {
      lines.erase(lines.begin() + static_cast<long>(n + c.line));
    } else if (c.line == 16) {
      lines.insert(lines.begin() + static_cast<long>(n + c.line), c.replacement);
    } else {
      lines[n + c.line] = c.replacement;
    }
    try {
      uff::read_records(joined(lines), "bad.uff");
      ADD_FAILURE() << c.what << ": accepted";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_THAT(m, HasSubstr("bad.uff: dataset 2 (line ")) << c.what;
      for (const auto& s : c.message) EXPECT_THAT(m, HasSubstr(s)) << c.what;
    }
  }
}

TEST(Uff58Reader, RejectsMalformed58bHeadersAndTruncatedData) {
  const Record58 r = sample_record(4, true);  // 64 bytes
  const std::string good = written(r, Encoding::binary);
  auto with_header = [&](const std::string& field, std::size_t col, std::size_t width) {
    std::string s = good;
    const std::size_t at = s.find("58b") - 4 + col;
    s.replace(at, width, field);
    return s;
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {with_header("     3", 7, 6), "58b header field 3 (byte ordering) = 3"},
      {with_header("     1", 13, 6), "58b header field 4 (floating-point format) = 1"},
      {with_header("          12", 19, 12), "58b header field 5 (number of ASCII lines) = 12"},
      // a wrong count is reported where record 7's data are not followed by the delimiter
      {with_header("          63", 31, 12).substr(0, good.size() - 3),
       "58b header field 6 (number of bytes) = 63 is not 64"},
      {good.substr(0, good.size() - 30), "record 12 (binary data) has"},
  };
  for (const auto& [text, message] : cases) {
    try {
      uff::read_records(text, "bad.uff");
      ADD_FAILURE() << message << ": accepted";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("bad.uff: dataset 1")) << message;
      EXPECT_THAT(e.what(), HasSubstr(message));
    }
  }
}

TEST(Uff58Reader, ReadsA58bWhoseByteCountDisagreesWithRecord7ByRecord7) {
  // Writers that count 8 bytes a point whatever the layout: record 7 (4 complex double points
  // uneven, 96 bytes) decides where the data end.
  const Record58 r = sample_record(4, false);
  std::string text = written(r, Encoding::binary);
  const std::size_t at = text.find("58b") - 4 + 31;
  ASSERT_EQ(text.substr(at, 12), "          96");
  text.replace(at, 12, "          32");
  const auto back = uff::read_records(text, "short_count.uff");
  ASSERT_EQ(back.size(), 1u);
  ASSERT_EQ(back[0].y.size(), r.y.size());
  for (std::size_t k = 0; k < r.y.size(); ++k) {
    EXPECT_EQ(back[0].x[k], r.x[k]);
    EXPECT_EQ(back[0].y[k], r.y[k]);
  }
}

TEST(Uff58Writer, Puts58bsClosingDelimiterDirectlyAfterTheLastByte) {
  const Record58 r = sample_record(3, true);  // 3 complex doubles even: 48 bytes
  const std::string text = written(r, Encoding::binary);
  const std::string tail = "    -1\n";
  ASSERT_GE(text.size(), tail.size() + 48);
  EXPECT_EQ(text.substr(text.size() - tail.size()), tail);
  // the byte before the delimiter is the last byte of the last value, not a line end
  std::complex<double> last = r.y.back();
  char bytes[8];
  std::memcpy(bytes, reinterpret_cast<const char*>(&last) + 8, 8);  // its imaginary part
  EXPECT_EQ(text.substr(text.size() - tail.size() - 8, 8), std::string(bytes, 8));
}

TEST(Uff58Writer, RefusesFieldsThatDoNotFitTheirColumns) {
  Record58 r = sample_record(2, true);
  r.response_entity = "LONGER THAN TEN";
  EXPECT_THROW(written(r, Encoding::ascii), std::invalid_argument);
  r = sample_record(2, false);
  r.x.pop_back();
  EXPECT_THROW(written(r, Encoding::ascii), std::invalid_argument);
}

// ---- ringtire's transfer functions
// ----------------------------------------------------------------

/// "m/s" -> "m": the units without the rate of mobility or accelerance.
std::string without_rate(std::string u) {
  for (const char* rate : {"/s^2", "/s"}) {
    const auto at = u.find(rate);
    if (at != std::string::npos) u.erase(at, std::strlen(rate));
  }
  return u;
}

TEST(Uff58Frf, RecordUnitsSpellTheFunctionUnitOfEveryFunctionAndQuantity) {
  std::size_t checked = 0;
  for (const FunctionInfo& f : function_table()) {
    for (const Quantity q : {Quantity::receptance, Quantity::mobility, Quantity::accelerance}) {
      Record58 r;
      uff::describe_function(r, f, q);
      std::string num = r.numerator.units, den = r.denominator.units;
      // a ratio of two motions (Case I, Theta_r / W) is the same for every quantity
      if (f.output_motion && f.input_motion) {
        num = without_rate(num);
        den = without_rate(den);
      }
      EXPECT_EQ(uff::unit_ratio(num, den), function_unit(f, q)) << f.name << " " << to_string(q);
      EXPECT_EQ(r.abscissa.units, "Hz");
      ++checked;
    }
  }
  EXPECT_EQ(checked, 3 * function_table().size());
}

TEST(Uff58Frf, NodesAndDirectionsFollowTheRowsAndColumnsOfEq613AndTheCases) {
  auto rec = [](const char* name) {
    Record58 r;
    uff::describe_function(r, *find_function(name), Quantity::receptance);
    return r;
  };
  // H22 = w / p_w, both at G along Z: a point receptance in m/N
  const Record58 h22 = rec("H22");
  EXPECT_EQ(h22.function_type, uff::kFunctionFrf);
  EXPECT_EQ(h22.response_node, uff::kNodeContactPoint);
  EXPECT_EQ(h22.response_direction, uff::kDirZ);
  EXPECT_EQ(h22.reference_node, uff::kNodeContactPoint);
  EXPECT_EQ(h22.reference_direction, uff::kDirZ);
  EXPECT_EQ(h22.numerator.length_exp, 1);
  EXPECT_EQ(h22.denominator.force_exp, 1);
  // H33 = theta_r / T at O about the axle: rad/(N m), an angle over a moment
  const Record58 h33 = rec("H33");
  EXPECT_EQ(h33.response_node, uff::kNodeWheelCentre);
  EXPECT_EQ(h33.response_direction, uff::kDirRY);
  EXPECT_EQ(h33.reference_direction, uff::kDirRY);
  EXPECT_EQ(h33.numerator.length_exp, 0);
  EXPECT_EQ(h33.denominator.length_exp, 1);
  EXPECT_EQ(h33.denominator.force_exp, 1);
  // H14 = v at G / f_x at O
  const Record58 h14 = rec("H14");
  EXPECT_EQ(h14.response_node, uff::kNodeContactPoint);
  EXPECT_EQ(h14.response_direction, uff::kDirX);
  EXPECT_EQ(h14.reference_node, uff::kNodeWheelCentre);
  EXPECT_EQ(h14.reference_direction, uff::kDirX);
  // Hb1 = F_z at O / W at G: a reaction force per road displacement
  const Record58 hb1 = rec("Hb1");
  EXPECT_EQ(hb1.response_node, uff::kNodeWheelCentre);
  EXPECT_EQ(hb1.response_direction, uff::kDirZ);
  EXPECT_EQ(hb1.reference_node, uff::kNodeContactPoint);
  EXPECT_EQ(hb1.numerator.data_type, uff::kDataReactionForce);
  EXPECT_EQ(hb1.denominator.data_type, uff::kDataDisplacement);
  // Hb2 = F_x at O / W at G
  const Record58 hb2 = rec("Hb2");
  EXPECT_EQ(hb2.response_direction, uff::kDirX);
  EXPECT_EQ(hb2.reference_direction, uff::kDirZ);
  // Hg3 = X / F_x, both at O
  const Record58 hg3 = rec("Hg3");
  EXPECT_EQ(hg3.response_node, uff::kNodeWheelCentre);
  EXPECT_EQ(hg3.reference_node, uff::kNodeWheelCentre);
  EXPECT_EQ(hg3.reference_direction, uff::kDirX);
  // T12 off the contact point: the treadband points phi and phi0
  Record58 t12;
  uff::describe_function(t12, *find_function("T12"), Quantity::mobility, false);
  EXPECT_EQ(t12.response_node, uff::kNodeResponsePoint);
  EXPECT_EQ(t12.reference_node, uff::kNodeForcePoint);
  EXPECT_EQ(t12.numerator.data_type, uff::kDataVelocity);
}

// ---- benchmark: printed, never asserted ---------------------------------------------------------

TEST(Uff58Benchmark, WritesAndReadsTensOfMegabytesAndPrintsTheRate) {
  constexpr std::size_t kRecords = 200, kPoints = 20000;
  Record58 r = sample_record(kPoints, true);
  for (const Encoding e : {Encoding::binary, Encoding::ascii}) {
    const std::size_t records = e == Encoding::binary ? kRecords : kRecords / 10;
    const auto t0 = std::chrono::steady_clock::now();
    std::ostringstream os;
    for (std::size_t k = 0; k < records; ++k) uff::write_record(os, r, e);
    const std::string bytes = os.str();
    const auto t1 = std::chrono::steady_clock::now();
    const auto back = uff::read_records(bytes, "bench");
    const auto t2 = std::chrono::steady_clock::now();
    ASSERT_EQ(back.size(), records);
    ASSERT_EQ(back.back().y.size(), kPoints);
    const double mb = static_cast<double>(bytes.size()) / 1e6;
    const double w = std::chrono::duration<double>(t1 - t0).count();
    const double rd = std::chrono::duration<double>(t2 - t1).count();
    std::printf(
        "UFF %s: %zu records x %zu points = %.1f MB; write %.3f s (%.0f MB/s), read %.3f s "
        "(%.0f MB/s)\n",
        e == Encoding::binary ? "58b" : "58 ASCII", records, kPoints, mb, w, mb / w, rd, mb / rd);
  }
}

// ---- the command line
// -----------------------------------------------------------------------------

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

/// The largest |re + j im| of a function in a CSV of `ringtire frf`.
double largest(const test::CsvTable& t, const std::string& fn) {
  double m = 0.0;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    m = std::max(m, std::hypot(t.num(i, fn + "_re"), t.num(i, fn + "_im")));
  }
  return m;
}

TEST(UffCli, FrfUff58ReadBackByUffReadMatchesTheCsvOfTheSameCommand) {
  const std::string dir = test::temp_dir("uff_cli");
  // a linear grid (even abscissa, increment 2 Hz) and the default log grid (uneven)
  for (const std::string grid : {"10:200:96:lin", "1:500:300:log"}) {
    for (const std::string binary : {"", " --uff-binary"}) {
      // rolling (Omega = 50 rad/s): Hb2 vanishes by symmetry on a standing tire
      const std::string cmd = "frf --preset bohm --speed 50 --functions Hb1,Hb2 --freq " + grid;
      const std::string uff = dir + "/hb.uff";
      const auto w = test::run_cli(cmd + " --format uff58 --output " + uff + binary);
      ASSERT_EQ(w.exit_code, 0) << w.err;
      const auto csv = test::run_cli(cmd + " --format csv");
      ASSERT_EQ(csv.exit_code, 0) << csv.err;
      const auto ref = test::parse_csv(csv.out);

      const auto recs = uff::read_file(uff);
      ASSERT_EQ(recs.size(), 2u);
      EXPECT_EQ(recs[0].even, grid.find(":lin") != std::string::npos) << grid;
      EXPECT_THAT(recs[0].id[0], HasSubstr("Hb1"));
      EXPECT_THAT(recs[0].id[1], HasSubstr("ringtire"));
      EXPECT_THAT(recs[0].id[3], HasSubstr("preset bohm"));

      for (int k = 1; k <= 2; ++k) {
        const std::string fn = k == 1 ? "Hb1" : "Hb2";
        const auto x = test::run_cli("uff-read " + uff + " --record " + std::to_string(k));
        ASSERT_EQ(x.exit_code, 0) << x.err;
        EXPECT_THAT(x.out, HasSubstr("# record " + std::to_string(k)));
        const auto got = test::parse_csv(x.out);
        ASSERT_EQ(got.header, (std::vector<std::string>{"f_hz", "omega_rad_s", "re", "im"}));
        ASSERT_EQ(got.rows.size(), ref.rows.size());
        const double scale = largest(ref, fn);
        double worst = 0.0, worst_f = 0.0;
        for (std::size_t i = 0; i < ref.rows.size(); ++i) {
          worst = std::max({worst, std::abs(got.num(i, "re") - ref.num(i, fn + "_re")),
                            std::abs(got.num(i, "im") - ref.num(i, fn + "_im"))});
          worst_f = std::max(worst_f, std::abs(got.num(i, "f_hz") / ref.num(i, "f_hz") - 1.0));
        }
        EXPECT_LE(worst / scale, kCsvVsUffRelTol) << fn << " " << grid << binary;
        // the abscissa: E13.5 in record 7 (even) or per point (uneven ASCII), doubles in 58b
        EXPECT_LE(worst_f, kE13_5RelTol) << fn << " " << grid << binary;
        std::printf("%s %s%s: largest difference to the CSV %.2e of max |%s|, f %.1e\n", fn.c_str(),
                    grid.c_str(), binary.c_str(), worst / scale, fn.c_str(), worst_f);
      }
    }
  }
}

TEST(UffCli, UffReadListsTheRecordsWithNodesDirectionsAndUnits) {
  const std::string dir = test::temp_dir("uff_list");
  const std::string uff = dir + "/h.uff";
  ASSERT_EQ(
      test::run_cli("frf --functions H22,Hb1 --freq 10:20:3:lin --format uff58 --output " + uff)
          .exit_code,
      0);
  const auto r = test::run_cli("uff-read " + uff + " --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto t = test::parse_csv(r.out);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][t.col("response")], "1:+Z");
  EXPECT_EQ(t.rows[0][t.col("reference")], "1:+Z");
  EXPECT_EQ(t.rows[0][t.col("units")], "m/N");
  EXPECT_EQ(t.rows[1][t.col("response")], "2:+Z");
  EXPECT_EQ(t.rows[1][t.col("units")], "N/m");
  EXPECT_EQ(t.num(0, "function_type"), 4.0);
  EXPECT_EQ(t.num(0, "x_min"), 10.0);
  EXPECT_EQ(t.num(0, "x_max"), 20.0);
  EXPECT_EQ(t.rows[0][t.col("spacing")], "even");
}

TEST(UffCli, SweepWritesOneRecordPerFunctionAndPointEqualToItsCsvBitForBit) {
  const std::string dir = test::temp_dir("uff_sweep");
  const std::string spec_text = R"(
[base]
preset = "bohm"
[[axis]]
param = "kw"
values = [6e5, 9e5]
[frequency]
unit = "Hz"
lin = { from = 10, to = 100, count = 10 }
[[quantity]]
kind = "frf"
functions = ["H22", "Hb1"]
)";
  {
    std::ofstream(dir + "/s.toml") << spec_text;
    std::ofstream(dir + "/u.toml")
        << spec_text << "[output]\nformat = \"uff58\"\nuff_binary = true\n";
  }
  const auto c = test::run_cli("sweep " + dir + "/s.toml --output " + dir + "/s.csv --quiet");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const auto u = test::run_cli("sweep " + dir + "/u.toml --output " + dir + "/u.uff --quiet");
  ASSERT_EQ(u.exit_code, 0) << u.err;
  const auto recs = uff::read_file(dir + "/u.uff");
  ASSERT_EQ(recs.size(), 4u);  // 2 points x 2 functions
  const auto csv = test::parse_csv(slurp(dir + "/s.csv"));
  const char* fns[2] = {"H22", "Hb1"};
  const char* units[2] = {"_m_per_N", "_N_m"};  // the sweep CSV's column units
  for (std::size_t k = 0; k < 4; ++k) {
    const std::size_t point = k / 2;
    const Record58& r = recs[k];
    EXPECT_EQ(r.load_case, static_cast<int>(point));
    EXPECT_THAT(r.id[3], HasSubstr(point == 0 ? "kw=600000" : "kw=900000"));
    EXPECT_THAT(r.id[0], HasSubstr(fns[k % 2]));
    std::size_t row = 0, differing = 0;
    for (std::size_t i = 0; i < csv.rows.size(); ++i) {
      if (csv.num(i, "point") != static_cast<double>(point)) continue;
      // the CSV's 17 digits and the 58b doubles are the same numbers
      const std::string fn = fns[k % 2];
      differing += csv.num(i, fn + "_re" + units[k % 2]) != r.y[row].real() ||
                   csv.num(i, fn + "_im" + units[k % 2]) != r.y[row].imag();
      ++row;
    }
    EXPECT_EQ(row, 10u);
    EXPECT_EQ(differing, 0u) << k;
  }
}

TEST(UffSweepSpec, FormatAndBinaryChoiceSurviveTheTomlRoundTrip) {
  const std::string text = R"([frequency]
unit = "Hz"
lin = { from = 10, to = 20, count = 3 }
[[quantity]]
kind = "frf"
functions = ["H22"]
[output]
format = "uff58"
uff_binary = true
)";
  const auto spec = sweeps::parse_sweep_spec(text, "u.toml");
  EXPECT_EQ(spec.output.format, "uff58");
  EXPECT_TRUE(spec.output.uff_binary);
  const auto back = sweeps::parse_sweep_spec(sweeps::to_toml(spec), "back.toml");
  EXPECT_EQ(back.output.format, "uff58");
  EXPECT_TRUE(back.output.uff_binary);
}

}  // namespace
}  // namespace ringtire
