// The contact sweep quantities (sweeps/quantity_contact.cc): contact_profile and
// contact_amplitudes reproduce solver/include/ringtire/contact.h called directly, bitwise, at every sweep point;
// their grids, layouts and failures behave as docs/sweeps.md says; the example specs run.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include <ringtire/contact.h>
#include <ringtire/sweep/memory.h>
#include <ringtire/sweep/quantity.h>
#include <ringtire/sweep/spec.h>

namespace ringtire::sweeps {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
// Grid angles computed by another (algebraically equal) formula agree to rounding: a few ulps of
// 180 deg.
constexpr double kTolAngleDeg = 1e-12;

SweepResult run(const std::string& text, int threads = 2) {
  return run_in_memory(parse_sweep_spec(text, "test.toml"), threads);
}

std::string error_of(const std::string& text) {
  try {
    const SweepSpec s = parse_sweep_spec(text, "test.toml");
    build_quantities(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

ContactOptions options(int N, double Omega_rad_s) {
  ContactOptions o;
  o.n_modes = N;
  o.Omega_rad_s = Omega_rad_s;
  return o;
}

TEST(ContactProfileQuantity, EqualsTheContactSolverCalledDirectlyAtEveryPointOrderAndAngle) {
  const SweepResult r = run(R"(
[base.set]
lambda = 0.1
[[axis]]
param = "Omega"
values = [0.0, 150.0]
[[quantity]]
kind = "contact_profile"
d0 = 0.015
modes = [10, 24]
points = 9
from = -30.0
to = 30.0
)");
  const auto& q = r.dataset("q");
  const auto& w = r.dataset("w");
  const auto& v = r.dataset("v");
  const auto& phi = r.dataset("phi");
  ASSERT_EQ(q.entries, 2u * 9u);
  EXPECT_EQ(q.unit, "N/m");
  EXPECT_EQ(w.unit, "m");
  EXPECT_EQ(phi.unit, "deg");
  EXPECT_EQ(q.columns.front(), "N=10 i=0 phi=-30 deg");
  EXPECT_EQ(q.columns.back(), "N=24 i=8 phi=30 deg");
  TireParams p = preset("bohm");
  p.lambda = 0.1;
  const int orders[] = {10, 24};
  for (std::size_t pt = 0; pt < 2; ++pt) {
    EXPECT_EQ(q.status[pt], 0);
    for (std::size_t k = 0; k < 2; ++k) {
      const ContactSolution s =
          solve_contact_deflection(p, options(orders[k], r.axis(pt, 0)), 0.015);
      ASSERT_EQ(s.status, ContactStatus::converged);
      for (std::size_t i = 0; i < 9; ++i) {
        const std::size_t e = k * 9 + i;
        const double phi_deg = phi.at(pt, e);
        EXPECT_NEAR(phi_deg, -30.0 + 7.5 * static_cast<double>(i), kTolAngleDeg);
        const double a = phi_deg / kDeg;
        EXPECT_EQ(q.at(pt, e), contact_pressure_N_per_m(s, a)) << "point " << pt << " e " << e;
        EXPECT_EQ(w.at(pt, e), radial_displacement_m(s.modal, s.coefficients, a));
        EXPECT_EQ(v.at(pt, e), tangential_displacement_m(s.modal, s.coefficients, a));
      }
    }
  }
}

TEST(ContactProfileQuantity, GivenALoadEqualsSolveContactLoad) {
  const SweepResult r = run(R"(
[model]
Omega = 100.0
[[quantity]]
kind = "contact_profile"
name = "load"
Fz = 3000.0
modes = 30
points = 5
from = -10.0
to = 10.0
)");
  const auto& w = r.dataset("load_w");
  const auto& phi = r.dataset("load_phi");
  const ContactSolution s = solve_contact_load(preset("bohm"), options(30, 100.0), 3000.0);
  ASSERT_EQ(s.status, ContactStatus::converged);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(w.at(0, i), radial_displacement_m(s.modal, s.coefficients, phi.at(0, i) / kDeg));
  }
}

TEST(ContactProfileQuantity, PatchSpanCoversTheUnionOfThePatchesOfAllOrdersWithTheMargin) {
  const SweepResult r = run(R"(
[model]
Omega = 100.0
[[quantity]]
kind = "contact_profile"
d0 = 0.02
modes = [6, 40]
points = 41
span = "patch"
margin = 0.5
)");
  const auto& q = r.dataset("q");
  const auto& phi = r.dataset("phi");
  EXPECT_EQ(q.columns.front(), "N=6 i=0");
  double lo = 0.0, hi = 0.0;
  for (int N : {6, 40}) {
    const ContactSolution s = solve_contact_deflection(preset("bohm"), options(N, 100.0), 0.02);
    lo = std::min(lo, s.phi_f_rad * kDeg);
    hi = std::max(hi, s.phi_r_rad * kDeg);
  }
  EXPECT_NEAR(phi.at(0, 0), lo - 0.5, kTolAngleDeg);
  EXPECT_NEAR(phi.at(0, 40), hi + 0.5, kTolAngleDeg);
  EXPECT_EQ(phi.at(0, 41), phi.at(0, 0));  // the same grid for every N
  for (std::size_t k = 0; k < 2; ++k) {
    // no pressure outside the patches, pressure at the centre
    EXPECT_EQ(q.at(0, k * 41), 0.0);
    EXPECT_EQ(q.at(0, k * 41 + 40), 0.0);
    EXPECT_GT(q.at(0, k * 41 + 20), 0.0);
  }
}

TEST(ContactProfileQuantity, TheDefaultGridIsTheWholeRingWithBothEnds) {
  const SweepResult r = run(R"(
[[quantity]]
kind = "contact_profile"
d0 = 0.01
modes = 12
)");
  const auto& phi = r.dataset("phi");
  ASSERT_EQ(phi.entries, 361u);
  EXPECT_EQ(phi.at(0, 0), -180.0);
  EXPECT_EQ(phi.at(0, 180), 0.0);
  EXPECT_EQ(phi.at(0, 360), 180.0);
  // w is 2 pi periodic: the two ends are the same point of the ring
  constexpr double kTolPeriodic = 1e-12;  // relative to the largest displacement
  const auto& w = r.dataset("w");
  double wmax = 0.0;
  for (std::size_t i = 0; i < 361; ++i) wmax = std::max(wmax, std::abs(w.at(0, i)));
  EXPECT_NEAR(w.at(0, 0), w.at(0, 360), kTolPeriodic * wmax);
}

TEST(ContactProfileQuantity, IsTheSameForOneAndTwoThreads) {
  const std::string spec = R"(
[[axis]]
param = "lambda"
values = [0.0, 0.1, 0.2]
[[quantity]]
kind = "contact_profile"
d0 = 0.02
modes = [8, 16, 24]
points = 21
from = -20.0
to = 20.0
)";
  const SweepResult a = run(spec, 1);
  const SweepResult b = run(spec, 2);
  for (const char* name : {"q", "w", "v", "phi"}) {
    EXPECT_EQ(a.dataset(name).values, b.dataset(name).values) << name;
  }
}

TEST(ContactProfileQuantity, ANonConvergingPointIsAFailedStatusNotAnAbort) {
  // 5e5 N on a passenger-car tire: no contact angle below pi/2 carries it
  const SweepResult r = run(R"(
[[axis]]
param = "Omega"
values = [0.0, 100.0]
[[quantity]]
kind = "contact_profile"
Fz = 5e5
modes = 10
points = 3
)");
  const auto& q = r.dataset("q");
  EXPECT_EQ(q.status, (std::vector<std::uint8_t>{2, 2}));
  EXPECT_TRUE(std::isnan(q.at(0, 0)));
}

TEST(ContactProfileQuantity, TheCircleSpanIsTheSolversProfileOfTheWholeRing) {
  // span = "circle": contact_profile(s, points) on [-pi, pi), bitwise, its angles [rad] as the
  // datasets' coordinates.
  const SweepResult r = run(R"(
[[axis]]
param = "Omega"
values = [0.0, 50.0]
[[quantity]]
kind = "contact_profile"
d0 = 0.015
modes = 40
points = 90
span = "circle"
)");
  for (std::size_t p = 0; p < r.points; ++p) {
    const ContactSolution s =
        solve_contact_deflection(preset("bohm"), options(40, r.axis(p, 0)), 0.015);
    const ContactProfile ref = contact_profile(s, 90);
    ASSERT_EQ(r.dataset("q").entries, ref.phi_rad.size());
    for (std::size_t i = 0; i < ref.phi_rad.size(); ++i) {
      EXPECT_EQ(r.dataset("q").coordinates[i], ref.phi_rad[i]);
      EXPECT_EQ(r.dataset("q").at(p, i), ref.q_N_per_m[i]);
      EXPECT_EQ(r.dataset("w").at(p, i), ref.w_m[i]);
      EXPECT_EQ(r.dataset("v").at(p, i), ref.v_m[i]);
    }
  }
}

TEST(ContactQuantity, DiagnosticsAreTheSolversAndItsWordsArriveAsNotes) {
  // diagnostics = true: the tread check and the iteration counts and residuals of Section 5.5,
  // bitwise; a soft tread (k2 = 1e3 N/m^2) violates (5.14), which the solver warns about, and
  // 5e5 N has no contact solution, which the solver says why: both are notes of the point.
  const SweepResult r = run(R"(
[[axis]]
param = "k2"
values = [1e3, 3e6]
[[quantity]]
kind = "contact"
d0 = 0.02
modes = 30
diagnostics = true
)");
  for (std::size_t p = 0; p < r.points; ++p) {
    TireParams tire = preset("bohm");
    tire.k2 = r.axis(p, 0);
    const ContactSolution s = solve_contact_deflection(tire, options(30, 0.0), 0.02);
    EXPECT_EQ(r.dataset("kappa_max").at(p, 0), s.tread.kappa_max_m);
    EXPECT_EQ(r.dataset("tread_ok").at(p, 0), s.tread.ok ? 1.0 : 0.0);
    EXPECT_EQ(r.dataset("rear_iterations").at(p, 0), s.rear.iterations);
    EXPECT_EQ(r.dataset("rear_residual").at(p, 0), s.rear.residual);
    EXPECT_EQ(r.dataset("front_iterations").at(p, 0), s.front.iterations);
    EXPECT_EQ(r.dataset("front_iterations_total").at(p, 0), s.front_iterations_total);
    EXPECT_EQ(r.dataset("front_residual").at(p, 0), s.front.residual);
    std::vector<std::string> expected;
    for (const auto& w : s.warnings) expected.push_back("warning: " + w);
    EXPECT_EQ(r.dataset("phi_f").notes[p], expected);
    EXPECT_EQ(r.dataset("Fz").notes[p], expected);  // every dataset of the quantity
  }
  EXPECT_EQ(r.dataset("tread_ok").at(0, 0), 0.0);  // the soft tread does violate (5.14)
  EXPECT_FALSE(r.dataset("phi_f").notes[0].empty());

  const SweepResult failed = run("[[quantity]]\nkind = \"contact\"\nFz = [5e5]\nmodes = 10\n");
  const ContactSolution s = solve_contact_load(preset("bohm"), options(10, 0.0), 5e5);
  ASSERT_NE(s.status, ContactStatus::converged);
  EXPECT_EQ(failed.dataset("phi_f").status[0], 2);
  EXPECT_EQ(
      failed.dataset("phi_f").notes[0],
      std::vector<std::string>{"failed (" + std::string(to_string(s.status)) + "): " + s.message});
}

TEST(ContactProfileQuantity, RejectsBadOptionsNamingTheKey) {
  const std::string head = "[[quantity]]\nkind = \"contact_profile\"\n";
  EXPECT_NE(error_of(head + "d0 = 0.01\nFz = 100.0\n").find("either d0"), std::string::npos);
  EXPECT_NE(error_of(head + "d0 = [0.01, 0.02]\n").find("d0 must be a single value"),
            std::string::npos);
  EXPECT_NE(error_of(head + "d0 = 0.01\nfrom = 10.0\nto = -10.0\n").find("from = 10"),
            std::string::npos);
  EXPECT_NE(error_of(head + "d0 = 0.01\nto = 200.0\n").find("to = 200 deg is out of range"),
            std::string::npos);
  EXPECT_NE(error_of(head + "d0 = 0.01\nspan = \"patch\"\nfrom = -5.0\n").find("from/to"),
            std::string::npos);
  EXPECT_NE(error_of(head + "d0 = 0.01\nmargin = 2.0\n").find("margin is for span"),
            std::string::npos);
  EXPECT_NE(error_of(head + "d0 = 0.01\nspan = \"edge\"\n").find("span = 'edge'"),
            std::string::npos);
  EXPECT_NE(error_of(head + "d0 = 0.01\nmodes = [10, 900]\n").find("modes = 900"),
            std::string::npos);
  EXPECT_NE(error_of(head + "d0 = 0.01\npoints = 1\n").find("points = 1"), std::string::npos);
  EXPECT_NE(error_of(head + "d0 = -0.01\n").find("d0 = -0.01"), std::string::npos);
}

TEST(ContactAmplitudesQuantity, EqualsTheConcentratedLoadResponseCalledDirectly) {
  const SweepResult r = run(R"(
[base.set]
lambda = 0.1
[[axis]]
param = "Omega"
values = [0.0, 100.0]
[[quantity]]
kind = "contact_amplitudes"
modes = 20
)");
  const auto& a = r.dataset("A_abs");
  const auto& ap = r.dataset("A_prime");
  const auto& g = r.dataset("gamma");
  ASSERT_EQ(a.entries, 21u);
  EXPECT_EQ(a.columns.front(), "n=0");
  EXPECT_EQ(a.columns.back(), "n=20");
  EXPECT_EQ(g.unit, "rad");
  TireParams p = preset("bohm");
  p.lambda = 0.1;
  for (std::size_t pt = 0; pt < 2; ++pt) {
    const ModalResponse m = concentrated_load_response(p, options(20, r.axis(pt, 0)));
    EXPECT_EQ(a.at(pt, 0), 0.0);
    EXPECT_EQ(g.at(pt, 0), 0.0);
    for (int n = 1; n <= 20; ++n) {
      const auto e = static_cast<std::size_t>(n);
      EXPECT_EQ(a.at(pt, e), m.A_abs_m2_per_N(n));
      EXPECT_EQ(ap.at(pt, e), m.A_prime_m2_per_N[e]);
      EXPECT_EQ(g.at(pt, e), m.gamma_rad(n));
      // Eq. (5.7): |A_n| = |A'_n| / n, a second reading of the same numbers
      constexpr double kTolRelative = 1e-15;
      EXPECT_NEAR(a.at(pt, e) * n / std::abs(ap.at(pt, e)), 1.0, kTolRelative);
    }
  }
  // At rest D_n is real and positive (Eq. 5.8 with Omega = 0): no phase lag.
  for (std::size_t e = 1; e <= 20; ++e) EXPECT_EQ(g.at(0, e), 0.0);
  // Rolling with damping the response lags behind the load: 0 < n gamma_n < pi.
  for (std::size_t e = 1; e <= 20; ++e) EXPECT_GT(g.at(1, e), 0.0);
}

TEST(ContactAmplitudesQuantity, RejectsAnOutOfRangeModeCount) {
  EXPECT_NE(error_of("[[quantity]]\nkind = \"contact_amplitudes\"\nmodes = 1\n").find("modes = 1"),
            std::string::npos);
  EXPECT_NE(error_of("[[quantity]]\nkind = \"contact_amplitudes\"\nd0 = 0.01\n")
                .find("unknown key 'd0'"),
            std::string::npos);
}

std::string read_example(const std::string& name) {
  std::ifstream in(std::string(RINGTIRE_SOURCE_DIR) + "/sweeps/examples/" + name);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(ContactExampleSpecs, AreValidAndBuildTheirQuantities) {
  for (const char* name : {"contact_profile_convergence.toml", "contact_pressure_vs_speed.toml",
                           "contact_vs_deflection.toml"}) {
    const std::string text = read_example(name);
    ASSERT_FALSE(text.empty()) << name;
    const SweepSpec s = parse_sweep_spec(text, name);
    EXPECT_FALSE(build_quantities(s).empty()) << name;
  }
}

}  // namespace
}  // namespace ringtire::sweeps
