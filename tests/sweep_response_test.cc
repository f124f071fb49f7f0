// Scalar responses of a transfer function (sweeps/peaks.h, the frf_peaks refine = "model" and
// frf_band_rms quantities): against the closed forms of a single-DOF oscillator, and on the ring
// model against brute-force sampling of the function on fine grids.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include <ringtire/frf_functions.h>
#include <ringtire/sweep/memory.h>
#include <ringtire/sweep/spec.h>
#include "sweeps/peaks.h"

namespace ringtire {
namespace {

using sweeps::band_rms;
using sweeps::extremum_indices;
using sweeps::kExtremumRelTol;
using sweeps::MagnitudeFn;
using sweeps::refine_extremum;
using sweeps::RefinedExtremum;

// The single-DOF oscillator H = 1 / (k - m w^2 + j c w).
constexpr double kK = 1e4;      // [N/m]
constexpr double kM = 1.0;      // [kg]
constexpr double kZeta = 0.02;  // damping ratio [-]
const double kWn = std::sqrt(kK / kM);
const double kC = 2.0 * kZeta * std::sqrt(kK * kM);

double sdof(double w) { return 1.0 / std::abs(std::complex<double>(kK - kM * w * w, kC * w)); }

// The vertex of |H| is found to kExtremumRelTol in omega; |H| there is flat to (dw/w)^2 / zeta^2.
constexpr double kPeakMagnitudeRelTol = 1e-12;
// Bisection of the half-power crossings to 1e-14 of omega, on a slope of order 1/zeta.
constexpr double kHalfPowerRelTol = 1e-11;
// The band integral to 1e-9 (kBandRmsRelTol of the quadrature), so the RMS to 5e-10; the
// analytic reference's neglected tail term is (wn/W)^2 times 1e-8 of it.
constexpr double kBandRmsRelTol = 2e-9;

std::vector<double> grid(double from, double to, int count) {
  std::vector<double> w;
  for (int i = 0; i < count; ++i) w.push_back(from + (to - from) * i / (count - 1));
  return w;
}

TEST(RefinedExtremum, FindsTheSingleDofPeakAndItsExactHalfPowerPointsFromACoarseGrid) {
  const std::vector<double> w = grid(1.0, 301.0, 44);  // spacing 7 rad/s, peak width 4 rad/s
  std::vector<double> mag;
  for (double x : w) mag.push_back(sdof(x));
  const auto idx = extremum_indices(mag, true, 5);
  ASSERT_EQ(idx.size(), 1u);
  const RefinedExtremum e = refine_extremum(sdof, w, mag, idx[0], true);
  // closed forms: w_peak = wn sqrt(1 - 2 zeta^2), |H|max = 1 / (2 zeta sqrt(1 - zeta^2) k),
  // half-power points w^2 = wn^2 (1 - 2 zeta^2 -+ 2 zeta sqrt(1 - zeta^2))
  const double z2 = kZeta * kZeta;
  const double w_peak = kWn * std::sqrt(1.0 - 2.0 * z2);
  const double h_peak = 1.0 / (2.0 * kZeta * std::sqrt(1.0 - z2) * kK);
  const double lo = kWn * std::sqrt(1.0 - 2.0 * z2 - 2.0 * kZeta * std::sqrt(1.0 - z2));
  const double hi = kWn * std::sqrt(1.0 - 2.0 * z2 + 2.0 * kZeta * std::sqrt(1.0 - z2));
  EXPECT_NEAR(e.omega_rad_s / w_peak, 1.0, kExtremumRelTol);
  EXPECT_NEAR(e.magnitude / h_peak, 1.0, kPeakMagnitudeRelTol);
  EXPECT_NEAR(e.lower_rad_s / lo, 1.0, kHalfPowerRelTol);
  EXPECT_NEAR(e.upper_rad_s / hi, 1.0, kHalfPowerRelTol);
  // the ratio divides by the peak frequency, which is known to kExtremumRelTol
  EXPECT_NEAR(e.damping_ratio / ((hi - lo) / (2.0 * w_peak)), 1.0, kExtremumRelTol);
  // and the half-power ratio is the damping ratio to O(zeta^2)
  EXPECT_NEAR(e.damping_ratio / kZeta, 1.0, 2.0 * kZeta);
}

TEST(RefinedExtremum, FindsAnAntiresonanceAsTheMinimumOfTheInverse) {
  const std::vector<double> w = grid(1.0, 301.0, 44);
  const MagnitudeFn inv = [](double x) { return 1.0 / sdof(x); };
  std::vector<double> mag;
  for (double x : w) mag.push_back(inv(x));
  const auto idx = extremum_indices(mag, false, 5);
  ASSERT_EQ(idx.size(), 1u);
  const RefinedExtremum a = refine_extremum(inv, w, mag, idx[0], false);
  std::vector<double> mag_max;
  for (double x : w) mag_max.push_back(sdof(x));
  const RefinedExtremum r = refine_extremum(sdof, w, mag_max, idx[0], true);
  EXPECT_NEAR(a.omega_rad_s / r.omega_rad_s, 1.0, kExtremumRelTol);
  EXPECT_NEAR(a.magnitude * r.magnitude, 1.0, kPeakMagnitudeRelTol);
  EXPECT_NEAR(a.lower_rad_s / r.lower_rad_s, 1.0, kHalfPowerRelTol);
  EXPECT_NEAR(a.upper_rad_s / r.upper_rad_s, 1.0, kHalfPowerRelTol);
}

TEST(RefinedExtremum, LeavesAHalfPowerPointMissingWhereTheResponseTurnsBackFirst) {
  // two resonances 5 % apart with 2 % damping: |H| never falls to half power between them
  const MagnitudeFn two = [](double x) {
    const double k2 = kK * 1.1;
    return 1.0 / std::abs(std::complex<double>(kK - x * x, kC * x)) +
           1.0 / std::abs(std::complex<double>(k2 - x * x, kC * x));
  };
  const std::vector<double> w = grid(50.0, 150.0, 401);
  std::vector<double> mag;
  for (double x : w) mag.push_back(two(x));
  const auto idx = extremum_indices(mag, true, 5);
  ASSERT_EQ(idx.size(), 2u);
  const RefinedExtremum e = refine_extremum(two, w, mag, idx[0], true);
  EXPECT_TRUE(std::isfinite(e.lower_rad_s));
  EXPECT_TRUE(std::isnan(e.upper_rad_s));
  EXPECT_TRUE(std::isnan(e.damping_ratio));
}

TEST(BandRms, EqualsTheSingleDofClosedFormIntegral) {
  // integral_0^inf |H|^2 dw = pi / (2 k c); beyond W the integrand is 1/(m^2 w^4) (1 + O(wn^2/w^2))
  const double W = 100.0 * kWn;
  const double integral = std::numbers::pi / (2.0 * kK * kC) - 1.0 / (3.0 * kM * kM * W * W * W);
  const double ref = std::sqrt(integral / W);
  EXPECT_NEAR(band_rms(sdof, 0.0, W, 1e-10, 256) / ref, 1.0, kBandRmsRelTol);
}

sweeps::SweepSpec parse(const std::string& text) {
  return sweeps::parse_sweep_spec(text, "test.toml");
}

TEST(ResponseQuantities, RefinedPeaksAndBandRmsAgreeWithBruteForceSamplingOfTheModel) {
  const sweeps::SweepSpec spec = parse(R"(
[base]
preset = "bohm"
[base.set]
lambda = 0.01
[model]
modes = 80
[frequency]
unit = "Hz"
lin = { from = 20, to = 200, count = 61 }
[[quantity]]
kind = "frf_peaks"
function = "H22"
which = "resonance"
count = 3
refine = "model"
[[quantity]]
kind = "frf_band_rms"
function = "H22"
band = [60, 140]
)");
  const sweeps::SweepResult r = sweeps::run_in_memory(spec, 1);
  FrfOptions fo;
  fo.modes = 80;
  const FrfModel model(spec.base, fo);
  FrfWorkspace ws(model);
  const FunctionInfo* const fns[1] = {find_function("H22")};
  const auto H = [&](double w) {
    cdouble v;
    evaluate_named(model, ws, w, fns, Quantity::receptance, std::span<cdouble>(&v, 1));
    return std::abs(v);
  };
  const auto& omega = r.dataset("H22_resonance_omega");
  const auto& peak = r.dataset("H22_resonance_peak");
  const auto& hz = r.dataset("H22_resonance_hz");
  const auto& zeta = r.dataset("H22_resonance_damping");
  int found = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    const double w = omega.at(0, k);
    if (std::isnan(w)) continue;
    ++found;
    EXPECT_DOUBLE_EQ(hz.at(0, k), w / (2.0 * std::numbers::pi));
    // brute force: 20001 samples over +-2 % of the refined peak; none exceeds it
    double best = 0.0, best_w = 0.0;
    for (int i = 0; i <= 20000; ++i) {
      const double x = w * (0.98 + 0.04 * i / 20000.0);
      if (H(x) > best) {
        best = H(x);
        best_w = x;
      }
    }
    EXPECT_LE(best, peak.at(0, k) * (1.0 + kPeakMagnitudeRelTol)) << "peak " << k;
    EXPECT_NEAR(best_w / w, 1.0, 0.04 / 20000.0) << "peak " << k;  // within one fine sample
    // the half-power ratio of a mode with the thesis's c_n = 2 lambda sqrt(m_n k_n) is lambda,
    // up to the neighbouring modes' background (a few per cent of it). lambda = 0.01: the
    // modes of Bohm's tire lie about 10 % apart, and at 0.05 |H22| does not fall to half power
    // between them (the ratio is then missing, NaN)
    EXPECT_NEAR(zeta.at(0, k) / spec.base.lambda, 1.0, 0.1) << "peak " << k;
  }
  EXPECT_GE(found, 2);
  // band RMS against a 400001-point trapezoid sum over the band
  const double w1 = 2.0 * std::numbers::pi * 60.0, w2 = 2.0 * std::numbers::pi * 140.0;
  const int n = 400000;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double h = H(w1 + (w2 - w1) * i / n);
    sum += (i == 0 || i == n ? 0.5 : 1.0) * h * h;
  }
  const double brute = std::sqrt(sum / n);
  // the trapezoid's error h^2/12 |f''| over a peak 5 % wide: about 1e-9 with 4e5 panels
  constexpr double kTrapezoidRelTol = 1e-7;
  EXPECT_NEAR(r.dataset("H22_band_rms").at(0, 0) / brute, 1.0, kTrapezoidRelTol);
}

TEST(ResponseQuantities, RejectABandThatIsNotTwoAscendingFrequencies) {
  for (const char* band : {"[140, 60]", "[60]", "[-1, 60]"}) {
    const std::string text = std::string(
                                 "[[quantity]]\nkind = \"frf_band_rms\"\nfunction = "
                                 "\"H22\"\nband = ") +
                             band + "\n";
    try {
      sweeps::run_in_memory(parse(text), 1);
      ADD_FAILURE() << band << ": no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("band"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("Hz"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace ringtire
