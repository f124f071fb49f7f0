// Parameter derivatives (solver/include/ringtire/derivatives.h) against Richardson-extrapolated
// central differences of the production solvers (natural_frequencies, FrfModel), for the three
// presets of the thesis, both ring models, Omega = 0 and 100 rad/s, every damping model; the
// closed forms of the
// in-extensible ring against the eigenproblem perturbation; the derivatives of the Case I/II/III
// functions (through the generic synthesis) against differences of their closed forms.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <span>
#include <string>

#include <ringtire/modes.h>
#include <ringtire/derivatives.h>
#include <ringtire/synthesis.h>
#include <ringtire/transfer.h>

namespace ringtire {
namespace {

// Derivatives are compared as elasticities, (p_scale / value_scale) |d - d_ref|: a derivative
// that vanishes (EA for the in-extensible ring, lambda for the natural frequencies) has no
// relative error, and the elasticity is what a sensitivity study reads.
// The assignment's bound on the derivative error, 1e-6 relative.
constexpr double kDerivativeTol = 1e-6;
// The reference itself: two Richardson extrapolations (steps h, h/2 and h/2, h/4) must agree to
// this, so that it is accurate well below kDerivativeTol.
constexpr double kReferenceTol = 1e-8;
// The same for the transfer functions: where the rounding of T limits the differences (the
// elements above at 40 rad/s, measured up to 2e-8) and where truncation does (900 rad/s, up to
// 1.5e-8), the reference is good to this; still 30 times below kDerivativeTol.
constexpr double kFrfReferenceTol = 3e-8;
// The central-difference step relative to the parameter's scale. With two extrapolations the
// truncation error falls as h^6: 1e-3 leaves it near 1e-15 for the natural frequencies, and the
// rounding of the roots (1e-15) magnified by 1/h near 1e-12.
constexpr double kRelStep = 1e-3;
// The transfer functions vary on a scale of 3 % of a parameter near the resonances of the high
// orders (900 rad/s), and some elements of T are exact only to 1e-11 of themselves (formed by
// cancellation: T12 of the extensible ring at speed and 40 rad/s). 2e-3 balances the two: the
// extrapolated truncation (h^6) and the magnified rounding (1e-11 / h) are both near 1e-8.
constexpr double kFrfRelStep = 2e-3;
// The scale of Omega when it is 0: a speed of the order of the ones studied [rad/s].
constexpr double kOmegaScale_rad_s = 100.0;
// The closed forms (3.29)-(3.31) and the perturbation of Eq. (3.11) are two formulations of one
// derivative in double precision: they agree to near rounding (as elasticities).
constexpr double kSameDerivativeTol = 1e-9;
// Elements of T below this fraction of the largest are not compared: formed by cancellation
// (the orders n = 1 and -1 at low speed), their values are exact only to 1e-16 / this ratio, and
// the differences would magnify that by 1 / kFrfRelStep above kReferenceTol.
constexpr double kNegligibleElementRatio = 1e-4;
// The dual-number value of T against FrfModel: the same sums in another order of operations.
constexpr double kSameValueRelTol = 1e-11;

const char* const kPresets[] = {"bohm", "pirelli-heavy", "pirelli-light"};
constexpr double kSpeeds_rad_s[] = {0.0, 100.0};

double param_scale(const TireParams& p, double Omega, const std::string& key) {
  if (key == kOmegaKey) return std::max(std::abs(Omega), kOmegaScale_rad_s);
  return std::abs(get_param(p, key));
}

/// f evaluated with the key set to value + delta.
using Probe = std::function<double(double delta)>;

struct Reference {
  double value;      ///< Richardson extrapolation of the steps h, h/2, h/4
  double deviation;  ///< |value - the extrapolation of the steps h/2, h/4, h/8|
};
/// Central differences D(h) = (f(h) - f(-h)) / 2h extrapolated twice (errors h^2, h^4 removed):
/// R1 = (4 D(h/2) - D(h)) / 3, R2 = (16 R1(h/2) - R1(h)) / 15. The step can then be large enough
/// that the rounding of f, magnified by 1/h, stays below kReferenceTol.
Reference richardson(const Probe& f, double h) {
  double D[4];
  for (int k = 0; k < 4; ++k) {
    const double s = h / (1 << k);
    D[k] = (f(s) - f(-s)) / (2.0 * s);
  }
  double R1[3];
  for (int k = 0; k < 3; ++k) R1[k] = (4.0 * D[k + 1] - D[k]) / 3.0;
  const double a = (16.0 * R1[1] - R1[0]) / 15.0;
  const double b = (16.0 * R1[2] - R1[1]) / 15.0;
  return {a, std::abs(a - b)};
}

TireParams shifted(const TireParams& p, const std::string& key, double delta) {
  TireParams q = p;
  if (key != kOmegaKey) set_param(q, key, get_param(p, key) + delta);
  return q;
}

void expect_frequency_derivatives_match_differences(const TireParams& p, const ModeOptions& opt,
                                                    double Omega) {
  const std::vector<std::string> keys = mode_derivative_keys();
  for (int n = 0; n <= 6; ++n) {
    const auto base = natural_frequencies(p, opt, n, Omega);
    const auto derivs = natural_frequency_derivatives(p, opt, n, Omega, keys);
    ASSERT_EQ(derivs.size(), base.size());
    for (std::size_t k = 0; k < keys.size(); ++k) {
      const std::string& key = keys[k];
      const double scale = param_scale(p, Omega, key);
      for (std::size_t r = 0; r < base.size(); ++r) {
        if (base[r].growth_rad_s != 0.0) continue;  // unstable root: its real part only
        const Probe f = [&](double delta) {
          const double O = key == kOmegaKey ? Omega + delta : Omega;
          const auto roots = natural_frequencies(shifted(p, key, delta), opt, n, O);
          return roots.at(r).omega_rad_s;
        };
        const Reference ref = richardson(f, kRelStep * scale);
        const double value_scale = std::max(std::abs(base[r].omega_rad_s), 1.0);
        SCOPED_TRACE("n = " + std::to_string(n) + ", root " + std::to_string(r) + " (" +
                     to_string(base[r].set) + " " + to_string(base[r].branch) + ", " +
                     to_string(derivs[r].method) + "), d/d" + key);
        EXPECT_LT(ref.deviation * scale / value_scale, kReferenceTol);
        EXPECT_NEAR(derivs[r].d_omega[k] * scale / value_scale, ref.value * scale / value_scale,
                    kDerivativeTol);
      }
    }
  }
}

TEST(FrequencyDerivatives, MatchExtrapolatedDifferencesForEveryPresetRingWheelAndSpeed) {
  for (const char* name : kPresets) {
    const TireParams p = preset(name);
    for (RingType ring : {RingType::inextensible, RingType::extensible}) {
      for (WheelType wheel : {WheelType::free, WheelType::fixed}) {
        for (Frame frame : {Frame::rotating, Frame::nonrotating}) {
          for (double Omega : kSpeeds_rad_s) {
            SCOPED_TRACE(std::string(name) + ", " + to_string(ring) + " ring, " + to_string(wheel) +
                         " wheel, " + to_string(frame) + ", Omega = " + std::to_string(Omega) +
                         " rad/s");
            ModeOptions opt;
            opt.ring = ring;
            opt.wheel = wheel;
            opt.frame = frame;
            expect_frequency_derivatives_match_differences(p, opt, Omega);
          }
        }
      }
    }
  }
}

TEST(FrequencyDerivatives, MatchDifferencesWithoutTheFollowerPressureTerm) {
  const TireParams p = preset("bohm");
  for (RingType ring : {RingType::inextensible, RingType::extensible}) {
    ModeOptions opt;
    opt.ring = ring;
    opt.wheel = WheelType::fixed;
    opt.pressure = PressureTerm::omitted;
    for (double Omega : kSpeeds_rad_s)
      expect_frequency_derivatives_match_differences(p, opt, Omega);
  }
}

TEST(FrequencyDerivatives, ClosedFormsOfTheInextensibleRingAgreeWithThePerturbation) {
  const std::vector<std::string> keys = mode_derivative_keys();
  for (const char* name : kPresets) {
    const TireParams p = preset(name);
    for (WheelType wheel : {WheelType::free, WheelType::fixed}) {
      for (double Omega : kSpeeds_rad_s) {
        ModeOptions opt;
        opt.wheel = wheel;
        int closed = 0;
        for (int n = 0; n <= 8; ++n) {
          const auto a = natural_frequency_derivatives(p, opt, n, Omega, keys);
          const auto b = natural_frequency_derivatives_by_perturbation(p, opt, n, Omega, keys);
          ASSERT_EQ(a.size(), b.size());
          for (std::size_t r = 0; r < a.size(); ++r) {
            closed += a[r].method == DerivativeMethod::closed_form ? 1 : 0;
            const double w = std::max(std::abs(a[r].frequency.omega_rad_s), 1.0);
            for (std::size_t k = 0; k < keys.size(); ++k) {
              const double s = param_scale(p, Omega, keys[k]) / w;
              EXPECT_NEAR(a[r].d_omega[k] * s, b[r].d_omega[k] * s, kSameDerivativeTol)
                  << name << " n = " << n << " root " << r << " d/d" << keys[k];
            }
          }
        }
        // every flexible root of the in-extensible ring has a closed form (3.29)-(3.31)
        EXPECT_EQ(closed, 2 * 9);
      }
    }
  }
}

TEST(FrequencyDerivatives, OfTheNonrotatingDefinitionDifferByMinusNInOmega) {
  const TireParams p = preset("bohm");
  const std::vector<std::string> keys = {kOmegaKey};
  ModeOptions rot;
  rot.ring = RingType::extensible;
  ModeOptions non = rot;
  non.frame = Frame::nonrotating;
  for (int n = 2; n <= 5; ++n) {
    const auto a = natural_frequency_derivatives(p, rot, n, 50.0, keys);
    const auto b = natural_frequency_derivatives(p, non, n, 50.0, keys);
    ASSERT_EQ(a.size(), b.size());
    // Eq. (3.24): omega' = omega - n Omega
    for (std::size_t r = 0; r < a.size(); ++r) {
      EXPECT_NEAR(b[r].d_omega[0], a[r].d_omega[0] - n, kSameDerivativeTol);
    }
  }
}

TEST(FrequencyDerivatives, RejectAnUnknownOrMissingKeyNamingTheValidOnes) {
  const TireParams p = preset("bohm");
  const std::vector<std::string> bad = {"R"};
  try {
    natural_frequency_derivatives(p, ModeOptions{}, 2, 0.0, bad);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.parameter(), "wrt");
    EXPECT_NE(std::string(e.what()).find("'R'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("EI"), std::string::npos);
  }
  EXPECT_THROW(natural_frequency_derivatives(p, ModeOptions{}, 2, 0.0, {}), InputError);
}

// ---- transfer functions -------------------------------------------------------------------------

/// Frequencies between and near the resonances of the three tires [rad/s].
constexpr double kFrequencies_rad_s[] = {40.0, 230.0, 520.0, 900.0};

/// T at every frequency of kFrequencies_rad_s.
std::vector<Matrix5c> transfer_at_frequencies(const TireParams& p, const FrfOptions& opt) {
  FrfModel m(p, opt);
  FrfWorkspace ws(m);
  std::vector<Matrix5c> out;
  for (double w : kFrequencies_rad_s) {
    TransferMatrix t;
    evaluate_transfer(m, ws, w, t);
    out.push_back(t.T);
  }
  return out;
}

void expect_transfer_derivatives_match_differences(const TireParams& p, FrfOptions opt) {
  const std::vector<std::string> keys = transfer_derivative_keys();
  const TransferDerivativeModel model(p, opt, keys);
  std::vector<TransferDerivative> d;
  for (double w : kFrequencies_rad_s) {
    d.push_back(model.evaluate(w));
    ASSERT_TRUE(d.back().finite);
  }
  const std::vector<Matrix5c> T = transfer_at_frequencies(p, opt);
  for (std::size_t f = 0; f < T.size(); ++f) {
    const double Tmax = T[f].cwiseAbs().maxCoeff();
    for (int i = 0; i < 5; ++i) {
      for (int j = 0; j < 5; ++j) {
        EXPECT_LE(std::abs(d[f].T(i, j) - T[f](i, j)),
                  kSameValueRelTol * std::abs(T[f](i, j)) + 1e-15 * Tmax);
      }
    }
  }
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const std::string& key = keys[k];
    const double scale = param_scale(p, opt.Omega_rad_s, key);
    // one model per shifted parameter, shared by the frequencies and the 25 elements
    std::vector<std::pair<double, std::vector<Matrix5c>>> cache;
    auto at = [&](double delta) -> const std::vector<Matrix5c>& {
      for (const auto& [dl, M] : cache) {
        if (dl == delta) return M;
      }
      FrfOptions o = opt;
      if (key == kOmegaKey) o.Omega_rad_s += delta;
      cache.emplace_back(delta, transfer_at_frequencies(shifted(p, key, delta), o));
      return cache.back().second;
    };
    for (std::size_t f = 0; f < T.size(); ++f) {
      const double Tmax = T[f].cwiseAbs().maxCoeff();
      for (int i = 0; i < 5; ++i) {
        for (int j = 0; j < 5; ++j) {
          const double value_scale = std::abs(T[f](i, j));
          // an element that vanishes by symmetry, or is so small against the largest one that it
          // carries their rounding: the extensible ring's x-z coupling at 40 rad/s and 100 rad/s
          // is 1e-8 of T11 and its value has 5e-7 relative rounding in either implementation
          if (value_scale <= kNegligibleElementRatio * Tmax) continue;
          for (int part = 0; part < 2; ++part) {
            const Probe fn = [&](double delta) {
              const cdouble v = at(delta)[f](i, j);
              return part == 0 ? v.real() : v.imag();
            };
            const Reference ref = richardson(fn, kFrfRelStep * scale);
            const cdouble dv = d[f].dT[k](i, j);
            SCOPED_TRACE("omega = " + std::to_string(kFrequencies_rad_s[f]) + " rad/s, T(" +
                         std::to_string(i) + "," + std::to_string(j) + ") " +
                         (part == 0 ? "re" : "im") + ", d/d" + key);
            EXPECT_LT(ref.deviation * scale / value_scale, kFrfReferenceTol);
            EXPECT_NEAR((part == 0 ? dv.real() : dv.imag()) * scale / value_scale,
                        ref.value * scale / value_scale, kDerivativeTol);
          }
        }
      }
    }
  }
}

void expect_every_preset_matches(RingType ring, std::span<const double> speeds_rad_s) {
  for (const char* name : kPresets) {
    for (double Omega : speeds_rad_s) {
      SCOPED_TRACE(std::string(name) + ", Omega = " + std::to_string(Omega) + " rad/s");
      FrfOptions opt;
      opt.ring = ring;
      opt.Omega_rad_s = Omega;
      expect_transfer_derivatives_match_differences(preset(name), opt);
    }
  }
}

TEST(TransferDerivatives, OfTheInextensibleRingMatchExtrapolatedDifferencesForEveryPreset) {
  expect_every_preset_matches(RingType::inextensible, kSpeeds_rad_s);
}

// the extensible ring's models take longer to build (two orders per n and 3x3 blocks): one test
// per speed
TEST(TransferDerivatives, OfTheExtensibleRingAtRestMatchExtrapolatedDifferencesForEveryPreset) {
  const double speeds[] = {0.0};
  expect_every_preset_matches(RingType::extensible, speeds);
}

TEST(TransferDerivatives, OfTheExtensibleRingAtSpeedMatchExtrapolatedDifferencesForEveryPreset) {
  const double speeds[] = {100.0};
  expect_every_preset_matches(RingType::extensible, speeds);
}

TEST(TransferDerivatives, MatchDifferencesWithRelativeDampingApartPointsAndNoTail) {
  FrfOptions opt;
  opt.Omega_rad_s = 100.0;
  opt.damping = DampingModel::relative;
  opt.phi_rad = 0.3;
  opt.modes = 40;
  opt.tail = false;
  expect_transfer_derivatives_match_differences(preset("pirelli-light"), opt);
  opt.tail = true;
  opt.damping = DampingModel::thesis;
  expect_transfer_derivatives_match_differences(preset("pirelli-heavy"), opt);
  opt.ring = RingType::extensible;
  opt.damping = DampingModel::relative;
  expect_transfer_derivatives_match_differences(preset("bohm"), opt);
}

TEST(TransferDerivatives, OfTheExtensibleRingWithLocalDampersMatchDifferences) {
  FrfOptions opt;
  opt.ring = RingType::extensible;
  opt.damping = DampingModel::local;
  opt.ring_damping_s = 1e-4;
  opt.Omega_rad_s = 100.0;
  expect_transfer_derivatives_match_differences(preset("pirelli-heavy"), opt);
}

/// The eight case functions and the two determinants of Section 7.5 from H.
std::array<cdouble, 10> case_values(const Matrix5c& H) {
  const CaseValues c = case_functions_closed_form(H);  // Eqs. (7.15)-(7.22)
  return {c.Ha1,
          c.Ha2,
          c.Hb1,
          c.Hb2,
          c.Hb3,
          c.Hg1,
          c.Hg2,
          c.Hg3,
          contact_determinant(H),
          case2_determinant(H)};
}

TEST(CaseFunctionDerivatives, MatchExtrapolatedDifferencesOfTheClosedFormsForEveryPreset) {
  const std::vector<std::string> keys = transfer_derivative_keys();
  for (const char* name : kPresets) {
    for (double Omega : kSpeeds_rad_s) {
      const TireParams p = preset(name);
      FrfOptions opt;
      opt.Omega_rad_s = Omega;
      const TransferDerivativeModel model(p, opt, keys);
      for (double w : kFrequencies_rad_s) {
        const TransferDerivative d = model.evaluate(w);
        const auto base = case_values(d.T);
        for (std::size_t k = 0; k < keys.size(); ++k) {
          const std::string& key = keys[k];
          const double scale = param_scale(p, Omega, key);
          const CaseValues c = case_function_derivatives(d.T, d.dT[k]);
          const std::array<cdouble, 10> dv = {c.Ha1,
                                              c.Ha2,
                                              c.Hb1,
                                              c.Hb2,
                                              c.Hb3,
                                              c.Hg1,
                                              c.Hg2,
                                              c.Hg3,
                                              contact_determinant_derivative(d.T, d.dT[k]),
                                              case2_determinant_derivative(d.T, d.dT[k])};
          std::vector<std::pair<double, std::array<cdouble, 10>>> cache;
          auto at = [&](double delta) {
            for (const auto& [dl, v] : cache) {
              if (dl == delta) return v;
            }
            FrfOptions o = opt;
            if (key == kOmegaKey) o.Omega_rad_s += delta;
            FrfModel m(shifted(p, key, delta), o);
            FrfWorkspace mw(m);
            TransferMatrix t;
            evaluate_transfer(m, mw, w, t);
            cache.emplace_back(delta, case_values(t.T));
            return cache.back().second;
          };
          for (std::size_t i = 0; i < base.size(); ++i) {
            // Ha2, Hb2, Hg2 (a longitudinal response to a vertical input) vanish at Omega = 0 by
            // symmetry, but their Omega-derivative does not: they are scaled by their vertical
            // partner of the same unit (Ha1, Hb1, Hg1).
            constexpr std::size_t kPartner[10] = {0, 0, 2, 2, 4, 5, 5, 7, 8, 9};
            // Hb3 (theta_r / W) vanishes too and has no partner of its unit: where it is exactly
            // 0 it is scaled by 1/R, the rotation W/R of a rim point lifted by W [rad/m].
            double value_scale = std::max(std::abs(base[i]), std::abs(base[kPartner[i]]));
            if (value_scale == 0.0 && i == 4) value_scale = 1.0 / p.R;
            for (int part = 0; part < 2; ++part) {
              const Probe f = [&](double delta) {
                const cdouble v = at(delta)[i];
                return part == 0 ? v.real() : v.imag();
              };
              const Reference ref = richardson(f, kFrfRelStep * scale);
              SCOPED_TRACE(std::string(name) + ", Omega = " + std::to_string(Omega) +
                           ", omega = " + std::to_string(w) + " rad/s, function " +
                           std::to_string(i) + (part == 0 ? " re" : " im") + ", d/d" + key);
              EXPECT_LT(ref.deviation * scale / value_scale, kFrfReferenceTol);
              EXPECT_NEAR((part == 0 ? dv[i].real() : dv[i].imag()) * scale / value_scale,
                          ref.value * scale / value_scale, kDerivativeTol);
            }
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace ringtire
