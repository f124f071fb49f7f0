// `ringtire frf --solver direct`: the CLI path of the finite-difference solver against the modal
// extensible-ring functions (a second formulation), and its option checks.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <memory>
#include <nlohmann/json.hpp>

#include <ringtire/direct.h>
#include <ringtire/frf_functions.h>
#include <ringtire/params.h>
#include "tests/test_support.h"

namespace ringtire {
namespace {

using ::testing::HasSubstr;
using test::run_cli;

// Second-order scheme on 1440 points against the modal sum, undamped, away from resonances:
// docs/direct-solver.md measures agreement within 5e-4 below 500 rad/s.
constexpr double kDirectVsModalRelTol = 2e-3;

TEST(FrfDirectCli, GivesBitForBitTheDirectSolversNumbers) {
  // The command's model (local dashpots of lambda, the ring's beta, speed, grid, pressure term)
  // built by hand: the same doubles, whatever path the command takes through the library.
  const auto r = run_cli(
      "frf --solver direct --grid 120 --ring-damping 3e-4 --speed 25 --set lambda=0.03 "
      "--pressure-term omitted --freq-unit rad/s --freq 50:900:9 --functions H22,Ha1,Hb2 "
      "--quantity mobility --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = nlohmann::json::parse(r.out)["rows"];
  TireParams p = preset("bohm");
  p.lambda = 0.03;
  DirectOptions o;
  o.grid = 120;
  o.Omega_rad_s = 25.0;
  o.pressure = PressureTerm::omitted;
  o.damping = relative_damping(p);
  o.damping.beta = 3e-4;
  DirectWorkspace ws(std::make_shared<const DirectModel>(p, o));
  ASSERT_EQ(rows.size(), 9u);
  for (const auto& row : rows) {
    const double w = row["omega_rad_s"].get<double>();
    const DirectPoint pt = evaluate_point_contact(ws, w);
    for (const char* fn : {"H22", "Ha1", "Hb2"}) {
      const auto v =
          apply_quantity(*find_function(fn), Quantity::mobility, w, direct_function(pt, fn));
      EXPECT_EQ(row[std::string(fn) + "_re"].get<double>(), v.real()) << fn << " " << w;
      EXPECT_EQ(row[std::string(fn) + "_im"].get<double>(), v.imag()) << fn << " " << w;
    }
  }
}

void expect_direct_matches_modal(const std::string& damping) {
  const std::string common = damping +
      " --freq-unit rad/s --freq 20:200:4:lin --functions H11,H22,H33,H44,Ha1,Hb1,Hg1"
      " --format csv";
  const auto direct = run_cli("frf --solver direct --grid 1440" + common);
  const auto modal = run_cli("frf --ring extensible" + common);
  ASSERT_EQ(direct.exit_code, 0) << direct.err;
  ASSERT_EQ(modal.exit_code, 0) << modal.err;
  const auto d = test::parse_csv(direct.out);
  const auto m = test::parse_csv(modal.out);
  ASSERT_EQ(d.header, m.header);
  ASSERT_EQ(d.rows.size(), 4u);
  for (std::size_t c = 2; c < d.header.size(); c += 2) {
    double scale = 0.0;
    for (std::size_t i = 0; i < m.rows.size(); ++i) {
      scale = std::max(scale, std::hypot(m.num(i, m.header[c]), m.num(i, m.header[c + 1])));
    }
    for (std::size_t i = 0; i < d.rows.size(); ++i) {
      const double dr = d.num(i, d.header[c]) - m.num(i, m.header[c]);
      const double di = d.num(i, d.header[c + 1]) - m.num(i, m.header[c + 1]);
      EXPECT_LT(std::hypot(dr, di), kDirectVsModalRelTol * scale)
          << damping << " " << d.header[c] << " row " << i;
    }
  }
  EXPECT_THAT(direct.out, HasSubstr("solver=direct"));
}

TEST(FrfDirectCli, DirectSolverAgreesWithTheModalExtensibleRing) {
  expect_direct_matches_modal(" --damping 0");
}

TEST(FrfDirectCli, DampedDirectSolverAgreesWithTheModalLocalDampingModel) {
  // the direct solver's default damping model is local, the modal's must be asked for
  const std::string common = " --freq-unit rad/s --freq 20:200:4:lin --functions H22 --format csv";
  const auto direct_default = run_cli("frf --solver direct --grid 64 --damping 0.05" + common);
  const auto direct_local =
      run_cli("frf --solver direct --grid 64 --damping 0.05 --damping-model local" + common);
  ASSERT_EQ(direct_default.exit_code, 0) << direct_default.err;
  EXPECT_EQ(test::parse_csv(direct_default.out).rows, test::parse_csv(direct_local.out).rows);
  expect_direct_matches_modal(" --damping 0.05 --damping-model local --ring-damping 2e-6");
}

TEST(FrfDirectCli, FinitePatchFunctionsAreFiniteAndTheStaticStiffnessPositive) {
  const auto r = run_cli(
      "frf --solver direct --grid 360 --contact-patch -12,12 --freq 0.5:0.5:1 --format csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto t = test::parse_csv(r.out);
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_GT(t.num(0, "patch_Fz_re"), 0.0);  // the road pushes the fixed axle up
  EXPECT_NEAR(t.num(0, "patch_Z_re"), -1.0, 0.05);  // free axle follows the road (W is down)
}

struct BadDirect {
  std::string args;
  std::string message;
};
class FrfDirectCliBadInput : public ::testing::TestWithParam<BadDirect> {};

TEST_P(FrfDirectCliBadInput, ExitsWithCode2AndSaysWhy) {
  const auto r = run_cli(GetParam().args);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr(GetParam().message));
}

INSTANTIATE_TEST_SUITE_P(
    Options, FrfDirectCliBadInput,
    ::testing::Values(
        BadDirect{"frf --solver fem", "--solver 'fem' is not one of: modal, direct"},
        BadDirect{"frf --solver direct --ring inextensible", "extensible ring"},
        BadDirect{"frf --solver direct --damping-model thesis", "thesis damping"},
        BadDirect{"frf --solver direct --damping-model relative", "use --damping-model local"},
        BadDirect{"frf --damping-model local", "extensible ring only"},
        BadDirect{"frf --ring extensible --ring-damping 1e-5", "applies to damping model local"},
        BadDirect{"frf --solver direct --damping-model thesis --damping 0 --ring-damping 1e-5",
                  "--ring-damping applies to --damping-model local only"},
        BadDirect{"frf --solver direct --modes 50", "--modes applies to --solver modal only"},
        BadDirect{"frf --solver direct --points 0,-90", "--points applies to --solver modal"},
        BadDirect{"frf --solver direct --contact-patch auto", "needs --deflection"},
        BadDirect{"frf --solver direct --contact-patch 5", "PHI_F,PHI_R"},
        BadDirect{"frf --solver direct --contact-patch -5,5 --functions H22",
                  "not a finite-patch function"},
        BadDirect{"frf --solver direct --functions T11", "not available with --solver direct"},
        BadDirect{"frf --contact-patch -5,5", "--contact-patch applies to --solver direct only"}));

}  // namespace
}  // namespace ringtire
