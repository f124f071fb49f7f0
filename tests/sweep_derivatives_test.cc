// The derivative sweep quantities (natural_frequency_derivatives, frf_derivatives) against the
// solver functions of solver/include/ringtire/derivatives.h called directly, and their input
// errors.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <ringtire/frf_functions.h>
#include <ringtire/derivatives.h>
#include <ringtire/sweep/memory.h>
#include <ringtire/sweep/spec.h>

namespace ringtire {
namespace {

sweeps::SweepSpec parse(const std::string& text) {
  return sweeps::parse_sweep_spec(text, "test.toml");
}

const char* kSpec = R"(
[base]
preset = "pirelli-light"
[model]
ring = "inextensible"
wheel = "free"
Omega = 100.0
modes = 60
[[axis]]
param = "kw"
values = [9e5, 1.2e6]
[frequency]
unit = "rad/s"
lin = { from = 20, to = 800, count = 40 }
[[quantity]]
kind = "natural_frequency_derivatives"
name = "dw"
ring = "extensible"
n = [1, 2, 3]
set = "low"
wrt = ["EI", "kw", "Omega"]
[[quantity]]
kind = "frf_derivatives"
name = "s"
functions = ["H22", "H55", "Hb1", "det"]
motion = "mobility"
wrt = ["kw", "lambda"]
)";

TEST(DerivativeQuantities, EqualTheSolverFunctionsAtEveryPoint) {
  const sweeps::SweepSpec spec = parse(kSpec);
  const sweeps::SweepResult r = sweeps::run_in_memory(spec, 2);
  ASSERT_EQ(r.points, 2u);
  const std::vector<std::string> mode_keys = {"EI", "kw", "Omega"};
  const std::vector<std::string> frf_keys = {"kw", "lambda"};
  ModeOptions mo;
  mo.ring = RingType::extensible;
  FrfOptions fo;
  fo.Omega_rad_s = 100.0;
  fo.modes = 60;
  for (std::size_t p = 0; p < r.points; ++p) {
    TireParams tp = spec.base;
    tp.kw = r.axis(p, r.axis_index("kw"));
    // natural frequencies: the same function with the same arguments gives the same bits
    for (std::size_t k = 0; k < mode_keys.size(); ++k) {
      const auto& ds = r.dataset("dw_" + mode_keys[k]);
      EXPECT_EQ(ds.status[p], 0);
      for (int n : {1, 2, 3}) {
        for (const auto& d : natural_frequency_derivatives(tp, mo, n, 100.0, mode_keys)) {
          if (d.frequency.set != FrequencySet::low) continue;
          const sweeps::RootKey key{n, d.frequency.set, d.frequency.branch, 0};
          EXPECT_EQ(ds.at(p, ds.column(key)), d.d_omega[k]) << ds.name << " " << root_label(key);
        }
      }
    }
    // transfer functions: d(j omega H)/dp = j omega dH/dp
    const TransferDerivativeModel model(tp, fo, frf_keys);
    for (const char* fn : {"H22", "H55", "Hb1", "det"}) {
      const FunctionInfo* f = find_function(fn);
      for (std::size_t k = 0; k < frf_keys.size(); ++k) {
        const auto& ds = r.dataset(std::string("s_d") + fn + "_d" + frf_keys[k]);
        ASSERT_EQ(ds.entries, r.frequencies_rad_s.size());
        EXPECT_EQ(ds.status[p], 0);
        for (std::size_t i = 0; i < r.frequencies_rad_s.size(); ++i) {
          const double w = r.frequencies_rad_s[i];
          const TransferDerivative d = model.evaluate(w);
          // mobility: a motion per force times j omega (H22, H55), a force per motion divided by
          // it (Hb1 = F_z / W), the determinant (two receptances) times (j omega)^2
          const cdouble jw{0.0, w};
          const std::string n = fn;
          const cdouble ref = n == "Hb1"   ? case_function_derivatives(d.T, d.dT[k]).Hb1 / jw
                              : n == "det" ? contact_determinant_derivative(d.T, d.dT[k]) * jw * jw
                                           : jw * d.dT[k](f->row, f->col);
          EXPECT_EQ(ds.re(p, i), ref.real()) << ds.name << " at " << w << " rad/s";
          EXPECT_EQ(ds.im(p, i), ref.imag()) << ds.name << " at " << w << " rad/s";
        }
      }
    }
  }
}

TEST(DerivativeQuantities, ExampleSpecRunsAndGivesTheClosedFormSpeedDerivative) {
  std::ifstream in(std::string(RINGTIRE_SOURCE_DIR) + "/sweeps/examples/derivatives.toml");
  std::stringstream text;
  text << in.rdbuf();
  const sweeps::SweepResult r = sweeps::run_in_memory(parse(text.str()), 2);
  const auto& d = r.dataset("dw_Omega");
  ASSERT_EQ(r.axis(0, r.axis_index("Omega")), 0.0);
  // Eqs. (3.29), (3.24) at Omega = 0: d omega'/d Omega = 2n / (1 + n^2) - n, forward root
  constexpr double kClosedFormTol = 1e-12;  // the same closed form, differentiated in the code
  for (int n = 2; n <= 4; ++n) {
    const sweeps::RootKey key{n, FrequencySet::low, Branch::forward, 0};
    EXPECT_NEAR(d.at(0, d.column(key)), 2.0 * n / (1.0 + n * n) - n, kClosedFormTol) << n;
  }
  for (const auto& ds : r.datasets) {
    for (std::uint8_t s : ds.status) EXPECT_EQ(s, 0) << ds.name;
  }
}

std::string error_of(const std::string& text) {
  try {
    sweeps::run_in_memory(parse(text), 1);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(DerivativeQuantities, RejectAKeyTheyCannotDifferentiateByListingTheValidOnes) {
  const std::string e = error_of(R"(
[[quantity]]
kind = "natural_frequency_derivatives"
wrt = ["EI", "R"]
)");
  EXPECT_NE(e.find("test.toml:"), std::string::npos) << e;
  EXPECT_NE(e.find("'R'"), std::string::npos) << e;
  EXPECT_NE(e.find("kv"), std::string::npos) << e;
  EXPECT_NE(error_of("[[quantity]]\nkind = \"natural_frequency_derivatives\"\n").find("wrt"),
            std::string::npos);
}

TEST(DerivativeQuantities, OfTheExtensibleRingEqualTheSolverFunction) {
  const sweeps::SweepSpec spec = parse(R"(
[model]
ring = "extensible"
damping = "local"
modes = 30
[frequency]
unit = "Hz"
lin = { from = 10, to = 100, count = 5 }
[[quantity]]
kind = "frf_derivatives"
function = "H22"
wrt = ["EA"]
)");
  const sweeps::SweepResult r = sweeps::run_in_memory(spec, 1);
  FrfOptions fo;
  fo.ring = RingType::extensible;
  fo.damping = DampingModel::local;
  fo.modes = 30;
  const TransferDerivativeModel model(spec.base, fo, {"EA"});
  const auto& ds = r.dataset("dH22_dEA");
  for (std::size_t i = 0; i < r.frequencies_rad_s.size(); ++i) {
    const cdouble ref = model.evaluate(r.frequencies_rad_s[i]).dT[0](1, 1);
    EXPECT_EQ(ds.re(0, i), ref.real());
    EXPECT_EQ(ds.im(0, i), ref.imag());
  }
}

}  // namespace
}  // namespace ringtire
