// `ringtire contact`: the CLI contract (JSON keys, the profile file, input errors).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include <ringtire/contact.h>
#include "tests/test_support.h"

namespace ringtire {
namespace {

using ::testing::HasSubstr;

TEST(ContactCli, JsonReportsTheAnglesForcesAndDeflectionOfTheSolver) {
  const test::RunResult r =
      test::run_cli("contact --deflection 0.02 --speed 100 --damping 0.1 --modes 40 --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  TireParams p = preset("bohm");
  p.lambda = 0.1;
  ContactOptions o;
  o.Omega_rad_s = 100.0;
  o.n_modes = 40;
  const ContactSolution s = solve_contact_deflection(p, o, 0.02);
  // JSON carries the doubles at full precision
  EXPECT_DOUBLE_EQ(j.at("phi_f_rad").get<double>(), s.phi_f_rad);
  EXPECT_DOUBLE_EQ(j.at("phi_r_rad").get<double>(), s.phi_r_rad);
  EXPECT_DOUBLE_EQ(j.at("Fz_N").get<double>(), s.Fz_N);
  EXPECT_DOUBLE_EQ(j.at("Fx_N").get<double>(), s.Fx_N);
  EXPECT_DOUBLE_EQ(j.at("d0_m").get<double>(), s.d0_m);
  EXPECT_NEAR(j.at("phi_r_deg").get<double>(), s.phi_r_rad * 180.0 / std::numbers::pi, 1e-12);
  EXPECT_EQ(j.at("rear_iterations").get<int>(), s.rear.iterations);
  EXPECT_EQ(j.at("status").get<std::string>(), "converged");
  EXPECT_EQ(j.at("provenance").at("settings").at("n_modes").get<std::string>(), "40");
}

TEST(ContactCli, EveryJsonValueAndWarningIsTheSolversBitForBit) {
  // A tread too thin for the deflection: the solver warns that (5.14) is violated.
  const test::RunResult r = test::run_cli(
      "contact --load 2500 --speed 40 --modes 30 --set tau=0.0004 --pressure-term omitted "
      "--format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  TireParams p = preset("bohm");
  p.tau = 0.0004;
  ContactOptions o;
  o.Omega_rad_s = 40.0;
  o.n_modes = 30;
  o.pressure = PressureTerm::omitted;
  const ContactSolution s = solve_contact_load(p, o, 2500.0);
  EXPECT_EQ(j.at("phi_f_rad").get<double>(), s.phi_f_rad);
  EXPECT_EQ(j.at("phi_r_deg").get<double>(), s.phi_r_rad * (180.0 / std::numbers::pi));
  EXPECT_EQ(j.at("contact_length_m").get<double>(), s.contact_length_m);
  EXPECT_EQ(j.at("d0_m").get<double>(), s.d0_m);
  EXPECT_EQ(j.at("Fz_N").get<double>(), s.Fz_N);
  EXPECT_EQ(j.at("Fx_N").get<double>(), s.Fx_N);
  EXPECT_EQ(j.at("kappa_max_m").get<double>(), s.tread.kappa_max_m);
  EXPECT_EQ(j.at("rear_iterations").get<int>(), s.rear.iterations);
  EXPECT_EQ(j.at("rear_residual").get<double>(), s.rear.residual);
  EXPECT_EQ(j.at("front_iterations").get<int>(), s.front.iterations);
  EXPECT_EQ(j.at("front_iterations_total").get<int>(), s.front_iterations_total);
  EXPECT_EQ(j.at("front_residual_m").get<double>(), s.front.residual);
  EXPECT_EQ(j.at("tread_constraint_ok").get<bool>(), s.tread.ok);
  ASSERT_FALSE(s.warnings.empty());
  EXPECT_EQ(j.at("warnings").get<std::vector<std::string>>(), s.warnings);
  for (const auto& w : s.warnings) EXPECT_THAT(r.err, HasSubstr("ringtire contact: warning: " + w));
}

TEST(ContactCli, ALoadWithoutAContactSolutionFailsWithTheSolversReason) {
  const test::RunResult r = test::run_cli("contact --load 5e5 --modes 10");
  EXPECT_EQ(r.exit_code, 1);
  ContactOptions o;
  o.n_modes = 10;
  const ContactSolution s = solve_contact_load(preset("bohm"), o, 5e5);
  ASSERT_NE(s.status, ContactStatus::converged);
  EXPECT_EQ(r.err, "ringtire contact: failed (" + std::string(to_string(s.status)) +
                       "): " + s.message + "\n");
}

TEST(ContactCli, ProfileFileHoldsThePressureAndDisplacementsAroundTheRing) {
  const std::string dir = test::temp_dir("contact-profile");
  const std::string file = dir + "/profile.csv";
  const test::RunResult r = test::run_cli("contact --preset fig-5-8 --deflection 0.04 --modes 40 "
                                          "--profile-points 360 --profile " + file);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  const test::CsvTable t = test::parse_csv(ss.str());
  ASSERT_EQ(t.header, (std::vector<std::string>{"phi_rad", "q_N_per_m", "w_m", "v_m"}));
  ASSERT_EQ(t.rows.size(), 360u);
  EXPECT_NEAR(t.num(0, "phi_rad"), -std::numbers::pi, 1e-11);  // CSV has 12 digits
  // pressure only on the patch, w inward under it
  int loaded = 0;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    if (t.num(i, "q_N_per_m") > 0.0) {
      ++loaded;
      EXPECT_LT(std::abs(t.num(i, "phi_rad")), 0.5);
      EXPECT_LT(t.num(i, "w_m"), 0.0);
    }
  }
  EXPECT_GT(loaded, 10);
  std::filesystem::remove_all(dir);
}

TEST(ContactCli, BadDeflectionFailsWithTheRangeAndWritesNoProfile) {
  const std::string dir = test::temp_dir("contact-bad");
  const std::string file = dir + "/profile.csv";
  for (const char* bad : {"0", "-0.01", "0.3"}) {
    const test::RunResult r =
        test::run_cli(std::string("contact --deflection ") + bad + " --profile " + file);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_THAT(r.err, HasSubstr("d0 = "));
    EXPECT_THAT(r.err, HasSubstr("allowed (0, 0.283) m"));
    EXPECT_FALSE(std::filesystem::exists(file));
  }
  std::filesystem::remove_all(dir);
}

TEST(ContactCli, NeedsExactlyOneOfDeflectionAndLoad) {
  for (const char* args : {"contact", "contact --deflection 0.02 --load 3000"}) {
    const test::RunResult r = test::run_cli(args);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_THAT(r.err, HasSubstr("exactly one of --deflection"));
  }
}

TEST(ContactCli, ViolatedTreadConstraintIsAWarningOnStderr) {
  const test::RunResult r = test::run_cli("contact --deflection 0.02 --modes 30 --set tau=0.0004");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("warning: constraint (5.14) violated"));
  EXPECT_THAT(r.out, HasSubstr("[constraint (5.14) violated, see warnings]"));
}

TEST(ContactCli, NonPositiveTreadStiffnessIsRejectedByName) {
  const test::RunResult r = test::run_cli("contact --deflection 0.02 --set k2=0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("'k2'"));
}

}  // namespace
}  // namespace ringtire
