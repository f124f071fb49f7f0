// The report data of the direct solver: the convergence table measures second order against the
// modal sums (an independent solver), the overlay and the patch comparison are complete.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "reports/direct_report.h"

namespace ringtire {
namespace {

constexpr double kOrderLow = 1.8;   // second-order scheme, see direct_convergence_test.cc
constexpr double kOrderHigh = 2.5;

TEST(DirectReport, ConvergenceTableShowsSecondOrderAgainstTheModalSums) {
  const std::vector<std::string> names{"H22", "Ha1", "Hb1", "Hg1"};
  const auto rows = direct_convergence_table(preset("bohm"), 100.0, {150.0}, {180, 360, 720}, names);
  ASSERT_EQ(rows.size(), names.size() * 3);
  for (const auto& r : rows) {
    if (r.grid == 180) {
      EXPECT_TRUE(std::isnan(r.observed_order));
      continue;
    }
    EXPECT_GE(r.observed_order, kOrderLow) << r.function << " M " << r.grid;
    EXPECT_LE(r.observed_order, kOrderHigh) << r.function << " M " << r.grid;
  }
}

TEST(DirectReport, OverlayAndPatchComparisonCoverEveryFrequency) {
  const TireParams p = preset("bohm");
  const std::vector<double> w{60.0, 300.0};  // away from the wheel hop at ~100 rad/s
  const auto ov = direct_modal_overlay(p, 0.0, w, 360, {"Ha1", "Hb1", "Hg1"}, false);
  ASSERT_EQ(ov.size(), 2u);
  for (const auto& o : ov) {
    EXPECT_TRUE(o.direct_ok);
    ASSERT_EQ(o.direct.size(), 3u);
    ASSERT_EQ(o.modal.size(), 3u);
    // damped: both solvers carry the same local dashpots (modal DampingModel::local); the
    // Richardson value of M = 180/360 is within 1e-3 of the modal sum away from resonances
    constexpr double kTolOverlay = 1e-3;
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_LT(std::abs(o.direct[i] - o.modal[i]), kTolOverlay * std::abs(o.modal[i])) << i;
    }
  }
  ContactPatch patch;
  patch.phi_f_rad = -4.0 * std::numbers::pi / 180.0;
  patch.phi_r_rad = 4.0 * std::numbers::pi / 180.0;
  const auto pp = patch_vs_point(p, 0.0, w, patch, 360);
  ASSERT_EQ(pp.size(), 2u);
  EXPECT_TRUE(pp[0].ok && pp[1].ok);
}

}  // namespace
}  // namespace ringtire
