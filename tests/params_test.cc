// Parameter validation, presets and the TOML loader.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <ringtire/params.h>
#include <ringtire/transfer.h>
#include "tests/test_support.h"

namespace ringtire {
namespace {

using ::testing::HasSubstr;

std::string error_of(const auto& fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Params, DefaultsAreTable31) {
  const auto ref = test::read_reference_csv("table_3_1_bohm_parameters.csv");
  const TireParams p = preset("bohm");
  ASSERT_EQ(ref.rows.size(), 10u);
  for (std::size_t i = 0; i < ref.rows.size(); ++i) {
    const std::string symbol = ref.rows[i][ref.col("symbol")];
    EXPECT_DOUBLE_EQ(get_param(p, symbol), ref.num(i, "value")) << symbol;
  }
  EXPECT_NO_THROW(p.validate());
}

TEST(Params, PirellePresetsAreTables82And83) {
  const auto ref = test::read_reference_csv("table_8_2_8_3_pirelli_parameters.csv");
  const TireParams heavy = preset("pirelli-heavy");
  const TireParams light = preset("pirelli-light");
  for (std::size_t i = 0; i < ref.rows.size(); ++i) {
    const std::string symbol = ref.rows[i][ref.col("symbol")];
    const double v = ref.num(i, "value");
    if (symbol == "m_heavy") {
      EXPECT_DOUBLE_EQ(heavy.m, v);
    } else if (symbol == "Ir_heavy") {
      EXPECT_DOUBLE_EQ(heavy.Ir, v);
    } else if (symbol == "m_light") {
      EXPECT_DOUBLE_EQ(light.m, v);
    } else if (symbol == "Ir_light") {
      EXPECT_DOUBLE_EQ(light.Ir, v);
    } else {
      EXPECT_DOUBLE_EQ(get_param(heavy, symbol), v) << symbol;
      EXPECT_DOUBLE_EQ(get_param(light, symbol), v) << symbol;
    }
  }
}

TEST(Params, PrestressIsEquation29) {
  const TireParams p;
  // sigma0 A = p0 b R + rhoA R^2 Omega^2
  EXPECT_DOUBLE_EQ(p.prestress_N(0.0), 1.25e5 * 0.075 * 0.273);
  EXPECT_DOUBLE_EQ(p.prestress_N(100.0), 1.25e5 * 0.075 * 0.273 + 1.59 * 0.273 * 0.273 * 1e4);
}

TEST(Params, FreeRingWithoutFoundationIsValid) {
  TireParams p;
  set_param(p, "kw", 0.0);
  set_param(p, "kv", 0.0);
  EXPECT_NO_THROW(p.validate());
}

TEST(Params, NonPositiveRadiusMassOrBendingStiffnessIsRejectedWithUnitAndRange) {
  for (const char* key : {"R", "rhoA", "EI"}) {
    TireParams p;
    for (double bad : {0.0, -1.0}) {
      const std::string msg = error_of([&] { set_param(p, key, bad); });
      EXPECT_THAT(msg, HasSubstr(std::string("'") + key + "'"));
      EXPECT_THAT(msg, HasSubstr("out of range"));
      EXPECT_THAT(msg, HasSubstr("allowed ("));
    }
  }
  TireParams p;
  EXPECT_THAT(error_of([&] { set_param(p, "kw", -5.0); }), HasSubstr("N/m^2"));
  EXPECT_THAT(error_of([&] { set_param(p, "kw", std::numeric_limits<double>::quiet_NaN()); }),
              HasSubstr("'kw'"));
  EXPECT_THAT(error_of([&] { set_param(p, "EA", std::numeric_limits<double>::infinity()); }),
              HasSubstr("'EA'"));
}

TEST(Params, UnknownKeyListsTheValidKeys) {
  TireParams p;
  const std::string msg = error_of([&] { set_param_assignment(p, "kx=5"); });
  EXPECT_THAT(msg, HasSubstr("unknown parameter 'kx'"));
  EXPECT_THAT(msg, HasSubstr("kw, kv"));
}

TEST(Params, AssignmentNeedsANumber) {
  TireParams p;
  EXPECT_THAT(error_of([&] { set_param_assignment(p, "kw=abc"); }), HasSubstr("not a number"));
  EXPECT_THAT(error_of([&] { set_param_assignment(p, "kw"); }), HasSubstr("KEY=VALUE"));
  set_param_assignment(p, "kw=1.5e6");
  EXPECT_DOUBLE_EQ(p.kw, 1.5e6);
}

TEST(Params, SidewallCorrectionIsEquations84And85) {
  const TireParams p = preset("pirelli-light");
  const TireParams c = with_sidewall_correction(p);
  const double extra = 6.9 - 2.0 * M_PI * 0.28 * 2.5;  // mt - 2 pi R rhoA
  EXPECT_NEAR(c.m, 3.55 + extra, 1e-12);
  EXPECT_NEAR(c.Ir, 0.045 + extra * 0.16 * 0.16, 1e-12);
  EXPECT_THAT(error_of([] { with_sidewall_correction(preset("bohm")); }), HasSubstr("'mt'"));
}

TEST(ParamsToml, ReadsPresetAndOverridesInSiUnits) {
  const TireParams p = parse_params_toml("preset = \"pirelli-light\"\nkw = 1.0e6\nlambda = 0\n",
                                         "tire.toml", TireParams{});
  EXPECT_DOUBLE_EQ(p.kw, 1.0e6);
  EXPECT_DOUBLE_EQ(p.m, 3.55);
  EXPECT_DOUBLE_EQ(p.lambda, 0.0);
}

TEST(ParamsToml, ErrorsNameFileLineKeyAndRange) {
  const TireParams base;
  EXPECT_THAT(error_of([&] { parse_params_toml("R = 0.3\nkw = -1\n", "t.toml", base); }),
              HasSubstr("t.toml:2:"));
  EXPECT_THAT(error_of([&] { parse_params_toml("R = 0.3\nkw = -1\n", "t.toml", base); }),
              HasSubstr("N/m^2"));
  const std::string unknown = error_of([&] { parse_params_toml("kww = 1\n", "t.toml", base); });
  EXPECT_THAT(unknown, HasSubstr("t.toml:1: unknown parameter 'kww'"));
  EXPECT_THAT(unknown, HasSubstr("valid keys: preset, name, description, R, b"));
  EXPECT_THAT(error_of([&] { parse_params_toml("kw = \"stiff\"\n", "t.toml", base); }),
              HasSubstr("must be a number in N/m^2"));
  EXPECT_THAT(error_of([&] { parse_params_toml("kw = = 3\n", "t.toml", base); }),
              HasSubstr("TOML syntax error"));
  EXPECT_THAT(error_of([&] { parse_params_toml("preset = \"michelin\"\n", "t.toml", base); }),
              HasSubstr("valid presets: bohm, pirelli-heavy, pirelli-light"));
}

TEST(ParamBuilder, AppliesThePresetThenTheFileThenTheOverrides) {
  // Expected values from the presets (Tables 3.1, 8.2/8.3), not from the builder.
  const TireParams light = preset("pirelli-light");
  ParamSource s;
  s.preset = "bohm";
  s.file_text = "preset = \"pirelli-light\"\nkw = 1.0e6\nkv = 3e5\n";
  s.file_name = "t.toml";
  s.overrides = {{"kv", 4e5}, {"kv", 4.5e5}, {"EI", 2.0}};
  const TireParams p = build_params(s);
  EXPECT_EQ(p.R, light.R);   // the file's preset replaced bohm
  EXPECT_EQ(p.kw, 1.0e6);    // the file
  EXPECT_EQ(p.kv, 4.5e5);    // the last override wins
  EXPECT_EQ(p.EI, 2.0);
  EXPECT_EQ(build_params({}).kw, preset("bohm").kw);  // the default source is the default tire
}

TEST(ParamBuilder, ErrorsNameThePresetTheFileLineOrTheOverride) {
  EXPECT_THAT(error_of([] { build_params({"michelin", "", "", {}}); }), HasSubstr("michelin"));
  EXPECT_THAT(error_of([] { build_params({"bohm", "kw = -1\n", "t.toml", {}}); }),
              HasSubstr("t.toml:1:"));
  EXPECT_THAT(error_of([] { build_params({"bohm", "", "", {{"kw", -1.0}}}); }),
              HasSubstr("'kw' (radial foundation stiffness) = -1 N/m^2 is out of range"));
  // validated as a whole: m = 0 is outside the open range (0, 1e4] kg
  EXPECT_THAT(error_of([] { build_params({"bohm", "", "", {{"m", 0.0}}}); }), HasSubstr("'m'"));
}

TEST(ParamBuilder, AssignmentsParseKeyAndValueAndNameTheOption) {
  EXPECT_EQ(parse_param_assignment("kw=8e5"), (ParamOverride{"kw", 8e5}));
  try {
    parse_param_assignment("kw");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.parameter(), "set");
    EXPECT_THAT(e.what(), HasSubstr("expects KEY=VALUE, got 'kw'"));
  }
}

TEST(RotatingSpeed, OneBoundNamedAsTheParameter) {
  EXPECT_NO_THROW(check_Omega(kMaxAbsOmega_rad_s));
  EXPECT_NO_THROW(check_Omega(-kMaxAbsOmega_rad_s));
  for (double bad : {1.0001e4, -2e4, std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity()}) {
    try {
      check_Omega(bad);
      FAIL() << bad << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.parameter(), "Omega");
      EXPECT_THAT(e.what(), HasSubstr("Omega (rotating speed) = "));
      EXPECT_THAT(e.what(), HasSubstr("rad/s is out of range: allowed [-1e4, 1e4] rad/s"));
      EXPECT_THAT(e.what(), ::testing::Not(HasSubstr("--")));  // no front end's spelling
    }
  }
  // Every solver takes the same bound: the transfer functions' options
  FrfOptions o;
  o.Omega_rad_s = 2e4;
  EXPECT_THROW(o.validate(), InputError);
}

}  // namespace
}  // namespace ringtire
