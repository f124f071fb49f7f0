// The sweep engine's frf quantity with solver = "direct": the values of solver/include/ringtire/direct.h called
// directly (same model, same grid), a singular point as a status, and clear errors for the
// options that the direct solver does not take.
#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include <cmath>
#include <memory>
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
                "grid = 8 is out of range: allowed [16, 20000]"},
        BadSpec{"ring = \"extensible\"\ndamping = \"local\"", "solver = \"fem\"",
                "solver = 'fem' is not one of: modal, direct"},
        BadSpec{"ring = \"extensible\"", "grid = 360", "applies to solver = \"direct\" only"},
        BadSpec{"ring = \"extensible\"\ndamping = \"local\"",
                "solver = \"direct\"\npoints = \"0,-90\"", "points applies to solver"},
        BadSpec{"damping = \"local\"", "", "extensible ring only"}));

}  // namespace
}  // namespace ringtire::sweeps
