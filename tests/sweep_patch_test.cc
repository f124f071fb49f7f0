// The sweep engine's frf_patch quantity: the finite-patch functions of solver/include/ringtire/direct.h called
// directly (same model, same patch, same grid), a singular system as a status, and clear errors
// naming key and line for bad options.
#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>

#include <ringtire/direct.h>
#include <ringtire/sweep/memory.h>
#include <ringtire/sweep/spec.h>

namespace ringtire::sweeps {
namespace {

using ::testing::HasSubstr;
using cd = std::complex<double>;

// The same model on the same grid through the same functions: only round-off could differ.
constexpr double kTolSame = 1e-12;
constexpr double kPi = std::numbers::pi;

cd value(const ResultDataset& d, std::size_t point, std::size_t k) {
  return {d.re(point, k), d.im(point, k)};
}

cd patch_function(const PatchPoint& p, const std::string& name) {
  if (name == "Z") return p.Z;
  if (name == "X") return p.X;
  if (name == "Theta_r") return p.Theta_r;
  if (name == "Fz") return p.Fz;
  if (name == "Fx") return p.Fx;
  return p.Theta_fixed;
}

constexpr const char* kSpec = R"(
[model]
ring = "extensible"
damping = "local"
[[axis]]
param = "Omega"
values = [0.0, 60.0]
[[axis]]
param = "lambda"
values = [0.0, 0.04]
[frequency]
unit = "rad/s"
lin = { from = 20, to = 400, count = 7 }
[[quantity]]
kind = "frf_patch"
patch = "-8,6"
grid = 96
)";

TEST(SweepPatch, FrfPatchEqualsTheFinitePatchOfTheDirectSolverCalledDirectly) {
  const SweepSpec spec = parse_sweep_spec(kSpec, "patch.toml");
  const SweepResult r = run_in_memory(spec, 2);
  ASSERT_EQ(r.points, 4u);
  const std::size_t iO = r.axis_index("Omega"), il = r.axis_index("lambda");
  for (std::size_t p = 0; p < r.points; ++p) {
    TireParams params = spec.base;
    params.lambda = r.axis(p, il);
    DirectOptions o;
    o.grid = 96;
    o.Omega_rad_s = r.axis(p, iO);
    o.damping = relative_damping(params);
    ContactPatch c;  // as ringtire frf --contact-patch -8,6: k2 = kt = the tire's k2, tied
    c.phi_f_rad = -8.0 * kPi / 180.0;  // degrees to radians as the quantity converts them
    c.phi_r_rad = 6.0 * kPi / 180.0;
    c.k2 = params.k2;
    c.kt = params.k2;
    c.tangential_tied = true;
    PatchWorkspace ws(std::make_shared<const DirectModel>(params, o, c));
    for (std::size_t k = 0; k < r.frequencies_rad_s.size(); ++k) {
      const PatchPoint pt = evaluate_patch(ws, r.frequencies_rad_s[k]);
      for (const char* n : {"Z", "X", "Theta_r", "Fz", "Fx", "Theta_fixed"}) {
        const ResultDataset& d = r.dataset(n);
        EXPECT_EQ(d.status.at(p), 0);
        const cd ref = patch_function(pt, n);
        EXPECT_LE(std::abs(value(d, p, k) - ref), kTolSame * std::abs(ref)) << n << " point " << p;
      }
    }
  }
}

TEST(SweepPatch, ADeflectionGivesEachPointThePatchOfItsRollingContactAndMotionConverts) {
  // deflection = D0: the edges of the rolling-contact solution of each point's tire and speed
  // (contact_patch_from_deflection, as ringtire frf --contact-patch auto); motion = mobility:
  // j omega times the receptance, by the solver's patch_value.
  const SweepSpec spec = parse_sweep_spec(R"(
[model]
ring = "extensible"
damping = "local"
[[axis]]
param = "Omega"
values = [0.0, 40.0]
[[axis]]
param = "kw"
values = [6e5, 1.2e6]
[frequency]
unit = "rad/s"
lin = { from = 30, to = 600, count = 5 }
[[quantity]]
kind = "frf_patch"
name = "p"
deflection = 0.02
grid = 96
functions = ["Fz", "Z"]
motion = "mobility"
)",
                                          "deflection.toml");
  const SweepResult r = run_in_memory(spec, 2);
  ASSERT_EQ(r.points, 4u);
  const std::size_t iO = r.axis_index("Omega"), ik = r.axis_index("kw");
  double widest = 0.0, narrowest = 1.0;
  for (std::size_t p = 0; p < r.points; ++p) {
    TireParams params = spec.base;
    params.kw = r.axis(p, ik);
    DirectOptions o;
    o.grid = 96;
    o.Omega_rad_s = r.axis(p, iO);
    o.damping = relative_damping(params);
    const ContactPatch c = contact_patch_from_deflection(params, o.Omega_rad_s, 0.02);
    widest = std::max(widest, c.phi_r_rad - c.phi_f_rad);
    narrowest = std::min(narrowest, c.phi_r_rad - c.phi_f_rad);
    PatchWorkspace ws(std::make_shared<const DirectModel>(params, o, c));
    for (std::size_t k = 0; k < r.frequencies_rad_s.size(); ++k) {
      const PatchPoint pt = evaluate_patch(ws, r.frequencies_rad_s[k]);
      for (const char* n : {"Fz", "Z"}) {
        const cd ref = patch_value(pt, *find_patch_function(n), ringtire::Quantity::mobility);
        const ResultDataset& d = r.dataset(std::string("p_") + n);
        EXPECT_LE(std::abs(value(d, p, k) - ref), kTolSame * std::abs(ref)) << n << " point " << p;
      }
    }
  }
  EXPECT_GT(widest - narrowest, 1e-3);  // the patch does follow the tire: kw changes its length
  EXPECT_EQ(r.dataset("p_Fz").unit,
            patch_function_unit(*find_patch_function("Fz"), ringtire::Quantity::mobility));
}

TEST(SweepPatch, ADeflectionWithoutAContactSolutionIsAnInputErrorNamingD0) {
  try {
    run_in_memory(parse_sweep_spec("[model]\nring = \"extensible\"\ndamping = \"local\"\n"
                                   "[frequency]\nunit = \"rad/s\"\nvalues = [10.0]\n"
                                   "[[quantity]]\nkind = \"frf_patch\"\ndeflection = 0.5\n",
                                   "deep.toml"),
                  1);
    FAIL() << "accepted a deflection deeper than R + tau";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("d0"));
  }
}

TEST(SweepPatch, PatchCellsWithATotalTreadStiffnessEqualTheCentredPatchOfThoseCells) {
  const std::string text = R"(
[model]
ring = "extensible"
damping = "local"
[frequency]
unit = "rad/s"
values = [5.0, 150.0, 700.0]
[[quantity]]
kind = "frf_patch"
name = "stiff"
patch_cells = 3
total_tread_stiffness = 2e9
tangential_tread = "free"
grid = 90
functions = ["Fz", "Theta_fixed", "Z"]
)";
  const SweepSpec spec = parse_sweep_spec(text, "cells.toml");
  const SweepResult r = run_in_memory(spec, 1);
  const TireParams& params = spec.base;
  DirectOptions o;
  o.grid = 90;
  o.damping = relative_damping(params);
  const double h = 2.0 * kPi / 90;
  ContactPatch c;
  c.phi_f_rad = -1.5 * h;
  c.phi_r_rad = 1.5 * h;
  c.k2 = 2e9 / (params.R * 3 * h);  // k2 R L = 2e9 N/m over L = 3 h
  c.tangential_tied = false;
  PatchWorkspace ws(std::make_shared<const DirectModel>(params, o, c));
  EXPECT_THROW(r.dataset("stiff_X"), std::out_of_range);  // only the functions asked for
  for (std::size_t k = 0; k < r.frequencies_rad_s.size(); ++k) {
    const PatchPoint pt = evaluate_patch(ws, r.frequencies_rad_s[k]);
    for (const char* n : {"Fz", "Theta_fixed", "Z"}) {
      const cd ref = patch_function(pt, n);
      EXPECT_LE(std::abs(value(r.dataset(std::string("stiff_") + n), 0, k) - ref),
                kTolSame * std::abs(ref))
          << n;
    }
  }
}

TEST(SweepPatch, FreeTangentialTreadAtZeroFrequencyIsASingularStatusNotAnAbort) {
  // omega = 0 undamped with a free tangential tread: the wheel rotation is a rigid-body mode of
  // the free-axle system
  const std::string text = R"(
[model]
ring = "extensible"
damping = "local"
[base.set]
lambda = 0.0
[frequency]
unit = "rad/s"
values = [0.0, 100.0]
[[quantity]]
kind = "frf_patch"
patch = "-5,5"
tangential_tread = "free"
grid = 64
function = "Theta_r"
)";
  const SweepResult r = run_in_memory(parse_sweep_spec(text, "s.toml"), 1);
  const ResultDataset& d = r.dataset("Theta_r");
  EXPECT_EQ(d.status.at(0), static_cast<std::uint8_t>(Status::singular));
  EXPECT_TRUE(std::isnan(d.re(0, 0)));
  EXPECT_TRUE(std::isfinite(d.re(0, 1)));
}

struct BadSpec {
  std::string model, quantity, message;
};
class SweepPatchBadSpec : public ::testing::TestWithParam<BadSpec> {};

TEST_P(SweepPatchBadSpec, IsAnInputErrorNamingTheKeyAndLine) {
  const std::string text = "[model]\n" + GetParam().model +
                           "\n[frequency]\nunit = \"rad/s\"\nvalues = [10.0]\n[[quantity]]\n"
                           "kind = \"frf_patch\"\n" + GetParam().quantity + "\n";
  // the line of [[quantity]]: after [model], the model lines and the three of [frequency]
  const auto model_lines = std::count(GetParam().model.begin(), GetParam().model.end(), '\n') + 1;
  const std::string where = "bad.toml:" + std::to_string(model_lines + 5) +
                            ": quantity 'frf_patch' (kind frf_patch)";
  try {
    run_in_memory(parse_sweep_spec(text, "bad.toml"), 1);
    FAIL() << "accepted: " << text;
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(where));
    EXPECT_THAT(e.what(), HasSubstr(GetParam().message));
  }
}

constexpr const char* kOk = "ring = \"extensible\"\ndamping = \"local\"";

INSTANTIATE_TEST_SUITE_P(
    Options, SweepPatchBadSpec,
    ::testing::Values(
        BadSpec{"damping = \"local\"", "patch = \"-5,5\"", "set ring = \"extensible\""},
        BadSpec{"ring = \"extensible\"", "patch = \"-5,5\"", "damping = \"local\""},
        BadSpec{kOk, "", "give one of patch = \"PHI_F,PHI_R\""},
        BadSpec{kOk, "patch = \"-5,5\"\npatch_cells = 3", "give one of patch"},
        BadSpec{kOk, "patch = \"-5,5\"\ndeflection = 0.02", "and deflection = D0"},
        BadSpec{kOk, "deflection = -0.01",
                "deflection = -0.01 m is out of range: allowed (0, inf)"},
        BadSpec{kOk, "patch = \"-5,5\"\nmotion = \"velocity\"",
                "motion = 'velocity' is not one of: receptance, mobility, accelerance"},
        BadSpec{kOk, "patch = \"5,10\"", "patch = \"5,10\" deg is out of range"},
        BadSpec{kOk, "patch = \"-100,100\"", "at most 180 deg"},
        BadSpec{kOk, "patch = \"-5\"", "must be two angles \"PHI_F,PHI_R\" in degrees"},
        BadSpec{kOk, "patch = \"a,5\"", "must be two angles"},
        BadSpec{kOk, "patch_cells = 0", "patch_cells = 0 is out of range: allowed [1, 720]"},
        BadSpec{kOk, "patch = \"-5,5\"\nk2 = -1",
                "k2 = -1 N/m^2 is out of range: allowed (0, inf)"},
        BadSpec{kOk, "patch = \"-5,5\"\nkt = \"stiff\"", "kt: 'stiff' is not a single number"},
        BadSpec{kOk, "patch = \"-5,5\"\nk2 = 1e7\ntotal_tread_stiffness = 1e9",
                "give either total_tread_stiffness"},
        BadSpec{kOk, "patch = \"-5,5\"\ntangential_tread = \"free\"\nkt = 1e7",
                "kt applies to tangential_tread = \"tied\" only"},
        BadSpec{kOk, "patch = \"-5,5\"\ntangential_tread = \"glued\"",
                "tangential_tread = 'glued' is not one of: tied, free"},
        BadSpec{kOk, "patch = \"-5,5\"\nfunctions = [\"Fz\", \"Fy\"]",
                "function 'Fy' is not a finite-patch function; valid: Z, X, Theta_r, Fz, Fx, "
                "Theta_fixed"},
        BadSpec{kOk, "patch = \"-5,5\"\nsolver = \"direct\"", "unknown key 'solver'"},
        BadSpec{kOk, "patch = \"-5,5\"\ngrid = 8",
                "grid = 8 is out of range: allowed [16, 2000000]"}));

}  // namespace
}  // namespace ringtire::sweeps
