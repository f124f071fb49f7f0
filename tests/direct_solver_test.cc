// The direct solver's machinery: symbolic analysis once per system, numeric failure as a status,
// misuse as InputError naming the option.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>
#include <string>

#include <ringtire/direct.h>

namespace ringtire {
namespace {

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(DirectSolver, SymbolicAnalysisIsDoneOncePerSystemAndReusedAcrossFrequencies) {
  const TireParams p = preset("bohm");
  DirectOptions opt;
  opt.grid = 180;
  opt.Omega_rad_s = 80.0;
  opt.damping = relative_damping(p);
  DirectWorkspace ws(std::make_shared<const DirectModel>(p, opt));
  constexpr int kPoints = 25;
  for (int k = 0; k < kPoints; ++k) {
    const DirectPoint pt = evaluate_point_contact(ws, 10.0 + 40.0 * k);
    ASSERT_TRUE(pt.free_status.ok() && pt.contact_status.ok() && pt.case2_status.ok());
  }
  for (DirectSystem* s : {&ws.free_system(), &ws.contact_system(), &ws.case2_system()}) {
    EXPECT_EQ(s->symbolic_count(), 1);
    EXPECT_EQ(s->numeric_count(), kPoints);  // one numeric factorization per frequency
  }
  // a selection skips the factorizations of the groups not asked for
  DirectSelection only_free;
  only_free.contact = false;
  only_free.case2 = false;
  evaluate_point_contact(ws, 123.0, only_free);
  EXPECT_EQ(ws.free_system().numeric_count(), kPoints + 1);
  EXPECT_EQ(ws.contact_system().numeric_count(), kPoints);
}

TEST(DirectSolver, AnUndampedRigidBodyPointIsASingularStatusNotAnAbort) {
  // omega = 0 without damping: the free system has the rigid rotation and translations as exact
  // null vectors (the stencils are exact on the harmonics 0 and 1).
  const TireParams p = preset("bohm");
  DirectOptions opt;
  opt.grid = 360;
  DirectWorkspace ws(std::make_shared<const DirectModel>(p, opt));
  DirectPoint pt;
  ASSERT_NO_THROW(pt = evaluate_point_contact(ws, 0.0));
  EXPECT_EQ(pt.free_status.factor, FactorStatus::singular);
  EXPECT_TRUE(std::isnan(pt.H[3][3].real()));
  // the constrained systems are regular there: V = W = 0 at G holds ring and wheel
  EXPECT_TRUE(pt.contact_status.ok());
  EXPECT_TRUE(pt.case2_status.ok());
  // and the free system is regular again at a finite frequency
  EXPECT_TRUE(evaluate_point_contact(ws, 50.0).free_status.ok());
}

TEST(DirectSolver, TheFreeWheelTendsToTheRigidBodyAtLowFrequency) {
  // With the relative damping (no dampers to ground) the free H44 tends to -1/(M omega^2),
  // M = m + 2 pi R rhoA: the exact null vectors of the rigid translation make this hold on any
  // grid. At 2 rad/s the sidewall resonance (~ 400 rad/s) corrects it by (2/400)^2 ~ 2.5e-5.
  constexpr double kTolRigid = 1e-4;
  const TireParams p = preset("bohm");
  DirectOptions opt;
  opt.grid = 180;
  opt.damping = relative_damping(p);
  DirectWorkspace ws(std::make_shared<const DirectModel>(p, opt));
  const double w = 2.0;
  const DirectPoint pt = evaluate_point_contact(ws, w);
  ASSERT_TRUE(pt.free_status.ok());
  const double M = p.m + p.ring_mass_kg();
  EXPECT_NEAR(pt.H[3][3].real(), -1.0 / (M * w * w), kTolRigid / (M * w * w));
}

TEST(DirectSolver, InvalidOptionsNameTheOptionAndTheAllowedRange) {
  const TireParams p = preset("bohm");
  DirectOptions opt;
  opt.grid = 8;
  EXPECT_NE(message_of([&] { DirectModel m(p, opt); }).find("'grid'"), std::string::npos);
  opt.grid = 64;
  opt.order = 3;
  EXPECT_NE(message_of([&] { DirectModel m(p, opt); }).find("'order'"), std::string::npos);
  opt.order = 2;
  opt.damping.c_w = -1.0;
  EXPECT_NE(message_of([&] { DirectModel m(p, opt); }).find("c_w"), std::string::npos);
  opt.damping.c_w = 0.0;
  ContactPatch patch;
  patch.phi_f_rad = 0.1;
  patch.phi_r_rad = 0.2;
  EXPECT_NE(message_of([&] { DirectModel m(p, opt, patch); }).find("contact-patch"),
            std::string::npos);
  EXPECT_NE(message_of([&] { DirectWorkspace ws(std::make_shared<const DirectModel>(p, opt));
                             direct_function(evaluate_point_contact(ws, 10.0), "H99"); })
                .find("unknown function 'H99'"),
            std::string::npos);
  EXPECT_NE(message_of([&] { PatchWorkspace ws(std::make_shared<const DirectModel>(p, opt)); })
                .find("contact patch"),
            std::string::npos);
}

}  // namespace
}  // namespace ringtire
