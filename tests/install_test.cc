// The installed package as somebody else's project uses it: tests/install/check.cmake installs
// this build into a fresh prefix and builds tests/install/consumer against it with
// find_package(ringtire); the consumer's numbers must be Table 3.2's, and the solver call and the
// sweep engine must give the same bits, and a UFF 58b record must read back to its bits.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "tests/test_support.h"

namespace ringtire {
namespace {

// Table 3.2 is printed with two decimals (the tolerance of tests/modes_test.cc).
constexpr double kTable32TolRadS = 0.01;

TEST(InstalledPackage, AConsumerProjectFindsItAndReproducesTable32) {
  const std::string work = test::temp_dir("install");
  const std::string cmd = std::string("cmake -DBUILD_DIR=") + RINGTIRE_BUILD_DIR +
                          " -DSOURCE_DIR=" + RINGTIRE_SOURCE_DIR + " -DWORK_DIR=" + work +
                          "/w -P " + RINGTIRE_SOURCE_DIR + "/tests/install/check.cmake > " +
                          work + "/log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << std::ifstream(work + "/log").rdbuf();

  std::ifstream in(work + "/w/consumer.out");
  std::map<std::string, std::string> printed;  // "solver forward" -> "647.83..."
  std::string road, name, value;
  while (in >> road) {
    if (road == "version") {
      in >> value;
      printed["version"] = value;
      continue;
    }
    std::getline(in >> std::ws, name);
    const auto cut = name.rfind(' ');
    printed[road + " " + name.substr(0, cut)] = name.substr(cut + 1);
  }
  const auto ref = test::read_reference_csv("table_3_2_natural_frequencies.csv");
  bool found = false;
  for (std::size_t i = 0; i < ref.rows.size(); ++i) {
    if (ref.num(i, "Omega") != 50.0 || ref.num(i, "n") != 1.0) continue;
    found = true;
    ASSERT_TRUE(printed.count("solver forward") && printed.count("solver backward"));
    EXPECT_NEAR(std::stod(printed["solver forward"]), ref.num(i, "free_forward"), kTable32TolRadS);
    EXPECT_NEAR(-std::stod(printed["solver backward"]), ref.num(i, "free_backward"),
                kTable32TolRadS);
  }
  EXPECT_TRUE(found) << "Table 3.2 has no row Omega = 50, n = 1";
  EXPECT_EQ(printed["sweep n=1 low forward"], printed["solver forward"]);
  EXPECT_EQ(printed["sweep n=1 low backward"], printed["solver backward"]);
  EXPECT_EQ(printed["uff same bits"], "1");  // <ringtire/uff58.h> installed and linked
  EXPECT_FALSE(printed["version"].empty());
}

}  // namespace
}  // namespace ringtire
