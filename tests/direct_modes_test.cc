// The direct solver's undamped resonances (the zeros of its determinant) are the natural
// frequencies of `ringtire modes` (solver/include/ringtire/modes.h, Ch. 3) for the extensible ring, fixed and free
// wheel, in the non-rotating definition (Eq. 3.24).

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include <ringtire/direct.h>
#include <ringtire/modes.h>

namespace ringtire {
namespace {

// Fourth-order differences on M = 360 points resolve the orders n <= 8 to about 4e-6 relative
// ((n h)^4 / 90 with n h = 0.14, the leading error of the fourth-order stencils); the n = 0 roots
// are exact (constant fields). A window of +-2e-5 still separates the closest pair of roots
// (n = 1, fixed wheel: 526.19 and 526.24 rad/s at Omega = 30 rad/s).
constexpr double kTolFrequency = 2e-5;

double det_sign(DirectSystem& sys, double w) {
  sys.factorize(w);
  return std::copysign(1.0, sys.determinant().mantissa.real());
}

void check_wheel(WheelType wheel, double Omega) {
  const TireParams p = preset("bohm");
  DirectOptions opt;
  opt.grid = 360;
  opt.order = 4;
  opt.Omega_rad_s = Omega;
  auto model = std::make_shared<const DirectModel>(p, opt);
  const DirectDofs& d = model->dofs();
  std::vector<int> fixed;
  if (wheel == WheelType::fixed) fixed = {d.theta(), d.x(), d.z()};
  DirectSystem sys(model, fixed);

  ModeOptions mo;
  mo.ring = RingType::extensible;
  mo.wheel = wheel;
  mo.frame = Frame::nonrotating;
  int checked = 0;
  for (int n = 0; n <= 8; ++n) {
    for (const NaturalFrequency& f : natural_frequencies(p, mo, n, Omega)) {
      if (f.set == FrequencySet::rigid) continue;
      const double w = std::abs(f.omega_rad_s);
      // the flexural set below 1000 rad/s and the n = 0 extensional (breathing) root
      if (!((f.set == FrequencySet::low && w < 1000.0) || (f.set == FrequencySet::high && n == 0))) {
        continue;
      }
      // the undamped matrix is Hermitian, its determinant real: an odd number of zeros in the
      // window shows as a sign change
      EXPECT_NE(det_sign(sys, w * (1.0 - kTolFrequency)), det_sign(sys, w * (1.0 + kTolFrequency)))
          << "wheel " << to_string(wheel) << " n " << n << " " << to_string(f.set) << " "
          << to_string(f.branch) << " omega' " << f.omega_rad_s << " rad/s";
      ++checked;
    }
  }
  EXPECT_GE(checked, 12);
  EXPECT_EQ(sys.symbolic_count(), 1);
}

TEST(DirectModes, DeterminantZerosAreTheFixedWheelNaturalFrequencies) {
  check_wheel(WheelType::fixed, 30.0);
}

TEST(DirectModes, DeterminantZerosAreTheFreeWheelNaturalFrequencies) {
  check_wheel(WheelType::free, 30.0);
}

}  // namespace
}  // namespace ringtire
