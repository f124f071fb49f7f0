// The sweep engine's frf quantity with solver = "direct": the values of solver/include/ringtire/direct.h called
// directly (same model, same grid), a singular point as a status, and clear errors for the
// options that the direct solver does not take.
#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include <cmath>
#include <algorithm>
#include <memory>
#include <numbers>
#include <string>

#include <ringtire/direct.h>
#include <ringtire/sweep/memory.h>
#include <ringtire/sweep/spec.h>

namespace ringtire::sweeps {
namespace {

using ::testing::HasSubstr;

constexpr const char* kSpec = R"(
[model]
ring = "extensible"
damping = "local"
[[axis]]
param = "Omega"
values = [0.0, 80.0]
[[axis]]
param = "lambda"
values = [0.0, 0.04]
[frequency]
unit = "rad/s"
lin = { from = 40, to = 400, count = 11 }
[[quantity]]
kind = "frf"
solver = "direct"
grid = 120
functions = ["H22", "H44", "Ha1", "Hb1", "Hg3"]
)";

TEST(SweepDirect, FrfWithTheDirectSolverEqualsTheDirectSolverCalledDirectly) {
  // The same model on the same grid: only the order of floating-point operations could differ,
  // and it does not (the engine calls the same functions); round-off margin.
  constexpr double kTolSame = 1e-12;
  const SweepSpec spec = parse_sweep_spec(kSpec, "direct.toml");
  const SweepResult r = run_in_memory(spec, 2);
  ASSERT_EQ(r.points, 4u);
  const std::size_t iO = r.axis_index("Omega"), il = r.axis_index("lambda");
  for (std::size_t p = 0; p < r.points; ++p) {
    TireParams params = spec.base;
    params.lambda = r.axis(p, il);
    DirectOptions o;
    o.grid = 120;
    o.Omega_rad_s = r.axis(p, iO);
    o.damping = relative_damping(params);
    DirectWorkspace ws(std::make_shared<const DirectModel>(params, o));
    for (std::size_t k = 0; k < r.frequencies_rad_s.size(); ++k) {
      const DirectPoint pt = evaluate_point_contact(ws, r.frequencies_rad_s[k]);
      for (const char* n : {"H22", "H44", "Ha1", "Hb1", "Hg3"}) {
        const ResultDataset& d = r.dataset(n);
        const std::complex<double> ref = direct_function(pt, n);
        const std::complex<double> got{d.re(p, k), d.im(p, k)};
        EXPECT_LE(std::abs(got - ref), kTolSame * std::abs(ref)) << n << " point " << p;
      }
    }
  }
}

TEST(SweepDirect, TheRingsKelvinVoigtDampingReachesTheDirectSolver) {
  // [model] ring_damping = beta must be the direct model's damping.beta, for the point-contact
  // functions and for the finite patch; a beta that is dropped changes the values by far more
  // than the round-off margin (checked below: more than kBetaEffect near the resonances).
  constexpr double kTolSame = 1e-12;
  constexpr double kBetaEffect = 1e-3;
  constexpr double kBeta = 2e-4;  // [s]
  const SweepSpec spec = parse_sweep_spec(R"(
[base]
set = { lambda = 0.02 }
[model]
ring = "extensible"
damping = "local"
ring_damping = 2e-4
[frequency]
unit = "rad/s"
lin = { from = 200, to = 1200, count = 6 }
[[quantity]]
kind = "frf"
solver = "direct"
grid = 96
functions = ["H22", "Hb1"]
[[quantity]]
kind = "frf_patch"
name = "patch"
grid = 96
patch = "-6,6"
function = "Fz"
)",
                                          "beta.toml");
  const SweepResult r = run_in_memory(spec, 2);
  DirectOptions o;
  o.grid = 96;
  o.damping = relative_damping(spec.base);
  o.damping.beta = kBeta;
  DirectOptions undamped_ring = o;
  undamped_ring.damping.beta = 0.0;
  DirectWorkspace ws(std::make_shared<const DirectModel>(spec.base, o));
  DirectWorkspace ws0(std::make_shared<const DirectModel>(spec.base, undamped_ring));
  double largest_effect = 0.0;
  for (std::size_t k = 0; k < r.frequencies_rad_s.size(); ++k) {
    const double w = r.frequencies_rad_s[k];
    const DirectPoint pt = evaluate_point_contact(ws, w);
    const DirectPoint pt0 = evaluate_point_contact(ws0, w);
    for (const char* n : {"H22", "Hb1"}) {
      const std::complex<double> ref = direct_function(pt, n);
      const std::complex<double> got{r.dataset(n).re(0, k), r.dataset(n).im(0, k)};
      EXPECT_LE(std::abs(got - ref), kTolSame * std::abs(ref)) << n << " omega " << w;
      largest_effect =
          std::max(largest_effect, std::abs(direct_function(pt0, n) - ref) / std::abs(ref));
    }
  }
  EXPECT_GT(largest_effect, kBetaEffect);

  ContactPatch c;
  c.phi_f_rad = -6.0 * std::numbers::pi / 180.0;
  c.phi_r_rad = 6.0 * std::numbers::pi / 180.0;
  c.k2 = c.kt = spec.base.k2;
  PatchWorkspace pws(std::make_shared<const DirectModel>(spec.base, o, c));
  for (std::size_t k = 0; k < r.frequencies_rad_s.size(); ++k) {
    const PatchPoint pt = evaluate_patch(pws, r.frequencies_rad_s[k]);
    const std::complex<double> ref = pt.Fz;
    const std::complex<double> got{r.dataset("patch_Fz").re(0, k), r.dataset("patch_Fz").im(0, k)};
    EXPECT_LE(std::abs(got - ref), kTolSame * std::abs(ref)) << "Fz omega " << k;
  }
}

TEST(SweepDirect, UndampedFreeWheelAtZeroFrequencyIsASingularStatusNotAnAbort) {
  // omega = 0 undamped: the free system has the rigid-body modes of the wheel (Theta_r, X, Z)
  const std::string spec_text = R"(
[model]
ring = "extensible"
damping = "local"
[base.set]
lambda = 0.0
[frequency]
unit = "rad/s"
values = [0.0, 100.0]
[[quantity]]
kind = "frf"
solver = "direct"
grid = 64
function = "H44"
)";
  const SweepResult r = run_in_memory(parse_sweep_spec(spec_text, "s.toml"), 1);
  const ResultDataset& d = r.dataset("H44");
  EXPECT_EQ(d.status.at(0), static_cast<std::uint8_t>(Status::singular));
  EXPECT_TRUE(std::isnan(d.re(0, 0)));
  EXPECT_TRUE(std::isfinite(d.re(0, 1)));
}

struct BadSpec {
  std::string model, quantity, message;
};
class SweepDirectBadSpec : public ::testing::TestWithParam<BadSpec> {};

TEST_P(SweepDirectBadSpec, IsAnInputErrorThatSaysWhy) {
  const std::string text = "[model]\n" + GetParam().model +
                           "\n[frequency]\nunit = \"rad/s\"\nvalues = [10.0]\n[[quantity]]\n"
                           "kind = \"frf\"\nfunction = \"H22\"\n" + GetParam().quantity + "\n";
  try {
    run_in_memory(parse_sweep_spec(text, "bad.toml"), 1);
    FAIL() << "accepted: " << text;
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(GetParam().message));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Options, SweepDirectBadSpec,
    ::testing::Values(
        BadSpec{"damping = \"local\"", "solver = \"direct\"", "extensible ring"},
        BadSpec{"ring = \"extensible\"", "solver = \"direct\"", "damping = \"local\""},
        BadSpec{"ring = \"extensible\"\ndamping = \"local\"", "solver = \"direct\"\ngrid = 8",
                "grid = 8 is out of range: allowed [16, 2000000]"},
        BadSpec{"ring = \"extensible\"\ndamping = \"local\"", "solver = \"fem\"",
                "solver = 'fem' is not one of: modal, direct"},
        BadSpec{"ring = \"extensible\"", "grid = 360", "applies to solver = \"direct\" only"},
        BadSpec{"ring = \"extensible\"\ndamping = \"local\"",
                "solver = \"direct\"\npoints = \"0,-90\"", "points applies to solver"},
        BadSpec{"damping = \"local\"", "", "extensible ring only"}));

}  // namespace
}  // namespace ringtire::sweeps
